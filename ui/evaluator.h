#pragma once

#include "design_input.h"
#include "evaluation.h"
#include "sweep.h"

#include "mailbox.h"

#include <QObject>
#include <QString>
#include <QThreadPool>

#include <atomic>

#include <memory>

namespace armtune::ui {

/// Evaluates the document's input (it observes Document::inputChanged) and publishes each
/// result as one shared, immutable Evaluation that the panels receive. The only place in ui
/// that calls core's numerics and the only place that turns a core exception into a message.
/// Core validates the input once per change; an input it rejects never replaces the last good
/// evaluation.
///
/// Small designs are evaluated at once, on the GUI thread, so a slider drag shows every
/// position. A design too large to fit a frame (more than kSyncIntegrationSteps RK4 steps
/// per response) is evaluated on a worker thread; while it runs, newer inputs replace the one
/// waiting, so stale work is dropped and the last input is always the one shown in the end.
class Evaluator : public QObject {
    Q_OBJECT
public:
    /// samples x substeps below which an evaluation runs synchronously.
    static constexpr double kSyncIntegrationSteps = 3e4;

    explicit Evaluator(QObject* parent = nullptr);
    ~Evaluator() override;

    /// The input last given to setInput() (evaluated or not).
    const DesignInput& input() const { return m_input; }
    /// The last good evaluation (never null after construction).
    const Evaluation& evaluation() const { return *m_evaluation; }
    /// The same, shared: panels keep it instead of a copy of every array.
    std::shared_ptr<const Evaluation> sharedEvaluation() const { return m_evaluation; }
    /// True while a background evaluation runs or waits.
    bool isBusy() const { return m_running; }
    /// How many evaluations actually ran (for the drag-storm test and the benchmark).
    int evaluationCount() const { return m_evaluations; }

    /// Both controllers' gains over theta_0 in [-pi, pi] (`count` points) for the last good
    /// input, linearized at each theta_0.
    std::vector<GainRow> gainSchedule(int count = 181, bool setpointFollows = false) const;
    /// The same for `input` (valid), on one thread: safe to call from any thread. Throws as
    /// sweepGains().
    static std::vector<GainRow> gainScheduleOf(const DesignInput& input, int count = 181,
                                               bool setpointFollows = false);
    /// The last good input evaluated without its disturbances (the paper's Fig. 3), and with
    /// the paper's when it has none (Fig. 4).
    Evaluation undisturbed() const;
    Evaluation disturbed() const;
    /// The same for another evaluation (a pinned design's), reusing its design.
    static Evaluation undisturbedOf(const Evaluation& evaluation);
    static Evaluation disturbedOf(const Evaluation& evaluation);

public slots:
    /// Sets the input and recomputes everything (see the class comment).
    void setInput(const armtune::DesignInput& input);

signals:
    /// A new evaluation of input(), shared: receivers keep the pointer, not a copy.
    void evaluated(std::shared_ptr<const armtune::Evaluation> evaluation);
    /// The input was rejected; the previous evaluation stays. `field` may be empty.
    void rejected(const QString& field, const QString& message);
    /// A background evaluation started (true) or the last one finished (false).
    void busyChanged(bool busy);

private:
    void startBackground(const DesignInput& input);
    void finished(std::shared_ptr<Evaluation> result, QString error, quint64 generation);
    void accept(std::shared_ptr<Evaluation> result);
    /// An Evaluation to compute into: the one shown before last, once nobody else holds it,
    /// so that its arrays are reused (no allocation, no fresh pages on a slider move).
    std::shared_ptr<Evaluation> takeSpare();

    DesignInput m_input;
    std::shared_ptr<const Evaluation> m_evaluation;
    std::shared_ptr<Evaluation> m_spare;
    Mailbox m_mailbox; // before the pool, which waits for the workers first
    QThreadPool m_pool;
    /// Raised by the destructor: the background evaluation stops on its way.
    std::atomic<bool> m_closing{false};
    quint64 m_generation = 0; ///< of the latest input
    bool m_running = false;
    bool m_hasPending = false;
    DesignInput m_pending;
    int m_evaluations = 0;
};

} // namespace armtune::ui
