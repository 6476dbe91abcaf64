#pragma once

#include "explorer.h"
#include "report.h"
#include "requirements_check.h"
#include "tuner.h"

#include <string>
#include <vector>

/// @file
/// The reports of `armtune-cli check`, `tune` and `explore` (README.md, "Requirements";
/// docs/schemas/check.schema.json, tune.schema.json, explore.schema.json).

namespace armtune {

/// One line a requirement: "PASS  settling<=0.8  measured 0.6 s  bound 0.8 s", a robust one
/// with the box point of its worst value and the number of arms, a failing one with how far it
/// misses ("misses by 25 %").
std::string requirementLines(const std::vector<RequirementResult>& results);

/// check: the lines (ReportFormat::Markdown) or JSON {"armtune", "controller", "plant", "pass",
/// "requirements": [{"expression", "kind", "bound", "unit", "robust", "pass", "value",
/// "infinite", "why", "worst", "points", "violation"}]}. Throws std::invalid_argument for
/// another format.
std::string checkReport(const std::vector<RequirementResult>& results, Controller controller,
                        Plant plant, ReportFormat format);

/// tune: the design found (the varied fields), its requirement lines, the objective and the
/// number of evaluations; or JSON {"armtune", "controller", "plant", "objective", "feasible",
/// "objectiveValue", "evaluations", "fields": {key: value}, "requirements": [...as check],
/// "design": the design file}.
std::string tuneReport(const TuneResult& result, const TuneSpec& spec, ReportFormat format);

/// explore: CSV with the columns r, q1, period, designed, settling_time, peak_torque,
/// delay_margin, cost, meets, pareto, error (delay_margin "inf" when nothing limits it), or
/// JSON, an array of objects with those keys (delayMargin null and delayMarginInfinite).
std::string exploreReport(const std::vector<ExplorePoint>& points, ReportFormat format);

} // namespace armtune
