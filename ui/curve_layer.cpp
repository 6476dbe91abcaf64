#include "curve_layer.h"

#include <qcustomplot.h>

namespace armtune::ui {

CurveLayer::CurveLayer(QCustomPlot* plot) : m_plot(plot) {
    m_plot->addLayer("curves", m_plot->layer("main"), QCustomPlot::limAbove);
    m_layer = m_plot->layer("curves");
    m_layer->setMode(QCPLayer::lmBuffered);
    m_plot->setCurrentLayer(m_layer);
    QObject::connect(m_plot, &QCustomPlot::afterReplot, m_plot, [this] { m_drawn = scene(); });
}

void CurveLayer::replot() {
    if (!m_drawn.empty() && scene() == m_drawn) {
        m_layer->replot();
    } else {
        m_plot->replot(QCustomPlot::rpQueuedReplot);
    }
}

std::vector<double> CurveLayer::scene() const {
    std::vector<double> key{static_cast<double>(m_plot->width()),
                            static_cast<double>(m_plot->height())};
    for (const QCPAxisRect* rect : m_plot->axisRects()) {
        for (const QCPAxis* axis : rect->axes()) {
            key.push_back(axis->range().lower);
            key.push_back(axis->range().upper);
        }
    }
    return key;
}

} // namespace armtune::ui
