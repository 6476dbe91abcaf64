#include "report_requirements.h"

#include "design_file.h"
#include "fields.h"
#include "json_enums.h"
#include "number_format.h"
#include "report_detail.h"
#include "version.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <stdexcept>

namespace armtune {

namespace {

using nlohmann::ordered_json;

std::string boundText(const Requirement& r) {
    const std::string unit = requirementUnit(r);
    return formatNumber(r.bound, 6) + (unit.empty() ? "" : " " + unit);
}

ordered_json resultJson(const RequirementResult& r) {
    ordered_json j;
    j["expression"] = requirementExpression(r.requirement);
    j["kind"] = r.requirement.kind;
    j["bound"] = r.requirement.bound;
    j["unit"] = requirementUnit(r.requirement);
    j["robust"] = r.requirement.robust;
    j["pass"] = r.pass;
    const bool infinite = r.measure.value && std::isinf(*r.measure.value);
    j["value"] = r.measure.value && !infinite ? ordered_json(*r.measure.value) : ordered_json();
    j["infinite"] = infinite;
    j["why"] = r.measure.value ? ordered_json() : ordered_json(r.measure.why);
    j["worst"] = r.requirement.robust ? ordered_json(r.where) : ordered_json();
    j["points"] = r.points;
    j["violation"] = r.violation;
    return j;
}

ordered_json resultsJson(const std::vector<RequirementResult>& results) {
    ordered_json list = ordered_json::array();
    for (const RequirementResult& r : results) {
        list.push_back(resultJson(r));
    }
    return list;
}

void requireFormat(ReportFormat format, std::initializer_list<ReportFormat> valid,
                   const char* what) {
    for (ReportFormat f : valid) {
        if (f == format) {
            return;
        }
    }
    throw std::invalid_argument(std::string(what) + ": no such format");
}

std::string optionalCell(const std::optional<double>& x) { return x ? formatExact(*x) : ""; }

} // namespace

std::string requirementLines(const std::vector<RequirementResult>& results) {
    std::size_t width = 0;
    for (const RequirementResult& r : results) {
        width = std::max(width, requirementExpression(r.requirement).size());
    }
    std::string text;
    for (const RequirementResult& r : results) {
        std::string expression = requirementExpression(r.requirement);
        expression.resize(width, ' ');
        text += std::string(r.pass ? "PASS  " : "FAIL  ") + expression + "  measured " +
                measureText(r) + ", bound " + boundText(r.requirement);
        if (!r.pass && r.measure.value) {
            text += ", misses by " + formatNumber(100.0 * r.violation, 3) + " %";
        }
        if (r.requirement.robust) {
            text += "; worst of " + std::to_string(r.points) + " arms at " + r.where;
        }
        text += "\n";
    }
    return text;
}

std::string checkReport(const std::vector<RequirementResult>& results, Controller controller,
                        Plant plant, ReportFormat format) {
    requireFormat(format, {ReportFormat::Markdown, ReportFormat::Json}, "checkReport");
    if (format == ReportFormat::Markdown) {
        return requirementLines(results);
    }
    ordered_json j;
    j["armtune"] = ARMTUNE_VERSION;
    j["controller"] = toString(controller);
    j["plant"] = toString(plant);
    j["pass"] = allPass(results);
    j["requirements"] = resultsJson(results);
    return j.dump(2) + "\n";
}

std::string tuneReport(const TuneResult& result, const TuneSpec& spec, ReportFormat format) {
    requireFormat(format, {ReportFormat::Markdown, ReportFormat::Json}, "tuneReport");
    const char* objective = enumName(spec.objective);
    if (format == ReportFormat::Json) {
        ordered_json j;
        j["armtune"] = ARMTUNE_VERSION;
        j["controller"] = toString(spec.controller);
        j["plant"] = toString(spec.plant);
        j["objective"] = objective;
        j["feasible"] = result.feasible;
        j["objectiveValue"] = result.objective;
        j["evaluations"] = result.evaluations;
        j["message"] = result.message.empty() ? ordered_json() : ordered_json(result.message);
        j["seed"] = spec.seed;
        ordered_json fields = ordered_json::object();
        for (const TuneVariable& v : spec.vary) {
            fields[v.key] = findField(v.key)->get(result.input);
        }
        j["fields"] = fields;
        j["requirements"] = resultsJson(result.results);
        j["design"] = ordered_json::parse(designToJson(result.input));
        return j.dump(2) + "\n";
    }
    std::string text = result.feasible ? "Design found (every requirement holds):\n"
                                       : "No design meets every requirement; the closest:\n";
    for (const TuneVariable& v : spec.vary) {
        const FieldSpec& f = *findField(v.key);
        text += "  " + f.textLabel() + " = " + fieldText(f, result.input, 6) +
                (f.range.unit[0] ? std::string(" ") + f.range.unit : "") + "   (searched " +
                formatNumber(v.low, 4) + " to " + formatNumber(v.high, 4) +
                (v.logarithmic ? ", log scale" : "") + ")\n";
    }
    text += "\n" + requirementLines(result.results) + "\n";
    text += "Objective (" + std::string(objective) + "): " + formatNumber(result.objective, 6) +
            "; " + std::to_string(result.evaluations) + " evaluations, seed " +
            std::to_string(spec.seed) + "\n";
    if (!result.message.empty()) {
        text += "Note: " + result.message + "\n";
    }
    return text;
}

std::string exploreReport(const std::vector<ExplorePoint>& points, ReportFormat format) {
    requireFormat(format, {ReportFormat::Csv, ReportFormat::Json}, "exploreReport");
    if (format == ReportFormat::Json) {
        ordered_json list = ordered_json::array();
        for (const ExplorePoint& p : points) {
            ordered_json j;
            j["r"] = p.r;
            j["q1"] = p.q1;
            j["period"] = p.period;
            j["designed"] = p.designed;
            j["settlingTime"] = p.settlingTime ? ordered_json(*p.settlingTime) : ordered_json();
            j["peakTorque"] = p.designed ? ordered_json(p.peakTorque) : ordered_json();
            j["delayMargin"] = p.delayMargin ? ordered_json(*p.delayMargin) : ordered_json();
            j["delayMarginInfinite"] = p.delayMarginInfinite;
            j["cost"] = p.designed ? ordered_json(p.cost) : ordered_json();
            j["meets"] = p.meets;
            j["pareto"] = p.pareto;
            j["error"] = p.error.empty() ? ordered_json() : ordered_json(p.error);
            list.push_back(j);
        }
        return list.dump(1) + "\n";
    }
    std::string text = "r,q1,period,designed,settling_time,peak_torque,delay_margin,cost,meets,"
                       "pareto,error\n";
    for (const ExplorePoint& p : points) {
        text += formatExact(p.r) + "," + formatExact(p.q1) + "," + formatExact(p.period) + "," +
                (p.designed ? "true" : "false") + "," + optionalCell(p.settlingTime) + "," +
                (p.designed ? formatExact(p.peakTorque) : "") + "," +
                (p.delayMarginInfinite ? "inf" : optionalCell(p.delayMargin)) + "," +
                (p.designed ? formatExact(p.cost) : "") + "," + (p.meets ? "true" : "false") + "," +
                (p.pareto ? "true" : "false") + "," + report_detail::csvField(p.error) + "\n";
    }
    return text;
}

} // namespace armtune
