#include "explorer.h"

#include "design.h"
#include "fields.h"
#include "margins.h"
#include "metrics.h"
#include "number_format.h"
#include "requirements_check.h"
#include "robustness.h"
#include "robustness_draw.h"
#include "validation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace armtune {

namespace {

/// Grid points a job of the explorer takes (a thread's share at a time).
constexpr std::size_t kPointsPerJob = 64;

void checkGrid(const char* name, const char* key, const GridSpec& g, bool logarithmic) {
    const FieldSpec& f = *findField(key);
    if (g.count < 1) {
        throw std::invalid_argument(std::string(name) + ": COUNT must be at least 1");
    }
    for (double v : {g.from, g.to}) {
        if (!f.range.contains(v) || (logarithmic && !(v > 0.0))) {
            throw std::invalid_argument(std::string(name) + ": " + formatNumber(v) +
                                        " is outside [" + formatNumber(f.range.min) + ", " +
                                        formatNumber(f.range.max) + "]" +
                                        (f.range.unit[0] ? std::string(" ") + f.range.unit : "") +
                                        (logarithmic ? " (a log grid needs values > 0)" : ""));
        }
    }
}

/// What one thread reuses from one group of points to the next.
struct Space {
    SimulationResult results[kSimulationLanes];
    SimulationScratch scratch;
};

/// The input of grid point (i, j, k): the start with its R, q1 and period, only the explored
/// controller among those beyond the paper, and a one-sample horizon (the finite-horizon LQR
/// is not explored).
DesignInput pointInput(const DesignInput& start, const ExploreSpec& spec, ExplorePoint& p, int i,
                       int j, int k) {
    p.r = gridValue(spec.r, i, spec.logarithmic);
    p.q1 = gridValue(spec.q1, j, spec.logarithmic);
    p.period = spec.period.at(k);
    DesignInput in = onlyController(start, spec.controller);
    in.r = p.r;
    in.q1 = p.q1;
    in.period = p.period;
    // Not clamped: a period whose 3 T no longer holds the delay is refused (its error), never
    // explored with a shorter delay.
    return in;
}

/// The figures of a point from its response.
void finishPoint(const DesignInput& start, const ExploreSpec& spec, const DesignInput& in,
                 const Design& design, const SimulationResult& result, ExplorePoint& p) {
    const ResponseMetrics m = computeMetrics(result, in, design.holdingTorque);
    p.designed = true;
    p.settlingTime = result.status == SimulationStatus::Completed ? m.settlingTime : std::nullopt;
    p.peakTorque = m.peakTorque;
    p.cost = m.cost;
    // Only the explored controller's loop.
    ControllerMargins margins;
    const DelayedPlant plant = delayedPlant(design.model, design.discrete, in.sensor.delay);
    std::optional<LoopMargins>& loop =
        spec.controller == Controller::Lqi ? margins.lqi : margins.lqr;
    loop = spec.controller == Controller::Lqi
               ? loopMargins(plant, integralLaw(design.lqi.value->K, in.period))
               : loopMargins(plant, design.lqr.value->K);
    if (loop->stable) {
        p.delayMargin = loop->delayMargin;
        p.delayMarginInfinite = !loop->delayMargin.has_value();
    }
    p.meets = allPass(checkRequirements(in, design, spec.controller, spec.plant, start.requirements,
                                        &result, &margins));
}

/// Points [begin, end) of one period, at most kSimulationLanes: designed one by one, their
/// responses integrated together (simulateDesigns(): the same model, other weights).
void evaluateGroup(const DesignInput& start, const ExploreSpec& spec, std::size_t begin,
                   std::size_t end, std::vector<ExplorePoint>& points, Space& space) {
    const auto nr = static_cast<std::size_t>(spec.r.count);
    const auto nq = static_cast<std::size_t>(spec.q1.count);
    DesignInput inputs[kSimulationLanes];
    Design designs[kSimulationLanes];
    const Design* together[kSimulationLanes];
    SimulationResult* results[kSimulationLanes];
    std::size_t lanes[kSimulationLanes];
    std::size_t count = 0;
    for (std::size_t n = begin; n < end; ++n) {
        ExplorePoint& p = points[n];
        const std::size_t l = n - begin;
        inputs[l] = pointInput(start, spec, p, static_cast<int>(n % nr),
                               static_cast<int>(n / nr % nq), static_cast<int>(n / (nr * nq)));
        if (const std::vector<ValidationIssue> issues = validate(inputs[l]); !issues.empty()) {
            p.error = describe(issues);
            continue;
        }
        designs[l] = computeValidDesign(inputs[l]);
        if (std::string why = controllerUnavailable(designs[l], spec.controller); !why.empty()) {
            p.error = std::move(why);
            continue;
        }
        together[count] = &designs[l];
        results[count] = &space.results[count];
        lanes[count] = l;
        ++count;
    }
    if (count == 0) {
        return;
    }
    simulateDesigns(inputs[lanes[0]], together, spec.plant, spec.controller, results, count,
                    space.scratch);
    for (std::size_t c = 0; c < count; ++c) {
        const std::size_t l = lanes[c];
        finishPoint(start, spec, inputs[l], designs[l], *results[c], points[begin + l]);
    }
}

} // namespace

