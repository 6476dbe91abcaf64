#include "evaluation.h"

#include "arm_model.h"
#include "fields.h"
#include "number_format.h"
#include "validation.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace armtune {

bool sameDesign(const DesignInput& a, const DesignInput& b) {
    if (!sameFields(a, b, FieldEffect::Design) || !sameFields(a, b, FieldEffect::OperatingPoint)) {
        return false;
    }
    // The simulation's fields that the controllers beyond the paper are designed with (equal
    // switches: the Design fields above include them).
    const ControllerOptions& c = a.controllers;
    const SimulationOptions &sa = a.simulation, &sb = b.simulation;
    return (!c.compensateDelay || a.sensor.delay == b.sensor.delay) &&
           (!c.scheduled || sa.initialAngle == sb.initialAngle) &&
           (!c.minTime ||
            (sa.limitTorque == sb.limitTorque && sa.maxTorque == sb.maxTorque &&
             sa.initialAngle == sb.initialAngle && sa.initialVelocity == sb.initialVelocity));
}

Evaluation evaluate(const DesignInput& input, const Evaluation* previous) {
    Evaluation e;
    evaluate(input, previous, e);
    return e;
}

void evaluate(const DesignInput& input, const Evaluation* previous, Evaluation& e) {
    requireValid(input, "evaluate");
    evaluateValid(input, previous, e);
}

void evaluateValid(const DesignInput& input, const Evaluation* previous, Evaluation& e) {
    const bool reuse = previous && sameDesign(previous->input, input);
    if (reuse) {
        e.design = previous->design;
    } else {
        e.design = computeValidDesign(input);
    }
    e.input = input;
    e.diagnostics = diagnose(input, e.design);
    // The margins depend on the design and the computation delay only.
    if (reuse && previous->input.sensor.delay == input.sensor.delay) {
        e.margins = previous->margins;
    } else {
        e.margins = controllerMargins(input, e.design);
    }
    // Each plant's available controllers are integrated together (simulateTogether).
    for (Plant p : kPlants) {
        Controller together[kControllers.size()];
        SimulationResult* results[kControllers.size()];
        std::size_t count = 0;
        for (Controller c : kControllers) {
            Response& r = e.responses[Evaluation::index(c, p)];
            r.controller = c;
            r.plant = p;
            r.result.error = controllerUnavailable(e.design, c);
            r.metrics = ResponseMetrics{};
            if (!r.result.error.empty()) {
                r.result.value.reset();
                continue;
            }
            if (!r.result.value) {
                r.result.value.emplace();
            }
            together[count] = c;
            results[count] = &*r.result.value;
            ++count;
        }
        for (std::size_t first = 0; first < count; first += kSimulationLanes) {
            simulateTogether(input, e.design, p, together + first, results + first,
                             std::min(kSimulationLanes, count - first), e.scratch);
        }
        for (Controller c : kControllers) {
            Response& r = e.responses[Evaluation::index(c, p)];
            if (r.result.value) {
                r.metrics = computeMetrics(*r.result.value, input, e.design.holdingTorque);
            }
        }
    }
    for (Controller c : kControllers) {
        std::vector<RequirementResult>& verdicts = e.requirements[static_cast<std::size_t>(c)];
        verdicts.clear();
        const Response& r = e.responses[Evaluation::index(c, Plant::Nonlinear)];
        if (!input.requirements.empty() && r.result.value) {
            verdicts = checkRequirements(input, e.design, c, Plant::Nonlinear, input.requirements,
                                         &*r.result.value, &e.margins, &r.metrics);
        }
    }
}

