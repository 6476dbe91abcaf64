#pragma once

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <complex>
#include <limits>

/// @file
/// Closed forms for 2 x 2 matrices, written to avoid cancellation. Eigen's general eigen and
/// singular value solvers (Hessenberg, Schur, Jacobi sweeps) cost more than the whole design
/// they serve; the sweep of 10^6 designs calls these several times per design.

namespace armtune {

/// a d - b c to about one rounding (Kahan's fused multiply-add algorithm), where the plain
/// formula loses all digits that a d and b c share.
inline double determinant2(double a, double b, double c, double d) {
    const double bc = b * c;
    const double error = std::fma(-b, c, bc); // bc - b c exactly
    return std::fma(a, d, -bc) + error;
}

/// The eigenvalues of M, the larger in magnitude first. Real ones as m +- s with
/// m = tr/2, s^2 = ((a - d)/2)^2 + b c (no tr^2 - 4 det cancellation), the smaller from
/// det / larger; a complex pair m +- i s is scaled to modulus sqrt(det), which the
/// determinant gives to full relative accuracy even when the eigenvalues are small.
/// det / larger only where larger^2 >= |det|, as it must be: near a double eigenvalue at 0 (a
/// deadbeat loop) s^2 is rounding noise of ||M||^2 eps, the larger can come out 1e-16 while
/// det is 1e-19, and det / larger gave a second eigenvalue of 1e-3 or even 1.4 (found by
/// test_envelope); there m - s is as good as anything (both are within sqrt(eps) ||M|| of 0).
inline std::array<std::complex<double>, 2> eigenvalues2(const Eigen::Matrix2d& M) {
    const double m = 0.5 * (M(0, 0) + M(1, 1));
    const double half = 0.5 * (M(0, 0) - M(1, 1));
    const double disc = half * half + M(0, 1) * M(1, 0);
    const double det = determinant2(M(0, 0), M(0, 1), M(1, 0), M(1, 1));
    if (disc >= 0.0) {
        const double s = std::sqrt(disc);
        const double big = m + std::copysign(s, m);
        const double small =
            big * big >= std::abs(det) && big != 0.0 ? det / big : m - std::copysign(s, m);
        return {std::complex<double>(big), std::complex<double>(small)};
    }
    const double s = std::sqrt(-disc);
    const double modulus = std::sqrt(std::max(det, 0.0));
    const double scale = std::hypot(m, s) > 0.0 ? modulus / std::hypot(m, s) : 0.0;
    return {std::complex<double>(m * scale, s * scale),
            std::complex<double>(m * scale, -s * scale)};
}

/// max |lambda_i(M)|.
inline double spectralRadius2(const Eigen::Matrix2d& M) {
    const auto l = eigenvalues2(M);
    return std::max(std::abs(l[0]), std::abs(l[1]));
}

/// The smaller eigenvalue of the symmetric part of S.
inline double smallestSymmetricEigenvalue2(const Eigen::Matrix2d& S) {
    const double m = 0.5 * (S(0, 0) + S(1, 1));
    const double half = 0.5 * (S(0, 0) - S(1, 1));
    const double off = 0.5 * (S(0, 1) + S(1, 0));
    return m - std::hypot(half, off);
}

/// The 2-norm condition number sigma_max / sigma_min (infinity when singular), from
/// sigma_max^2 = (f + sqrt(f^2 - 4 det^2)) / 2 with f = ||M||_F^2 and
/// f^2 - 4 det^2 = ((a - d)^2 + (b + c)^2) ((a + d)^2 + (b - c)^2), exactly factored.
inline double conditionNumber2(const Eigen::Matrix2d& M) {
    const double a = M(0, 0), b = M(0, 1), c = M(1, 0), d = M(1, 1);
    const double det = std::abs(determinant2(a, b, c, d));
    if (det == 0.0) {
        return std::numeric_limits<double>::infinity();
    }
    const double f = a * a + b * b + c * c + d * d;
    const double root = std::sqrt(((a - d) * (a - d) + (b + c) * (b + c)) *
                                  ((a + d) * (a + d) + (b - c) * (b - c)));
    return 0.5 * (f + root) / det; // sigma_max^2 / (sigma_max sigma_min)
}

} // namespace armtune
