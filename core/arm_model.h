#pragma once

#include "design_input.h"

#include <Eigen/Core>

#include <cmath>

/// @file
/// The one-link arm of eq. (1) and its linearization about an operating point (eq. 3,
/// generalized as in docs/method.md section 3).

namespace armtune {

inline constexpr double kPi = 3.141592653589793238462643383279502884;

/// theta'' = C2 u - a sin(theta) - C2 b theta', with a = 3g/(2l) and C2 = 3/(m l^2).
/// Returns theta'' in rad/s^2 for angle theta (rad), velocity omega (rad/s), torque u (N m).
inline double armAcceleration(const ArmParameters& arm, double theta, double omega, double u) {
    const double c2 = 3.0 / (arm.mass * arm.length * arm.length);
    const double a = 1.5 * arm.gravity / arm.length;
    return c2 * (u - arm.damping * omega) - a * std::sin(theta);
}

/// The torque that holds the real (nonlinear) arm at rest at theta: (1/2) m g l sin(theta), N m.
inline double gravityTorque(const ArmParameters& arm, double theta) {
    return 0.5 * arm.mass * arm.gravity * arm.length * std::sin(theta);
}

/// The arm linearized about theta_0 in deviations delta = theta - theta_0, v = u - u_0:
///   delta'' = -C1 delta - D delta' + C2 v,
/// so that x' = A x + B v with A = [[0, 1], [-C1, -D]], B = [0; C2].
struct LinearModel {
    double C1 = 0.0;     ///< a cos(theta_0) in 1/s^2; positive below horizontal, negative above.
    double C2 = 0.0;     ///< 3/(m l^2) in 1/(kg m^2).
    double D = 0.0;      ///< C2 b in 1/s, the damping term.
    double theta0 = 0.0; ///< operating point theta_0 in rad.
    double u0 = 0.0;     ///< equilibrium torque (1/2) m g l sin(theta_0) in N m.

    Eigen::Matrix2d A() const {
        Eigen::Matrix2d a;
        a << 0.0, 1.0, -C1, -D;
        return a;
    }
    Eigen::Vector2d B() const { return {0.0, C2}; }

    bool operator==(const LinearModel& o) const {
        return C1 == o.C1 && C2 == o.C2 && D == o.D && theta0 == o.theta0 && u0 == o.u0;
    }
};

/// Linearizes eq. (1) about theta0 (rad). Throws std::invalid_argument when mass or length is
/// not positive and finite, or gravity or damping is negative or not finite.
LinearModel linearize(const ArmParameters& arm, double theta0);

/// The steady-state torque fed forward for setpoint theta_r (docs/method.md section 3):
/// u_0 + (C1/C2)(theta_r - theta_0) for HoldingTorque::LinearModel, (1/2) m g l sin(theta_r)
/// for HoldingTorque::RealArm. N m.
double holdingTorque(const ArmParameters& arm, const LinearModel& model, double setpoint,
                     HoldingTorque kind);

} // namespace armtune
