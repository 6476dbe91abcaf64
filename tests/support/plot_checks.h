#pragma once

#include <qcustomplot.h>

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

} // namespace armtune::test
