#include "disturbance_grid.h"

#include <algorithm>
#include <cmath>

namespace armtune {

void fillDisturbanceGrid(const DesignInput& in, std::size_t n, DisturbanceGrid& grid) {
    const double T = in.period;
    grid.jump.assign(n + 1, 0.0);
    grid.torque.clear();
    grid.samples.clear();
    grid.ends.clear();
    auto firstSampleAtOrAfter = [T](double t) {
        return static_cast<std::size_t>(std::max(0.0, std::ceil(t / T - 1e-9)));
    };
    for (const Disturbance& d : in.disturbances) {
        const std::size_t k = firstSampleAtOrAfter(d.time);
        const std::size_t end =
            !d.isTorque() ? k + 1
            : d.kind == DisturbanceKind::TorqueStep
                ? n + 1
                : std::max(k + 1, std::min(n + 1, firstSampleAtOrAfter(d.time + d.width)));
        grid.samples.push_back(k);
        grid.ends.push_back(end);
        if (k > n) {
            continue;
        }
        if (!d.isTorque()) {
            grid.jump[k] += disturbanceRadians(d, in.setpoint);
            continue;
        }
        if (grid.torque.empty()) {
            grid.torque.assign(n + 1, 0.0);
        }
        for (std::size_t j = k; j < end; ++j) {
            grid.torque[j] += d.size;
        }
    }
}

} // namespace armtune
