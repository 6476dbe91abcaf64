#pragma once

#include "design_input.h"
#include "requirements_check.h"
#include "simulation.h"

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

/// @file
/// The tuner (docs/method.md section 12.3): a search over some of a design's fields (the LQR
/// weights, the sampling period) for one that meets every requirement and minimizes an
/// objective. NLopt's controlled random search (GN_CRS2_LM, seeded) over the whole ranges, then
/// its subplex (LN_SBPLX) from the best point; the requirements enter as a penalty.

namespace armtune {

enum class TuneObjective {
    Cost,       ///< J of eq. (17) with the starting design's Q and R, times T / T_start
    Settling,   ///< the settling time
    PeakTorque, ///< max |u|
};

template <> struct EnumNames<TuneObjective> {
    static constexpr std::array<const char*, 3> names{"cost", "settling", "peak-torque"};
};

/// One field the tuner varies, within [low, high], on a log scale for the weights.
struct TuneVariable {
    std::string key; ///< the field table's key: "q1", "q2", "r", "period", "controllers.qi"
    double low = 0.0, high = 0.0;
    bool logarithmic = true;
};

/// Parses "q1,q2,r,period" (each name optionally with its range, "r:0.01:10"; the names q1,
/// q2, r, qi, period) for tuning `controller` from `start`. The default ranges: a weight from
/// a thousandth to a thousand times its starting value, the period from T/5 to 2 T, each
/// within the field's range. Throws std::invalid_argument naming the bad part (an unknown name,
/// a repeated one, a weight the controller does not have, a range outside the field's).
std::vector<TuneVariable> parseTuneVariables(const std::string& text, const DesignInput& start,
                                             Controller controller);

/// The largest time budget a tune takes (a day), s.
inline constexpr double kMaxTuneSeconds = 86400.0;

struct TuneSpec {
    Controller controller = Controller::Lqr; ///< lqr, lqi or deadbeat
    Plant plant = Plant::Nonlinear;
    std::vector<TuneVariable> vary;
    TuneObjective objective = TuneObjective::Cost;
    std::uint64_t seed = 1;
    int globalEvaluations = 1500; ///< of the random search
    int localEvaluations = 500;   ///< of the subplex polish
    /// The time budget of both searches together, s (NLopt's maxtime; README, "Solver
    /// budgets"): a guard for designs whose every simulation is long (2000 evaluations of a
    /// response of 10^5 samples take minutes). The same start, spec and seed give the same
    /// result unless it is reached; then TuneResult::message says so. In (0, kMaxTuneSeconds].
    double maxSeconds = 300.0;
};

struct TuneResult {
    /// The best design found: the start with the varied fields set (and the LQI's switch on
    /// for the LQI). The feasible one of least objective, or when none was feasible the one of
    /// least total violation (the closest).
    DesignInput input;
    std::vector<RequirementResult> results; ///< its requirements' verdicts
    bool feasible = false;
    double objective = 0.0; ///< its objective, in the objective's unit
    int evaluations = 0;    ///< designs evaluated
    /// Empty, or why the search ended before its evaluations were used ("the tuner stopped at
    /// its time budget of 300 s after 812 of 2000 evaluations; ...").
    std::string message;
};

/// Called after each evaluation with the count so far and the budget.
using TuneProgress = std::function<void(int evaluations, int budget)>;

/// Tunes `start` to its requirements (the enabled ones). Throws std::invalid_argument when
/// `start` is invalid, has no enabled requirement, the controller is not one the tuner
/// designs, nothing is varied or the time budget is outside (0, kMaxTuneSeconds]; StudyStopped
/// (robustness.h) when `stop` became true. The same start, spec and seed give the same result
/// unless the time budget ends the search (TuneResult::message).
TuneResult tune(const DesignInput& start, const TuneSpec& spec, const TuneProgress& progress = {},
                const std::atomic<bool>* stop = nullptr);

/// The objective's value for one response (the unit of the objective); `metrics`, when given, are
/// those of `result`.
double tuneObjective(TuneObjective objective, const SimulationResult& result,
                     const DesignInput& input, const DesignInput& start, double holdingTorque,
                     const ResponseMetrics* metrics = nullptr);

} // namespace armtune
