#pragma once

#include "evaluation.h"
#include "response_plots.h"

#include <QByteArray>
#include <QString>

#include <memory>

class QCustomPlot;

namespace armtune::ui {

enum class ImageFormat { Png, Pdf, Svg };

/// The format for a file name's extension (.png, .pdf, .svg, any case); throws
/// std::invalid_argument naming the file otherwise.
ImageFormat imageFormatFor(const QString& path);

/// Size of an exported figure: width and height in pixels (points for PDF and SVG) and, for
/// PNG, a scale factor (2 = twice the pixels at the same layout).
struct ImageSize {
    int width = 1200;
    int height = 900;
    double scale = 1.0;

    /// Pixel columns to resample curves for (ResponsePlots::resample): the PNG's pixels, and
    /// at least two per point so a PDF or SVG zoomed in a viewer keeps the detail.
    int columns() const { return static_cast<int>(width * (scale > 2.0 ? scale : 2.0)); }
};

/// Renders `plot` with a caption line under it (removed again afterwards) to PNG, PDF or SVG
/// bytes. Throws std::runtime_error when rendering fails.
QByteArray renderPlot(QCustomPlot* plot, const QString& caption, ImageFormat format,
                      const ImageSize& size);

/// The paper's Fig. 3/4 layout: rows uncontrolled / time-optimal / Pontryagin (LQR), columns
/// undisturbed (Fig. 3) and disturbed (Fig. 4), theta(t) against the setpoint on `plant`.
/// `undisturbed` is `disturbed` evaluated without its disturbances.
std::unique_ptr<QCustomPlot> buildPaperFigure(const Evaluation& disturbed,
                                              const Evaluation& undisturbed, PlantMode plant);

/// The input without disturbances, and with the paper's when it has none, for the two columns.
DesignInput withoutDisturbances(const DesignInput& input);
DesignInput withPaperDisturbancesIfNone(const DesignInput& input);

} // namespace armtune::ui
