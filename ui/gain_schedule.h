#pragma once

#include "sweep.h"

#include "design_input.h"

#include "mailbox.h"

#include <QThreadPool>
#include <QWidget>

#include <cstdint>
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
/// while visible, on a worker thread, one sweep at a time: a change while one runs waits for
/// it (a sweep does not stop on the way; it takes milliseconds) and only the newest change is
/// computed then, so a burst of changes computes at most two sweeps and shows the last.
class GainSchedulePanel : public QWidget {
    Q_OBJECT
public:
    /// The rows of `input` for theta_0 over [-pi, pi]; the second argument: theta_r = theta_0
    /// at each point. Called on the worker thread: it must use nothing but its arguments.
    using Source =
        std::function<std::vector<GainRow>(const DesignInput& input, bool setpointFollows)>;
    explicit GainSchedulePanel(Source source, QWidget* parent = nullptr);
    ~GainSchedulePanel() override;

    /// The design changed to `input` (whose operating point is `currentTheta0`): recompute
    /// now if shown, else when shown.
    void invalidate(const DesignInput& input, double currentTheta0);
    /// Whether the panel can be seen (its dock's visibilityChanged: false while another tab
    /// of its dock area is in front, where isVisible() may still say true). A sweep of 181
    /// designs is computed only for a panel that can be seen.
    void setShown(bool shown);
    const std::vector<GainRow>& rows() const { return m_rows; }
    /// Whether each point's setpoint is its operating point (the check box).
    bool setpointFollows() const;
    QCustomPlot* plot() const { return m_plot; }
    /// True while a sweep runs or waits.
    bool isBusy() const { return m_running; }
    /// How many sweeps ran (for the burst test).
    int computations() const { return m_computations; }
    /// The input of the rows shown.
    const DesignInput& shownInput() const { return m_shownInput; }

signals:
    void exportRequested();

protected:
    void showEvent(QShowEvent* event) override;

private:
    void refresh();
    void finished(std::vector<GainRow> rows, DesignInput input, std::uint64_t generation);
    void draw();
    Source m_source;
    DesignInput m_input;
    DesignInput m_shownInput;
    std::vector<GainRow> m_rows;
    Mailbox m_mailbox; // before the pool, which waits for the workers first
    QThreadPool m_pool;
    std::uint64_t m_generation = 0; ///< of the sweep started last
    bool m_running = false;
    bool m_pending = false; ///< a change came while a sweep ran
    int m_computations = 0;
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
