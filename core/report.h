#pragma once

#include "evaluation.h"
#include "fields.h"
#include "robustness.h"
#include "robustness_band.h"
#include "simulation.h"
#include "sweep.h"

#include <string>

/// @file
/// Text reports of a design and of a response, in the formats of the command line
/// (README.md, "Command line", "File formats"). Every number printed is finite. The machine
/// formats (JSON, CSV) hold each double in its shortest round-trip form, one value a cell, a
/// missing value as null or an empty cell; the formats for people (Markdown, LaTeX) 10
/// significant digits and "-". Every report holds every input.

namespace armtune {

enum class ReportFormat {
    Json,
    Csv,
    Markdown,
    Latex,  ///< longtable tables (\usepackage{longtable}), symbols and units in math mode
    Header, ///< a C/C++ header with the gains as constants (design reports only)
    Octave, ///< a GNU Octave / MATLAB script that checks the design (design reports only)
    Python, ///< a Python (numpy, scipy) script that checks the design (design reports only)
};

template <> struct EnumNames<ReportFormat> {
    static constexpr std::array<const char*, 7> names{"json",   "csv",    "markdown", "latex",
                                                      "header", "octave", "python"};
};

/// Parses "json", "csv", "markdown", "latex", "header", "octave", "python"; throws
/// std::invalid_argument naming the value.
ReportFormat parseReportFormat(const std::string& name);

/// The C/C++ header of `design --format header`: the period, setpoint, holding torque, both
/// laws' gains and margins, the finite horizon's tables, the command line that designs it
/// again and the warnings; every name starts with `prefix` + "_" ("ARMTUNE_LQR_K1"), and so
/// does the include guard, so that headers with different prefixes go into one program.
/// Throws std::invalid_argument when the prefix is not isHeaderPrefix().
std::string gainsHeader(const Evaluation& evaluation, const std::string& prefix = "ARMTUNE");
/// The GNU Octave / MATLAB script of `design --format octave` (README.md, "Check a design in
/// Octave, MATLAB or Python"): the design's model parameters (m, l, g, b, m_p, theta_0, T,
/// theta_r, q1, q2, R, N, the holding torque) and ArmTune's numbers with 17 significant
/// digits, then a fixed body that rebuilds from the parameters alone A, B, u0, u_ss, G and H
/// (expm of the block matrix [[A, B], [0, 0]] T), the deadbeat K by Ackermann's formula and
/// its u_ff, the steady-state LQR's P, K and u_ff (dlqr, else idare / dare, else a doubling
/// iteration in the script) and the finite-horizon LQR's K(0) and u_ff(0) (the backward
/// recursion), prints both columns with their relative difference |a - s| / max(|a|, |s|,
/// scale) (scale: the largest |entry| of ArmTune's matrix; for a torque that is a sum, the sum
/// of its terms' magnitudes) and calls error() when one exceeds 1e-9. Common subset of Octave
/// and MATLAB. Throws std::invalid_argument, naming it, when the deadbeat, the LQR or the
/// finite-horizon LQR could not be designed.
std::string octaveCheckScript(const Evaluation& evaluation);
/// The same check as a Python 3 script on numpy and scipy (scipy.linalg.expm,
/// scipy.linalg.solve_discrete_are for the DARE), exiting 1 on a mismatch. Throws as
/// octaveCheckScript().
std::string pythonCheckScript(const Evaluation& evaluation);
/// 1 to 32 of A-Z, 0-9 and _, not starting with a digit.
bool isHeaderPrefix(const std::string& prefix);
/// The armtune-cli design flags that give `input` again, every field exactly (17 digits) and
/// the disturbances: "--mass 0.10193679918450561 ... --disturbance 2:10%".
std::string designCommandLine(const DesignInput& input);

/// The model, both designs, their diagnostics, the response metrics and, for the paper's
/// example, the printed numbers beside the computed ones; for ReportFormat::Header,
/// ::Octave and ::Python gainsHeader(), octaveCheckScript() and pythonCheckScript() (which
/// throw as documented there).
std::string designReport(const Evaluation& evaluation, ReportFormat format);

/// The time series of one response at the samples (columns t, theta, omega, u, and
/// measured_theta when the sensor is not ideal), after every input of `input` (the design it
/// was simulated from): JSON "input", the design CSV's input rows as "# " comment lines, a
/// table in Markdown and LaTeX. Throws std::invalid_argument for ReportFormat::Header.
std::string simulationReport(const SimulationResult& result, const DesignInput& input,
                             ReportFormat format);

/// Every available response as one CSV at the samples: t, then <controller>.<plant>.theta,
/// .omega and .u for each (empty cells after a response stopped), after the inputs as "# "
/// comment lines (as simulationReport()).
std::string responsesCsv(const Evaluation& evaluation);

/// The stability margins of the deadbeat and the LQR (docs/method.md section 8): JSON (one
/// object per controller), CSV (one row per controller) or Markdown; throws
/// std::invalid_argument for another format.
std::string marginsReport(const ControllerMargins& margins, ReportFormat format);

/// The rows of a mismatch map or a Monte Carlo study (docs/method.md section 9), with the
/// Monte Carlo summaries when given: CSV (the rows) or JSON ({"rows", "summary"}); throws
/// std::invalid_argument for another format.
std::string robustnessReport(const std::vector<RobustnessRow>& rows,
                             const MonteCarloResult* monteCarlo, ReportFormat format);

/// The Monte Carlo band (monteCarloBand()) at the samples: CSV with columns t and, per
/// controller, <controller>_theta_min and <controller>_theta_max (empty cells after all its
/// arms stopped), or JSON {"arms", "spread", "seed", "plant", "time", and per controller
/// {"arms", "unstable", "thetaMin", "thetaMax"}}; throws std::invalid_argument for another
/// format.
std::string bandReport(const RobustnessBand& band, ReportFormat format);

/// The Monte Carlo summary in one line per controller, for people.
std::string monteCarloSummaryText(const MonteCarloResult& result);

/// A sweep, one row per grid point (README.md, "Sweeps"; docs/schemas/sweep.schema.json):
/// CSV with the columns of sweepColumns(), or JSON, an array of objects with the same names as
/// keys. Empty cells / null where a controller failed (its error in deadbeatError or
/// lqrError). Written in three parts so that a sweep can stream: sweepHead(), then
/// sweepRow() for each row in grid order (index 0 first), then sweepTail(). Each throws
/// std::invalid_argument for a format other than CSV or JSON.
std::string sweepHead(ReportFormat format);
std::string sweepRow(const GainRow& row, std::size_t index, ReportFormat format);
std::string sweepTail(ReportFormat format);
/// The names of the sweep's columns (and JSON keys), in order.
const std::vector<const char*>& sweepColumns();
/// All three parts for rows held in memory.
std::string sweepReport(const std::vector<GainRow>& rows, ReportFormat format);

} // namespace armtune
