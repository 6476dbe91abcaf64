#include "robustness_band.h"

#include "arm_model.h"
#include "discretization.h"
#include "robustness_draw.h"
#include "validation.h"

#include <algorithm>
#include <limits>

namespace armtune {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// The running envelope of two lanes (the deadbeat, the LQR) over traces that share one time
/// grid: each trace is a prefix of the longest. A trace whose times are not a prefix of the
/// grid (another computation delay moves the fine trace's points) makes it inconsistent.
struct Envelope {
    std::vector<double> time;
    std::vector<double> lo[2], hi[2];
    std::size_t reach[2] = {0, 0}; ///< the longest trace of each lane
    bool consistent = true;

    /// Makes `t`'s first n points the grid's (extending it), false when they differ from it.
    bool fit(const double* t, std::size_t n) {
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
    void add(int lane, const std::vector<double>& t, const std::vector<double>& y) {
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
    void merge(const Envelope& o) {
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
};

/// One thread's share: the envelopes at the samples and on the fine trace, and the counts.
struct Part {
    Envelope samples, fine;
    int arms[2] = {0, 0};
    int diverged[2] = {0, 0};

    void merge(const Part& o) {
        samples.merge(o.samples);
        fine.merge(o.fine);
        for (int l = 0; l < 2; ++l) {
            arms[l] += o.arms[l];
            diverged[l] += o.diverged[l];
        }
    }
};

ControllerBand bandOf(const Part& p, int lane, Controller c) {
    ControllerBand b;
    b.controller = c;
    const std::size_t n = p.samples.reach[lane];
    b.angleMin.assign(p.samples.lo[lane].begin(), p.samples.lo[lane].begin() + n);
    b.angleMax.assign(p.samples.hi[lane].begin(), p.samples.hi[lane].begin() + n);
    if (p.fine.consistent) {
        const std::size_t f = p.fine.reach[lane];
        b.fineMin.assign(p.fine.lo[lane].begin(), p.fine.lo[lane].begin() + f);
        b.fineMax.assign(p.fine.hi[lane].begin(), p.fine.hi[lane].begin() + f);
    }
    b.arms = p.arms[lane];
    b.diverged = p.diverged[lane];
    return b;
}

} // namespace

RobustnessBand monteCarloBand(const DesignInput& in, int count, double spread, std::uint64_t seed,
                              Plant plant, unsigned requested) {
    requireValid(in, "robustness");
    const std::vector<RobustnessRow> arms = drawRealArms(in, count, spread, seed);
    const Design design = computeDesign(in);
    Controller controllers[2];
    const std::size_t used = studyControllers(design, controllers);
    int lanes[2]; // the envelope lane of each controller simulated
    for (std::size_t r = 0; r < used; ++r) {
        lanes[r] = controllers[r] == Controller::Deadbeat ? 0 : 1;
    }
    // Each thread's share of the envelopes; min and max do not depend on the order of the arms.
    const unsigned threads = studyThreads(arms.size(), requested);
    std::vector<Part> parts(threads);
    struct Space {
        SimulationScratch scratch;
        SimulationResult results[2];
    };
    std::vector<Space> spaces(threads);
    runStudy(arms.size(), threads, [&](unsigned t, std::size_t i) {
        Space& space = spaces[t];
        SimulationResult* targets[2] = {&space.results[0], &space.results[1]};
        const DesignInput real = realArmAt(in, arms[i]);
        const LinearModel realModel = linearize(realArmParameters(real), design.operatingPoint);
        const DiscreteModel realSampled = discretize(realModel, real.period);
        simulateOnRealArm(real, design, realModel, realSampled, plant, controllers, targets, used,
                          space.scratch);
        Part& part = parts[t];
        for (std::size_t r = 0; r < used; ++r) {
            const SimulationResult& result = space.results[r];
            const int l = lanes[r];
            part.samples.add(l, result.time, result.angle);
            part.fine.add(l, result.fineTime, result.fineAngle);
            ++part.arms[l];
            part.diverged[l] += result.status != SimulationStatus::Completed ? 1 : 0;
        }
    });
    for (unsigned t = 1; t < threads; ++t) {
        parts[0].merge(parts[t]);
    }
    const Part& all = parts[0];
    RobustnessBand band;
    band.arms = count;
    band.spread = spread;
    band.seed = seed;
    band.plant = plant;
    band.time = all.samples.time;
    if (all.fine.consistent) {
        band.fineTime = all.fine.time;
    }
    for (std::size_t r = 0; r < used; ++r) {
        (controllers[r] == Controller::Deadbeat ? band.deadbeat : band.lqr) =
            bandOf(all, lanes[r], controllers[r]);
    }
    return band;
}

} // namespace armtune
