#include "evaluation.h"

#include "validation.h"

#include <stdexcept>

namespace armtune {

bool sameDesign(const DesignInput& a, const DesignInput& b) {
    return a.arm == b.arm && a.operatingPoint() == b.operatingPoint() && a.period == b.period &&
           a.setpoint == b.setpoint && a.q1 == b.q1 && a.q2 == b.q2 && a.r == b.r &&
           a.horizon == b.horizon && a.holdingTorque == b.holdingTorque;
}

Evaluation evaluate(const DesignInput& input, const Evaluation* previous) {
    Evaluation e;
    evaluate(input, previous, e);
    return e;
}

void evaluate(const DesignInput& input, const Evaluation* previous, Evaluation& e) {
    if (previous && sameDesign(previous->input, input)) {
        const std::vector<ValidationIssue> issues = validate(input);
        if (!issues.empty()) {
            throw std::invalid_argument("evaluate: " + describe(issues));
        }
        e.design = previous->design;
    } else {
        e.design = computeDesign(input);
    }
    e.input = input;
    e.diagnostics = diagnose(input, e.design);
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
        simulateTogether(input, e.design, p, together, results, count, e.scratch);
        for (Controller c : kControllers) {
            Response& r = e.responses[Evaluation::index(c, p)];
            if (r.result.value) {
                r.metrics = computeMetrics(*r.result.value, input, e.design.holdingTorque);
            }
        }
    }
}

std::vector<std::string> Evaluation::warnings() const {
    std::vector<std::string> all = diagnostics.warnings;
    for (const Response& r : responses) {
        if (r.result.ok() && r.result.value->status != SimulationStatus::Completed) {
            all.push_back(r.result.value->message);
        }
    }
    return all;
}

} // namespace armtune
