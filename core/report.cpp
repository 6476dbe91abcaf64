#include "report.h"

#include "design_file.h"
#include "number_format.h"
#include "paper_reference.h"

#include <nlohmann/json.hpp>

#include <functional>
#include <sstream>
#include <stdexcept>

namespace armtune {

using nlohmann::json;
using nlohmann::ordered_json;

namespace {

std::string num(double x) { return formatNumber(x, 10); }
std::string opt(const std::optional<double>& x) { return x ? num(*x) : "-"; }
ordered_json optJson(const std::optional<double>& x) {
    return x ? ordered_json(*x) : ordered_json(nullptr);
}

std::string complexText(const std::complex<double>& z) {
    if (z.imag() == 0.0) {
        return num(z.real());
    }
    return num(z.real()) + (z.imag() < 0 ? " - " : " + ") + num(std::abs(z.imag())) + "i";
}

ordered_json polesJson(const std::array<std::complex<double>, 2>& p) {
    return ordered_json::array({{p[0].real(), p[0].imag()}, {p[1].real(), p[1].imag()}});
}

ordered_json matrixJson(const Eigen::Matrix2d& m) {
    return ordered_json::array({{m(0, 0), m(0, 1)}, {m(1, 0), m(1, 1)}});
}

/// A flat list of (section, quantity, value, unit) used by the CSV, Markdown and LaTeX forms.
struct Row {
    std::string section, quantity, value, unit;
};

std::vector<Row> designRows(const DesignInput& in, const Design& d) {
    std::vector<Row> rows;
    auto add = [&rows](const std::string& s, const std::string& q, const std::string& v,
                       const std::string& u) { rows.push_back({s, q, v, u}); };
    add("input", "mass m", num(in.arm.mass), "kg");
    add("input", "length l", num(in.arm.length), "m");
    add("input", "gravity g", num(in.arm.gravity), "m/s^2");
    add("input", "damping b", num(in.arm.damping), "N m s/rad");
    add("input", "operating point theta_0", num(d.operatingPoint), "rad");
    add("input", "setpoint theta_r", num(in.setpoint), "rad");
    add("input", "period T", num(in.period), "s");
    add("input", "Q", "diag(" + num(in.q1) + ", " + num(in.q2) + ")", "");
    add("input", "R", num(in.r), "");
    add("input", "horizon N", std::to_string(in.horizon), "samples");
    add("input", "holding torque",
        in.holdingTorque == HoldingTorque::LinearModel ? "linear model" : "real arm", "");
    add("model", "C1", num(d.model.C1), "1/s^2");
    add("model", "C2", num(d.model.C2), "1/(kg m^2)");
    add("model", "D", num(d.model.D), "1/s");
    add("model", "u_0", num(d.model.u0), "N m");
    add("model", "G11", num(d.discrete.G(0, 0)), "");
    add("model", "G12", num(d.discrete.G(0, 1)), "s");
    add("model", "G21", num(d.discrete.G(1, 0)), "1/s");
    add("model", "G22", num(d.discrete.G(1, 1)), "");
    add("model", "H1", num(d.discrete.H(0)), "rad/(N m)");
    add("model", "H2", num(d.discrete.H(1)), "rad/(N m s)");
    add("model", "u_ss", num(d.holdingTorque), "N m");
    const std::vector<double> sing = singularPeriods(d.model, in.period, 2);
    std::string singText;
    for (double t : sing) {
        singText += (singText.empty() ? "" : ", ") + num(t);
    }
    add("model", "nearest singular periods", singText.empty() ? "none" : singText, "s");
    if (d.deadbeat.ok()) {
        const DeadbeatDesign& db = *d.deadbeat.value;
        add("deadbeat", "K1", num(db.K(0)), "N m/rad");
        add("deadbeat", "K2", num(db.K(1)), "N m s/rad");
        add("deadbeat", "R (feed-forward)", num(db.feedForward), "N m");
        add("deadbeat", "pole 1", complexText(db.poles[0]), "");
        add("deadbeat", "pole 2", complexText(db.poles[1]), "");
        add("deadbeat", "controllability |det[H GH]|/(C2^2 T^3)", num(db.controllability), "");
        add("deadbeat", "cond([H GH])", num(db.conditionNumber), "");
    } else {
        add("deadbeat", "error", d.deadbeat.error, "");
    }
    if (d.lqr.ok()) {
        const LqrDesign& l = *d.lqr.value;
        add("lqr", "K1", num(l.K(0)), "N m/rad");
        add("lqr", "K2", num(l.K(1)), "N m s/rad");
        add("lqr", "u_ff (feed-forward)", num(l.feedForward), "N m");
        add("lqr", "P11", num(l.P(0, 0)), "");
        add("lqr", "P12", num(l.P(0, 1)), "");
        add("lqr", "P22", num(l.P(1, 1)), "");
        add("lqr", "pole 1", complexText(l.poles[0]), "");
        add("lqr", "pole 2", complexText(l.poles[1]), "");
        add("lqr", "DARE relative residual", num(l.residual), "");
    } else {
        add("lqr", "error", d.lqr.error, "");
    }
    if (d.finiteLqr.ok()) {
        const FiniteHorizonLqr& f = *d.finiteLqr.value;
        add("lqr-finite", "K1(0)", num(f.gains.front()(0)), "N m/rad");
        add("lqr-finite", "K2(0)", num(f.gains.front()(1)), "N m s/rad");
        if (d.lqr.ok()) {
            add("lqr-finite", "|F(0) - P| / |P|",
                num((f.F0 - d.lqr.value->P).norm() / d.lqr.value->P.norm()), "");
        }
    } else {
        add("lqr-finite", "error", d.finiteLqr.error, "");
    }
    return rows;
}

std::string latexEscape(const std::string& s) {
    std::string out;
    for (char c : s) {
        switch (c) {
        case '_':
        case '%':
        case '&':
        case '#':
        case '$':
        case '{':
        case '}':
            out += '\\';
            out += c;
            break;
        case '^':
            out += "\\^{}";
            break;
        case '|':
            out += "\\textbar{}";
            break;
        default:
            out += c;
        }
    }
    return out;
}

std::string csvField(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) {
        return s;
    }
    std::string out = "\"";
    for (char c : s) {
        out += c == '"' ? std::string("\"\"") : std::string(1, c);
    }
    return out + "\"";
}

std::string recoveryText(const ResponseMetrics& m) {
    std::string text;
    for (const auto& r : m.recoveryTimes) {
        text += (text.empty() ? "" : " / ") + opt(r);
    }
    return text.empty() ? "-" : text;
}

std::vector<std::string> metricsHeader() {
    return {"controller", "plant", "rise time (s)", "settling time (s)", "overshoot (%)",
            "steady-state error (rad)", "peak |u| (N m)", "cost J", "recovery (s)"};
}

std::vector<std::string> metricsCells(const Response& s) {
    if (!s.result.ok()) {
        return {toString(s.controller), toString(s.plant), "-", "-", "-", "-", "-", "-", "-"};
    }
    const ResponseMetrics& m = s.metrics;
    return {toString(s.controller), toString(s.plant), opt(m.riseTime), opt(m.settlingTime),
            opt(m.overshoot), opt(m.steadyStateError), num(m.peakTorque), num(m.cost),
            recoveryText(m)};
}

std::string markdownRow(const std::vector<std::string>& cells) {
    std::string line = "|";
    for (const std::string& c : cells) {
        std::string esc;
        for (char ch : c) {
            esc += ch == '|' ? std::string("\\|") : std::string(1, ch);
        }
        line += " " + esc + " |";
    }
    return line + "\n";
}

std::string markdownRule(std::size_t columns) {
    std::string line = "|";
    for (std::size_t i = 0; i < columns; ++i) {
        line += "---|";
    }
    return line + "\n";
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

std::string designJson(const DesignInput& in, const Design& d,
                       const std::array<Response, 8>& responses,
                       const std::vector<PaperComparison>& paper,
                       const Diagnostics& diagnostics, const std::vector<std::string>& warnings) {
    ordered_json j;
    j["armtune"] = ARMTUNE_VERSION;
    j["input"] = ordered_json::parse(designToJson(in));
    ordered_json model;
    model["theta0"] = d.operatingPoint;
    model["u0"] = d.model.u0;
    model["C1"] = d.model.C1;
    model["C2"] = d.model.C2;
    model["D"] = d.model.D;
    model["T"] = d.discrete.period;
    model["G"] = matrixJson(d.discrete.G);
    model["H"] = {d.discrete.H(0), d.discrete.H(1)};
    model["holdingTorque"] = d.holdingTorque;
    model["singularPeriods"] = singularPeriods(d.model, in.period, 2);
    j["model"] = model;
    ordered_json db;
    if (d.deadbeat.ok()) {
        const DeadbeatDesign& x = *d.deadbeat.value;
        db["K"] = {x.K(0), x.K(1)};
        db["R"] = x.feedForward;
        db["poles"] = polesJson(x.poles);
        db["controllability"] = x.controllability;
        db["conditionNumber"] = x.conditionNumber;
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
    ordered_json cond;
    if (diagnostics.deadbeat) {
        cond["deadbeat"] = {{"condition", diagnostics.deadbeat->condition},
                            {"twoStepResidual", diagnostics.deadbeat->twoStepResidual}};
    }
    if (diagnostics.lqr) {
        cond["lqr"] = {{"residual", diagnostics.lqr->residual},
                       {"condition", diagnostics.lqr->condition},
                       {"errorEstimate", diagnostics.lqr->errorEstimate},
                       {"stabilityMargin", diagnostics.lqr->stabilityMargin}};
    }
    j["conditioning"] = cond.is_null() ? ordered_json::object() : cond;
    j["warnings"] = warnings;
    j["responses"] = ordered_json::array();
    for (const Response& s : responses) {
        j["responses"].push_back(metricsJson(s));
    }
    if (!paper.empty()) {
        ordered_json rows = ordered_json::array();
        for (const PaperComparison& p : paper) {
            rows.push_back({{"quantity", p.quantity},
                            {"printed", p.printed},
                            {"computed", p.computed},
                            {"erratum", p.erratum},
                            {"note", p.note}});
        }
        j["paper"] = rows;
    }
    return j.dump(2) + "\n";
}

/// A double literal for C: always with a point or an exponent, negative ones in parentheses.
std::string cNumber(double x) {
    std::string t = formatExact(x);
    if (t.find_first_of(".e") == std::string::npos) {
        t += ".0";
    }
    return x < 0 ? "(" + t + ")" : t;
}

std::string cArray(const std::vector<double>& v) {
    std::string out;
    for (std::size_t i = 0; i < v.size(); ++i) {
        out += (i % 4 == 0 ? "\n    " : " ") + cNumber(v[i]) + (i + 1 < v.size() ? "," : "");
    }
    return out;
}

std::string gainsHeader(const Evaluation& e) {
    const Design& d = e.design;
    std::ostringstream out;
    out << "/* Gains for the one-link arm, generated by ArmTune " << ARMTUNE_VERSION
        << " (do not edit).\n"
        << " * Design: " << designCaption(e.input) << "\n"
        << " * Control law, every ARMTUNE_PERIOD seconds, with theta in rad and omega in rad/s:\n"
        << " *   u = UFF - K1 * theta - K2 * omega   [N m]\n"
        << " * C and C++; all values are exact doubles. */\n"
        << "#ifndef ARMTUNE_GAINS_H\n#define ARMTUNE_GAINS_H\n\n"
        << "#define ARMTUNE_PERIOD " << cNumber(e.input.period) << " /* s */\n"
        << "#define ARMTUNE_SETPOINT " << cNumber(e.input.setpoint) << " /* rad */\n"
        << "#define ARMTUNE_HOLDING_TORQUE " << cNumber(d.holdingTorque) << " /* N m */\n\n";
    if (d.deadbeat.ok()) {
        const DeadbeatDesign& db = *d.deadbeat.value;
        out << "/* Time-optimal (deadbeat) law: both closed-loop poles at z = 0. */\n"
            << "#define ARMTUNE_DEADBEAT_K1 " << cNumber(db.K(0)) << " /* N m/rad */\n"
            << "#define ARMTUNE_DEADBEAT_K2 " << cNumber(db.K(1)) << " /* N m s/rad */\n"
            << "#define ARMTUNE_DEADBEAT_UFF " << cNumber(db.feedForward) << " /* N m */\n\n";
    } else {
        out << "/* Time-optimal (deadbeat) law: not available: " << d.deadbeat.error << " */\n\n";
    }
    if (d.lqr.ok()) {
        const LqrDesign& l = *d.lqr.value;
        out << "/* Steady-state LQR, Q = diag(" << num(e.input.q1) << ", " << num(e.input.q2)
            << "), R = " << num(e.input.r) << "; closed-loop poles " << complexText(l.poles[0])
            << ", " << complexText(l.poles[1]) << ". */\n"
            << "#define ARMTUNE_LQR_K1 " << cNumber(l.K(0)) << " /* N m/rad */\n"
            << "#define ARMTUNE_LQR_K2 " << cNumber(l.K(1)) << " /* N m s/rad */\n"
            << "#define ARMTUNE_LQR_UFF " << cNumber(l.feedForward) << " /* N m */\n\n";
    } else {
        out << "/* Steady-state LQR: not available: " << d.lqr.error << " */\n\n";
    }
    if (d.finiteLqr.ok()) {
        const FiniteHorizonLqr& f = *d.finiteLqr.value;
        std::vector<double> k1, k2;
        for (const Eigen::RowVector2d& k : f.gains) {
            k1.push_back(k(0));
            k2.push_back(k(1));
        }
        out << "/* Finite-horizon LQR: at sample k < ARMTUNE_LQR_HORIZON,\n"
            << " *   u = ARMTUNE_LQR_FINITE_UFF[k] - ARMTUNE_LQR_FINITE_K1[k] * theta\n"
            << " *       - ARMTUNE_LQR_FINITE_K2[k] * omega, and u = ARMTUNE_HOLDING_TORQUE after. */\n"
            << "#define ARMTUNE_LQR_HORIZON " << f.horizon() << "\n"
            << "static const double ARMTUNE_LQR_FINITE_K1[" << f.horizon() << "] = {" << cArray(k1)
            << "};\n"
            << "static const double ARMTUNE_LQR_FINITE_K2[" << f.horizon() << "] = {" << cArray(k2)
            << "};\n"
            << "static const double ARMTUNE_LQR_FINITE_UFF[" << f.horizon() << "] = {"
            << cArray(f.feedForward) << "};\n\n";
    }
    out << "#endif /* ARMTUNE_GAINS_H */\n";
    return out.str();
}

} // namespace

std::string designCaption(const DesignInput& in) {
    std::string text = "m = " + num(in.arm.mass) + " kg, l = " + num(in.arm.length) +
                       " m, g = " + num(in.arm.gravity) + " m/s^2, b = " + num(in.arm.damping) +
                       " N m s/rad, theta_0 = " + num(in.operatingPoint()) + " rad" +
                       (in.linearization == Linearization::AtSetpoint ? " (at the setpoint)" : "") +
                       ", theta_r = " + num(in.setpoint) + " rad, T = " + num(in.period) +
                       " s, Q = diag(" + num(in.q1) + ", " + num(in.q2) + "), R = " + num(in.r) +
                       ", N = " + std::to_string(in.horizon) + ", holding torque of the " +
                       (in.holdingTorque == HoldingTorque::LinearModel ? "linear model" : "real arm");
    if (in.simulation.limitTorque) {
        text += ", |u| <= " + num(in.simulation.maxTorque) + " N m";
    }
    return text;
}

std::string responsesCsv(const Evaluation& e) {
    std::vector<const SimulationResult*> shown;
    std::ostringstream out;
    out << "t";
    std::size_t samples = 0;
    for (const Response& r : e.responses) {
        if (!r.result.ok()) {
            continue;
        }
        shown.push_back(&*r.result.value);
        samples = std::max(samples, r.result.value->time.size());
        const std::string prefix = std::string(toString(r.controller)) + "." + toString(r.plant);
        out << ',' << prefix << ".theta," << prefix << ".omega," << prefix << ".u";
    }
    out << '\n';
    for (std::size_t k = 0; k < samples; ++k) {
        out << formatNumber(static_cast<double>(k) * e.input.period, 15);
        for (const SimulationResult* s : shown) {
            if (k < s->time.size()) {
                out << ',' << formatExact(s->angle[k]) << ',' << formatExact(s->velocity[k]) << ','
                    << formatExact(s->torque[k]);
            } else {
                out << ",,,";
            }
        }
        out << '\n';
    }
    return out.str();
}

ReportFormat parseReportFormat(const std::string& name) {
    if (name == "json") {
        return ReportFormat::Json;
    }
    if (name == "csv") {
        return ReportFormat::Csv;
    }
    if (name == "markdown") {
        return ReportFormat::Markdown;
    }
    if (name == "latex") {
        return ReportFormat::Latex;
    }
    if (name == "header") {
        return ReportFormat::Header;
    }
    throw std::invalid_argument("parseReportFormat: unknown format '" + name +
                                "' (valid: json, csv, markdown, latex, header)");
}

std::string designReport(const Evaluation& e, ReportFormat format) {
    const DesignInput& in = e.input;
    const Design& d = e.design;
    const auto& responses = e.responses;
    const std::vector<PaperComparison> paper = comparePaper(in, d);
    if (format == ReportFormat::Json) {
        return designJson(in, d, responses, paper, e.diagnostics, e.warnings());
    }
    if (format == ReportFormat::Header) {
        return gainsHeader(e);
    }
    std::vector<Row> rows = designRows(in, d);
    if (const auto& c = e.diagnostics.deadbeat) {
        rows.push_back({"conditioning", "deadbeat cond([H GH]), scaled state", num(c->condition), ""});
        rows.push_back({"conditioning", "deadbeat two-step residual", num(c->twoStepResidual), ""});
    }
    if (const auto& c = e.diagnostics.lqr) {
        rows.push_back({"conditioning", "LQR DARE condition", num(c->condition), ""});
        rows.push_back({"conditioning", "LQR relative error estimate of P", num(c->errorEstimate), ""});
        rows.push_back({"conditioning", "LQR stability margin 1 - rho", num(c->stabilityMargin), ""});
    }
    for (const std::string& w : e.warnings()) {
        rows.push_back({"warning", "", w, ""});
    }
    std::ostringstream out;
    if (format == ReportFormat::Csv) {
        out << "section,quantity,value,unit\n";
        for (const Row& r : rows) {
            out << csvField(r.section) << ',' << csvField(r.quantity) << ','
                << csvField(r.value) << ',' << csvField(r.unit) << '\n';
        }
        const std::vector<std::string> header = metricsHeader();
        for (const Response& s : responses) {
            const std::vector<std::string> cells = metricsCells(s);
            const std::string section = std::string("response ") + toString(s.controller) + " " +
                                        toString(s.plant);
            for (std::size_t i = 2; i < cells.size(); ++i) {
                out << csvField(section) << ',' << csvField(header[i]) << ','
                    << csvField(cells[i]) << ",\n";
            }
        }
        for (const PaperComparison& p : paper) {
            out << "paper," << csvField(p.quantity + " printed") << ',' << num(p.printed)
                << ",\n";
        }
        return out.str();
    }
    if (format == ReportFormat::Markdown) {
        out << "# ArmTune design\n";
        std::string section;
        for (const Row& r : rows) {
            if (r.section != section) {
                section = r.section;
                out << "\n## " << section << "\n\n| quantity | value | unit |\n|---|---|---|\n";
            }
            out << markdownRow({r.quantity, r.value, r.unit});
        }
        out << "\n## responses\n\n" << markdownRow(metricsHeader())
            << markdownRule(metricsHeader().size());
        for (const Response& s : responses) {
            out << markdownRow(metricsCells(s));
        }
        for (const Response& s : responses) {
            if (s.result.ok() && !s.result.value->message.empty()) {
                out << "\n" << s.result.value->message << "\n";
            }
        }
        if (!paper.empty()) {
            out << "\n## the paper's printed values\n\n"
                << markdownRow({"quantity", "printed", "computed", "note"}) << markdownRule(4);
            for (const PaperComparison& p : paper) {
                out << markdownRow({p.quantity, num(p.printed), num(p.computed),
                                    (p.erratum ? "erratum: " : "") + p.note});
            }
        }
        return out.str();
    }
    // LaTeX (booktabs)
    out << "% ArmTune design report; needs \\usepackage{booktabs}\n"
        << "\\begin{tabular}{llll}\n\\toprule\nsection & quantity & value & unit \\\\\n\\midrule\n";
    std::string section;
    for (const Row& r : rows) {
        if (!section.empty() && r.section != section) {
            out << "\\midrule\n";
        }
        section = r.section;
        out << latexEscape(r.section) << " & " << latexEscape(r.quantity) << " & "
            << latexEscape(r.value) << " & " << latexEscape(r.unit) << " \\\\\n";
    }
    out << "\\bottomrule\n\\end{tabular}\n\n";
    const std::vector<std::string> header = metricsHeader();
    out << "\\begin{tabular}{" << std::string(header.size(), 'l') << "}\n\\toprule\n";
    for (std::size_t i = 0; i < header.size(); ++i) {
        out << (i ? " & " : "") << latexEscape(header[i]);
    }
    out << " \\\\\n\\midrule\n";
    for (const Response& s : responses) {
        const std::vector<std::string> cells = metricsCells(s);
        for (std::size_t i = 0; i < cells.size(); ++i) {
            out << (i ? " & " : "") << latexEscape(cells[i]);
        }
        out << " \\\\\n";
    }
    out << "\\bottomrule\n\\end{tabular}\n";
    return out.str();
}

std::string simulationReport(const SimulationResult& r, ReportFormat format) {
    std::ostringstream out;
    const std::size_t n = r.time.size();
    auto forEach = [&](const std::function<void(std::size_t)>& f) {
        for (std::size_t k = 0; k < n; ++k) {
            f(k);
        }
    };
    switch (format) {
    case ReportFormat::Header:
        throw std::invalid_argument("simulationReport: a time series has no header format");
    case ReportFormat::Json: {
        ordered_json j;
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
        return j.dump(2) + "\n";
    }
    case ReportFormat::Csv:
        out << "t,theta,omega,u\n";
        forEach([&](std::size_t k) {
            out << formatNumber(r.time[k], 15) << ',' << formatExact(r.angle[k]) << ','
                << formatExact(r.velocity[k]) << ',' << formatExact(r.torque[k]) << '\n';
        });
        break;
    case ReportFormat::Markdown:
        out << "| t (s) | theta (rad) | omega (rad/s) | u (N m) |\n|---|---|---|---|\n";
        forEach([&](std::size_t k) {
            out << "| " << num(r.time[k]) << " | " << num(r.angle[k]) << " | "
                << num(r.velocity[k]) << " | " << num(r.torque[k]) << " |\n";
        });
        break;
    case ReportFormat::Latex:
        out << "% needs \\usepackage{booktabs}\n\\begin{tabular}{rrrr}\n\\toprule\n"
               "$t$ (s) & $\\theta$ (rad) & $\\omega$ (rad/s) & $u$ (N m) \\\\\n\\midrule\n";
        forEach([&](std::size_t k) {
            out << num(r.time[k]) << " & " << num(r.angle[k]) << " & " << num(r.velocity[k])
                << " & " << num(r.torque[k]) << " \\\\\n";
        });
        out << "\\bottomrule\n\\end{tabular}\n";
        break;
    }
    if (!r.message.empty() && format != ReportFormat::Csv) {
        out << "\n" << r.message << "\n";
    }
    return out.str();
}

} // namespace armtune
