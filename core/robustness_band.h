#pragma once

#include "robustness.h"

#include <cstdint>
#include <optional>
#include <vector>

/// @file
/// The Monte Carlo band (docs/method.md section 9): the envelope of theta(t) of both
/// controllers over the real arms monteCarlo() draws, for drawing behind the nominal curves.

namespace armtune {

/// One controller's envelope: at every time, the least and the greatest theta over the arms
/// whose response held (RobustnessRow::stable: it did not diverge and came to rest). An
/// unstable response (under a sampled law it often swings from sample to sample with a
/// growing amplitude, and its envelope would stripe the whole plot) is counted and left out;
/// when every arm was unstable the envelope is empty.
struct ControllerBand {
    Controller controller = Controller::Deadbeat;
    std::vector<double> angleMin, angleMax; ///< at RobustnessBand::time, rad
    std::vector<double> fineMin, fineMax;   ///< at RobustnessBand::fineTime, rad
    int arms = 0;                           ///< responses drawn
    int unstable = 0;                       ///< of them, unstable: not in the envelope
};

/// The band of one draw. `time` is t_k = k T (k = 0 ... n, n = round(duration / T)); `fineTime`
/// is the fine (substep) trace's time when every arm's trace shares it (no computation delay,
/// or the same one), else empty and only the samples have an envelope.
struct RobustnessBand {
    int arms = 0;
    double spread = 0.0;
    std::uint64_t seed = 0;
    Plant plant = Plant::Nonlinear;
    std::vector<double> time, fineTime;          ///< s
    std::optional<ControllerBand> deadbeat, lqr; ///< empty for a controller not designed

    const std::optional<ControllerBand>& of(Controller c) const {
        return c == Controller::Deadbeat ? deadbeat : lqr;
    }
};

/// The envelope of theta of the deadbeat and the LQR on the `count` real arms that
/// monteCarlo(input, count, spread, seed, plant) draws (drawRealArms()), simulated as it does,
/// on `threads` threads (0 = all cores); the result does not depend on the threads. With
/// spread 0, no friction and no delay every arm is the model: the band is the design's own
/// response bit for bit. Throws std::invalid_argument like monteCarlo().
RobustnessBand monteCarloBand(const DesignInput& input, int count, double spread,
                              std::uint64_t seed, Plant plant, unsigned threads = 0);

} // namespace armtune
