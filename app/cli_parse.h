#pragma once

#include "cli.h"
#include "codegen.h"
#include "fields.h"
#include "report.h"
#include "simulation.h"
#include "sweep.h"
#include "tuner.h"

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

/// @file
/// The command line's parser (internal to armtune_cli): the arguments as (flag, value)
/// pairs, the design they start from, then each command's flags; the design fields' flags
/// come from core's field table.

namespace armtune::cli {

/// Bad command-line input: the message is printed as one line, exit 2.
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Everything one invocation asks for.
struct Options {
    std::string command;
    DesignInput input;
    // sweep
    std::optional<GridSpec> theta0Grid, periodGrid;
    bool schedule = false; ///< --schedule: theta_r = theta_0 at every grid point
    bool strict = false;   ///< --strict: a grid point without a controller fails the sweep
    unsigned threads = 0;
    // robustness
    std::optional<GridSpec> massRatio, lengthRatio, delayRange;
    std::optional<int> monteCarlo;
    double spread = 0.2;
    bool band = false; ///< --band: the Monte Carlo envelope of theta instead of the rows
    // mintime
    std::optional<GridSpec> umaxGrid; ///< --umax FROM:TO:COUNT: one row per torque limit
    // tune, explore
    std::string vary = "q1,q2,r"; ///< --vary: the fields the tuner varies (deadbeat: period)
    bool varyGiven = false;
    TuneObjective objective = TuneObjective::Cost;
    double maxSeconds = TuneSpec{}.maxSeconds; ///< --max-seconds: the tuner's time budget, s
    std::optional<GridSpec> rGrid, q1Grid;     ///< explore --r, --q1 FROM:TO:COUNT
    // codegen
    CodePrecision precision = CodePrecision::Double; ///< --precision
    bool controllerGiven = false;                    ///< --controller (codegen needs it)
    // plot
    PlotOptions plot;
    ReportFormat format = ReportFormat::Markdown;
    bool formatGiven = false;
    Plant plant = Plant::Linear;
    bool plantGiven = false;
    Controller controller = Controller::Lqr;
    std::optional<std::string> output;
    std::optional<std::string> save; ///< write the effective design input here
    std::string prefix = "ARMTUNE";  ///< --prefix: the header's names
    bool prefixGiven = false;
};

/// The commands, in the order of the help.
const std::vector<std::string>& commands();

/// The commands as "design, simulate, margins, robustness, sweep or plot".
std::string commandList();

/// Parses `args` (without the program name); throws UsageError naming the flag, or
/// std::invalid_argument.
Options parse(const std::vector<std::string>& args);

/// "a|b|c": the option names of a choice field.
std::string enumList(const FieldSpec& field);

} // namespace armtune::cli
