#include "report_detail.h"

#include "number_format.h"
#include "version.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace armtune::report_detail {

namespace {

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

/// The margins of one loop as constants PREFIX_GAIN_MARGIN ... (docs/method.md section 8); a
/// margin that is infinite or does not exist is not defined, and a comment says so; an
/// unstable loop has none.
void marginLines(std::ostringstream& out, const std::string& prefix, const LoopMargins& m) {
    auto line = [&](const char* name, const std::optional<double>& v, const std::string& unit,
                    const char* none) {
        if (v) {
            out << "#define " << prefix << name << ' ' << cNumber(*v) << " /* " << unit << " */\n";
        } else {
            out << "/* " << prefix << name << ": " << none << " */\n";
        }
    };
    auto at = [](const std::optional<double>& w) {
        return w ? ", at " + num(*w) + " rad/s" : std::string();
    };
    if (!m.stable) {
        out << "/* " << prefix
            << "*: no margins, the closed loop is unstable with this delay. */\n";
        return;
    }
    line("GAIN_MARGIN", m.gainMargin, "factor" + at(m.gainMarginFrequency), "none below 1e6");
    line("LOWER_GAIN_MARGIN", m.lowerGainMargin, "factor" + at(m.lowerGainMarginFrequency),
         "none: stable for every gain factor in (0, 1]");
    line("PHASE_MARGIN", m.phaseMargin, "deg" + at(m.phaseMarginFrequency),
         "none: no gain crossover");
    line("DELAY_MARGIN", m.delayMargin, "s", "none: no gain crossover");
    out << "#define " << prefix << "SENSITIVITY_PEAK " << cNumber(m.sensitivityPeak)
        << " /* Ms = max |1 / (1 + L)| */\n";
}

/// The shortest percentage p that --disturbance reads back as `fraction` (p / 100 equal to
/// it): "7" for 0.07, whose product 0.07 * 100 is 7.000000000000001. A fraction that no
/// percentage gives exactly (one from a design file) gets the nearest, formatExact(100 x).
std::string percentText(double fraction) {
    const double percent = fraction * 100.0;
    auto readsBack = [fraction](const std::string& text) {
        double v = 0.0;
        const auto res = std::from_chars(text.data(), text.data() + text.size(), v);
        return res.ec == std::errc() && v / 100.0 == fraction;
    };
    for (int digits = 1; digits <= 17; ++digits) {
        if (const std::string t = formatNumber(percent, digits); readsBack(t)) {
            return t;
        }
    }
    for (const double p : {std::nextafter(percent, -HUGE_VAL), std::nextafter(percent, HUGE_VAL)}) {
        if (const std::string t = formatExact(p); readsBack(t)) {
            return t;
        }
    }
    return formatExact(percent);
}

/// The disturbance as --disturbance takes it: 2:10%, 2:0.05rad, 3:0.05Nm, 3:0.05Nm/0.3.
std::string disturbanceFlag(const Disturbance& d) {
    std::string size;
    switch (d.unit) {
    case DisturbanceUnit::FractionOfSetpoint:
        size = percentText(d.size) + "%";
        break;
    case DisturbanceUnit::Radians:
        size = formatExact(d.size) + "rad";
        break;
    case DisturbanceUnit::NewtonMetres:
        size = formatExact(d.size) + "Nm" + (d.hasWidth() ? "/" + formatExact(d.width) : "");
        break;
    }
    return formatExact(d.time) + ":" + size;
}

} // namespace

/// Text that can stand inside a C comment: no "*/" (nor "/*", which -Wcomment warns on).
std::string commentSafe(std::string s) {
    for (std::size_t at;
         (at = s.find("*/")) != std::string::npos || (at = s.find("/*")) != std::string::npos;) {
        s.insert(at + 1, " ");
    }
    return s;
}

/// `text` as comment lines `mark` + " " + up to 90 characters each, broken at spaces.
void commentLines(std::ostringstream& out, const std::string& text, const std::string& indent,
                  const std::string& mark) {
    std::string line;
    std::istringstream words(commentSafe(text));
    for (std::string w; words >> w;) {
        if (!line.empty() && line.size() + 1 + w.size() > 90) {
            out << mark << ' ' << line << "\n";
            line = indent;
        }
        line += (line.empty() || line == indent ? "" : " ") + w;
    }
    if (!line.empty() && line != indent) {
        out << mark << ' ' << line << "\n";
    }
}

} // namespace armtune::report_detail

