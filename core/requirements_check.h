#pragma once

#include "design.h"
#include "design_input.h"
#include "margins.h"
#include "metrics.h"
#include "requirement.h"
#include "simulation.h"

#include <optional>
#include <string>
#include <vector>

/// @file
/// Checking requirements (docs/method.md section 12): each requirement's figure measured on
/// one controller's response and loop, compared with its bound; a robust one measured on
/// every real arm of the mismatch box and judged by the worst.

namespace armtune {

/// What a requirement is measured on: one response with its metrics and the loop's margins.
struct RequirementSubject {
    const SimulationResult* result = nullptr; ///< nullptr: the controller could not be designed
    const ResponseMetrics* metrics = nullptr;
    const LoopMargins* margins = nullptr; ///< nullptr: the controller has no constant loop
    double period = 0.1;                  ///< T in s, for a delay margin in samples
};

/// The figure of `r` on `subject`: a value in the requirement's unit (+infinity for a margin
/// that is infinite), or none with the reason ("never settles", "the loop is unstable").
struct RequirementMeasure {
    std::optional<double> value;
    std::string why; ///< when value is empty
    /// True when there is nothing to measure and nothing can fail: recovery with no
    /// disturbance within the duration.
    bool vacuous = false;
};
RequirementMeasure measureRequirement(const Requirement& r, const RequirementSubject& subject);

/// How far a measure is from meeting `r`: 0 when it meets it, else the excess relative to
/// the bound ((value - bound) / |bound| for an upper bound, the other way for a lower one), and
/// kMissingViolation when there is no value. The tuner's penalty sums these.
inline constexpr double kMissingViolation = 10.0;
double requirementViolation(const Requirement& r, const RequirementMeasure& m);

/// A point of the mismatch box: the real arm's mass and length ratios to the model's, the
/// payload added at the tip and the delay.
struct BoxPoint {
    double massRatio = 1.0, lengthRatio = 1.0;
    double payload = 0.0; ///< kg added to the model's payload
    double delay = 0.0;   ///< s
};

/// The points a robust requirement is checked on (docs/method.md section 12.2): every
/// combination of three values of each dimension the box spans (its two ends and its middle),
/// so the corners, the middles of the edges and faces and the design itself: 3^d points for
/// d dimensions of nonzero width (1 when the box is a point, 81 at most). Mass and length
/// first-fastest, then payload, then delay.
std::vector<BoxPoint> boxPoints(const DesignInput& input);

/// `input` with its real arm at the box point (mass, length and payload switched off from the
/// model's; damping, gravity and friction those of input's real arm) and its delay.
DesignInput realArmAtBoxPoint(const DesignInput& input, const BoxPoint& p);

/// "mass x1.2, length x0.8, payload +0.05 kg, delay 0.02 s": the dimensions the box spans.
std::string describeBoxPoint(const DesignInput& input, const BoxPoint& p);

/// The verdict of one requirement on one controller.
struct RequirementResult {
    Requirement requirement;
    Controller controller = Controller::Lqr;
    bool pass = false;
    RequirementMeasure measure; ///< the worst over the box for a robust one
    double violation = 0.0;     ///< requirementViolation() of the measure
    std::string where;          ///< robust: the box point of the worst (describeBoxPoint())
    int points = 1;             ///< the box points it was checked on
};

/// Checks `requirements` (the enabled ones, in order) on controller `c` of `design` for
/// `input`: the response on `plant` (the real arm of `input` on the nonlinear plant), and the
/// loop's margins as `controllerMargins` has them. `nominal` and `nominalMargins` are that
/// response and those margins when the caller has them (an Evaluation), and `nominalMetrics`
/// the metrics of `nominal`: else they are computed. A robust requirement is measured on every box
/// point (on `plant`: the real arm itself, or its linearization at the model's operating point
/// under the model's gains).
std::vector<RequirementResult> checkRequirements(const DesignInput& input, const Design& design,
                                                 Controller c, Plant plant,
                                                 const std::vector<Requirement>& requirements,
                                                 const SimulationResult* nominal = nullptr,
                                                 const ControllerMargins* nominalMargins = nullptr,
                                                 const ResponseMetrics* nominalMetrics = nullptr);

/// True when every result passes.
bool allPass(const std::vector<RequirementResult>& results);

/// "PASS settling<=0.8: 0.6 s (bound 0.8 s)"-style text of a measure: the value with its
/// unit, "infinite" (a margin nothing limits), or the reason there is none.
std::string measureText(const RequirementResult& r);

} // namespace armtune
