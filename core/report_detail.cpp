#include "report_detail.h"

#include "fields.h"
#include "number_format.h"

#include <cmath>

namespace armtune::report_detail {

namespace {

std::vector<Row> designInputRows(const Evaluation& e) {
    const DesignInput& in = e.input;
    const Design& d = e.design;
    std::vector<Row> rows;
    auto add = [&rows](const std::string& s, const std::string& q, const std::string& v,
                       const std::string& u) {
        rows.push_back({s, q, v, u});
    };
    for (const FieldSpec& f : designFields()) {
        if (f.appliesTo(in)) {
            add("input", f.textLabel(), fieldText(f, in), f.range.unit);
        }
    }
    add("model", "operating point theta_0", num(d.operatingPoint), "rad");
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
        const auto& c = e.diagnostics.deadbeat;
        const auto poles = formatPolePair(db.poles, c ? c->poleAccuracy : 0.0);
        add("deadbeat", "pole 1", poles[0], "");
        add("deadbeat", "pole 2", poles[1], "");
        add("deadbeat", "controllability |det[H GH]|/(C2^2 T^3)", num(db.controllability), "");
        add("deadbeat", "cond([H GH])", formatCondition(db.conditionNumber), "");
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
        const auto& c = e.diagnostics.lqr;
        const auto poles = formatPolePair(l.poles, c ? c->poleAccuracy : 0.0);
        add("lqr", "pole 1", poles[0], "");
        add("lqr", "pole 2", poles[1], "");
        add("lqr", "DARE relative residual", num(l.residual), "");
    } else {
        add("lqr", "error", d.lqr.error, "");
    }
    if (d.finiteLqr.ok()) {
        const FiniteHorizonLqr& f = *d.finiteLqr.value;
        add("lqr-finite", "K1(0)", num(f.gains.front()(0)), "N m/rad");
        add("lqr-finite", "K2(0)", num(f.gains.front()(1)), "N m s/rad");
        if (d.lqr.ok() && e.diagnostics.lqr) {
            // F(0) and P each carry about P's error estimate: a distance below it is noise.
            add("lqr-finite", "|F(0) - P| / |P|",
                formatToAccuracy((f.F0 - d.lqr.value->P).norm() / d.lqr.value->P.norm(),
                                 2.0 * e.diagnostics.lqr->errorEstimate),
                "");
        }
    } else {
        add("lqr-finite", "error", d.finiteLqr.error, "");
    }
    return rows;
}

std::string recoveryText(const ResponseMetrics& m) {
    std::string text;
    for (const auto& r : m.recoveryTimes) {
        text += (text.empty() ? "" : " / ") + opt(r);
    }
    return text.empty() ? "-" : text;
}

} // namespace

std::string num(double x) { return std::isfinite(x) ? formatNumber(x, 10) : std::string("-"); }
std::string opt(const std::optional<double>& x) { return x ? num(*x) : "-"; }
std::vector<Row> designRows(const Evaluation& e) {
    std::vector<Row> rows = designInputRows(e);
    addMarginRows(e.margins, rows);
    if (const auto& c = e.diagnostics.deadbeat) {
        rows.push_back({"conditioning", "deadbeat cond([H GH]), scaled state",
                        formatCondition(c->condition), ""});
        rows.push_back({"conditioning", "deadbeat two-step residual", num(c->twoStepResidual), ""});
    }
    if (const auto& c = e.diagnostics.lqr) {
        // The error estimate is condition x residual: infinite exactly where the condition is.
        rows.push_back({"conditioning", "LQR DARE condition", formatCondition(c->condition), ""});
        rows.push_back({"conditioning", "LQR relative error estimate of P",
                        formatCondition(c->errorEstimate), ""});
        rows.push_back(
            {"conditioning", "LQR stability margin 1 - rho", num(c->stabilityMargin), ""});
    }
    for (const std::string& w : e.warnings()) {
        rows.push_back({"warning", "", w, ""});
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

std::vector<std::string> metricsHeader() {
    return {"controller",        "plant",         "rise time (s)",
            "settling time (s)", "overshoot (%)", "steady-state error (rad)",
            "peak |u| (N m)",    "cost J",        "recovery (s)"};
}

std::vector<std::string> metricsCells(const Response& s) {
    if (!s.result.ok()) {
        return {toString(s.controller), toString(s.plant), "-", "-", "-", "-", "-", "-", "-"};
    }
    const ResponseMetrics& m = s.metrics;
    auto toAccuracy = [](const std::optional<double>& x, double accuracy) {
        return x ? formatToAccuracy(*x, accuracy) : std::string("-");
    };
    return {toString(s.controller),
            toString(s.plant),
            opt(m.riseTime),
            opt(m.settlingTime),
            toAccuracy(m.overshoot, m.overshootAccuracy),
            toAccuracy(m.steadyStateError, m.steadyStateErrorAccuracy),
            num(m.peakTorque),
            num(m.cost),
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

} // namespace armtune::report_detail
