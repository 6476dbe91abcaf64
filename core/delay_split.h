#pragma once

#include <cmath>
#include <cstddef>

/// @file
/// A computation delay as whole sampling periods and a fraction of one (docs/method.md
/// section 7): the one split that the simulation (where the torque switches inside a period)
/// and the margins (the modified z-transform of the delayed plant) both use, so that they
/// agree on which delays are whole.

namespace armtune {

struct DelaySplit {
    std::size_t wholeSamples = 0;
    double fraction = 0.0; ///< s, in [0, T); 0 when within 1e-9 T of a whole period
};

/// `delay` = wholeSamples T + fraction, for delay >= 0 and T > 0.
inline DelaySplit splitDelay(double delay, double period) {
    DelaySplit s;
    s.wholeSamples = static_cast<std::size_t>(std::floor(delay / period));
    s.fraction = delay - static_cast<double>(s.wholeSamples) * period;
    if (s.fraction <= 1e-9 * period) {
        s.fraction = 0.0;
    } else if (period - s.fraction <= 1e-9 * period) {
        ++s.wholeSamples;
        s.fraction = 0.0;
    }
    return s;
}

} // namespace armtune
