// The sweep's rows as CSV and JSON, written row by row so that a sweep of any size streams.

#include "number_format.h"
#include "report.h"
#include "report_detail.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <stdexcept>

namespace armtune {

namespace {

using nlohmann::ordered_json;

void checkFormat(ReportFormat format) {
    if (format != ReportFormat::Csv && format != ReportFormat::Json) {
        throw std::invalid_argument("a sweep is written as csv or json");
    }
}

/// A value of a row: a number, a count, text, or missing (a failed controller's gains, a
/// quantity that is not finite).
struct Cell {
    enum Kind { Number, Count, Text, Missing } kind = Missing;
    double number = 0.0;
    std::string text;
};

Cell number(double x) { return std::isfinite(x) ? Cell{Cell::Number, x, {}} : Cell{}; }
Cell numberIf(bool ok, double x) { return ok ? number(x) : Cell{}; }
Cell text(const std::string& s) { return s.empty() ? Cell{} : Cell{Cell::Text, 0.0, s}; }

/// The cells of a row, in the order of sweepColumns().
std::vector<Cell> cells(const GainRow& r) {
    std::string warnings;
    for (const std::string& w : r.warnings) {
        warnings += (warnings.empty() ? "" : "; ") + w;
    }
    return {number(r.theta0),
            number(r.setpoint),
            number(r.period),
            number(r.C1),
            number(r.holdingTorque),
            numberIf(r.deadbeatOk, r.deadbeatK(0)),
            numberIf(r.deadbeatOk, r.deadbeatK(1)),
            numberIf(r.deadbeatOk, r.deadbeatFeedForward),
            numberIf(r.deadbeatOk, r.deadbeatCondition),
            numberIf(r.lqrOk, r.lqrK(0)),
            numberIf(r.lqrOk, r.lqrK(1)),
            numberIf(r.lqrOk, r.lqrFeedForward),
            numberIf(r.lqrOk, r.lqrResidual),
            numberIf(r.lqrOk, r.lqrStabilityMargin),
            Cell{Cell::Count, static_cast<double>(r.warnings.size()), {}},
            text(warnings),
            text(r.deadbeatError),
            text(r.lqrError)};
}

} // namespace

const std::vector<const char*>& sweepColumns() {
    static const std::vector<const char*> names{"theta0",
                                                "setpoint",
                                                "period",
                                                "C1",
                                                "steadyStateTorque",
                                                "deadbeatK1",
                                                "deadbeatK2",
                                                "deadbeatFeedForward",
                                                "deadbeatConditionHGHScaled",
                                                "lqrK1",
                                                "lqrK2",
                                                "lqrFeedForward",
                                                "lqrResidual",
                                                "lqrStabilityMargin",
                                                "warningCount",
                                                "warnings",
                                                "deadbeatError",
                                                "lqrError"};
    return names;
}

std::string sweepHead(ReportFormat format) {
    checkFormat(format);
    if (format == ReportFormat::Json) {
        return "[\n";
    }
    std::string line;
    for (const char* name : sweepColumns()) {
        line += (line.empty() ? "" : ",") + std::string(name);
    }
    return line + "\n";
}

std::string sweepRow(const GainRow& row, std::size_t index, ReportFormat format) {
    checkFormat(format);
    const std::vector<Cell> values = cells(row);
    const std::vector<const char*>& names = sweepColumns();
    if (format == ReportFormat::Json) {
        ordered_json j;
        for (std::size_t i = 0; i < values.size(); ++i) {
            const Cell& c = values[i];
            switch (c.kind) {
            case Cell::Number:
                j[names[i]] = c.number;
                break;
            case Cell::Count:
                j[names[i]] = static_cast<long long>(c.number);
                break;
            case Cell::Text:
                j[names[i]] = c.text;
                break;
            case Cell::Missing:
                j[names[i]] = nullptr;
                break;
            }
        }
        // The warnings as a list, as in the design report.
        j["warnings"] = row.warnings;
        return (index > 0 ? ",\n" : "") + j.dump();
    }
    std::string line;
    for (std::size_t i = 0; i < values.size(); ++i) {
        const Cell& c = values[i];
        if (i > 0) {
            line += ',';
        }
        if (c.kind == Cell::Number || c.kind == Cell::Count) {
            line += formatExact(c.number);
        } else if (c.kind == Cell::Text) {
            line += report_detail::csvField(c.text);
        }
    }
    return line + "\n";
}

std::string sweepTail(ReportFormat format) {
    checkFormat(format);
    return format == ReportFormat::Json ? "\n]\n" : "";
}

std::string sweepReport(const std::vector<GainRow>& rows, ReportFormat format) {
    std::string out = sweepHead(format);
    for (std::size_t i = 0; i < rows.size(); ++i) {
        out += sweepRow(rows[i], i, format);
    }
    return out + sweepTail(format);
}

} // namespace armtune
