// The view of ResponsePlots: fitted to the curves on every new evaluation until the user
// pans or zooms it by hand (issue 11.2: a click that moves nothing keeps it automatic); then
// kept, with a "Reset view" button (and the double-click) to fit it again.

#include "response_plots.h"

#include <qcustomplot.h>

#include <QApplication>
#include <QPushButton>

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
    const double span =
        static_cast<double>(responseSamples(m_evaluation->input)) * m_evaluation->input.period;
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

} // namespace armtune::ui
