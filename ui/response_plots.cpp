#include "response_plots.h"

#include "colors.h"
#include "format.h"
#include "plot_items.h"

#include "decimation.h"

#include <qcustomplot.h>

#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace armtune::ui {

namespace {
const char* kAxisLabels[3] = {"θ (rad)", "ω (rad/s)", "u (N m)"};

} // namespace

std::pair<double, double> paddedRange(double lo, double hi) {
    const double magnitude = std::max(std::abs(lo), std::abs(hi));
    if (hi - lo <= 1e-5 * magnitude || magnitude == 0.0) {
        const double pad = magnitude > 0.0 ? 0.05 * magnitude : 1.0;
        const double mid = 0.5 * (lo + hi);
        return {mid - pad, mid + pad};
    }
    const double pad = 0.06 * (hi - lo);
    return {lo - pad, hi + pad};
}

std::pair<const std::vector<double>&, const std::vector<double>&>
responseCurve(Quantity q, const SimulationResult& s) {
    switch (q) {
    case Quantity::Angle:
        return {s.fineTime, s.fineAngle};
    case Quantity::Velocity:
        return {s.fineTime, s.fineVelocity};
    case Quantity::Torque:
        break;
    }
    return {s.time, s.torque};
}

ResponsePlots::ResponsePlots(QWidget* parent) : QWidget(parent) {
    m_plot = new QCustomPlot(this);
    m_plot->setObjectName("responsePlot");
    m_plot->setLocale(QLocale::c());  // '.' in the tick labels, whatever the locale (issue 19.1)
    m_plot->installEventFilter(this); // the pointer leaving clears the read-out
    m_plot->setMinimumSize(460, 420); // with the docks, the window fits 1280 px
    m_readout = new QLabel(this);
    m_readout->setObjectName("hoverReadout");
    m_readout->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_readout->setWordWrap(true); // eight responses' values would widen the window otherwise
    // Three lines reserved: the read-out of every response shown appears without moving the
    // plots or the docks beside them (issue 11.6).
    m_readout->setMinimumHeight(3 * m_readout->fontMetrics().lineSpacing());
    m_readout->setAlignment(Qt::AlignLeft | Qt::AlignTop);
    clearHover();
    m_resetButton = new QPushButton(tr("Reset view"), this);
    m_resetButton->setObjectName("resetView");
    m_resetButton->setToolTip(tr("The view was panned or zoomed by hand, so new responses do not "
                                 "rescale it: fit it to the curves again (or double-click)"));
    m_resetButton->setVisible(false);
    connect(m_resetButton, &QPushButton::clicked, this, &ResponsePlots::resetView);
    auto* below = new QHBoxLayout;
    below->addWidget(m_readout, 1);
    below->addWidget(m_resetButton, 0, Qt::AlignTop);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_plot, 1);
    layout->addLayout(below);
    buildPlots();
}

void ResponsePlots::buildPlots() {
    buildAxes();
    buildLayers();
    for (int q = 0; q < 3; ++q) {
        buildGraphs(q);
    }
    buildMeasuredGraphs();
    buildBand();
    buildSetpoint();
    buildTorqueOverlays();
    buildRequirementOverlays();
    connectPlot();
}

void ResponsePlots::buildAxes() {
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
    m_legend = addLegendRow(m_plot);
}

void ResponsePlots::buildLayers() {
    // The curves on a buffered layer of their own: when only they change (a drag that leaves
    // the axes, markers and legend as they are) that layer alone is redrawn.
    m_plot->addLayer("curves", m_plot->layer("main"), QCustomPlot::limAbove);
    m_curves = m_plot->layer("curves");
    m_curves->setMode(QCPLayer::lmBuffered);
    // The cursor, the setpoint line and the markers stay drawn over the curves.
    m_plot->addLayer("items", m_curves, QCustomPlot::limAbove);
    m_plot->setCurrentLayer("items");
}

void ResponsePlots::buildGraphs(int q) {
    QCPAxisRect* rect = m_rects[q];
    for (Controller c : kControllers) {
        for (Plant p : kPlants) {
            QCPGraph* g =
                m_plot->addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
            QPen pen(controllerColor(c), 1.0);
            g->setPen(pen);
            g->setAdaptiveSampling(false); // the data are decimated already (refreshData)
            if (q == static_cast<int>(Quantity::Torque)) {
                g->setLineStyle(QCPGraph::lsStepLeft);
            }
            g->removeFromLegend();
            g->setLayer(m_curves);
            m_graphs[static_cast<std::size_t>(q)][static_cast<std::size_t>(c)]
                    [static_cast<std::size_t>(p)] = g;
        }
    }
    auto* cursor = addStraightLine(m_plot, rect, QPen(colors::cursor(), 1.0, Qt::SolidLine));
    cursor->setVisible(false);
    m_cursor[static_cast<std::size_t>(q)] = cursor;
}

