// The view of ResponsePlots: fitted to the curves on every new evaluation until the user
// pans or zooms it by hand (issue 11.2: a click that moves nothing keeps it automatic); then
// kept, with a "Reset view" button (and the double-click) to fit it again.

#include "response_plots.h"

#include <qcustomplot.h>

#include <QApplication>
#include <QPushButton>

#include <algorithm>
#include <cmath>

namespace armtune::ui {

void ResponsePlots::connectViewInteractions() {
    connect(m_plot, &QCustomPlot::mousePress, this,
            [this](QMouseEvent* e) { m_pressedAt = e->pos(); });
    connect(m_plot, &QCustomPlot::mouseMove, this, [this](QMouseEvent* e) {
        // A drag pans once it has moved as far as a drag must (QCustomPlot pans from the
        // first pixel, so a click's jitter below that is put back by the next fit).
        if ((e->buttons() & Qt::LeftButton) && m_pressedAt &&
            (e->pos() - *m_pressedAt).manhattanLength() >= QApplication::startDragDistance()) {
            setManualView(true);
        }
    });
    connect(m_plot, &QCustomPlot::mouseRelease, this, [this](QMouseEvent*) {
        m_pressedAt.reset();
        if (!m_userZoomed) {
            fitView(false); // undo a pan of a pixel or two
            refreshData();
            replot();
        }
    });
    connect(m_plot, &QCustomPlot::mouseWheel, this, [this](QWheelEvent*) { setManualView(true); });
    connect(m_plot, &QCustomPlot::mouseDoubleClick, this, [this](QMouseEvent*) { resetView(); });
    // Pans and zooms stay within the simulated span (issue 11.5): there is nothing before 0.
    QCPAxis* time = m_rects[0]->axis(QCPAxis::atBottom);
    connect(time, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), this,
            [this, time](const QCPRange& range) {
                const QCPRange clamped = withinSpan(range);
                if (clamped != range) {
                    time->setRange(clamped); // the other plots follow
                }
            });
}

QCPRange ResponsePlots::withinSpan(const QCPRange& range) const {
    if (!m_evaluation) {
        return range;
    }
    const double span = simulatedSpan(m_evaluation->input);
    if (!(span > 0.0) || range.size() >= span) {
        return QCPRange(0.0, std::max(span, 1e-9));
    }
    if (range.lower < 0.0) {
        return QCPRange(0.0, range.size());
    }
    if (range.upper > span) {
        return QCPRange(span - range.size(), span);
    }
    return range;
}

void ResponsePlots::setManualView(bool manual) {
    m_userZoomed = manual;
    m_resetButton->setVisible(manual);
}

void ResponsePlots::resetView() {
    fitView(false);
    refreshData();
    replot();
}

void ResponsePlots::fitView(bool keepIfClose) {
    setManualView(false);
    if (!m_evaluation) {
        return;
    }
    // The simulated span, not the time a response reached: one that diverged stops early.
    {
        const QSignalBlocker noResample(m_rects[0]->axis(QCPAxis::atBottom));
        const QCPRange whole = withinSpan(QCPRange(0.0, INFINITY));
        for (int q = 0; q < 3; ++q) {
            m_rects[q]->axis(QCPAxis::atBottom)->setRange(whole);
        }
    }
    // The value ranges from the full traces (the drawn points are thinned to the pixels).
    // A diverged response (drawn up to where it stopped) ranges the axes only when no shown
    // response completed: its last values would flatten every other curve.
    bool anyCompleted = pinsCompleted();
    for (Controller c : kControllers) {
        for (Plant p : kPlants) {
            anyCompleted = anyCompleted || shownCompleted(c, p);
        }
    }
    for (int q = 0; q < 3; ++q) {
        double lo = INFINITY, hi = -INFINITY;
        auto widen = [&lo, &hi](const std::vector<double>& y) {
            for (const double v : y) {
                if (std::isfinite(v)) {
                    lo = std::min(lo, v);
                    hi = std::max(hi, v);
                }
            }
        };
        for (Controller c : kControllers) {
            for (Plant p : kPlants) {
                if (!graph(static_cast<Quantity>(q), c, p)->visible() ||
                    (anyCompleted && !shownCompleted(c, p))) {
                    continue;
                }
                const SimulationResult& s = *m_evaluation->response(c, p).result.value;
                widen(responseCurve(static_cast<Quantity>(q), s).second);
                if (q == 0) {
                    widen(s.measuredAngle); // empty for an ideal sensor
                }
            }
        }
        widenByPins(q, !anyCompleted, lo, hi);
        if (q == 0) {
            lo = std::min(lo, m_evaluation->input.setpoint);
            hi = std::max(hi, m_evaluation->input.setpoint);
        }
        if (q == static_cast<int>(Quantity::Torque)) {
            for (const double u : m_grid.torque) { // the disturbance torque
                lo = std::min(lo, u);
                hi = std::max(hi, u);
            }
            // The +-u_max lines, when a shown torque comes within half of the limit.
            const double uMax = m_evaluation->input.simulation.maxTorque;
            if (m_limitLines[0]->visible() && std::isfinite(lo) &&
                std::max(hi, -lo) >= 0.5 * uMax) {
                lo = std::min(lo, -uMax);
                hi = std::max(hi, uMax);
            }
            // The +-peak torque bound likewise: a curve near it shows how near.
            const QCPItemStraightLine* peak = m_requirementLines.peakTorque[0];
            const double bound = peak->point1->coords().y();
            if (peak->visible() && std::isfinite(lo) && std::max(hi, -lo) >= 0.5 * bound) {
                lo = std::min(lo, -bound);
                hi = std::max(hi, bound);
            }
        }
        if (!std::isfinite(lo) || !std::isfinite(hi)) {
            lo = -1.0;
            hi = 1.0;
        }
        const auto [from, to] = paddedRange(lo, hi);
        QCPAxis* axis = m_rects[q]->axis(QCPAxis::atLeft);
        // A range that still holds the curves, and not much more, is kept: a drag then
        // neither jitters the axes nor redraws them.
        const QCPRange now = axis->range();
        if (keepIfClose && now.lower <= lo && now.upper >= hi && now.size() <= 1.5 * (to - from)) {
            continue;
        }
        const QSignalBlocker noResample(axis);
        axis->setRange(from, to);
    }
}

bool ResponsePlots::shownCompleted(Controller c, Plant p) const {
    const Response& r = m_evaluation->response(c, p);
    return graph(Quantity::Angle, c, p)->visible() && r.result.ok() &&
           r.result.value->status == SimulationStatus::Completed;
}

} // namespace armtune::ui
