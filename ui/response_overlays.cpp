// The overlays of the response plots: disturbance markers, the time cursor, the hover read-out.

#include "response_plots.h"

#include "colors.h"
#include "format.h"
#include "plot_items.h"

#include <qcustomplot.h>

#include <QFontMetrics>
#include <QLabel>

#include <algorithm>
#include <cmath>

namespace armtune::ui {

namespace {

const char* kAxisNames[3] = {"θ (rad)", "ω (rad/s)", "u (N m)"};

/// "+10 %", "−0.05 rad", "+0.02 N m step", "+0.02 N m, 0.3 s"; "+10 % of θr = 0: none" for a
/// percentage of a zero setpoint, which is 0 rad (issue 19.23).
QString markerLabel(const Disturbance& d, double setpoint) {
    const QString sign = d.size >= 0 ? QStringLiteral("+") : QStringLiteral("−");
    const QString magnitude = formatValue(
        std::abs(d.unit == DisturbanceUnit::FractionOfSetpoint ? d.size * 100 : d.size), 4);
    switch (d.kind) {
    case DisturbanceKind::OutputJump:
        if (d.unit == DisturbanceUnit::FractionOfSetpoint && setpoint == 0.0 && d.size != 0.0) {
            return sign + magnitude + QStringLiteral(" % of θr = 0: none");
        }
        return sign + magnitude +
               (d.unit == DisturbanceUnit::FractionOfSetpoint ? QStringLiteral(" %")
                                                              : QStringLiteral(" rad"));
    case DisturbanceKind::TorqueStep:
        return sign + magnitude + QStringLiteral(" N m step");
    case DisturbanceKind::TorquePulse:
        break;
    }
    return sign + magnitude + QStringLiteral(" N m, %1 s").arg(formatValue(d.width, 3));
}

} // namespace

void ResponsePlots::updateMarkers() {
    const std::size_t count = m_evaluation ? m_evaluation->input.disturbances.size() : 0;
    // Reuse the items while the count is unchanged (a slider drag), rebuild otherwise.
    if (m_markers.size() != count) {
        rebuildMarkers(count);
    }
    if (!m_evaluation) {
        return;
    }
    const DesignInput& in = m_evaluation->input;
    // Where the simulation applies them (the same grid): a response that diverged before
    // an event hides neither its marker nor the others' (issue 11.3).
    const std::size_t n = responseSamples(in);
    fillDisturbanceGrid(in, n, m_grid);
    for (std::size_t i = 0; i < count; ++i) {
        const double t = static_cast<double>(m_grid.samples[i]) * in.period;
        const bool reached = m_grid.samples[i] <= n;
        for (QCPItemStraightLine* l : m_markers[i]) {
            l->point1->setCoords(t, 0.0);
            l->point2->setCoords(t, 1.0);
            l->setVisible(reached);
        }
        const bool pulse = reached && in.disturbances[i].kind == DisturbanceKind::TorquePulse;
        for (QCPItemRect* r : m_markerSpans[i]) {
            r->topLeft->setCoords(t, 1.0);
            r->bottomRight->setCoords(static_cast<double>(m_grid.ends[i]) * in.period, 0.0);
            r->setVisible(pulse);
        }
        const QString size = markerLabel(in.disturbances[i], in.setpoint);
        for (QCPItemText* text : m_markerText[i]) {
            text->setText(size);
            text->position->setCoords(t, 0.02);
            text->setVisible(reached);
        }
    }
    layoutMarkerLabels();
}

void ResponsePlots::layoutMarkerLabels() {
    // Labels of events close in time go one under the other (issue 19.15): each to the first
    // line where it clears the labels already there, in pixels at the current zoom.
    constexpr double kTop = 0.02; // of the plot's height
    constexpr int kGap = 4;       // px between labels on a line
    for (int q = 0; q < 3; ++q) {
        QCPAxisRect* rect = m_rects[q];
        const QCPAxis* time = rect->axis(QCPAxis::atBottom);
        std::vector<std::pair<double, QCPItemText*>> shown;
        for (const auto& texts : m_markerText) {
            QCPItemText* text = texts[static_cast<std::size_t>(q)];
            if (text->visible()) {
                shown.emplace_back(time->coordToPixel(text->position->coords().x()), text);
            }
        }
        std::stable_sort(shown.begin(), shown.end(),
                         [](const auto& a, const auto& b) { return a.first < b.first; });
        std::vector<double> lineEnds; // the right end of the last label on each line, px
        for (const auto& [left, text] : shown) {
            const QFontMetrics metrics(text->font());
            const QMargins pad = text->padding();
            const double width =
                metrics.horizontalAdvance(text->text()) + pad.left() + pad.right() + kGap;
            const double height = metrics.height() + pad.top() + pad.bottom();
            std::size_t line = 0;
            while (line < lineEnds.size() && lineEnds[line] > left) {
                ++line;
            }
            if (line == lineEnds.size()) {
                lineEnds.push_back(0.0);
            }
            lineEnds[line] = left + width;
            const double y =
                kTop + static_cast<double>(line) * height / std::max(1, rect->height());
            text->position->setCoords(text->position->coords().x(), y);
        }
    }
}

void ResponsePlots::rebuildMarkers(std::size_t count) {
    {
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
        for (const auto& spans : m_markerSpans) {
            for (QCPItemRect* r : spans) {
                m_plot->removeItem(r);
            }
        }
        m_markers.clear();
        m_markerText.clear();
        m_markerSpans.clear();
        for (std::size_t i = 0; i < count; ++i) {
            std::array<QCPItemStraightLine*, 3> lines{};
            for (int q = 0; q < 3; ++q) {
                QCPAxisRect* rect = m_rects[q];
                lines[static_cast<std::size_t>(q)] =
                    addStraightLine(m_plot, rect, QPen(colors::disturbance(), 1.0, Qt::DashLine));
            }
            m_markers.push_back(lines);
            std::array<QCPItemRect*, 3> spans{};
            for (int q = 0; q < 3; ++q) {
                QCPAxisRect* rect = m_rects[q];
                auto* r = new QCPItemRect(m_plot);
                r->setClipAxisRect(rect);
                for (QCPItemPosition* corner : {r->topLeft, r->bottomRight}) {
                    corner->setAxisRect(rect);
                    corner->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
                    corner->setTypeX(QCPItemPosition::ptPlotCoords);
                    corner->setTypeY(QCPItemPosition::ptAxisRectRatio);
                }
                r->setPen(Qt::NoPen);
                r->setBrush(colors::disturbanceSpan());
                r->setVisible(false);
                spans[static_cast<std::size_t>(q)] = r;
            }
            m_markerSpans.push_back(spans);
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
                text->setColor(colors::disturbance());
                text->setPadding(QMargins(3, 1, 3, 1));
                texts[static_cast<std::size_t>(q)] = text;
            }
            m_markerText.push_back(texts);
        }
    }
}

