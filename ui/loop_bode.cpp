#include "loop_bode.h"

#include "colors.h"
#include "curve_layer.h"
#include "format.h"
#include "pins.h"

#include <qcustomplot.h>

#include <algorithm>
#include <cmath>

namespace armtune::ui {

namespace {

/// The magnitude axis holds the curves within these (dB): beyond, a resonance's peak.
constexpr double kShownDbLow = -100.0, kShownDbHigh = 40.0;
/// The odd multiples of 180° drawn: 180° (k = 1) down to −1260° (k = −3).
constexpr int kFirstHalfTurn = -3, kLastHalfTurn = 1;

/// y at x on the curve (xs ascending), linear in log x between its points.
double valueAt(const QVector<double>& xs, const QVector<double>& ys, double x) {
    const auto it = std::lower_bound(xs.begin(), xs.end(), x);
    if (it == xs.begin()) {
        return ys.front();
    }
    if (it == xs.end()) {
        return ys.back();
    }
    const auto i = static_cast<int>(it - xs.begin());
    if (xs[i] == x) {
        return ys[i];
    }
    const double t = std::log(x / xs[i - 1]) / std::log(xs[i] / xs[i - 1]);
    return ys[i - 1] + t * (ys[i] - ys[i - 1]);
}

QFont labelFont(const QWidget* w) { return QFont(w->font().family(), 8); }

/// A line item whose positions are in the data coordinates of `rect`.
template <class Item> Item* itemOn(QCustomPlot* plot, QCPAxisRect* rect) {
    auto* item = new Item(plot);
    item->setClipAxisRect(rect);
    for (QCPItemPosition* p : item->positions()) {
        p->setAxisRect(rect);
        p->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
    }
    return item;
}

} // namespace

LoopBode::LoopBode(QWidget* parent) {
    m_plot = new QCustomPlot(parent);
    m_plot->setObjectName("bodePlot");
    m_plot->setMinimumSize(200, 160); // beside the Nyquist plot in a 360 px column
    // Wide antialiased pens through Qt's stroker are slow (ResponsePlots does the same).
    m_plot->setPlottingHint(QCP::phFastPolylines, true);
    buildAxes();
    m_curves = std::make_unique<CurveLayer>(m_plot);
    buildGuides();
    for (int i = 0; i < kLoops; ++i) {
        buildLoop(i);
    }
    setBand(m_lowest, m_nyquist);
    fitRanges();
    QObject::connect(m_plot, &QCustomPlot::afterLayout, m_plot, [this] { layoutLabels(); });
    QObject::connect(m_plot, &QCustomPlot::mouseDoubleClick, m_plot, [this](QMouseEvent*) {
        setBand(m_lowest, m_nyquist);
        fitRanges();
        m_plot->replot(QCustomPlot::rpQueuedReplot);
    });
}

LoopBode::~LoopBode() = default;

void LoopBode::replot() { m_curves->replot(); }

void LoopBode::buildAxes() {
    m_plot->plotLayout()->clear();
    auto* group = new QCPMarginGroup(m_plot);
    m_magnitudeRect = new QCPAxisRect(m_plot);
    m_phaseRect = new QCPAxisRect(m_plot);
    m_plot->plotLayout()->addElement(0, 0, m_magnitudeRect);
    m_plot->plotLayout()->addElement(1, 0, m_phaseRect);
    const QFont font = labelFont(m_plot);
    for (QCPAxisRect* rect : {m_magnitudeRect, m_phaseRect}) {
        rect->setMarginGroup(QCP::msLeft | QCP::msRight, group);
        rect->setRangeDrag(Qt::Horizontal | Qt::Vertical);
        rect->setRangeZoom(Qt::Horizontal | Qt::Vertical);
        QCPAxis* x = rect->axis(QCPAxis::atBottom);
        x->setScaleType(QCPAxis::stLogarithmic);
        x->setTicker(QSharedPointer<QCPAxisTickerLog>(new QCPAxisTickerLog));
        x->setNumberFormat("g");
        for (QCPAxis* a : {x, rect->axis(QCPAxis::atLeft)}) {
            a->setTickLabelFont(font);
            a->setLabelFont(font);
        }
    }
    m_magnitudeRect->axis(QCPAxis::atBottom)->setTickLabels(false);
    m_magnitudeRect->axis(QCPAxis::atLeft)->setLabel(QObject::tr("|L| (dB)"));
    m_magnitudeRect->axis(QCPAxis::atLeft)->ticker()->setTickCount(4); // a small plot in a dock
    m_phaseRect->axis(QCPAxis::atLeft)->setLabel(QObject::tr("∠L (°)"));
    m_phaseRect->axis(QCPAxis::atBottom)->setLabel(QObject::tr("ω (rad/s)"));
    auto ticker = QSharedPointer<QCPAxisTickerFixed>(new QCPAxisTickerFixed);
    ticker->setTickStep(90.0);
    ticker->setScaleStrategy(QCPAxisTickerFixed::ssMultiples);
    ticker->setTickCount(4);
    m_phaseRect->axis(QCPAxis::atLeft)->setTicker(ticker);
    // One frequency axis.
    QCPAxis* top = m_magnitudeRect->axis(QCPAxis::atBottom);
    QCPAxis* bottom = m_phaseRect->axis(QCPAxis::atBottom);
    QObject::connect(top, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), bottom,
                     qOverload<const QCPRange&>(&QCPAxis::setRange));
    QObject::connect(bottom, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), top,
                     qOverload<const QCPRange&>(&QCPAxis::setRange));
    m_plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
}