void ResponsePlots::buildMeasuredGraphs() {
    QCPAxisRect* rect = m_rects[static_cast<int>(Quantity::Angle)];
    auto add = [&](const QColor& color) {
        QCPGraph* g = m_plot->addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
        g->setPen(QPen(color, 1.0, Qt::DotLine));
        g->setLineStyle(QCPGraph::lsStepLeft); // the controller holds its sample
        g->setAdaptiveSampling(false);
        g->removeFromLegend();
        g->setLayer(m_curves);
        g->setVisible(false);
        return g;
    };
    for (Controller c : kControllers) {
        for (Plant p : kPlants) {
            m_measured[static_cast<std::size_t>(c)][static_cast<std::size_t>(p)] =
                add(controllerColor(c));
        }
    }
    m_measuredEntry = add(colors::reference());
    m_measuredEntry->setName(tr("measured θ (held)"));
}

void ResponsePlots::buildSetpoint() {
    m_setpoint =
        addStraightLine(m_plot, m_rects[0], QPen(colors::reference(), 1.0, Qt::DashDotLine));
}

void ResponsePlots::connectPlot() {
    // A new size (the window resized, the first layout) resamples for the new pixel count
    // before the replot draws.
    connect(m_plot, &QCustomPlot::afterLayout, this, [this] {
        const QSize size(m_rects[0]->width(), m_rects[0]->height());
        if (size != m_sampledSize && m_resampleColumns == 0) {
            refreshData();
        }
        layoutMarkerLabels();
    });
    connect(m_plot, &QCustomPlot::afterReplot, this, [this] {
        m_drawnScene = sceneKey();
        emit drawn();
    });
    // A pan or zoom resamples the visible range (the axes above follow this one), and so does
    // a vertical zoom (the half-pixel resolution changes).
    for (QCPAxis* axis : {m_rects[0]->axis(QCPAxis::atBottom), m_rects[0]->axis(QCPAxis::atLeft),
                          m_rects[1]->axis(QCPAxis::atLeft), m_rects[2]->axis(QCPAxis::atLeft)}) {
        connect(axis, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), this,
                [this](const QCPRange&) { refreshData(); });
    }
    m_plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    // Wide antialiased pens go through Qt's stroker, which is slow for long polylines; the fast
    // polyline path keeps a replot within a frame.
    m_plot->setPlottingHint(QCP::phFastPolylines, true);
    m_plot->setNoAntialiasingOnDrag(true); // panning too
    connectViewInteractions();
    connect(m_plot, &QCustomPlot::mouseMove, this, [this](QMouseEvent* e) {
        for (int q = 0; q < 3; ++q) {
            if (m_rects[q]->rect().contains(e->pos())) {
                hoverAt(static_cast<Quantity>(q),
                        m_rects[q]->axis(QCPAxis::atBottom)->pixelToCoord(e->pos().x()));
                return;
            }
        }
        clearHover(); // between the plots, on an axis
    });
}

QCPGraph* ResponsePlots::graph(Quantity q, Controller c, Plant p) const {
    return m_graphs[static_cast<std::size_t>(q)][static_cast<std::size_t>(c)]
                   [static_cast<std::size_t>(p)];
}

void ResponsePlots::setEvaluation(std::shared_ptr<const Evaluation> shared) {
    m_evaluation = std::move(shared);
    const Evaluation& e = *m_evaluation;
    m_setpoint->point1->setCoords(0.0, e.input.setpoint);
    m_setpoint->point2->setCoords(1.0, e.input.setpoint);
    updateMarkers();
    updateTorqueOverlays();
    updateRequirementOverlays();
    updateVisibility();
    refreshHover(); // the values of the new responses where the pointer is
    if (!m_userZoomed) {
        fitView(true);
    } else { // a shorter span may have left the view beyond its end
        QCPAxis* time = m_rects[0]->axis(QCPAxis::atBottom);
        time->setRange(withinSpan(time->range()));
    }
    refreshData();
    // Drawn now rather than queued: the window's next flush then shows the new curves with
    // everything else that changed, instead of painting once before the plot and once after.
    if (sceneKey() == m_drawnScene) {
        m_curves->replot();
        emit drawn();
    } else {
        m_plot->replot(QCustomPlot::rpRefreshHint);
    }
}

