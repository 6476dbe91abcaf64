#pragma once

#include "arm_model.h"
#include "discretization.h"

#include <Eigen/Core>

#include <array>
#include <complex>
#include <vector>

/// @file
/// The two-sample time-optimal (deadbeat) law of eq. (6)-(15), corrected as in docs/method.md
/// sections 2 and 3: u = R - K1 x1 - K2 x2 places both closed-loop poles at z = 0, so the
/// linear model reaches (theta_r, 0) at t = 2T from any initial state.

namespace armtune {

/// Below this controllability measure (see DeadbeatDesign::controllability) the sampling is
/// treated as singular: the gains would have lost more than about 7 of their 16 digits.
inline constexpr double kDeadbeatSingularTolerance = 1e-9;

/// A deadbeat design.
struct DeadbeatDesign {
    Eigen::RowVector2d K = Eigen::RowVector2d::Zero(); ///< (K1, K2) in N m/rad, N m s/rad.
    double feedForward = 0.0;   ///< R = u_ss + K1 theta_r in N m (eq. 14; eq. 15-a corrected).
    double holdingTorque = 0.0; ///< u_ss in N m, the torque fed forward at the target.
    std::array<std::complex<double>, 2> poles{}; ///< eigenvalues of G - H K (both 0 in exact
                                                 ///< arithmetic; ~1e-8 in floating point).
    /// |det [H, GH]| / (C2^2 T^3): 1 for a free mass (C1 = 0, no damping), 0 at singular
    /// sampling. The closed form is 2 |S Phi| / T^3.
    double controllability = 0.0;
    /// 2-norm condition number of [H, GH] (depends on the units of the state).
    double conditionNumber = 0.0;
};

/// Periods T_k = k pi / w_d (k = 1, 2, ...) at which the sampled arm is not controllable,
/// w_d = sqrt(C1 - D^2/4) the damped natural frequency (docs/method.md section 3, "Singular
/// sampling"). Returns the `count` periods nearest to T, ascending; empty when the linear
/// model has no oscillatory mode (C1 <= D^2/4).
std::vector<double> singularPeriods(const LinearModel& model, double T, int count = 2);

/// Designs the deadbeat law on the sampled model for setpoint theta_r (rad) with feed-forward
/// holding torque uss (N m). K = [0 1][H GH]^-1 G^2 (Ackermann); for zero damping the closed
/// forms K1 = (2c - 1)/(2 C2 Phi), K2 = (1 + 2c)/(2 C2 S) are used (docs/method.md section 3).
/// Throws std::runtime_error at singular sampling (controllability below
/// kDeadbeatSingularTolerance), naming the nearest singular periods.
DeadbeatDesign designDeadbeat(const LinearModel& model, const DiscreteModel& discrete,
                              double setpoint, double uss);

} // namespace armtune
