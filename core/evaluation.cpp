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
    for (Controller c : kControllers) {
        for (Plant p : kPlants) {
            Response& r = e.responses[Evaluation::index(c, p)];
            r.controller = c;
            r.plant = p;
            r.result.error.clear();
            if (!r.result.value) {
                r.result.value.emplace();
            }
            try {
                simulate(input, e.design, p, c, *r.result.value);
                r.metrics = computeMetrics(*r.result.value, input, e.design.holdingTorque);
            } catch (const std::invalid_argument& ex) {
                r.result.value.reset();
                r.result.error = ex.what();
                r.metrics = ResponseMetrics{};
            }
        }
    }
}

} // namespace armtune
