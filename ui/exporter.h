#pragma once

#include "evaluation.h"
#include "figure_export.h"
#include "sweep.h"

#include <QString>

class QCustomPlot;

namespace armtune::ui {

/// Each export writes its file atomically and returns the error message (naming the file and
/// the reason), or an empty string. A failed export leaves any existing file as it was.

/// The gain table in the format of the extension: .csv, .json, .md, .tex (longtable) or .h
/// (a C/C++ header with the gains as constants); each carries the design parameters.
QString exportGainTable(const Evaluation& evaluation, const QString& path);
/// Every response at the samples, as CSV.
QString exportTimeSeries(const Evaluation& evaluation, const QString& path);
/// A plot as PNG, PDF or SVG (by extension), with the design parameters in a caption line.
QString exportImage(QCustomPlot* plot, const DesignInput& input, const QString& path,
                    const ImageSize& size);
/// The paper's Fig. 3/4 layout, with `pins` drawn lighter under the design's curves.
QString exportPaperFigure(const Evaluation& disturbed, const Evaluation& undisturbed,
                          PlantMode plant, const QString& path, const ImageSize& size,
                          const std::vector<PinnedFigure>& pins = {});
/// The script that checks the design in another tool (armtune-cli design --format octave or
/// python): .m for GNU Octave or MATLAB, .py for Python with numpy and scipy. A design whose
/// controllers could not be designed has none, and the message says which.
QString exportCheckScript(const Evaluation& evaluation, const QString& path);
/// A gain schedule as .csv or .json.
QString exportGainSchedule(const std::vector<GainRow>& rows, const QString& path);

/// The file-dialog filters of the exports above.
QString gainTableFilter();
QString checkScriptFilter();
QString imageFilter();
/// The design files' filter; for Open, with "All files (*)" after it, so that a design saved
/// under another name can be found.
QString designFilter(bool open = false);

/// The extension of a file-dialog filter's first pattern, without the dot: "csv" for
/// "CSV (*.csv)"; empty for "All files (*)" or no pattern.
QString filterExtension(const QString& filter);
/// `path` with `filter`'s extension appended when its file name has none ("d1" and
/// "ArmTune designs (*.json)" give "d1.json"); otherwise `path` as it is.
QString withFilterExtension(const QString& path, const QString& filter);

} // namespace armtune::ui
