#include "cli.h"

#include "atomic_file.h"
#include "cli_parse.h"
#include "design.h"
#include "design_file.h"
#include "evaluation.h"
#include "fields.h"
#include "number_format.h"
#include "report.h"
#include "simulation.h"

#include "sweep.h"
#include "version.h"
#include <sstream>

#include <algorithm>
#include <ostream>
#include <stdexcept>

namespace armtune::cli {

namespace {

constexpr const char* kUsage = R"(armtune-cli - optimal position control of a one-link robot arm

Usage:
  armtune-cli design   [design options] [--format markdown|json|csv|latex|header]
                       [--output FILE] [--save DESIGN.json]
  armtune-cli simulate [design options] [--plant linear|nonlinear]
                       [--controller none|deadbeat|lqr|lqr-finite]
                       [--format csv|json|markdown|latex] [--output FILE] [--save DESIGN.json]
  armtune-cli margins  [design options] [--format markdown|json|csv] [--output FILE]
  armtune-cli robustness [design options] --mass-ratio FROM:TO:COUNT
                       (--length-ratio FROM:TO:COUNT | --delay-range FROM:TO:COUNT)
                       [--plant nonlinear|linear] [--threads N] [--format csv|json]
  armtune-cli robustness [design options] --monte-carlo N [--spread 0.2] [--seed S] [--band]
                       ...
  armtune-cli sweep    [design options] --theta0 FROM:TO:COUNT [--period FROM:TO:COUNT]
                       [--threads N] [--format csv|json] [--output FILE]
  armtune-cli plot     [design options] --output FILE.png|FILE.pdf|FILE.svg
                       [--figure responses|paper] [--plant linear|nonlinear|both]
                       [--width PX|PT] [--height PX|PT] [--scale S]
  armtune-cli --help | --version

design prints the linear and sampled models, the deadbeat and LQR designs with their
diagnostics, the metrics of every response and, for the paper's example, the printed numbers
beside the computed ones (--format header: a C/C++ header with the gains as constants).
simulate prints the time series t, theta, omega, u at the samples. margins prints the
deadbeat's and the LQR's gain, phase and delay margins and peak sensitivity (with --delay).
robustness runs both controllers, designed on the model, on real arms: a grid of mass and
length ratios (or delays), or N arms drawn within +-spread (--seed also seeds the draws);
with --band, the envelope of theta over those arms at each sample (t, then per controller
theta_min and theta_max).
sweep prints both
controllers' gains over a grid of operating points (and periods), on all cores. plot draws
the responses, or the paper's Fig. 3/4 layout, headless (no display needed); --width and
--height are pixels for PNG (default 1200 x 900) and points for PDF and SVG (default 504 x 378,
7 x 5.25 in: text prints at its size, 8 pt and up).

Design options (applied in this order: preset or file, then each flag; SI units, angles in rad):
  --preset paper|paper-theta0-zero   start from a preset (default: paper)
  --design FILE                      start from a design file (JSON, see README)
)";

constexpr const char* kHelpTail =
    R"(  --disturbance TIME:SIZE            add an event; SIZE as 10% (of the setpoint) or 0.05rad for
                                     an output jump, 0.05Nm for a torque step, 0.05Nm/0.3 for
                                     a 0.3 s torque pulse; repeatable; the first one replaces
                                     the defaults
  --no-disturbances                  remove all disturbances

Output options:
  --output FILE                      write the result to FILE (atomically) instead of stdout
  --save FILE                        also write the effective design as a design file

Exit status: 0 success, 2 bad input (the message names the flag), 1 internal failure.
)";

/// "a|b|c": the names of a choice field.

std::string helpText() {
    std::string text = kUsage;
    for (const FieldSpec& f : designFields()) {
        if (f.flag[0] == '\0') {
            continue;
        }
        std::string left = std::string("  ") + f.flag + " " +
                           (f.type == FieldType::Choice ? enumList(f) : std::string(f.metavar));
        left.resize(std::max<std::size_t>(left.size() + 1, 37), ' ');
        std::string right = f.textLabel();
        if (f.isNumeric()) {
            right += ", " + std::string(f.type == FieldType::Integer ? "whole, " : "") + "in [" +
                     formatNumber(f.range.min) + ", " + formatNumber(f.range.max) + "]" +
                     (f.range.unit[0] ? std::string(" ") + f.range.unit : "");
        }
        if (f.offWord[0] != '\0') {
            right += std::string(", or ") + f.offWord;
        }
        right +=
            " (default " +
            (!f.appliesTo(DesignInput{}) ? std::string(f.offWord) : fieldText(f, DesignInput{})) +
            ")";
        text += left + right + "\n";
    }
    return text + kHelpTail;
}

/// Parses a finite double; rejects empty strings, trailing characters, hex, nan, inf, overflow.

void emit(const Options& o, const std::string& text, std::ostream& out) {
    if (o.output) {
        try {
            writeFileAtomically(*o.output, text);
        } catch (const std::runtime_error& e) {
            throw UsageError(std::string("--output: ") + e.what());
        }
    } else {
        out << text;
        out.flush();
        if (!out) {
            throw UsageError("cannot write to standard output");
        }
    }
}