void LoopBode::buildGuides() {
    auto horizontal = [this](QCPAxisRect* rect, double y) {
        auto* line = itemOn<QCPItemStraightLine>(m_plot, rect);
        line->point1->setCoords(1.0, y);
        line->point2->setCoords(10.0, y);
        line->setPen(QPen(colors::reference(), 1.0));
        line->setLayer("main"); // fixed: drawn with the axes
    };
    horizontal(m_magnitudeRect, 0.0);
    for (int k = kFirstHalfTurn; k <= kLastHalfTurn; ++k) {
        horizontal(m_phaseRect, -180.0 + 360.0 * k);
    }
    for (std::size_t i = 0; i < 2; ++i) {
        auto* line = itemOn<QCPItemStraightLine>(m_plot, i == 0 ? m_magnitudeRect : m_phaseRect);
        line->setPen(QPen(colors::guide(), 1.0, Qt::DashLine));
        m_nyquistLines[i] = line;
    }
    for (std::size_t i = 0; i < 2; ++i) {
        QCPAxisRect* rect = i == 0 ? m_magnitudeRect : m_phaseRect;
        auto* line = itemOn<QCPItemStraightLine>(m_plot, rect);
        line->setPen(QPen(colors::requirement(), 1.2, Qt::DashDotLine));
        line->setVisible(false);
        m_bounds[i] = line;
        auto* text = itemOn<QCPItemText>(m_plot, rect);
        text->position->setTypeX(QCPItemPosition::ptAxisRectRatio);
        text->setPositionAlignment(Qt::AlignLeft | (i == 0 ? Qt::AlignTop : Qt::AlignBottom));
        text->setFont(labelFont(m_plot));
        text->setColor(colors::requirement());
        text->setPadding(QMargins(3, 1, 3, 1));
        text->setVisible(false);
        m_boundTexts[i] = text;
    }
    // Bottom right of the magnitude: the margins' labels are on its top edge and on the phase's
    // edges, and |L| near π/T is rarely low.
    m_nyquistText = itemOn<QCPItemText>(m_plot, m_magnitudeRect);
    m_nyquistText->position->setTypeY(QCPItemPosition::ptAxisRectRatio);
    m_nyquistText->setPositionAlignment(Qt::AlignRight | Qt::AlignBottom);
    m_nyquistText->setText(QObject::tr("π/T"));
    m_nyquistText->setFont(labelFont(m_plot));
    m_nyquistText->setColor(colors::guide());
    m_nyquistText->setPadding(QMargins(2, 1, 3, 1));
}

