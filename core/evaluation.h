#pragma once

#include "design.h"
#include "design_input.h"
#include "diagnostics.h"
#include "margins.h"
#include "metrics.h"
#include "requirements_check.h"
#include "simulation.h"

#include <array>

/// @file
/// One DesignInput fully evaluated: the design and every response (the paper's four controllers
/// and those beyond it that are on, on two plants) with its metrics. What the GUI shows and the
/// design report prints.

namespace armtune {

inline constexpr std::array<Controller, 9> kControllers = {
    Controller::None,      Controller::Deadbeat,      Controller::Lqr,
    Controller::LqrFinite, Controller::DeadbeatDelay, Controller::LqrDelay,
    Controller::Lqi,       Controller::MinTime,       Controller::Scheduled};
/// The paper's four: the uncontrolled arm, the deadbeat and both LQRs.
inline constexpr std::array<Controller, 4> kPaperControllers = {
    Controller::None, Controller::Deadbeat, Controller::Lqr, Controller::LqrFinite};
inline constexpr std::array<Plant, 2> kPlants = {Plant::Linear, Plant::Nonlinear};

/// One response: the simulation, or why there is none (its controller could not be designed).
struct Response {
    Controller controller = Controller::None;
    Plant plant = Plant::Linear;
    Outcome<SimulationResult> result;
    ResponseMetrics metrics; ///< of result, when there is one
};

/// The design of one DesignInput and all its responses.
struct Evaluation {
    DesignInput input;
    Design design;
    Diagnostics diagnostics;   ///< diagnose(input, design)
    ControllerMargins margins; ///< controllerMargins(input, design)
    std::array<Response, kControllers.size() * kPlants.size()> responses; ///< see index()
    /// The verdicts of the input's enabled requirements on each controller with a response,
    /// on the nonlinear plant (the real arm): checkRequirements(), by Controller; empty
    /// without requirements and for a controller without a response.
    std::array<std::vector<RequirementResult>, kControllers.size()> requirements;
    const std::vector<RequirementResult>& requirementsOf(Controller c) const {
        return requirements[static_cast<std::size_t>(c)];
    }
    /// No result: the buffers an evaluate() into this Evaluation simulates with, kept (as the
    /// responses' arrays are) for the next.
    SimulationScratch scratch;

    static constexpr std::size_t index(Controller c, Plant p) {
        return static_cast<std::size_t>(c) * kPlants.size() + static_cast<std::size_t>(p);
    }
    const Response& response(Controller c, Plant p) const { return responses[index(c, p)]; }

    /// Everything the user should be told: the design's warnings, the minimum-time plan's note
    /// (an LP stopped at its budget), then why any response stopped early (diverged), then
    /// finiteHorizonWarning().
    std::vector<std::string> warnings() const;
    /// That the finite-horizon LQR's N samples end before its response settles (from then on
    /// the arm runs open loop; issue 11.21), or "" when they do not. Apart, so that a window
    /// whose finite-horizon controller is hidden can leave it out.
    std::string finiteHorizonWarning() const;
    /// That the nonlinear arm settles off target because the holding torque is the model's
    /// linearized at theta_0 != theta_r (issue 19.24: the LQR at 0.657 rad for 0.5 rad), with
    /// where each controller settles; "" when none does.
    std::string offTargetWarning() const;
};

/// True when a and b give the same Design (they differ at most in the simulation options and
/// the disturbances that no design reads: the delay is the compensated laws', the initial
/// angle the schedule's, and the torque limit and initial state the minimum-time law's).
bool sameDesign(const DesignInput& a, const DesignInput& b);

/// Designs and simulates everything for `input`. Throws std::invalid_argument when the input
/// is invalid (see computeDesign); controller failures are carried in the Outcomes. With a
/// `previous` evaluation whose design inputs are the same, its Design is reused (a change of
/// the duration or of a disturbance needs no new design).
Evaluation evaluate(const DesignInput& input, const Evaluation* previous = nullptr);

/// The same, into `out`, reusing its arrays (see simulate()); `previous` must not be `out`.
void evaluate(const DesignInput& input, const Evaluation* previous, Evaluation& out);

/// The same for an input the caller has validated (validate(input) is empty): the input is
/// checked once per change, by the caller. Undefined for an invalid input.
void evaluateValid(const DesignInput& input, const Evaluation* previous, Evaluation& out);

} // namespace armtune
