#pragma once

#include "evaluation.h"
#include "report.h"

#include <optional>
#include <sstream>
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
/// One row (section, quantity, value, unit) of the Markdown and LaTeX reports, for people:
/// the value to 10 significant digits.
struct Row {
    std::string section, quantity, value, unit;
    /// The quantity in LaTeX (symbols in math mode); empty: latexEscape(quantity).
    std::string texQuantity = {};
};

/// Every input: each field of the field table (a field its switch turns off marked "(not
/// used)"), then each disturbance's kind, time, size and width, in section "input".
std::vector<Row> inputRows(const DesignInput& input);

/// The inputs (inputRows()), the model, the three designs, their conditioning and the
/// warnings.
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
/// An ASCII symbol of the field table or the reports ("theta_r", "m_p_true", "N_enc", "C1",
/// "G12", "theta(0)") in LaTeX math, without the dollars: "\theta_{r}".
std::string texSymbol(const std::string& symbol);
/// A unit ("N m s/rad", "1/s^2", "%") as LaTeX text: "$\mathrm{N\,m\,s/rad}$".
std::string texUnit(const std::string& unit);
/// A value for people ("-0.07196384809", "1.5e-05", "0 + 1.4e-08i", "stable", "-") as LaTeX:
/// numbers in math mode (a true minus sign, "1.5 \times 10^{-5}"), text escaped, "-" as a
/// dash.
std::string texValue(const std::string& value);
/// The rows of `rows` as one LaTeX longtable (quantity, value, unit), a heading row for each
/// section; `title` above it.
std::string latexRowsTable(const std::vector<Row>& rows, const std::string& title);
/// The inputs of the design as the machine rows of the design CSV (section "input"), each
/// line prefixed with `prefix` ("" or "# ").
std::string inputCsv(const DesignInput& input, const std::string& prefix);
std::string markdownRow(const std::vector<std::string>& cells);
/// Text that can stand inside a C comment: no "*/" (nor "/*", which -Wcomment warns on).
std::string commentSafe(std::string s);
/// `text` as comment lines `mark` + " " + up to 90 characters each, broken at spaces (" *" in
/// a C block comment, "%" in Octave, "#" in Python); the lines after the first start with
/// `indent`.
void commentLines(std::ostringstream& out, const std::string& text, const std::string& indent,
                  const std::string& mark = " *");
std::string markdownRule(std::size_t columns);

/// The formats themselves, dispatched by report.cpp.
std::string designJson(const Evaluation& evaluation);
std::string designText(const Evaluation& evaluation, ReportFormat format); ///< CSV, MD, LaTeX
std::string designCsv(const Evaluation& evaluation);
std::string simulationJson(const SimulationResult& result, const DesignInput& input);
std::string simulationText(const SimulationResult& result, const DesignInput& input,
                           ReportFormat format);

} // namespace armtune::report_detail
