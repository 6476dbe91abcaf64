#pragma once

#include "evaluation.h"
#include "report.h"

#include <optional>
#include <string>
#include <vector>

/// @file
/// What the report formats share (report_json.cpp, report_text.cpp, report_header.cpp): the
/// number and cell texts and the design's rows. Internal to armtune_formats.

namespace armtune::report_detail {

/// x with 10 significant digits ("-" if not finite: no report prints nan or inf); "-" for a
/// missing optional.
std::string num(double x);
std::string opt(const std::optional<double>& x);
/// One row (section, quantity, value, unit) of the CSV, Markdown and LaTeX design reports.
struct Row {
    std::string section, quantity, value, unit;
};

/// Every input field (the field table), the model, the three designs, their conditioning and
/// the warnings.
std::vector<Row> designRows(const Evaluation& evaluation);

/// The margins of each controller as rows of section "margins".
void addMarginRows(const ControllerMargins& margins, std::vector<Row>& rows);
/// The margins as JSON text (an object with "deadbeat" and "lqr").
std::string marginsJson(const ControllerMargins& margins);

std::string robustnessJson(const std::vector<RobustnessRow>& rows,
                           const MonteCarloResult* monteCarlo);

/// The header and the cells of one response's metrics row.
std::vector<std::string> metricsHeader();
std::vector<std::string> metricsCells(const Response& response);

std::string csvField(const std::string& s);
std::string latexEscape(const std::string& s);
std::string markdownRow(const std::vector<std::string>& cells);
std::string markdownRule(std::size_t columns);

/// The formats themselves, dispatched by report.cpp.
std::string designJson(const Evaluation& evaluation);
std::string designText(const Evaluation& evaluation, ReportFormat format); ///< CSV, MD, LaTeX
std::string simulationJson(const SimulationResult& result);
std::string simulationText(const SimulationResult& result, ReportFormat format);

} // namespace armtune::report_detail
