#pragma once

#include "design.h"
#include "robustness.h"
#include "simulation.h"

#include <cstdint>
#include <vector>

/// @file
/// What the robustness studies share (docs/method.md section 9): the Monte Carlo draw of real
/// arms, the input of one real arm, and the responses on it. Used by monteCarlo(),
/// mismatchMap() and monteCarloBand(), so that the band is drawn from the very arms whose
/// metrics monteCarlo() reports.

namespace armtune {

/// `count` real arms (only their ratios, friction and delay set): mass, length and payload
/// ratios uniform in [1 - spread, 1 + spread], friction uniform in [0, F] and delay in
/// [0, tau] of `input`, drawn in this order, arm after arm, by std::mt19937_64 from `seed`.
/// Throws std::invalid_argument unless 1 <= count <= 1e6 and 0 <= spread < 1.
std::vector<RobustnessRow> drawRealArms(const DesignInput& input, int count, double spread,
                                        std::uint64_t seed);

/// `input` with its real arm at the row's ratios of the model (the mass, length and payload
/// switches turned off), the row's friction and the row's delay.
DesignInput realArmAt(const DesignInput& input, const RobustnessRow& row);

/// The responses of `controllers` (count <= 2, each available in `design`) on the real arm
/// of `real` (realArmAt()), integrated together: on the nonlinear plant the real arm itself;
/// on the linear plant `realModel` sampled as `realSampled` (the real arm's linearization at
/// the model's operating point) under the model's gains.
void simulateOnRealArm(const DesignInput& real, const Design& design, const LinearModel& realModel,
                       const DiscreteModel& realSampled, Plant plant, const Controller* controllers,
                       SimulationResult* const* results, std::size_t count,
                       SimulationScratch& scratch);

} // namespace armtune
