#pragma once

#include "design_input.h"

#include <cstddef>
#include <vector>

/// @file
/// The disturbances of a DesignInput on the sampling grid (see Disturbance), as simulation
/// reads them at each sample.

namespace armtune {

/// Output jumps and disturbance torques by sample index k = 0 ... n.
struct DisturbanceGrid {
    std::vector<double> jump;         ///< output jump at t_k, rad
    std::vector<double> torque;       ///< torque added over [t_k, t_{k+1}), N m; empty when none
    std::vector<std::size_t> samples; ///< where each disturbance acts (may be past n), in order
    /// The first sample each one no longer acts at, in order: samples[i] + 1 for a jump,
    /// n + 1 for a torque step, the first sample at or after time + width for a pulse (at
    /// least samples[i] + 1, at most n + 1).
    std::vector<std::size_t> ends;
};

/// Fills `grid` with the disturbances of `in` over the samples k = 0 ... n, reusing its arrays.
void fillDisturbanceGrid(const DesignInput& in, std::size_t n, DisturbanceGrid& grid);

} // namespace armtune
