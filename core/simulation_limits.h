#pragma once

#include <cmath>
#include <cstddef>

/// @file
/// The limits every simulated response shares: how many are integrated at once and where one
/// counts as diverged. Their one owner, so that simulation.h can state them without the SIMD
/// detail of lane_integrator.h (which includes this).

namespace armtune {

/// How many responses simulateTogether() integrates at once: the lanes of integrateLanes(),
/// two groups of kLaneGroup. The sine's latency, not its work, bounds one group (four lanes
/// in an AVX register): a second group side by side costs little (lane_integrator.cpp).
inline constexpr std::size_t kLaneGroup = 4;
inline constexpr std::size_t kSimulationLanes = 2 * kLaneGroup;

inline constexpr double kDivergedAngle = 1e4;    ///< |theta| beyond which a response diverged, rad
inline constexpr double kDivergedVelocity = 1e6; ///< |omega| beyond which it diverged, rad/s

/// |theta| <= kDivergedAngle and |omega| <= kDivergedVelocity (false for NaN).
inline bool withinSimulationBounds(double theta, double omega) {
    return std::abs(theta) <= kDivergedAngle && std::abs(omega) <= kDivergedVelocity;
}

} // namespace armtune
