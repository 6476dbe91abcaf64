#pragma once

#include "design_input.h"

#include <Eigen/Core>

#include <vector>

/// @file
/// Gain scheduling for large moves (docs/method.md section 11): the steady-state LQR's gains
/// and feed-forward designed at operating points from the initial angle to the setpoint
/// (the gain sweep's designs), interpolated at the measured angle at every sample.

namespace armtune {

struct GainSchedule {
    std::vector<double> angles;            ///< theta_0 of each point, from theta(0) to theta_r
    std::vector<Eigen::RowVector2d> gains; ///< the LQR's K linearized there
    std::vector<double> feedForward;       ///< its u_ff = u_ss + K1 theta_r there, N m
    std::vector<double> holdingTorque;     ///< its u_ss there, N m

    /// K and u_ff at the angle theta: linear between the two points around it, the end
    /// point's beyond the ends. Equal points give that point's values exactly.
    void at(double theta, Eigen::RowVector2d& K, double& uff) const;
};

/// The schedule of `in` (in.controllers.schedulePoints points from in.simulation.initialAngle
/// to in.setpoint, each linearized at its angle with in's other fields). Throws
/// std::runtime_error naming the angle when the LQR cannot be designed at a point.
GainSchedule designSchedule(const DesignInput& in);

} // namespace armtune
