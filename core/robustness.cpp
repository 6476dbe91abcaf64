#include "robustness.h"

#include "fields.h"
#include "metrics.h"
#include "robustness_draw.h"
#include "validation.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>

namespace armtune {

namespace {

/// The design's laws on `real`: on the nonlinear plant the input's real arm is `real`; on the
/// linear plant the model is replaced by the real arm's linearization (the gains kept).
void simulateReal(const DesignInput& real, const Design& design, Plant plant,
                  std::vector<RobustnessRow>& out, RobustnessRow row) {
    const ArmParameters arm = realArmParameters(real);
    const LinearModel realModel = linearize(arm, design.operatingPoint);
    const DiscreteModel realSampled = discretize(realModel, real.period);
    const DelayedPlant loop = delayedPlant(realModel, realSampled, real.sensor.delay);
    const LoopSweep sweep = loopSweep(loop); // shared by both gains
    Controller controllers[2];
    std::size_t count = 0;
    for (Controller c : {Controller::Deadbeat, Controller::Lqr}) {
        if (controllerUnavailable(design, c).empty()) {
            controllers[count++] = c;
        }
    }
    // Both responses integrated together, in two lanes.
    SimulationResult results[2];
    SimulationResult* targets[2] = {&results[0], &results[1]};
    SimulationScratch scratch;
    simulateOnRealArm(real, design, realModel, realSampled, plant, controllers, targets, count,
                      scratch);
    for (std::size_t i = 0; i < count; ++i) {
        const Controller c = controllers[i];
        const ResponseMetrics m = computeMetrics(results[i], real, design.holdingTorque);
        row.controller = c;
        // Stable: it did not diverge and came to rest (on target or not: the model's holding
        // torque does not hold a different arm at theta_r).
        row.stable =
            results[i].status == SimulationStatus::Completed && m.steadyStateError.has_value();
        row.settlingTime = m.settlingTime;
        row.overshoot = m.overshoot;
        row.peakTorque = m.peakTorque;
        row.cost = m.cost;
        const Eigen::RowVector2d K =
            c == Controller::Deadbeat ? design.deadbeat.value->K : design.lqr.value->K;
        const LoopMargins lm = loopMargins(loop, K, sweep);
        row.gainMargin = lm.gainMargin;
        row.phaseMargin = lm.phaseMargin;
        row.delayMargin = lm.delayMargin;
        out.push_back(row);
    }
}

void requireReal(const DesignInput& real, const char* what) {
    const std::vector<ValidationIssue> issues = validate(real);
    if (!issues.empty()) {
        throw std::invalid_argument(std::string(what) + ": " + describe(issues));
    }
}

/// Runs work(i, rows) for i < count on `threads` threads, each into its own rows, then joins
/// them in order.
template <class F>
std::vector<RobustnessRow> parallelRows(std::size_t count, unsigned threads, F&& work) {
    if (threads == 0) {
        threads = std::max(1u, std::thread::hardware_concurrency());
    }
    threads =
        static_cast<unsigned>(std::min<std::size_t>(threads, std::max<std::size_t>(1, count)));
    std::vector<std::vector<RobustnessRow>> parts(threads);
    const std::size_t chunk = (count + threads - 1) / threads;
    auto run = [&](unsigned t) {
        for (std::size_t i = t * chunk; i < std::min(count, (t + 1) * chunk); ++i) {
            work(i, parts[t]);
        }
    };
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t) {
        pool.emplace_back(run, t);
    }
    run(0);
    for (std::thread& t : pool) {
        t.join();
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
                                       unsigned threads) {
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
    return parallelRows(total, threads, [&](std::size_t i, std::vector<RobustnessRow>& out) {
        const RobustnessRow row = point(i);
        simulateReal(realArmAt(in, row), design, plant, out, row);
    });
}

MonteCarloResult monteCarlo(const DesignInput& in, int count, double spread, std::uint64_t seed,
                            Plant plant, unsigned threads) {
    requireValid(in, "robustness");
    const std::vector<RobustnessRow> arms = drawRealArms(in, count, spread, seed); // first
    const Design design = computeDesign(in);
    MonteCarloResult result;
    result.rows =
        parallelRows(arms.size(), threads, [&](std::size_t i, std::vector<RobustnessRow>& out) {
            simulateReal(realArmAt(in, arms[i]), design, plant, out, arms[i]);
        });
    if (design.deadbeat.ok()) {
        result.deadbeat = summarize(result.rows, Controller::Deadbeat);
    }
    if (design.lqr.ok()) {
        result.lqr = summarize(result.rows, Controller::Lqr);
    }
    return result;
}

} // namespace armtune
