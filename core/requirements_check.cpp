#include "requirements_check.h"

#include "arm_model.h"
#include "discretization.h"
#include "number_format.h"
#include "robustness_draw.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace armtune {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

RequirementMeasure none(std::string why) { return {std::nullopt, std::move(why), false}; }

/// The margins' figures: +infinity where a margin does not exist because nothing limits it.
RequirementMeasure measureLoop(const Requirement& r, const RequirementSubject& s) {
    if (!s.margins) {
        return none("no constant loop to break (a law whose gain changes with time)");
    }
    const LoopMargins& m = *s.margins;
    if (!m.stable) {
        return none("the loop is unstable");
    }
    switch (r.kind) {
    case RequirementKind::GainMargin:
        return {m.gainMargin.value_or(kInf), {}, false};
    case RequirementKind::PhaseMargin:
        return {m.phaseMargin.value_or(kInf), {}, false};
    case RequirementKind::DelayMargin:
        return {r.inSamples ? m.delayMarginSamples.value_or(kInf) : m.delayMargin.value_or(kInf),
                {},
                false};
    default:
        return {m.sensitivityPeak, {}, false};
    }
}

/// The worse of two measures for `r`: a missing value is the worst.
bool worse(const Requirement& r, const RequirementMeasure& a, const RequirementMeasure& b) {
    if (a.vacuous || b.vacuous) {
        return b.vacuous && !a.vacuous;
    }
    if (!a.value || !b.value) {
        return !a.value && b.value;
    }
    return isUpperBound(r.kind) ? *a.value > *b.value : *a.value < *b.value;
}

/// The three values of a dimension from lo to hi (one when it has no width).
std::vector<double> span(double lo, double hi) {
    return hi > lo ? std::vector<double>{lo, 0.5 * (lo + hi), hi} : std::vector<double>{lo};
}

} // namespace

RequirementMeasure measureRequirement(const Requirement& r, const RequirementSubject& s) {
    if (!s.result || !s.metrics) {
        return none("the controller could not be designed");
    }
    if (r.kind == RequirementKind::GainMargin || r.kind == RequirementKind::PhaseMargin ||
        r.kind == RequirementKind::DelayMargin || r.kind == RequirementKind::SensitivityPeak) {
        return measureLoop(r, s);
    }
    if (s.result->status != SimulationStatus::Completed) {
        return none("the response diverges");
    }
    const ResponseMetrics& m = *s.metrics;
    switch (r.kind) {
    case RequirementKind::Settling:
        return m.settlingTime ? RequirementMeasure{m.settlingTime, {}, false}
                              : none("never settles before the first disturbance or the end");
    case RequirementKind::Rise:
        return m.riseTime ? RequirementMeasure{m.riseTime, {}, false}
                          : none("never rises to 90 % of the step");
    case RequirementKind::Overshoot:
        return m.overshoot ? RequirementMeasure{m.overshoot, {}, false}
                           : none("no step to overshoot");
    case RequirementKind::SteadyError:
        return m.steadyStateError ? RequirementMeasure{std::abs(*m.steadyStateError), {}, false}
                                  : none("not at rest at the end");
    case RequirementKind::PeakTorque:
        return {m.peakTorque, {}, false};
    case RequirementKind::Recovery: {
        const std::size_t count = s.result->time.size();
        double worst = -kInf;
        for (std::size_t i = 0; i < m.recoveryTimes.size(); ++i) {
            const std::size_t k = s.result->disturbanceSamples[i];
            if (k == 0 || k >= count) {
                continue; // at the start (no recovery to measure) or after the end
            }
            if (!m.recoveryTimes[i]) {
                return none("does not recover from disturbance " + std::to_string(i + 1) +
                            " before the next one or the end");
            }
            worst = std::max(worst, *m.recoveryTimes[i]);
        }
        if (worst == -kInf) {
            return {std::nullopt, "no disturbance within the duration", true};
        }
        return {worst, {}, false};
    }
    default:
        return none("?");
    }
}

double requirementViolation(const Requirement& r, const RequirementMeasure& m) {
    if (m.vacuous) {
        return 0.0;
    }
    if (!m.value) {
        return kMissingViolation;
    }
    const double scale = std::max(std::abs(r.bound), 1e-12);
    const double excess = isUpperBound(r.kind) ? *m.value - r.bound : r.bound - *m.value;
    return excess > 0.0 ? excess / scale : 0.0;
}

std::vector<BoxPoint> boxPoints(const DesignInput& in) {
    const RobustBox& b = in.robust;
    const double tau = in.sensor.delay;
    std::vector<BoxPoint> points;
    for (double d : span(tau, std::max(tau, b.delayMax))) {
        for (double p : span(0.0, b.payloadMax)) {
            for (double l : span(1.0 - b.lengthSpread, 1.0 + b.lengthSpread)) {
                for (double m : span(1.0 - b.massSpread, 1.0 + b.massSpread)) {
                    points.push_back({m, l, p, d});
                }
            }
        }
    }
    return points;
}

