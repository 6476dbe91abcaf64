#pragma once

#include "design.h"
#include "margins.h"
#include "simulation.h"
#include "sweep.h"

#include <atomic>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <vector>

/// @file
/// How far a design can be pushed (docs/method.md section 9): the responses of the deadbeat
/// and the LQR, designed once on the model, on real arms that differ from it. A mismatch map
/// over a grid of mass and length ratios (or mass ratio and delay), and a Monte Carlo draw of
/// real arms. On the nonlinear plant the real arm is integrated; on the linear plant it is the
/// real arm's own linearization at the model's operating point, sampled exactly.

namespace armtune {

/// One real arm and one controller: its response's verdict and metrics.
struct RobustnessRow {
    double massRatio = 1.0;   ///< the real arm's m / the model's
    double lengthRatio = 1.0; ///< the real arm's l / the model's
    double payloadRatio = 1.0;
    double friction = 0.0; ///< N m
    double delay = 0.0;    ///< s
    Controller controller = Controller::Deadbeat;
    /// The response did not diverge and, after the last disturbance, came to rest (its
    /// steady-state error exists; it may rest off target).
    bool stable = false;
    std::optional<double> settlingTime, overshoot;
    double peakTorque = 0.0, cost = 0.0;
    /// The margins of the real arm's loop (its linearization with the model's gain); empty
    /// when that loop is unstable.
    std::optional<double> gainMargin, phaseMargin, delayMargin;
};

/// What a study throws when its `stop` flag was raised before it ended (the window's newer
/// request): nothing of it is returned.
struct StudyStopped : std::runtime_error {
    StudyStopped() : std::runtime_error("robustness: the study was stopped") {}
};

/// The second axis of a mismatch map.
enum class SecondAxis { LengthRatio, Delay };

/// Rows for every grid point (mass ratio fastest) and each of the deadbeat and the LQR that
/// could be designed, on `threads` threads (0 = all cores); without `margins` the rows' margins
/// are left empty (the window's map draws none; they are a third of the cost). Throws
/// std::invalid_argument naming the axis when a ratio leaves the field's range or a delay
/// leaves [0, 3T]; StudyStopped when `stop` became true on the way.
std::vector<RobustnessRow> mismatchMap(const DesignInput& input, const GridSpec& massRatio,
                                       const GridSpec& second, SecondAxis axis, Plant plant,
                                       unsigned threads = 0, bool margins = true,
                                       const std::atomic<bool>* stop = nullptr);

/// A Monte Carlo study: `count` real arms with mass, length and payload drawn uniformly
/// within +-spread of the model's (relative), friction uniformly in [0, F] and delay in
/// [0, tau] of `input` (std::mt19937_64 from `seed`).
struct MonteCarloSummary {
    int arms = 0;
    double fractionStable = 0.0; ///< per controller below
    /// Over the stable arms that settled into the band around theta_r, s.
    std::optional<double> medianSettlingTime, p95SettlingTime;
    double medianPeakTorque = 0.0, p95PeakTorque = 0.0; ///< N m
    std::optional<double> worstGainMargin, worstPhaseMargin, worstDelayMargin;
};

struct MonteCarloResult {
    std::vector<RobustnessRow> rows;
    std::optional<MonteCarloSummary> deadbeat, lqr;
};

struct RobustnessBand;

/// When `band` is given it receives the envelope of theta over the same responses
/// (robustness_band.h): the arms are simulated once for both. StudyStopped as mismatchMap().
MonteCarloResult monteCarlo(const DesignInput& input, int count, double spread, std::uint64_t seed,
                            Plant plant, unsigned threads = 0, RobustnessBand* band = nullptr,
                            const std::atomic<bool>* stop = nullptr);

} // namespace armtune
