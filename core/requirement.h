#pragma once

#include "enum_names.h"

#include <optional>
#include <string>
#include <vector>

/// @file
/// A design requirement (docs/method.md section 12): a bound on one figure of a controller's
/// response or loop, such as "settle within 0.8 s" or "keep a 45 deg phase margin", checked on
/// the design itself or, when robust, over the whole mismatch box of DesignInput::robust.
/// Stored in the design file, edited in the window, checked by `armtune-cli check` and met by
/// the tuner (requirements_check.h, tuner.h).

namespace armtune {

/// What a requirement bounds. The first six are figures of the response (metrics.h), the
/// last four of the loop broken at the torque input (margins.h).
enum class RequirementKind {
    Settling,        ///< settling time (2 % band), s, <=
    Rise,            ///< rise time 10 % to 90 %, s, <=
    Overshoot,       ///< overshoot, % of the step, <=
    SteadyError,     ///< |steady-state error|, rad, <=
    PeakTorque,      ///< max |u|, N m, <=
    Recovery,        ///< recovery time after every disturbance, s, <=
    GainMargin,      ///< gain margin, a factor, >=
    PhaseMargin,     ///< phase margin, deg, >=
    DelayMargin,     ///< delay margin, s (or samples of T), >=
    SensitivityPeak, ///< peak sensitivity Ms, <=
};

template <> struct EnumNames<RequirementKind> {
    static constexpr std::array<const char*, 10> names{
        "settling", "rise",        "overshoot",    "steady-error", "peak-torque",
        "recovery", "gain-margin", "phase-margin", "delay-margin", "sensitivity-peak"};
};

/// One requirement. Its direction is its kind's: an upper bound (<=) for the response's
/// figures and Ms, a lower bound (>=) for the margins.
struct Requirement {
    RequirementKind kind = RequirementKind::Settling;
    double bound = 1.0;     ///< in the kind's unit (requirementUnit())
    bool inSamples = false; ///< delay margin only: the bound is in sampling periods T
    bool robust = false;    ///< must hold over the mismatch box, not only on the design
    bool enabled = true;    ///< a disabled requirement is kept but neither checked nor drawn

    bool operator==(const Requirement& o) const {
        return kind == o.kind && bound == o.bound && inSamples == o.inSamples &&
               robust == o.robust && enabled == o.enabled;
    }
    bool operator!=(const Requirement& o) const { return !(*this == o); }
};

/// The box of real arms a robust requirement must hold over (docs/method.md section 12.2):
/// mass and length within +-spread of the model's, a payload added at the tip from 0 to
/// payloadMax, the computation delay from the design's to delayMax.
struct RobustBox {
    double massSpread = 0.2;   ///< a fraction of the model's mass, [0, 0.9]
    double lengthSpread = 0.0; ///< a fraction of the model's length, [0, 0.9]
    double payloadMax = 0.0;   ///< kg, [0, 1000]
    double delayMax = 0.0;     ///< s, [0, 3 T]
};

/// True for the kinds whose bound is an upper one (<=).
inline bool isUpperBound(RequirementKind k) {
    return k != RequirementKind::GainMargin && k != RequirementKind::PhaseMargin &&
           k != RequirementKind::DelayMargin;
}

/// "s", "%", "rad", "N m", "" (a factor), "deg", or "T" for a delay margin in samples.
const char* requirementUnit(const Requirement& r);

/// "Settling time", "Phase margin": the kind in words.
const char* requirementName(RequirementKind k);

/// The strictest enabled bound of `kind` among `requirements`: the least of an upper bound
/// (settling <= 0.8 and <= 1 give 0.8), the greatest of a lower one (phase-margin >= 30 and
/// >= 45 give 45); none when no enabled requirement has that kind. A delay margin in samples
/// and one in seconds are not compared: only those in seconds count.
std::optional<double> strictestBound(const std::vector<Requirement>& requirements,
                                     RequirementKind kind);

/// "settling", "|u|", "GM", "PM", "DM", "Ms": the kind as the window's narrow columns and row
/// headers name it.
const char* requirementShortName(RequirementKind k);

/// The bound's valid range in its unit; a message naming it when `r.bound` is outside, or when
/// inSamples is set on a kind other than the delay margin; "" when valid.
std::string requirementProblem(const Requirement& r);

/// The text form, as the command line reads it: "settling<=0.8", "robust:delay-margin>=0.5T".
/// The bound is written exactly (formatExact(): the shortest text that reads back to it), so
/// parseRequirement() gives `r` again and designCommandLine() reproduces the design.
std::string requirementExpression(const Requirement& r);

/// Parses the text form ("[robust:]KIND<=BOUND" or ">=", BOUND a number, "0.5T" in samples
/// for the delay margin). Throws std::invalid_argument with a message that names the valid
/// kinds for an unknown one, the right operator for a wrong one, and the range for a bound
/// outside it.
Requirement parseRequirement(const std::string& text);

} // namespace armtune
