#include "loop_nyquist.h"

#include "arm_model.h"
#include "colors.h"
#include "curve_layer.h"

#include <qcustomplot.h>

#include <algorithm>
#include <cmath>

namespace armtune::ui {

namespace {

/// A circle of `points` segments.
QVector<QCPCurveData> circle(double cx, double cy, double radius, int points = 90) {
    QVector<QCPCurveData> pts;
    pts.reserve(points + 1);
    for (int i = 0; i <= points; ++i) {
        const double a = 2.0 * kPi * i / points;
        pts.append(QCPCurveData(i, cx + radius * std::cos(a), cy + radius * std::sin(a)));
    }
    return pts;
}

/// The smallest rectangle holding a and b (y up: top() is the lowest y).
QRectF unite(const QRectF& a, const QRectF& b) {
    if (a.isNull()) {
        return b;
    }
    if (b.isNull()) {
        return a;
    }
    return QRectF(QPointF(std::min(a.left(), b.left()), std::min(a.top(), b.top())),
                  QPointF(std::max(a.right(), b.right()), std::max(a.bottom(), b.bottom())));
}

QRectF around(double x, double y, double r) { return QRectF(x - r, y - r, 2 * r, 2 * r); }

/// The part [t0, t1] of the segment p + t (q − p), t in [0, 1], inside `r` (Liang–Barsky);
/// false when none is.
bool clipSegment(const QPointF& p, const QPointF& q, const QRectF& r, double& t0, double& t1) {
    t0 = 0.0;
    t1 = 1.0;
    const double dx = q.x() - p.x(), dy = q.y() - p.y();
    const double towards[4] = {-dx, dx, -dy, dy};
    const double room[4] = {p.x() - r.left(), r.right() - p.x(), p.y() - r.top(),
                            r.bottom() - p.y()};
    for (int k = 0; k < 4; ++k) {
        if (towards[k] == 0.0) {
            if (room[k] < 0.0) {
                return false;
            }
        } else if (towards[k] < 0.0) {
            t0 = std::max(t0, room[k] / towards[k]);
        } else {
            t1 = std::min(t1, room[k] / towards[k]);
        }
    }
    return t0 <= t1;
}

/// Appends the runs of the polyline `points` (with `mirror`, of (x, −y)) that lie inside `r`,
/// cut at its edges. Drawn so, a curve has no point far outside the view: QCPCurve would route
/// such points along the border, where they show as a line on the edge.
void clipPolyline(const QVector<QPointF>& points, bool mirror, const QRectF& r,
                  std::vector<QVector<QCPCurveData>>& out) {
    const double sign = mirror ? -1.0 : 1.0;
    bool open = false;
    for (int j = 0; j + 1 < points.size(); ++j) {
        const QPointF p(points[j].x(), sign * points[j].y());
        const QPointF q(points[j + 1].x(), sign * points[j + 1].y());
        double t0 = 0.0, t1 = 1.0;
        if (!clipSegment(p, q, r, t0, t1)) {
            open = false;
            continue;
        }
        if (!open || t0 > 0.0) {
            const QPointF a = p + t0 * (q - p);
            out.emplace_back();
            out.back().append(QCPCurveData(0, a.x(), a.y()));
        }
        const QPointF b = p + t1 * (q - p);
        out.back().append(QCPCurveData(out.back().size(), b.x(), b.y()));
        open = t1 >= 1.0;
    }
}

} // namespace

LoopNyquist::LoopNyquist(QWidget* parent) {
    m_plot = new QCustomPlot(parent);
    m_plot->setObjectName("nyquistPlot");
    m_plot->setMinimumSize(140, 140);
    const QFont font(m_plot->font().family(), 8);
    for (QCPAxis* a : {m_plot->xAxis, m_plot->yAxis}) {
        a->setTickLabelFont(font);
        a->setLabelFont(font);
    }
    m_plot->xAxis->setLabel(QObject::tr("Re L"));
    m_plot->yAxis->setLabel(QObject::tr("Im L"));

    auto* unit = new QCPCurve(m_plot->xAxis, m_plot->yAxis);
    unit->data()->set(circle(0.0, 0.0, 1.0, 180), true);
    unit->setPen(QPen(colors::guide(), 1.0));
    unit->setName(QObject::tr("unit circle"));
    m_minusOne = m_plot->addGraph();
    m_minusOne->setLineStyle(QCPGraph::lsNone);
    m_minusOne->setScatterStyle(
        QCPScatterStyle(QCPScatterStyle::ssPlus, QPen(colors::reference(), 2.0), QBrush(), 12));
    m_minusOne->setData(QVector<double>{-1.0}, QVector<double>{0.0});
    m_minusOne->setName(QObject::tr("−1"));

    auto* label = new QCPItemText(m_plot);
    label->position->setCoords(-1.0, 0.0);
    label->setPositionAlignment(Qt::AlignRight | Qt::AlignBottom);
    label->setFont(font);
    label->setText(QObject::tr("−1"));
    label->setPadding(QMargins(0, 0, 4, 2));

    // What changes with an evaluation, on a layer of its own.
    m_plot->setPlottingHint(QCP::phFastPolylines, true);
    m_curves = std::make_unique<CurveLayer>(m_plot);
    for (int i = 0; i < kLoops; ++i) {
        Loop& l = m_loops[i];
        l.msCircle = new QCPCurve(m_plot->xAxis, m_plot->yAxis);
        l.msCircle->setPen(QPen(controllerColor(kLoopControllers[i]), 1.0, Qt::DashLine));
        l.msCircle->setName(QObject::tr("1/Ms around −1"));
        l.msCircle->setVisible(false);
    }

    m_plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    // The curves are cut to the view (see clipPolyline): again whenever it moves.
    for (QCPAxis* axis : {m_plot->xAxis, m_plot->yAxis}) {
        QObject::connect(axis, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), m_plot, [this] {
            if (!m_adjusting) {
                redraw();
            }
        });
    }
    QObject::connect(m_plot, &QCustomPlot::afterLayout, m_plot, [this] {
        if (keepAspect()) {
            redraw();
        }
    });
    QObject::connect(m_plot, &QCustomPlot::mousePress, m_plot,
                     [this](QMouseEvent*) { m_fitted = false; });
    QObject::connect(m_plot, &QCustomPlot::mouseWheel, m_plot,
                     [this](QWheelEvent*) { m_fitted = false; });
    QObject::connect(m_plot, &QCustomPlot::mouseDoubleClick, m_plot, [this](QMouseEvent*) {
        fitRanges();
        m_plot->replot(QCustomPlot::rpQueuedReplot);
    });
    fitRanges();
}