std::vector<double> ResponsePlots::sceneKey() const {
    // Everything but the curves that a replot draws.
    std::vector<double> key{static_cast<double>(m_plot->width()),
                            static_cast<double>(m_plot->height()), m_fast ? 1.0 : 0.0};
    for (const QCPAxisRect* rect : m_rects) {
        for (QCPAxis::AxisType a : {QCPAxis::atBottom, QCPAxis::atLeft}) {
            key.push_back(rect->axis(a)->range().lower);
            key.push_back(rect->axis(a)->range().upper);
        }
    }
    key.push_back(m_setpoint->point1->coords().y());
    key.push_back(m_limitLines[0]->visible() ? m_limitLines[0]->point1->coords().y() : -1e300);
    for (const QCPItemStraightLine* c : m_cursor) {
        key.push_back(c->visible() ? c->point1->coords().x() : -1e300);
    }
    const RequirementLines& r = m_requirementLines;
    for (const QCPItemStraightLine* l : {r.settlingBand[0], r.settlingBand[1], r.settlingTime,
                                         r.overshoot, r.peakTorque[0], r.peakTorque[1]}) {
        key.push_back(l->visible() ? l->point1->coords().x() + 3.0 * l->point1->coords().y()
                                   : -1e300);
    }
    if (m_evaluation) {
        for (const Disturbance& d : m_evaluation->input.disturbances) {
            key.insert(key.end(), {d.time, d.size, static_cast<double>(d.kind),
                                   static_cast<double>(d.unit), d.width});
        }
    }
    // Where the markers are drawn (a sample time, so the period moves them) and whether they
    // are (a duration can end before them).
    for (const auto& lines : m_markers) {
        key.push_back(lines[0]->visible() ? lines[0]->point1->coords().x() : -1e300);
    }
    for (const QChar ch : m_shownKey) {
        key.push_back(ch.unicode());
    }
    return key;
}

int ResponsePlots::columns() const {
    if (m_resampleColumns > 0) {
        return m_resampleColumns;
    }
    // Before the first layout the rect has no size yet: assume a wide window.
    const int width = m_rects[0]->width();
    return width > 0 ? width : 1600;
}

void ResponsePlots::resample(int columns) {
    m_resampleColumns = columns;
    refreshData();
}

void ResponsePlots::fillCurve(QCPGraph* g, Quantity q, const std::vector<double>& t,
                              const std::vector<double>& y, bool steps) {
    const QCPRange range = m_rects[0]->axis(QCPAxis::atBottom)->range();
    // Half a pixel of the value axis: a column whose values stay within it is one point.
    const QCPAxisRect* rect = m_rects[static_cast<std::size_t>(q)];
    const double resolution =
        0.5 * rect->axis(QCPAxis::atLeft)->range().size() / std::max(rect->height(), 100);
    minMaxIndices(t.data(), y.data(), std::min(t.size(), y.size()), range.lower, range.upper,
                  static_cast<std::size_t>(columns()), m_indices, resolution);
    if (steps) {
        thinSteps(y.data(), m_indices, resolution); // drawn as held steps
    }
    QVector<QCPGraphData> points(static_cast<int>(m_indices.size()));
    for (std::size_t i = 0; i < m_indices.size(); ++i) {
        points[static_cast<int>(i)] = QCPGraphData(t[m_indices[i]], y[m_indices[i]]);
    }
    g->data()->set(points, true);
}

void ResponsePlots::refreshData() {
    // Only what is shown, and no more points than pixel columns (min/max per column over the
    // visible time range): a drag replots a few thousand points, not every RK4 step.
    if (!m_evaluation) {
        return;
    }
    m_sampledSize = QSize(m_rects[0]->width(), m_rects[0]->height());
    for (Controller c : kControllers) {
        for (Plant p : kPlants) {
            const Response& r = m_evaluation->response(c, p);
            QCPGraph* measured = measuredGraph(c, p);
            std::array<QCPGraph*, 4> gs{graph(Quantity::Angle, c, p),
                                        graph(Quantity::Velocity, c, p),
                                        graph(Quantity::Torque, c, p), measured};
            if (!r.result.ok() || !gs[0]->visible()) {
                for (QCPGraph* g : gs) {
                    g->data()->clear();
                }
                continue;
            }
            const SimulationResult& s = *r.result.value;
            for (int q = 0; q < 3; ++q) {
                const auto [t, y] = responseCurve(static_cast<Quantity>(q), s);
                fillCurve(gs[q], static_cast<Quantity>(q), t, y,
                          q == static_cast<int>(Quantity::Torque));
            }
            if (measured->visible()) {
                fillCurve(measured, Quantity::Angle, s.time, s.measuredAngle, true);
            } else {
                measured->data()->clear();
            }
        }
    }
    refreshPins();
    refreshBand();
}

