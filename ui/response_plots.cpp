#include "response_plots.h"

#include "colors.h"
#include "format.h"

#include <qcustomplot.h>

#include <QLabel>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace armtune::ui {

namespace {
const char* kAxisLabels[3] = {"θ (rad)", "ω (rad/s)", "u (N m)"};
const char* kQuantityNames[3] = {"θ", "ω", "u"};

QVector<double> toVector(const std::vector<double>& v) { return QVector<double>(v.begin(), v.end()); }
} // namespace

ResponsePlots::ResponsePlots(QWidget* parent) : QWidget(parent) {
    m_plot = new QCustomPlot(this);
    m_plot->setObjectName("responsePlot");
    m_plot->setMinimumSize(500, 420);
    m_readout = new QLabel(this);
    m_readout->setObjectName("hoverReadout");
    m_readout->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_readout->setText(tr("Hover over a plot to read the values; drag to pan, wheel to zoom, "
                          "double-click to reset."));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_plot, 1);
    layout->addWidget(m_readout);
    buildPlots();
}

void ResponsePlots::buildPlots() {
    m_plot->plotLayout()->clear();
    auto* group = new QCPMarginGroup(m_plot);
    for (int q = 0; q < 3; ++q) {
        auto* rect = new QCPAxisRect(m_plot);
        m_plot->plotLayout()->addElement(q, 0, rect);
        rect->setMarginGroup(QCP::msLeft | QCP::msRight, group);
        rect->axis(QCPAxis::atLeft)->setLabel(QString::fromUtf8(kAxisLabels[q]));
        rect->setRangeDrag(Qt::Horizontal | Qt::Vertical);
        rect->setRangeZoom(Qt::Horizontal | Qt::Vertical);
        if (q < 2) {
            rect->axis(QCPAxis::atBottom)->setTickLabels(false);
        } else {
            rect->axis(QCPAxis::atBottom)->setLabel(tr("t (s)"));
        }
        m_rects[static_cast<std::size_t>(q)] = rect;
    }
    // One time axis: moving any moves all.
    for (int q = 0; q < 3; ++q) {
        QCPAxis* x = m_rects[q]->axis(QCPAxis::atBottom);
        for (int o = 0; o < 3; ++o) {
            if (o != q) {
                connect(x, qOverload<const QCPRange&>(&QCPAxis::rangeChanged),
                        m_rects[o]->axis(QCPAxis::atBottom),
                        qOverload<const QCPRange&>(&QCPAxis::setRange));
            }
        }
    }
    m_legend = new QCPLegend;
    m_rects[0]->insetLayout()->addElement(m_legend, Qt::AlignRight | Qt::AlignBottom);
    m_legend->setLayer("legend");
    m_legend->setBrush(QColor(255, 255, 255, 220));
    m_legend->setFont(QFont(font().family(), 8));

    for (int q = 0; q < 3; ++q) {
        QCPAxisRect* rect = m_rects[q];
        for (Controller c : kControllers) {
            for (Plant p : kPlants) {
                QCPGraph* g = m_plot->addGraph(rect->axis(QCPAxis::atBottom),
                                               rect->axis(QCPAxis::atLeft));
                QPen pen(controllerColor(c), 1.6);
                g->setPen(pen);
                g->setAdaptiveSampling(true);
                if (q == static_cast<int>(Quantity::Torque)) {
                    g->setLineStyle(QCPGraph::lsStepLeft);
                }
                g->removeFromLegend();
                m_graphs[q][static_cast<int>(c)][static_cast<int>(p)] = g;
            }
        }
        auto* cursor = new QCPItemStraightLine(m_plot);
        cursor->setClipAxisRect(rect);
        cursor->point1->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
        cursor->point2->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
        cursor->setPen(QPen(QColor(200, 0, 0), 1.0, Qt::SolidLine));
        cursor->setVisible(false);
        m_cursor[static_cast<std::size_t>(q)] = cursor;
    }
    m_setpoint = new QCPItemStraightLine(m_plot);
    m_setpoint->setClipAxisRect(m_rects[0]);
    m_setpoint->point1->setAxes(m_rects[0]->axis(QCPAxis::atBottom), m_rects[0]->axis(QCPAxis::atLeft));
    m_setpoint->point2->setAxes(m_rects[0]->axis(QCPAxis::atBottom), m_rects[0]->axis(QCPAxis::atLeft));
    m_setpoint->setPen(QPen(Qt::black, 1.0, Qt::DashDotLine));

    m_plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    // Wide antialiased pens go through Qt's stroker, which is slow for long polylines; the fast
    // polyline path keeps a replot within a frame.
    m_plot->setPlottingHint(QCP::phFastPolylines, true);
    m_plot->setNoAntialiasingOnDrag(true); // panning too
    connect(m_plot, &QCustomPlot::mousePress, this, [this](QMouseEvent*) { m_userZoomed = true; });
    connect(m_plot, &QCustomPlot::mouseWheel, this, [this](QWheelEvent*) { m_userZoomed = true; });
    connect(m_plot, &QCustomPlot::mouseDoubleClick, this, [this](QMouseEvent*) { resetView(); });
    connect(m_plot, &QCustomPlot::mouseMove, this, [this](QMouseEvent* e) {
        for (int q = 0; q < 3; ++q) {
            if (m_rects[q]->rect().contains(e->pos())) {
                hoverAt(static_cast<Quantity>(q),
                        m_rects[q]->axis(QCPAxis::atBottom)->pixelToCoord(e->pos().x()));
                return;
            }
        }
    });
}

