#pragma once

#include <qcustomplot.h>

#include <QFontMetrics>
#include <QStringList>

#include <algorithm>
#include <cmath>

/// @file
/// Checks on what a QCustomPlot graph holds, for the ui tests.

namespace armtune::test {

/// True when every point of `g` has a finite key and value (no NaN reaches a plot).
inline bool allFinite(const QCPGraph* g) {
    for (auto it = g->data()->constBegin(); it != g->data()->constEnd(); ++it) {
        if (!std::isfinite(it->key) || !std::isfinite(it->value)) {
            return false;
        }
    }
    return true;
}

/// True when an entry of `legend` names a graph with `text` in its name.
inline bool legendHas(QCPLegend* legend, const QString& text) {
    for (int i = 0; i < legend->itemCount(); ++i) {
        auto* item = qobject_cast<QCPPlottableLegendItem*>(legend->item(i));
        if (item && item->plottable()->name().contains(text)) {
            return true;
        }
    }
    return false;
}

/// The legends of `plot` that hold entries and sit inside an axis rect, where they can hide a
/// curve: none, once every legend is laid out beside the axes (issue 11.7). Lays the plot out
/// at `size` first.
inline int legendsOverAxes(QCustomPlot& plot, QSize size) {
    plot.resize(size);
    plot.replot(QCustomPlot::rpImmediateRefresh);
    int over = 0;
    for (QCPLayoutElement* element : plot.plotLayout()->elements(true)) {
        auto* legend = qobject_cast<QCPLegend*>(element);
        if (!legend || !legend->visible() || legend->itemCount() == 0) {
            continue;
        }
        for (const QCPAxisRect* rect : plot.axisRects()) {
            over += legend->outerRect().intersects(rect->rect());
        }
    }
    return over;
}

/// What of `plot`'s layout, as last drawn into an image of `size` (toPixmap), does not fit:
/// a text element's line wider than its rect (cut), a text element or a legend reaching out of
/// the image (by more than a pixel), a legend entry out of the image. Empty when all fits.
inline QStringList layoutProblems(const QCustomPlot& plot, QSize size) {
    QStringList problems;
    // A pixel beyond is allowed: QCustomPlot rounds its columns' widths (a right one ends at 1201).
    const QRect image = QRect(QPoint(0, 0), size).adjusted(-1, -1, 1, 1);
    for (QCPLayoutElement* element : plot.plotLayout()->elements(true)) {
        if (auto* text = qobject_cast<QCPTextElement*>(element)) {
            const QFontMetrics metrics(text->font());
            for (const QString& line : text->text().split(QLatin1Char('\n'))) {
                if (metrics.horizontalAdvance(line) > text->rect().width()) {
                    problems << QStringLiteral("'%1' is %2 px in %3 px")
                                    .arg(line)
                                    .arg(metrics.horizontalAdvance(line))
                                    .arg(text->rect().width());
                }
            }
            if (!image.contains(text->outerRect())) {
                const QRect r = text->outerRect();
                problems << QStringLiteral("'%1' (%2, %3, %4 x %5) is out of the image")
                                .arg(text->text())
                                .arg(r.x())
                                .arg(r.y())
                                .arg(r.width())
                                .arg(r.height());
            }
        }
        auto* legend = qobject_cast<QCPLegend*>(element);
        if (legend && legend->visible() && legend->itemCount() > 0) {
            if (!image.contains(legend->outerRect())) {
                problems << QStringLiteral("a legend is out of the image");
            }
            for (int i = 0; i < legend->itemCount(); ++i) {
                if (!image.contains(legend->item(i)->outerRect())) {
                    problems << QStringLiteral("legend entry %1 is out of the image").arg(i);
                }
            }
        }
    }
    return problems;
}

/// The smallest point size of the text `plot` draws: the axes' tick labels and labels, the
/// text elements (titles, captions) and the legends.
inline double smallestFont(const QCustomPlot& plot) {
    double smallest = 1e9;
    for (const QCPAxisRect* rect : plot.axisRects()) {
        for (const QCPAxis* axis : rect->axes()) {
            smallest = std::min(
                {smallest, axis->tickLabelFont().pointSizeF(), axis->labelFont().pointSizeF()});
        }
    }
    for (QCPLayoutElement* element : plot.plotLayout()->elements(true)) {
        if (auto* text = qobject_cast<QCPTextElement*>(element)) {
            smallest = std::min(smallest, text->font().pointSizeF());
        }
        if (auto* legend = qobject_cast<QCPLegend*>(element)) {
            smallest = std::min(smallest, legend->font().pointSizeF());
            for (int i = 0; i < legend->itemCount(); ++i) {
                smallest = std::min(smallest, legend->item(i)->font().pointSizeF());
            }
        }
    }
    return smallest;
}

} // namespace armtune::test
