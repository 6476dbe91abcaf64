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
    e.input = input;
    if (previous && sameDesign(previous->input, input)) {
        const std::vector<ValidationIssue> issues = validate(input);
        if (!issues.empty()) {
            throw std::invalid_argument("evaluate: " + describe(issues));
        }
        e.design = previous->design;
    } else {
        e.design = computeDesign(input);
    }
    for (Controller c : kControllers) {
        for (Plant p : kPlants) {
            Response& r = e.responses[Evaluation::index(c, p)];
            r.controller = c;
            r.plant = p;
            try {
                r.result.value = simulate(input, e.design, p, c);
                r.metrics = computeMetrics(*r.result.value, input, e.design.holdingTorque);
            } catch (const std::invalid_argument& ex) {
                r.result.error = ex.what();
            }
        }
    }
    return e;
}

} // namespace armtune
