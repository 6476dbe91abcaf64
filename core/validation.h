#pragma once

#include "design_input.h"
#include "fields.h"

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

/// @file
/// validate(): every DesignInput field against its hard limits. The scalar fields' ranges are
/// in the field table (fields.h); the limits here are those of the disturbance list and of
/// the size of a simulation. Design files and the command line are checked against them; the
/// GUI's slider spans stay inside.

namespace armtune {

/// One problem found in a DesignInput.
struct ValidationIssue {
    std::string field;   ///< the field's key, e.g. "arm.mass", "disturbances[1].time"
    std::string message; ///< names the valid range and the value found
    bool operator==(const ValidationIssue& o) const {
        return field == o.field && message == o.message;
    }
};

namespace limits {
/// A disturbance later than the simulated duration is simply not reached.
inline constexpr FieldRange kDisturbanceTime{0.0, 1e4, "s"};
inline constexpr FieldRange kDisturbanceFraction{-10.0, 10.0, "(fraction of the setpoint)"};
inline constexpr FieldRange kDisturbanceRadians{-6.283185307179586, 6.283185307179586, "rad"};
inline constexpr FieldRange kDisturbanceTorque{-1e6, 1e6, "N m"};
inline constexpr FieldRange kPulseWidth{1e-6, 1e4, "s"};
inline constexpr double kMaxSamples = 1e6;          ///< duration / period
inline constexpr double kMaxIntegrationSteps = 2e7; ///< samples * substeps
inline constexpr std::size_t kMaxDisturbances = 1000;
/// Requirements a design may carry.
inline constexpr std::size_t kMaxRequirements = 100;
} // namespace limits

/// A DesignInput that failed validate(): the message is "<function>: " + describe(issues).
class ValidationError : public std::invalid_argument {
public:
    ValidationError(const std::string& function, std::vector<ValidationIssue> issues);
    const std::vector<ValidationIssue>& issues() const { return m_issues; }

private:
    std::vector<ValidationIssue> m_issues;
};

/// Throws ValidationError naming `function` when validate(input) is not empty.
void requireValid(const DesignInput& input, const char* function);

/// Every problem with `input`, in the order of the field table, then the disturbances;
/// empty when it is valid.
std::vector<ValidationIssue> validate(const DesignInput& input);

/// The issues as one text, "field: message; field: message".
std::string describe(const std::vector<ValidationIssue>& issues);

/// "must be in [min, max] unit (got x)".
std::string rangeMessage(const FieldRange& range, double value);

/// The range a disturbance's size must lie in, for its unit.
const FieldRange& disturbanceSizeRange(DisturbanceUnit unit);

} // namespace armtune