void LoopBode::setMarginBounds(std::optional<double> gainMargin,
                               std::optional<double> phaseMargin) {
    const std::optional<double> y[2] = {
        gainMargin ? std::optional<double>(-20.0 * std::log10(*gainMargin)) : std::nullopt,
        phaseMargin ? std::optional<double>(-180.0 + *phaseMargin) : std::nullopt};
    for (std::size_t i = 0; i < 2; ++i) {
        if (y[i]) {
            m_bounds[i]->point1->setCoords(1.0, *y[i]);
            m_bounds[i]->point2->setCoords(10.0, *y[i]);
            m_boundTexts[i]->position->setCoords(0.01, *y[i]);
        }
        m_bounds[i]->setVisible(y[i].has_value());
        m_boundTexts[i]->setVisible(y[i].has_value());
    }
    if (gainMargin) {
        m_boundTexts[0]->setText(QObject::tr("GM ≥ %1").arg(*gainMargin, 0, 'g', 4));
    }
    if (phaseMargin) {
        m_boundTexts[1]->setText(QObject::tr("PM ≥ %1°").arg(*phaseMargin, 0, 'g', 4));
    }
}

void LoopBode::buildLoop(int i) {
    Loop& l = m_loops[i];
    const QColor color = controllerColor(kLoopControllers[i]);
    auto graph = [&](QCPAxisRect* rect) {
        QCPGraph* g = m_plot->addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
        g->setPen(QPen(color, 1.5));
        g->setName(controllerName(kLoopControllers[i]));
        return g;
    };
    auto dots = [&](QCPAxisRect* rect) {
        QCPGraph* g = graph(rect);
        g->setLineStyle(QCPGraph::lsNone);
        g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, color, Qt::white, 7));
        return g;
    };
    l.magnitude = graph(m_magnitudeRect);
    l.phase = graph(m_phaseRect);
    l.crossMagnitude = dots(m_magnitudeRect);
    l.crossPhase = dots(m_phaseRect);
    auto text = [&](QCPAxisRect* rect) {
        auto* t = itemOn<QCPItemText>(m_plot, rect);
        t->setFont(labelFont(m_plot));
        t->setColor(color.darker(130));
        t->setBrush(colors::labelBackground());
        t->setPadding(QMargins(3, 1, 3, 1));
        t->position->setTypeY(QCPItemPosition::ptAxisRectRatio); // on an edge, see placeLabel()
        t->setVisible(false);
        return t;
    };
    l.pmText = text(m_phaseRect);
    l.gmLine = itemOn<QCPItemLine>(m_plot, m_magnitudeRect);
    l.gmLine->setPen(QPen(color, 2.0));
    l.gmLine->setHead(QCPLineEnding(QCPLineEnding::esBar, 7));
    l.gmLine->setTail(QCPLineEnding(QCPLineEnding::esBar, 7));
    l.gmLine->setVisible(false);
    l.gmText = text(m_magnitudeRect);
}

QCPItemLine* LoopBode::phaseMarginLine(int i, std::size_t index) {
    Loop& l = m_loops[i];
    while (l.phaseMargins.size() <= index) {
        auto* line = itemOn<QCPItemLine>(m_plot, m_phaseRect);
        line->setPen(QPen(controllerColor(kLoopControllers[i]), 2.0));
        line->setHead(QCPLineEnding(QCPLineEnding::esBar, 7));
        line->setTail(QCPLineEnding(QCPLineEnding::esBar, 7));
        l.phaseMargins.push_back(line);
    }
    return l.phaseMargins[index];
}

void LoopBode::setLoop(int i, const LoopResponse& r, const LoopMargins* margins) {
    Loop& l = m_loops[i];
    l.magnitude->setData(r.frequency, r.magnitudeDb, true);
    l.phase->setData(r.frequency, r.phaseDeg, true);
    l.marked = margins != nullptr && !r.frequency.isEmpty();
    l.crossoverCount = 0;
    if (l.marked) {
        markCrossovers(i, r, *margins);
        markGainMargin(i, *margins);
    } else {
        l.crossMagnitude->data()->clear();
        l.crossPhase->data()->clear();
    }
    showMarkers(i);
}

void LoopBode::markCrossovers(int i, const LoopResponse& r, const LoopMargins& m) {
    Loop& l = m_loops[i];
    QVector<double> w, zero, phase;
    l.pmText->setText(QString());
    for (const Crossover& c : m.crossovers) {
        const double at = valueAt(r.frequency, r.phaseDeg, c.frequency);
        QCPItemLine* line = phaseMarginLine(i, w.size());
        line->start->setCoords(c.frequency, at - c.phaseMargin);
        line->end->setCoords(c.frequency, at);
        w << c.frequency;
        zero << 0.0;
        phase << at;
        if (m.phaseMarginFrequency && c.frequency == *m.phaseMarginFrequency) {
            // On the edge beyond the segment's −180° end, away from the curve.
            l.pmText->setText(QObject::tr("PM %1").arg(formatDegrees(c.phaseMargin)));
            placeLabel(l.pmText, c.frequency, c.phaseMargin < 0.0);
        }
    }
    l.crossMagnitude->setData(w, zero, true);
    l.crossPhase->setData(w, phase, true);
    l.crossoverCount = static_cast<int>(w.size());
}