void ResponsePlots::setPlantMode(PlantMode mode) {
    m_mode = mode;
    updateVisibility();
    refitUnlessZoomed();
    refreshHover();
    refreshData();
    replot();
}

void ResponsePlots::setControllerVisible(Controller c, bool visible) {
    m_visible[static_cast<std::size_t>(c)] = visible;
    updateVisibility();
    refitUnlessZoomed();
    refreshHover();
    refreshData();
    replot();
}

void ResponsePlots::refitUnlessZoomed() {
    // The view follows what is shown until the user zooms by hand: hiding a diverging
    // curve gives the others back the axes it had taken.
    if (!m_userZoomed) {
        fitView(true);
    }
}

char ResponsePlots::shownAs(const Evaluation* e, Controller c, Plant p) const {
    const bool plantShown =
        m_mode == PlantMode::Both || (m_mode == PlantMode::Linear) == (p == Plant::Linear);
    const Response* r = e ? &e->response(c, p) : nullptr;
    if (!plantShown || !m_visible[static_cast<std::size_t>(c)] || !r || !r->result.ok()) {
        return '0';
    }
    if (r->result.value->status == SimulationStatus::Diverged) {
        return 'd';
    }
    return r->result.value->measuredAngle.empty() ? '1' : '2';
}

void ResponsePlots::updateVisibility() {
    // What is shown, as a key: the legend (and the pens) are rebuilt only when it changes, not
    // on every evaluation of a drag. Per response: 0 hidden, 1 shown, 2 with a measured angle.
    auto shownAs = [this](Controller c, Plant p) {
        return this->shownAs(m_evaluation.get(), c, p);
    };
    QString key = QString::number(static_cast<int>(m_mode));
    for (Controller c : kControllers) {
        for (Plant p : kPlants) {
            const char as = shownAs(c, p);
            key += QLatin1Char(as);
            if (as == 'd') { // the legend says when
                key += QString::number(m_evaluation->response(c, p).result.value->time.back());
            }
        }
    }
    key += pinsShownKey();
    key += m_bandData ? QLatin1Char('B') : QLatin1Char('b');
    key += m_disturbanceTorque->visible() ? QLatin1Char('D') : QLatin1Char('d');
    if (key == m_shownKey) {
        return;
    }
    m_shownKey = key;
    int controllersShown = 0;
    for (Controller c : kControllers) {
        controllersShown += shownAs(c, Plant::Linear) != '0' || shownAs(c, Plant::Nonlinear) != '0';
    }
    m_shortNames = controllersShown > 4;
    m_legend->clearItems();
    // Three entries a row, two with the plants' longer names; set before the entries are added,
    // which are placed by it (set after, the first legend was one row wider than the plot).
    m_legend->setWrap(m_mode == PlantMode::Both ? 2 : 3);
    bool anyMeasured = false;
    for (Controller c : kControllers) {
        for (Plant p : kPlants) {
            const char as = shownAs(c, p);
            for (int q = 0; q < 3; ++q) {
                QCPGraph* g = m_graphs[static_cast<std::size_t>(q)][static_cast<std::size_t>(c)]
                                      [static_cast<std::size_t>(p)];
                QPen pen = g->pen();
                pen.setStyle(m_mode == PlantMode::Both && p == Plant::Linear ? Qt::DashLine
                                                                             : Qt::SolidLine);
                g->setPen(pen);
                g->setVisible(as != '0');
                if (q == 0 && as != '0') {
                    QString name = responseName(c, p);
                    const SimulationResult& s = *m_evaluation->response(c, p).result.value;
                    if (s.status == SimulationStatus::Diverged) {
                        name += tr(", diverged at %1 s").arg(formatValue(s.time.back(), 3));
                    }
                    g->setName(name);
                    g->addToLegend(m_legend);
                }
            }
            measuredGraph(c, p)->setVisible(as == '2');
            anyMeasured = anyMeasured || as == '2';
        }
    }
    updatePinsVisibility();
    addPinsToLegend();
    if (anyMeasured) {
        m_measuredEntry->addToLegend(m_legend);
    }
    addBandToLegend();
    if (m_disturbanceTorque->visible()) {
        m_disturbanceTorque->addToLegend(m_legend);
    }
    m_legend->setVisible(m_legend->itemCount() > 0);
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

void ResponsePlots::replot() { m_plot->replot(QCustomPlot::rpQueuedReplot); }

} // namespace armtune::ui
