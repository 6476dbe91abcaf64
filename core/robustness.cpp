#include "robustness.h"

#include "band_envelope.h"
#include "fields.h"
#include "metrics.h"
#include "robustness_draw.h"
#include "validation.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace armtune {

namespace {

/// What one thread reuses from one real arm to the next: a recompute of the same size then
/// allocates nothing.
struct Workspace {
    SimulationScratch scratch;
    SimulationResult results[kSimulationLanes];
    BandCollector* band = nullptr; ///< takes every response, when a band is wanted
};

/// The real arms of a job: at most four, whose responses (two controllers each) fill the
/// lanes of one integration.
constexpr std::size_t kArmsTogether = kSimulationLanes / 2;

/// Real arms can share an integration on the nonlinear plant when only their mass, length
/// and payload differ (simulateOnArms()).
bool together(const RobustnessRow& a, const RobustnessRow& b, Plant plant) {
    return plant == Plant::Nonlinear && a.friction == b.friction && a.delay == b.delay;
}

/// The rows of the real arms rows[0 ... n) (n <= kArmsTogether, sharing an integration when
/// n > 1), each controller of the design on each: on the nonlinear plant the real arm itself,
/// on the linear plant its linearization under the model's gains (simulateOnRealArm()).
void simulateReal(const DesignInput& in, const Design& design, Plant plant, bool margins,
                  const RobustnessRow* rows, std::size_t n, std::vector<RobustnessRow>& out,
                  Workspace& space) {
    Controller available[2];
    const std::size_t per = studyControllers(design, available); // controllers per arm
    DesignInput reals[kArmsTogether];
    LinearModel models[kArmsTogether];
    DiscreteModel sampled[kArmsTogether];
    Controller controllers[kSimulationLanes];
    ArmParameters arms[kSimulationLanes];
    SimulationResult* targets[kSimulationLanes];
    for (std::size_t a = 0; a < n; ++a) {
        reals[a] = realArmAt(in, rows[a]);
        const ArmParameters arm = realArmParameters(reals[a]);
        models[a] = linearize(arm, design.operatingPoint);
        sampled[a] = discretize(models[a], reals[a].period);
        for (std::size_t c = 0; c < per; ++c) {
            controllers[a * per + c] = available[c];
            arms[a * per + c] = arm;
            targets[a * per + c] = &space.results[a * per + c];
        }
    }
    if (n == 1) {
        simulateOnRealArm(reals[0], design, models[0], sampled[0], plant, controllers, targets, per,
                          space.scratch);
    } else {
        simulateOnArms(reals[0], design, controllers, arms, targets, n * per, space.scratch);
    }
    for (std::size_t a = 0; a < n; ++a) {
        const DelayedPlant loop = delayedPlant(models[a], sampled[a], reals[a].sensor.delay);
        const LoopSweep sweep = margins ? loopSweep(loop) : LoopSweep{}; // shared by both gains
        for (std::size_t c = 0; c < per; ++c) {
            const SimulationResult& result = space.results[a * per + c];
            const ResponseMetrics m = computeMetrics(result, reals[a], design.holdingTorque);
            RobustnessRow row = rows[a];
            row.controller = available[c];
            // Stable: it did not diverge and came to rest (on target or not: the model's
            // holding torque does not hold a different arm at theta_r).
            row.stable =
                result.status == SimulationStatus::Completed && m.steadyStateError.has_value();
            if (space.band) {
                space.band->add(result, row.stable);
            }
            row.settlingTime = m.settlingTime;
            row.overshoot = m.overshoot;
            row.peakTorque = m.peakTorque;
            row.cost = m.cost;
            if (margins) {
                const Eigen::RowVector2d K = available[c] == Controller::Deadbeat
                                                 ? design.deadbeat.value->K
                                                 : design.lqr.value->K;
                const LoopMargins lm = loopMargins(loop, K, sweep, false); // Ms not reported
                row.gainMargin = lm.gainMargin;
                row.phaseMargin = lm.phaseMargin;
                row.delayMargin = lm.delayMargin;
            }
            out.push_back(row);
        }
    }
}

/// How many jobs of kArmsTogether arms `arms` real arms make.
std::size_t jobsFor(std::size_t arms) { return (arms + kArmsTogether - 1) / kArmsTogether; }

/// The rows of job j's real arms, arms[kArmsTogether j ...] (fewer in the last job), in that
/// order: consecutive arms that can share an integration share one.
void simulateJob(const DesignInput& in, const Design& design, Plant plant, bool margins,
                 const std::vector<RobustnessRow>& arms, std::size_t j,
                 std::vector<RobustnessRow>& out, Workspace& space) {
    const std::size_t begin = kArmsTogether * j;
    const std::size_t end = std::min(arms.size(), begin + kArmsTogether);
    for (std::size_t a = begin; a < end;) {
        std::size_t b = a + 1;
        while (b < end && together(arms[a], arms[b], plant)) {
            ++b;
        }
        simulateReal(in, design, plant, margins, arms.data() + a, b - a, out, space);
        a = b;
    }
}

void requireReal(const DesignInput& real, const char* what) {
    const std::vector<ValidationIssue> issues = validate(real);
    if (!issues.empty()) {
        throw std::invalid_argument(std::string(what) + ": " + describe(issues));
    }
}

/// Runs work(j, rows, workspace) for j < count (runStudy()), each thread with its own
/// workspace, and joins the rows in the order of j. With `bands` (resized to the threads),
/// thread t's workspace collects into bands[t]. Throws StudyStopped when `stop` was raised.
template <class F>
std::vector<RobustnessRow> parallelRows(std::size_t count, unsigned threads, F&& work,
                                        std::vector<BandCollector>* bands,
                                        const std::atomic<bool>* stop) {
    std::vector<std::vector<RobustnessRow>> parts(count);
    std::vector<Workspace> spaces(studyThreads(count, threads));
    if (bands) {
        bands->clear();
        bands->resize(spaces.size());
        for (std::size_t t = 0; t < spaces.size(); ++t) {
            spaces[t].band = &(*bands)[t];
        }
    }
    if (!runStudy(
            count, threads, [&](unsigned t, std::size_t j) { work(j, parts[j], spaces[t]); },
            stop)) {
        throw StudyStopped();
    }
    std::vector<RobustnessRow> rows;
    for (std::vector<RobustnessRow>& p : parts) {
        rows.insert(rows.end(), p.begin(), p.end());
    }
    return rows;
}

double quantile(std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    const auto i = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
    return v[std::min(v.size() - 1, i == 0 ? 0 : i - 1)];
}

MonteCarloSummary summarize(const std::vector<RobustnessRow>& rows, Controller c) {
    MonteCarloSummary s;
    std::vector<double> settling, peaks;
    int stable = 0;
    for (const RobustnessRow& r : rows) {
        if (r.controller != c) {
            continue;
        }
        ++s.arms;
        peaks.push_back(r.peakTorque);
        if (r.stable) {
            ++stable;
            if (r.settlingTime) { // an arm may come to rest off target: no settling time
                settling.push_back(*r.settlingTime);
            }
        }
        auto worse = [](std::optional<double>& worst, const std::optional<double>& v, bool abs) {
            if (v && (!worst || (abs ? std::abs(*v) < std::abs(*worst) : *v < *worst))) {
                worst = v;
            }
        };
        worse(s.worstGainMargin, r.gainMargin, false);
        worse(s.worstPhaseMargin, r.phaseMargin, true);
        worse(s.worstDelayMargin, r.delayMargin, false);
    }
    if (s.arms == 0) {
        return s;
    }
    s.fractionStable = static_cast<double>(stable) / s.arms;
    if (!settling.empty()) {
        s.medianSettlingTime = quantile(settling, 0.5);
        s.p95SettlingTime = quantile(settling, 0.95);
    }
    s.medianPeakTorque = quantile(peaks, 0.5);
    s.p95PeakTorque = quantile(peaks, 0.95);
    return s;
}

} // namespace

