// libFuzzer target: the command line of every armtune-cli command (design, simulate, margins,
// robustness, sweep, mintime, check, tune, explore, codegen, plot, and help / --version). The
// input is split at newlines into arguments (one final newline ends the last argument, as in
// the seeds of tests/fuzz/corpus/cli/).
//
// Exercised, on every input:
// * cli::parse(): the tokenizer, the starting design (--preset), every command's own flags
//   and the design flags (the field table, --disturbance, --require), then the checks that
//   span flags and validate(). It returns or throws UsageError / std::invalid_argument with a
//   message, which checkArguments() must return as well; any other exception escapes and
//   libFuzzer reports it.
// * On accepted options: the design passes validate(); it round-trips through the design file
//   (what --save writes, --design reads back); each requirement's text form parses back to it;
//   and the command line designCommandLine() writes ("armtune-cli design" plus those flags,
//   as the reports print it) parses to the same design, the disabled requirements left out
//   (and the values kept behind an off switch, --theta0 1 then --theta0 setpoint, which the
//   line does not carry and nothing uses).
// * The validation that the commands do before they compute: checkSweep() for sweep,
//   checkExplore() for explore (tune's --vary is parsed in parse() itself).
// * Running: run() into string streams for margins and simulate when the design is small (at
//   most kMaxRunSamples samples and kMaxRunSteps integration steps, no minimum-time law, at
//   most 4 schedule points), and for design when it has also half the samples and only the
//   paper's controllers, so that one execution stays under about 7 ms of CPU with the
//   sanitizers (parsing alone takes 1 to 2 ms); the exit status must be 0 or 3 and nothing
//   may be an internal error. help, --help and --version run too and must print something
//   with status 0.
//
// Not exercised: --design and --save (they read and write files: such inputs are skipped),
// --output (parsed and checked, but a command with it is not run), and running robustness,
// sweep, mintime, check, tune, explore, codegen and plot (each takes from milliseconds to
// minutes); their grids are only checked by parse() and the checks above, not by the
// checks inside mismatchMap() and monteCarlo().

#include "cli.h"
#include "cli_parse.h"
#include "design_file.h"
#include "explorer.h"
#include "fields.h"
#include "fuzz_check.h"
#include "report.h"
#include "requirement.h"
#include "sweep.h"
#include "validation.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

using armtune::fuzz::check;