void saveDesign(const Options& o) {
    if (o.save) {
        try {
            writeDesignFile(*o.save, o.input);
        } catch (const std::runtime_error& e) {
            throw UsageError(std::string("--save: ") + e.what());
        }
    }
}

int runDesign(const Options& o, std::ostream& out, std::ostream& err) {
    const Evaluation e = evaluate(o.input);
    emit(o, designReport(e, o.format), out);
    for (const std::string& w : e.warnings()) {
        err << "armtune-cli: warning: " << w << "\n";
    }
    return kExitOk;
}

int runSweep(const Options& o, std::ostream& out) {
    const GridSpec period = o.periodGrid.value_or(GridSpec{o.input.period, o.input.period, 1});
    std::vector<GainRow> rows;
    try {
        rows = sweepGains(o.input, *o.theta0Grid, period, o.threads);
    } catch (const std::invalid_argument& e) {
        throw UsageError(std::string("sweep: ") + e.what());
    }
    emit(o, sweepReport(rows, o.format), out);
    return kExitOk;
}

int runMargins(const Options& o, const Design& design, std::ostream& out) {
    emit(o, marginsReport(controllerMargins(o.input, design), o.format), out);
    return kExitOk;
}

int runRobustness(const Options& o, std::ostream& out, std::ostream& err) {
    try {
        if (o.monteCarlo && o.band) {
            emit(o,
                 bandReport(monteCarloBand(o.input, *o.monteCarlo, o.spread,
                                           static_cast<std::uint64_t>(o.input.sensor.seed), o.plant,
                                           o.threads),
                            o.format),
                 out);
            return kExitOk;
        }
        if (o.monteCarlo) {
            const MonteCarloResult r =
                monteCarlo(o.input, *o.monteCarlo, o.spread,
                           static_cast<std::uint64_t>(o.input.sensor.seed), o.plant, o.threads);
            emit(o, robustnessReport(r.rows, &r, o.format), out);
            std::istringstream lines(monteCarloSummaryText(r));
            for (std::string line; std::getline(lines, line);) {
                err << "armtune-cli: " << line << "\n";
            }
            return kExitOk;
        }
        const bool delay = o.delayRange.has_value();
        const std::vector<RobustnessRow> rows =
            mismatchMap(o.input, *o.massRatio, delay ? *o.delayRange : *o.lengthRatio,
                        delay ? SecondAxis::Delay : SecondAxis::LengthRatio, o.plant, o.threads);
        emit(o, robustnessReport(rows, nullptr, o.format), out);
    } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
    }
    return kExitOk;
}

int runPlot(const Options& o, std::ostream& out, FigureRenderer renderer) {
    std::string bytes;
    try {
        if (!renderer) {
            throw std::runtime_error("plot: this build has no figure renderer");
        }
        bytes = renderer(o.input, o.plot, *o.output);
    } catch (const std::invalid_argument& e) {
        throw UsageError(std::string("--output: ") + e.what());
    }
    emit(o, bytes, out);
    return kExitOk;
}

int runSimulate(const Options& o, const Design& design, std::ostream& out, std::ostream& err) {
    SimulationResult result;
    try {
        result = simulate(o.input, design, o.plant, o.controller);
    } catch (const std::invalid_argument& e) {
        throw UsageError(std::string("--controller: ") + e.what());
    }
    emit(o, simulationReport(result, o.format), out);
    if (result.status != SimulationStatus::Completed) {
        err << "armtune-cli: " << result.message << "\n";
    }
    return kExitOk;
}

/// --help or --version anywhere (help) or first (version): what to print, or nothing.
std::optional<std::string> informational(const std::vector<std::string>& args) {
    if (!args.empty() && (args[0] == "help" || args[0] == "--version")) {
        return args[0] == "help" ? helpText() : "armtune-cli " ARMTUNE_VERSION "\n";
    }
    for (const std::string& a : args) {
        if (a == "--help" || a == "-h") {
            return helpText();
        }
    }
    return std::nullopt;
}

} // namespace

std::string checkArguments(const std::vector<std::string>& args) {
    try {
        parse(args);
        return {};
    } catch (const UsageError& e) {
        return e.what();
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
}

int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err,
        FigureRenderer renderer) {
    try {
        if (const std::optional<std::string> text = informational(args)) {
            out << *text;
            return kExitOk;
        }
        const Options o = parse(args);
        const Design design = computeDesign(o.input); // a failing model fails before --save
        saveDesign(o);
        if (o.command == "design") {
            return runDesign(o, out, err);
        }
        if (o.command == "sweep") {
            return runSweep(o, out);
        }
        if (o.command == "margins") {
            return runMargins(o, design, out);
        }
        if (o.command == "robustness") {
            return runRobustness(o, out, err);
        }
        if (o.command == "plot") {
            return runPlot(o, out, renderer);
        }
        return runSimulate(o, design, out, err);
    } catch (const UsageError& e) {
        err << "armtune-cli: " << e.what() << "\n";
        return kExitBadInput;
    } catch (const std::invalid_argument& e) {
        err << "armtune-cli: " << e.what() << "\n";
        return kExitBadInput;
    } catch (const std::exception& e) {
        err << "armtune-cli: internal error: " << e.what() << "\n";
        return kExitFailure;
    }
}

} // namespace armtune::cli
