#include "augmented_design.h"

#include "augmented.h"

#include "lqr.h"
#include "margins.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>

#include <stdexcept>

namespace armtune {

namespace {

std::vector<std::complex<double>> eigenvalues(const Eigen::MatrixXd& M) {
    const Eigen::VectorXcd v = Eigen::EigenSolver<Eigen::MatrixXd>(M, false).eigenvalues();
    return {v.data(), v.data() + v.size()};
}

/// c of u = c - K z at the target: z = (theta_r, 0, u_ss ... u_ss) and u = u_ss.
double delayFeedForward(const Eigen::RowVectorXd& K, double setpoint, double uss) {
    return uss + K(0) * setpoint + uss * K.tail(K.size() - 2).sum();
}

/// The delay-augmented model of `model` sampled as `sampled` (delayAugmented()).
AugmentedModel delayModel(const LinearModel& model, const DiscreteModel& sampled, double delay) {
    return delayAugmented(delayedPlant(model, sampled, delay));
}

} // namespace

AugmentedDesign designDelayDeadbeat(const LinearModel& model, const DiscreteModel& sampled,
                                    double delay, double setpoint, double uss) {
    const AugmentedModel dm = delayModel(model, sampled, delay);
    const Eigen::Index n = dm.Phi.rows();
    // Ackermann: K = e_n' C^-1 Phi^n, C = [Gamma, Phi Gamma, ..., Phi^(n-1) Gamma].
    Eigen::MatrixXd C(n, n);
    C.col(0) = dm.Gamma;
    for (Eigen::Index j = 1; j < n; ++j) {
        C.col(j) = dm.Phi * C.col(j - 1);
    }
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(C);
    const Eigen::VectorXd s = svd.singularValues();
    const double condition = s(n - 1) > 0.0 ? s(0) / s(n - 1) : INFINITY;
    if (!(condition < 1e12)) {
        throw std::runtime_error("the delay-augmented sampled model is not controllable "
                                 "(cond of its controllability matrix " +
                                 std::to_string(condition) + ")");
    }
    Eigen::VectorXd last = Eigen::VectorXd::Zero(n);
    last(n - 1) = 1.0;
    Eigen::MatrixXd power = Eigen::MatrixXd::Identity(n, n);
    for (Eigen::Index j = 0; j < n; ++j) {
        power = dm.Phi * power;
    }
    const Eigen::VectorXd y = C.transpose().fullPivLu().solve(last);
    AugmentedDesign d;
    d.K = y.transpose() * power;
    d.memory = dm.delayStates;
    d.holdingTorque = uss;
    d.feedForward = delayFeedForward(d.K, setpoint, uss);
    d.poles = eigenvalues(dm.Phi - dm.Gamma * d.K);
    d.reachSamples = static_cast<int>(n);
    d.conditionNumber = condition;
    return d;
}

AugmentedDesign designDelayLqr(const LinearModel& model, const DiscreteModel& sampled, double delay,
                               double q1, double q2, double r, double setpoint, double uss) {
    const AugmentedModel dm = delayModel(model, sampled, delay);
    // Q weights the arm's state only (zero on the delayed torques).
    const DareSolutionN dare = solveDare(dm.Phi, dm.Gamma, augmentedWeights(dm, q1, q2, 0.0), r);
    AugmentedDesign d;
    d.K = dare.K;
    d.P = dare.P;
    d.residual = dare.residual;
    d.iterations = dare.iterations;
    d.memory = dm.delayStates;
    d.holdingTorque = uss;
    d.feedForward = delayFeedForward(d.K, setpoint, uss);
    d.poles = eigenvalues(dm.Phi - dm.Gamma * d.K);
    return d;
}

AugmentedDesign designLqi(const DiscreteModel& sampled, double q1, double q2, double qi, double r,
                          double setpoint, double uss) {
    if (!(std::isfinite(qi) && qi > 0.0)) {
        throw std::invalid_argument("the integral weight qi must be positive (got " +
                                    std::to_string(qi) + ")");
    }
    AugmentedModel arm; // the sampled arm, then z(k+1) = z(k) + T (theta(k) - theta_r)
    arm.Phi = sampled.G;
    arm.Gamma = sampled.H;
    arm.period = sampled.period;
    const AugmentedModel a = integralAugmented(arm);
    const DareSolutionN dare = solveDare(a.Phi, a.Gamma, augmentedWeights(a, q1, q2, qi), r);
    AugmentedDesign d;
    d.K = dare.K;
    d.P = dare.P;
    d.residual = dare.residual;
    d.iterations = dare.iterations;
    d.memory = 1;
    d.holdingTorque = uss;
    d.feedForward = uss + d.K(0) * setpoint;
    d.poles = eigenvalues(a.Phi - a.Gamma * d.K);
    return d;
}

} // namespace armtune
