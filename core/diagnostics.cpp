#include "diagnostics.h"

#include "arm_model.h"
#include "matrix2.h"
#include "number_format.h"

#include <Eigen/LU>

#include <cmath>
#include <limits>

namespace armtune {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

double digitsLost(double condition) { return condition > 1.0 ? std::log10(condition) : 0.0; }

DeadbeatConditioning deadbeatConditioning(const Design& d) {
    // x~ = S x with S = diag(1, T): G~ = S G S^-1, H~ = S H (docs/method.md's state (theta,
    // omega) has velocity in rad/s, whose size depends on T; T omega is an angle too).
    const double T = d.discrete.period;
    const Eigen::Matrix2d S = Eigen::Vector2d(1.0, T).asDiagonal();
    const Eigen::Matrix2d Si = Eigen::Vector2d(1.0, 1.0 / T).asDiagonal();
    const Eigen::Matrix2d G = S * d.discrete.G * Si;
    const Eigen::Vector2d H = S * d.discrete.H;
    const Eigen::RowVector2d K = d.deadbeat.value->K * Si;
    Eigen::Matrix2d ctrb;
    ctrb << H, G * H;
    DeadbeatConditioning c;
    c.condition = conditionNumber2(ctrb);
    const Eigen::Matrix2d HK = H * K;
    const Eigen::Matrix2d closed = G - HK;
    const double scale = G.norm() + HK.norm();
    c.twoStepResidual = scale > 0.0 ? (closed * closed).norm() / (scale * scale) : 0.0;
    return c;
}

LqrConditioning lqrConditioning(const Design& d) {
    const LqrDesign& l = *d.lqr.value;
    const Eigen::Matrix2d Ac = d.discrete.G - d.discrete.H * l.K;
    LqrConditioning c;
    c.residual = l.residual;
    const Eigen::FullPivLU<Eigen::Matrix4d> lu(steinOperator(Ac));
    c.condition = lu.isInvertible() ? lu.inverse().norm() : std::numeric_limits<double>::infinity();
    c.errorEstimate = c.condition * std::max(c.residual, kEps);
    c.stabilityMargin = 1.0 - spectralRadius2(Ac);
    return c;
}

} // namespace

Diagnostics diagnose(const DesignInput& in, const Design& d) {
    Diagnostics out;
    if (d.deadbeat.ok()) {
        out.deadbeat = deadbeatConditioning(d);
        const double lost = digitsLost(out.deadbeat->condition);
        if (lost > kWarnDigitsLost) {
            out.warnings.push_back(
                "deadbeat: cond([H GH]) = " + formatNumber(out.deadbeat->condition, 3) +
                " (scaled state): the gains keep only about " + formatNumber(16.0 - lost, 2) +
                " of 16 digits (two-step residual " +
                formatNumber(out.deadbeat->twoStepResidual, 2) +
                "); the sampling period is close to a singular one or very short");
        }
    }
    if (d.lqr.ok()) {
        out.lqr = lqrConditioning(d);
        if (out.lqr->errorEstimate > std::pow(10.0, kWarnDigitsLost - 16.0)) {
            out.warnings.push_back("LQR: the Riccati solution P is accurate to about " +
                                   formatNumber(out.lqr->errorEstimate, 2) +
                                   " relative (residual " + formatNumber(out.lqr->residual, 2) +
                                   " x condition " + formatNumber(out.lqr->condition, 3) + ")");
        }
        if (out.lqr->stabilityMargin < kWarnStabilityMargin) {
            out.warnings.push_back(
                "LQR: a closed-loop pole is at |z| = " +
                formatNumber(1.0 - out.lqr->stabilityMargin, 12) + ", within " +
                formatNumber(kWarnStabilityMargin) +
                " of the unit circle: the loop is barely stable (the weights or the period "
                "leave a mode almost uncontrolled)");
        }
    }
    if (in.simulation.limitTorque) {
        const double hold = std::abs(gravityTorque(in.arm, in.setpoint));
        if (in.simulation.maxTorque < hold) {
            out.warnings.push_back(
                "torque limit: u_max = " + formatNumber(in.simulation.maxTorque) +
                " N m is below the " + formatNumber(hold, 6) +
                " N m that holds the arm at the setpoint: no controller can "
                "hold it there, the arm falls back");
        }
    }
    return out;
}

} // namespace armtune
