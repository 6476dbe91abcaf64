#pragma once

#include "design_input.h"

#include <Eigen/Core>

#include <cmath>

/// @file
/// The one-link arm of eq. (1) and its linearization about an operating point (eq. 3,
/// generalized as in docs/method.md section 3).

namespace armtune {

inline constexpr double kPi = 3.141592653589793238462643383279502884;

/// C2 = 1/J, the inverse inertia about the pivot, J = (m/3 + m_p) l^2: 3/((m + 3 m_p) l^2) in
/// 1/(kg m^2) (docs/method.md section 6.1). With m_p = 0 exactly the paper's 3/(m l^2).
inline double inverseInertia(const ArmParameters& arm) {
    return 3.0 / ((arm.mass + 3.0 * arm.payload) * arm.length * arm.length);
}

/// a = (m/2 + m_p) g l / J = (3g/(2l)) (m + 2 m_p)/(m + 3 m_p) in 1/s^2, so that the gravity
/// term of theta'' is -a sin(theta). With m_p = 0 exactly the paper's 3g/(2l).
inline double gravityCoefficient(const ArmParameters& arm) {
    return 1.5 * arm.gravity / arm.length *
           ((arm.mass + 2.0 * arm.payload) / (arm.mass + 3.0 * arm.payload));
}

/// theta'' = C2 u - a sin(theta) - C2 b theta' (eq. 1 with the payload).
/// Returns theta'' in rad/s^2 for angle theta (rad), velocity omega (rad/s), torque u (N m).
inline double armAcceleration(const ArmParameters& arm, double theta, double omega, double u) {
    return inverseInertia(arm) * (u - arm.damping * omega) -
           gravityCoefficient(arm) * std::sin(theta);
}

/// The torque that holds the real (nonlinear) arm at rest at theta:
/// (m/2 + m_p) g l sin(theta), N m.
inline double gravityTorque(const ArmParameters& arm, double theta) {
    return (0.5 * arm.mass + arm.payload) * arm.gravity * arm.length * std::sin(theta);
}

/// The arm linearized about theta_0 in deviations delta = theta - theta_0, v = u - u_0:
///   delta'' = -C1 delta - D delta' + C2 v,
/// so that x' = A x + B v with A = [[0, 1], [-C1, -D]], B = [0; C2].
struct LinearModel {
    double C1 = 0.0;     ///< a cos(theta_0) in 1/s^2; positive below horizontal, negative above.
    double C2 = 0.0;     ///< 1/J = 3/((m + 3 m_p) l^2) in 1/(kg m^2).
    double D = 0.0;      ///< C2 b in 1/s, the damping term.
    double theta0 = 0.0; ///< operating point theta_0 in rad.
    double u0 = 0.0;     ///< equilibrium torque (m/2 + m_p) g l sin(theta_0) in N m.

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
/// not positive and finite, or gravity, damping or payload is negative or not finite.
LinearModel linearize(const ArmParameters& arm, double theta0);

/// The steady-state torque fed forward for setpoint theta_r (docs/method.md section 3):
/// u_0 + (C1/C2)(theta_r - theta_0) for HoldingTorque::LinearModel, (m/2 + m_p) g l
/// sin(theta_r) for HoldingTorque::RealArm. N m.
double holdingTorque(const ArmParameters& arm, const LinearModel& model, double setpoint,
                     HoldingTorque kind);

} // namespace armtune
