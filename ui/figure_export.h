#pragma once

#include "evaluation.h"
#include "response_plots.h"

#include <QByteArray>
#include <QSharedPointer>
#include <QSize>
#include <QString>

#include <memory>
#include <utility>
#include <vector>

class QCustomPlot;
class QCPAxisRect;
class QCPAxisTicker;
class QCPLegend;
class QCPTextElement;
class QFont;

namespace armtune::ui {

enum class ImageFormat { Png, Pdf, Svg };

/// The format for a file name's extension (.png, .pdf, .svg, any case); throws
/// std::invalid_argument naming the file otherwise.
ImageFormat imageFormatFor(const QString& path);

/// Size of an exported figure: width and height in pixels for PNG, in points (1/72 in) for PDF
/// and SVG, and, for PNG, a scale factor (2 = twice the pixels at the same layout). The layout
/// is the same for a size in pixels and in points; text is set in points, so it is printed at
/// its size (at least 8 pt) where a PDF or SVG is placed at 100 %.
struct ImageSize {
    int width = 1200;
    int height = 900;
    double scale = 1.0;

    /// Pixel columns to resample curves for (ResponsePlots::resample): the PNG's pixels, and
    /// at least two per point so a PDF or SVG zoomed in a viewer keeps the detail.
    int columns() const { return static_cast<int>(width * (scale > 2.0 ? scale : 2.0)); }
};

/// The default size for `format`: 1200 x 900 px for PNG (a picture for the screen); 504 x 378 pt
/// (7 x 5.25 in) for PDF and SVG, the width of a figure across both columns of a two-column
/// paper (IEEE: 7.16 in), where the paper figure's six panels are still about 3.5 in wide each
/// (a single 3.5 in column would leave 1.6 in to a panel and its 8 pt tick labels).
ImageSize defaultImageSize(ImageFormat format);

/// A figure's caption: "ArmTune: " and the design's fields with the window's symbols
/// ("θr = 0.5 rad", as the window and the figure's axes write θ; issue 19.24).
QString figureCaption(const DesignInput& input);

/// The size `plot` is laid out at for an image of `size`: its pixels for PNG; for PDF and
/// SVG its points in the screen's pixels (4/3 as many at 96 dpi), the pixels QCustomPlot
/// measures text in, so that the text is drawn at the size it was given room for (drawn at
/// 72 dpi, 8 pt text took 4/3 of its room: wide gaps, and the plots squeezed).
QSize layoutSize(ImageFormat format, const ImageSize& size);

/// `text` broken onto lines ('\n') of at most `width` pixels in `font`: after ", " where it can
/// (a caption's items stay whole), else between words; a word wider than the line stays whole.
QString wrapText(const QString& text, const QFont& font, int width);

/// What renderPlot() adds to a figure for an image of `size`, undone by the destructor: the
/// caption (if any) in a row under the plots, wrapped to the width; every legend that fills its
/// rows first given as many entries a row as fit; the plots allowed to be shorter than on
/// screen (16 px), and on a plot too short for its ticks, fewer (one per 28 px, at least 2) so
/// that their labels do not overlap. The window's plot is the
/// one exported, so it is left as it was.
class ExportLayout {
public:
    ExportLayout(QCustomPlot* plot, const QString& caption, QSize size);
    ~ExportLayout();
    ExportLayout(const ExportLayout&) = delete;
    ExportLayout& operator=(const ExportLayout&) = delete;
    QCPTextElement* caption() const { return m_caption; }

private:
    QCustomPlot* m_plot;
    QCPTextElement* m_caption = nullptr;
    struct LegendState {
        QCPLegend* legend;
        int wrap;
        QSize iconSize;
        int iconTextPadding;
    };
    std::vector<LegendState> m_wraps; ///< the legends as they were
    std::vector<std::pair<QSharedPointer<QCPAxisTicker>, int>> m_ticks; ///< tick counts
    std::vector<std::pair<QCPAxisRect*, QSize>> m_minimumSizes;         ///< the plots' least sizes
};

/// Renders `plot` with a caption line under it (removed again afterwards) to PNG, PDF or SVG
/// bytes. Throws std::runtime_error when rendering fails.
QByteArray renderPlot(QCustomPlot* plot, const QString& caption, ImageFormat format,
                      const ImageSize& size);

/// A pinned design (ui/pins.h) in the paper's figure: its name, its line style's slot and its
/// evaluations for the two columns (see withoutDisturbances()).
struct PinnedFigure {
    QString name;
    int slot = 0;
    std::shared_ptr<const Evaluation> disturbed;
    std::shared_ptr<const Evaluation> undisturbed;
};

/// The paper's Fig. 3/4 layout: rows uncontrolled / time-optimal / Pontryagin (LQR), columns
/// undisturbed (Fig. 3) and disturbed (Fig. 4), theta(t) against the setpoint on `plant`.
/// `undisturbed` is `disturbed` evaluated without its disturbances. A legend above the panels
/// names the line styles: the plant (with both, the nonlinear arm solid and the linear model
/// dashed), the setpoint, with a sensor that is not ideal the measured angle, and each pin. The
/// titles are wrapped to fit a figure laid out `width` wide (layoutSize()). Each of `pins` is
/// drawn in every panel under the design's curve, in pinnedPen() (the panel's colour, lighter,
/// in the pin's dash pattern).
std::unique_ptr<QCustomPlot> buildPaperFigure(const Evaluation& disturbed,
                                              const Evaluation& undisturbed, PlantMode plant,
                                              int width = 1200,
                                              const std::vector<PinnedFigure>& pins = {});

/// The input without disturbances, and with the paper's when it has none, for the two columns.
DesignInput withoutDisturbances(const DesignInput& input);
DesignInput withPaperDisturbancesIfNone(const DesignInput& input);

} // namespace armtune::ui
