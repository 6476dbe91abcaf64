#pragma once

#include "arm_model.h"

#include <Eigen/Core>

/// @file
/// Exact zero-order-hold sampling of the linearized arm (eq. 4, 5 and the Appendix, with the
/// general forms of docs/method.md section 3): X(k+1) = G X(k) + H v(k).

namespace armtune {

/// The sampled model X(k+1) = G X(k) + H v(k) in deviations from the operating point.
struct DiscreteModel {
    Eigen::Matrix2d G = Eigen::Matrix2d::Identity(); ///< e^{A T}
    Eigen::Vector2d H = Eigen::Vector2d::Zero();     ///< (integral_0^T e^{A s} ds) B
    double period = 0.0;                             ///< T in s.
};

/// The three functions of C1 T^2 that make up the undamped ZOH model (docs/method.md section 3):
/// c = cos(wT), S = sin(wT)/w, Phi = (1 - c)/C1 for C1 > 0 (w = sqrt(C1)), their hyperbolic
/// counterparts for C1 < 0 and the limits 1, T, T^2/2 at C1 = 0. Phi is evaluated as
/// 2 sin^2(wT/2)/C1 and a Taylor series is used for |C1| T^2 < 1e-4, so there is no
/// cancellation near C1 = 0.
struct ZohFunctions {
    double c = 1.0;
    double S = 0.0;
    double Phi = 0.0;
};

/// Evaluates ZohFunctions for C1 (1/s^2, any sign) and T > 0 (s).
ZohFunctions zohFunctions(double C1, double T);

/// Closed-form exact ZOH for the undamped model (D = 0):
/// G = [[c, S], [-C1 S, c]], H = C2 [Phi; S]. Throws std::invalid_argument when D != 0 or
/// T is not positive and finite, std::runtime_error when the result overflows.
DiscreteModel discretizeClosedForm(const LinearModel& model, double T);

/// General exact ZOH through Van Loan's block matrix: exp([[A, B], [0, 0]] T) =
/// [[G, H], [0, 1]] (Eigen's MatrixFunctions). Works for any damping. Throws as above.
DiscreteModel discretizeMatrixExponential(const LinearModel& model, double T);

/// The closed form when D = 0, the matrix exponential otherwise.
DiscreteModel discretize(const LinearModel& model, double T);

} // namespace armtune