void ResponsePlots::buildTorqueOverlays() {
    QCPAxisRect* rect = m_rects[static_cast<int>(Quantity::Torque)];
    for (auto*& line : m_limitLines) {
        line = addStraightLine(m_plot, rect, QPen(colors::torqueLimit(), 1.0, Qt::DotLine));
        line->setVisible(false);
    }
    m_limitText = new QCPItemText(m_plot);
    m_limitText->setClipAxisRect(rect);
    m_limitText->position->setAxisRect(rect);
    m_limitText->position->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
    m_limitText->position->setTypeX(QCPItemPosition::ptAxisRectRatio);
    m_limitText->position->setTypeY(QCPItemPosition::ptPlotCoords);
    m_limitText->setPositionAlignment(Qt::AlignRight | Qt::AlignTop); // under the +u_max line
    m_limitText->setColor(colors::torqueLimit());
    m_limitText->setVisible(false);
    m_disturbanceTorque =
        m_plot->addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
    m_disturbanceTorque->setPen(QPen(colors::disturbance(), 1.0, Qt::DashDotLine));
    m_disturbanceTorque->setLineStyle(QCPGraph::lsStepLeft);
    m_disturbanceTorque->setName(tr("disturbance torque (u plot)"));
    m_disturbanceTorque->removeFromLegend();
    m_disturbanceTorque->setVisible(false);
}

void ResponsePlots::updateTorqueOverlays() {
    const DesignInput& in = m_evaluation->input;
    const bool limited = in.simulation.limitTorque;
    const double uMax = in.simulation.maxTorque;
    for (std::size_t i = 0; i < 2; ++i) {
        const double u = i == 0 ? uMax : -uMax;
        m_limitLines[i]->point1->setCoords(0.0, u);
        m_limitLines[i]->point2->setCoords(1.0, u);
        m_limitLines[i]->setVisible(limited);
    }
    m_limitText->setText(QStringLiteral("±u_max = %1 N m").arg(formatValue(uMax, 4)));
    m_limitText->position->setCoords(0.99, uMax);
    m_limitText->setVisible(limited);
    // The grid updateMarkers() filled: the torque each sample period adds, held.
    QVector<QCPGraphData> points;
    if (!m_grid.torque.empty()) {
        points.reserve(static_cast<int>(m_grid.torque.size()));
        for (std::size_t k = 0; k < m_grid.torque.size(); ++k) {
            if (k == 0 || k + 1 == m_grid.torque.size() ||
                m_grid.torque[k] != m_grid.torque[k - 1]) {
                points.push_back(
                    QCPGraphData(static_cast<double>(k) * in.period, m_grid.torque[k]));
            }
        }
    }
    m_disturbanceTorque->data()->set(points, true);
    m_disturbanceTorque->setVisible(!points.isEmpty());
}

