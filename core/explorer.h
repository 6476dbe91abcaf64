#pragma once

#include "design_input.h"
#include "simulation.h"
#include "sweep.h"

#include <atomic>
#include <optional>
#include <string>
#include <vector>

/// @file
/// The trade-off explorer (docs/method.md section 12.4): the LQR (or the LQI) designed at every
/// point of a grid of R, q1 and the period, each with its settling time, peak torque and delay
/// margin, whether it meets the design's requirements, and the Pareto front of settling time
/// against peak torque.

namespace armtune {

struct ExploreSpec {
    GridSpec r{1.0, 1.0, 1};
    GridSpec q1{4.0, 4.0, 1};
    GridSpec period{0.1, 0.1, 1};
    Controller controller = Controller::Lqr; ///< lqr or lqi
    Plant plant = Plant::Nonlinear;
    /// Whether the grids of R and q1 are spaced on a log scale (a weight's natural one).
    bool logarithmic = true;
};

/// The grid's point `i` on a log scale from `from` to `to` (both > 0), or linear.
double gridValue(const GridSpec& g, int i, bool logarithmic);

/// One design of the grid.
struct ExplorePoint {
    double r = 1.0, q1 = 4.0, period = 0.1;
    bool designed = false;              ///< the controller could be designed and simulated
    std::string error;                  ///< why not
    std::optional<double> settlingTime; ///< s; empty: never settles
    double peakTorque = 0.0;            ///< N m
    std::optional<double> delayMargin;  ///< s; empty: none (unstable loop, or infinite)
    bool delayMarginInfinite = false;   ///< no crossover: nothing limits the delay
    double cost = 0.0;                  ///< J of eq. (17) with the point's own weights
    bool meets = false;                 ///< every enabled requirement holds (none: true)
    bool pareto = false;                ///< on the front of settling time vs peak torque
};

/// Throws std::invalid_argument naming the grid when a value leaves its field's range (R, q1
/// and the period of the field table; a log grid needs positive ends) or the grid has more
/// than kMaxExplorePoints points.
inline constexpr double kMaxExplorePoints = 1e6;
void checkExplore(const DesignInput& input, const ExploreSpec& spec);

/// Every grid point (R fastest, then q1, then the period) on `threads` threads (0: all cores).
/// Robust requirements are checked over the box (boxPoints()) at every point. Throws
/// std::invalid_argument (checkExplore()), StudyStopped when `stop` was raised.
std::vector<ExplorePoint> explore(const DesignInput& input, const ExploreSpec& spec,
                                  unsigned threads = 0, const std::atomic<bool>* stop = nullptr);

/// Marks the Pareto front of the points that settle: those no other settling point dominates
/// (no larger settling time and peak torque, one of them smaller). Sorts a copy of the
/// indices: O(n log n).
void markPareto(std::vector<ExplorePoint>& points);

} // namespace armtune
