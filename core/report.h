#pragma once

#include "design.h"
#include "design_input.h"
#include "metrics.h"
#include "simulation.h"

#include <string>
#include <vector>

/// @file
/// Text reports of a design and of a response, in the formats of the command line
/// (README.md, "Command line"). Every number printed is finite; a missing value is "null" in
/// JSON and "-" elsewhere.

namespace armtune {

enum class ReportFormat { Json, Csv, Markdown, Latex };

/// Parses "json", "csv", "markdown", "latex"; throws std::invalid_argument naming the value.
ReportFormat parseReportFormat(const std::string& name);

/// One response with its metrics, as shown in a design report.
struct ResponseSummary {
    Plant plant = Plant::Linear;
    Controller controller = Controller::None;
    SimulationStatus status = SimulationStatus::Completed;
    std::string message; ///< why the response is missing or stopped early
    bool available = true; ///< false when the controller could not be designed
    ResponseMetrics metrics;
};

/// Simulates every controller on both plants and computes the metrics.
std::vector<ResponseSummary> summarizeResponses(const DesignInput& input, const Design& design);

/// The model, both designs, their diagnostics, the response metrics and, for the paper's
/// example, the printed numbers beside the computed ones.
std::string designReport(const DesignInput& input, const Design& design, ReportFormat format);

/// The time series of one response at the samples: columns t, theta, omega, u.
std::string simulationReport(const SimulationResult& result, ReportFormat format);

} // namespace armtune
