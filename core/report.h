#pragma once

#include "evaluation.h"
#include "simulation.h"

#include <string>

/// @file
/// Text reports of a design and of a response, in the formats of the command line
/// (README.md, "Command line"). Every number printed is finite; a missing value is "null" in
/// JSON and "-" elsewhere.

namespace armtune {

enum class ReportFormat { Json, Csv, Markdown, Latex };

/// Parses "json", "csv", "markdown", "latex"; throws std::invalid_argument naming the value.
ReportFormat parseReportFormat(const std::string& name);

/// The model, both designs, their diagnostics, the response metrics and, for the paper's
/// example, the printed numbers beside the computed ones.
std::string designReport(const Evaluation& evaluation, ReportFormat format);

/// The time series of one response at the samples: columns t, theta, omega, u.
std::string simulationReport(const SimulationResult& result, ReportFormat format);

} // namespace armtune
