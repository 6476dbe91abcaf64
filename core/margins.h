#pragma once

#include "arm_model.h"
#include "augmented.h"
#include "design.h"
#include "discretization.h"
#include "simulation.h"

#include <Eigen/Core>

#include <array>
#include <complex>
#include <optional>
#include <vector>

/// @file
/// Stability margins of a sampled state-feedback loop broken at the torque input
/// (docs/method.md section 8): the loop gain L(z) = K (zI - G)^-1 (H0 + H1 z^-1) z^-m of the
/// exactly sampled model with the computation delay tau = m T + f (H0 = H(T - f),
/// H1 = G(T - f) H(f); H0 = H, H1 = 0 without delay), the closed loop 1 + L(z) = 0. Frequencies
/// are in rad/s, on (0, pi/T].

namespace armtune {

/// The sampled plant with its delayed input, as the loop sees it.
struct DelayedPlant {
    Eigen::Matrix2d G = Eigen::Matrix2d::Identity();
    Eigen::Vector2d H0 = Eigen::Vector2d::Zero(); ///< acts on u(k - m)
    Eigen::Vector2d H1 = Eigen::Vector2d::Zero(); ///< acts on u(k - m - 1)
    int wholeSamples = 0;                         ///< m
    double period = 0.0;                          ///< T in s
};

/// The plant of `model` sampled with `sampled` (its period) and a computation delay in s,
/// 0 <= delay <= 3 T, split as the simulation splits it (a fraction within 1e-9 T of 0 or T is
/// rounded).
DelayedPlant delayedPlant(const LinearModel& model, const DiscreteModel& sampled, double delay);

/// (e^{j omega T} I - G)^-1 (H0 + H1 e^{-j omega T}) e^{-j m omega T}: the plant's part of
/// the loop gain, L = K times it.
std::array<std::complex<double>, 2> delayedResolvent(const DelayedPlant& plant, double omega);

/// L(e^{j omega T}) for the gain K.
std::complex<double> loopGain(const DelayedPlant& plant, const Eigen::RowVector2d& K, double omega);

/// The spectral radius of the closed loop u(k) = -k K x(k) on `plant` (its state: x and the
/// m + 1 inputs still to act).
double closedLoopRadius(const DelayedPlant& plant, const Eigen::RowVector2d& K, double k = 1.0);

/// A gain crossover |L| = 1 and its phase margin 180 deg + angle L, wrapped to (-180, 180].
struct Crossover {
    double frequency = 0.0;   ///< rad/s
    double phaseMargin = 0.0; ///< degrees
};

/// The margins of one loop; a margin that is infinite or does not exist is empty.
struct LoopMargins {
    bool stable = false; ///< the closed loop (k = 1) is asymptotically stable
    /// The smallest k > 1 for which the loop with k K is not asymptotically stable (below 1e6),
    /// and the frequency of its pole on the unit circle.
    std::optional<double> gainMargin, gainMarginFrequency;
    /// The largest k < 1 for which it is not (empty when stable for every k in (0, 1]).
    std::optional<double> lowerGainMargin, lowerGainMarginFrequency;
    std::vector<Crossover> crossovers;          ///< every gain crossover, by frequency
    std::optional<double> phaseMargin;          ///< the crossover margin of least magnitude
    std::optional<double> phaseMarginFrequency; ///< rad/s
    std::optional<double> delayMargin;          ///< s: min over crossovers of
                                                ///< ((180 + angle L) mod 360) / omega_c
    std::optional<double> delayMarginSamples;   ///< delayMargin / T
    double sensitivityPeak = 0.0;               ///< Ms = max 1/|1 + L| on [0, pi/T]
    double sensitivityPeakFrequency = 0.0;      ///< rad/s
    double modulusMargin = 0.0;                 ///< 1 / Ms
};

/// The margins of the loop K on `plant`: a frequency sweep on (0, pi/T] (log-spaced, with the
/// arm's resonance and pi/T itself), each crossing refined to the last digits by bisection.
LoopMargins loopMargins(const DelayedPlant& plant, const Eigen::RowVector2d& K);

/// The sweep's frequencies and the plant's part of L at each: shared by every gain on one
/// plant.
struct LoopSweep {
    std::vector<double> frequencies;
    std::vector<std::array<std::complex<double>, 2>> resolvent;
};
LoopSweep loopSweep(const DelayedPlant& plant);

/// The same with a sweep of `plant` made once for several gains; without `sensitivity` the
/// peak sensitivity and the modulus margin are left at 0 (a robustness study needs only the
/// gain, phase and delay margins).
LoopMargins loopMargins(const DelayedPlant& plant, const Eigen::RowVector2d& K,
                        const LoopSweep& sweep, bool sensitivity = true);

/// The delay-augmented sampled model (docs/method.md section 8.4): the state
/// z(k) = [x(k); u(k-1); ...; u(k-p)] with p = ceil(delay / T) (m, or m + 1 with a fraction;
/// 0 without delay), input u(k), so that x(k+1) = G x(k) + H0 u(k-m) + H1 u(k-m-1) is
/// z(k+1) = Phi z(k) + Gamma u(k).
AugmentedModel delayAugmented(const DelayedPlant& plant);

/// A dynamic law's loop, broken at the plant input with the law's memory inside the
/// controller (docs/method.md section 8.4): L(z) = C(z) P(z) with
/// C(z) = (Kx + Kc (zI - Ac)^-1 Bx) / (1 + Kc (zI - Ac)^-1 Bu) and P(z) the delayed
/// resolvent. A law with n_c = 0 gives exactly the constant gain Kx's numbers. Each throws
/// std::invalid_argument for a law whose sizes do not agree (requireLaw()).
std::complex<double> loopGain(const DelayedPlant& plant, const DynamicLaw& law, double omega);

/// The spectral radius of the closed loop with the plant input k u(k), on the state
/// [x; the plant's delayed inputs; xi].
double closedLoopRadius(const DelayedPlant& plant, const DynamicLaw& law, double k = 1.0);

/// The margins of a dynamic law's loop, found as for a constant gain (the same sweep, the
/// same crossings; the sweep of `plant` may be shared with other laws).
LoopMargins loopMargins(const DelayedPlant& plant, const DynamicLaw& law);
LoopMargins loopMargins(const DelayedPlant& plant, const DynamicLaw& law, const LoopSweep& sweep,
                        bool sensitivity = true);

/// The margins of the controllers that are constant state feedback: the deadbeat and the
/// steady-state LQR (the finite horizon's gains change with k), with the delay of `input`.
struct ControllerMargins {
    std::optional<LoopMargins> deadbeat; ///< empty when the deadbeat could not be designed
    std::optional<LoopMargins> lqr;
    /// Beyond the paper (docs/method.md section 11), empty when off or not designed: the
    /// delay-compensated laws' loops (with their memory of the torques), the LQR with integral
    /// action's, the scheduled LQR's at the setpoint (its last point) and the minimum-time law's
    /// holding LQR.
    std::optional<LoopMargins> deadbeatDelay, lqrDelay, lqi, scheduled, minTime;

    /// The margins of `c`'s loop; empty for a law without one (none, the finite horizon).
    const std::optional<LoopMargins>& of(Controller c) const;
};

ControllerMargins controllerMargins(const DesignInput& input, const Design& design);

/// The same loops with the real arm of `real` (realArmParameters(), linearized at the design's
/// operating point and sampled exactly) in place of the model, and real's delay: the model's
/// gains on another arm (a robust requirement, docs/method.md section 12.2).
ControllerMargins controllerMarginsOnRealArm(const DesignInput& real, const Design& design);

} // namespace armtune