QCPGraph* ResponsePlots::graph(Quantity q, Controller c, Plant p) const {
    return m_graphs[static_cast<int>(q)][static_cast<int>(c)][static_cast<int>(p)];
}

void ResponsePlots::setEvaluation(std::shared_ptr<const Evaluation> shared) {
    m_evaluation = std::move(shared);
    const Evaluation& e = *m_evaluation;
    for (Controller c : kControllers) {
        for (Plant p : kPlants) {
            const Response& r = e.response(c, p);
            std::array<QCPGraph*, 3> gs{graph(Quantity::Angle, c, p),
                                        graph(Quantity::Velocity, c, p),
                                        graph(Quantity::Torque, c, p)};
            if (!r.result.ok()) {
                for (QCPGraph* g : gs) {
                    g->data()->clear();
                }
                continue;
            }
            const SimulationResult& s = *r.result.value;
            if (!s.fineTime.empty()) {
                const QVector<double> t = toVector(s.fineTime);
                gs[0]->setData(t, toVector(s.fineAngle), true);
                gs[1]->setData(t, toVector(s.fineVelocity), true);
            } else {
                const QVector<double> t = toVector(s.time);
                gs[0]->setData(t, toVector(s.angle), true);
                gs[1]->setData(t, toVector(s.velocity), true);
            }
            gs[2]->setData(toVector(s.time), toVector(s.torque), true);
        }
    }
    m_setpoint->point1->setCoords(0.0, e.input.setpoint);
    m_setpoint->point2->setCoords(1.0, e.input.setpoint);
    updateMarkers();
    updateVisibility();
    if (!m_userZoomed) {
        resetView();
    } else {
        replot();
    }
}

