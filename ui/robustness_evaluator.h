#pragma once

#include "robustness.h"
#include "robustness_band.h"
#include "sweep.h"

#include "mailbox.h"

#include <QObject>
#include <QString>
#include <QThreadPool>

#include <atomic>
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

/// When a request has a preview, and what the preview may cost: real arms (two responses
/// each; the map's cells and the Monte Carlo's arms) times samples. The full map of the
/// paper's example (41 x 41 arms, N = 90: 151,290, 16 ms on two cores) has none; at N = 1000
/// its preview is a 5 x 5 map, about 3 ms.
inline constexpr double kPreviewAbove = 160000.0;
inline constexpr double kPreviewCost = 25000.0;

/// The request with the same axes, plant and study on fewer arms, so that it costs at most
/// kPreviewCost: each axis thinned to the same count (at least 3), the Monte Carlo to its
/// first arms (at least 10; the same draw, cut short), the two sharing the cost. Empty when
/// `request` costs at most kPreviewAbove.
std::optional<RobustnessRequest> previewOf(const RobustnessRequest& request);

/// What one request computed; a part that core refused has its message instead.
struct RobustnessResult {
    RobustnessRequest request; ///< what was computed: `asked`, or its preview
    RobustnessRequest asked;   ///< the request this answers
    /// A first look at `asked` (previewOf()): its grid thinned, its Monte Carlo on fewer arms.
    bool preview() const { return request != asked; }
    std::vector<RobustnessRow> map; ///< mismatchMap(): mass ratio fastest, both controllers
    QString mapError;
    std::optional<MonteCarloResult> monteCarlo; ///< with request.monteCarlo
    std::optional<RobustnessBand> band;
    QString monteCarloError;
    double mapSeconds = 0.0, monteCarloSeconds = 0.0; ///< wall time of what was computed
};

/// The nice value of a study's threads (Linux; 0 is the normal priority, 19 the lowest): the
/// scheduler then gives a thread at 0 about nine tenths of a core it shares with one of them.
inline constexpr int kStudyNice = 10;

/// Lowers the calling thread to kStudyNice (unless it runs lower already), which the threads
/// it starts inherit; returns its nice value after (0 where the platform has none).
int lowerStudyThread();

/// Computes `request` on `threads` threads, taking from `previous` the parts it already has.
/// Turns core's exceptions into the result's messages; returns nullptr when `stop` was raised
/// before it ended.
std::shared_ptr<RobustnessResult>
computeRobustness(const RobustnessRequest& request,
                  const std::shared_ptr<const RobustnessResult>& previous, unsigned threads,
                  const std::atomic<bool>* stop = nullptr);

/// The Robustness tab's presenter: computes each request on a worker thread, one at a time;
/// a request made while one runs replaces the one waiting (the newest wins, nothing queues up),
/// and a result is published only when it is that of the newest request. A request beyond the
/// preview budget is published twice: its preview first, then the whole, unless a newer
/// request came in the meantime, which also stops the whole on the way (a slider drag on a
/// long response shows previews that follow it, and the whole map when it stops).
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
    /// How many of them a newer request stopped on the way.
    int stopped() const { return m_stopped; }
    /// The threads core uses: all cores, at nice kStudyNice (lowerStudyThread()), so that
    /// the window's own thread, at the normal priority, keeps its core while a study runs.
    unsigned threads() const { return m_threads; }
    /// The nice value the last computation ran at (0 where it cannot be lowered).
    int workerNice() const { return m_workerNice; }
    void setThreads(unsigned threads) { m_threads = threads; }
    /// Stops the study under way for good (the window is closing): it ends at its next arm,
    /// and nothing starts or is published after.
    void stopWork();

signals:
    void computed(std::shared_ptr<const armtune::ui::RobustnessResult> result);
    void busyChanged(bool busy);

private:
    void start(const RobustnessRequest& request);
    void previewed(std::shared_ptr<const RobustnessResult> result);
    void finished(std::shared_ptr<const RobustnessResult> result);

    Mailbox m_mailbox; // before the pool, which waits for the workers first
    QThreadPool m_pool;
    std::shared_ptr<const RobustnessResult> m_result;
    std::optional<RobustnessRequest> m_running; ///< the request being computed
    std::optional<RobustnessRequest> m_pending; ///< the newest request, waiting
    unsigned m_threads = 1;
    int m_computations = 0;
    int m_stopped = 0;
    bool m_closing = false;
    std::atomic<int> m_workerNice{0};
    std::atomic<bool> m_superseded{false}; ///< a request waits: the running one ends early
};

} // namespace armtune::ui