namespace {

/// A label on `rect` at plot x and axis-rect-ratio y (or the other way round), in the
/// requirements' colour, hidden until it is placed.
QCPItemText* requirementLabel(QCustomPlot* plot, QCPAxisRect* rect, bool xInPlot) {
    auto* text = new QCPItemText(plot);
    text->setClipAxisRect(rect);
    text->position->setAxisRect(rect);
    text->position->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
    text->position->setTypeX(xInPlot ? QCPItemPosition::ptPlotCoords
                                     : QCPItemPosition::ptAxisRectRatio);
    text->position->setTypeY(xInPlot ? QCPItemPosition::ptAxisRectRatio
                                     : QCPItemPosition::ptPlotCoords);
    text->setColor(colors::requirement());
    text->setPadding(QMargins(3, 1, 3, 1));
    text->setVisible(false);
    return text;
}

} // namespace

void ResponsePlots::buildRequirementOverlays() {
    QCPAxisRect* angle = m_rects[static_cast<int>(Quantity::Angle)];
    QCPAxisRect* torque = m_rects[static_cast<int>(Quantity::Torque)];
    const QPen band(colors::requirement(), 1.0, Qt::DashLine);
    RequirementLines& r = m_requirementLines;
    for (auto*& line : r.settlingBand) {
        line = addStraightLine(m_plot, angle, band);
    }
    r.settlingTime = addStraightLine(m_plot, angle, QPen(colors::requirement(), 1.2));
    r.overshoot = addStraightLine(m_plot, angle, QPen(colors::requirement(), 1.2, Qt::DashDotLine));
    for (auto*& line : r.peakTorque) {
        line = addStraightLine(m_plot, torque, QPen(colors::requirement(), 1.2, Qt::DashDotLine));
    }
    for (QCPItemStraightLine* line : {r.settlingBand[0], r.settlingBand[1], r.settlingTime,
                                      r.overshoot, r.peakTorque[0], r.peakTorque[1]}) {
        line->setVisible(false);
    }
    r.settlingText = requirementLabel(m_plot, angle, true);
    r.settlingText->setPositionAlignment(Qt::AlignLeft | Qt::AlignBottom);
    r.torqueText = requirementLabel(m_plot, torque, false);
    r.torqueText->setPositionAlignment(Qt::AlignLeft | Qt::AlignBottom); // over the +|u| line
}

void ResponsePlots::updateRequirementOverlays() {
    const DesignInput& in = m_evaluation->input;
    RequirementLines& r = m_requirementLines;
    // The band of the metrics (section 6.3): 2 % of the step, of max(|theta_r|, 0.01) without.
    const double step = in.setpoint - in.simulation.initialAngle;
    const double scale =
        std::abs(step) > 0.0 ? std::abs(step) : std::max(std::abs(in.setpoint), 0.01);
    const double band = kSettlingBand * scale;
    const std::optional<double> settling =
        strictestBound(in.requirements, RequirementKind::Settling);
    for (std::size_t i = 0; i < 2; ++i) {
        const double y = in.setpoint + (i == 0 ? band : -band);
        r.settlingBand[i]->point1->setCoords(0.0, y);
        r.settlingBand[i]->point2->setCoords(1.0, y);
        r.settlingBand[i]->setVisible(settling.has_value());
    }
    if (settling) {
        r.settlingTime->point1->setCoords(*settling, 0.0);
        r.settlingTime->point2->setCoords(*settling, 1.0);
        r.settlingText->position->setCoords(*settling, 0.98);
        r.settlingText->setText(tr("settling ≤ %1 s").arg(formatValue(*settling, 4)));
    }
    r.settlingTime->setVisible(settling.has_value());
    r.settlingText->setVisible(settling.has_value());
    const std::optional<double> overshoot =
        strictestBound(in.requirements, RequirementKind::Overshoot);
    if (overshoot) {
        const double y = in.setpoint + (step < 0.0 ? -1.0 : 1.0) * *overshoot / 100.0 * scale;
        r.overshoot->point1->setCoords(0.0, y);
        r.overshoot->point2->setCoords(1.0, y);
    }
    r.overshoot->setVisible(overshoot.has_value());
    const std::optional<double> peak = strictestBound(in.requirements, RequirementKind::PeakTorque);
    for (std::size_t i = 0; i < 2; ++i) {
        if (peak) {
            const double u = i == 0 ? *peak : -*peak;
            r.peakTorque[i]->point1->setCoords(0.0, u);
            r.peakTorque[i]->point2->setCoords(1.0, u);
        }
        r.peakTorque[i]->setVisible(peak.has_value());
    }
    if (peak) {
        r.torqueText->position->setCoords(0.01, *peak);
        r.torqueText->setText(tr("|u| ≤ %1 N m").arg(formatValue(*peak, 4)));
    }
    r.torqueText->setVisible(peak.has_value());
}

