#include "simulation.h"

#include "control_law.h"
#include "simulation_lanes.h"

#include <cmath>
#include <stdexcept>

namespace armtune {

namespace {

/// The numbers of one simulateTogether() call, from `in` and `design`.
SimulationPlan simulationPlan(const DesignInput& in, const Design& design, Plant plant,
                              const ControlLaw* laws) {
    SimulationPlan plan;
    plan.plant = plant;
    plan.period = in.period;
    plan.samples = static_cast<std::size_t>(std::llround(in.simulation.duration / in.period));
    plan.substeps = in.simulation.substeps;
    plan.substep = in.period / plan.substeps;
    plan.limitTorque = in.simulation.limitTorque;
    plan.maxTorque = in.simulation.maxTorque;
    plan.initialAngle = in.simulation.initialAngle;
    plan.initialVelocity = in.simulation.initialVelocity;
    plan.finePoints =
        plan.samples * static_cast<std::size_t>(plan.substeps) + 1 + in.disturbances.size();
    plan.laws = laws;
    plan.model = design.model;
    // eq. (1) as armAcceleration(): theta'' = c2 (u - b omega) - a sin(theta).
    plan.arm = {inverseInertia(in.arm), gravityCoefficient(in.arm), in.arm.damping};
    return plan;
}

/// The buffers the substeps of `plan` read: the linear model's table or the nonlinear lanes'
/// discard, and the substeps' offsets from the sample.
void fillSubstepBuffers(const SimulationPlan& plan, const Design& design,
                        SimulationScratch& scratch) {
    const auto points = static_cast<std::size_t>(plan.substeps);
    if (plan.plant == Plant::Linear) {
        fillLinearSubsteps(design.model, design.discrete, plan.substeps, plan.substep,
                           scratch.linear);
    } else {
        scratch.discard.resize(points);
    }
    // The last offset is not used: the sample time is k T itself.
    scratch.offsets.resize(points + 1);
    for (std::size_t s = 0; s < scratch.offsets.size(); ++s) {
        scratch.offsets[s] = static_cast<double>(s) * plan.substep;
    }
}

} // namespace

std::string controllerUnavailable(const Design& design, Controller controller) {
    const std::string* error = nullptr;
    switch (controller) {
    case Controller::None:
        return {};
    case Controller::Deadbeat:
        error = &design.deadbeat.error;
        break;
    case Controller::Lqr:
        error = &design.lqr.error;
        break;
    case Controller::LqrFinite:
        error = &design.finiteLqr.error;
        break;
    }
    if (!error || error->empty()) {
        return {};
    }
    return std::string("simulate: controller '") + toString(controller) +
           "' is not available: " + *error;
}

SimulationResult simulate(const DesignInput& in, const Design& design, Plant plant,
                          Controller controller) {
    SimulationResult res;
    SimulationScratch scratch;
    simulate(in, design, plant, controller, res, scratch);
    return res;
}

void simulate(const DesignInput& in, const Design& design, Plant plant, Controller controller,
              SimulationResult& res, SimulationScratch& scratch) {
    SimulationResult* out[] = {&res};
    simulateTogether(in, design, plant, &controller, out, 1, scratch);
}

void simulateTogether(const DesignInput& in, const Design& design, Plant plant,
                      const Controller* controllers, SimulationResult* const* results,
                      std::size_t count, SimulationScratch& scratch) {
    if (count > kSimulationLanes) {
        throw std::invalid_argument("simulateTogether: at most " +
                                    std::to_string(kSimulationLanes) + " responses at once, not " +
                                    std::to_string(count));
    }
    ControlLaw laws[kSimulationLanes];
    for (std::size_t l = 0; l < count; ++l) {
        laws[l] = controlLaw(design, controllers[l]); // throws before anything is written
    }
    const SimulationPlan plan = simulationPlan(in, design, plant, laws);
    fillDisturbanceGrid(in, plan.samples, scratch.disturbances);
    SimulationLanes lanes(plan, scratch, controllers, results, count);
    fillSubstepBuffers(plan, design, scratch);
    for (std::size_t k = 0;; ++k) {
        lanes.sample(k);
        if (k == plan.samples || lanes.running() == 0) {
            break;
        }
        lanes.advance(k);
    }
    lanes.close();
}

const char* toString(Plant plant) { return enumName(plant); }

const char* toString(Controller controller) { return enumName(controller); }

Plant parsePlant(const std::string& name) { return parseEnum<Plant>(name, "parsePlant", "plant"); }

Controller parseController(const std::string& name) {
    return parseEnum<Controller>(name, "parseController", "controller");
}

} // namespace armtune
