#include "min_time_panel.h"

#include "colors.h"
#include "plot_items.h"

#include <qcustomplot.h>

#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QHBoxLayout>
#include <QLabel>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

// The panel calls core's min-time solver itself (as loop_response does the loop gain): a
// study is a few milliseconds and needs nothing of the evaluator's published evaluation.

namespace armtune::ui {

namespace {

/// The limits of the curve: from just above the holding torque (below it nothing is
/// reachable) to where the move takes the deadbeat's two samples, log-spaced.
constexpr int kCurvePoints = 24;

GridSpec curveLimits(const DesignInput& in) {
    const MinTimeProblem p = minTimeProblem(in, 1e6);
    const double hold = std::max(
        {std::abs(p.holdingTorque),
         std::abs(p.model.u0 + p.model.C1 / p.model.C2 * (p.setpoint - p.model.theta0)), 1e-6});
    double top = 10.0 * hold;
    std::vector<double> u;
    if (solveFixedHorizon(p, minTimeStart(in), 2, u)) {
        top = 1.2 * std::max(std::abs(u[0]), std::abs(u[1]));
    }
    return {hold * 1.01, std::max(top, hold * 1.5), kCurvePoints};
}

} // namespace

MinTimePanel::MinTimePanel(QWidget* parent) : QWidget(parent) {
    m_plot = new QCustomPlot(this);
    m_plot->setObjectName("minTimePlot");
    m_plot->setMinimumSize(200, 300);
    m_plot->plotLayout()->clear();
    auto* group = new QCPMarginGroup(m_plot);
    auto* curveRect = new QCPAxisRect(m_plot);
    auto* torqueRect = new QCPAxisRect(m_plot);
    m_plot->plotLayout()->addElement(0, 0, curveRect);
    m_plot->plotLayout()->addElement(1, 0, torqueRect);
    for (QCPAxisRect* r : {curveRect, torqueRect}) {
        r->setMarginGroup(QCP::msLeft, group);
    }
    curveRect->axis(QCPAxis::atLeft)->setLabel(tr("move time (s)"));
    curveRect->axis(QCPAxis::atBottom)->setLabel(tr("torque limit u_max (N m)"));
    curveRect->axis(QCPAxis::atBottom)->setScaleType(QCPAxis::stLogarithmic);
    curveRect->axis(QCPAxis::atBottom)->setTicker(QSharedPointer<QCPAxisTickerLog>::create());
    torqueRect->axis(QCPAxis::atLeft)->setLabel(tr("u (N m)"));
    torqueRect->axis(QCPAxis::atBottom)->setLabel(tr("t (s)"));
    const QColor colors[2] = {QColor(0, 90, 200), QColor(200, 110, 0)};
    const QString names[2] = {tr("linear model"), tr("nonlinear arm")};
    for (int i = 0; i < 2; ++i) {
        m_time[i] =
            m_plot->addGraph(curveRect->axis(QCPAxis::atBottom), curveRect->axis(QCPAxis::atLeft));
        m_time[i]->setPen(QPen(colors[i], i == 0 ? 3.2 : 1.4)); // linear wide, beneath
        m_time[i]->setLineStyle(QCPGraph::lsStepLeft);
        m_time[i]->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, i == 0 ? 6 : 3));
        m_time[i]->setName(names[i]);
        m_torque[i] = m_plot->addGraph(torqueRect->axis(QCPAxis::atBottom),
                                       torqueRect->axis(QCPAxis::atLeft));
        m_torque[i]->setPen(QPen(colors[i], i == 0 ? 3.2 : 1.4));
        m_torque[i]->setLineStyle(QCPGraph::lsStepLeft);
        m_torque[i]->setName(names[i]);
        m_torque[i]->removeFromLegend();
    }
    m_limitLine =
        addStraightLine(m_plot, curveRect, QPen(colors::torqueLimit(), 1.0, Qt::DashLine));
    m_band[0] = addStraightLine(m_plot, torqueRect, QPen(colors::torqueLimit(), 1.2, Qt::DashLine));
    m_band[1] = addStraightLine(m_plot, torqueRect, QPen(colors::torqueLimit(), 1.2, Qt::DashLine));
    m_band[2] = addStraightLine(m_plot, torqueRect, QPen(colors::reference(), 1.0, Qt::DotLine));
    QCPLegend* legend = addLegendRow(m_plot);
    for (QCPGraph* g : m_time) {
        g->addToLegend(legend);
    }
    m_plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);

    m_limit = new QDoubleSpinBox(this);
    m_limit->setObjectName("minTimeLimit");
    m_limit->setDecimals(4);
    m_limit->setRange(1e-4, 1e4);
    m_limit->setSingleStep(0.01);
    m_limit->setValue(0.1);
    m_limit->setSuffix(tr(" N m"));
    m_limit->setToolTip(tr("The torque limit of the torque plot. Follows the design's u_max "
                           "while its torque limit is on."));
    connect(m_limit, &QDoubleSpinBox::valueChanged, this, [this] {
        if (m_input.simulation.limitTorque) {
            return; // the design's limit rules; the box only shows it
        }
        m_dirty = true;
        if (m_shown && isVisible()) {
            refresh();
        }
    });
    m_message = new QLabel(this);
    m_message->setObjectName("minTimeMessage");
    m_message->setWordWrap(true);
    m_message->setTextFormat(Qt::PlainText);
    m_message->setStyleSheet(colors::textStyle(colors::error()));
    m_message->hide();
    m_summary = new QLabel(this);
    m_summary->setObjectName("minTimeSummary");
    m_summary->setTextFormat(Qt::PlainText);
    m_summary->setWordWrap(true); // no minimum width of its own: the right column stays narrow
    m_summary->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    auto* row = new QHBoxLayout;
    row->addWidget(new QLabel(tr("u_max"), this));
    row->addWidget(m_limit);
    row->addWidget(m_summary, 1);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addLayout(row);
    layout->addWidget(m_message);
    layout->addWidget(m_plot, 1);
}

