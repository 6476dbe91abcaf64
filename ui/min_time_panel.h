#pragma once

#include "design_input.h"
#include "min_time_study.h"

#include <QWidget>

#include <vector>

class QCustomPlot;
class QCPGraph;
class QCPItemStraightLine;
class QDoubleSpinBox;
class QLabel;

namespace armtune::ui {

/// The minimum-time move of the current design (docs/method.md section 10): (1) the move time
/// against the torque limit u_max, on the linear model and refined on the nonlinear arm, with
/// a line at the limit shown; (2) that limit's torque sequence as steps with the +-u_max band
/// and u_ss. The limit is the design's --umax when its torque limit is on, else the panel's own
/// box. An unreachable setpoint says why in a message above the plots. Computed on the GUI
/// thread only while the panel can be seen (about 5-40 ms for the 24-limit curve).
class MinTimePanel : public QWidget {
    Q_OBJECT
public:
    explicit MinTimePanel(QWidget* parent = nullptr);

    /// The design changed: recompute now if shown, else when shown.
    void invalidate(const DesignInput& input);
    /// Whether the panel can be seen (its dock's visibilityChanged).
    void setShown(bool shown);

    /// The limit the torque plot shows, N m.
    double limit() const;
    /// The study at limit(), and the curve's rows (for tests).
    const MinTimeStudy& study() const { return m_study; }
    const std::vector<MinTimeLimitRow>& curve() const { return m_curve; }
    /// The message line: empty, or why the setpoint is unreachable / the refinement failed.
    QString message() const;
    QCustomPlot* plot() const { return m_plot; }
    QDoubleSpinBox* limitBox() const { return m_limit; }
    /// The milliseconds of the last recompute.
    double lastMilliseconds() const { return m_milliseconds; }

protected:
    void showEvent(QShowEvent* event) override;

private:
    void refresh();
    void drawCurve();
    void drawTorque();
    DesignInput m_input;
    bool m_haveInput = false;
    bool m_dirty = true;
    bool m_shown = true;
    MinTimeStudy m_study;
    std::vector<MinTimeLimitRow> m_curve;
    double m_milliseconds = 0.0;
    QCustomPlot* m_plot = nullptr;
    QCPGraph* m_time[2] = {};   ///< linear, nonlinear
    QCPGraph* m_torque[2] = {}; ///< linear, nonlinear
    QCPItemStraightLine* m_limitLine = nullptr;
    QCPItemStraightLine* m_band[3] = {}; ///< +u_max, -u_max, u_ss
    QDoubleSpinBox* m_limit = nullptr;
    QLabel* m_message = nullptr;
    QLabel* m_summary = nullptr;
};

} // namespace armtune::ui
