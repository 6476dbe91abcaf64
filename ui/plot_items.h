#pragma once

class QCPAxisRect;
class QCPItemStraightLine;
class QCPLegend;
class QCustomPlot;
class QPen;

/// @file
/// The pieces several plots build the same way: the legend row above the axis rects and a
/// straight line in one axis rect.

namespace armtune::ui {

/// A legend in a row of its own above the plot's axis rects (inside one it hid curves, issue
/// 11.7, and no corner is empty for every design): entries in one row, columns first, no
/// border, 8 pt, on the "legend" layer. The caller adds the entries.
QCPLegend* addLegendRow(QCustomPlot* plot);

/// A straight line in `rect`'s bottom and left axes, clipped to it, drawn with `pen`; the
/// caller sets its two points.
QCPItemStraightLine* addStraightLine(QCustomPlot* plot, QCPAxisRect* rect, const QPen& pen);

} // namespace armtune::ui
