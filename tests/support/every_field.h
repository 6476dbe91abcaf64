#pragma once

#include "design_input.h"

/// @file
/// A design with every field away from its default, every switch on and four kinds of event,
/// for the tests that check that a report holds every input.

namespace armtune::test {

inline DesignInput everythingSet() {
    DesignInput in = presetInput(Preset::Paper);
    in.arm = {0.2, 0.4, 9.7, 0.001, 0.01};
    in.setpoint = 0.6;
    in.linearization = Linearization::AtTheta0;
    in.theta0 = 0.3;
    in.period = 0.05;
    in.holdingTorque = HoldingTorque::RealArm;
    in.q1 = 3.0;
    in.q2 = 2.0;
    in.r = 0.5;
    in.horizon = 50;
    in.simulation = {2.0, 7, true, 0.9, 0.05, 0.1};
    in.realArm = {false, 0.21, false, 0.41, false, 0.02, false, 0.002, false, 9.6, 0.001};
    in.sensor = {0.01, 4096, 1e-4, 7, VelocitySource::Difference};
    in.controllers = {true, true, 2.5, AntiWindup::Off, true, true, 5};
    in.disturbances = {
        {0.5, 0.1, DisturbanceUnit::FractionOfSetpoint},
        {0.8, 0.01, DisturbanceUnit::Radians},
        {1.0, 0.02, DisturbanceUnit::NewtonMetres, DisturbanceKind::TorqueStep},
        {1.5, 0.03, DisturbanceUnit::NewtonMetres, DisturbanceKind::TorquePulse, 0.2}};
    in.robust = {0.15, 0.05, 0.02, 0.03};
    in.requirements = {{RequirementKind::Settling, 0.8, false, false, true},
                       {RequirementKind::DelayMargin, 0.5, true, true, true},
                       {RequirementKind::PhaseMargin, 30.0, false, false, false}};
    return in;
}

} // namespace armtune::test
