#include "report_detail.h"

#include "design_file.h"
#include "fields.h"
#include "json_enums.h"
#include "number_format.h"
#include "paper_reference.h"
#include "version.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace armtune::report_detail {

using nlohmann::ordered_json;

namespace {

ordered_json optJson(const std::optional<double>& x) {
    return x ? ordered_json(*x) : ordered_json(nullptr);
}

ordered_json polesJson(const std::array<std::complex<double>, 2>& p) {
    return ordered_json::array({{p[0].real(), p[0].imag()}, {p[1].real(), p[1].imag()}});
}

ordered_json matrixJson(const Eigen::Matrix2d& m) {
    return ordered_json::array({{m(0, 0), m(0, 1)}, {m(1, 0), m(1, 1)}});
}

ordered_json metricsJson(const Response& s) {
    ordered_json j;
    j["controller"] = toString(s.controller);
    j["plant"] = toString(s.plant);
    if (!s.result.ok()) {
        j["error"] = s.result.error;
        return j;
    }
    const ResponseMetrics& m = s.metrics;
    const SimulationResult& r = *s.result.value;
    j["status"] = r.status == SimulationStatus::Completed ? "completed" : "diverged";
    if (!r.message.empty()) {
        j["message"] = r.message;
    }
    j["riseTime"] = optJson(m.riseTime);
    j["settlingTime"] = optJson(m.settlingTime);
    j["overshoot"] = optJson(m.overshoot);
    j["steadyStateError"] = optJson(m.steadyStateError);
    j["peakTorque"] = m.peakTorque;
    j["cost"] = m.cost;
    j["recoveryTimes"] = ordered_json::array();
    for (const auto& r : m.recoveryTimes) {
        j["recoveryTimes"].push_back(optJson(r));
    }
    return j;
}

ordered_json modelJson(const DesignInput& in, const Design& d) {
    ordered_json model;
    model["operatingPoint"] = d.operatingPoint;
    model["u0"] = d.model.u0;
    model["C1"] = d.model.C1;
    model["C2"] = d.model.C2;
    model["D"] = d.model.D;
    model["T"] = d.discrete.period;
    model["G"] = matrixJson(d.discrete.G);
    model["H"] = {d.discrete.H(0), d.discrete.H(1)};
    model["steadyStateTorque"] = d.holdingTorque;
    model["singularPeriods"] = singularPeriods(d.model, in.period, 2);
    return model;
}

ordered_json polesJson(const std::vector<std::complex<double>>& poles) {
    ordered_json j = ordered_json::array();
    for (const auto& p : poles) {
        j.push_back({p.real(), p.imag()});
    }
    return j;
}

ordered_json vectorJson(const Eigen::RowVectorXd& v) {
    ordered_json j = ordered_json::array();
    for (Eigen::Index i = 0; i < v.size(); ++i) {
        j.push_back(v(i));
    }
    return j;
}

ordered_json matrixJson(const Eigen::MatrixXd& m) {
    ordered_json j = ordered_json::array();
    for (Eigen::Index r = 0; r < m.rows(); ++r) {
        j.push_back(vectorJson(m.row(r)));
    }
    return j;
}

/// j[key] for a controller beyond the paper: nothing while its switch is off, {"error"} when it
/// could not be designed, else what `fill` writes of its design.
template <class T, class F>
void outcomeJson(ordered_json& j, const char* key, const Outcome<T>& o, F&& fill) {
    if (o.off) {
        return;
    }
    ordered_json x;
    if (o.ok()) {
        fill(*o.value, x);
    } else {
        x["error"] = o.error;
    }
    j[key] = x;
}

/// The controllers beyond the paper that are on (docs/method.md section 11), each its design or
/// its error, added to `j`: "deadbeatDelay", "lqrDelay", "lqi", "minTime", "scheduled".
void beyondPaperJson(const Design& d, ordered_json& j) {
    auto augmented = [](bool lqr) {
        return [lqr](const AugmentedDesign& a, ordered_json& x) {
            x["K"] = vectorJson(a.K);
            x["memory"] = a.memory;
            x["feedForward"] = a.feedForward;
            x["poles"] = polesJson(a.poles);
            if (lqr) {
                x["P"] = matrixJson(a.P);
                x["residual"] = a.residual;
                x["iterations"] = a.iterations;
            } else {
                x["reachSamples"] = a.reachSamples;
                x["conditionControllability"] = a.conditionNumber;
            }
        };
    };
    outcomeJson(j, "deadbeatDelay", d.deadbeatDelay, augmented(false));
    outcomeJson(j, "lqrDelay", d.lqrDelay, augmented(true));
    outcomeJson(j, "lqi", d.lqi, [](const AugmentedDesign& a, ordered_json& x) {
        x["K"] = {a.K(0), a.K(1)};
        x["Ki"] = a.K(2);
        x["P"] = matrixJson(a.P);
        x["poles"] = polesJson(a.poles);
        x["residual"] = a.residual;
        x["iterations"] = a.iterations;
    });
    outcomeJson(j, "minTime", d.minTime, [](const MinTimeDesign& m, ordered_json& x) {
        x["samples"] = m.plan.samples;
        x["time"] = m.plan.time;
        x["umax"] = m.problem.umax;
        x["torque"] = m.plan.torque;
        x["final"] = {m.plan.final(0), m.plan.final(1)};
    });
    outcomeJson(j, "scheduled", d.scheduled, [](const GainSchedule& g, ordered_json& x) {
        x["points"] = ordered_json::array();
        for (std::size_t i = 0; i < g.angles.size(); ++i) {
            x["points"].push_back({{"theta0", g.angles[i]},
                                   {"K", {g.gains[i](0), g.gains[i](1)}},
                                   {"feedForward", g.feedForward[i]},
                                   {"holdingTorque", g.holdingTorque[i]}});
        }
    });
}

/// "deadbeat", "lqr" and "lqrFinite", each its design or its error, added to `j`, then the
/// controllers beyond the paper that are on.
void controllersJson(const Design& d, ordered_json& j) {
    ordered_json db;
    if (d.deadbeat.ok()) {
        const DeadbeatDesign& x = *d.deadbeat.value;
        db["K"] = {x.K(0), x.K(1)};
        db["feedForward"] = x.feedForward;
        db["poles"] = polesJson(x.poles);
        db["controllability"] = x.controllability;
        db["conditionHGH"] = x.conditionNumber;
    } else {
        db["error"] = d.deadbeat.error;
    }
    j["deadbeat"] = db;
    ordered_json lqr;
    if (d.lqr.ok()) {
        const LqrDesign& x = *d.lqr.value;
        lqr["K"] = {x.K(0), x.K(1)};
        lqr["feedForward"] = x.feedForward;
        lqr["P"] = matrixJson(x.P);
        lqr["poles"] = polesJson(x.poles);
        lqr["residual"] = x.residual;
        lqr["iterations"] = x.iterations;
    } else {
        lqr["error"] = d.lqr.error;
    }
    j["lqr"] = lqr;
    ordered_json fin;
    if (d.finiteLqr.ok()) {
        const FiniteHorizonLqr& x = *d.finiteLqr.value;
        fin["horizon"] = x.horizon();
        fin["K0"] = {x.gains.front()(0), x.gains.front()(1)};
        fin["F0"] = matrixJson(x.F0);
    } else {
        fin["error"] = d.finiteLqr.error;
    }
    j["lqrFinite"] = fin;
    beyondPaperJson(d, j);
}

ordered_json conditioningJson(const Diagnostics& diagnostics) {
    ordered_json cond = ordered_json::object();
    if (diagnostics.deadbeat) {
        cond["deadbeat"] = {{"conditionHGHScaled", diagnostics.deadbeat->condition},
                            {"twoStepResidual", diagnostics.deadbeat->twoStepResidual},
                            {"poleAccuracy", diagnostics.deadbeat->poleAccuracy}};
    }
    if (diagnostics.lqr) {
        cond["lqr"] = {{"residual", diagnostics.lqr->residual},
                       {"dareCondition", diagnostics.lqr->condition},
                       {"errorEstimate", diagnostics.lqr->errorEstimate},
                       {"stabilityMargin", diagnostics.lqr->stabilityMargin},
                       {"poleAccuracy", diagnostics.lqr->poleAccuracy}};
    }
    return cond;
}

ordered_json loopMarginsJson(const LoopMargins& m) {
    ordered_json j;
    j["stable"] = m.stable;
    j["gainMargin"] = optJson(m.gainMargin);
    j["gainMarginFrequency"] = optJson(m.gainMarginFrequency);
    j["lowerGainMargin"] = optJson(m.lowerGainMargin);
    j["lowerGainMarginFrequency"] = optJson(m.lowerGainMarginFrequency);
    j["phaseMargin"] = optJson(m.phaseMargin);
    j["phaseMarginFrequency"] = optJson(m.phaseMarginFrequency);
    j["crossovers"] = ordered_json::array();
    for (const Crossover& c : m.crossovers) {
        j["crossovers"].push_back({{"frequency", c.frequency}, {"phaseMargin", c.phaseMargin}});
    }
    j["delayMargin"] = optJson(m.delayMargin);
    j["delayMarginSamples"] = optJson(m.delayMarginSamples);
    j["sensitivityPeak"] = m.sensitivityPeak;
    j["sensitivityPeakFrequency"] = m.sensitivityPeakFrequency;
    j["modulusMargin"] = m.modulusMargin;
    return j;
}

ordered_json controllerMarginsJson(const ControllerMargins& margins) {
    ordered_json j = ordered_json::object();
    if (margins.deadbeat) {
        j["deadbeat"] = loopMarginsJson(*margins.deadbeat);
    }
    if (margins.lqr) {
        j["lqr"] = loopMarginsJson(*margins.lqr);
    }
    for (const auto& [key, c] :
         {std::pair{"deadbeatDelay", Controller::DeadbeatDelay},
          std::pair{"lqrDelay", Controller::LqrDelay}, std::pair{"lqi", Controller::Lqi},
          std::pair{"minTime", Controller::MinTime},
          std::pair{"scheduled", Controller::Scheduled}}) {
        if (const auto& m = margins.of(c)) {
            j[key] = loopMarginsJson(*m);
        }
    }
    return j;
}

ordered_json paperJson(const std::vector<PaperComparison>& paper) {
    ordered_json rows = ordered_json::array();
    for (const PaperComparison& p : paper) {
        rows.push_back({{"quantity", p.quantity},
                        {"printed", p.printed},
                        {"computed", p.computed},
                        {"unit", p.unit},
                        {"erratum", p.erratum},
                        {"note", p.note}});
    }
    return rows;
}

/// The unit of each number of the design report below "input", by its path (a "*" stands
/// for any array index); docs/schemas/design-report.schema.json says the same, and the tests
/// compare the two. "1" for a dimensionless number.
struct PathUnit {
    const char* path;
    const char* unit;
};
constexpr PathUnit kReportUnits[] = {
    {"model.operatingPoint", "rad"},
    {"model.u0", "N m"},
    {"model.C1", "1/s^2"},
    {"model.C2", "1/(kg m^2)"},
    {"model.D", "1/s"},
    {"model.T", "s"},
    {"model.G.0.0", "1"},
    {"model.G.0.1", "s"},
    {"model.G.1.0", "1/s"},
    {"model.G.1.1", "1"},
    {"model.H.0", "rad/(N m)"},
    {"model.H.1", "rad/(N m s)"},
    {"model.steadyStateTorque", "N m"},
    {"model.singularPeriods.*", "s"},
    {"deadbeat.K.0", "N m/rad"},
    {"deadbeat.K.1", "N m s/rad"},
    {"deadbeat.feedForward", "N m"},
    {"deadbeat.poles.*.*", "1"},
    {"deadbeat.controllability", "1"},
    {"deadbeat.conditionHGH", "1"},
    {"lqr.K.0", "N m/rad"},
    {"lqr.K.1", "N m s/rad"},
    {"lqr.feedForward", "N m"},
    {"lqr.P.*.*", "1"},
    {"lqr.poles.*.*", "1"},
    {"lqr.residual", "1"},
    {"lqr.iterations", "1"},
    {"deadbeatDelay.K.0", "N m/rad"},
    {"deadbeatDelay.K.1", "N m s/rad"},
    {"deadbeatDelay.feedForward", "N m"},
    {"deadbeatDelay.reachSamples", "samples"},
    {"deadbeatDelay.memory", "samples"},
    {"lqrDelay.K.0", "N m/rad"},
    {"lqrDelay.K.1", "N m s/rad"},
    {"lqrDelay.feedForward", "N m"},
    {"lqrDelay.memory", "samples"},
    {"lqi.K.0", "N m/rad"},
    {"lqi.K.1", "N m s/rad"},
    {"lqi.Ki", "N m/(rad s)"},
    {"minTime.samples", "samples"},
    {"minTime.time", "s"},
    {"minTime.umax", "N m"},
    {"minTime.torque.*", "N m"},
    {"minTime.final.0", "rad"},
    {"minTime.final.1", "rad/s"},
    {"scheduled.points.*.theta0", "rad"},
    {"scheduled.points.*.K.0", "N m/rad"},
    {"scheduled.points.*.K.1", "N m s/rad"},
    {"scheduled.points.*.feedForward", "N m"},
    {"scheduled.points.*.holdingTorque", "N m"},
    {"lqrFinite.horizon", "samples"},
    {"lqrFinite.K0.0", "N m/rad"},
    {"lqrFinite.K0.1", "N m s/rad"},
    {"lqrFinite.F0.*.*", "1"},
    {"conditioning.deadbeat.conditionHGHScaled", "1"},
    {"conditioning.deadbeat.twoStepResidual", "1"},
    {"conditioning.deadbeat.poleAccuracy", "1"},
    {"conditioning.lqr.residual", "1"},
    {"conditioning.lqr.dareCondition", "1"},
    {"conditioning.lqr.errorEstimate", "1"},
    {"conditioning.lqr.stabilityMargin", "1"},
    {"conditioning.lqr.poleAccuracy", "1"},
    {"margins.*.gainMargin", "1"},
    {"margins.*.gainMarginFrequency", "rad/s"},
    {"margins.*.lowerGainMargin", "1"},
    {"margins.*.lowerGainMarginFrequency", "rad/s"},
    {"margins.*.phaseMargin", "deg"},
    {"margins.*.phaseMarginFrequency", "rad/s"},
    {"margins.*.crossovers.*.frequency", "rad/s"},
    {"margins.*.crossovers.*.phaseMargin", "deg"},
    {"margins.*.delayMargin", "s"},
    {"margins.*.delayMarginSamples", "samples"},
    {"margins.*.sensitivityPeak", "1"},
    {"margins.*.sensitivityPeakFrequency", "rad/s"},
    {"margins.*.modulusMargin", "1"},
    {"responses.*.riseTime", "s"},
    {"responses.*.settlingTime", "s"},
    {"responses.*.overshoot", "%"},
    {"responses.*.steadyStateError", "rad"},
    {"responses.*.peakTorque", "N m"},
    {"responses.*.cost", "1"},
    {"responses.*.recoveryTimes.*", "s"},
};

/// True when `path` matches `pattern` part by part ("*" matches any one part).
bool pathMatches(const std::string& pattern, const std::string& path) {
    std::size_t a = 0, b = 0;
    while (a <= pattern.size() && b <= path.size()) {
        const std::size_t ae = std::min(pattern.find('.', a), pattern.size());
        const std::size_t be = std::min(path.find('.', b), path.size());
        const std::string pa = pattern.substr(a, ae - a), pb = path.substr(b, be - b);
        if (pa != "*" && pa != pb) {
            return false;
        }
        if (ae == pattern.size() || be == path.size()) {
            return ae == pattern.size() && be == path.size();
        }
        a = ae + 1;
        b = be + 1;
    }
    return false;
}

/// The unit of the number at `path` ("input.arm.mass", "model.G.0.1") of `root`.
std::string unitOf(const std::string& path, const ordered_json& root) {
    const std::string input = "input.";
    if (path.compare(0, input.size(), input) == 0) {
        const std::string key = path.substr(input.size());
        if (key.compare(0, 13, "disturbances.") == 0) {
            const std::size_t dot = key.find('.', 13);
            const std::string member = key.substr(dot + 1);
            if (member == "size") { // the event's own unit
                const std::size_t i = std::stoul(key.substr(13, dot - 13));
                const std::string unit = root["input"]["disturbances"][i]["unit"];
                return unit == "fraction" ? "1" : unit;
            }
            return "s";
        }
        if (key.compare(0, 13, "requirements.") == 0) { // the bound, in its kind's unit
            const std::size_t i = std::stoul(key.substr(13, key.find('.', 13) - 13));
            const ordered_json& r = root["input"]["requirements"][i];
            Requirement q;
            q.kind = r["kind"].get<RequirementKind>();
            q.inSamples = r.value("inSamples", false);
            const std::string unit = requirementUnit(q);
            return unit.empty() ? "1" : unit;
        }
        const FieldSpec* f = findField(key);
        return f && f->range.unit[0] != '\0' ? f->range.unit : "1";
    }
    for (const PathUnit& u : kReportUnits) {
        if (pathMatches(u.path, path)) {
            return u.unit;
        }
    }
    if (path.compare(0, 6, "paper.") == 0) { // printed, computed
        const std::size_t dot = path.find('.', 6);
        return root["paper"][std::stoul(path.substr(6, dot - 6))]["unit"];
    }
    return "1";
}

/// One line of the machine CSV: the path's first part, the rest, the value, its unit.
std::string csvLine(const std::string& path, const ordered_json& value, const ordered_json& root) {
    const std::size_t dot = path.find('.');
    std::string cell, unit;
    if (value.is_number_float()) {
        // As the JSON text: a number that is not finite is null there, an empty cell here.
        const double x = value.get<double>();
        cell = std::isfinite(x) ? formatExact(x) : "";
    } else if (value.is_number()) {
        cell = value.dump();
    } else if (value.is_boolean()) {
        cell = value.get<bool>() ? "true" : "false";
    } else if (value.is_string()) {
        cell = value.get<std::string>();
    } else if (!value.is_null()) {
        cell = value.dump(); // an empty list or object: "[]", "{}"
    }                        // null: an empty cell
    if (value.is_number() || value.is_null()) {
        unit = unitOf(path, root);
    }
    return csvField(path.substr(0, dot)) + ',' +
           csvField(dot == std::string::npos ? "" : path.substr(dot + 1)) + ',' + csvField(cell) +
           ',' + csvField(unit) + '\n';
}

/// Every scalar of `j` below `path` as CSV lines, in document order (arrays by index); an
/// empty array or object as one line, its value "[]" or "{}".
void flatten(const ordered_json& j, const std::string& path, const ordered_json& root,
             std::string& out) {
    if ((j.is_object() || j.is_array()) && !j.empty()) {
        std::size_t i = 0;
        for (auto it = j.begin(); it != j.end(); ++it, ++i) {
            const std::string part = j.is_object() ? it.key() : std::to_string(i);
            flatten(*it, path.empty() ? part : path + "." + part, root, out);
        }
        return;
    }
    out += csvLine(path, j, root);
}

ordered_json designJsonObject(const Evaluation& e) {
    ordered_json j;
    j["armtune"] = ARMTUNE_VERSION;
    j["input"] = ordered_json::parse(designToJson(e.input));
    j["model"] = modelJson(e.input, e.design);
    controllersJson(e.design, j);
    j["conditioning"] = conditioningJson(e.diagnostics);
    j["margins"] = controllerMarginsJson(e.margins);
    j["warnings"] = e.warnings();
    j["responses"] = ordered_json::array();
    for (const Response& s : e.responses) {
        if (!controllerOff(e.design, s.controller)) { // a controller that is off has none
            j["responses"].push_back(metricsJson(s));
        }
    }
    const std::vector<PaperComparison> paper = comparePaper(e.input, e.design);
    if (!paper.empty()) {
        j["paper"] = paperJson(paper);
    }
    return j;
}

} // namespace

