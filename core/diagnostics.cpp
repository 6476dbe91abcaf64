#include "diagnostics.h"

#include "accuracy.h"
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
    c.poleAccuracy = closedLoopPoleAccuracy(d.discrete, d.deadbeat.value->K,
                                            kDeadbeatGainUlps * kEps * c.condition);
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
    c.poleAccuracy = closedLoopPoleAccuracy(d.discrete, l.K, 0.0);
    return c;
}

/// "deadbeat: cond([H GH]) = ...: the gains keep only about 7.8 of 16 digits (...)", or "keep
/// no correct digits" where cond >= 1e15 leaves less than one.
std::string deadbeatWarning(const DeadbeatConditioning& c) {
    const double kept = 16.0 - digitsLost(c.condition);
    const std::string digits = kept >= 1.0 ? "only about " + formatNumber(kept, 2) + " of 16 digits"
                                           : std::string("no correct digits");
    const std::string cond = std::isfinite(c.condition)
                                 ? "cond([H GH]) = " + formatNumber(c.condition, 3)
                                 : "cond([H GH]) is " + formatCondition(c.condition, 3);
    return "deadbeat: " + cond + " (scaled state): the gains keep " + digits +
           " (two-step residual " + formatNumber(c.twoStepResidual, 2) +
           "); the sampling period is close to a singular one or very short";
}

/// "LQR: the Riccati solution P is accurate to about 2.3e-07 relative (...)", or "may have no
/// correct digits" where the estimate reaches 1 or the condition could not be estimated.
std::string lqrAccuracyWarning(const LqrConditioning& c) {
    const std::string residual = "residual " + formatNumber(c.residual, 2);
    const std::string why =
        std::isfinite(c.condition)
            ? residual + " x condition " + formatNumber(c.condition, 3)
            : residual + "; the condition number is " + formatCondition(c.condition, 3);
    const std::string accuracy =
        c.errorEstimate < 1.0
            ? "is accurate to about " + formatNumber(c.errorEstimate, 2) + " relative"
            : std::string("may have no correct digits");
    return "LQR: the Riccati solution P " + accuracy + " (" + why + ")";
}

} // namespace

Diagnostics diagnose(const DesignInput& in, const Design& d) {
    Diagnostics out;
    if (d.deadbeat.ok()) {
        out.deadbeat = deadbeatConditioning(d);
        if (digitsLost(out.deadbeat->condition) > kWarnDigitsLost) {
            out.warnings.push_back(deadbeatWarning(*out.deadbeat));
        }
    }
    if (d.lqr.ok()) {
        out.lqr = lqrConditioning(d);
        if (!(out.lqr->errorEstimate <= std::pow(10.0, kWarnDigitsLost - 16.0))) {
            out.warnings.push_back(lqrAccuracyWarning(*out.lqr));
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