namespace {

/// True when the finite-horizon response `r` is still moving when its horizon of `end`
/// seconds runs out: it has not settled by then, or an event from then on finds no way back.
bool outlivesHorizon(const Response& r, const DesignInput& in, double end) {
    if (!r.result.ok() || r.result.value->status != SimulationStatus::Completed) {
        return false; // said already, or not designed
    }
    const ResponseMetrics& m = r.metrics;
    if (!m.settlingTime || *m.settlingTime > end) {
        return true;
    }
    for (std::size_t i = 0; i < in.disturbances.size() && i < m.recoveryTimes.size(); ++i) {
        const double t = in.disturbances[i].time;
        if (t + (m.recoveryTimes[i] ? *m.recoveryTimes[i] : INFINITY) > end &&
            t < in.simulation.duration) {
            return true;
        }
    }
    return false;
}

} // namespace

std::vector<std::string> Evaluation::warnings() const {
    std::vector<std::string> all = diagnostics.warnings;
    if (design.minTime.ok() && !design.minTime.value->plan.note.empty()) {
        all.push_back(design.minTime.value->plan.note); // an LP stopped at its budget
    }
    for (const Response& r : responses) {
        if (r.result.ok() && r.result.value->status != SimulationStatus::Completed) {
            all.push_back(r.result.value->message);
        }
    }
    if (std::string off = offTargetWarning(); !off.empty()) {
        all.push_back(std::move(off));
    }
    if (std::string finite = finiteHorizonWarning(); !finite.empty()) {
        all.push_back(std::move(finite));
    }
    return all;
}

std::string Evaluation::offTargetWarning() const {
    if (input.linearization != Linearization::AtTheta0 ||
        input.holdingTorque != HoldingTorque::LinearModel) {
        return {}; // linearized at the target, or holding it with the real arm's torque
    }
    // The band of the settling time (metrics.cpp): 2 % of the step, or of the target.
    const double step = std::abs(input.setpoint - input.simulation.initialAngle);
    const double band =
        kSettlingBand * (step > 1e-9 ? step : std::max(std::abs(input.setpoint), 0.01));
    std::string settled;
    for (Controller c : {Controller::Deadbeat, Controller::Lqr, Controller::LqrFinite}) {
        const Response& r = response(c, Plant::Nonlinear);
        const std::optional<double>& error = r.metrics.steadyStateError;
        if (r.result.ok() && r.result.value->status == SimulationStatus::Completed && error &&
            std::abs(*error) > band) {
            settled += controllerWords(c) + std::string(" at ") +
                       formatNumber(input.setpoint + *error, 3) + " rad; ";
        }
    }
    if (settled.empty()) {
        return {};
    }
    return "the nonlinear arm settles off target (" + settled +
           "for theta_r = " + formatNumber(input.setpoint, 6) +
           " rad): the holding torque u_ss = " + formatNumber(design.holdingTorque, 4) +
           " N m is the model's linearized at theta_0 = " + formatNumber(input.theta0, 6) +
           " rad, the real arm needs " +
           formatNumber(gravityTorque(realArmParameters(input), input.setpoint), 4) +
           " N m there: linearize at the setpoint or choose the holding torque of the real arm";
}

std::string Evaluation::finiteHorizonWarning() const {
    // The finite horizon's gains end at N T, F(N) = 0: from there the arm runs open loop
    // (issue 11.21). Said when that happens before the response is done.
    const double end = input.horizon * input.period;
    if (end >= simulatedSpan(input)) {
        return {};
    }
    std::string plants;
    for (Plant p : kPlants) {
        if (outlivesHorizon(response(Controller::LqrFinite, p), input, end)) {
            plants += std::string(plants.empty() ? "" : " and ") +
                      (p == Plant::Linear ? "the linear model" : "the nonlinear arm");
        }
    }
    if (plants.empty()) {
        return {};
    }
    return "LQR, finite horizon: its N = " + std::to_string(input.horizon) + " samples end at " +
           formatNumber(end, 4) + " s, before the response on " + plants +
           " has settled; from then on the arm runs open loop: raise N (up to " +
           formatNumber(findField("horizon")->range.max) + ") or use the steady-state LQR";
}

} // namespace armtune
