#pragma once

#include "arm_model.h"
#include "discretization.h"

#include <Eigen/Core>

#include <complex>
#include <vector>

/// @file
/// The laws designed on augmented sampled models (augmented.h) (docs/method.md section 11): the
/// deadbeat and the LQR that compensate a computation delay (the state carries the torques still on
/// their way) and the LQR with integral action (the state carries the integral of the angle error).

namespace armtune {

/// A law u(k) = c - K z(k) on an augmented state z = [theta, omega, xi_1 ... xi_p]: the
/// delayed torques u(k-1) ... u(k-p) for delay compensation, the integral of the angle error
/// for the LQI.
struct AugmentedDesign {
    Eigen::RowVectorXd K; ///< [K1, K2, K_xi...]: N m/rad, N m s/rad, then per state
    /// c in N m: holds (theta_r, 0) with u = u_ss; for the LQI (in a Design), the constant of
    /// its reference loop, the LQR's u_ff, which is what its law feeds forward.
    double feedForward = 0.0;
    double holdingTorque = 0.0;              ///< u_ss in N m
    int memory = 0;                          ///< p, the augmented states beyond (theta, omega)
    std::vector<std::complex<double>> poles; ///< eigenvalues of Phi - Gamma K
    /// The LQR's: the DARE's solution, its relative residual and iterations (empty for the
    /// deadbeat).
    Eigen::MatrixXd P;
    double residual = 0.0;
    int iterations = 0;
    /// The deadbeat's: the samples to the setpoint at rest on the delayed linear model, 2 + p,
    /// and the 2-norm condition number of its controllability matrix.
    int reachSamples = 0;
    double conditionNumber = 0.0;

    /// The gain on (theta, omega).
    Eigen::RowVector2d stateGain() const { return K.head<2>(); }
};

/// The deadbeat law on the delay-augmented model: all 2 + p closed-loop poles at z = 0
/// (Ackermann), so the delayed linear model reaches (theta_r, 0) at rest in 2 + p samples and
/// stays. Throws std::runtime_error when the augmented model is not controllable.
AugmentedDesign designDelayDeadbeat(const LinearModel& model, const DiscreteModel& sampled,
                                    double delay, double setpoint, double uss);

/// The LQR on the delay-augmented model, Q = diag(q1, q2, 0, ..., 0): Q weights the arm's
/// state only. Throws as solveDare().
AugmentedDesign designDelayLqr(const LinearModel& model, const DiscreteModel& sampled, double delay,
                               double q1, double q2, double r, double setpoint, double uss);

/// The LQR with integral action: the state [x - x_r, z] with z(k+1) = z(k) + T (theta(k) -
/// theta_r) (rad s), Q = diag(q1, q2, qi), on integralAugmented()'s model. Its feedForward here
/// is u_ss + K1 theta_r; computeDesign() replaces it with the LQR's u_ff, which the law's
/// reference loop feeds forward (docs/method.md section 11.2). Throws as solveDare().
AugmentedDesign designLqi(const DiscreteModel& sampled, double q1, double q2, double qi, double r,
                          double setpoint, double uss);

} // namespace armtune
