#include "pole_plot.h"
#include "arm_model.h"

#include "colors.h"
#include "format.h"

#include "number_format.h"

#include <qcustomplot.h>

#include <QToolTip>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace armtune::ui {

PolePlot::PolePlot(QWidget* parent) : QWidget(parent) {
    m_plot = new QCustomPlot(this);
    m_plot->setObjectName("polePlot");
    m_plot->setMinimumSize(160, 160); // under the gains at 1280 x 720
    m_plot->installEventFilter(this); // the pointer leaving clears the read-out
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_plot);
    // A tool tip at the pointer: the dock is small, and a read-out line would cost it height.
    connect(m_plot, &QCustomPlot::mouseMove, this, [this](QMouseEvent* e) {
        m_hover = e->pos();
        showReadout();
    });

    auto* circle = new QCPCurve(m_plot->xAxis, m_plot->yAxis);
    QVector<QCPCurveData> pts;
    for (int i = 0; i <= 360; ++i) {
        const double a = i * kPi / 180.0;
        pts.append(QCPCurveData(i, std::cos(a), std::sin(a)));
    }
    circle->data()->set(pts, true);
    circle->setPen(QPen(colors::guide(), 1.0));
    circle->setName(tr("unit circle"));
    circle->removeFromLegend();

    auto poles = [this](Controller c, QCPScatterStyle::ScatterShape shape) {
        QCPGraph* g = m_plot->addGraph();
        g->setLineStyle(QCPGraph::lsNone);
        g->setScatterStyle(QCPScatterStyle(shape, controllerColor(c), 11));
        g->setPen(QPen(controllerColor(c), 2.0));
        g->setName(controllerShortName(c)); // the dock is narrow at 1280 px
        return g;
    };
    m_deadbeat = poles(Controller::Deadbeat, QCPScatterStyle::ssCross);
    m_lqr = poles(Controller::Lqr, QCPScatterStyle::ssCircle);
    m_plot->xAxis->setLabel(tr("Re z"));
    m_plot->yAxis->setLabel(tr("Im z"));
    m_plot->xAxis->setRange(-1.3, 1.3);
    m_plot->yAxis->setRange(-1.3, 1.3);
    m_plot->legend->setVisible(true);
    m_plot->legend->setFont(QFont(font().family(), 8));
    m_plot->legend->setBrush(colors::legendBackground());
    m_plot->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignLeft | Qt::AlignTop);
    m_plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    // Equal scales need the final axis-rect size, known only once the layout is done.
    connect(m_plot, &QCustomPlot::afterLayout, this, &PolePlot::keepAspect);
    connect(m_plot, &QCustomPlot::mouseDoubleClick, this, [this](QMouseEvent*) {
        m_fitted = true;
        keepAspect();
        m_plot->replot(QCustomPlot::rpQueuedReplot);
    });
    connect(m_plot, &QCustomPlot::mouseWheel, this, [this](QWheelEvent*) { m_fitted = false; });
    connect(m_plot, &QCustomPlot::mouseMove, this, [this](QMouseEvent* event) {
        if (event->buttons() != Qt::NoButton) {
            m_fitted = false; // a drag pans
        }
    });
}

