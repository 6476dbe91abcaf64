#include "presenter.h"

#include "validation.h"

#include <exception>

namespace armtune::ui {

Presenter::Presenter(QObject* parent) : QObject(parent) {
    m_evaluation = std::make_shared<const Evaluation>(evaluate(m_input));
}

void Presenter::setInput(const DesignInput& input) {
    m_input = input;
    emit inputChanged(m_input);
    const std::vector<ValidationIssue> issues = validate(input);
    if (!issues.empty()) {
        m_problem = QString::fromStdString(describe(issues));
        emit rejected(QString::fromStdString(issues.front().field), m_problem);
        return;
    }
    try {
        m_evaluation = std::make_shared<const Evaluation>(evaluate(input));
        m_problem.clear();
    } catch (const std::exception& e) {
        m_problem = QString::fromUtf8(e.what());
        emit rejected(QString(), m_problem);
        return;
    }
    emit evaluated(*m_evaluation);
}

std::vector<GainRow> Presenter::gainSchedule(int count) const {
    const double pi = 3.141592653589793;
    try {
        return sweepGains(m_evaluation->input, GridSpec{-pi, pi, count},
                          GridSpec{m_evaluation->input.period, m_evaluation->input.period, 1}, 1);
    } catch (const std::exception&) {
        return {}; // the last good input is valid, so this does not happen
    }
}

Evaluation Presenter::undisturbed() const {
    DesignInput in = m_evaluation->input;
    in.disturbances.clear();
    return evaluate(in);
}

Evaluation Presenter::disturbed() const {
    DesignInput in = m_evaluation->input;
    if (in.disturbances.empty()) {
        in.disturbances = DesignInput{}.disturbances;
    }
    return evaluate(in);
}

} // namespace armtune::ui
