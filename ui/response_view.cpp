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
