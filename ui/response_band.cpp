// The Monte Carlo band of ResponsePlots: the envelope of theta over the drawn arms whose
// response held, filled light behind each controller's theta curve; the legend counts the
// unstable ones.

#include "response_plots.h"

#include "colors.h"

#include <qcustomplot.h>

#include <algorithm>

namespace armtune::ui {

namespace {
constexpr Controller kBandControllers[2] = {Controller::Deadbeat, Controller::Lqr};
} // namespace

void ResponsePlots::buildBand() {
    QCPAxisRect* rect = m_rects[static_cast<int>(Quantity::Angle)];
    for (int c = 0; c < 2; ++c) {
        QColor fill = controllerColor(kBandControllers[c]);
        fill.setAlpha(55);
        for (int edge = 0; edge < 2; ++edge) {
            QCPGraph* g =
                m_plot->addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
            g->setPen(Qt::NoPen);
            g->setAdaptiveSampling(false);
            g->removeFromLegend();
            g->setLayer("main"); // under the curves' layer
            g->setVisible(false);
            m_band[c][edge] = g;
        }
        m_band[c][1]->setBrush(fill);
        // Without antialiasing: the raster engine's antialiased fill of the band's polygon (a
        // few thousand vertices) took 45 ms a replot, 8 times the rest of the plots together.
        m_band[c][1]->setAntialiasedFill(false);
        m_band[c][1]->setChannelFillGraph(m_band[c][0]);
    }
}

void ResponsePlots::setBand(std::shared_ptr<const RobustnessBand> band) {
    m_bandData = std::move(band);
    updateVisibility();
    refreshData();
    replot();
}

void ResponsePlots::refreshBand() {
    const auto cols = static_cast<std::size_t>(std::max(columns(), 1));
    for (int c = 0; c < 2; ++c) {
        const Controller ctrl = kBandControllers[c];
        const ControllerBand* b =
            m_bandData && m_bandData->of(ctrl) ? &*m_bandData->of(ctrl) : nullptr;
        const bool shown = b && graph(Quantity::Angle, ctrl, m_bandData->plant)->visible();
        for (QCPGraph* g : m_band[c]) {
            g->setVisible(shown);
            g->data()->clear();
        }
        if (!shown) {
            continue;
        }
        const bool fine = !m_bandData->fineTime.empty();
        const std::vector<double>& t = fine ? m_bandData->fineTime : m_bandData->time;
        const std::vector<double>& lo = fine ? b->fineMin : b->angleMin;
        const std::vector<double>& hi = fine ? b->fineMax : b->angleMax;
        const std::size_t n = std::min({t.size(), lo.size(), hi.size()});
        // At most a few points a pixel column: each bucket keeps its least and greatest.
        const std::size_t step = std::max<std::size_t>(1, n / (2 * cols));
        // A diverging arm reaches 1e4 rad: its edge is cut a plot height beyond the view, so
        // that the fill polygon stays within what the painter rasterizes.
        const QCPRange view =
            m_rects[static_cast<int>(Quantity::Angle)]->axis(QCPAxis::atLeft)->range();
        auto cut = [&view](double y) {
            return std::clamp(y, view.lower - view.size(), view.upper + view.size());
        };
        QVector<double> x, ylo, yhi;
        for (std::size_t i = 0; i < n; i += step) {
            const std::size_t end = std::min(n, i + step);
            x << t[i];
            ylo << cut(*std::min_element(lo.begin() + static_cast<std::ptrdiff_t>(i),
                                         lo.begin() + static_cast<std::ptrdiff_t>(end)));
            yhi << cut(*std::max_element(hi.begin() + static_cast<std::ptrdiff_t>(i),
                                         hi.begin() + static_cast<std::ptrdiff_t>(end)));
        }
        m_band[c][0]->setData(x, ylo, true);
        m_band[c][1]->setData(x, yhi, true);
    }
}

void ResponsePlots::addBandToLegend() {
    if (!m_bandData) {
        return;
    }
    for (int c = 0; c < 2; ++c) {
        const Controller ctrl = kBandControllers[c];
        if (m_bandData->of(ctrl) && m_visible[static_cast<std::size_t>(ctrl)]) {
            // The unstable arms are left out (robustness_band.h); the Robustness tab's summary
            // gives the fraction stable. The counts made the entry too wide for the plot at
            // 1280 x 720.
            const QString name = tr("stable arms of %1, ±%2 % (%3)")
                                     .arg(m_bandData->arms)
                                     .arg(100.0 * m_bandData->spread, 0, 'g', 3)
                                     .arg(plantName(m_bandData->plant));
            m_band[c][1]->setName(name);
            m_band[c][1]->addToLegend(m_legend);
            return; // one entry says it for both
        }
    }
}

} // namespace armtune::ui