LoopNyquist::~LoopNyquist() = default;

void LoopNyquist::replot() { m_curves->replot(); }

QCPCurve* LoopNyquist::piece(int i, std::size_t index, bool mirror) {
    std::vector<QCPCurve*>& pool = mirror ? m_loops[i].mirrors : m_loops[i].pieces;
    while (pool.size() <= index) {
        auto* c = new QCPCurve(m_plot->xAxis, m_plot->yAxis);
        QColor color = controllerColor(kLoopControllers[i]);
        if (mirror) {
            color.setAlpha(110);
        }
        c->setPen(mirror ? QPen(color, 1.0, Qt::DotLine) : QPen(color, 1.5));
        c->setName(controllerName(kLoopControllers[i]));
        pool.push_back(c);
    }
    return pool[index];
}

void LoopNyquist::setLoop(int i, const LoopResponse& r, const LoopMargins* margins) {
    Loop& l = m_loops[i];
    l.raw = r.nyquist;
    l.reach = QRectF();
    for (const QVector<QPointF>& points : r.nyquist) {
        for (const QPointF& p : points) {
            if (std::hypot(p.x() + 1.0, p.y()) <= kNyquistReach) { // with its mirror
                l.reach = unite(l.reach, QRectF(QPointF(p.x(), -std::abs(p.y())),
                                                QPointF(p.x(), std::abs(p.y()))));
            }
        }
    }
    l.marked = margins != nullptr && margins->sensitivityPeak > 0.0;
    if (l.marked) {
        l.msRadius = 1.0 / margins->sensitivityPeak;
        l.msCircle->data()->set(circle(-1.0, 0.0, l.msRadius), true);
    }
    // Drawn by fitRanges(), which follows.
}

