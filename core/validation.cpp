#include "validation.h"

#include "number_format.h"

#include <cmath>

namespace armtune {

std::string rangeMessage(const FieldRange& range, double value) {
    std::string msg = "must be in [" + formatNumber(range.min) + ", " + formatNumber(range.max) +
                      "]";
    if (range.unit[0] != '\0') {
        msg += std::string(" ") + range.unit;
    }
    return msg + " (got " + formatNumber(value) + ")";
}

std::vector<ValidationIssue> validate(const DesignInput& in) {
    std::vector<ValidationIssue> issues;
    auto check = [&issues](const std::string& field, const FieldRange& range, double value) {
        if (!range.contains(value)) {
            issues.push_back({field, rangeMessage(range, value)});
            return false;
        }
        return true;
    };
    check("arm.mass", limits::kMass, in.arm.mass);
    check("arm.length", limits::kLength, in.arm.length);
    check("arm.gravity", limits::kGravity, in.arm.gravity);
    check("arm.damping", limits::kDamping, in.arm.damping);
    if (in.linearization == Linearization::AtTheta0) {
        check("theta0", limits::kAngle, in.theta0);
    }
    const bool periodOk = check("period", limits::kPeriod, in.period);
    check("setpoint", limits::kAngle, in.setpoint);
    check("q1", limits::kStateWeight, in.q1);
    check("q2", limits::kStateWeight, in.q2);
    check("r", limits::kTorqueWeight, in.r);
    check("horizon", limits::kHorizon, in.horizon);

    const SimulationOptions& s = in.simulation;
    const bool durationOk = check("simulation.duration", limits::kDuration, s.duration);
    const bool substepsOk = check("simulation.substeps", limits::kSubsteps, s.substeps);
    if (periodOk && durationOk) {
        const double samples = std::round(s.duration / in.period);
        if (samples < 1.0) {
            issues.push_back({"simulation.duration",
                              "must be at least one sampling period (" +
                                  formatNumber(in.period) + " s; got " +
                                  formatNumber(s.duration) + " s)"});
        } else if (samples > limits::kMaxSamples) {
            issues.push_back({"simulation.duration",
                              "gives " + formatNumber(samples) + " samples; at most " +
                                  formatNumber(limits::kMaxSamples) +
                                  " are allowed (duration / period)"});
        } else if (substepsOk && samples * s.substeps > limits::kMaxIntegrationSteps) {
            issues.push_back({"simulation.substeps",
                              "gives " + formatNumber(samples * s.substeps) +
                                  " integration steps; at most " +
                                  formatNumber(limits::kMaxIntegrationSteps) +
                                  " are allowed (samples x substeps)"});
        }
    }
    if (s.limitTorque) {
        check("simulation.maxTorque", limits::kMaxTorque, s.maxTorque);
    }
    check("simulation.initialAngle", limits::kAngle, s.initialAngle);
    check("simulation.initialVelocity", limits::kInitialVelocity, s.initialVelocity);

    if (in.disturbances.size() > limits::kMaxDisturbances) {
        issues.push_back({"disturbances", "at most " + std::to_string(limits::kMaxDisturbances) +
                                              " events are allowed (got " +
                                              std::to_string(in.disturbances.size()) + ")"});
    } else {
        for (std::size_t i = 0; i < in.disturbances.size(); ++i) {
            const Disturbance& d = in.disturbances[i];
            const std::string prefix = "disturbances[" + std::to_string(i) + "].";
            check(prefix + "time", limits::kDisturbanceTime, d.time);
            if (d.isTorque() != (d.unit == DisturbanceUnit::NewtonMetres)) {
                issues.push_back({prefix + "unit", d.isTorque()
                                                       ? "a torque disturbance is given in N m"
                                                       : "an output jump is given as a fraction "
                                                         "of the setpoint or in rad"});
                continue;
            }
            check(prefix + "size",
                  d.unit == DisturbanceUnit::FractionOfSetpoint ? limits::kDisturbanceFraction
                  : d.unit == DisturbanceUnit::Radians          ? limits::kDisturbanceRadians
                                                                : limits::kDisturbanceTorque,
                  d.size);
            if (d.kind == DisturbanceKind::TorquePulse) {
                check(prefix + "width", limits::kPulseWidth, d.width);
            }
        }
    }
    return issues;
}

std::string describe(const std::vector<ValidationIssue>& issues) {
    std::string text;
    for (const ValidationIssue& issue : issues) {
        if (!text.empty()) {
            text += "; ";
        }
        text += issue.field + ": " + issue.message;
    }
    return text;
}

} // namespace armtune