std::optional<std::pair<double, double>> ResponsePlots::markerSpan(std::size_t i) const {
    if (i >= m_markerSpans.size() || !m_markerSpans[i][0]->visible()) {
        return std::nullopt;
    }
    const QCPItemRect* r = m_markerSpans[i][0];
    return std::pair{r->topLeft->coords().x(), r->bottomRight->coords().x()};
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
    m_hover = {q, t};
    if (!m_evaluation) {
        return;
    }
    // Compact, one entry a controller with its plants' values side by side, its name in its
    // colour: the values of all eight responses fit the three lines kept for them.
    const DesignInput& in = m_evaluation->input;
    const bool both = m_mode == PlantMode::Both;
    QStringList plain, rich;
    for (Controller c : kControllers) {
        QStringList values;
        for (Plant p : kPlants) {
            if (!graph(q, c, p)->visible()) {
                continue;
            }
            values << hoverValue(q, *m_evaluation->response(c, p).result.value, in.period, t);
        }
        if (!values.isEmpty()) {
            const QString name = controllerShortName(c);
            const QString joined = values.join(QStringLiteral(" | "));
            plain << name + QLatin1Char(' ') + joined;
            rich << QStringLiteral("<span style=\"color:%1\">%2</span>&nbsp;%3")
                        .arg(controllerColor(c).name(), name.toHtmlEscaped(),
                             joined.toHtmlEscaped());
        }
    }
    pinsHover(q, t, plain, rich);
    const QString head =
        QStringLiteral("t = %1 s, %2%3: ")
            .arg(formatValue(t, 4), QString::fromUtf8(kAxisNames[static_cast<int>(q)]),
                 both ? tr(", linear | nonlinear") : QString());
    m_hoverText = head + plain.join(QStringLiteral(" · "));
    m_readout->setText(head.toHtmlEscaped() + rich.join(QStringLiteral(" · ")));
}

QString ResponsePlots::hoverValue(Quantity q, const SimulationResult& s, double period, double t) {
    if (t > s.time.back() + period && s.status == SimulationStatus::Diverged) {
        return tr("diverged at %1 s").arg(formatValue(s.time.back(), 3));
    }
    const auto k = static_cast<std::size_t>(
        std::clamp(std::floor(t / period + 1e-9), 0.0, static_cast<double>(s.time.size() - 1)));
    const double v = q == Quantity::Angle      ? s.angle[k]
                     : q == Quantity::Velocity ? s.velocity[k]
                                               : s.torque[k];
    QString value = formatValue(v, 5);
    if (q == Quantity::Angle && k < s.measuredAngle.size()) {
        value += QStringLiteral(" (θm %1)").arg(formatValue(s.measuredAngle[k], 5));
    }
    return value;
}

QString ResponsePlots::hoverText() const { return m_hoverText; }

QString ResponsePlots::responseName(Controller c, Plant p) const {
    // "…, linear": with "(linear model)" two entries a row were wider than a 500 px export.
    // More than four controllers shown (those beyond the paper on): their short names, so that
    // three entries a row fit the plot at 1280 x 720.
    const QString name = m_shortNames ? controllerShortName(c) : controllerName(c);
    return m_mode == PlantMode::Both
               ? name + (p == Plant::Linear ? tr(", linear") : tr(", nonlinear"))
               : name;
}

void ResponsePlots::clearHover() {
    m_hover.reset();
    m_hoverText = tr("Hover over a plot to read the values; drag to pan, wheel to zoom, "
                     "double-click to reset.");
    m_readout->setText(m_hoverText);
}

void ResponsePlots::refreshHover() {
    if (m_hover) {
        hoverAt(m_hover->first, m_hover->second);
    }
}

bool ResponsePlots::eventFilter(QObject* watched, QEvent* event) {
    if (watched == m_plot && event->type() == QEvent::Leave) {
        clearHover();
    }
    return QWidget::eventFilter(watched, event);
}

} // namespace armtune::ui
