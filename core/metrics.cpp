#include "metrics.h"

#include "accuracy.h"

#include <algorithm>
#include <cmath>

namespace armtune {

namespace {

/// The first sample index in [begin, end) after which every sample up to end - 1 is within
/// `band` of `target`; end when the last sample is outside.
std::size_t settledFrom(const std::vector<double>& y, std::size_t begin, std::size_t end,
                        double target, double band) {
    std::size_t from = end;
    for (std::size_t k = end; k-- > begin;) {
        if (std::abs(y[k] - target) > band) {
            break;
        }
        from = k;
    }
    return from;
}

/// Time at which y first reaches level (in the direction of `sign`) in [begin, end).
std::optional<double> crossing(const std::vector<double>& t, const std::vector<double>& y,
                               std::size_t begin, std::size_t end, double level, double sign) {
    for (std::size_t k = begin; k < end; ++k) {
        if (sign * (y[k] - level) >= 0.0) {
            if (k == begin) {
                return t[k];
            }
            const double f = (level - y[k - 1]) / (y[k] - y[k - 1]);
            return t[k - 1] + f * (t[k] - t[k - 1]);
        }
    }
    return std::nullopt;
}

} // namespace

ResponseMetrics computeMetrics(const SimulationResult& r, const DesignInput& in,
                               double holdingTorque) {
    ResponseMetrics m;
    const std::size_t count = r.angle.size();
    if (count == 0) {
        return m;
    }
    const double target = in.setpoint;
    const double start = r.angle.front();
    const double step = target - start;
    const double scale = std::abs(step) > 1e-9 ? std::abs(step) : std::max(std::abs(target), 0.01);
    const double band = kSettlingBand * scale;
    const double sign = step >= 0.0 ? 1.0 : -1.0;

    // Segment boundaries: disturbances applied within the response, in time order.
    std::vector<std::size_t> starts;
    for (std::size_t k : r.disturbanceSamples) {
        if (k > 0 && k < count) {
            starts.push_back(k);
        }
    }
    std::vector<std::size_t> sorted = starts;
    std::sort(sorted.begin(), sorted.end());
    const std::size_t firstEnd = sorted.empty() ? count : sorted.front();

    if (std::abs(step) > 1e-9) {
        const auto t10 = crossing(r.time, r.angle, 0, firstEnd, start + 0.1 * step, sign);
        const auto t90 = crossing(r.time, r.angle, 0, firstEnd, start + 0.9 * step, sign);
        if (t10 && t90) {
            m.riseTime = *t90 - *t10;
        }
        double peak = 0.0;
        for (std::size_t k = 0; k < firstEnd; ++k) {
            peak = std::max(peak, sign * (r.angle[k] - target));
        }
        m.overshoot = 100.0 * peak / std::abs(step);
        m.overshootAccuracy = 100.0 * restAccuracy(target, target + sign * peak) / std::abs(step);
    }
    const std::size_t settled = settledFrom(r.angle, 0, firstEnd, target, band);
    if (settled < firstEnd) {
        m.settlingTime = r.time[settled];
    }

    // Recovery per disturbance (in the input's order).
    for (std::size_t k : r.disturbanceSamples) {
        if (k == 0 || k >= count) {
            m.recoveryTimes.emplace_back(std::nullopt);
            continue;
        }
        const auto next = std::upper_bound(sorted.begin(), sorted.end(), k);
        const std::size_t end = next == sorted.end() ? count : *next;
        const std::size_t from = settledFrom(r.angle, k, end, target, band);
        if (from < end) {
            m.recoveryTimes.emplace_back(r.time[from] - r.time[k]);
        } else {
            m.recoveryTimes.emplace_back(std::nullopt);
        }
    }

    // Steady state: the last 20 % of the final segment at rest.
    const std::size_t lastStart = sorted.empty() ? 0 : sorted.back();
    const std::size_t tail = std::max<std::size_t>(2, (count - lastStart) / 5);
    if (count - lastStart >= tail && r.status == SimulationStatus::Completed) {
        const auto [lo, hi] =
            std::minmax_element(r.angle.end() - static_cast<long>(tail), r.angle.end());
        if (*hi - *lo <= band) {
            m.steadyStateError = r.angle.back() - target;
            m.steadyStateErrorAccuracy = restAccuracy(target, r.angle.back());
        }
    }

    // Peak torque and cost over the applied torques u(0) ... u(n-1).
    const std::size_t applied = count > 1 ? count - 1 : count;
    for (std::size_t k = 0; k < applied; ++k) {
        m.peakTorque = std::max(m.peakTorque, std::abs(r.torque[k]));
        const double e1 = target - r.angle[k];
        const double e2 = -r.velocity[k];
        const double du = holdingTorque - r.torque[k];
        m.cost += 0.5 * (in.q1 * e1 * e1 + in.q2 * e2 * e2 + in.r * du * du);
    }
    return m;
}

} // namespace armtune
