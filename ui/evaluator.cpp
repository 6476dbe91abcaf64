#include "evaluator.h"

#include "arm_model.h"
#include "figure_export.h"
#include "validation.h"

#include <cmath>
#include <exception>

namespace armtune::ui {

namespace {
double integrationSteps(const DesignInput& in) {
    return std::round(in.simulation.duration / in.period) * std::max(1, in.simulation.substeps);
}
} // namespace

Evaluator::Evaluator(QObject* parent) : QObject(parent) {
    m_pool.setMaxThreadCount(1);
    m_evaluation = std::make_shared<const Evaluation>(evaluate(m_input, nullptr));
}

Evaluator::~Evaluator() {
    m_closing = true; // a background evaluation stops within kCancelPollSamples samples
    m_pool.waitForDone();
}

void Evaluator::setInput(const DesignInput& input) {
    m_input = input;
    ++m_generation;
    const std::vector<ValidationIssue> issues = validate(input); // once per change
    if (!issues.empty()) {
        m_hasPending = false; // nothing valid to compute
        emit rejected(QString::fromStdString(issues.front().field),
                      QString::fromStdString(describe(issues)));
        return;
    }
    if (integrationSteps(input) > kSyncIntegrationSteps) {
        if (m_running) {
            m_pending = input; // replaces any older waiting input: stale work is dropped
            m_hasPending = true;
        } else {
            startBackground(input);
        }
        return;
    }
    m_hasPending = false;
    try {
        ++m_evaluations;
        std::shared_ptr<Evaluation> next = takeSpare();
        evaluateValid(input, m_evaluation.get(), *next);
        accept(std::move(next));
    } catch (const std::exception& e) {
        emit rejected(QString(), QString::fromUtf8(e.what()));
    }
}

void Evaluator::startBackground(const DesignInput& input) {
    m_running = true;
    emit busyChanged(true);
    const quint64 generation = m_generation;
    ++m_evaluations;
    m_pool.start([this, input, generation, previous = m_evaluation,
                  result = takeSpare()]() mutable {
        QString error;
        try {
            const SimulationCancelScope cancel(&m_closing);
            evaluateValid(input, previous.get(), *result);
        } catch (const std::exception& e) {
            error = QString::fromUtf8(e.what());
            result.reset();
        }
        previous.reset();
        m_mailbox.post([this, result, error, generation] { finished(result, error, generation); });
    });
}

void Evaluator::finished(std::shared_ptr<Evaluation> result, QString error, quint64 generation) {
    m_running = false;
    if (result && !m_spare) {
        m_spare = result; // not shown: its arrays serve the next evaluation
    }
    if (m_hasPending) {
        // A newer input arrived meanwhile: this result is stale unless nothing changed.
        m_hasPending = false;
        startBackground(m_pending);
        return;
    }
    emit busyChanged(false);
    if (generation != m_generation) {
        return; // superseded by a synchronous evaluation or a rejected input
    }
    if (!result) {
        emit rejected(QString(), error);
        return;
    }
    if (m_spare == result) {
        m_spare.reset();
    }
    accept(std::move(result));
}

std::shared_ptr<Evaluation> Evaluator::takeSpare() {
    std::shared_ptr<Evaluation> spare = std::move(m_spare);
    m_spare.reset();
    if (!spare || spare.use_count() > 1) {
        spare = std::make_shared<Evaluation>();
    }
    return spare;
}

void Evaluator::accept(std::shared_ptr<Evaluation> result) {
    std::shared_ptr<const Evaluation> old = std::move(m_evaluation);
    m_evaluation = std::move(result);
    emit evaluated(m_evaluation);
    // The panels now hold the new one; the old one is free to be computed into next time.
    if (old && old.use_count() == 1) {
        m_spare = std::const_pointer_cast<Evaluation>(old);
    }
}

std::vector<GainRow> Evaluator::gainSchedule(int count, bool setpointFollows) const {
    try {
        return gainScheduleOf(m_evaluation->input, count, setpointFollows);
    } catch (const std::exception&) {
        return {}; // the last good input is valid, so this does not happen
    }
}

std::vector<GainRow> Evaluator::gainScheduleOf(const DesignInput& input, int count,
                                               bool setpointFollows) {
    return sweepGains(input, GridSpec{-kPi, kPi, count}, GridSpec{input.period, input.period, 1}, 1,
                      setpointFollows);
}

Evaluation Evaluator::undisturbed() const { return undisturbedOf(*m_evaluation); }

Evaluation Evaluator::disturbed() const { return disturbedOf(*m_evaluation); }

Evaluation Evaluator::undisturbedOf(const Evaluation& e) {
    return evaluate(withoutDisturbances(e.input), &e);
}

Evaluation Evaluator::disturbedOf(const Evaluation& e) {
    return evaluate(withPaperDisturbancesIfNone(e.input), &e);
}

} // namespace armtune::ui