std::string designJson(const Evaluation& e) { return designJsonObject(e).dump(2) + "\n"; }

std::string designCsv(const Evaluation& e) {
    const ordered_json j = designJsonObject(e);
    std::string out = "section,quantity,value,unit\n";
    flatten(j, "", j, out);
    return out;
}

std::string inputCsv(const DesignInput& input, const std::string& prefix) {
    ordered_json root;
    root["input"] = ordered_json::parse(designToJson(input));
    std::string lines;
    flatten(root, "", root, lines);
    std::string out;
    for (std::size_t from = 0; from < lines.size();) {
        const std::size_t end = lines.find('\n', from);
        out += prefix + lines.substr(from, end + 1 - from);
        from = end + 1;
    }
    return out;
}

std::string marginsJson(const ControllerMargins& margins) {
    return controllerMarginsJson(margins).dump(2) + "\n";
}

std::string robustnessJson(const std::vector<RobustnessRow>& rows,
                           const MonteCarloResult* monteCarlo) {
    ordered_json j;
    j["rows"] = ordered_json::array();
    for (const RobustnessRow& r : rows) {
        j["rows"].push_back({{"massRatio", r.massRatio},
                             {"lengthRatio", r.lengthRatio},
                             {"payloadRatio", r.payloadRatio},
                             {"friction", r.friction},
                             {"delay", r.delay},
                             {"controller", toString(r.controller)},
                             {"stable", r.stable},
                             {"settlingTime", optJson(r.settlingTime)},
                             {"overshoot", optJson(r.overshoot)},
                             {"peakTorque", r.peakTorque},
                             {"cost", r.cost},
                             {"gainMargin", optJson(r.gainMargin)},
                             {"phaseMargin", optJson(r.phaseMargin)},
                             {"delayMargin", optJson(r.delayMargin)}});
    }
    if (monteCarlo) {
        ordered_json summary = ordered_json::object();
        for (const auto& [name, s] :
             {std::pair{"deadbeat", &monteCarlo->deadbeat}, std::pair{"lqr", &monteCarlo->lqr}}) {
            if (*s) {
                const MonteCarloSummary& m = **s;
                summary[name] = {{"arms", m.arms},
                                 {"fractionStable", m.fractionStable},
                                 {"medianSettlingTime", optJson(m.medianSettlingTime)},
                                 {"p95SettlingTime", optJson(m.p95SettlingTime)},
                                 {"medianPeakTorque", m.medianPeakTorque},
                                 {"p95PeakTorque", m.p95PeakTorque},
                                 {"worstGainMargin", optJson(m.worstGainMargin)},
                                 {"worstPhaseMargin", optJson(m.worstPhaseMargin)},
                                 {"worstDelayMargin", optJson(m.worstDelayMargin)}};
            }
        }
        j["summary"] = summary;
    }
    return j.dump(2) + "\n";
}

std::string simulationJson(const SimulationResult& r, const DesignInput& input) {
    ordered_json j;
    j["armtune"] = ARMTUNE_VERSION;
    j["input"] = ordered_json::parse(designToJson(input));
    j["plant"] = toString(r.plant);
    j["controller"] = toString(r.controller);
    j["status"] = r.status == SimulationStatus::Completed ? "completed" : "diverged";
    if (!r.message.empty()) {
        j["message"] = r.message;
    }
    j["t"] = r.time;
    j["theta"] = r.angle;
    j["omega"] = r.velocity;
    j["u"] = r.torque;
    if (!r.measuredAngle.empty()) {
        j["measured_theta"] = r.measuredAngle;
    }
    return j.dump(2) + "\n";
}

} // namespace armtune::report_detail
