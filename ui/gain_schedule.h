#pragma once

#include "sweep.h"

#include <QWidget>

#include <functional>

class QCustomPlot;
class QCPGraph;
class QCPItemStraightLine;
class QCheckBox;
class QCPLegend;

namespace armtune::ui {

/// K1 and K2 of both controllers against the operating point theta_0, at the current design's
/// other parameters, with a line at the current theta_0, and circles where the design at a
/// point has warnings (ill-conditioned near a singular period, barely stable). A check box
/// makes each point's setpoint its theta_0 (a gain schedule, `sweep --schedule`). Computed only
/// while visible.
class GainSchedulePanel : public QWidget {
    Q_OBJECT
public:
    /// The rows for theta_0 over [-pi, pi]; the argument: theta_r = theta_0 at each point.
    using Source = std::function<std::vector<GainRow>(bool setpointFollows)>;
    explicit GainSchedulePanel(Source source, QWidget* parent = nullptr);

    /// The design changed: recompute now if shown, else when shown.
    void invalidate(double currentTheta0);
    /// Whether the panel can be seen (its dock's visibilityChanged: false while another tab
    /// of its dock area is in front, where isVisible() may still say true). A sweep of 181
    /// designs is computed only for a panel that can be seen.
    void setShown(bool shown);
    const std::vector<GainRow>& rows() const { return m_rows; }
    /// Whether each point's setpoint is its operating point (the check box).
    bool setpointFollows() const;
    QCustomPlot* plot() const { return m_plot; }

signals:
    void exportRequested();

protected:
    void showEvent(QShowEvent* event) override;

private:
    void refresh();
    Source m_source;
    std::vector<GainRow> m_rows;
    bool m_dirty = true;
    bool m_shown = true;
    double m_theta0 = 0.0;
    QCustomPlot* m_plot = nullptr;
    QCPGraph* m_graphs[2][2] = {}; ///< [gain][controller: deadbeat, lqr]
    QCPItemStraightLine* m_current[2] = {};
    QCPGraph* m_warned[2] = {}; ///< per gain: the points with warnings, both controllers
    QCheckBox* m_follows = nullptr;
    QCPLegend* m_legend = nullptr;
};

} // namespace armtune::ui