DesignInput realArmAtBoxPoint(const DesignInput& in, const BoxPoint& p) {
    DesignInput real = in;
    RealArm& r = real.realArm;
    const ArmParameters actual = realArmParameters(in); // damping and gravity as the real arm's
    r.sameMass = r.sameLength = r.samePayload = r.sameDamping = r.sameGravity = false;
    r.mass = in.arm.mass * p.massRatio;
    r.length = in.arm.length * p.lengthRatio;
    r.payload = in.arm.payload + p.payload;
    r.damping = actual.damping;
    r.gravity = actual.gravity;
    real.sensor.delay = p.delay;
    return real;
}

std::string describeBoxPoint(const DesignInput& in, const BoxPoint& p) {
    const RobustBox& b = in.robust;
    std::string text;
    auto add = [&](const std::string& part) { text += (text.empty() ? "" : ", ") + part; };
    if (b.massSpread > 0) {
        add("mass x" + formatNumber(p.massRatio, 6));
    }
    if (b.lengthSpread > 0) {
        add("length x" + formatNumber(p.lengthRatio, 6));
    }
    if (b.payloadMax > 0) {
        add("payload +" + formatNumber(p.payload, 6) + " kg");
    }
    if (b.delayMax > in.sensor.delay) {
        add("delay " + formatNumber(p.delay, 6) + " s");
    }
    return text.empty() ? "the design itself (the box is a point)" : text;
}

std::vector<RequirementResult>
checkRequirements(const DesignInput& in, const Design& design, Controller c, Plant plant,
                  const std::vector<Requirement>& requirements, const SimulationResult* nominal,
                  const ControllerMargins* nominalMargins, const ResponseMetrics* nominalMetrics) {
    std::vector<const Requirement*> enabled;
    bool anyRobust = false;
    for (const Requirement& r : requirements) {
        if (r.enabled) {
            enabled.push_back(&r);
            anyRobust = anyRobust || r.robust;
        }
    }
    std::vector<RequirementResult> results;
    if (enabled.empty()) {
        return results;
    }
    const std::string unavailable = controllerUnavailable(design, c);
    const bool designed = unavailable.empty();
    SimulationResult ownResult;
    SimulationScratch scratch;
    if (designed && !nominal) {
        simulate(in, design, plant, c, ownResult, scratch);
        nominal = &ownResult;
    }
    ControllerMargins ownMargins;
    if (!nominalMargins) {
        ownMargins = controllerMargins(in, design);
        nominalMargins = &ownMargins;
    }
    ResponseMetrics metrics;
    if (designed && !(nominalMetrics && nominal != &ownResult)) {
        metrics = computeMetrics(*nominal, in, design.holdingTorque);
        nominalMetrics = &metrics;
    }
    const std::optional<LoopMargins>& loop = nominalMargins->of(c);
    const RequirementSubject subject{designed ? nominal : nullptr,
                                     designed ? nominalMetrics : nullptr, loop ? &*loop : nullptr,
                                     in.period};
    for (const Requirement* r : enabled) {
        RequirementResult res;
        res.requirement = *r;
        res.controller = c;
        res.where = r->robust ? "the design's own real arm" : "";
        res.measure = designed ? measureRequirement(*r, subject) : none(unavailable);
        results.push_back(std::move(res));
    }

    if (anyRobust && designed) {
        const std::vector<BoxPoint> points = boxPoints(in);
        SimulationResult real;
        for (std::size_t i = 0; i < points.size(); ++i) {
            const DesignInput arm = realArmAtBoxPoint(in, points[i]);
            const LinearModel model = linearize(realArmParameters(arm), design.operatingPoint);
            const DiscreteModel sampled = discretize(model, arm.period);
            SimulationResult* target = &real;
            simulateOnRealArm(arm, design, model, sampled, plant, &c, &target, 1, scratch);
            const ResponseMetrics m = computeMetrics(real, arm, design.holdingTorque);
            const ControllerMargins margins = controllerMarginsOnRealArm(arm, design);
            const std::optional<LoopMargins>& l = margins.of(c);
            const RequirementSubject s{&real, &m, l ? &*l : nullptr, arm.period};
            for (RequirementResult& res : results) {
                if (!res.requirement.robust) {
                    continue;
                }
                // The worst of the design's own real arm and the box's arms.
                const RequirementMeasure here = measureRequirement(res.requirement, s);
                if (worse(res.requirement, here, res.measure)) {
                    res.measure = here;
                    res.where = describeBoxPoint(in, points[i]);
                }
                res.points = static_cast<int>(points.size());
            }
        }
    }
    for (RequirementResult& res : results) {
        res.violation = requirementViolation(res.requirement, res.measure);
        res.pass = res.violation == 0.0 && (res.measure.vacuous || res.measure.value.has_value());
    }
    return results;
}

bool allPass(const std::vector<RequirementResult>& results) {
    return std::all_of(results.begin(), results.end(),
                       [](const RequirementResult& r) { return r.pass; });
}

std::string measureText(const RequirementResult& r) {
    if (!r.measure.value) {
        return r.measure.why;
    }
    const double v = *r.measure.value;
    if (std::isinf(v)) {
        return "infinite"; // in words: a margin nothing limits (no crossover)
    }
    const std::string unit = requirementUnit(r.requirement);
    return formatNumber(v, 6) + (unit.empty() ? "" : " " + unit);
}

} // namespace armtune
