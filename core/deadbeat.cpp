#include "deadbeat.h"

#include "matrix2.h"

#include "number_format.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace armtune {

std::vector<double> singularPeriods(const LinearModel& model, double T, int count) {
    const double wd2 = model.C1 - 0.25 * model.D * model.D;
    std::vector<double> periods;
    if (!(wd2 > 0.0) || count <= 0) {
        return periods;
    }
    const double wd = std::sqrt(wd2);
    const double k0 = std::max(1.0, std::round(wd * T / kPi));
    for (double k = std::max(1.0, k0 - count); k <= k0 + count; k += 1.0) {
        periods.push_back(k * kPi / wd);
    }
    std::sort(periods.begin(), periods.end(),
              [T](double a, double b) { return std::abs(a - T) < std::abs(b - T); });
    periods.resize(std::min<std::size_t>(periods.size(), static_cast<std::size_t>(count)));
    std::sort(periods.begin(), periods.end());
    return periods;
}

DeadbeatDesign designDeadbeat(const LinearModel& model, const DiscreteModel& discrete,
                              double setpoint, double uss) {
    const double T = discrete.period;
    const Eigen::Matrix2d& G = discrete.G;
    const Eigen::Vector2d& H = discrete.H;
    Eigen::Matrix2d ctrb;
    ctrb << H, G * H;

    DeadbeatDesign d;
    d.controllability = std::abs(ctrb.determinant()) / (model.C2 * model.C2 * T * T * T);
    if (!(d.controllability >= kDeadbeatSingularTolerance)) {
        std::string msg = "the sampling period T = " + formatNumber(T) +
                          " s is singular: the sampled arm is not controllable there "
                          "(controllability " +
                          formatNumber(d.controllability, 3) + " < " +
                          formatNumber(kDeadbeatSingularTolerance, 3) + ")";
        const std::vector<double> near = singularPeriods(model, T, 2);
        if (!near.empty()) {
            msg += "; nearest singular periods:";
            for (std::size_t i = 0; i < near.size(); ++i) {
                msg += (i ? ", " : " ") + formatNumber(near[i]) + " s";
            }
        }
        throw std::runtime_error(msg);
    }
    d.conditionNumber = conditionNumber2(ctrb);

    if (model.D == 0.0) {
        const ZohFunctions f = zohFunctions(model.C1, T);
        d.K << (2.0 * f.c - 1.0) / (2.0 * model.C2 * f.Phi),
            (1.0 + 2.0 * f.c) / (2.0 * model.C2 * f.S);
    } else {
        d.K = Eigen::RowVector2d(0.0, 1.0) * ctrb.inverse() * G * G;
    }
    if (!d.K.allFinite()) {
        throw std::runtime_error("the gains are not finite at T = " + formatNumber(T) + " s");
    }
    d.holdingTorque = uss;
    d.feedForward = uss + d.K(0) * setpoint;
    const Eigen::Matrix2d closed = G - H * d.K;
    d.poles = eigenvalues2(closed);
    return d;
}

} // namespace armtune