void ResponsePlots::updateMarkers() {
    const std::size_t count = m_evaluation ? m_evaluation->input.disturbances.size() : 0;
    // Reuse the items while the count is unchanged (a slider drag), rebuild otherwise.
    if (m_markers.size() != count) {
        for (const auto& lines : m_markers) {
            for (QCPItemStraightLine* l : lines) {
                m_plot->removeItem(l);
            }
        }
        for (const auto& texts : m_markerText) {
            for (QCPItemText* t : texts) {
                m_plot->removeItem(t);
            }
        }
        m_markers.clear();
        m_markerText.clear();
        for (std::size_t i = 0; i < count; ++i) {
            std::array<QCPItemStraightLine*, 3> lines{};
            for (int q = 0; q < 3; ++q) {
                QCPAxisRect* rect = m_rects[q];
                auto* l = new QCPItemStraightLine(m_plot);
                l->setClipAxisRect(rect);
                l->point1->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
                l->point2->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
                l->setPen(QPen(QColor(150, 0, 150), 1.0, Qt::DashLine));
                lines[static_cast<std::size_t>(q)] = l;
            }
            m_markers.push_back(lines);
            std::array<QCPItemText*, 3> texts{};
            for (int q = 0; q < 3; ++q) {
                QCPAxisRect* rect = m_rects[q];
                auto* text = new QCPItemText(m_plot);
                text->setClipAxisRect(rect);
                text->position->setAxisRect(rect);
                text->position->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
                text->position->setTypeX(QCPItemPosition::ptPlotCoords);
                text->position->setTypeY(QCPItemPosition::ptAxisRectRatio);
                text->setPositionAlignment(Qt::AlignLeft | Qt::AlignTop);
                text->setColor(QColor(150, 0, 150));
                text->setPadding(QMargins(3, 1, 3, 1));
                texts[static_cast<std::size_t>(q)] = text;
            }
            m_markerText.push_back(texts);
        }
    }
    if (!m_evaluation) {
        return;
    }
    const DesignInput& in = m_evaluation->input;
    const std::vector<std::size_t>& samples =
        m_evaluation->response(Controller::None, Plant::Linear).result.value->disturbanceSamples;
    const double end = m_evaluation->response(Controller::None, Plant::Linear).result.value->time.back();
    for (std::size_t i = 0; i < count; ++i) {
        const Disturbance& d = in.disturbances[i];
        const double t = static_cast<double>(samples[i]) * in.period;
        const bool reached = t <= end + 1e-12;
        for (QCPItemStraightLine* l : m_markers[i]) {
            l->point1->setCoords(t, 0.0);
            l->point2->setCoords(t, 1.0);
            l->setVisible(reached);
        }
        const QString sign = d.size >= 0 ? QStringLiteral("+") : QStringLiteral("−");
        const QString magnitude = formatValue(std::abs(d.unit == DisturbanceUnit::FractionOfSetpoint
                                                           ? d.size * 100
                                                           : d.size),
                                              4);
        QString size;
        switch (d.kind) {
        case DisturbanceKind::OutputJump:
            size = sign + magnitude +
                   (d.unit == DisturbanceUnit::FractionOfSetpoint ? QStringLiteral(" %")
                                                                  : QStringLiteral(" rad"));
            break;
        case DisturbanceKind::TorqueStep:
            size = sign + magnitude + QStringLiteral(" N m step");
            break;
        case DisturbanceKind::TorquePulse:
            size = sign + magnitude + QStringLiteral(" N m, %1 s").arg(formatValue(d.width, 3));
            break;
        }
        for (QCPItemText* text : m_markerText[i]) {
            text->setText(size);
            text->position->setCoords(t, 0.02);
            text->setVisible(reached);
        }
    }
}

QVector<double> ResponsePlots::markerTimes() const {
    QVector<double> times;
    for (const auto& lines : m_markers) {
        if (lines[0]->visible()) {
            times.push_back(lines[0]->point1->coords().x());
        }
    }
    return times;
}

QStringList ResponsePlots::markerLabels() const {
    QStringList labels;
    for (const auto& texts : m_markerText) {
        if (texts[0]->visible()) {
            labels.push_back(texts[0]->text());
        }
    }
    return labels;
}

void ResponsePlots::setPlantMode(PlantMode mode) {
    m_mode = mode;
    updateVisibility();
    replot();
}

void ResponsePlots::setControllerVisible(Controller c, bool visible) {
    m_visible[static_cast<int>(c)] = visible;
    updateVisibility();
    replot();
}

