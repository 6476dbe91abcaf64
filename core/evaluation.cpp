#include "evaluation.h"

#include "fields.h"
#include "validation.h"

#include <stdexcept>

namespace armtune {

bool sameDesign(const DesignInput& a, const DesignInput& b) {
    return sameFields(a, b, FieldEffect::Design) && sameFields(a, b, FieldEffect::OperatingPoint);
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