double gridValue(const GridSpec& g, int i, bool logarithmic) {
    if (!logarithmic || g.count <= 1 || i == 0 || i == g.count - 1 || !(g.from > 0.0)) {
        return g.at(i);
    }
    return g.from * std::pow(g.to / g.from, static_cast<double>(i) / (g.count - 1));
}

void checkExplore(const DesignInput& in, const ExploreSpec& spec) {
    requireValid(in, "explore");
    if (spec.controller != Controller::Lqr && spec.controller != Controller::Lqi) {
        throw std::invalid_argument(std::string("--controller: the explorer varies the weights "
                                                "of the lqr or the lqi (got ") +
                                    toString(spec.controller) + ")");
    }
    checkGrid("--r", "r", spec.r, spec.logarithmic);
    checkGrid("--q1", "q1", spec.q1, spec.logarithmic);
    checkGrid("--period", "period", spec.period, false);
    const double total = static_cast<double>(spec.r.count) * spec.q1.count * spec.period.count;
    if (total > kMaxExplorePoints) {
        throw std::invalid_argument("explore: " + formatNumber(total) + " designs; at most " +
                                    formatNumber(kMaxExplorePoints) + " (R x q1 x period)");
    }
}

std::vector<ExplorePoint> explore(const DesignInput& in, const ExploreSpec& spec, unsigned threads,
                                  const std::atomic<bool>* stop) {
    checkExplore(in, spec);
    const auto nr = static_cast<std::size_t>(spec.r.count);
    const auto nq = static_cast<std::size_t>(spec.q1.count);
    const std::size_t total = nr * nq * static_cast<std::size_t>(spec.period.count);
    std::vector<ExplorePoint> points(total);
    const std::size_t jobs = (total + kPointsPerJob - 1) / kPointsPerJob;
    std::vector<Space> spaces(studyThreads(jobs, threads));
    const bool done = runStudy(
        jobs, threads,
        [&](unsigned t, std::size_t job) {
            const std::size_t end = std::min(total, (job + 1) * kPointsPerJob);
            for (std::size_t n = job * kPointsPerJob; n < end;) {
                // Up to four points of one period (R runs fastest, the period slowest).
                std::size_t stop = std::min(end, n + kSimulationLanes);
                stop = std::min(stop, (n / (nr * nq) + 1) * nr * nq);
                evaluateGroup(in, spec, n, stop, points, spaces[t]);
                n = stop;
            }
        },
        stop);
    if (!done) {
        throw StudyStopped();
    }
    markPareto(points);
    return points;
}

void markPareto(std::vector<ExplorePoint>& points) {
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < points.size(); ++i) {
        points[i].pareto = false;
        if (points[i].designed && points[i].settlingTime) {
            order.push_back(i);
        }
    }
    // By settling time, then peak torque: a point is on the front when its torque is below
    // every torque before it (ties in both are all kept: none dominates the other).
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        const ExplorePoint &pa = points[a], &pb = points[b];
        return *pa.settlingTime != *pb.settlingTime ? *pa.settlingTime < *pb.settlingTime
               : pa.peakTorque != pb.peakTorque     ? pa.peakTorque < pb.peakTorque
                                                    : a < b;
    });
    double least = std::numeric_limits<double>::infinity();
    double lastSettling = std::numeric_limits<double>::quiet_NaN();
    double lastTorque = std::numeric_limits<double>::quiet_NaN();
    bool lastOnFront = false;
    for (std::size_t i : order) {
        ExplorePoint& p = points[i];
        // A copy of the point before it shares its verdict.
        const bool sameAsLast = *p.settlingTime == lastSettling && p.peakTorque == lastTorque;
        p.pareto = p.peakTorque < least || (sameAsLast && lastOnFront);
        least = std::min(least, p.peakTorque);
        lastSettling = *p.settlingTime;
        lastTorque = p.peakTorque;
        lastOnFront = p.pareto;
    }
}

} // namespace armtune
