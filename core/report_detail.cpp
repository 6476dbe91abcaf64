#include "report_detail.h"

#include "fields.h"
#include "number_format.h"

#include <cctype>
#include <cmath>
#include <cstring>

namespace armtune::report_detail {

namespace {

/// A row whose quantity is `name` followed by the symbol `symbol` (ASCII, as in the field
/// table), and in LaTeX the symbol in math mode.
Row symbolRow(const std::string& section, const std::string& name, const std::string& symbol,
              const std::string& value, const std::string& unit) {
    const std::string space = name.empty() ? "" : " ";
    return {section, name + space + symbol, value, unit,
            latexEscape(name) + space + "$" + texSymbol(symbol) + "$"};
}

std::string disturbanceKindText(DisturbanceKind kind) {
    switch (kind) {
    case DisturbanceKind::OutputJump:
        return "output jump";
    case DisturbanceKind::TorqueStep:
        return "torque step";
    case DisturbanceKind::TorquePulse:
        break;
    }
    return "torque pulse";
}

void addDisturbanceRows(const DesignInput& in, std::vector<Row>& rows) {
    if (in.disturbances.empty()) {
        rows.push_back({"disturbances", "events", "none", ""});
    }
    for (std::size_t i = 0; i < in.disturbances.size(); ++i) {
        const Disturbance& d = in.disturbances[i];
        const std::string event = "event " + std::to_string(i + 1);
        rows.push_back({"disturbances", event + " kind", disturbanceKindText(d.kind), ""});
        rows.push_back({"disturbances", event + " time", num(d.time), "s"});
        if (d.unit == DisturbanceUnit::FractionOfSetpoint) {
            rows.push_back({"disturbances", event + " size (fraction of the setpoint)", num(d.size),
                            "",
                            latexEscape(event) + " size (fraction of the setpoint $\\theta_{r}$)"});
        } else {
            rows.push_back({"disturbances", event + " size", num(d.size), enumName(d.unit)});
        }
        if (d.hasWidth()) {
            rows.push_back({"disturbances", event + " width", num(d.width), "s"});
        }
    }
}

/// One row a requirement: its expression, and whether it is checked.
void addRequirementRows(const DesignInput& in, std::vector<Row>& rows) {
    for (std::size_t i = 0; i < in.requirements.size(); ++i) {
        const Requirement& r = in.requirements[i];
        rows.push_back({"requirements", "requirement " + std::to_string(i + 1),
                        requirementExpression(r) + (r.enabled ? "" : " (disabled)"), ""});
    }
}

/// "0.1 + 0.2i, 0.3" for the poles of a law beyond the paper.
std::string poleList(const std::vector<std::complex<double>>& poles) {
    std::string text;
    for (const auto& p : poles) {
        text += (text.empty() ? "" : ", ") + formatComplexToAccuracy(p, 0.0, 6);
    }
    return text;
}

/// The rows of the controllers beyond the paper that are on (docs/method.md section 11).
void addBeyondPaperRows(const Design& d, std::vector<Row>& rows) {
    auto add = [&rows](const char* section, const std::string& q, const std::string& v,
                       const char* unit) {
        rows.push_back({section, q, v, unit});
    };
    auto augmented = [&](const char* section, const Outcome<AugmentedDesign>& o, bool lqi) {
        if (o.off) {
            return;
        }
        if (!o.ok()) {
            add(section, "error", o.error, "");
            return;
        }
        const AugmentedDesign& a = *o.value;
        add(section, "K1", num(a.K(0)), "N m/rad");
        add(section, "K2", num(a.K(1)), "N m s/rad");
        if (lqi) {
            add(section, "Ki", num(a.K(2)), "N m/(rad s)");
        } else {
            for (int j = 0; j < a.memory; ++j) {
                add(section,
                    "K_u" + std::to_string(j + 1) + " (on u(k-" + std::to_string(j + 1) + "))",
                    num(a.K(2 + j)), "1");
            }
            add(section, "feed-forward u_ff", num(a.feedForward), "N m");
        }
        add(section, "poles", poleList(a.poles), "");
        if (a.reachSamples > 0) {
            add(section, "samples to the setpoint", std::to_string(a.reachSamples), "samples");
        } else {
            add(section, "DARE relative residual", num(a.residual), "");
        }
    };
    augmented("deadbeat-delay", d.deadbeatDelay, false);
    augmented("lqr-delay", d.lqrDelay, false);
    augmented("lqi", d.lqi, true);
    if (!d.minTime.off) {
        if (!d.minTime.ok()) {
            add("min-time", "error", d.minTime.error, "");
        } else {
            const MinTimeSequence& plan = d.minTime.value->plan;
            add("min-time", "samples to the setpoint N", std::to_string(plan.samples), "samples");
            add("min-time", "time N T", num(plan.time), "s");
            add("min-time", "torque limit u_max", num(d.minTime.value->problem.umax), "N m");
            for (std::size_t k = 0; k < plan.torque.size(); ++k) {
                add("min-time", "u(" + std::to_string(k) + ")", num(plan.torque[k]), "N m");
            }
        }
    }
    if (!d.scheduled.off) {
        if (!d.scheduled.ok()) {
            add("scheduled", "error", d.scheduled.error, "");
        } else {
            const GainSchedule& g = *d.scheduled.value;
            for (std::size_t i = 0; i < g.angles.size(); ++i) {
                const std::string at = " at theta_0 = " + num(g.angles[i]) + " rad";
                add("scheduled", "K1" + at, num(g.gains[i](0)), "N m/rad");
                add("scheduled", "K2" + at, num(g.gains[i](1)), "N m s/rad");
                add("scheduled", "u_ff" + at, num(g.feedForward[i]), "N m");
            }
        }
    }
}

std::vector<Row> modelAndDesignRows(const Evaluation& e) {
    const DesignInput& in = e.input;
    const Design& d = e.design;
    std::vector<Row> rows;
    auto add = [&rows](const std::string& s, const std::string& q, const std::string& v,
                       const std::string& u) { rows.push_back(symbolRow(s, "", q, v, u)); };
    rows.push_back(symbolRow("model", "operating point", "theta_0", num(d.operatingPoint), "rad"));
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
    rows.push_back(symbolRow("model", "steady-state torque", "u_ss", num(d.holdingTorque), "N m"));
    const std::vector<double> sing = singularPeriods(d.model, in.period, 2);
    for (std::size_t i = 0; i < sing.size(); ++i) {
        rows.push_back({"model", "singular period " + std::to_string(i + 1), num(sing[i]), "s"});
    }
    if (sing.empty()) {
        rows.push_back({"model", "singular periods", "none", ""});
    }
    if (d.deadbeat.ok()) {
        const DeadbeatDesign& db = *d.deadbeat.value;
        add("deadbeat", "K1", num(db.K(0)), "N m/rad");
        add("deadbeat", "K2", num(db.K(1)), "N m s/rad");
        rows.push_back(symbolRow("deadbeat", "feed-forward", "R", num(db.feedForward), "N m"));
        const auto& c = e.diagnostics.deadbeat;
        const auto poles = formatPolePair(db.poles, c ? c->poleAccuracy : 0.0);
        rows.push_back({"deadbeat", "pole 1", poles[0], ""});
        rows.push_back({"deadbeat", "pole 2", poles[1], ""});
        rows.push_back({"deadbeat", "controllability |det[H GH]|/(C2^2 T^3)",
                        num(db.controllability), "",
                        "controllability $|\\det[H\\;GH]|/(C_2^2T^3)$"});
        rows.push_back({"deadbeat", "cond([H GH])", formatCondition(db.conditionNumber), "",
                        "$\\mathrm{cond}[H\\;GH]$"});
    } else {
        rows.push_back({"deadbeat", "error", d.deadbeat.error, ""});
    }
    if (d.lqr.ok()) {
        const LqrDesign& l = *d.lqr.value;
        add("lqr", "K1", num(l.K(0)), "N m/rad");
        add("lqr", "K2", num(l.K(1)), "N m s/rad");
        rows.push_back(symbolRow("lqr", "feed-forward", "u_ff", num(l.feedForward), "N m"));
        add("lqr", "P11", num(l.P(0, 0)), "");
        add("lqr", "P12", num(l.P(0, 1)), "");
        add("lqr", "P22", num(l.P(1, 1)), "");
        const auto& c = e.diagnostics.lqr;
        const auto poles = formatPolePair(l.poles, c ? c->poleAccuracy : 0.0);
        rows.push_back({"lqr", "pole 1", poles[0], ""});
        rows.push_back({"lqr", "pole 2", poles[1], ""});
        rows.push_back({"lqr", "DARE relative residual", num(l.residual), ""});
    } else {
        rows.push_back({"lqr", "error", d.lqr.error, ""});
    }
    if (d.finiteLqr.ok()) {
        const FiniteHorizonLqr& f = *d.finiteLqr.value;
        add("lqr-finite", "K1(0)", num(f.gains.front()(0)), "N m/rad");
        add("lqr-finite", "K2(0)", num(f.gains.front()(1)), "N m s/rad");
        if (d.lqr.ok() && e.diagnostics.lqr) {
            // F(0) and P each carry about P's error estimate: a distance below it is noise.
            rows.push_back({"lqr-finite", "|F(0) - P| / |P|",
                            formatToAccuracy((f.F0 - d.lqr.value->P).norm() / d.lqr.value->P.norm(),
                                             2.0 * e.diagnostics.lqr->errorEstimate),
                            "", "$\\|F(0)-P\\|/\\|P\\|$"});
        }
    } else {
        rows.push_back({"lqr-finite", "error", d.finiteLqr.error, ""});
    }
    addBeyondPaperRows(d, rows);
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
std::vector<Row> inputRows(const DesignInput& in) {
    std::vector<Row> rows;
    for (const FieldSpec& f : designFields()) {
        // A field its switch turns off is still an input (it comes back with the switch).
        const std::string unused = f.appliesTo(in) ? "" : " (not used)";
        const std::string label = f.textLabel();
        Row row{"input", label + unused, fieldText(f, in), f.range.unit};
        if (f.symbol[0] != '\0') {
            const std::string name = label.substr(0, label.size() - std::strlen(f.symbol) - 1);
            row.texQuantity = latexEscape(name) + " $" + texSymbol(f.symbol) + "$" + unused;
        }
        rows.push_back(row);
    }
    addDisturbanceRows(in, rows);
    addRequirementRows(in, rows);
    return rows;
}

std::vector<Row> designRows(const Evaluation& e) {
    std::vector<Row> rows = inputRows(e.input);
    const std::vector<Row> design = modelAndDesignRows(e);
    rows.insert(rows.end(), design.begin(), design.end());
    addMarginRows(e.margins, rows);
    if (const auto& c = e.diagnostics.deadbeat) {
        rows.push_back({"conditioning", "deadbeat cond([H GH]), scaled state",
                        formatCondition(c->condition), "",
                        "deadbeat $\\mathrm{cond}[H\\;GH]$, scaled state"});
        rows.push_back({"conditioning", "deadbeat two-step residual", num(c->twoStepResidual), ""});
    }
    if (const auto& c = e.diagnostics.lqr) {
        // The error estimate is condition x residual: infinite exactly where the condition is.
        rows.push_back({"conditioning", "LQR DARE condition", formatCondition(c->condition), ""});
        rows.push_back({"conditioning", "LQR relative error estimate of P",
                        formatCondition(c->errorEstimate), "",
                        "LQR relative error estimate of $P$"});
        rows.push_back({"conditioning", "LQR stability margin 1 - rho", num(c->stabilityMargin), "",
                        "LQR stability margin $1-\\rho$"});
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
            out += "\\textasciicircum{}";
            break;
        case '~':
            out += "\\textasciitilde{}";
            break;
        case '\\':
            out += "\\textbackslash{}";
            break;
        case '|':
            out += "\\textbar{}";
            break;
        case '<':
            out += "\\textless{}";
            break;
        case '>':
            out += "\\textgreater{}";
            break;
        default:
            out += c;
        }
    }
    return out;
}

namespace {

bool isGreek(const std::string& word) {
    for (const char* g : {"alpha", "beta", "theta", "omega", "sigma", "tau", "rho", "epsilon"}) {
        if (word == g) {
            return true;
        }
    }
    return false;
}

/// A subscript part: one character as it is, a word upright ("true", "max").
std::string subscriptPart(const std::string& part) {
    if (isGreek(part)) {
        return "\\" + part;
    }
    return part.size() == 1 || std::isdigit(static_cast<unsigned char>(part[0])) != 0
               ? part
               : "\\mathrm{" + part + "}";
}

bool numberStart(const std::string& s, std::size_t i) {
    auto isDigit = [&](std::size_t k) {
        return k < s.size() && std::isdigit(static_cast<unsigned char>(s[k])) != 0;
    };
    if (!isDigit(i) && !(s[i] == '-' && isDigit(i + 1))) {
        return false;
    }
    if (i == 0) {
        return true;
    }
    const unsigned char before = static_cast<unsigned char>(s[i - 1]);
    return std::isalnum(before) == 0 && before != '_' && before != '.' && before != '^';
}

/// The number that starts at s[i] (numberStart()) as LaTeX math; advances i past it.
std::string texNumber(const std::string& s, std::size_t& i) {
    auto isDigit = [&](std::size_t k) {
        return k < s.size() && std::isdigit(static_cast<unsigned char>(s[k])) != 0;
    };
    std::string mantissa;
    if (s[i] == '-') {
        mantissa += '-';
        ++i;
    }
    while (isDigit(i) || (i < s.size() && s[i] == '.' && isDigit(i + 1))) {
        mantissa += s[i++];
    }
    std::string out = mantissa;
    if (i + 1 < s.size() && (s[i] == 'e' || s[i] == 'E') &&
        (isDigit(i + 1) || ((s[i + 1] == '-' || s[i + 1] == '+') && isDigit(i + 2)))) {
        ++i;
        const bool negative = s[i] == '-';
        i += isDigit(i) ? 0 : 1;
        std::string exponent;
        while (isDigit(i)) {
            exponent += s[i++];
        }
        exponent.erase(0, std::min(exponent.find_first_not_of('0'), exponent.size() - 1));
        const std::string power = "10^{" + std::string(negative ? "-" : "") + exponent + "}";
        out = mantissa == "1" || mantissa == "-1" ? mantissa.substr(0, mantissa.size() - 1) + power
                                                  : mantissa + "\\times " + power; // 1e-06: 10^{-6}
    }
    if (i < s.size() && s[i] == 'i' &&
        (i + 1 == s.size() || std::isalpha(static_cast<unsigned char>(s[i + 1])) == 0)) {
        out += "\\,\\mathrm{i}"; // the imaginary part of a pole
        ++i;
    }
    return out;
}

} // namespace

std::string texSymbol(const std::string& symbol) {
    std::string base = symbol, suffix;
    if (const auto paren = base.find('('); paren != std::string::npos) {
        suffix = base.substr(paren);
        base.erase(paren);
    }
    std::vector<std::string> parts;
    for (std::size_t from = 0;;) {
        const auto bar = base.find('_', from);
        parts.push_back(base.substr(from, bar - from));
        if (bar == std::string::npos) {
            break;
        }
        from = bar + 1;
    }
    std::string head = parts.front(), digits;
    if (!isGreek(head)) {
        while (!head.empty() && std::isdigit(static_cast<unsigned char>(head.back())) != 0) {
            digits.insert(digits.begin(), head.back());
            head.pop_back();
        }
    }
    std::string subscript = digits;
    for (std::size_t i = 1; i < parts.size(); ++i) {
        subscript += (subscript.empty() ? "" : ",") + subscriptPart(parts[i]);
    }
    std::string out = isGreek(head) ? "\\" + head : head;
    if (!subscript.empty()) {
        out += "_{" + subscript + "}";
    }
    return out + suffix;
}

std::string texUnit(const std::string& unit) {
    if (unit.empty()) {
        return "";
    }
    if (unit == "%") {
        return "\\%";
    }
    if (unit == "deg") {
        return "${}^\\circ$";
    }
    std::string out = "$\\mathrm{";
    for (std::size_t i = 0; i < unit.size(); ++i) {
        const char c = unit[i];
        if (c == ' ') {
            out += "\\,";
        } else if (c == '^') {
            out += "^{";
            while (i + 1 < unit.size() && std::isdigit(static_cast<unsigned char>(unit[i + 1]))) {
                out += unit[++i];
            }
            out += "}";
        } else {
            out += c;
        }
    }
    return out + "}$";
}

std::string texValue(const std::string& value) {
    if (value == "-") {
        return "--";
    }
    std::string out, text;
    auto flush = [&] {
        out += latexEscape(text);
        text.clear();
    };
    for (std::size_t i = 0; i < value.size();) {
        if (numberStart(value, i)) {
            flush();
            out += "$" + texNumber(value, i) + "$";
        } else if (value[i] == '-' && i > 0 && value[i - 1] == ' ' && i + 1 < value.size() &&
                   value[i + 1] == ' ') {
            flush();
            out += "$-$"; // "a - bi", "F(0) - P"
            ++i;
        } else {
            text += value[i++];
        }
    }
    flush();
    return out;
}

std::string latexRowsTable(const std::vector<Row>& rows, const std::string& title) {
    // Three paragraph columns within the text width (\tabcolsep 6 pt on each inner side), so
    // that a long quantity or value wraps instead of running into the margin.
    std::string out = "\\noindent\\textbf{" + latexEscape(title) +
                      "}\n\\begin{longtable}{@{}p{0.42\\linewidth}p{0.3\\linewidth}"
                      "p{0.2\\linewidth}@{}}\n\\hline\nquantity & value & unit \\\\\n\\hline\n"
                      "\\endhead\n\\hline\n\\endfoot\n";
    std::string section;
    for (const Row& r : rows) {
        if (r.section != section) {
            section = r.section;
            out += "\\multicolumn{3}{@{}l}{\\textit{" + latexEscape(section) + "}} \\\\\n";
        }
        if (r.quantity.empty() && r.unit.empty()) { // a sentence (a warning)
            out += "\\multicolumn{3}{@{}p{0.92\\linewidth}@{}}{" + texValue(r.value) + "} \\\\\n";
            continue;
        }
        const std::string quantity =
            r.texQuantity.empty() ? latexEscape(r.quantity) : r.texQuantity;
        out += quantity + " & " + texValue(r.value) + " & " + texUnit(r.unit) + " \\\\\n";
    }
    return out + "\\end{longtable}\n";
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
