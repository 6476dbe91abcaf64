#include "discretization.h"

#include "number_format.h"

#include <unsupported/Eigen/MatrixFunctions>

#include <cmath>
#include <stdexcept>
#include <string>

namespace armtune {

namespace {

void requirePeriod(const char* function, double T) {
    if (!(std::isfinite(T) && T > 0.0)) {
        throw std::invalid_argument(std::string(function) +
                                    ": period T must be positive and finite (got " +
                                    formatNumber(T) + ")");
    }
}

void requireFinite(const char* function, const DiscreteModel& d) {
    if (!d.G.allFinite() || !d.H.allFinite()) {
        throw std::runtime_error(std::string(function) + ": the sampled model overflows (T = " +
                                 formatNumber(d.period) + " s is too long for this arm)");
    }
}

} // namespace

ZohFunctions zohFunctions(double C1, double T) {
    const double x = C1 * T * T;
    ZohFunctions f;
    if (std::abs(x) < 1e-4) {
        // Taylor series in x = C1 T^2; the first omitted term is below 1e-20 relative.
        f.c = 1.0 + x * (-1.0 / 2 + x * (1.0 / 24 + x * (-1.0 / 720)));
        f.S = T * (1.0 + x * (-1.0 / 6 + x * (1.0 / 120 + x * (-1.0 / 5040))));
        f.Phi = T * T * (1.0 / 2 + x * (-1.0 / 24 + x * (1.0 / 720 + x * (-1.0 / 40320))));
    } else if (C1 > 0.0) {
        const double w = std::sqrt(C1);
        const double half = std::sin(0.5 * w * T);
        f.c = std::cos(w * T);
        f.S = std::sin(w * T) / w;
        f.Phi = 2.0 * half * half / C1;
    } else {
        const double s = std::sqrt(-C1);
        const double half = std::sinh(0.5 * s * T);
        f.c = std::cosh(s * T);
        f.S = std::sinh(s * T) / s;
        f.Phi = 2.0 * half * half / (s * s);
    }
    return f;
}

DiscreteModel discretizeClosedForm(const LinearModel& model, double T) {
    requirePeriod("discretizeClosedForm", T);
    if (model.D != 0.0) {
        throw std::invalid_argument(
            "discretizeClosedForm: the closed form needs zero damping (got D = " +
            formatNumber(model.D) + " 1/s); use discretizeMatrixExponential");
    }
    const ZohFunctions f = zohFunctions(model.C1, T);
    DiscreteModel d;
    d.period = T;
    d.G << f.c, f.S, -model.C1 * f.S, f.c;
    d.H << model.C2 * f.Phi, model.C2 * f.S;
    requireFinite("discretizeClosedForm", d);
    return d;
}

DiscreteModel discretizeMatrixExponential(const LinearModel& model, double T) {
    requirePeriod("discretizeMatrixExponential", T);
    Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
    m.topLeftCorner<2, 2>() = model.A() * T;
    m.topRightCorner<2, 1>() = model.B() * T;
    const Eigen::Matrix3d e = m.exp();
    DiscreteModel d;
    d.period = T;
    d.G = e.topLeftCorner<2, 2>();
    d.H = e.topRightCorner<2, 1>();
    requireFinite("discretizeMatrixExponential", d);
    return d;
}

DiscreteModel discretize(const LinearModel& model, double T) {
    return model.D == 0.0 ? discretizeClosedForm(model, T) : discretizeMatrixExponential(model, T);
}

} // namespace armtune
