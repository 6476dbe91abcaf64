#pragma once

#include "min_time_study.h"
#include "report.h"

#include <string>
#include <vector>

/// @file
/// The reports of `armtune-cli mintime` (README.md, "Minimum time";
/// docs/schemas/min-time.schema.json and min-time-sweep.schema.json).

namespace armtune {

/// One design under one limit: JSON {"armtune", "input", "umax", "holdingTorque", "period",
/// "objective", "linear": {"samples", "time", "torque", "final"}, "nonlinear": {"samples",
/// "time", "torque", "finalError", "iterations", "converged", "message"}}, or CSV with the
/// columns k, t, u_linear, u_nonlinear (one row per sample, empty cells past a sequence's end)
/// after the summary as "# " comment lines. Throws std::invalid_argument for another format
/// or a study without a linear sequence.
std::string minTimeReport(const MinTimeStudy& study, const DesignInput& input, ReportFormat format);

/// A sweep over the limit: JSON, an array of objects, or CSV, one row per limit, with the
/// columns umax, reachable, samples, time, nonlinear_samples, nonlinear_time,
/// nonlinear_converged, message (null / empty cells where there is no value). Throws
/// std::invalid_argument for another format.
std::string minTimeSweepReport(const std::vector<MinTimeLimitRow>& rows, ReportFormat format);

} // namespace armtune