void PolePlot::setEvaluation(const Evaluation& e) {
    auto fill = [](QCPGraph* g, const std::array<std::complex<double>, 2>* poles) {
        QVector<double> x, y;
        if (poles) {
            for (const auto& z : *poles) {
                x << z.real();
                y << z.imag();
            }
        }
        g->setData(x, y);
    };
    fill(m_deadbeat, e.design.deadbeat.ok() ? &e.design.deadbeat.value->poles : nullptr);
    fill(m_lqr, e.design.lqr.ok() ? &e.design.lqr.value->poles : nullptr);
    m_shown.clear();
    for (const Controller c : {Controller::Deadbeat, Controller::Lqr}) {
        const auto* poles =
            c == Controller::Deadbeat
                ? (e.design.deadbeat.ok() ? &e.design.deadbeat.value->poles : nullptr)
                : (e.design.lqr.ok() ? &e.design.lqr.value->poles : nullptr);
        const double accuracy =
            c == Controller::Deadbeat
                ? (e.diagnostics.deadbeat ? e.diagnostics.deadbeat->poleAccuracy : 0.0)
                : (e.diagnostics.lqr ? e.diagnostics.lqr->poleAccuracy : 0.0);
        const auto texts =
            poles ? formatPolePair(*poles, accuracy, 6) : std::array<std::string, 2>{};
        for (int i = 0; poles && i < 2; ++i) {
            const auto k = static_cast<std::size_t>(i);
            m_shown.push_back(ShownPole{c, i + 1, (*poles)[k], QString::fromStdString(texts[k])});
        }
    }
    showReadout(); // the new values where the pointer is
    keepAspect();
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

QVector<QPointF> PolePlot::poles(Controller c) const {
    const QCPGraph* g = c == Controller::Deadbeat ? m_deadbeat : m_lqr;
    QVector<QPointF> out;
    for (auto it = g->data()->constBegin(); it != g->data()->constEnd(); ++it) {
        out << QPointF(it->key, it->value);
    }
    return out;
}

QString PolePlot::polesNear(QPoint pixel) const {
    const double reach = 8.0; // px: a marker is 11 px across
    QStringList parts;
    for (const ShownPole& p : m_shown) {
        const double dx = m_plot->xAxis->coordToPixel(p.z.real()) - pixel.x();
        const double dy = m_plot->yAxis->coordToPixel(p.z.imag()) - pixel.y();
        if (std::hypot(dx, dy) <= reach) {
            parts << tr("%1 pole %2: %3")
                         .arg(controllerShortName(p.controller))
                         .arg(p.index)
                         .arg(p.text);
        }
    }
    return parts.join(QStringLiteral(" · "));
}

QString PolePlot::readout() const { return m_readout; }

void PolePlot::showReadout() {
    m_readout = m_hover ? polesNear(*m_hover) : QString();
    if (m_readout.isEmpty()) {
        QToolTip::hideText();
    } else if (m_hover) {
        QToolTip::showText(m_plot->mapToGlobal(*m_hover), m_readout, m_plot);
    }
}

bool PolePlot::eventFilter(QObject* watched, QEvent* event) {
    if (watched == m_plot && event->type() == QEvent::Leave) {
        m_hover.reset();
        showReadout();
    }
    return QWidget::eventFilter(watched, event);
}

void PolePlot::resizeEvent(QResizeEvent* event) {
    QWidget::resizeEvent(event);
    keepAspect();
}

void PolePlot::keepAspect() {
    QCPAxisRect* rect = m_plot->axisRect();
    const QCPRange x = m_plot->xAxis->range(), y = m_plot->yAxis->range();
    fitAspect(rect);
    auto same = [](const QCPRange& a, const QCPRange& b) {
        const double tolerance = 1e-9 * std::max(a.size(), b.size());
        return std::abs(a.lower - b.lower) <= tolerance && std::abs(a.upper - b.upper) <= tolerance;
    };
    if (!same(x, m_plot->xAxis->range()) || !same(y, m_plot->yAxis->range())) {
        // Called after the layout (afterLayout), whose ticks were made for the old ranges:
        // make them for the new ones before they are drawn, and lay out once more, as the
        // labels' widths may have changed (issue 19.21: Im z labelled -1..1 while it spans
        // +-3, after a dock was shown again or the window resized).
        rect->update(QCPLayoutElement::upPreparation);
        m_plot->replot(QCustomPlot::rpQueuedReplot);
    }
}

void PolePlot::fitAspect(const QCPAxisRect* rect) {
    if (m_fitted && rect->width() > 0 && rect->height() > 0) {
        // The unit circle whole at equal scales: the tighter direction decides, the other one
        // widens (in a wide plot the circle was cut at Im z = ±0.45).
        m_plot->xAxis->setRange(-1.3, 1.3);
        m_plot->yAxis->setRange(-1.3, 1.3);
        if (rect->width() >= rect->height()) {
            m_plot->xAxis->setScaleRatio(m_plot->yAxis, 1.0);
        } else {
            m_plot->yAxis->setScaleRatio(m_plot->xAxis, 1.0);
        }
    } else { // panned or zoomed: the scales stay equal
        m_plot->yAxis->setScaleRatio(m_plot->xAxis, 1.0);
    }
}

} // namespace armtune::ui
