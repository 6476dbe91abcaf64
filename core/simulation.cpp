#include "simulation.h"

#include "control_law.h"
#include "delay_split.h"
#include "simulation_lanes.h"

#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>

namespace armtune {

namespace {

/// The steps of one sampling period of `plan`, split at the delay's switch (splitDelay()).
void planSteps(SimulationPlan& plan) {
    const int S = plan.substeps;
    const double h = plan.substep, f = plan.delayFraction;
    std::size_t g = 0;
    if (f == 0.0) {
        plan.groups[g++] = {h, S, false};
        plan.points = static_cast<std::size_t>(S);
        plan.switchPoint = 0;
        plan.groupCount = g;
        return;
    }
    int j = static_cast<int>(std::floor(f / h)); // whole substeps before the switch
    double partial = f - j * h;
    if (partial <= 1e-9 * h) {
        partial = 0.0;
    } else if (h - partial <= 1e-9 * h) {
        ++j;
        partial = 0.0;
    }
    if (j > 0) {
        plan.groups[g++] = {h, j, true};
    }
    if (partial > 0.0) {
        plan.groups[g++] = {partial, 1, true};
        plan.groups[g++] = {(j + 1) * h - f, 1, false};
        if (S - j - 1 > 0) {
            plan.groups[g++] = {h, S - j - 1, false};
        }
    } else if (S - j > 0) {
        plan.groups[g++] = {h, S - j, false};
    }
    plan.groupCount = g;
    plan.points = static_cast<std::size_t>(S) + (partial > 0.0 ? 1 : 0);
    plan.switchPoint = static_cast<std::size_t>(j) + (partial > 0.0 ? 1 : 0);
}

/// The delay as whole periods and a fraction; a fraction within 1e-9 T of 0 or T is rounded.
/// eq. (1)'s coefficients of `arm`.
ArmCoefficients armCoefficients(const ArmParameters& arm) {
    return {inverseInertia(arm), gravityCoefficient(arm), arm.damping};
}

/// The numbers of one simulateTogether() call, from `in` and `design`.
SimulationPlan simulationPlan(const DesignInput& in, const Design& design, Plant plant,
                              const ControlLaw* laws) {
    SimulationPlan plan;
    plan.plant = plant;
    plan.period = in.period;
    plan.samples = responseSamples(in);
    plan.substeps = in.simulation.substeps;
    plan.substep = in.period / plan.substeps;
    plan.limitTorque = in.simulation.limitTorque;
    plan.maxTorque = in.simulation.maxTorque;
    plan.initialAngle = in.simulation.initialAngle;
    plan.initialVelocity = in.simulation.initialVelocity;
    plan.laws = laws;
    plan.model = design.model;
    // eq. (1) as armAcceleration(), on the real arm: theta'' = c2 (u - b omega) - a sin(theta).
    const ArmCoefficients real = armCoefficients(realArmParameters(in));
    for (ArmCoefficients& lane : plan.arms) {
        lane = real;
    }
    plan.friction = plant == Plant::Nonlinear ? in.realArm.friction : 0.0;
    const DelaySplit delay = splitDelay(in.sensor.delay, in.period);
    plan.delaySamples = delay.wholeSamples;
    plan.delayFraction = delay.fraction;
    planSteps(plan);
    // Before the first command arrives the joint holds the arm at rest at its initial angle,
    // as the controller's model says: on the linear plant its equilibrium, on the nonlinear
    // one the model's gravity torque.
    plan.preTorque =
        holdingTorque(in.arm, design.model, in.simulation.initialAngle,
                      plant == Plant::Linear ? HoldingTorque::LinearModel : HoldingTorque::RealArm);
    plan.finePoints = plan.samples * plan.points + 1 + in.disturbances.size();
    const int counts = in.sensor.encoderCounts;
    plan.quantum = counts > 0 ? 2.0 * kPi / counts : 0.0;
    plan.differenceVelocity = in.sensor.velocity == VelocitySource::Difference;
    plan.measures = !in.sensor.ideal();
    return plan;
}

/// The angle noise of every sample: the same seed gives the same draws, in sample order, on
/// either plant and for every controller.
void fillNoise(const DesignInput& in, std::size_t samples, std::vector<double>& noise) {
    noise.resize(samples + 1);
    std::mt19937_64 generator(static_cast<std::uint64_t>(in.sensor.seed));
    std::normal_distribution<double> normal(0.0, in.sensor.noise);
    for (double& n : noise) {
        n = normal(generator);
    }
}

/// The linear plant from t_k to each point up to the delay's switch, and from the switch on.
void fillSplitLinear(const SimulationPlan& plan, SimulationScratch& scratch) {
    const auto fill = [&plan](LinearSubsteps& table, const double* tau, std::size_t n) {
        for (std::vector<double>* v :
             {&table.g00, &table.g01, &table.h0, &table.g10, &table.g11, &table.h1}) {
            v->resize(n);
        }
        for (std::size_t i = 0; i < n; ++i) {
            const DiscreteModel d = discretize(plan.model, tau[i]);
            table.g00[i] = d.G(0, 0);
            table.g01[i] = d.G(0, 1);
            table.h0[i] = d.H(0);
            table.g10[i] = d.G(1, 0);
            table.g11[i] = d.G(1, 1);
            table.h1[i] = d.H(1);
        }
    };
    const std::vector<double>& offsets = scratch.offsets;
    fill(scratch.linearBefore, offsets.data() + 1, plan.switchPoint);
    std::vector<double> after(offsets.begin() + 1 + static_cast<std::ptrdiff_t>(plan.switchPoint),
                              offsets.end());
    for (double& tau : after) {
        tau -= plan.delayFraction;
    }
    fill(scratch.linearAfter, after.data(), after.size());
}

/// The buffers the substeps of `plan` read: the linear model's table or the nonlinear lanes'
/// discard, the points' offsets from the sample, and the noise.
void fillSubstepBuffers(const DesignInput& in, SimulationPlan& plan, const Design& design,
                        SimulationScratch& scratch) {
    const std::size_t points = plan.points;
    // The last offset is not used: the sample time is k T itself.
    scratch.offsets.resize(points + 1);
    const bool between = points > static_cast<std::size_t>(plan.substeps);
    std::size_t i = 0;
    for (int s = 0; s <= plan.substeps; ++s) {
        scratch.offsets[i++] = static_cast<double>(s) * plan.substep;
        if (between && i == plan.switchPoint) {
            scratch.offsets[i++] = plan.delayFraction; // the switch, between two substeps
        }
    }
    if (plan.plant == Plant::Linear) {
        if (plan.delayFraction == 0.0) {
            fillLinearSubsteps(design.model, design.discrete, plan.substeps, plan.substep,
                               scratch.linear);
        } else {
            fillSplitLinear(plan, scratch);
        }
    } else {
        scratch.discard.resize(points + 1);
    }
    if (in.sensor.noise > 0.0) {
        fillNoise(in, plan.samples, scratch.noise);
        plan.noise = scratch.noise.data();
    }
}

/// The stop flag of this thread's SimulationCancelScope, or nullptr.
thread_local const std::atomic<bool>* t_cancel = nullptr;

/// simulateTogether() with lane l's real arm `arms[l]` when `arms` is given, and lane l's law
/// from `laneDesigns[l]` when that is given (designs of one model: simulateDesigns()).
void simulateLanes(const DesignInput& in, const Design& design, Plant plant,
                   const Controller* controllers, const ArmParameters* arms,
                   SimulationResult* const* results, std::size_t count, SimulationScratch& scratch,
                   const Design* const* laneDesigns = nullptr) {
    if (count > kSimulationLanes) {
        throw std::invalid_argument("simulateTogether: at most " +
                                    std::to_string(kSimulationLanes) + " responses at once, not " +
                                    std::to_string(count));
    }
    pollSimulationCancel();
    ControlLaw laws[kSimulationLanes];
    for (std::size_t l = 0; l < count; ++l) { // throws before anything is written
        laws[l] = controlLaw(in, laneDesigns ? *laneDesigns[l] : design, controllers[l]);
    }
    SimulationPlan plan = simulationPlan(in, design, plant, laws);
    for (std::size_t l = 0; arms && l < count; ++l) {
        plan.arms[l] = armCoefficients(arms[l]);
    }
    fillDisturbanceGrid(in, plan.samples, scratch.disturbances);
    fillSubstepBuffers(in, plan, design, scratch);
    SimulationLanes lanes(plan, scratch, controllers, results, count);
    for (std::size_t k = 0;; ++k) {
        if (k % kCancelPollSamples == 0) {
            pollSimulationCancel();
        }
        lanes.sample(k);
        if (k == plan.samples || lanes.running() == 0) {
            break;
        }
        lanes.advance(k);
    }
    lanes.close();
}

} // namespace

SimulationCancelScope::SimulationCancelScope(const std::atomic<bool>* stop) : m_outer(t_cancel) {
    t_cancel = stop;
}

SimulationCancelScope::~SimulationCancelScope() { t_cancel = m_outer; }

void pollSimulationCancel() {
    if (t_cancel && t_cancel->load(std::memory_order_relaxed)) {
        throw SimulationCancelled();
    }
}

namespace {

/// Whether `controller`'s design is off, and its error.
struct DesignState {
    bool off = false;
    const std::string* error = nullptr;
};

DesignState designState(const Design& design, Controller controller) {
    auto of = [](const auto& outcome) { return DesignState{outcome.off, &outcome.error}; };
    switch (controller) {
    case Controller::Deadbeat:
        return of(design.deadbeat);
    case Controller::Lqr:
        return of(design.lqr);
    case Controller::LqrFinite:
        return of(design.finiteLqr);
    case Controller::DeadbeatDelay:
        return of(design.deadbeatDelay);
    case Controller::LqrDelay:
        return of(design.lqrDelay);
    case Controller::Lqi:
        return of(design.lqi);
    case Controller::MinTime:
        return of(design.minTime);
    case Controller::Scheduled:
        return of(design.scheduled);
    case Controller::None:
        break;
    }
    return {};
}

} // namespace

const std::string& designError(const Design& design, Controller controller) {
    static const std::string none;
    const DesignState s = designState(design, controller);
    return s.error ? *s.error : none;
}

bool controllerOff(const Design& design, Controller controller) {
    return designState(design, controller).off;
}

DesignInput onlyController(const DesignInput& input, Controller controller) {
    DesignInput in = input;
    ControllerOptions& o = in.controllers;
    o.compensateDelay =
        controller == Controller::DeadbeatDelay || controller == Controller::LqrDelay;
    o.lqi = controller == Controller::Lqi;
    o.minTime = controller == Controller::MinTime;
    o.scheduled = controller == Controller::Scheduled;
    if (controller != Controller::LqrFinite) {
        in.horizon = 1;
    }
    return in;
}

const char* controllerSwitchFlag(Controller controller) {
    switch (controller) {
    case Controller::DeadbeatDelay:
    case Controller::LqrDelay:
        return "--compensate-delay";
    case Controller::Lqi:
        return "--lqi";
    case Controller::MinTime:
        return "--min-time";
    case Controller::Scheduled:
        return "--scheduled";
    default:
        break;
    }
    return "";
}

std::string controllerUnavailable(const Design& design, Controller controller) {
    if (controllerOff(design, controller)) {
        return std::string(controllerWords(controller)) + " is off (turn it on with " +
               controllerSwitchFlag(controller) + ")";
    }
    const std::string& error = designError(design, controller);
    return error.empty() ? std::string()
                         : std::string(controllerWords(controller)) + " is not available: " + error;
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
    simulateLanes(in, design, plant, controllers, nullptr, results, count, scratch);
}

void simulateOnArms(const DesignInput& in, const Design& design, const Controller* controllers,
                    const ArmParameters* arms, SimulationResult* const* results, std::size_t count,
                    SimulationScratch& scratch) {
    simulateLanes(in, design, Plant::Nonlinear, controllers, arms, results, count, scratch);
}

void simulateDesigns(const DesignInput& input, const Design* const* designs, Plant plant,
                     Controller controller, SimulationResult* const* results, std::size_t count,
                     SimulationScratch& scratch) {
    if (count == 0) {
        return;
    }
    const Design& first = *designs[0];
    for (std::size_t l = 1; l < count; ++l) {
        const Design& d = *designs[l];
        if (d.discrete.G != first.discrete.G || d.discrete.H != first.discrete.H ||
            d.holdingTorque != first.holdingTorque || d.operatingPoint != first.operatingPoint) {
            throw std::invalid_argument("simulateDesigns: the designs are not of one model");
        }
    }
    Controller controllers[kSimulationLanes];
    std::fill(controllers, controllers + std::min(count, kSimulationLanes), controller);
    simulateLanes(input, first, plant, controllers, nullptr, results, count, scratch, designs);
}

const char* toString(Plant plant) { return enumName(plant); }

const char* toString(Controller controller) { return enumName(controller); }

const char* controllerWords(Controller controller) {
    switch (controller) {
    case Controller::None:
        return "Uncontrolled";
    case Controller::Deadbeat:
        return "Time-optimal (deadbeat)";
    case Controller::Lqr:
        return "LQR";
    case Controller::LqrFinite:
        return "LQR, finite horizon";
    case Controller::DeadbeatDelay:
        return "Deadbeat, delay-compensated";
    case Controller::LqrDelay:
        return "LQR, delay-compensated";
    case Controller::Lqi:
        return "LQR with integral action";
    case Controller::MinTime:
        return "Minimum time";
    case Controller::Scheduled:
        return "Scheduled LQR";
    }
    return "";
}

const char* plantWords(Plant plant) {
    return plant == Plant::Linear ? "linear model" : "nonlinear arm";
}

Plant parsePlant(const std::string& name) { return parseEnum<Plant>(name, "parsePlant", "plant"); }

Controller parseController(const std::string& name) {
    return parseEnum<Controller>(name, "parseController", "controller");
}

} // namespace armtune
