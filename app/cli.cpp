#include "cli.h"

#include "atomic_file.h"
#include "cli_parse.h"
#include "codegen.h"
#include "design.h"
#include "design_file.h"
#include "evaluation.h"
#include "fields.h"
#include "min_time_study.h"
#include "number_format.h"
#include "report.h"
#include "report_min_time.h"
#include "report_requirements.h"
#include "requirements_check.h"
#include "simulation.h"

#include "sweep.h"
#include "version.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <ostream>
#include <sstream>
#include <stdexcept>

namespace armtune::cli {

namespace {

constexpr const char* kUsage = R"(armtune-cli - optimal position control of a one-link robot arm

Usage:
  armtune-cli design     [design options]
                         [--format markdown|json|csv|latex|header|octave|python]
                         [--prefix NAME] [--output FILE] [--save DESIGN.json]
  armtune-cli simulate   [design options] [--plant linear|nonlinear]
                         [--controller none|deadbeat|lqr|lqr-finite|deadbeat-delay|
                                       lqr-delay|lqi|min-time|scheduled]
                         [--format csv|json|markdown|latex] [--output FILE] [--save DESIGN.json]
  armtune-cli margins    [design options] [--format markdown|json|csv] [--output FILE]
  armtune-cli robustness [design options] --mass-ratio FROM:TO:COUNT
                         (--length-ratio FROM:TO:COUNT | --delay-range FROM:TO:COUNT) ...
  armtune-cli robustness [design options] --monte-carlo N [--spread F] [--band] ...
  armtune-cli sweep      [design options] --theta0 FROM:TO:COUNT [--period FROM:TO:COUNT]
                         [--schedule] [--strict] [--threads N] [--format csv|json]
  armtune-cli mintime    [design options] --umax NM|FROM:TO:COUNT [--format json|csv]
                         [--output FILE]
  armtune-cli check      [design options] [--controller C] [--plant P] --require EXPR ...
                         [--format markdown|json] [--output FILE]
  armtune-cli tune       [design options] [--controller lqr|lqi|deadbeat] --require EXPR ...
                         [--vary q1,q2,r,period] [--objective cost|settling|peak-torque]
                         [--format markdown|json] [--output DESIGN.json]
  armtune-cli explore    [design options] --r FROM:TO:COUNT --q1 FROM:TO:COUNT
                         [--period FROM:TO:COUNT] [--controller lqr|lqi] [--format csv|json]
  armtune-cli codegen    [design options] --controller deadbeat|lqr|lqr-finite|lqi|
                                       deadbeat-delay|lqr-delay
                         [--precision float|double] [--format markdown|json] --output DIR
  armtune-cli plot       [design options] --output FILE.png|FILE.pdf|FILE.svg
                         [--figure responses|paper] [--plant linear|nonlinear|both]
                         [--width PX|PT] [--height PX|PT] [--scale S]
  armtune-cli COMMAND --help       that command's flags, with defaults, units and ranges
  armtune-cli --help | --version

Commands:
  design      the linear and sampled models, the deadbeat and LQR designs with their
              diagnostics, the metrics of every response, and for the paper's example the
              printed numbers beside the computed ones; --format header: a C/C++ header;
              --format octave|python: a script that checks the numbers in Octave/MATLAB/Python
  simulate    one response's time series t, theta, omega, u at the samples
  margins     both controllers' gain, phase and delay margins and peak sensitivity
  robustness  both controllers, designed on the model, run on other arms: a grid of mass and
              length ratios (or delays), or N random arms (Monte Carlo)
  sweep       both controllers' gains over a grid of operating points (and periods), streamed
  mintime     the least number of samples to the setpoint at rest under the torque limit and
              its torque sequence, on the linear model and refined on the nonlinear arm; or
              the move time against a range of limits
  check       requirements (settling<=0.8, phase-margin>=45, robust:...) on one controller:
              a PASS/FAIL line each; exit 0 when all hold, 1 when one fails
  tune        searches the LQR weights (and the period) for a design that meets the
              requirements at the least cost (NLopt); exit 0 when found, 1 when not
  explore     the LQR over a grid of R, q1 (and T): settling time, peak torque, delay
              margin, the requirements and the Pareto front
  codegen     one controller's law as portable C99 for the controller board
              (armtune_controller.h, .c) with test vectors from a closed-loop simulation
  plot        the responses, or the paper's Fig. 3/4 layout, drawn headless
)";

/// The requirement expressions, for the help of check and tune.
constexpr const char* kRequirementHelp =
    R"(  --require EXPR                    a requirement, repeatable (the first replaces the
                                    design file's); EXPR is KIND<=BOUND for settling (s),
                                    rise (s), overshoot (%), steady-error (rad), peak-torque
                                    (N m), recovery (s, after every disturbance),
                                    sensitivity-peak, and KIND>=BOUND for gain-margin (a
                                    factor), phase-margin (deg), delay-margin (s, or samples
                                    as 0.5T); robust: before it checks it on every arm of the
                                    box set by --mass-spread, --length-spread, --payload-max
                                    and --delay-max (3 values of each: 3^d arms), the worst
                                    counts
  --no-requirements                 drop the design file's requirements
)";

