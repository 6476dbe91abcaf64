#include "control_law.h"

#include <stdexcept>
#include <string>

namespace armtune {

ControlLaw controlLaw(const Design& design, Controller controller) {
    const std::string unavailable = controllerUnavailable(design, controller);
    if (!unavailable.empty()) {
        throw std::invalid_argument(unavailable);
    }
    ControlLaw law;
    switch (controller) {
    case Controller::None:
        law.constant = design.holdingTorque;
        break;
    case Controller::Deadbeat: {
        const DeadbeatDesign& d = *design.deadbeat.value;
        law.gain = d.K;
        law.constant = d.feedForward;
        break;
    }
    case Controller::Lqr: {
        const LqrDesign& d = *design.lqr.value;
        law.gain = d.K;
        law.constant = d.feedForward;
        break;
    }
    case Controller::LqrFinite: {
        const FiniteHorizonLqr& d = *design.finiteLqr.value;
        law.gains = d.gains.data();
        law.feedForward = d.feedForward.data();
        law.size = d.gains.size();
        law.after = d.holdingTorque;
        law.table = true;
        break;
    }
    }
    return law;
}

} // namespace armtune