void ResponsePlots::updateVisibility() {
    m_legend->clearItems();
    for (Controller c : kControllers) {
        for (Plant p : kPlants) {
            const bool plantShown = m_mode == PlantMode::Both ||
                                    (m_mode == PlantMode::Linear) == (p == Plant::Linear);
            const bool available = m_evaluation && m_evaluation->response(c, p).result.ok();
            const bool shown = plantShown && m_visible[static_cast<int>(c)] && available;
            for (int q = 0; q < 3; ++q) {
                QCPGraph* g = m_graphs[q][static_cast<int>(c)][static_cast<int>(p)];
                QPen pen = g->pen();
                pen.setStyle(m_mode == PlantMode::Both && p == Plant::Linear ? Qt::DashLine
                                                                              : Qt::SolidLine);
                g->setPen(pen);
                g->setVisible(shown);
                if (q == 0 && shown) {
                    g->setName(m_mode == PlantMode::Both
                                   ? controllerName(c) + " (" + plantName(p) + ")"
                                   : controllerName(c));
                    g->addToLegend(m_legend);
                }
            }
        }
    }
    m_legend->setVisible(m_legend->itemCount() > 0);
}

void ResponsePlots::resetView() {
    m_userZoomed = false;
    if (!m_evaluation) {
        return;
    }
    const double duration =
        m_evaluation->response(Controller::None, Plant::Linear).result.value->time.back();
    for (int q = 0; q < 3; ++q) {
        m_rects[q]->axis(QCPAxis::atBottom)->setRange(0.0, std::max(duration, 1e-9));
        double lo = INFINITY, hi = -INFINITY;
        for (const auto& perController : m_graphs[q]) {
            for (QCPGraph* g : perController) {
                if (!g->visible()) {
                    continue;
                }
                bool found = false;
                const QCPRange r = g->getValueRange(found);
                if (found) {
                    lo = std::min(lo, r.lower);
                    hi = std::max(hi, r.upper);
                }
            }
        }
        if (q == 0) {
            lo = std::min(lo, m_evaluation->input.setpoint);
            hi = std::max(hi, m_evaluation->input.setpoint);
        }
        if (!std::isfinite(lo) || !std::isfinite(hi)) {
            lo = -1.0;
            hi = 1.0;
        }
        const double pad = std::max(0.06 * (hi - lo), 1e-9);
        m_rects[q]->axis(QCPAxis::atLeft)->setRange(lo - pad, hi + pad);
    }
    replot();
}

void ResponsePlots::setFastDrawing(bool fast) {
    if (fast == m_fast) {
        return;
    }
    m_fast = fast;
    m_plot->setNotAntialiasedElements(fast ? QCP::aePlottables : QCP::aeNone);
    if (!fast) {
        replot(); // smooth again
    }
}

void ResponsePlots::setCursorTime(std::optional<double> t) {
    for (QCPItemStraightLine* c : m_cursor) {
        c->setVisible(t.has_value());
        if (t) {
            c->point1->setCoords(*t, 0.0);
            c->point2->setCoords(*t, 1.0);
        }
    }
    replot();
}

void ResponsePlots::hoverAt(Quantity q, double t) {
    if (!m_evaluation) {
        return;
    }
    const DesignInput& in = m_evaluation->input;
    QStringList parts;
    parts << QStringLiteral("t = %1 s").arg(formatValue(t, 4));
    for (Controller c : kControllers) {
        for (Plant p : kPlants) {
            const QCPGraph* g = graph(q, c, p);
            if (!g->visible()) {
                continue;
            }
            const SimulationResult& s = *m_evaluation->response(c, p).result.value;
            if (s.time.empty()) {
                continue;
            }
            const auto k = static_cast<std::size_t>(
                std::clamp(std::floor(t / in.period + 1e-9), 0.0, static_cast<double>(s.time.size() - 1)));
            const double v = q == Quantity::Angle      ? s.angle[k]
                             : q == Quantity::Velocity ? s.velocity[k]
                                                       : s.torque[k];
            parts << QStringLiteral("%1%2: %3 = %4")
                         .arg(controllerName(c),
                              m_mode == PlantMode::Both ? " (" + plantName(p) + ")" : QString(),
                              QString::fromUtf8(kQuantityNames[static_cast<int>(q)]),
                              formatValue(v, 5));
        }
    }
    m_readout->setText(parts.join(QStringLiteral("   ")));
}

QString ResponsePlots::hoverText() const { return m_readout->text(); }

void ResponsePlots::replot() { m_plot->replot(QCustomPlot::rpQueuedReplot); }

} // namespace armtune::ui
