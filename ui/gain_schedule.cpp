#include "gain_schedule.h"

#include "colors.h"
#include "plot_items.h"

#include <qcustomplot.h>

#include <QCheckBox>
#include <QHBoxLayout>
#include <QMetaObject>
#include <QPushButton>
#include <QVBoxLayout>

namespace armtune::ui {

GainSchedulePanel::GainSchedulePanel(Source source, QWidget* parent)
    : QWidget(parent), m_source(std::move(source)) {
    m_pool.setMaxThreadCount(1);
    m_plot = new QCustomPlot(this);
    m_plot->setObjectName("gainSchedulePlot");
    m_plot->setMinimumSize(300, 260);
    m_plot->plotLayout()->clear();
    const char* labels[2] = {"K1 (N m/rad)", "K2 (N m s/rad)"};
    auto* group = new QCPMarginGroup(m_plot);
    for (int g = 0; g < 2; ++g) {
        auto* rect = new QCPAxisRect(m_plot);
        m_plot->plotLayout()->addElement(g, 0, rect);
        rect->setMarginGroup(QCP::msLeft, group);
        rect->axis(QCPAxis::atLeft)->setLabel(QString::fromUtf8(labels[g]));
        rect->axis(QCPAxis::atBottom)
            ->setLabel(g == 1 ? tr("operating point θ0 (rad)") : QString());
        for (int c = 0; c < 2; ++c) {
            const Controller ctrl = c == 0 ? Controller::Deadbeat : Controller::Lqr;
            QCPGraph* graph =
                m_plot->addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
            graph->setPen(QPen(controllerColor(ctrl), 1.6));
            graph->setName(controllerName(ctrl));
            m_graphs[g][c] = graph;
        }
        // Points whose design has warnings: hollow circles over both controllers' curves.
        QCPGraph* warned =
            m_plot->addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
        warned->setLineStyle(QCPGraph::lsNone);
        warned->setScatterStyle(
            QCPScatterStyle(QCPScatterStyle::ssCircle, colors::warning(), Qt::NoBrush, 7));
        warned->setName(tr("design has warnings"));
        warned->removeFromLegend();
        m_warned[g] = warned;
        m_current[g] = addStraightLine(m_plot, rect, QPen(colors::reference(), 1.0, Qt::DashLine));
    }
    // The legend in a row above the plots, where it covers no gain (issue 11.7).
    QCPLegend* legend = addLegendRow(m_plot);
    for (int c = 0; c < 2; ++c) {
        m_graphs[0][c]->addToLegend(legend);
    }
    legend->setWrap(2); // the warnings' entry, when shown, on a second row
    m_legend = legend;
    m_plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    m_plot->setPlottingHint(QCP::phFastPolylines, true);
    auto* exportButton = new QPushButton(tr("Export the table…"), this);
    exportButton->setToolTip(tr("Both controllers' gains over θ0 as CSV or JSON"));
    connect(exportButton, &QPushButton::clicked, this, &GainSchedulePanel::exportRequested);
    m_follows = new QCheckBox(tr("Setpoint θr = θ0 at each point"), this);
    m_follows->setObjectName("scheduleSetpointFollows");
    m_follows->setToolTip(tr("On: each point's design holds the arm where it is linearized (a "
                             "gain schedule, as armtune-cli sweep --schedule). Off: every point "
                             "keeps the design's setpoint θr."));
    connect(m_follows, &QCheckBox::toggled, this, [this] {
        m_dirty = true;
        if (m_shown && isVisible()) {
            refresh();
        }
    });
    auto* row = new QHBoxLayout;
    row->addWidget(exportButton);
    row->addWidget(m_follows);
    row->addStretch(1);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addWidget(m_plot, 1);
    layout->addLayout(row);
}

GainSchedulePanel::~GainSchedulePanel() { m_pool.waitForDone(); }

bool GainSchedulePanel::setpointFollows() const { return m_follows->isChecked(); }

void GainSchedulePanel::invalidate(const DesignInput& input, double currentTheta0) {
    m_input = input;
    m_theta0 = currentTheta0;
    m_dirty = true;
    if (m_shown && isVisible()) {
        refresh();
    }
}

void GainSchedulePanel::setShown(bool shown) {
    m_shown = shown;
    if (shown && m_dirty) {
        refresh();
    }
}

void GainSchedulePanel::showEvent(QShowEvent* event) {
    QWidget::showEvent(event);
    if (m_dirty) {
        refresh();
    }
}

void GainSchedulePanel::refresh() {
    m_dirty = false;
    if (m_running) {
        m_pending = true; // computed when the running sweep ends, with the newest input
        return;
    }
    m_running = true;
    ++m_computations;
    const std::uint64_t generation = ++m_generation;
    m_pool.start(
        [this, source = m_source, input = m_input, follows = m_follows->isChecked(), generation] {
            std::vector<GainRow> rows;
            try {
                rows = source(input, follows);
            } catch (const std::exception&) {
                // A valid input (the evaluator's last good one) does not fail; nothing to draw.
            }
            m_mailbox.post([this, rows = std::move(rows), input, generation]() mutable {
                finished(std::move(rows), std::move(input), generation);
            });
        });
}

void GainSchedulePanel::finished(std::vector<GainRow> rows, DesignInput input,
                                 std::uint64_t generation) {
    m_running = false;
    if (m_pending) {
        // The newest input, now if the panel is still seen, else when it is shown again.
        m_pending = false;
        m_dirty = true;
        if (m_shown && isVisible()) {
            refresh();
        }
        return;
    }
    if (generation != m_generation) {
        return;
    }
    m_rows = std::move(rows);
    m_shownInput = std::move(input);
    draw();
}

void GainSchedulePanel::draw() {
    for (int g = 0; g < 2; ++g) {
        QVector<double> wx, wy;
        for (const GainRow& r : m_rows) {
            if (!r.warnings.empty()) {
                for (int c = 0; c < 2; ++c) {
                    if (c == 0 ? r.deadbeatOk : r.lqrOk) {
                        wx << r.theta0;
                        wy << (c == 0 ? r.deadbeatK(g) : r.lqrK(g));
                    }
                }
            }
        }
        m_warned[g]->setData(wx, wy);
        if (g == 0) { // in the legend only while there is such a point
            if (wx.isEmpty()) {
                m_warned[0]->removeFromLegend(m_legend);
            } else if (!m_legend->hasItemWithPlottable(m_warned[0])) {
                m_warned[0]->addToLegend(m_legend);
            }
        }
        for (int c = 0; c < 2; ++c) {
            QVector<double> x, y;
            for (const GainRow& r : m_rows) {
                const bool ok = c == 0 ? r.deadbeatOk : r.lqrOk;
                if (ok) {
                    x << r.theta0;
                    y << (c == 0 ? r.deadbeatK(g) : r.lqrK(g));
                }
            }
            m_graphs[g][c]->setData(x, y, true);
        }
        m_current[g]->point1->setCoords(m_theta0, 0);
        m_current[g]->point2->setCoords(m_theta0, 1);
        m_plot->axisRect(g)->axis(QCPAxis::atBottom)->setRange(-3.2, 3.2);
        bool found = false;
        QCPRange all;
        for (int c = 0; c < 2; ++c) {
            bool f = false;
            const QCPRange r = m_graphs[g][c]->getValueRange(f);
            if (f) {
                all = found ? QCPRange(std::min(all.lower, r.lower), std::max(all.upper, r.upper))
                            : r;
                found = true;
            }
        }
        if (found) {
            const double pad = std::max(0.06 * all.size(), 1e-9);
            m_plot->axisRect(g)->axis(QCPAxis::atLeft)->setRange(all.lower - pad, all.upper + pad);
        }
    }
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

} // namespace armtune::ui
