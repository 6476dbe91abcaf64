#pragma once

#include "design_input.h"

#include <string>
#include <vector>

/// @file
/// Hard validity limits of every DesignInput field, and validate(). The GUI's slider ranges
/// live in ui and stay inside these limits; design files and the command line are checked
/// against them.

namespace armtune {

/// A closed interval [min, max] with a unit for messages.
struct FieldRange {
    double min = 0.0;
    double max = 0.0;
    const char* unit = "";
    bool contains(double x) const { return x >= min && x <= max; } // false for NaN
};

/// The hard limits. Fields are named as in design files (see design_file.h).
namespace limits {
inline constexpr FieldRange kMass{1e-3, 1e3, "kg"};
inline constexpr FieldRange kLength{1e-2, 10.0, "m"};
inline constexpr FieldRange kGravity{0.0, 100.0, "m/s^2"};
inline constexpr FieldRange kDamping{0.0, 1e3, "N m s/rad"};
inline constexpr FieldRange kAngle{-3.141592653589793, 3.141592653589793, "rad"};
inline constexpr FieldRange kPeriod{1e-4, 2.0, "s"};
inline constexpr FieldRange kStateWeight{0.0, 1e6, ""};
inline constexpr FieldRange kTorqueWeight{1e-6, 1e6, ""};
inline constexpr FieldRange kHorizon{1.0, 1e5, "samples"};
inline constexpr FieldRange kDuration{1e-4, 1e4, "s"};
inline constexpr FieldRange kSubsteps{1.0, 1000.0, ""};
inline constexpr FieldRange kMaxTorque{1e-9, 1e6, "N m"};
/// A disturbance later than the simulated duration is simply not reached.
inline constexpr FieldRange kDisturbanceTime{0.0, 1e4, "s"};
inline constexpr FieldRange kInitialVelocity{-1e3, 1e3, "rad/s"};
inline constexpr FieldRange kDisturbanceFraction{-10.0, 10.0, "(fraction of the setpoint)"};
inline constexpr FieldRange kDisturbanceRadians{-6.283185307179586, 6.283185307179586, "rad"};
inline constexpr FieldRange kDisturbanceTorque{-1e6, 1e6, "N m"};
inline constexpr FieldRange kPulseWidth{1e-6, 1e4, "s"};
inline constexpr double kMaxSamples = 1e6;            ///< duration / period
inline constexpr double kMaxIntegrationSteps = 2e7;   ///< samples * substeps
inline constexpr std::size_t kMaxDisturbances = 1000;
} // namespace limits

/// One problem found in a DesignInput.
struct ValidationIssue {
    std::string field;   ///< e.g. "arm.mass", "disturbances[1].time"
    std::string message; ///< names the valid range and the value found
    bool operator==(const ValidationIssue& o) const {
        return field == o.field && message == o.message;
    }
};

/// Every problem with `input`, in field order; empty when it is valid.
std::vector<ValidationIssue> validate(const DesignInput& input);

/// The issues as one text, "field: message; field: message".
std::string describe(const std::vector<ValidationIssue>& issues);

/// "must be in [min, max] unit (got x)".
std::string rangeMessage(const FieldRange& range, double value);

} // namespace armtune
