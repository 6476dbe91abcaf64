#include "robustness_band.h"

#include "band_envelope.h"
#include "robustness.h"

#include <algorithm>
#include <limits>

namespace armtune {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
} // namespace

bool Envelope::fit(const double* t, std::size_t n) {
    const std::size_t common = std::min(n, time.size());
    if (!std::equal(t, t + common, time.begin())) {
        consistent = false;
        return false;
    }
    if (n > time.size()) {
        time.insert(time.end(), t + common, t + n);
        for (int l = 0; l < 2; ++l) {
            lo[l].resize(n, kInf);
            hi[l].resize(n, -kInf);
        }
    }
    return true;
}

void Envelope::add(int lane, const std::vector<double>& t, const std::vector<double>& y) {
    const std::size_t n = std::min(t.size(), y.size());
    if (!consistent || !fit(t.data(), n)) {
        return;
    }
    for (std::size_t i = 0; i < n; ++i) {
        lo[lane][i] = std::min(lo[lane][i], y[i]);
        hi[lane][i] = std::max(hi[lane][i], y[i]);
    }
    reach[lane] = std::max(reach[lane], n);
}

void Envelope::merge(const Envelope& o) {
    if (!o.consistent) {
        consistent = false;
    }
    if (!consistent || !fit(o.time.data(), o.time.size())) {
        return;
    }
    for (int l = 0; l < 2; ++l) {
        for (std::size_t i = 0; i < o.time.size(); ++i) {
            lo[l][i] = std::min(lo[l][i], o.lo[l][i]);
            hi[l][i] = std::max(hi[l][i], o.hi[l][i]);
        }
        reach[l] = std::max(reach[l], o.reach[l]);
    }
}

void BandCollector::add(const SimulationResult& r, bool held) {
    const int l = r.controller == Controller::Deadbeat ? 0 : 1;
    ++arms[l];
    if (!held) {
        ++unstable[l]; // counted, not drawn: its swings would fill the plot
        return;
    }
    samples.add(l, r.time, r.angle);
    fine.add(l, r.fineTime, r.fineAngle);
}

void BandCollector::merge(const BandCollector& o) {
    samples.merge(o.samples);
    fine.merge(o.fine);
    for (int l = 0; l < 2; ++l) {
        arms[l] += o.arms[l];
        unstable[l] += o.unstable[l];
    }
}

RobustnessBand BandCollector::band(int count, double spread, std::uint64_t seed, Plant plant,
                                   const Controller* controllers, std::size_t used) const {
    RobustnessBand band;
    band.arms = count;
    band.spread = spread;
    band.seed = seed;
    band.plant = plant;
    band.time = samples.time;
    if (fine.consistent) {
        band.fineTime = fine.time;
    }
    for (std::size_t r = 0; r < used; ++r) {
        const int lane = controllers[r] == Controller::Deadbeat ? 0 : 1;
        ControllerBand b;
        b.controller = controllers[r];
        const std::size_t n = samples.reach[lane];
        b.angleMin.assign(samples.lo[lane].begin(), samples.lo[lane].begin() + n);
        b.angleMax.assign(samples.hi[lane].begin(), samples.hi[lane].begin() + n);
        if (fine.consistent) {
            const std::size_t f = fine.reach[lane];
            b.fineMin.assign(fine.lo[lane].begin(), fine.lo[lane].begin() + f);
            b.fineMax.assign(fine.hi[lane].begin(), fine.hi[lane].begin() + f);
        }
        b.arms = arms[lane];
        b.unstable = unstable[lane];
        (controllers[r] == Controller::Deadbeat ? band.deadbeat : band.lqr) = std::move(b);
    }
    return band;
}

RobustnessBand monteCarloBand(const DesignInput& in, int count, double spread, std::uint64_t seed,
                              Plant plant, unsigned threads) {
    RobustnessBand band;
    monteCarlo(in, count, spread, seed, plant, threads, &band);
    return band;
}

} // namespace armtune
