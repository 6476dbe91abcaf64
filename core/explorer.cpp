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

/// What one thread reuses from one point to the next.
struct Space {
    SimulationResult result;
    SimulationScratch scratch;
};

ExplorePoint evaluatePoint(const DesignInput& start, const ExploreSpec& spec, int i, int j, int k,
                           Space& space) {
    ExplorePoint p;
    p.r = gridValue(spec.r, i, spec.logarithmic);
    p.q1 = gridValue(spec.q1, j, spec.logarithmic);
    p.period = spec.period.at(k);
    DesignInput in = start;
    in.r = p.r;
    in.q1 = p.q1;
    in.period = p.period;
    in.horizon = 1; // the finite-horizon LQR is not explored
    in.controllers.compensateDelay = in.controllers.minTime = in.controllers.scheduled = false;
    in.controllers.lqi = spec.controller == Controller::Lqi;
    clampToLimits(in);
    if (const std::vector<ValidationIssue> issues = validate(in); !issues.empty()) {
        p.error = describe(issues);
        return p;
    }
    const Design design = computeValidDesign(in);
    if (std::string why = controllerUnavailable(design, spec.controller); !why.empty()) {
        p.error = std::move(why);
        return p;
    }
    simulate(in, design, spec.plant, spec.controller, space.result, space.scratch);
    const ResponseMetrics m = computeMetrics(space.result, in, design.holdingTorque);
    p.designed = true;
    p.settlingTime =
        space.result.status == SimulationStatus::Completed ? m.settlingTime : std::nullopt;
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
                                        &space.result, &margins));
    return p;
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
            for (std::size_t n = job * kPointsPerJob; n < end; ++n) {
                points[n] =
                    evaluatePoint(in, spec, static_cast<int>(n % nr), static_cast<int>(n / nr % nq),
                                  static_cast<int>(n / (nr * nq)), spaces[t]);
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