void LoopBode::markGainMargin(int i, const LoopMargins& m) {
    Loop& l = m_loops[i];
    if (!m.gainMargin) {
        l.gmText->setText(QString());
        return;
    }
    const bool atZero = *m.gainMarginFrequency <= 0.0;
    const double w = atZero ? m_lowest : *m.gainMarginFrequency;
    const double db = -20.0 * std::log10(*m.gainMargin);
    l.gmLine->start->setCoords(w, db);
    l.gmLine->end->setCoords(w, 0.0);
    l.gmText->setText(atZero ? QObject::tr("GM %1 at ω = 0").arg(formatValue(*m.gainMargin, 3))
                             : QObject::tr("GM %1").arg(formatValue(*m.gainMargin, 3)));
    placeLabel(l.gmText, w, db < 0.0); // on the edge beyond 0 dB, away from the curve
}

void LoopBode::setPinnedLoops(const std::vector<PinnedLoops>& pins) {
    for (const auto& loops : m_pinned) {
        for (const auto& graphs : loops) {
            for (QCPGraph* g : graphs) {
                m_plot->removeGraph(g);
            }
        }
    }
    m_pinned.clear();
    for (const PinnedLoops& pin : pins) {
        std::array<std::array<QCPGraph*, 2>, kLoops> loops{};
        for (int i = 0; i < kLoops; ++i) {
            const LoopResponse& r = pin.responses[static_cast<std::size_t>(i)];
            int part = 0;
            for (QCPAxisRect* rect : {m_magnitudeRect, m_phaseRect}) {
                QCPGraph* g =
                    m_plot->addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
                g->setPen(pinnedPen(kLoopControllers[i], pin.slot, 1.3));
                g->setLayer(QStringLiteral("main")); // under the current loops
                g->setData(r.frequency, part == 0 ? r.magnitudeDb : r.phaseDeg, true);
                g->setVisible(m_loops[static_cast<std::size_t>(i)].visible);
                loops[static_cast<std::size_t>(i)][static_cast<std::size_t>(part++)] = g;
            }
        }
        m_pinned.push_back(loops);
    }
    m_curves->invalidate(); // "main" changed: the next replot draws it
}

void LoopBode::showMarkers(int i) {
    Loop& l = m_loops[i];
    const bool on = l.visible && l.marked;
    for (QCPGraph* g : {l.magnitude, l.phase}) {
        g->setVisible(l.visible);
    }
    for (const auto& loops : m_pinned) {
        for (QCPGraph* g : loops[static_cast<std::size_t>(i)]) {
            if (g->visible() != l.visible) {
                g->setVisible(l.visible);
                m_curves->invalidate();
            }
        }
    }
    for (QCPGraph* g : {l.crossMagnitude, l.crossPhase}) {
        g->setVisible(on);
    }
    for (std::size_t k = 0; k < l.phaseMargins.size(); ++k) {
        l.phaseMargins[k]->setVisible(on && static_cast<int>(k) < l.crossoverCount);
    }
    l.pmText->setVisible(on && l.crossoverCount > 0 && !l.pmText->text().isEmpty());
    const bool gm = on && !l.gmText->text().isEmpty();
    l.gmLine->setVisible(gm);
    l.gmText->setVisible(gm);
    layoutLabels();
}

void LoopBode::layoutLabels() {
    // The LQR's label one line inside when the deadbeat's is on the same edge.
    auto lane = [](const QCPItemText* first, QCPItemText* second, const QCPAxisRect* rect) {
        const bool top = second->positionAlignment() & Qt::AlignTop;
        double y = top ? 0.0 : 1.0;
        if (first->visible() && second->visible() &&
            top == bool(first->positionAlignment() & Qt::AlignTop)) {
            const double line = QFontMetrics(second->font()).height() + 3.0;
            const double height = rect->height() > 0 ? rect->height() : 120.0; // not laid out
            y += (top ? 1.0 : -1.0) * std::min(0.45, line / height);
        }
        second->position->setCoords(second->position->coords().x(), y);
    };
    lane(m_loops[0].pmText, m_loops[1].pmText, m_phaseRect);
    lane(m_loops[0].gmText, m_loops[1].gmText, m_magnitudeRect);
}

