#pragma once

#include "design_input.h"

#include <Eigen/Core>

#include <string>
#include <vector>

/// @file
/// Gain schedules: both controllers' steady-state gains over a grid of operating points
/// theta_0 (and optionally sampling periods T), computed on all cores.

namespace armtune {

/// count evenly spaced values from `from` to `to` inclusive (count = 1: `from` only).
struct GridSpec {
    double from = 0.0;
    double to = 0.0;
    int count = 1;
    double at(int i) const { return count <= 1 ? from : from + (to - from) * i / (count - 1); }
};

/// Parses "FROM:TO:COUNT" (COUNT >= 1); throws std::invalid_argument naming the text.
GridSpec parseGrid(const std::string& text);

/// The gains at one grid point. A controller that cannot be designed has ok = false and the
/// reason in its error.
struct GainRow {
    double theta0 = 0.0;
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
};

/// The gains of one design (the deadbeat and the steady-state LQR only).
GainRow designGains(const DesignInput& input);

/// The largest grid sweepGains() computes.
inline constexpr double kMaxSweepPoints = 1e7;

/// Gains over theta0 x period (theta0 varying fastest), linearized at each theta0, the other
/// fields from `base`. Uses `threads` threads (0: all cores). Throws std::invalid_argument when
/// a grid is empty or leaves the valid range, or the grid has more than kMaxSweepPoints points.
std::vector<GainRow> sweepGains(const DesignInput& base, const GridSpec& theta0,
                                const GridSpec& period, unsigned threads = 0);

} // namespace armtune
