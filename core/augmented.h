#pragma once

#include <Eigen/Core>

/// @file
/// Sampled models augmented with the controller's own states, and the dynamic state-feedback
/// laws designed on them (docs/method.md section 8.4): delay compensation (the state carries
/// the torques still on their way to the arm) and integral action (it carries the integral of
/// the angle error).

namespace armtune {

/// z(k+1) = Phi z(k) + Gamma u(k) with z = [x(k); u(k-1); ...; u(k-p); xi(k)]: the arm's
/// state x = (theta - theta0, omega), then the p delayed torques (delayStates), then the
/// integrator (integratorStates, 0 or 1). Built by delayAugmented() (margins.h) and
/// integralAugmented().
struct AugmentedModel {
    Eigen::MatrixXd Phi;   ///< (2 + p + i) square
    Eigen::VectorXd Gamma; ///< 2 + p + i
    int delayStates = 0;   ///< p = ceil(delay / T): 0 without delay
    int integratorStates = 0;
    double period = 0.0; ///< T in s
    int size() const { return static_cast<int>(Phi.rows()); }
};

/// `model` with the integrator xi(k+1) = xi(k) + T (theta(k) - theta_r) appended as the last
/// state, T = model.period (for the loop only its part Phi(last, 0) = T matters; designLqi
/// designs on it). std::invalid_argument when `model` has one already, is not at least 2 x 2
/// or its period is not positive.
AugmentedModel integralAugmented(const AugmentedModel& model);

/// Q = diag(q1, q2, 0 ... 0[, qi]) for `model`: the arm's angle and velocity, none on the
/// delayed torques (their modes are at z = 0, so the pair stays detectable), qi on the
/// integrator when it has one. std::invalid_argument unless every weight is finite and >= 0.
Eigen::MatrixXd augmentedWeights(const AugmentedModel& model, double q1, double q2,
                                 double qi = 0.0);

/// A state-feedback law with a state of its own, xi (n_c = 0 ... kMaxLawStates):
///   u(k) = -Kx x(k) - Kc xi(k),   xi(k+1) = Ac xi(k) + Bx x(k) + Bu u(k).
/// With n_c = 0 it is the constant gain u = -Kx x.
struct DynamicLaw {
    Eigen::RowVector2d Kx = Eigen::RowVector2d::Zero();
    Eigen::RowVectorXd Kc; ///< 1 x n_c
    Eigen::MatrixXd Ac;    ///< n_c x n_c
    Eigen::MatrixXd Bx;    ///< n_c x 2
    Eigen::VectorXd Bu;    ///< n_c
    int states() const { return static_cast<int>(Kc.size()); }
};

/// The most states a DynamicLaw may have (4 delayed torques and an integrator, and one more).
inline constexpr int kMaxLawStates = 6;

/// std::invalid_argument naming the member and the size expected when `law`'s sizes do not
/// agree (or n_c > kMaxLawStates) or an entry is not finite.
void requireLaw(const DynamicLaw& law);

/// The constant gain u = -K x as a law (n_c = 0).
DynamicLaw staticLaw(const Eigen::RowVector2d& K);

/// The law of a gain K (1 x n, u = -K z) designed on an augmented model: Kx = K(0:2),
/// Kc = K(2:n), and the controller's states are the model's own rows: Ac, Bx and Bu are the
/// bottom-right, bottom-left (n_c x 2) and bottom parts of Phi and Gamma. Exact for the delay
/// line and the integrator, whose rows depend on x, themselves and u alone.
DynamicLaw augmentedLaw(const AugmentedModel& model, const Eigen::RowVectorXd& K);

/// Delay compensation from K_aug (1 x (2 + p), p = 1 ... 4 on the state of delayAugmented()):
/// xi = the law's own past commands [u(k-1) ... u(k-p)], Ac the shift (ones below the
/// diagonal), Bx = 0, Bu = e1, Kc = K_aug(2:).
DynamicLaw delayCompensationLaw(const Eigen::RowVectorXd& Kaug);

/// The LQI from K_aug (1 x 3, on [x; xi]): xi the integral of the angle error over the period
/// T (s, > 0), Ac = 1, Bx = [T 0], Bu = 0, Kc = K_aug(2): the law of integralAugmented().
DynamicLaw integralLaw(const Eigen::RowVectorXd& Kaug, double period);

} // namespace armtune
