#pragma once

#include "design_input.h"

#include <iosfwd>
#include <string>
#include <vector>

namespace armtune::cli {

/// Exit codes of armtune-cli.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;  ///< an unexpected internal failure
inline constexpr int kExitBadInput = 2; ///< bad flags, values, files, or a failed write
/// The input is valid, but a controller the command needs could not be designed (singular
/// sampling, no stabilizing LQR): the messages say which and why.
inline constexpr int kExitDesignFailed = 3;

/// What `plot` draws.
struct PlotOptions {
    bool paper = false; ///< the paper's Fig. 3/4 layout instead of the stacked responses
    std::string plant;  ///< "linear", "nonlinear", "both"; empty: the figure's default
    /// Pixels for PNG, points for PDF and SVG; 0: the format's default (1200 x 900 px for PNG,
    /// 504 x 378 pt, 7 x 5.25 in, for PDF and SVG: ui::defaultImageSize).
    int width = 0, height = 0;
    double scale = 1.0;
};

/// Renders the figure for `output`'s extension (cli_plot.cpp, in armtune-plot, which links
/// Qt; armtune-cli itself does not, so that its other commands start fast). Needs a
/// QApplication. Throws std::invalid_argument for a bad extension.
std::string renderFigureForCli(const DesignInput& input, const PlotOptions& options,
                               const std::string& output);
using FigureRenderer = std::string (*)(const DesignInput&, const PlotOptions&, const std::string&);

/// Parses `args` (without the program name) as run() does, without computing anything: the
/// usage error run() would print, or an empty string. Reads a --design file. For the fuzzer.
std::string checkArguments(const std::vector<std::string>& args);

/// Runs armtune-cli with `args` (without the program name), writing results to `out` and
/// messages to `err`; returns the exit status. Never throws. `plot` needs a renderer
/// (armtune-plot passes renderFigureForCli); without one it fails.
int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err,
        FigureRenderer renderer = nullptr);

} // namespace armtune::cli
