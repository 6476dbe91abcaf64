#pragma once

#include "robustness_band.h"
#include "simulation.h"

#include <cstddef>
#include <vector>

/// @file
/// How monteCarlo() gathers the band (robustness_band.h) from the responses it simulates: each
/// thread's collector takes the responses it computed, and the collectors are merged at the
/// end. Min and max do not depend on the order of the arms, so neither does the band.

namespace armtune {

/// The running envelope of two lanes (0 the deadbeat, 1 the LQR) over traces that share one
/// time grid: each trace is a prefix of the longest. A trace whose times are not a prefix of
/// the grid (another computation delay moves the fine trace's points) makes it inconsistent.
struct Envelope {
    std::vector<double> time;
    std::vector<double> lo[2], hi[2];
    std::size_t reach[2] = {0, 0}; ///< the longest trace of each lane
    bool consistent = true;

    void add(int lane, const std::vector<double>& t, const std::vector<double>& y);
    void merge(const Envelope& other);

private:
    /// Makes `t`'s first n points the grid's (extending it), false when they differ from it.
    bool fit(const double* t, std::size_t n);
};

/// One thread's share of a band: the envelopes at the samples and on the fine trace, and the
/// counts.
struct BandCollector {
    Envelope samples, fine;
    int arms[2] = {0, 0};
    int unstable[2] = {0, 0};

    /// Takes `response` into the envelope when `held` (the study's verdict: it did not diverge
    /// and came to rest), else counts it.
    void add(const SimulationResult& response, bool held);
    void merge(const BandCollector& other);
    /// The band of the merged collector; `controllers` those of the study.
    RobustnessBand band(int count, double spread, std::uint64_t seed, Plant plant,
                        const Controller* controllers, std::size_t used) const;
};

} // namespace armtune