namespace {

/// The largest design run() is called on: samples (duration / period) and RK4 steps.
constexpr double kMaxRunSamples = 200;
constexpr double kMaxRunSteps = 2000;

/// The arguments of "armtune-cli design" + designCommandLine(): split at spaces (no flag or
/// value the line writes has one).
std::vector<std::string> commandLineArgs(const std::string& line) {
    std::vector<std::string> args{"design"};
    std::istringstream words(line);
    for (std::string w; words >> w;) {
        args.push_back(w);
    }
    return args;
}

/// Whether run() on `o` takes well under 10 ms (with the sanitizers).
bool cheapToRun(const armtune::cli::Options& o) {
    const armtune::DesignInput& in = o.input;
    const double samples = std::round(in.simulation.duration / in.period);
    const bool small = !o.output && samples <= kMaxRunSamples &&
                       samples * in.simulation.substeps <= kMaxRunSteps &&
                       !in.controllers.minTime &&
                       (!in.controllers.scheduled || in.controllers.schedulePoints <= 4);
    // design evaluates every controller on both plants, with their margins: the paper's three
    // only, and half the samples.
    const bool paperOnly =
        !in.controllers.lqi && !in.controllers.compensateDelay && !in.controllers.scheduled;
    return small && (o.command == "margins" || o.command == "simulate" ||
                     (o.command == "design" && paperOnly && 2 * samples <= kMaxRunSamples));
}

/// The checks a command makes before it computes, outside parse(); they throw
/// std::invalid_argument with a message.
void commandChecks(const armtune::cli::Options& o) {
    try {
        if (o.command == "sweep") {
            armtune::SweepSpec spec;
            spec.theta0 = *o.theta0Grid;
            spec.period =
                o.periodGrid.value_or(armtune::GridSpec{o.input.period, o.input.period, 1});
            spec.setpointFollows = o.schedule;
            armtune::checkSweep(o.input, spec);
        } else if (o.command == "explore") {
            armtune::ExploreSpec spec;
            spec.r = *o.rGrid;
            spec.q1 = *o.q1Grid;
            spec.period =
                o.periodGrid.value_or(armtune::GridSpec{o.input.period, o.input.period, 1});
            spec.controller = o.controller;
            spec.plant = o.plant;
            armtune::checkExplore(o.input, spec);
        }
    } catch (const std::invalid_argument& e) {
        check(e.what()[0] != '\0');
    }
}

/// The properties of accepted options.
void checkAccepted(const armtune::cli::Options& o) {
    check(std::find(armtune::cli::commands().begin(), armtune::cli::commands().end(), o.command) !=
          armtune::cli::commands().end());
    check(armtune::validate(o.input).empty());
    try {
        check(armtune::designFromJson(armtune::designToJson(o.input)) == o.input);
    } catch (const armtune::DesignFileError&) {
        __builtin_trap(); // --save would write a design that --design refuses
    }
    for (const armtune::Requirement& r : o.input.requirements) {
        check(armtune::parseRequirement(armtune::requirementExpression(r)) == r);
    }
    armtune::DesignInput expected = o.input;
    expected.requirements.erase(std::remove_if(expected.requirements.begin(),
                                               expected.requirements.end(),
                                               [](const auto& r) { return !r.enabled; }),
                                expected.requirements.end());
    armtune::DesignInput again;
    try {
        again = armtune::cli::parse(commandLineArgs(armtune::designCommandLine(o.input))).input;
    } catch (const std::exception&) {
        __builtin_trap(); // the command line the reports print is refused
    }
    for (const armtune::FieldSpec& f : armtune::designFields()) {
        if (f.hasSwitch() && !f.appliesTo(expected)) {
            f.set(again, f.get(expected)); // the value behind an off switch is not on the line
        }
    }
    check(again == expected);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::vector<std::string> args(1);
    for (std::size_t i = 0; i < size; ++i) {
        if (data[i] == '\n') {
            args.emplace_back();
        } else {
            args.back() += static_cast<char>(data[i]);
        }
    }
    if (size > 0 && data[size - 1] == '\n') {
        args.pop_back(); // the newline ends the last argument
    }
    // No files from the fuzzer: --design and --save would touch the disk.
    for (const std::string& a : args) {
        if (a.rfind("--design", 0) == 0 || a.rfind("--save", 0) == 0) {
            return 0;
        }
    }
    const bool help =
        !args.empty() && (args[0] == "help" || args[0] == "--version" ||
                          std::find(args.begin(), args.end(), "--help") != args.end() ||
                          std::find(args.begin(), args.end(), "-h") != args.end());
    if (help) {
        if (std::find(args.begin(), args.end(), "--") == args.end()) {
            std::ostringstream out, err;
            check(armtune::cli::run(args, out, err) == armtune::cli::kExitOk && !out.str().empty());
        }
        return 0;
    }

    armtune::cli::Options o;
    try {
        o = armtune::cli::parse(args);
    } catch (const armtune::cli::UsageError& e) {
        check(e.what()[0] != '\0' && armtune::cli::checkArguments(args) == e.what());
        return 0;
    } catch (const std::invalid_argument& e) {
        check(e.what()[0] != '\0' && armtune::cli::checkArguments(args) == e.what());
        return 0;
    }
    check(armtune::cli::checkArguments(args).empty());
    checkAccepted(o);
    commandChecks(o);
    if (cheapToRun(o)) {
        std::ostringstream out, err;
        const int status = armtune::cli::run(args, out, err);
        check(status == armtune::cli::kExitOk || status == armtune::cli::kExitDesignFailed);
        check(err.str().find("internal error") == std::string::npos && !out.str().empty());
    }
    return 0;
}
