#pragma once

#include "robustness.h"
#include "robustness_band.h"
#include "sweep.h"

#include <QObject>
#include <QString>
#include <QThreadPool>

#include <cstdint>
#include <memory>
#include <optional>

namespace armtune::ui {

/// What the Robustness tab asks for: a mismatch map and, when `monteCarlo` is on, a Monte
/// Carlo study with its band (docs/method.md section 9), on `plant`.
struct RobustnessRequest {
    /// The design, with the real arm's mass, length and payload (which every study replaces
    /// by its own, see realArmAt()) put back to "same as the model": setting the real arm from
    /// the map does not recompute it.
    DesignInput input;
    GridSpec massRatio{0.6, 1.4, 21};
    GridSpec second{0.6, 1.4, 21}; ///< length ratios, or delays in s
    SecondAxis axis = SecondAxis::LengthRatio;
    Plant plant = Plant::Nonlinear;
    bool monteCarlo = false;
    int arms = 100;
    double spread = 0.2;
    std::uint64_t seed = 1;

    bool sameMap(const RobustnessRequest& o) const;
    bool sameMonteCarlo(const RobustnessRequest& o) const; ///< both off, or the same study
    bool operator==(const RobustnessRequest& o) const { return sameMap(o) && sameMonteCarlo(o); }
    bool operator!=(const RobustnessRequest& o) const { return !(*this == o); }
};

/// `input` as RobustnessRequest::input holds it.
DesignInput robustnessInput(const DesignInput& input);

/// What one request computed; a part that core refused has its message instead.
struct RobustnessResult {
    RobustnessRequest request;
    std::vector<RobustnessRow> map; ///< mismatchMap(): mass ratio fastest, both controllers
    QString mapError;
    std::optional<MonteCarloResult> monteCarlo; ///< with request.monteCarlo
    std::optional<RobustnessBand> band;
    QString monteCarloError;
    double mapSeconds = 0.0, monteCarloSeconds = 0.0; ///< wall time of what was computed
};

/// Computes `request` on `threads` threads, taking from `previous` the parts it already has.
/// Turns core's exceptions into the result's messages.
std::shared_ptr<const RobustnessResult>
computeRobustness(const RobustnessRequest& request,
                  const std::shared_ptr<const RobustnessResult>& previous, unsigned threads);

/// The Robustness tab's presenter: computes each request on a worker thread, one at a time;
/// a request made while one runs replaces the one waiting (the newest wins, nothing queues up),
/// and a result is published only when it is that of the newest request.
class RobustnessEvaluator : public QObject {
    Q_OBJECT
public:
    explicit RobustnessEvaluator(QObject* parent = nullptr);
    ~RobustnessEvaluator() override;

    /// Computes `request` unless it is the one last published or running.
    void setRequest(const RobustnessRequest& request);
    /// The last published result, or nullptr.
    std::shared_ptr<const RobustnessResult> result() const { return m_result; }
    bool isBusy() const { return m_running.has_value(); }
    /// How many requests were computed (for the drag-storm test and the benchmark).
    int computations() const { return m_computations; }
    /// The threads core uses: all cores but one, at least one, so the window stays responsive.
    unsigned threads() const { return m_threads; }
    void setThreads(unsigned threads) { m_threads = threads; }

signals:
    void computed(std::shared_ptr<const armtune::ui::RobustnessResult> result);
    void busyChanged(bool busy);

private:
    void start(const RobustnessRequest& request);
    void finished(std::shared_ptr<const RobustnessResult> result);

    QThreadPool m_pool;
    std::shared_ptr<const RobustnessResult> m_result;
    std::optional<RobustnessRequest> m_running; ///< the request being computed
    std::optional<RobustnessRequest> m_pending; ///< the newest request, waiting
    unsigned m_threads = 1;
    int m_computations = 0;
};

} // namespace armtune::ui
