#include "validation.h"

#include "number_format.h"

namespace armtune {

std::string rangeMessage(const FieldRange& range, double value) {
    std::string msg =
        "must be in [" + formatNumber(range.min) + ", " + formatNumber(range.max) + "]";
    if (range.unit[0] != '\0') {
        msg += std::string(" ") + range.unit;
    }
    return msg + " (got " + formatNumber(value) + ")";
}

const FieldRange& disturbanceSizeRange(DisturbanceUnit unit) {
    switch (unit) {
    case DisturbanceUnit::FractionOfSetpoint:
        return limits::kDisturbanceFraction;
    case DisturbanceUnit::Radians:
        return limits::kDisturbanceRadians;
    case DisturbanceUnit::NewtonMetres:
        break;
    }
    return limits::kDisturbanceTorque;
}

namespace {

void validateDisturbances(const std::vector<Disturbance>& list,
                          std::vector<ValidationIssue>& issues) {
    if (list.size() > limits::kMaxDisturbances) {
        issues.push_back({"disturbances", "at most " + std::to_string(limits::kMaxDisturbances) +
                                              " events are allowed (got " +
                                              std::to_string(list.size()) + ")"});
        return;
    }
    auto check = [&issues](const std::string& field, const FieldRange& range, double value) {
        if (!range.contains(value)) {
            issues.push_back({field, rangeMessage(range, value)});
        }
    };
    for (std::size_t i = 0; i < list.size(); ++i) {
        const Disturbance& d = list[i];
        const std::string prefix = "disturbances[" + std::to_string(i) + "].";
        check(prefix + "time", limits::kDisturbanceTime, d.time);
        if (d.isTorque() != (d.unit == DisturbanceUnit::NewtonMetres)) {
            issues.push_back({prefix + "unit", d.isTorque()
                                                   ? "a torque disturbance is given in N m"
                                                   : "an output jump is given as a fraction "
                                                     "of the setpoint or in rad"});
            continue;
        }
        check(prefix + "size", disturbanceSizeRange(d.unit), d.size);
        if (d.kind == DisturbanceKind::TorquePulse) {
            check(prefix + "width", limits::kPulseWidth, d.width);
        }
    }
}

void validateRequirements(const std::vector<Requirement>& list,
                          std::vector<ValidationIssue>& issues) {
    if (list.size() > limits::kMaxRequirements) {
        issues.push_back({"requirements", "at most " + std::to_string(limits::kMaxRequirements) +
                                              " requirements are allowed (got " +
                                              std::to_string(list.size()) + ")"});
        return;
    }
    for (std::size_t i = 0; i < list.size(); ++i) {
        if (std::string problem = requirementProblem(list[i]); !problem.empty()) {
            issues.push_back({"requirements[" + std::to_string(i) + "].bound", std::move(problem)});
        }
    }
}

} // namespace

std::vector<ValidationIssue> validate(const DesignInput& in) {
    std::vector<ValidationIssue> issues;
    for (const FieldSpec& f : designFields()) {
        if (!f.isNumeric() || !f.appliesTo(in)) {
            continue;
        }
        const double v = f.get(in);
        if (!f.range.contains(v)) {
            issues.push_back({f.key, rangeMessage(f.range, v)});
        } else if (f.crossLimit) {
            CrossLimit limit = f.crossLimit(in);
            if (!limit.message.empty()) {
                issues.push_back({f.key, std::move(limit.message)});
            }
        }
    }
    validateDisturbances(in.disturbances, issues);
    validateRequirements(in.requirements, issues);
    return issues;
}

ValidationError::ValidationError(const std::string& function, std::vector<ValidationIssue> issues)
    : std::invalid_argument(function + ": " + describe(issues)), m_issues(std::move(issues)) {}

void requireValid(const DesignInput& input, const char* function) {
    std::vector<ValidationIssue> issues = validate(input);
    if (!issues.empty()) {
        throw ValidationError(function, std::move(issues));
    }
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
