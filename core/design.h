#pragma once

#include "arm_model.h"
#include "augmented_design.h"
#include "deadbeat.h"
#include "design_input.h"
#include "discretization.h"
#include "lqr.h"
#include "min_time.h"
#include "schedule.h"

#include <optional>
#include <string>

/// @file
/// Everything designed from one DesignInput: the linear and sampled models and the three
/// controllers. A controller that cannot be designed (singular sampling, no stabilizing
/// solution) carries its error message instead, and the others are still there.

namespace armtune {

/// A value or the message of the exception that prevented it; a controller beyond the paper
/// whose switch is off has neither (off).
template <class T> struct Outcome {
    std::optional<T> value;
    std::string error; ///< empty when value is set
    bool off = false;  ///< not asked for: no value and no error
    bool ok() const { return value.has_value(); }
};

/// The minimum-time law (docs/method.md section 10): its problem on the sampled model, the
/// sequence from the initial state, and the LQR that holds the setpoint once it is reached.
struct MinTimeDesign {
    MinTimeProblem problem;
    MinTimeSequence plan; ///< from (theta(0), omega(0)) on the linear model
    LqrDesign hold;
};

struct Design {
    double operatingPoint = 0.0; ///< theta_0 in rad
    LinearModel model;
    DiscreteModel discrete;
    double holdingTorque = 0.0; ///< u_ss fed forward by every law, N m (DesignInput::holdingTorque)
    Outcome<DeadbeatDesign> deadbeat;
    Outcome<LqrDesign> lqr;
    Outcome<FiniteHorizonLqr> finiteLqr;
    /// The controllers beyond the paper (docs/method.md section 11), each off unless
    /// DesignInput::controllers turns it on.
    Outcome<AugmentedDesign> deadbeatDelay; ///< the deadbeat on the delay-augmented model
    Outcome<AugmentedDesign> lqrDelay;      ///< the LQR on the delay-augmented model
    Outcome<AugmentedDesign> lqi;           ///< the LQR with integral action
    Outcome<GainSchedule> scheduled;        ///< the LQR scheduled along the move
    Outcome<MinTimeDesign> minTime;         ///< the minimum-time law under the torque limit
};

/// Designs everything for `input`. Throws std::invalid_argument listing every validation
/// issue when validate(input) is not empty, and std::runtime_error when the model itself
/// cannot be sampled; controller failures are reported in the Outcomes.
Design computeDesign(const DesignInput& input);

/// The same for an input the caller has validated (validate(input) is empty): no second
/// check. Undefined for an invalid input.
Design computeValidDesign(const DesignInput& input);

} // namespace armtune
