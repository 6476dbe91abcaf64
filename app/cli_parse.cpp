#include "cli_parse.h"

#include "atomic_file.h"
#include "design_file.h"
#include "min_time_study.h"
#include "number_format.h"
#include "validation.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>

namespace armtune::cli {

namespace {

/// `text` as a finite number; `orWord` names a word the flag takes instead ("same"), for the
/// message.
double parseNumber(const std::string& flag, const std::string& text, const char* orWord = "") {
    const char* begin = text.data();
    const char* end = begin + text.size();
    if (begin != end && *begin == '+' && end - begin > 1 && *(begin + 1) != '-' &&
        *(begin + 1) != '+') {
        ++begin;
    }
    double value = 0.0;
    const auto res = std::from_chars(begin, end, value, std::chars_format::general);
    if (text.empty() || res.ec == std::errc::invalid_argument || res.ptr != end) {
        throw UsageError(flag + ": '" + text + "' is not a number" +
                         (*orWord ? std::string(" (nor '") + orWord + "')" : std::string()));
    }
    if (res.ec == std::errc::result_out_of_range || !std::isfinite(value)) {
        throw UsageError(flag + ": '" + text + "' is out of the range of finite numbers");
    }
    return value;
}

int parseInteger(const std::string& flag, const std::string& text) {
    int value = 0;
    const char* begin = text.data();
    const char* end = begin + text.size();
    const auto res = std::from_chars(begin, end, value);
    if (text.empty() || res.ec == std::errc::invalid_argument || res.ptr != end) {
        throw UsageError(flag + ": '" + text + "' is not a whole number");
    }
    if (res.ec == std::errc::result_out_of_range) {
        throw UsageError(flag + ": '" + text + "' is out of range");
    }
    return value;
}

Disturbance parseDisturbance(const std::string& flag, const std::string& text) {
    const auto colon = text.find(':');
    if (colon == std::string::npos) {
        throw UsageError(flag + ": '" + text + "' must be TIME:SIZE, e.g. 2:10% or 2:0.05rad");
    }
    Disturbance d;
    d.time = parseNumber(flag + " time", text.substr(0, colon));
    std::string size = text.substr(colon + 1);
    if (size.size() > 1 && size.back() == '%') {
        d.unit = DisturbanceUnit::FractionOfSetpoint;
        d.size = parseNumber(flag + " size", size.substr(0, size.size() - 1)) / 100.0;
    } else if (size.size() > 3 && size.compare(size.size() - 3, 3, "rad") == 0) {
        d.unit = DisturbanceUnit::Radians;
        d.size = parseNumber(flag + " size", size.substr(0, size.size() - 3));
    } else if (const auto nm = size.find("Nm"); nm != std::string::npos && nm > 0) {
        // 0.05Nm: a torque step; 0.05Nm/0.3: a torque pulse of 0.3 s.
        d.unit = DisturbanceUnit::NewtonMetres;
        d.size = parseNumber(flag + " size", size.substr(0, nm));
        const std::string rest = size.substr(nm + 2);
        if (rest.empty()) {
            d.kind = DisturbanceKind::TorqueStep;
        } else if (rest[0] == '/') {
            d.kind = DisturbanceKind::TorquePulse;
            d.width = parseNumber(flag + " width", rest.substr(1));
        } else {
            throw UsageError(flag + ": '" + text + "' must be TIME:SIZENm or TIME:SIZENm/WIDTH");
        }
    } else {
        throw UsageError(flag + ": size '" + size +
                         "' needs a unit: % (of the setpoint), rad, or Nm for a torque");
    }
    return d;
}

/// The flag that sets a validated field, for messages: its own or, for a switch, the flag of
/// the field it turns on (linearization: --theta0).
std::string flagForField(const std::string& key) {
    if (const FieldSpec* f = findField(key)) {
        if (f->flag[0] != '\0') {
            return f->flag;
        }
        for (const FieldSpec& g : designFields()) {
            if (key == g.switchKey && g.flag[0] != '\0') {
                return g.flag;
            }
        }
    }
    if (key.rfind("disturbances", 0) == 0) {
        return "--disturbance (" + key + ")";
    }
    return key;
}

/// Sets a field of the table from its flag's text.
void setField(const FieldSpec& f, const std::string& flag, const std::string& value,
              DesignInput& in) {
    if (f.hasSwitch() && value == f.offWord) {
        f.setSwitch(in, false);
        return;
    }
    f.setSwitch(in, true); // first: it may copy the value of the field the switch follows
    switch (f.type) {
    case FieldType::Real:
        f.set(in, parseNumber(flag, value, f.hasSwitch() ? f.offWord : ""));
        break;
    case FieldType::Integer:
        f.set(in, parseInteger(flag, value));
        break;
    case FieldType::Boolean:
        f.set(in, 1.0); // its flag is a switch that turns it on
        break;
    case FieldType::Choice: {
        const auto it = std::find(f.optionNames.begin(), f.optionNames.end(), value);
        if (it == f.optionNames.end()) {
            std::string valid = enumList(f);
            std::replace(valid.begin(), valid.end(), '|', ',');
            throw UsageError(flag + ": unknown value '" + value + "' (valid: " + valid + ")");
        }
        f.set(in, static_cast<double>(it - f.optionNames.begin()));
        break;
    }
    }
}

using Flags = std::vector<std::pair<std::string, std::string>>;

/// A flag of a command other than the design options, and whether it takes a value.
struct CommandFlag {
    const char* name;
    bool value;
};

/// The flags `command` takes besides the design options.
const std::vector<CommandFlag>& commandFlags(const std::string& command) {
    static const std::vector<CommandFlag> design{
        {"--format", true}, {"--output", true}, {"--save", true}, {"--prefix", true}};
    static const std::vector<CommandFlag> simulate{{"--plant", true},
                                                   {"--controller", true},
                                                   {"--format", true},
                                                   {"--output", true},
                                                   {"--save", true}};
    static const std::vector<CommandFlag> margins{
        {"--format", true}, {"--output", true}, {"--save", true}};
    static const std::vector<CommandFlag> robustness{
        {"--mass-ratio", true},  {"--length-ratio", true}, {"--delay-range", true},
        {"--monte-carlo", true}, {"--spread", true},       {"--band", false},
        {"--plant", true},       {"--threads", true},      {"--format", true},
        {"--output", true},      {"--save", true}};
    static const std::vector<CommandFlag> sweep{
        {"--theta0", true},  {"--period", true}, {"--schedule", false}, {"--strict", false},
        {"--threads", true}, {"--format", true}, {"--output", true},    {"--save", true}};
    static const std::vector<CommandFlag> plot{
        {"--figure", true}, {"--plant", true},  {"--width", true}, {"--height", true},
        {"--scale", true},  {"--output", true}, {"--save", true}};
    static const std::vector<CommandFlag> mintime{
        {"--format", true}, {"--output", true}, {"--save", true}};
    static const std::vector<CommandFlag> check{{"--controller", true},
                                                {"--plant", true},
                                                {"--format", true},
                                                {"--output", true},
                                                {"--save", true}};
    static const std::vector<CommandFlag> tune{
        {"--controller", true},  {"--plant", true},  {"--vary", true},   {"--objective", true},
        {"--max-seconds", true}, {"--format", true}, {"--output", true}, {"--save", true}};
    static const std::vector<CommandFlag> explore{
        {"--controller", true}, {"--plant", true},  {"--r", true},
        {"--q1", true},         {"--period", true}, {"--threads", true},
        {"--format", true},     {"--output", true}, {"--save", true}};
    static const std::vector<CommandFlag> codegen{{"--controller", true},
                                                  {"--precision", true},
                                                  {"--format", true},
                                                  {"--output", true},
                                                  {"--save", true}};
    static const std::vector<CommandFlag> none;
    return command == "design"       ? design
           : command == "simulate"   ? simulate
           : command == "margins"    ? margins
           : command == "robustness" ? robustness
           : command == "sweep"      ? sweep
           : command == "plot"       ? plot
           : command == "mintime"    ? mintime
           : command == "check"      ? check
           : command == "tune"       ? tune
           : command == "explore"    ? explore
           : command == "codegen"    ? codegen
                                     : none;
}

/// Whether `command` takes `flag`, and if so whether with a value.
std::optional<bool> flagTakesValue(const std::string& command, const std::string& flag) {
    for (const CommandFlag& f : commandFlags(command)) {
        if (flag == f.name) {
            return f.value;
        }
    }
    if (flag == "--no-disturbances" || flag == "--no-requirements") {
        return false;
    }
    if (const FieldSpec* f = findFieldByFlag(flag)) {
        return f->type != FieldType::Boolean; // a Boolean's flag is a switch: --lqi
    }
    if (flag == "--preset" || flag == "--design" || flag == "--disturbance" ||
        flag == "--require") {
        return true;
    }
    return std::nullopt;
}

/// Splits into (flag, value) pairs; --flag=value and --flag value are both accepted, a switch
/// (--band) takes no value, and `--` ends the flags (nothing may follow it: no command takes
/// other arguments).
Flags tokenize(const std::vector<std::string>& args) {
    const std::string& command = args[0];
    const std::string seeHelp = " (see armtune-cli " + command + " --help)";
    Flags flags;
    for (std::size_t i = 1; i < args.size(); ++i) {
        std::string flag = args[i];
        if (flag == "--") {
            if (i + 1 < args.size()) {
                throw UsageError("unexpected argument '" + args[i + 1] + "' after --: " + command +
                                 " takes only flags" + seeHelp);
            }
            break;
        }
        if (flag.rfind("--", 0) != 0) {
            throw UsageError("unexpected argument '" + flag + "' (flags start with --)" + seeHelp);
        }
        std::string value;
        const auto eq = flag.find('=');
        const bool inline_ = eq != std::string::npos;
        if (inline_) {
            value = flag.substr(eq + 1);
            flag = flag.substr(0, eq);
        }
        const std::optional<bool> takesValue = flagTakesValue(command, flag);
        if (!takesValue) {
            throw UsageError("unknown flag '" + flag + "' for " + command + seeHelp);
        }
        if (!*takesValue && inline_) {
            throw UsageError(flag + " takes no value (got '" + flag + "=" + value + "')");
        }
        if (*takesValue && !inline_) {
            if (i + 1 >= args.size()) {
                throw UsageError(flag + ": missing value" + seeHelp);
            }
            value = args[++i];
        }
        flags.emplace_back(flag, value);
    }
    return flags;
}

/// The design the flags start from: --preset or --design, else the paper's example.
DesignInput startingPoint(const Flags& flags) {
    std::optional<std::string> preset, designFile;
    for (const auto& [flag, value] : flags) {
        if (flag == "--preset") {
            preset = value;
        } else if (flag == "--design") {
            designFile = value;
        }
    }
    if (preset && designFile) {
        throw UsageError("--preset and --design exclude each other");
    }
    if (preset) {
        try {
            return presetInput(parsePreset(*preset));
        } catch (const std::invalid_argument&) {
            throw UsageError("--preset: unknown preset '" + *preset +
                             "' (valid: " + enumNameList<Preset>() + ")");
        }
    }
    if (designFile && *designFile == "-") { // standard input
        try {
            return designFromJson(readFileLimited("/dev/stdin", kMaxDesignFileBytes));
        } catch (const DesignFileError& e) {
            const std::string line = e.line() > 0 ? ":" + std::to_string(e.line()) : "";
            throw UsageError("--design: standard input" + line + ": " + e.what());
        } catch (const std::runtime_error& e) {
            throw UsageError(std::string("--design: standard input: ") + e.what());
        }
    }
    if (designFile) {
        try {
            return readDesignFile(*designFile);
        } catch (const DesignFileError& e) {
            throw UsageError(std::string("--design: ") + e.what());
        }
    }
    return presetInput(Preset::Paper);
}

/// FROM:TO:COUNT of `flag`; a UsageError naming the flag when it is not one.
GridSpec gridFlag(const std::string& flag, const std::string& value) {
    try {
        return parseGrid(value);
    } catch (const std::invalid_argument& e) {
        throw UsageError(flag + ": " + e.what());
    }
}

/// A flag of sweep; false when it is not one.
bool sweepFlag(Options& o, const std::string& flag, const std::string& value) {
    if (flag == "--theta0" || flag == "--period") {
        (flag == "--theta0" ? o.theta0Grid : o.periodGrid) = gridFlag(flag, value);
        return true;
    }
    if (flag == "--schedule" || flag == "--strict") {
        (flag == "--schedule" ? o.schedule : o.strict) = true;
        return true;
    }
    if (flag == "--threads") {
        const int t = parseInteger(flag, value);
        if (t < 0 || t > 1024) {
            throw UsageError(flag + ": must be in [0, 1024] (0: all cores)");
        }
        o.threads = static_cast<unsigned>(t);
        return true;
    }
    return false;
}

bool simulateFlag(Options& o, const std::string& flag, const std::string& value);

/// A flag of robustness; false when it is not one.
bool robustnessFlag(Options& o, const std::string& flag, const std::string& value) {
    if (flag == "--mass-ratio" || flag == "--length-ratio" || flag == "--delay-range") {
        std::optional<GridSpec>& grid = flag == "--mass-ratio"     ? o.massRatio
                                        : flag == "--length-ratio" ? o.lengthRatio
                                                                   : o.delayRange;
        grid = gridFlag(flag, value);
        return true;
    }
    if (flag == "--monte-carlo") {
        const int n = parseInteger(flag, value);
        if (n < 1 || n > 1000000) {
            throw UsageError(flag + ": must be in [1, 1000000] arms");
        }
        o.monteCarlo = n;
        return true;
    }
    if (flag == "--spread") {
        o.spread = parseNumber(flag, value);
        if (!(o.spread >= 0.0 && o.spread < 1.0)) {
            throw UsageError(flag + ": must be in [0, 1) (a fraction of the model's values)");
        }
        return true;
    }
    if (flag == "--band") {
        o.band = true;
        return true;
    }
    if (flag == "--plant" && value == "both") {
        throw UsageError("--plant: robustness runs on one plant (linear or nonlinear)");
    }
    return flag == "--plant" ? simulateFlag(o, flag, value)
                             : flag == "--threads" && sweepFlag(o, flag, value);
}

/// A flag of plot; false when it is not one.
bool plotFlag(Options& o, const std::string& flag, const std::string& value) {
    if (flag == "--figure") {
        if (value != "responses" && value != "paper") {
            throw UsageError(flag + ": unknown figure '" + value + "' (valid: responses, paper)");
        }
        o.plot.paper = value == "paper";
    } else if (flag == "--plant") {
        if (value != "linear" && value != "nonlinear" && value != "both") {
            throw UsageError(flag + ": unknown plant '" + value +
                             "' (valid: linear, nonlinear, both)");
        }
        o.plot.plant = value;
    } else if (flag == "--width" || flag == "--height") {
        const int px = parseInteger(flag, value);
        if (px < 100 || px > 10000) {
            throw UsageError(flag + ": must be in [100, 10000] (pixels for PNG, points for PDF " +
                             "and SVG; got " + value + ")");
        }
        (flag == "--width" ? o.plot.width : o.plot.height) = px;
    } else if (flag == "--scale") {
        const double sc = parseNumber(flag, value);
        if (!(sc >= 0.25 && sc <= 8)) {
            throw UsageError(flag + ": must be in [0.25, 8] (got " + value + ")");
        }
        o.plot.scale = sc;
    } else {
        return false;
    }
    return true;
}

/// A flag of mintime: --umax FROM:TO:COUNT (a single --umax is the design's field); false when
/// it is not one.
bool mintimeFlag(Options& o, const std::string& flag, const std::string& value) {
    if (flag != "--umax" || value.find(':') == std::string::npos) {
        if (flag == "--umax") {
            o.umaxGrid.reset(); // the last --umax counts
        }
        return false;
    }
    o.umaxGrid = gridFlag(flag, value);
    if (!(o.umaxGrid->from > 0.0 && o.umaxGrid->to > 0.0)) {
        throw UsageError(flag + ": the limits FROM and TO must be positive N m (got " + value +
                         ")");
    }
    if (o.umaxGrid->count > kMaxMinTimeLimits) {
        throw UsageError(flag + ": COUNT must be in [1, " + std::to_string(kMaxMinTimeLimits) +
                         "] limits (got " + std::to_string(o.umaxGrid->count) + ")");
    }
    return true;
}

/// A flag of tune; false when it is not one (--controller and --plant are simulate's).
bool tuneFlag(Options& o, const std::string& flag, const std::string& value) {
    if (flag == "--vary") {
        o.vary = value;
        o.varyGiven = true;
        return true;
    }
    if (flag == "--objective") {
        if (const std::optional<TuneObjective> obj = enumFromName<TuneObjective>(value)) {
            o.objective = *obj;
            return true;
        }
        throw UsageError("--objective: unknown objective '" + value +
                         "' (valid: " + enumNameList<TuneObjective>() + ")");
    }
    if (flag == "--max-seconds") {
        const double seconds = parseNumber(flag, value);
        if (!(seconds > 0.0 && seconds <= kMaxTuneSeconds)) {
            throw UsageError(flag + ": the time budget must be in (0, " +
                             formatNumber(kMaxTuneSeconds) + "] s (got " + value + ")");
        }
        o.maxSeconds = seconds;
        return true;
    }
    return (flag == "--controller" || flag == "--plant") && simulateFlag(o, flag, value);
}

/// A flag of explore: --r, --q1 and --period with FROM:TO:COUNT are its grids (a plain
/// number sets the design's field); false when it is not one of its own.
bool exploreFlag(Options& o, const std::string& flag, const std::string& value) {
    if ((flag == "--r" || flag == "--q1" || flag == "--period") &&
        value.find(':') != std::string::npos) {
        std::optional<GridSpec>& grid = flag == "--r"    ? o.rGrid
                                        : flag == "--q1" ? o.q1Grid
                                                         : o.periodGrid;
        grid = gridFlag(flag, value);
        return true;
    }
    if (flag == "--threads") {
        return sweepFlag(o, flag, value);
    }
    return (flag == "--controller" || flag == "--plant") && simulateFlag(o, flag, value);
}

/// A flag of codegen; false when it is not one (--controller is simulate's).
bool codegenFlag(Options& o, const std::string& flag, const std::string& value) {
    if (flag == "--precision") {
        if (const std::optional<CodePrecision> p = enumFromName<CodePrecision>(value)) {
            o.precision = *p;
            return true;
        }
        throw UsageError("--precision: unknown precision '" + value +
                         "' (valid: " + enumNameList<CodePrecision>() + ")");
    }
    if (flag == "--controller") {
        o.controllerGiven = true;
        return simulateFlag(o, flag, value);
    }
    return false;
}

/// A flag of simulate; false when it is not one.
bool simulateFlag(Options& o, const std::string& flag, const std::string& value) {
    if (flag == "--plant") {
        try {
            o.plant = parsePlant(value);
            o.plantGiven = true;
        } catch (const std::invalid_argument&) {
            throw UsageError("--plant: unknown plant '" + value +
                             "' (valid: " + enumNameList<Plant>() + ")");
        }
        return true;
    }
    if (flag == "--controller") {
        try {
            o.controller = parseController(value);
        } catch (const std::invalid_argument&) {
            throw UsageError("--controller: unknown controller '" + value +
                             "' (valid: " + enumNameList<Controller>() + ")");
        }
        return true;
    }
    return false;
}

/// A flag every command takes: output and format; false when it is not one.
bool outputFlag(Options& o, const std::string& flag, const std::string& value) {
    if (flag == "--format") {
        try {
            o.format = parseReportFormat(value);
            o.formatGiven = true;
        } catch (const std::invalid_argument&) {
            throw UsageError(flag + ": unknown format '" + value +
                             "' (valid: " + enumNameList<ReportFormat>() + ")");
        }
    } else if (flag == "--output") {
        if (value.empty()) {
            throw UsageError("--output: the file name is empty (- is standard output)");
        }
        o.output = value;
    } else if (flag == "--save") {
        if (value == "-" || value.empty()) {
            throw UsageError("--save: give a file name ('" + value +
                             "' is not one: standard output carries the result)");
        }
        o.save = value;
    } else if (flag == "--prefix") {
        if (!isHeaderPrefix(value)) {
            throw UsageError("--prefix: '" + value +
                             "' must be 1 to 32 upper-case letters, digits and _, not starting "
                             "with a digit (e.g. ARM2)");
        }
        o.prefix = value;
        o.prefixGiven = true;
    } else {
        return false;
    }
    return true;
}

/// A design flag: a field of the table, the disturbance list or the requirements; false when
/// it is not one. The first --disturbance (--require) replaces the list the design had.
bool designFlag(DesignInput& in, bool& disturbancesReplaced, bool& requirementsReplaced,
                const std::string& flag, const std::string& value) {
    if (flag == "--require" || flag == "--no-requirements") {
        if (!requirementsReplaced || flag == "--no-requirements") {
            in.requirements.clear();
            requirementsReplaced = true;
        }
        if (flag == "--require") {
            try {
                in.requirements.push_back(parseRequirement(value));
            } catch (const std::invalid_argument& e) {
                throw UsageError(std::string("--require: ") + e.what());
            }
        }
        return true;
    }
    if (const FieldSpec* f = findFieldByFlag(flag)) {
        setField(*f, flag, value, in);
    } else if (flag == "--disturbance" || flag == "--no-disturbances") {
        if (!disturbancesReplaced || flag == "--no-disturbances") {
            in.disturbances.clear();
            disturbancesReplaced = true;
        }
        if (flag == "--disturbance") {
            in.disturbances.push_back(parseDisturbance(flag, value));
        }
    } else {
        return false;
    }
    return true;
}

/// The checks that span flags, after all of them are read.
/// The path made absolute and normal, symbolic links resolved where they exist.
std::filesystem::path normalPath(const std::string& p) {
    std::error_code ec;
    std::filesystem::path c = std::filesystem::weakly_canonical(p, ec);
    return ec ? std::filesystem::path(p).lexically_normal() : c;
}

/// True when a and b name the same file (existing or not).
bool sameFile(const std::string& a, const std::string& b) {
    std::error_code ec;
    return std::filesystem::equivalent(a, b, ec) || normalPath(a) == normalPath(b);
}

void checkOptions(const Options& o) {
    if (o.prefixGiven && o.format != ReportFormat::Header) {
        throw UsageError("--prefix: names the header's constants; it needs --format header");
    }
    if (o.command == "plot" && o.output && *o.output == "-") {
        throw UsageError("--output: plot writes a file named FILE.png, FILE.pdf or FILE.svg (its "
                         "extension chooses the format), not standard output");
    }
    if (o.save && o.output && *o.output != "-" && sameFile(*o.save, *o.output)) {
        throw UsageError("--save: '" + *o.save + "' is also the --output file");
    }
    if ((o.format == ReportFormat::Header || o.format == ReportFormat::Octave ||
         o.format == ReportFormat::Python) &&
        o.command != "design") {
        throw UsageError(std::string("--format: ") + enumName(o.format) +
                         " is a format of design only");
    }
    if (o.command == "sweep" && o.format != ReportFormat::Csv && o.format != ReportFormat::Json) {
        throw UsageError("--format: a sweep is written as csv or json");
    }
    if (o.command == "margins" && o.format != ReportFormat::Csv && o.format != ReportFormat::Json &&
        o.format != ReportFormat::Markdown) {
        throw UsageError("--format: margins are written as json, csv or markdown");
    }
    if (o.command == "robustness") {
        const bool map = o.massRatio && (o.lengthRatio || o.delayRange);
        if (map == o.monteCarlo.has_value() || (o.lengthRatio && o.delayRange)) {
            throw UsageError("robustness needs either --mass-ratio FROM:TO:COUNT with "
                             "--length-ratio or --delay-range, or --monte-carlo N");
        }
        if (o.format != ReportFormat::Csv && o.format != ReportFormat::Json) {
            throw UsageError("--format: robustness is written as csv or json");
        }
        if (o.band && !o.monteCarlo) {
            throw UsageError("--band: the band is that of a Monte Carlo study (--monte-carlo N)");
        }
    }
    if (o.command == "sweep" && !o.theta0Grid) {
        throw UsageError("--theta0: sweep needs --theta0 FROM:TO:COUNT");
    }
    if (o.command == "mintime") {
        if (o.format != ReportFormat::Csv && o.format != ReportFormat::Json) {
            throw UsageError("--format: mintime is written as json or csv");
        }
        if (!o.input.simulation.limitTorque && !o.umaxGrid) {
            throw UsageError("--umax: mintime needs a torque limit: --umax NM (N m, > 0) or "
                             "--umax FROM:TO:COUNT");
        }
    }
    if (o.command == "check" || o.command == "tune") {
        if (o.format != ReportFormat::Markdown && o.format != ReportFormat::Json) {
            throw UsageError("--format: " + o.command +
                             " is written as lines (the default, markdown) or json");
        }
        if (std::none_of(o.input.requirements.begin(), o.input.requirements.end(),
                         [](const Requirement& r) { return r.enabled; })) {
            throw UsageError("--require: " + o.command +
                             " needs a requirement: --require EXPR (e.g. settling<=0.8, "
                             "robust:phase-margin>=45; kinds: " +
                             enumNameList<RequirementKind>() +
                             "), or a design file with enabled ones");
        }
    }
    if (o.command == "tune") {
        if (o.controller != Controller::Lqr && o.controller != Controller::Lqi &&
            o.controller != Controller::Deadbeat) {
            throw UsageError(std::string("--controller: tune designs lqr, lqi or deadbeat (got ") +
                             toString(o.controller) + ")");
        }
        if (o.output && *o.output == "-") {
            throw UsageError("--output: tune writes the design found to a design file; the "
                             "report goes to standard output");
        }
        try {
            parseTuneVariables(o.vary, o.input, o.controller);
        } catch (const std::invalid_argument& e) {
            throw UsageError(std::string("--vary: ") + e.what());
        }
    }
    if (o.command == "explore") {
        if (!o.rGrid || !o.q1Grid) {
            throw UsageError("explore needs --r FROM:TO:COUNT and --q1 FROM:TO:COUNT (a log "
                             "grid of the weights; --period FROM:TO:COUNT is optional)");
        }
        if (o.format != ReportFormat::Csv && o.format != ReportFormat::Json) {
            throw UsageError("--format: explore is written as csv or json");
        }
    }
    if (o.command == "codegen") {
        if (!o.controllerGiven) {
            throw UsageError("--controller: codegen needs the controller to write: "
                             "--controller " +
                             controllerCodeList());
        }
        if (!hasControllerCode(o.controller)) {
            throw UsageError(std::string("--controller: ") + toString(o.controller) +
                             " has no C form; codegen writes " + controllerCodeList());
        }
        if (!o.output || *o.output == "-") {
            throw UsageError("--output: codegen needs --output DIR, the folder for "
                             "armtune_controller.h, armtune_controller.c and test_vectors.csv");
        }
        if (o.format != ReportFormat::Markdown && o.format != ReportFormat::Json) {
            throw UsageError("--format: codegen reports what it wrote as lines (the default, "
                             "markdown) or json");
        }
    }
    if (o.command == "plot" && !o.output) {
        throw UsageError("--output: plot needs --output FILE.png, FILE.pdf or FILE.svg");
    }
    const std::vector<ValidationIssue> issues = validate(o.input);
    if (!issues.empty()) {
        const ValidationIssue& first = issues.front();
        std::string msg = flagForField(first.field) + ": " + first.message;
        if (issues.size() > 1) {
            msg += " (and " + std::to_string(issues.size() - 1) + " more: ";
            for (std::size_t i = 1; i < issues.size(); ++i) {
                msg += (i > 1 ? ", " : "") + flagForField(issues[i].field);
            }
            msg += ")";
        }
        throw UsageError(msg);
    }
}

} // namespace

std::string enumList(const FieldSpec& f) {
    std::string text;
    for (const char* n : f.optionNames) {
        text += (text.empty() ? "" : "|") + std::string(n);
    }
    return text;
}

/// The help: the usage, one line per field of the table, then the rest.

const std::vector<std::string>& commands() {
    static const std::vector<std::string> names{"design",  "simulate", "margins", "robustness",
                                                "sweep",   "mintime",  "check",   "tune",
                                                "explore", "codegen",  "plot"};
    return names;
}

std::string commandList() {
    std::string text;
    const std::vector<std::string>& c = commands();
    for (std::size_t i = 0; i < c.size(); ++i) {
        text += (i == 0 ? "" : i + 1 == c.size() ? " or " : ", ") + c[i];
    }
    return text;
}

Options parse(const std::vector<std::string>& args) {
    Options o;
    if (args.empty()) {
        throw UsageError("missing command: " + commandList() + " (see armtune-cli --help)");
    }
    o.command = args[0];
    if (std::find(commands().begin(), commands().end(), o.command) == commands().end()) {
        throw UsageError("unknown command '" + o.command + "' (valid: " + commandList() +
                         "; see armtune-cli --help)");
    }
    const Flags flags = tokenize(args);
    o.input = startingPoint(flags);
    bool disturbancesReplaced = false, requirementsReplaced = false;
    for (const auto& [flag, value] : flags) {
        const bool known =
            flag == "--preset" || flag == "--design" ||
            (o.command == "sweep" && sweepFlag(o, flag, value)) ||
            (o.command == "plot" && plotFlag(o, flag, value)) ||
            (o.command == "simulate" && simulateFlag(o, flag, value)) ||
            (o.command == "robustness" && robustnessFlag(o, flag, value)) ||
            (o.command == "mintime" && mintimeFlag(o, flag, value)) ||
            (o.command == "check" && (flag == "--controller" || flag == "--plant") &&
             simulateFlag(o, flag, value)) ||
            (o.command == "tune" && tuneFlag(o, flag, value)) ||
            (o.command == "explore" && exploreFlag(o, flag, value)) ||
            (o.command == "codegen" && codegenFlag(o, flag, value)) || outputFlag(o, flag, value) ||
            designFlag(o.input, disturbancesReplaced, requirementsReplaced, flag, value);
        if (!known) {
            throw UsageError("unknown flag '" + flag + "' for " + o.command + " (see --help)");
        }
    }
    if ((o.command == "simulate" || o.command == "sweep" || o.command == "robustness") &&
        !o.formatGiven) {
        o.format = ReportFormat::Csv;
    }
    if (o.command == "mintime" && !o.formatGiven) {
        o.format = ReportFormat::Json;
    }
    if ((o.command == "robustness" || o.command == "check" || o.command == "tune" ||
         o.command == "explore") &&
        !o.plantGiven) {
        o.plant = Plant::Nonlinear; // the real arm
    }
    if (o.command == "tune" && o.controller == Controller::Deadbeat && !o.varyGiven) {
        o.vary = "period"; // the deadbeat has no weights
    }
    if (o.command == "explore" && !o.formatGiven) {
        o.format = ReportFormat::Csv;
    }
    // simulate (check, tune, explore) --controller lqi: the controller chosen is designed, its
    // switch need not be given as well (--lqi).
    if (const FieldSpec* sw = findFieldByFlag(controllerSwitchFlag(o.controller));
        sw && (o.command == "simulate" || o.command == "check" || o.command == "tune" ||
               o.command == "explore" || o.command == "codegen")) {
        sw->set(o.input, 1.0);
    }
    checkOptions(o);
    return o;
}

} // namespace armtune::cli
