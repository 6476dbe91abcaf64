#pragma once

#include "robustness_evaluator.h"

#include <QWidget>

#include <array>
#include <memory>
#include <optional>
#include <vector>

class QCPColorMap;
class QCPColorScale;
class QCPGraph;
class QCPTextElement;
class QCustomPlot;
class QLabel;
class QMouseEvent;

namespace armtune::ui {

/// A cell of the map: its column (mass ratio) and row (second axis).
struct MapCell {
    int column = 0, row = 0;
    bool operator==(const MapCell& o) const { return column == o.column && row == o.row; }
};

/// The mismatch map of the deadbeat and of the LQR side by side: each cell coloured by its
/// settling time (one colour scale, "settling time (s)"), a cell whose response is unstable
/// hatched, one that is stable but never settles into the band grey, and the current real arm
/// marked with a cross. Hovering a cell reads it out; clicking one asks for the real arm
/// there (cellClicked()).
class RobustnessMap : public QWidget {
    Q_OBJECT
public:
    explicit RobustnessMap(QWidget* parent = nullptr);

    /// Shows the map of `result` (its request's grids and axis).
    void setResult(std::shared_ptr<const RobustnessResult> result);
    /// Marks the real arm: its mass ratio and its length ratio (or delay, in s).
    void setRealArm(double massRatio, double second);

    QCustomPlot* plot() const { return m_plot; }
    /// The result shown, or nullptr.
    const std::shared_ptr<const RobustnessResult>& result() const { return m_result; }
    /// The settling-time map of a controller (the deadbeat or the LQR).
    QCPColorMap* timeMap(Controller c) const { return m_time[index(c)]; }
    /// The map under it that shows the cells that are stable but never settle (value 0).
    QCPColorMap* statusMap(Controller c) const { return m_status[index(c)]; }
    QCPColorScale* colorScale() const { return m_scale; }
    /// The cross's two graphs of a controller (outline, then the mark), one point each.
    QCPGraph* cross(Controller c) const { return m_cross[index(c)][1]; }
    /// The row of a cell, or nullptr (no result, or the controller was not designed).
    const RobustnessRow* row(Controller c, MapCell cell) const;
    /// The cell of the map of `c` under a pixel of the plot, if any.
    std::optional<MapCell> cellAt(Controller c, const QPointF& pixel) const;
    /// The centre of a cell in the plot's pixels (for tests and clicks).
    QPointF cellCenter(Controller c, MapCell cell) const;
    /// The read-out of a cell: ratios (or delay), controller, stable, settling time, overshoot,
    /// peak torque.
    QString describe(Controller c, MapCell cell) const;
    /// The read-out shown under the maps.
    QString readout() const;

signals:
    /// A cell was clicked: its mass ratio and its length ratio (or delay in s).
    void cellClicked(double massRatio, double second);

private:
    static int index(Controller c) { return c == Controller::Lqr ? 1 : 0; }
    void build();
    void fill(int map);
    void hover(QMouseEvent* event);
    void release(QMouseEvent* event);
    std::optional<std::pair<int, MapCell>> hit(const QPointF& pixel) const;

    QCustomPlot* m_plot = nullptr;
    QLabel* m_readout = nullptr;
    std::array<QCPColorMap*, 2> m_time{}, m_status{};
    std::array<std::array<QCPGraph*, 2>, 2> m_cross{};
    std::array<QCPTextElement*, 2> m_titles{};
    QCPColorScale* m_scale = nullptr;
    std::shared_ptr<const RobustnessResult> m_result;
    /// Per controller, the row of each cell (column fastest), or nullptr.
    std::array<std::vector<const RobustnessRow*>, 2> m_cells;
    std::optional<std::pair<int, MapCell>> m_pressed;
};

} // namespace armtune::ui
