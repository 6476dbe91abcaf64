#pragma once

#include "design_input.h"

#include <Eigen/Core>

#include <functional>
#include <string>
#include <vector>

/// @file
/// Gain schedules: both controllers' steady-state gains over a grid of operating points
/// theta_0 (and optionally sampling periods T), computed on all cores.

namespace armtune {

/// The largest grid sweepGains() computes.
inline constexpr double kMaxSweepPoints = 1e7;

/// count evenly spaced values from `from` to `to` inclusive (count = 1: `from` only, which
/// parseGrid() accepts only with from = to). The last value is `to` exactly.
struct GridSpec {
    double from = 0.0;
    double to = 0.0;
    int count = 1;
    double at(int i) const {
        if (count <= 1 || i == 0) {
            return from;
        }
        return i == count - 1 ? to : from + (to - from) * i / (count - 1);
    }
};

/// Parses "FROM:TO:COUNT": COUNT a whole number in [1, kMaxSweepPoints], and FROM = TO when
/// COUNT is 1 (0:1:1 would leave TO out). Throws std::invalid_argument saying which part is
/// wrong.
GridSpec parseGrid(const std::string& text);

/// The gains at one grid point. A controller that cannot be designed has ok = false and the
/// reason in its error.
struct GainRow {
    double theta0 = 0.0;
    double setpoint = 0.0; ///< theta_r, rad
    double period = 0.0;
    double C1 = 0.0;
    double holdingTorque = 0.0;
    bool deadbeatOk = false;
    Eigen::RowVector2d deadbeatK = Eigen::RowVector2d::Zero();
    double deadbeatFeedForward = 0.0;
    std::string deadbeatError;
    bool lqrOk = false;
    Eigen::RowVector2d lqrK = Eigen::RowVector2d::Zero();
    double lqrFeedForward = 0.0;
    double lqrResidual = 0.0;
    std::string lqrError;
    /// cond([H GH]) in the scaled state (Diagnostics): about log10 of it digits are lost in
    /// the deadbeat's gains; NaN when the deadbeat failed.
    double deadbeatCondition = 0.0;
    /// 1 - the spectral radius of the LQR's closed loop (NaN when the LQR failed).
    double lqrStabilityMargin = 0.0;
    /// The design's warnings at this point (diagnose(): lost digits, a barely stable loop, a
    /// torque limit below the holding torque), as `design` prints them.
    std::vector<std::string> warnings;
};

/// The gains of one design (the deadbeat and the steady-state LQR only).
GainRow designGains(const DesignInput& input);

/// A sweep: the grids and whether each point's setpoint is its operating point.
struct SweepSpec {
    GridSpec theta0;
    GridSpec period;
    /// true: theta_r = theta_0 at every point (a gain schedule: each design holds the arm
    /// where it is linearized); false: theta_r stays the base design's setpoint.
    bool setpointFollows = false;
};

/// Checks a sweep before it runs; throws std::invalid_argument when a grid is empty or leaves
/// the valid range, the grid has more than kMaxSweepPoints points, or the base design with
/// those values is invalid.
void checkSweep(const DesignInput& base, const SweepSpec& spec);

/// Gains over theta0 x period (theta0 varying fastest), linearized at each theta0, the other
/// fields from `base`, streamed: the points are computed in blocks of `blockRows` on
/// `threads` threads (0: all cores); `format` turns each row (and its index in the grid) into
/// text, on the worker threads, and `write` receives the blocks' text in grid order on the
/// calling thread, while the next block is computed. Memory stays bounded by two blocks
/// whatever the grid. Throws what checkSweep() throws, before anything is written, and
/// passes on what `write` throws (the sweep then stops).
void streamSweep(const DesignInput& base, const SweepSpec& spec, unsigned threads,
                 const std::function<std::string(const GainRow&, std::size_t)>& format,
                 const std::function<void(const std::string&)>& write,
                 std::size_t blockRows = 8192);

/// The whole sweep as rows in memory (the window's gain schedule; small grids);
/// setpointFollows as in SweepSpec.
std::vector<GainRow> sweepGains(const DesignInput& base, const GridSpec& theta0,
                                const GridSpec& period, unsigned threads = 0,
                                bool setpointFollows = false);

} // namespace armtune