void LoopBode::setLoopVisible(int i, bool visible) {
    m_loops[i].visible = visible;
    showMarkers(i);
}

void LoopBode::setBand(double lowest, double nyquist) {
    m_lowest = lowest;
    m_nyquist = nyquist;
    // A little room on both sides: the marks at the ends (a gain margin at ω = 0 is drawn at
    // `lowest`, one at π/T on its line) stay off the axes.
    m_magnitudeRect->axis(QCPAxis::atBottom)->setRange(lowest / 1.08, nyquist * 1.08);
    for (QCPItemStraightLine* line : m_nyquistLines) {
        line->point1->setCoords(nyquist, 0.0);
        line->point2->setCoords(nyquist, 1.0);
    }
    m_nyquistText->position->setCoords(nyquist, 1.0);
}

void LoopBode::placeLabel(QCPItemText* text, double x, bool top) const {
    const double span = std::log(m_nyquist * 1.08 * 1.08 / m_lowest);
    const bool right = std::log(x * 1.08 / m_lowest) < 0.6 * span; // text to the right of x
    text->position->setCoords(x, top ? 0.0 : 1.0);
    text->setPositionAlignment((right ? Qt::AlignLeft : Qt::AlignRight) |
                               (top ? Qt::AlignTop : Qt::AlignBottom));
}

void LoopBode::fitRanges() {
    double dbLow = -10.0, dbHigh = 10.0; // 0 dB always in view, with room
    double degLow = HUGE_VAL, degHigh = -HUGE_VAL;
    // A pin's loop within the current band: one sampled at another period reaches beyond π/T.
    const QCPRange band(m_lowest / 1.08, m_nyquist * 1.08);
    auto widen = [&](const QCPGraph* magnitude, const QCPGraph* phase, bool clip) {
        for (auto it = magnitude->data()->constBegin(); it != magnitude->data()->constEnd(); ++it) {
            if (!clip || band.contains(it->key)) {
                dbLow = std::min(dbLow, std::max(it->value, kShownDbLow));
                dbHigh = std::max(dbHigh, std::min(it->value, kShownDbHigh));
            }
        }
        for (auto it = phase->data()->constBegin(); it != phase->data()->constEnd(); ++it) {
            if (!clip || band.contains(it->key)) {
                degLow = std::min(degLow, it->value);
                degHigh = std::max(degHigh, it->value);
            }
        }
    };
    for (const auto& loops : m_pinned) {
        for (const auto& graphs : loops) {
            if (graphs[0]->visible()) {
                widen(graphs[0], graphs[1], true);
            }
        }
    }
    for (const Loop& l : m_loops) {
        if (!l.visible) {
            continue;
        }
        widen(l.magnitude, l.phase, false);
        for (int k = 0; l.marked && k < l.crossoverCount; ++k) { // the margins' ends at ±180°
            degLow = std::min(degLow, l.phaseMargins[k]->start->coords().y());
            degHigh = std::max(degHigh, l.phaseMargins[k]->start->coords().y());
        }
    }
    if (degLow > degHigh) {
        degLow = -270.0;
        degHigh = 0.0;
    }
    // At least one odd multiple of 180° (the −180° line of the phase margins) in view.
    const double first = 360.0 * std::ceil((degLow - 180.0) / 360.0) + 180.0; // >= degLow
    if (first > degHigh) { // none in [degLow, degHigh]: reach the nearer one
        if (first - degHigh < degLow - (first - 360.0)) {
            degHigh = first;
        } else {
            degLow = first - 360.0;
        }
    }
    m_magnitudeRect->axis(QCPAxis::atLeft)
        ->setRange(10.0 * std::floor((dbLow - 3.0) / 10.0),
                   10.0 * std::ceil((dbHigh + 3.0) / 10.0));
    m_phaseRect->axis(QCPAxis::atLeft)
        ->setRange(45.0 * std::floor((degLow - 10.0) / 45.0),
                   45.0 * std::ceil((degHigh + 10.0) / 45.0));
}

} // namespace armtune::ui
