#pragma once

#include "design_input.h"
#include "evaluation.h"
#include "sweep.h"

#include <QObject>
#include <QString>

#include <memory>

namespace armtune::ui {

/// Owns the current DesignInput and its Evaluation. The only place in ui that calls core's
/// numerics and the only place that turns a core exception into a message. An input that core
/// rejects never replaces the last good evaluation.
class Presenter : public QObject {
    Q_OBJECT
public:
    explicit Presenter(QObject* parent = nullptr);

    const DesignInput& input() const { return m_input; }
    /// The last good evaluation (never null after construction).
    const Evaluation& evaluation() const { return *m_evaluation; }
    /// Why the current input was not evaluated; empty when it was.
    const QString& problem() const { return m_problem; }

    /// Both controllers' gains over theta_0 in [-pi, pi] (`count` points) for the last good
    /// input, linearized at each theta_0.
    std::vector<GainRow> gainSchedule(int count = 181) const;
    /// The last good input evaluated without its disturbances (the paper's Fig. 3), and with
    /// the paper's when it has none (Fig. 4).
    Evaluation undisturbed() const;
    Evaluation disturbed() const;

public slots:
    /// Sets the input and recomputes everything at once (synchronously, so what is shown is
    /// always the latest input).
    void setInput(const armtune::DesignInput& input);

signals:
    /// A new evaluation of input().
    void evaluated(const armtune::Evaluation& evaluation);
    /// The input was rejected; the previous evaluation stays. `field` may be empty.
    void rejected(const QString& field, const QString& message);
    void inputChanged(const armtune::DesignInput& input);

private:
    DesignInput m_input;
    std::shared_ptr<const Evaluation> m_evaluation;
    QString m_problem;
};

} // namespace armtune::ui
