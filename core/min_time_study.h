#pragma once

#include "design_input.h"
#include "min_time.h"
#include "sweep.h"

#include <optional>
#include <string>
#include <vector>

/// @file
/// The minimum-time law for a whole design (docs/method.md section 10): the problem on the
/// design's sampled model from its initial state, the linear sequence and its refinement on
/// the nonlinear arm, and the move time against the torque limit. What `armtune-cli mintime`
/// and the window's Minimum time tab show.

namespace armtune {

/// The largest --umax FROM:TO:COUNT.
inline constexpr int kMaxMinTimeLimits = 10000;

/// The problem of `input` under the limit umax (N m): computeDesign(input)'s model, sampled
/// model and holding torque, the setpoint. Throws as computeDesign().
MinTimeProblem minTimeProblem(const DesignInput& input, double umax);

/// The initial state (theta(0), omega(0)) of the design's simulation.
Eigen::Vector2d minTimeStart(const DesignInput& input);

/// One design under one limit: the linear sequence, or why there is none; its refinement on
/// the nonlinear arm (the model's arm, input.arm, with input.simulation.substeps RK4 steps a
/// sample: the controller plans on what it knows) when asked.
struct MinTimeStudy {
    double umax = 0.0;          ///< N m
    double holdingTorque = 0.0; ///< u_ss, N m
    double period = 0.0;        ///< T, s
    std::optional<MinTimeSequence> linear;
    std::optional<MinTimeNonlinear> nonlinear;
    std::string error; ///< why the setpoint is unreachable (linear empty)
};

/// Solves `input` under umax. Throws std::invalid_argument for an invalid input or umax not
/// positive and finite; an unreachable setpoint is not an exception but `error`.
MinTimeStudy studyMinTime(const DesignInput& input, double umax, bool nonlinear = true);

/// One limit of a sweep: the move time there, linear and (when asked) nonlinear.
struct MinTimeLimitRow {
    double umax = 0.0;      ///< N m
    bool reachable = false; ///< a linear sequence exists
    int samples = 0;        ///< linear N (0 when unreachable)
    double time = 0.0;      ///< linear N T, s
    std::optional<int> nonlinearSamples;
    std::optional<double> nonlinearTime;
    bool nonlinearConverged = false;
    std::string message; ///< unreachable, or the refinement did not converge
};

/// studyMinTime() at each of `limits` (count in [1, kMaxMinTimeLimits], every value positive),
/// in order: the curve "which motor do I need for this move in this time". Throws
/// std::invalid_argument for a bad grid or input.
std::vector<MinTimeLimitRow> minTimeLimitSweep(const DesignInput& input, const GridSpec& limits,
                                               bool nonlinear = true);

} // namespace armtune
