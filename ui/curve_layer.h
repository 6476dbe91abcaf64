#pragma once

#include <vector>

class QCPLayer;
class QCustomPlot;

namespace armtune::ui {

/// A buffered layer "curves" above "main" of a plot, for what changes with every evaluation
/// (curves and their markers), and the replot that redraws that layer alone when nothing else
/// changed: the plot's size and every axis range as they were at the last full replot (the
/// axes, grids and guides below depend on nothing else).
class CurveLayer {
public:
    /// Adds the layer and makes it the plot's current layer: plottables and items created from
    /// now on are drawn on it.
    explicit CurveLayer(QCustomPlot* plot);

    QCPLayer* layer() const { return m_layer; }

    /// Redraws the curve layer alone when the scene is the one last drawn in full; queues a
    /// full replot otherwise.
    void replot();
    /// Makes the next replot() a full one: for a change beneath the curve layer (a curve added
    /// on "main") that no axis range or size shows.
    void invalidate() { m_drawn.clear(); }

private:
    std::vector<double> scene() const;

    QCustomPlot* m_plot = nullptr;
    QCPLayer* m_layer = nullptr;
    std::vector<double> m_drawn; ///< scene() at the last full replot
};

} // namespace armtune::ui
