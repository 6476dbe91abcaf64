#pragma once

#include "evaluation.h"
#include "simulation.h"

#include <string>

/// @file
/// Text reports of a design and of a response, in the formats of the command line
/// (README.md, "Command line"). Every number printed is finite; a missing value is "null" in
/// JSON and "-" elsewhere.

namespace armtune {

enum class ReportFormat {
    Json,
    Csv,
    Markdown,
    Latex,  ///< booktabs tables
    Header, ///< a C/C++ header with the gains as constants (design reports only)
};

/// Parses "json", "csv", "markdown", "latex", "header"; throws std::invalid_argument naming
/// the value.
ReportFormat parseReportFormat(const std::string& name);

/// The model, both designs, their diagnostics, the response metrics and, for the paper's
/// example, the printed numbers beside the computed ones.
std::string designReport(const Evaluation& evaluation, ReportFormat format);

/// The time series of one response at the samples: columns t, theta, omega, u. Throws
/// std::invalid_argument for ReportFormat::Header.
std::string simulationReport(const SimulationResult& result, ReportFormat format);

/// Every available response as one CSV at the samples: t, then <controller>.<plant>.theta,
/// .omega and .u for each (empty cells after a response stopped).
std::string responsesCsv(const Evaluation& evaluation);

/// One line with the design parameters, for captions and file headers.
std::string designCaption(const DesignInput& input);

} // namespace armtune