std::size_t studyControllers(const Design& design, Controller out[2]) {
    std::size_t n = 0;
    for (Controller c : {Controller::Deadbeat, Controller::Lqr}) {
        if (controllerUnavailable(design, c).empty()) {
            out[n++] = c;
        }
    }
    return n;
}

DesignInput realArmAt(const DesignInput& in, const RobustnessRow& row) {
    DesignInput real = in;
    RealArm& r = real.realArm;
    r.sameMass = r.sameLength = r.samePayload = false;
    r.mass = in.arm.mass * row.massRatio;
    r.length = in.arm.length * row.lengthRatio;
    r.payload = in.arm.payload * row.payloadRatio;
    r.friction = row.friction;
    real.sensor.delay = row.delay;
    return real;
}

void simulateOnRealArm(const DesignInput& real, const Design& design, const LinearModel& realModel,
                       const DiscreteModel& realSampled, Plant plant, const Controller* controllers,
                       SimulationResult* const* results, std::size_t count,
                       SimulationScratch& scratch) {
    if (plant == Plant::Nonlinear) {
        simulateTogether(real, design, plant, controllers, results, count, scratch);
        return;
    }
    Design linearOnReal = design; // the linear plant: the real arm's linearization
    linearOnReal.model = realModel;
    linearOnReal.discrete = realSampled;
    simulateTogether(real, linearOnReal, plant, controllers, results, count, scratch);
}

