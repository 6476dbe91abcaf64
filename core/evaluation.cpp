#include "evaluation.h"

namespace armtune {

Evaluation evaluate(const DesignInput& input) {
    Evaluation e;
    e.input = input;
    e.design = computeDesign(input);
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