void LoopNyquist::drawLoop(int i) {
    Loop& l = m_loops[i];
    const QCPRange x = m_plot->xAxis->range(), y = m_plot->yAxis->range();
    const QRectF view(QPointF(x.lower - 0.25 * x.size(), y.lower - 0.25 * y.size()),
                      QPointF(x.upper + 0.25 * x.size(), y.upper + 0.25 * y.size()));
    for (const bool mirror : {false, true}) {
        std::vector<QVector<QCPCurveData>> parts;
        for (const QVector<QPointF>& points : l.raw) {
            clipPolyline(points, mirror, view, parts);
        }
        for (std::size_t k = 0; k < parts.size(); ++k) {
            piece(i, k, mirror)->data()->set(parts[k], true);
        }
        std::vector<QCPCurve*>& pool = mirror ? l.mirrors : l.pieces;
        for (std::size_t k = parts.size(); k < pool.size(); ++k) {
            pool[k]->data()->clear();
        }
        (mirror ? l.usedMirrors : l.used) = static_cast<int>(parts.size());
    }
    show(i);
}

void LoopNyquist::show(int i) {
    Loop& l = m_loops[i];
    for (std::size_t k = 0; k < l.pieces.size(); ++k) {
        l.pieces[k]->setVisible(l.visible && static_cast<int>(k) < l.used);
    }
    for (std::size_t k = 0; k < l.mirrors.size(); ++k) {
        l.mirrors[k]->setVisible(l.visible && static_cast<int>(k) < l.usedMirrors);
    }
    l.msCircle->setVisible(l.visible && l.marked);
}

void LoopNyquist::setLoopVisible(int i, bool visible) {
    m_loops[i].visible = visible;
    show(i);
}

std::vector<QCPCurve*> LoopNyquist::pieces(int i) const {
    const Loop& l = m_loops[i];
    return std::vector<QCPCurve*>(l.pieces.begin(), l.pieces.begin() + l.used);
}

void LoopNyquist::fitRanges() {
    QRectF box = unite(around(0.0, 0.0, 1.0), around(-1.0, 0.0, 0.2)); // unit circle and −1
    for (const Loop& l : m_loops) {
        if (!l.visible) {
            continue;
        }
        box = unite(box, l.reach);
        if (l.marked) {
            box = unite(box, around(-1.0, 0.0, l.msRadius));
        }
    }
    // Padded and rounded out to halves: a slider drag that moves the curves a little leaves
    // the view (and so the axes) as they are, and only the curves are drawn again.
    const double pad = 0.06 * std::max(box.width(), box.height());
    auto down = [](double v) { return 0.5 * std::floor(2.0 * v); };
    auto up = [](double v) { return 0.5 * std::ceil(2.0 * v); };
    m_window = QRectF(QPointF(down(box.left() - pad), down(box.top() - pad)),
                      QPointF(up(box.right() + pad), up(box.bottom() + pad)));
    m_fitted = true;
    keepAspect();
    redraw();
}

void LoopNyquist::redraw() {
    for (int i = 0; i < kLoops; ++i) {
        drawLoop(i);
    }
}

bool LoopNyquist::keepAspect() {
    QCPAxisRect* rect = m_plot->axisRect();
    const QCPRange x = m_plot->xAxis->range(), y = m_plot->yAxis->range();
    m_adjusting = true; // one redraw at the end, not one per range set
    if (!m_fitted) {    // panned or zoomed: keep the scales equal
        m_plot->yAxis->setScaleRatio(m_plot->xAxis, 1.0);
    } else {
        m_plot->xAxis->setRange(m_window.left(), m_window.right());
        m_plot->yAxis->setRange(m_window.top(), m_window.bottom());
        // The whole window in view at equal scales (once laid out): the tighter direction
        // decides, the other one widens.
        if (rect->width() > 0 && rect->height() > 0) {
            if (m_window.width() / rect->width() >= m_window.height() / rect->height()) {
                m_plot->yAxis->setScaleRatio(m_plot->xAxis, 1.0);
            } else {
                m_plot->xAxis->setScaleRatio(m_plot->yAxis, 1.0);
            }
        }
    }
    m_adjusting = false;
    return m_plot->xAxis->range() != x || m_plot->yAxis->range() != y;
}

} // namespace armtune::ui