namespace armtune {

using namespace report_detail;

std::string designCommandLine(const DesignInput& in) {
    std::string line;
    for (const FieldSpec& f : designFields()) {
        if (f.flag[0] == '\0') {
            continue;
        }
        if (!f.appliesTo(in)) {
            if (f.offWord[0] != '\0') {
                line += std::string(line.empty() ? "" : " ") + f.flag + " " + f.offWord;
            }
            continue;
        }
        if (f.type == FieldType::Boolean) { // a switch: written when it is on
            if (f.get(in) != 0.0) {
                line += std::string(line.empty() ? "" : " ") + f.flag;
            }
            continue;
        }
        line += std::string(line.empty() ? "" : " ") + f.flag + " " + fieldText(f, in, 17);
    }
    if (in.disturbances.empty()) {
        line += " --no-disturbances";
    }
    for (const Disturbance& d : in.disturbances) {
        line += " --disturbance " + disturbanceFlag(d);
    }
    for (const Requirement& r : in.requirements) { // a disabled one has no flag
        if (r.enabled) {
            line += " --require " + requirementExpression(r);
        }
    }
    return line;
}

bool isHeaderPrefix(const std::string& prefix) {
    if (prefix.empty() || prefix.size() > 32 ||
        std::isdigit(static_cast<unsigned char>(prefix[0]))) {
        return false;
    }
    return std::all_of(prefix.begin(), prefix.end(), [](char c) {
        return (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
    });
}

namespace {

/// An array of the header: `inline constexpr` in C++17, `static const` marked unused in C.
void tableLine(std::ostringstream& out, const std::string& P, const std::string& name,
               const std::vector<double>& values) {
    out << "#if defined(__cplusplus) && __cplusplus >= 201703L\ninline constexpr double\n"
        << "#elif defined(__GNUC__)\nstatic const double __attribute__((unused))\n"
        << "#else\nstatic const double\n#endif\n"
        << P << name << "[" << values.size() << "] = {" << cArray(values) << "};\n";
}

/// The controllers beyond the paper that are on (docs/method.md sections 10, 11).
void beyondPaperLines(std::ostringstream& out, const std::string& P, const Evaluation& e) {
    const Design& d = e.design;
    auto unavailable = [&](const char* what, const std::string& error) {
        out << "/* " << what << ": not available: " << commentSafe(error) << " */\n\n";
    };
    auto memory = [&](const char* what, const std::string& name, const Outcome<AugmentedDesign>& o,
                      const std::optional<LoopMargins>& margins) {
        if (o.off) {
            return;
        }
        if (!o.ok()) {
            unavailable(what, o.error);
            return;
        }
        const AugmentedDesign& a = *o.value;
        out << "/* " << what << " (docs/method.md section 11.1): with U[j] = u(k-1-j), the\n"
            << " * law's own past commands as applied (the delay line starts at the held torque),\n"
            << " *   u = " << P << name << "UFF - " << P << name << "K1 * theta - " << P << name
            << "K2 * omega - sum_j " << P << name << "KU[j] * U[j]. */\n"
            << "#define " << P << name << "K1 " << cNumber(a.K(0)) << " /* N m/rad */\n"
            << "#define " << P << name << "K2 " << cNumber(a.K(1)) << " /* N m s/rad */\n"
            << "#define " << P << name << "UFF " << cNumber(a.feedForward) << " /* N m */\n"
            << "#define " << P << name << "MEMORY " << a.memory << " /* samples */\n";
        if (a.memory > 0) {
            std::vector<double> ku(a.K.data() + 2, a.K.data() + a.K.size());
            tableLine(out, P, name + "KU", ku);
        }
        if (margins) {
            marginLines(out, P + name, *margins);
        }
        out << '\n';
    };
    memory("Deadbeat, delay-compensated", "DEADBEAT_DELAY_", d.deadbeatDelay,
           e.margins.deadbeatDelay);
    memory("LQR, delay-compensated", "LQR_DELAY_", d.lqrDelay, e.margins.lqrDelay);
    if (!d.lqi.off) {
        if (d.lqi.ok()) {
            const AugmentedDesign& a = *d.lqi.value;
            const DiscreteModel& m = d.discrete;
            out << "/* LQR with integral action (docs/method.md section 11.2): the reference\n"
                << " * X^ runs the LQR (" << P << "LQR_K1, _K2, _UFF) on the model\n"
                << " *   X^(k+1) = G (X^ - (THETA0, 0)) + H (u^ - U0) + (THETA0, 0),\n"
                << " * u^ its torque, z(k+1) = z + " << P << "PERIOD * (theta - theta^), and\n"
                << " *   u = u^ - K1 (theta - theta^) - K2 (omega - omega^) - KI z. */\n"
                << "#define " << P << "LQI_K1 " << cNumber(a.K(0)) << " /* N m/rad */\n"
                << "#define " << P << "LQI_K2 " << cNumber(a.K(1)) << " /* N m s/rad */\n"
                << "#define " << P << "LQI_KI " << cNumber(a.K(2)) << " /* N m/(rad s) */\n"
                << "#define " << P << "LQI_THETA0 " << cNumber(d.model.theta0) << " /* rad */\n"
                << "#define " << P << "LQI_U0 " << cNumber(d.model.u0) << " /* N m */\n";
            tableLine(out, P, "LQI_G", {m.G(0, 0), m.G(0, 1), m.G(1, 0), m.G(1, 1)});
            tableLine(out, P, "LQI_H", {m.H(0), m.H(1)});
            if (e.margins.lqi) {
                marginLines(out, P + "LQI_", *e.margins.lqi);
            }
            out << '\n';
        } else {
            unavailable("LQR with integral action", d.lqi.error);
        }
    }
    if (!d.scheduled.off) {
        if (d.scheduled.ok()) {
            const GainSchedule& g = *d.scheduled.value;
            std::vector<double> k1, k2;
            for (const Eigen::RowVector2d& k : g.gains) {
                k1.push_back(k(0));
                k2.push_back(k(1));
            }
            out << "/* Scheduled LQR (docs/method.md section 11.3): K and u_ff linear in the\n"
                << " * measured angle between the points THETA0[i] (the end points' beyond),\n"
                << " *   u = UFF(theta) - K1(theta) * theta - K2(theta) * omega. */\n"
                << "#define " << P << "SCHEDULE_POINTS " << g.angles.size() << "\n";
            tableLine(out, P, "SCHEDULE_THETA0", g.angles);
            tableLine(out, P, "SCHEDULE_K1", k1);
            tableLine(out, P, "SCHEDULE_K2", k2);
            tableLine(out, P, "SCHEDULE_UFF", g.feedForward);
            out << '\n';
        } else {
            unavailable("Scheduled LQR", d.scheduled.error);
        }
    }
    if (!d.minTime.off) {
        if (d.minTime.ok()) {
            const MinTimeDesign& m = *d.minTime.value;
            out << "/* Minimum time under |u| <= " << num(m.problem.umax)
                << " N m (docs/method.md section 10): the plan from theta(0) = "
                << num(e.input.simulation.initialAngle)
                << " rad, omega(0) = " << num(e.input.simulation.initialVelocity)
                << " rad/s on the linear model, then the LQR\n * holds. The feedback law "
                   "re-solves the plan at every sample from the measured state. */\n"
                << "#define " << P << "MIN_TIME_SAMPLES " << m.plan.samples << "\n";
            if (!m.plan.torque.empty()) {
                tableLine(out, P, "MIN_TIME_U", m.plan.torque);
            }
            out << '\n';
        } else {
            unavailable("Minimum time", d.minTime.error);
        }
    }
}

} // namespace

std::string gainsHeader(const Evaluation& e, const std::string& name) {
    if (!isHeaderPrefix(name)) {
        throw std::invalid_argument("the header's prefix '" + name +
                                    "' must be 1 to 32 upper-case letters, digits and _, not "
                                    "starting with a digit");
    }
    const std::string P = name + "_";
    const Design& d = e.design;
    std::ostringstream out;
    out << "/* Gains for the one-link arm, generated by ArmTune " << ARMTUNE_VERSION
        << " (do not edit).\n"
        << " * Design: " << commentSafe(designCaption(e.input)) << "\n"
        << " * Control law, every " << P
        << "PERIOD seconds, with theta in rad and omega in rad/s:\n"
        << " *   u = UFF - K1 * theta - K2 * omega   [N m]\n"
        << " * C and C++; all values are exact doubles; warning-free under -Wall -Wextra. Every\n"
        << " * input, as the command line that designs it again:\n";
    commentLines(out,
                 "armtune-cli design " + designCommandLine(e.input) + " --format header" +
                     (name == "ARMTUNE" ? std::string() : " --prefix " + name),
                 "    ");
    const std::vector<std::string> warnings = e.warnings();
    if (!warnings.empty()) {
        out << " *\n * Warnings (as armtune-cli design prints them):\n";
        for (const std::string& w : warnings) {
            commentLines(out, "- " + w, "  ");
        }
    }
    out << " */\n"
        << "#ifndef " << P << "GAINS_H\n#define " << P << "GAINS_H\n\n"
        << "#define " << P << "PERIOD " << cNumber(e.input.period) << " /* s */\n"
        << "#define " << P << "SETPOINT " << cNumber(e.input.setpoint) << " /* rad */\n"
        << "#define " << P << "HOLDING_TORQUE " << cNumber(d.holdingTorque) << " /* N m */\n"
        << "/* Stability margins: the loop broken at the torque input, with a computation delay of "
        << num(e.input.sensor.delay) << " s (docs/method.md section 8). */\n\n";
    if (d.deadbeat.ok()) {
        const DeadbeatDesign& db = *d.deadbeat.value;
        out << "/* Time-optimal (deadbeat) law: both closed-loop poles at z = 0. */\n"
            << "#define " << P << "DEADBEAT_K1 " << cNumber(db.K(0)) << " /* N m/rad */\n"
            << "#define " << P << "DEADBEAT_K2 " << cNumber(db.K(1)) << " /* N m s/rad */\n"
            << "#define " << P << "DEADBEAT_UFF " << cNumber(db.feedForward) << " /* N m */\n";
        if (e.margins.deadbeat) {
            marginLines(out, P + "DEADBEAT_", *e.margins.deadbeat);
        }
        out << '\n';
    } else {
        out << "/* Time-optimal (deadbeat) law: not available: " << commentSafe(d.deadbeat.error)
            << " */\n\n";
    }
    if (d.lqr.ok()) {
        const LqrDesign& l = *d.lqr.value;
        const auto& c = e.diagnostics.lqr;
        const auto poles = formatPolePair(l.poles, c ? c->poleAccuracy : 0.0);
        out << "/* Steady-state LQR, Q = diag(" << num(e.input.q1) << ", " << num(e.input.q2)
            << "), R = " << num(e.input.r) << "; closed-loop poles " << poles[0] << ", " << poles[1]
            << ". */\n"
            << "#define " << P << "LQR_K1 " << cNumber(l.K(0)) << " /* N m/rad */\n"
            << "#define " << P << "LQR_K2 " << cNumber(l.K(1)) << " /* N m s/rad */\n"
            << "#define " << P << "LQR_UFF " << cNumber(l.feedForward) << " /* N m */\n";
        if (e.margins.lqr) {
            marginLines(out, P + "LQR_", *e.margins.lqr);
        }
        out << '\n';
    } else {
        out << "/* Steady-state LQR: not available: " << commentSafe(d.lqr.error) << " */\n\n";
    }
    if (d.finiteLqr.ok()) {
        const FiniteHorizonLqr& f = *d.finiteLqr.value;
        std::vector<double> k1, k2;
        for (const Eigen::RowVector2d& k : f.gains) {
            k1.push_back(k(0));
            k2.push_back(k(1));
        }
        // Arrays: inline constexpr in C++17 (one copy per program, no unused warning);
        // in C, static const marked unused for GCC and Clang (-Wunused-const-variable).
        out << "/* Finite-horizon LQR: at sample k < " << P << "LQR_HORIZON,\n"
            << " *   u = " << P << "LQR_FINITE_UFF[k] - " << P << "LQR_FINITE_K1[k] * theta\n"
            << " *       - " << P << "LQR_FINITE_K2[k] * omega, and u = " << P
            << "HOLDING_TORQUE after. */\n"
            << "#define " << P << "LQR_HORIZON " << f.horizon() << "\n"
            << "#if defined(__cplusplus) && __cplusplus >= 201703L\n"
            << "#define " << P << "TABLE inline constexpr double\n"
            << "#elif defined(__GNUC__)\n"
            << "#define " << P << "TABLE static const double __attribute__((unused))\n"
            << "#else\n"
            << "#define " << P << "TABLE static const double\n"
            << "#endif\n"
            << P << "TABLE " << P << "LQR_FINITE_K1[" << f.horizon() << "] = {" << cArray(k1)
            << "};\n"
            << P << "TABLE " << P << "LQR_FINITE_K2[" << f.horizon() << "] = {" << cArray(k2)
            << "};\n"
            << P << "TABLE " << P << "LQR_FINITE_UFF[" << f.horizon() << "] = {"
            << cArray(f.feedForward) << "};\n"
            << "#undef " << P << "TABLE\n\n";
    }
    beyondPaperLines(out, P, e);
    out << "#endif /* " << P << "GAINS_H */\n";
    return out.str();
}

} // namespace armtune
