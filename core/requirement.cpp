#include "requirement.h"

#include "number_format.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace armtune {

namespace {

/// The valid bounds of each kind, in its unit: a bound outside cannot be a sensible
/// requirement (a negative time, a gain margin below 1, which the design itself breaks).
struct KindInfo {
    const char* name;
    const char* shortName; ///< as the window's narrow columns and row headers name it
    const char* unit;
    double min, max;
    bool minOpen; ///< the bound must exceed min
};

const KindInfo& info(RequirementKind k) {
    static const KindInfo table[] = {
        {"Settling time", "settling", "s", 0.0, 1e4, true},
        {"Rise time", "rise", "s", 0.0, 1e4, true},
        {"Overshoot", "overshoot", "%", 0.0, 1e4, false},
        {"Steady-state error", "error", "rad", 0.0, 10.0, false},
        {"Peak torque", "|u|", "N m", 0.0, 1e6, true},
        {"Recovery time", "recovery", "s", 0.0, 1e4, true},
        {"Gain margin", "GM", "", 1.0, 1e6, false},
        {"Phase margin", "PM", "deg", 0.0, 180.0, false},
        {"Delay margin", "DM", "s", 0.0, 1e3, true},
        {"Peak sensitivity", "Ms", "", 1.0, 1e3, false},
    };
    return table[static_cast<std::size_t>(k)];
}

} // namespace

const char* requirementUnit(const Requirement& r) {
    return r.kind == RequirementKind::DelayMargin && r.inSamples ? "T" : info(r.kind).unit;
}

const char* requirementName(RequirementKind k) { return info(k).name; }

const char* requirementShortName(RequirementKind k) { return info(k).shortName; }

std::optional<double> strictestBound(const std::vector<Requirement>& requirements,
                                     RequirementKind kind) {
    std::optional<double> bound;
    for (const Requirement& r : requirements) {
        if (r.enabled && r.kind == kind && !r.inSamples) {
            bound = !bound               ? r.bound
                    : isUpperBound(kind) ? std::min(*bound, r.bound)
                                         : std::max(*bound, r.bound);
        }
    }
    return bound;
}

std::string requirementProblem(const Requirement& r) {
    const KindInfo& k = info(r.kind);
    if (r.inSamples && r.kind != RequirementKind::DelayMargin) {
        return std::string("only a delay margin is given in samples (this is ") + enumName(r.kind) +
               ")";
    }
    const bool ok = std::isfinite(r.bound) && (k.minOpen ? r.bound > k.min : r.bound >= k.min) &&
                    r.bound <= k.max;
    if (ok) {
        return {};
    }
    const std::string unit = requirementUnit(r);
    return std::string("the bound of ") + enumName(r.kind) + " must be in " +
           (k.minOpen ? "(" : "[") + formatNumber(k.min) + ", " + formatNumber(k.max) + "]" +
           (unit.empty() ? "" : " " + unit) + " (got " + formatNumber(r.bound) + ")";
}

std::string requirementExpression(const Requirement& r) {
    return std::string(r.robust ? "robust:" : "") + enumName(r.kind) +
           (isUpperBound(r.kind) ? "<=" : ">=") + formatExact(r.bound) + (r.inSamples ? "T" : "");
}

Requirement parseRequirement(const std::string& text) {
    Requirement r;
    std::string rest = text;
    const std::string robust = "robust:";
    if (rest.compare(0, robust.size(), robust) == 0) {
        r.robust = true;
        rest = rest.substr(robust.size());
    }
    const auto op = rest.find_first_of("<>=");
    const std::string kinds = enumNameList<RequirementKind>();
    if (op == std::string::npos) {
        throw std::invalid_argument(
            "requirement '" + text +
            "' must be [robust:]KIND<=BOUND or KIND>=BOUND (KIND: " + kinds + ")");
    }
    const std::string name = rest.substr(0, op);
    const std::optional<RequirementKind> kind = enumFromName<RequirementKind>(name);
    if (!kind) {
        throw std::invalid_argument("requirement '" + text + "': unknown kind '" + name +
                                    "' (valid: " + kinds + ")");
    }
    r.kind = *kind;
    const std::string want = isUpperBound(r.kind) ? "<=" : ">=";
    if (rest.compare(op, 2, want) != 0) {
        throw std::invalid_argument("requirement '" + text + "': " + name + " takes " + want +
                                    " (" + (isUpperBound(r.kind) ? "an upper" : "a lower") +
                                    " bound), e.g. " + name + want +
                                    (isUpperBound(r.kind) ? "0.8" : "2"));
    }
    std::string number = rest.substr(op + 2);
    if (r.kind == RequirementKind::DelayMargin && !number.empty() && number.back() == 'T') {
        r.inSamples = true;
        number.pop_back();
    }
    double value = 0.0;
    const char* begin = number.data();
    const char* end = begin + number.size();
    const auto res = std::from_chars(begin, end, value, std::chars_format::general);
    if (number.empty() || res.ec != std::errc() || res.ptr != end) {
        throw std::invalid_argument(
            "requirement '" + text + "': the bound '" + number + "' is not a number" +
            (r.kind == RequirementKind::DelayMargin ? " (seconds, or samples as 0.5T)" : ""));
    }
    r.bound = value;
    if (const std::string problem = requirementProblem(r); !problem.empty()) {
        throw std::invalid_argument("requirement '" + text + "': " + problem);
    }
    return r;
}

} // namespace armtune
