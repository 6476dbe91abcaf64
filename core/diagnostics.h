#pragma once

#include "design.h"
#include "design_input.h"

#include <string>
#include <vector>

/// @file
/// How many digits the designs can be trusted to, and warnings when they lose many: the
/// deadbeat's conditioning and two-step accuracy, the DARE's condition and error estimate,
/// the LQR's stability margin, and a torque limit that cannot hold the arm.

namespace armtune {

/// Above this many lost digits (of 16) a result is reported with a warning.
inline constexpr double kWarnDigitsLost = 8.0;
/// Closed-loop poles closer than this to |z| = 1 are reported as barely stable.
inline constexpr double kWarnStabilityMargin = 1e-6;

struct DeadbeatConditioning {
    /// 2-norm condition number of [H, GH] in the scaled state (theta, T omega), which does not
    /// depend on the units of the velocity: the gains lose about log10 of it in digits.
    double condition = 0.0;
    /// ||(G - HK)^2||_F / (||G||_F + ||HK||_F)^2 in the scaled state: exactly 0 for a perfect
    /// deadbeat law (both poles at 0); the README's bound is 100 eps condition.
    double twoStepResidual = 0.0;
    /// How far the computed poles may be from the exact ones, both 0 (absolute, in z):
    /// closedLoopPoleAccuracy() with the gains' relative error kDeadbeatGainUlps eps condition.
    double poleAccuracy = 0.0;
};

struct LqrConditioning {
    double residual = 0.0; ///< the DARE's relative residual (DareSolution::residual)
    /// ||(I - Ac' (x) Ac')^-1||_F, Ac = G - HK: the condition of the Stein equation that the
    /// error of P solves to first order (Ac = the closed loop; large when a pole nears |z| = 1).
    double condition = 0.0;
    double errorEstimate = 0.0;   ///< condition x residual: the relative error to expect in P
    double stabilityMargin = 0.0; ///< 1 - spectral radius of G - HK
    /// The absolute accuracy of the computed poles of G - HK with the gains as they are
    /// (closedLoopPoleAccuracy(), rounding only).
    double poleAccuracy = 0.0;
};

struct Diagnostics {
    std::optional<DeadbeatConditioning> deadbeat; ///< when the deadbeat was designed
    std::optional<LqrConditioning> lqr;           ///< when the LQR was designed
    std::vector<std::string> warnings;            ///< sentences, each naming the quantity
};

/// The conditioning of `design` (computeDesign(input)) and its warnings.
Diagnostics diagnose(const DesignInput& input, const Design& design);

} // namespace armtune