/// The flags of one command, before the design options.
struct CommandHelp {
    const char* command;
    const char* usage;
    const char* flags;
};

const CommandHelp kCommandHelp[] = {
    {"design", "[design options] [--format F] [--prefix NAME] [--output FILE] [--save FILE]",
     R"(The linear and sampled models, the deadbeat and LQR designs with their diagnostics
(conditioning, warnings), the margins, the metrics of every response and, for the paper's
example, the printed numbers beside the computed ones.

  --format markdown|json|csv|latex|header|octave|python
                         the report's format (default markdown); header: a C/C++ header
                         with the gains, margins and finite-horizon tables as constants;
                         octave: a GNU Octave / MATLAB script, python: a Python script
                         (numpy, scipy) that rebuilds A, B, G, H, the deadbeat, the LQR and
                         the finite horizon's K(0) from the model's parameters, prints them
                         beside ArmTune's and fails (error / exit 1) where one differs by
                         more than 1e-9 relative. Run: octave-cli --no-gui check.m,
                         python3 check.py (Debian: octave octave-control, python3-scipy)
  --prefix NAME          header only: the constants' prefix and include guard NAME_GAINS_H
                         (default ARMTUNE); 1-32 of A-Z, 0-9, _, e.g. --prefix ARM2, so that
                         two designs go into one program
)"},
    {"simulate",
     "[design options] [--plant P] [--controller C] [--format F] [--output FILE] [--save FILE]",
     R"(One response at the samples: columns t (s), theta (rad), omega (rad/s), u (N m), and
measured_theta (rad) with a sensor model.

  --plant linear|nonlinear          the plant (default linear): the sampled model, or the
                                    nonlinear arm integrated by RK4 (--substeps per sample)
  --controller none|deadbeat|lqr|lqr-finite|deadbeat-delay|lqr-delay|lqi|min-time|scheduled
                                    the controller (default lqr); none: the uncontrolled arm;
                                    the last five are beyond the paper (README, "Controllers
                                    beyond the paper") and are turned on by choosing them
                                    (min-time needs --umax)
  --format csv|json|markdown|latex  default csv
)"},
    {"margins", "[design options] [--format F] [--output FILE] [--save FILE]",
     R"(The deadbeat's and the LQR's gain margins (factor, upper and lower), phase margin
(deg), delay margin (s) and peak sensitivity, the loop broken at the torque input, with the
computation delay --delay.

  --format markdown|json|csv        default markdown
)"},
    {"robustness", "[design options] (a map | --monte-carlo N) [--plant P] [--threads N] ...",
     R"(Both controllers, designed on the model, run on real arms that differ from it.

  --mass-ratio FROM:TO:COUNT        a map over real mass / model mass (a factor, > 0)
  --length-ratio FROM:TO:COUNT      ... against real length / model length (a factor), or
  --delay-range FROM:TO:COUNT       ... against the computation delay (s, 0 to 3 T)
  --monte-carlo N                   N arms (1 to 1000000) with mass, length, damping and
                                    payload drawn uniformly within +-spread of the model
  --spread F                        the Monte Carlo spread, a fraction in [0, 1) (default 0.2)
  --band                            with --monte-carlo: the envelope of theta over the arms at
                                    each sample instead of one row per arm
  --plant nonlinear|linear          default nonlinear (the real arm)
  --threads N                       worker threads, 0 to 1024 (default 0: all cores)
  --format csv|json                 default csv
The noise seed --seed also seeds the Monte Carlo draws.
)"},
    {"sweep", "[design options] --theta0 FROM:TO:COUNT [--period FROM:TO:COUNT] ...",
     R"(Both controllers' steady-state gains at every point of a grid, each designed as
`design` would (linearized at the point's theta0), written as they are computed: rows stream
in grid order (theta0 fastest) with bounded memory, whatever the grid's size.

  --theta0 FROM:TO:COUNT            operating points, rad (required); COUNT points from FROM
                                    to TO inclusive, the last exactly TO; COUNT 1 needs
                                    FROM = TO; at most 10000000 points in all
  --period FROM:TO:COUNT            sampling periods, s (default: the design's period)
  --schedule                        a gain schedule: each point's setpoint theta_r is its
                                    theta0 (default: theta_r stays --setpoint)
  --strict                          exit 3 when a controller could not be designed at some
                                    grid point (by default its cells are empty and stderr says
                                    how many points failed)
  --threads N                       worker threads, 0 to 1024 (default 0: all cores)
  --format csv|json                 default csv; json is one array, an object per line
Columns: theta0, setpoint (rad), period (s), C1 (1/s^2), steadyStateTorque (N m), deadbeatK1
(N m/rad), deadbeatK2 (N m s/rad), deadbeatFeedForward (N m), deadbeatConditionHGHScaled (cond [H GH],
scaled), lqrK1, lqrK2, lqrFeedForward, lqrResidual, lqrStabilityMargin (1 - |z|max),
warningCount, warnings, deadbeatError, lqrError.
)"},
    {"mintime", "[design options] --umax NM|FROM:TO:COUNT [--format F] [--output FILE] ...",
     R"(The minimum-time move (docs/method.md section 10): from the design's initial state
(--initial-angle, --initial-velocity) to the setpoint at rest, the least number of samples N
with |u| <= u_max on the sampled linear model (one LP per N, COIN-OR Clp; bisection on N up
to 1000 samples), the torques of least sum |u - u_ss| among those of that N, and that
sequence refined on the nonlinear arm (eq. 1, RK4 with --substeps) until it ends within
1e-6 rad and 1e-5 rad/s of the setpoint (N grows when it must).

  --umax NM                         the torque limit, N m (> 0): one move, JSON {"linear":
                                    {samples, time, torque, final}, "nonlinear": {samples,
                                    time, torque, finalError, iterations, converged, message}}
                                    or CSV (the torques by sample after "# " summary lines)
  --umax FROM:TO:COUNT              COUNT limits (1 to 10000) from FROM to TO N m: one row
                                    per limit (umax, reachable, samples, time,
                                    nonlinear_samples, nonlinear_time, nonlinear_converged,
                                    message), the move time against the motor's limit
  --format json|csv                 default json
An unreachable setpoint (the limit below the holding torque, or no N up to 1000 samples)
exits 3 with the reason for one limit, and is a row with reachable false in a sweep. A
refinement that does not converge keeps the linear torques, says so, and exits 0.
)"},
    {"check", "[design options] [--controller C] [--plant P] --require EXPR ... [--format F]",
     R"(Checks the requirements on one controller's response (on the plant: the nonlinear arm,
i.e. the real arm, by default) and on its loop (the margins, with the model as the margins
command has them): one line each, PASS or FAIL, the measured value and the bound; a robust one
also says where in the box its worst value is. Exit 0 when all hold, 1 when any fails, 2 for
bad input (an unknown requirement names the valid ones), 3 when the controller cannot be
designed. Usable in a firmware team's CI to guard a gain change.

  --controller NAME                 default lqr; any of simulate's (a switch is turned on)
  --plant nonlinear|linear          default nonlinear
  --format markdown|json            default: the lines
)"},
    {"tune", "[design options] [--controller C] --require EXPR ... [--vary LIST] ...",
     R"(Searches the varied fields for a design that meets every requirement and has the least
objective: NLopt's controlled random search (GN_CRS2_LM, seeded by --seed) over the ranges,
then its subplex (LN_SBPLX) from the best point; each requirement missed adds 100 times its
relative miss to the objective (relative to the start's). Prints the design found, its
requirement lines, the objective and the number of evaluations. Exit 0 when all requirements
hold; 1 when no design was found (the closest is printed with what it misses, by how much).

  --controller lqr|lqi|deadbeat     default lqr (the deadbeat has only the period to vary)
  --vary LIST                       default q1,q2,r; names q1, q2, r, qi (the LQI's), period,
                                    each optionally NAME:LOW:HIGH; default ranges a weight
                                    times 1e-3 to 1e3 (log scale), the period T/5 to 2 T
  --objective cost|settling|peak-torque
                                    default cost: J of eq. (17) with the starting Q and R,
                                    times T / T_start
  --max-seconds S                   the time budget, default 300 s (up to 86400): the search
                                    stops there with the best design so far and a warning
  --plant nonlinear|linear          default nonlinear
  --format markdown|json            default: the lines
  --output DESIGN.json              write the design found as a design file (only when every
                                    requirement holds)
)"},
    {"explore", "[design options] --r FROM:TO:COUNT --q1 FROM:TO:COUNT [--period ...] ...",
     R"(The LQR (or the LQI) designed at every point of a grid: its settling time, peak torque,
delay margin and cost, whether it meets the design's requirements, and whether it is on the
Pareto front of settling time against peak torque (no other design settles sooner with no
more torque). Rows in grid order, R fastest.

  --r FROM:TO:COUNT                 R values, log-spaced (required)
  --q1 FROM:TO:COUNT                q1 values, log-spaced (required)
  --period FROM:TO:COUNT            sampling periods, evenly spaced (default the design's)
  --controller lqr|lqi              default lqr
  --plant nonlinear|linear          default nonlinear
  --threads N                       worker threads, 0 to 1024 (default 0: all cores)
  --format csv|json                 default csv
Columns: r, q1, period (s), designed, settling_time (s), peak_torque (N m), delay_margin (s;
inf when nothing limits it), cost, meets, pareto, error.
)"},
    {"codegen", "[design options] --controller C [--precision P] [--format F] --output DIR",
     R"(One controller's law as portable C99 (docs/method.md section 13): DIR/armtune_controller.h
and DIR/armtune_controller.c, no allocation and nothing beyond the C library, with
  typedef float|double armtune_real;
  void armtune_controller_init(armtune_controller_state *s);
  armtune_real armtune_controller_step(armtune_controller_state *s, armtune_real theta,
                                       armtune_real omega);
step takes the measured angle (rad) and velocity (rad/s) once a period and returns the
torque (N m): with the feed-forward, the torque limit (--umax; s->saturated says when it
clipped), and the finite-horizon table, the integrator or the delayed torques where the law
has them. DIR/test_vectors.csv (theta,omega,torque) holds the measured states of the closed
loop on the real arm from init, one sample a row, and the torque the law returned for each:
the generated code reproduces them (in double to the last bit). The folder is created when
missing; the files are replaced only once all three are written.

  --controller deadbeat|lqr|lqr-finite|lqi|deadbeat-delay|lqr-delay
                                    required; lqi and the delay laws are turned on by choosing
                                    them
  --precision float|double          armtune_real (default double)
  --output DIR                      the folder (required)
  --format markdown|json            what was written: lines (default) or json
)"},
    {"plot", "[design options] --output FILE.png|FILE.pdf|FILE.svg [--figure F] ...",
     R"(The responses (theta, omega and u against t, every controller), or the paper's
Fig. 3/4 layout, drawn headless (no display needed).

  --output FILE                     required; .png, .pdf or .svg chooses the format
  --figure responses|paper          default responses
  --plant linear|nonlinear|both     default: nonlinear (responses), both (paper)
  --width N, --height N             the size, 100 to 10000: pixels in a PNG, points in a PDF
                                    or SVG (defaults: see below)
  --scale S                         PNG only: device pixels per pixel, 0.25 to 8 (default 1)
)"},
};

constexpr const char* kDesignOptionsHead =
    R"(
Design options (applied in this order: preset or file, then each flag; SI units, angles in rad):
  --preset paper|paper-theta0-zero   start from a preset (default: paper)
  --design FILE                      start from a design file (JSON, see README); - reads it
                                     from standard input
)";

constexpr const char* kHelpTail =
    R"(  --disturbance TIME:SIZE            add an event; SIZE as 10% (of the setpoint) or 0.05rad for
                                     an output jump, 0.05Nm for a torque step, 0.05Nm/0.3 for
                                     a 0.3 s torque pulse; repeatable; the first one replaces
                                     the defaults
  --no-disturbances                  remove all disturbances

Output options:
  --output FILE                      write the result to FILE instead of standard output (-):
                                     atomically through a temporary file, following a symbolic
                                     link to its target; a device or FIFO is written in place
  --save FILE                        also write the effective design as a design file

Exit status: 0 success; 2 bad input (the message names the flag) or a failed write; 3 the
input is valid but a controller the command needs could not be designed (the messages say
why; design and margins still write their report, a header is not written); 1 internal
failure. A long simulation (over 200000 samples) keeps every sample of 8 responses: about
2 kB a sample, so 10^6 samples take about 2 GB; a note says so before it starts.
)";

/// The design options: one line per field of the table.
std::string designOptionsHelp() {
    std::string text = kDesignOptionsHead;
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
        if (f.type == FieldType::Boolean) {
            right += " (a switch; off by default)";
        } else {
            // A field that is off by default shows its off word ("same"); one that only a
            // switch brings in (q_i with --lqi) shows the value it then starts from.
            const bool off = !f.appliesTo(DesignInput{}) && f.offWord[0] != '\0';
            right +=
                " (default " + (off ? std::string(f.offWord) : fieldText(f, DesignInput{})) + ")";
        }
        text += left + right + "\n";
    }
    return text + kHelpTail;
}

std::string helpText() {
    return kUsage + std::string("\nEvery command takes the design options and --output:") +
           designOptionsHelp();
}

/// `armtune-cli COMMAND --help`: its usage, its own flags, then the design options.
std::string commandHelp(const std::string& command) {
    for (const CommandHelp& h : kCommandHelp) {
        if (command == h.command) {
            std::string text = "Usage: armtune-cli " + command + " " + h.usage + "\n\n" + h.flags;
            if (command == "plot") {
                text += "Default size: 1200 x 900 pixels for PNG; 504 x 378 points (7 x 5.25 in, "
                        "a two-column figure, text 8 pt and up) for PDF and SVG.\n";
            }
            if (command == "check" || command == "tune" || command == "explore") {
                text += kRequirementHelp;
            }
            return text + designOptionsHelp();
        }
    }
    return helpText();
}

/// Where a command's result goes: the --output file, written atomically and put in place by
/// commit() (a command that fails before leaves any existing file as it was), or standard
/// output (no --output, or -).
class Output {
public:
    Output(const Options& o, std::ostream& out) : m_out(out) {
        if (o.output && *o.output != "-") {
            try {
                m_file = std::make_unique<AtomicFileWriter>(*o.output);
            } catch (const std::runtime_error& e) {
                throw UsageError(std::string("--output: ") + e.what());
            }
        }
    }
    void write(const std::string& text) {
        if (m_file) {
            try {
                m_file->write(text);
            } catch (const std::runtime_error& e) {
                throw UsageError(std::string("--output: ") + e.what());
            }
        } else {
            m_out << text;
            if (!m_out) {
                throw UsageError("cannot write to standard output");
            }
        }
    }
    void commit() {
        if (m_file) {
            try {
                m_file->commit();
            } catch (const std::runtime_error& e) {
                throw UsageError(std::string("--output: ") + e.what());
            }
        } else if (!m_out.flush()) {
            throw UsageError("cannot write to standard output");
        }
    }

private:
    std::ostream& m_out;
    std::unique_ptr<AtomicFileWriter> m_file;
};

void emit(const Options& o, const std::string& text, std::ostream& out) {
    Output output(o, out);
    output.write(text);
    output.commit();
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

void printWarnings(const std::vector<std::string>& warnings, std::ostream& err) {
    for (const std::string& w : warnings) {
        err << "armtune-cli: warning: " << w << "\n";
    }
}

/// "the time-optimal (deadbeat) controller", for messages.
std::string controllerPhrase(Controller c) {
    switch (c) {
    case Controller::None:
        return "the uncontrolled arm";
    case Controller::Deadbeat:
        return "the time-optimal (deadbeat) controller";
    case Controller::Lqr:
        return "the steady-state LQR";
    case Controller::LqrFinite:
        return "the finite-horizon LQR";
    case Controller::DeadbeatDelay:
        return "the delay-compensated deadbeat";
    case Controller::LqrDelay:
        return "the delay-compensated LQR";
    case Controller::Lqi:
        return "the LQR with integral action";
    case Controller::MinTime:
        return "the minimum-time law";
    case Controller::Scheduled:
        return "the scheduled LQR";
    }
    return "the controller";
}

/// Prints an error for each controller of `d` that could not be designed; true if one was.
bool reportDesignErrors(const Design& d, std::ostream& err) {
    bool failed = false;
    for (Controller c : kControllers) { // the ones that are off have no error
        if (const std::string why = designError(d, c); !why.empty()) {
            err << "armtune-cli: error: " << controllerPhrase(c)
                << " could not be designed: " << why << "\n";
            failed = true;
        }
    }
    return failed;
}

/// A note before a simulation long enough to take seconds and gigabytes (README, "Long
/// simulations"): every response keeps every sample.
void noteLongSimulation(const Options& o, std::ostream& err) {
    const double samples = std::round(o.input.simulation.duration / o.input.period);
    if (samples > 2e5) {
        const int responses = o.command == "simulate" ? 1 : 8;
        err << "armtune-cli: note: " << formatNumber(samples)
            << " samples (--duration / --period) x " << responses
            << (responses == 1 ? " response" : " responses")
            << ": every sample is kept in memory, about "
            << formatNumber(std::ceil(samples * 2.2e3 * responses / 8.0 / 1e8) / 10.0)
            << " GB and some seconds; shorten --duration or raise --period to go faster\n";
    }
}

int runDesign(const Options& o, std::ostream& out, std::ostream& err) {
    noteLongSimulation(o, err);
    const Evaluation e = evaluate(o.input);
    const bool failed = reportDesignErrors(e.design, err);
    if (o.format == ReportFormat::Header && failed) {
        err << "armtune-cli: error: --format header: the header needs every controller's gains; "
               "nothing written\n";
        return kExitDesignFailed;
    }
    if (o.format == ReportFormat::Octave || o.format == ReportFormat::Python) {
        const Design& d = e.design;
        if (!d.deadbeat.ok() || !d.lqr.ok() || !d.finiteLqr.ok()) {
            err << "armtune-cli: error: --format " << enumName(o.format)
                << ": the script checks the deadbeat, the LQR and the finite-horizon LQR, and one "
                   "could not be designed; nothing written\n";
            return kExitDesignFailed;
        }
    }
    emit(o, o.format == ReportFormat::Header ? gainsHeader(e, o.prefix) : designReport(e, o.format),
         out);
    printWarnings(e.warnings(), err);
    return failed ? kExitDesignFailed : kExitOk;
}

int runSweep(const Options& o, std::ostream& out, std::ostream& err) {
    SweepSpec spec;
    spec.theta0 = *o.theta0Grid;
    spec.period = o.periodGrid.value_or(GridSpec{o.input.period, o.input.period, 1});
    spec.setpointFollows = o.schedule;
    try {
        checkSweep(o.input, spec);
    } catch (const std::invalid_argument& e) {
        throw UsageError(std::string("sweep: ") + e.what());
    }
    std::atomic<std::size_t> deadbeatFailed{0}, lqrFailed{0}, warned{0}, failedPoints{0};
    const ReportFormat format = o.format;
    Output output(o, out);
    output.write(sweepHead(format));
    streamSweep(
        o.input, spec, o.threads,
        [&](const GainRow& row, std::size_t i) {
            deadbeatFailed += row.deadbeatOk ? 0 : 1;
            lqrFailed += row.lqrOk ? 0 : 1;
            failedPoints += row.deadbeatOk && row.lqrOk ? 0 : 1;
            warned += row.warnings.empty() ? 0 : 1;
            return sweepRow(row, i, format);
        },
        [&](const std::string& text) { output.write(text); });
    output.write(sweepTail(format));
    output.commit();
    const double total = static_cast<double>(spec.theta0.count) * spec.period.count;
    if (failedPoints > 0) {
        err << "armtune-cli: " << (o.strict ? "error" : "warning") << ": sweep: at " << failedPoints
            << " of " << formatNumber(total)
            << " grid points a controller could not be designed (deadbeat at " << deadbeatFailed
            << ", LQR at " << lqrFailed
            << "): their gains are empty, the reasons in deadbeatError and lqrError\n";
    }
    if (warned > 0) {
        err << "armtune-cli: warning: sweep: " << warned << " of " << formatNumber(total)
            << " grid points have warnings (warningCount > 0; the text in warnings)\n";
    }
    return o.strict && failedPoints > 0 ? kExitDesignFailed : kExitOk;
}

int runMargins(const Options& o, const Design& design, std::ostream& out, std::ostream& err) {
    const bool failed = reportDesignErrors(design, err);
    emit(o, marginsReport(controllerMargins(o.input, design), o.format), out);
    printWarnings(diagnose(o.input, design).warnings, err);
    return failed ? kExitDesignFailed : kExitOk;
}

int runRobustness(const Options& o, const Design& design, std::ostream& out, std::ostream& err) {
    const bool failed = reportDesignErrors(design, err);
    printWarnings(diagnose(o.input, design).warnings, err);
    try {
        if (o.monteCarlo && o.band) {
            emit(o,
                 bandReport(monteCarloBand(o.input, *o.monteCarlo, o.spread,
                                           static_cast<std::uint64_t>(o.input.sensor.seed), o.plant,
                                           o.threads),
                            o.format),
                 out);
        } else if (o.monteCarlo) {
            const MonteCarloResult r =
                monteCarlo(o.input, *o.monteCarlo, o.spread,
                           static_cast<std::uint64_t>(o.input.sensor.seed), o.plant, o.threads);
            emit(o, robustnessReport(r.rows, &r, o.format), out);
            std::istringstream lines(monteCarloSummaryText(r));
            for (std::string line; std::getline(lines, line);) {
                err << "armtune-cli: " << line << "\n";
            }
        } else {
            const bool delay = o.delayRange.has_value();
            const std::vector<RobustnessRow> rows = mismatchMap(
                o.input, *o.massRatio, delay ? *o.delayRange : *o.lengthRatio,
                delay ? SecondAxis::Delay : SecondAxis::LengthRatio, o.plant, o.threads);
            emit(o, robustnessReport(rows, nullptr, o.format), out);
        }
    } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
    }
    return failed ? kExitDesignFailed : kExitOk;
}

int runPlot(const Options& o, std::ostream& out, std::ostream& err, FigureRenderer renderer) {
    // What the figure shows, said as design and simulate say it: the design's warnings, and
    // why a response it draws stopped early or is missing.
    const Evaluation e = evaluate(o.input);
    const bool failed = reportDesignErrors(e.design, err);
    std::vector<std::string> warnings = e.diagnostics.warnings;
    const bool paper = o.plot.paper;
    const std::string plant = o.plot.plant.empty() ? (paper ? "both" : "nonlinear") : o.plot.plant;
    for (const Response& r : e.responses) {
        const bool shown = plant == "both" || (plant == "linear") == (r.plant == Plant::Linear);
        if (shown && r.result.ok() && r.result.value->status != SimulationStatus::Completed) {
            warnings.push_back(r.result.value->message);
        }
    }
    if (std::string finite = e.finiteHorizonWarning(); !finite.empty() && !paper) {
        warnings.push_back(std::move(finite));
    }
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
    printWarnings(warnings, err);
    return failed ? kExitDesignFailed : kExitOk;
}

int runMinTime(const Options& o, std::ostream& out, std::ostream& err) {
    if (o.umaxGrid) {
        const std::vector<MinTimeLimitRow> rows = minTimeLimitSweep(o.input, *o.umaxGrid);
        emit(o, minTimeSweepReport(rows, o.format), out);
        std::size_t unreachable = 0, unconverged = 0;
        for (const MinTimeLimitRow& r : rows) {
            unreachable += r.reachable ? 0 : 1;
            unconverged += r.reachable && !r.nonlinearConverged ? 1 : 0;
        }
        if (unreachable > 0) {
            err << "armtune-cli: warning: mintime: the setpoint is unreachable at " << unreachable
                << " of " << rows.size() << " limits (reachable false; the reason in message)\n";
        }
        if (unconverged > 0) {
            err << "armtune-cli: warning: mintime: the nonlinear refinement did not converge at "
                << unconverged << " of " << rows.size() << " limits (nonlinear_converged false)\n";
        }
        return kExitOk;
    }
    const MinTimeStudy study = studyMinTime(o.input, o.input.simulation.maxTorque);
    if (!study.linear) {
        err << "armtune-cli: error: " << study.error << "\n";
        return kExitDesignFailed;
    }
    emit(o, minTimeReport(study, o.input, o.format), out);
    if (!study.linear->note.empty()) {
        err << "armtune-cli: warning: " << study.linear->note << "\n";
    }
    if (study.nonlinear && !study.nonlinear->converged) {
        err << "armtune-cli: warning: " << study.nonlinear->message << "\n";
    }
    return kExitOk;
}

int runCheck(const Options& o, const Design& design, std::ostream& out, std::ostream& err) {
    if (const std::string why = designError(design, o.controller); !why.empty()) {
        err << "armtune-cli: error: check: " << controllerPhrase(o.controller)
            << " could not be designed: " << why << "\n";
        return kExitDesignFailed;
    }
    const std::vector<RequirementResult> results =
        checkRequirements(o.input, design, o.controller, o.plant, o.input.requirements);
    emit(o, checkReport(results, o.controller, o.plant, o.format), out);
    printWarnings(diagnose(o.input, design).warnings, err);
    return allPass(results) ? kExitOk : kExitFailure;
}

int runTune(const Options& o, std::ostream& out, std::ostream& err) {
    TuneSpec spec;
    spec.controller = o.controller;
    spec.plant = o.plant;
    spec.objective = o.objective;
    spec.seed = static_cast<std::uint64_t>(o.input.sensor.seed);
    spec.maxSeconds = o.maxSeconds;
    spec.vary = parseTuneVariables(o.vary, o.input, o.controller);
    const TuneResult result = tune(o.input, spec);
    Options report = o;
    report.output.reset(); // --output is the design found
    emit(report, tuneReport(result, spec, o.format), out);
    if (!result.message.empty()) {
        err << "armtune-cli: warning: tune: " << result.message << "\n";
    }
    if (!result.feasible) {
        err << "armtune-cli: tune: no design meets every requirement (" << result.evaluations
            << " evaluations); the closest is printed"
            << (o.output ? ", and --output is not written" : "") << "\n";
        return kExitFailure;
    }
    if (o.output) {
        try {
            writeDesignFile(*o.output, result.input);
        } catch (const std::runtime_error& e) {
            throw UsageError(std::string("--output: ") + e.what());
        }
    }
    return kExitOk;
}

int runExplore(const Options& o, std::ostream& out) {
    ExploreSpec spec;
    spec.r = *o.rGrid;
    spec.q1 = *o.q1Grid;
    spec.period = o.periodGrid.value_or(GridSpec{o.input.period, o.input.period, 1});
    spec.controller = o.controller;
    spec.plant = o.plant;
    std::vector<ExplorePoint> points;
    try {
        points = explore(o.input, spec, o.threads);
    } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
    }
    emit(o, exploreReport(points, o.format), out);
    return kExitOk;
}

int runCodegen(const Options& o, const Design& design, std::ostream& out, std::ostream& err) {
    if (const std::string why = designError(design, o.controller); !why.empty()) {
        err << "armtune-cli: error: codegen: " << controllerPhrase(o.controller)
            << " could not be designed: " << why << "; nothing written\n";
        return kExitDesignFailed;
    }
    const ControllerCode code = generateControllerCode(o.input, design, o.controller, o.precision);
    try {
        writeControllerCode(code, *o.output);
    } catch (const std::runtime_error& e) {
        throw UsageError(std::string("--output: ") + e.what());
    }
    out << controllerCodeReport(code, *o.output, o.controller, o.precision,
                                o.format == ReportFormat::Json);
    printWarnings(diagnose(o.input, design).warnings, err);
    return kExitOk;
}

int runSimulate(const Options& o, const Design& design, std::ostream& out, std::ostream& err) {
    if (const std::string why = designError(design, o.controller); !why.empty()) {
        err << "armtune-cli: error: simulate: " << controllerPhrase(o.controller)
            << " could not be designed: " << why << "\n";
        return kExitDesignFailed;
    }
    noteLongSimulation(o, err);
    const SimulationResult result = simulate(o.input, design, o.plant, o.controller);
    emit(o, simulationReport(result, o.input, o.format), out);
    printWarnings(diagnose(o.input, design).warnings, err);
    if (result.status != SimulationStatus::Completed) {
        err << "armtune-cli: warning: " << result.message << "\n";
    }
    return kExitOk;
}

/// --help or -h anywhere before a -- (the command's help after a command), `help [COMMAND]`,
/// or --version first: what to print, or nothing.
std::optional<std::string> informational(const std::vector<std::string>& args) {
    if (args.empty()) {
        return std::nullopt;
    }
    if (args[0] == "--version") {
        return "armtune-cli " ARMTUNE_VERSION "\n";
    }
    if (args[0] == "help") {
        return args.size() > 1 ? commandHelp(args[1]) : helpText();
    }
    for (const std::string& a : args) {
        if (a == "--") {
            break;
        }
        if (a == "--help" || a == "-h") {
            const bool command =
                std::find(commands().begin(), commands().end(), args[0]) != commands().end();
            return command ? commandHelp(args[0]) : helpText();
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
            return runSweep(o, out, err);
        }
        if (o.command == "margins") {
            return runMargins(o, design, out, err);
        }
        if (o.command == "robustness") {
            return runRobustness(o, design, out, err);
        }
        if (o.command == "plot") {
            return runPlot(o, out, err, renderer);
        }
        if (o.command == "mintime") {
            return runMinTime(o, out, err);
        }
        if (o.command == "check") {
            return runCheck(o, design, out, err);
        }
        if (o.command == "tune") {
            return runTune(o, out, err);
        }
        if (o.command == "explore") {
            return runExplore(o, out);
        }
        if (o.command == "codegen") {
            return runCodegen(o, design, out, err);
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