std::vector<RobustnessRow> drawRealArms(const DesignInput& in, int count, double spread,
                                        std::uint64_t seed) {
    if (count < 1 || count > 1000000 || !(spread >= 0.0 && spread < 1.0)) {
        throw std::invalid_argument("robustness: --monte-carlo must be in [1, 1000000] and "
                                    "--spread in [0, 1)");
    }
    // In order, so that the result does not depend on the threads.
    std::mt19937_64 generator(seed);
    std::uniform_real_distribution<double> unit(-1.0, 1.0), fraction(0.0, 1.0);
    std::vector<RobustnessRow> arms(static_cast<std::size_t>(count));
    for (RobustnessRow& a : arms) {
        a.massRatio = 1.0 + spread * unit(generator);
        a.lengthRatio = 1.0 + spread * unit(generator);
        a.payloadRatio = 1.0 + spread * unit(generator);
        a.friction = in.realArm.friction * fraction(generator);
        a.delay = in.sensor.delay * fraction(generator);
    }
    return arms;
}

std::vector<RobustnessRow> mismatchMap(const DesignInput& in, const GridSpec& massRatio,
                                       const GridSpec& second, SecondAxis axis, Plant plant,
                                       unsigned threads, bool margins,
                                       const std::atomic<bool>* stop) {
    requireValid(in, "robustness");
    const Design design = computeDesign(in);
    const auto nm = static_cast<std::size_t>(massRatio.count);
    const std::size_t total = nm * static_cast<std::size_t>(second.count);
    auto point = [&](std::size_t i) {
        RobustnessRow row;
        row.massRatio = massRatio.at(static_cast<int>(i % nm));
        const double s = second.at(static_cast<int>(i / nm));
        row.lengthRatio = axis == SecondAxis::LengthRatio ? s : 1.0;
        row.delay = axis == SecondAxis::Delay ? s : in.sensor.delay;
        row.friction = in.realArm.friction;
        return row;
    };
    for (std::size_t corner : {std::size_t{0}, total - 1}) { // the grid's extremes are valid
        requireReal(realArmAt(in, point(corner)),
                    axis == SecondAxis::Delay ? "robustness (--mass-ratio, --delay-range)"
                                              : "robustness (--mass-ratio, --length-ratio)");
    }
    std::vector<RobustnessRow> arms(total);
    for (std::size_t i = 0; i < total; ++i) {
        arms[i] = point(i);
    }
    return parallelRows(
        jobsFor(total), threads,
        [&](std::size_t j, std::vector<RobustnessRow>& out, Workspace& space) {
            simulateJob(in, design, plant, margins, arms, j, out, space);
        },
        nullptr, stop);
}

MonteCarloResult monteCarlo(const DesignInput& in, int count, double spread, std::uint64_t seed,
                            Plant plant, unsigned threads, RobustnessBand* band,
                            const std::atomic<bool>* stop) {
    requireValid(in, "robustness");
    const std::vector<RobustnessRow> arms = drawRealArms(in, count, spread, seed); // first
    const Design design = computeDesign(in);
    MonteCarloResult result;
    std::vector<BandCollector> bands;
    result.rows = parallelRows(
        jobsFor(arms.size()), threads,
        [&](std::size_t j, std::vector<RobustnessRow>& out, Workspace& space) {
            simulateJob(in, design, plant, true, arms, j, out, space);
        },
        band ? &bands : nullptr, stop);
    if (band) {
        for (std::size_t t = 1; t < bands.size(); ++t) {
            bands[0].merge(bands[t]);
        }
        Controller controllers[2];
        const std::size_t used = studyControllers(design, controllers);
        *band = bands[0].band(count, spread, seed, plant, controllers, used);
    }
    if (design.deadbeat.ok()) {
        result.deadbeat = summarize(result.rows, Controller::Deadbeat);
    }
    if (design.lqr.ok()) {
        result.lqr = summarize(result.rows, Controller::Lqr);
    }
    return result;
}

} // namespace armtune