double MinTimePanel::limit() const {
    return m_input.simulation.limitTorque ? m_input.simulation.maxTorque : m_limit->value();
}

QString MinTimePanel::message() const {
    return m_message->isHidden() ? QString() : m_message->text();
}

void MinTimePanel::invalidate(const DesignInput& input) {
    m_input = input;
    m_haveInput = true;
    if (input.simulation.limitTorque) {
        const QSignalBlocker block(m_limit);
        m_limit->setValue(input.simulation.maxTorque);
    }
    m_limit->setEnabled(!input.simulation.limitTorque);
    m_dirty = true;
    if (m_shown && isVisible()) {
        refresh();
    }
}

void MinTimePanel::setShown(bool shown) {
    m_shown = shown;
    if (shown && m_dirty && isVisible()) {
        refresh();
    }
}

void MinTimePanel::showEvent(QShowEvent* event) {
    QWidget::showEvent(event);
    if (m_dirty && m_shown) {
        refresh();
    }
}

void MinTimePanel::refresh() {
    if (!m_haveInput) {
        return;
    }
    m_dirty = false;
    QElapsedTimer timer;
    timer.start();
    QString problem;
    m_study = {};
    m_curve.clear();
    try {
        m_study = studyMinTime(m_input, limit());
        m_curve = minTimeLimitSweep(m_input, curveLimits(m_input));
    } catch (const std::exception& e) { // an input the design refuses: said, never thrown on
        problem = QString::fromStdString(e.what());
    }
    if (problem.isEmpty() && !m_study.linear) {
        problem = tr("Unreachable: %1").arg(QString::fromStdString(m_study.error));
    } else if (problem.isEmpty() && m_study.nonlinear && !m_study.nonlinear->converged) {
        problem = QString::fromStdString(m_study.nonlinear->message);
    }
    m_message->setText(problem);
    m_message->setVisible(!problem.isEmpty());
    if (m_study.linear) {
        const MinTimeSequence& l = *m_study.linear;
        QString text = tr("linear: N = %1 (%2 s)").arg(l.samples).arg(l.time, 0, 'g', 4);
        if (m_study.nonlinear && m_study.nonlinear->converged) {
            text += tr(", nonlinear: N = %1 (%2 s, %3 iterations)")
                        .arg(m_study.nonlinear->samples)
                        .arg(m_study.nonlinear->time, 0, 'g', 4)
                        .arg(m_study.nonlinear->iterations);
        }
        m_summary->setText(text);
    } else {
        m_summary->setText(tr("unreachable"));
    }
    drawCurve();
    drawTorque();
    m_plot->replot(QCustomPlot::rpQueuedReplot);
    m_milliseconds = timer.nsecsElapsed() / 1e6;
}

void MinTimePanel::drawCurve() {
    QVector<double> x[2], y[2];
    for (const MinTimeLimitRow& r : m_curve) {
        if (r.reachable) {
            x[0] << r.umax;
            y[0] << r.time;
        }
        if (r.nonlinearTime) {
            x[1] << r.umax;
            y[1] << *r.nonlinearTime;
        }
    }
    for (int i = 0; i < 2; ++i) {
        m_time[i]->setData(x[i], y[i], true);
    }
    QCPAxisRect* rect = m_plot->axisRect(0);
    if (!m_curve.empty()) {
        rect->axis(QCPAxis::atBottom)
            ->setRange(m_curve.front().umax * 0.95, m_curve.back().umax * 1.05);
    }
    bool found = false;
    const QCPRange r = m_time[0]->getValueRange(found);
    double top = found ? r.upper : 1.0;
    bool f2 = false;
    const QCPRange r2 = m_time[1]->getValueRange(f2);
    top = f2 ? std::max(top, r2.upper) : top;
    rect->axis(QCPAxis::atLeft)->setRange(0.0, top * 1.1 + m_input.period * 0.2);
    m_limitLine->point1->setCoords(limit(), 0);
    m_limitLine->point2->setCoords(limit(), 1);
}

void MinTimePanel::drawTorque() {
    const double T = m_input.period;
    int longest = 0;
    for (int i = 0; i < 2; ++i) {
        const std::vector<double>* u = nullptr;
        if (i == 0 && m_study.linear) {
            u = &m_study.linear->torque;
        } else if (i == 1 && m_study.nonlinear && m_study.nonlinear->converged) {
            u = &m_study.nonlinear->torque;
        }
        QVector<double> x, y;
        if (u && !u->empty()) {
            for (std::size_t k = 0; k < u->size(); ++k) {
                x << k * T;
                y << (*u)[k];
            }
            x << u->size() * T; // the last step's end
            y << u->back();
            longest = std::max(longest, static_cast<int>(u->size()));
        }
        m_torque[i]->setData(x, y, true);
    }
    const double umax = limit();
    const double levels[3] = {umax, -umax, m_study.holdingTorque};
    for (int i = 0; i < 3; ++i) {
        m_band[i]->point1->setCoords(0, levels[i]);
        m_band[i]->point2->setCoords(1, levels[i]);
    }
    QCPAxisRect* rect = m_plot->axisRect(1);
    rect->axis(QCPAxis::atBottom)->setRange(0.0, std::max(longest, 2) * T * 1.05);
    rect->axis(QCPAxis::atLeft)->setRange(-umax * 1.15, umax * 1.15);
}

} // namespace armtune::ui
