// The pinned designs on the response plots: each pin's responses in a lighter tone of their
// controllers' colours and the pin's dash pattern, under the current curves (on the "main"
// layer, which a drag of the current design does not redraw), one legend entry a pin, their
// values in the hover read-out.

#include "response_plots.h"

#include "colors.h"

#include <qcustomplot.h>

#include <algorithm>
#include <cmath>

namespace armtune::ui {

void ResponsePlots::setPins(const std::vector<Pin>& pins) {
    // A pin gone leaves with its graphs (out of the legend first: the legend is not the plot's
    // default one, so removing a graph would leave its item behind).
    for (auto it = m_pins.begin(); it != m_pins.end();) {
        const bool kept =
            std::any_of(pins.begin(), pins.end(), [&it](const Pin& p) { return p.id == it->id; });
        if (kept) {
            ++it;
        } else {
            removePinned(*it);
            it = m_pins.erase(it);
        }
    }
    std::vector<PinnedCurves> ordered;
    for (const Pin& pin : pins) {
        auto found = std::find_if(m_pins.begin(), m_pins.end(),
                                  [&pin](const PinnedCurves& p) { return p.id == pin.id; });
        PinnedCurves curves;
        if (found != m_pins.end()) {
            curves = *found;
        } else {
            curves.id = pin.id;
            curves.slot = pin.slot;
            curves.evaluation = pin.evaluation;
            buildPinned(curves);
        }
        curves.name = pin.name;
        ordered.push_back(curves);
    }
    m_pins = std::move(ordered);
    m_pinsSampled.clear();
    updateVisibility();
    refitUnlessZoomed();
    refreshHover();
    refreshData();
    replot();
}

void ResponsePlots::buildPinned(PinnedCurves& pin) {
    for (int q = 0; q < 3; ++q) {
        QCPAxisRect* rect = m_rects[static_cast<std::size_t>(q)];
        for (Controller c : kControllers) {
            for (Plant p : kPlants) {
                QCPGraph* g =
                    m_plot->addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
                g->setPen(pinnedPen(c, pin.slot));
                g->setAdaptiveSampling(false); // decimated by fillCurve()
                if (q == static_cast<int>(Quantity::Torque)) {
                    g->setLineStyle(QCPGraph::lsStepLeft);
                }
                g->removeFromLegend();
                g->setLayer(QStringLiteral("main")); // under the current design's curves
                g->setVisible(false);
                pin.graphs[static_cast<std::size_t>(q)][static_cast<std::size_t>(c)]
                          [static_cast<std::size_t>(p)] = g;
            }
        }
    }
    QCPAxisRect* rect = m_rects[static_cast<int>(Quantity::Angle)];
    pin.entry = m_plot->addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
    pin.entry->setPen(pinLegendPen(pin.slot));
    pin.entry->removeFromLegend();
    pin.entry->setLayer(QStringLiteral("main"));
    pin.entry->setVisible(false);
}

void ResponsePlots::removePinned(PinnedCurves& pin) {
    if (m_legend->hasItemWithPlottable(pin.entry)) {
        m_legend->removeItem(m_legend->itemWithPlottable(pin.entry));
    }
    m_plot->removeGraph(pin.entry);
    for (auto& controllers : pin.graphs) {
        for (auto& plants : controllers) {
            for (QCPGraph* g : plants) {
                m_plot->removeGraph(g);
            }
        }
    }
    pin.entry = nullptr;
    pin.graphs = {};
}

QCPGraph* ResponsePlots::pinnedGraph(int pin, Quantity q, Controller c, Plant p) const {
    if (pin < 0 || pin >= pinCount()) {
        return nullptr;
    }
    return m_pins[static_cast<std::size_t>(pin)].graphs[static_cast<std::size_t>(
        q)][static_cast<std::size_t>(c)][static_cast<std::size_t>(p)];
}

QCPGraph* ResponsePlots::pinLegendEntry(int pin) const {
    return pin >= 0 && pin < pinCount() ? m_pins[static_cast<std::size_t>(pin)].entry : nullptr;
}

QString ResponsePlots::pinsShownKey() const {
    QString key;
    for (const PinnedCurves& pin : m_pins) {
        key += QStringLiteral("|%1:%2:").arg(pin.id).arg(pin.name);
        for (Controller c : kControllers) {
            for (Plant p : kPlants) {
                key += QLatin1Char(shownAs(pin.evaluation.get(), c, p));
            }
        }
    }
    return key;
}

void ResponsePlots::updatePinsVisibility() {
    for (PinnedCurves& pin : m_pins) {
        bool any = false;
        for (Controller c : kControllers) {
            for (Plant p : kPlants) {
                const bool shown = shownAs(pin.evaluation.get(), c, p) != '0';
                any = any || shown;
                // With both plants, the linear model's thinner (the current design's is dashed).
                const double width = m_mode == PlantMode::Both && p == Plant::Linear ? 0.8 : 1.3;
                for (int q = 0; q < 3; ++q) {
                    QCPGraph* g =
                        pin.graphs[static_cast<std::size_t>(q)][static_cast<std::size_t>(c)]
                                  [static_cast<std::size_t>(p)];
                    g->setPen(pinnedPen(c, pin.slot, width));
                    g->setVisible(shown);
                    if (!shown) {
                        g->data()->clear();
                    }
                }
            }
        }
        pin.entry->setName(pinLegendName(pin.name));
        pin.entry->setVisible(any);
    }
}

void ResponsePlots::addPinsToLegend() {
    for (const PinnedCurves& pin : m_pins) {
        if (pin.entry->visible()) {
            pin.entry->addToLegend(m_legend);
        }
    }
}

void ResponsePlots::refreshPins() {
    // The pins do not change with the current design: they are sampled again only for a new
    // view, size, resolution or visibility, not on every evaluation of a drag.
    std::vector<double> key{static_cast<double>(columns())};
    for (const QCPAxisRect* rect : m_rects) {
        key.push_back(rect->height());
        for (QCPAxis::AxisType a : {QCPAxis::atBottom, QCPAxis::atLeft}) {
            key.push_back(rect->axis(a)->range().lower);
            key.push_back(rect->axis(a)->range().upper);
        }
    }
    for (const QChar ch : m_shownKey) {
        key.push_back(ch.unicode());
    }
    if (key == m_pinsSampled) {
        return;
    }
    m_pinsSampled = key;
    for (PinnedCurves& pin : m_pins) {
        for (Controller c : kControllers) {
            for (Plant p : kPlants) {
                const Response& r = pin.evaluation->response(c, p);
                for (int q = 0; q < 3; ++q) {
                    QCPGraph* g =
                        pin.graphs[static_cast<std::size_t>(q)][static_cast<std::size_t>(c)]
                                  [static_cast<std::size_t>(p)];
                    if (!g->visible() || !r.result.ok()) {
                        g->data()->clear();
                        continue;
                    }
                    const auto quantity = static_cast<Quantity>(q);
                    const auto [t, y] = responseCurve(quantity, *r.result.value);
                    fillCurve(g, quantity, t, y, quantity == Quantity::Torque);
                }
            }
        }
    }
}

bool ResponsePlots::pinsCompleted() const {
    for (const PinnedCurves& pin : m_pins) {
        for (Controller c : kControllers) {
            for (Plant p : kPlants) {
                const char as = shownAs(pin.evaluation.get(), c, p);
                if (as == '1' || as == '2') {
                    return true;
                }
            }
        }
    }
    return false;
}

void ResponsePlots::widenByPins(int q, bool withDiverged, double& lo, double& hi) {
    // The pins' ranges change only with what is shown of them: scanned once for that, not on
    // every evaluation of a drag (a long response has a million points a trace).
    const QString key = pinsShownKey();
    if (key != m_pinRangesKey) {
        m_pinRangesKey = key;
        for (auto& ranges : m_pinRanges) {
            ranges.fill({INFINITY, -INFINITY});
        }
        for (const PinnedCurves& pin : m_pins) {
            for (Controller c : kControllers) {
                for (Plant p : kPlants) {
                    const char as = shownAs(pin.evaluation.get(), c, p);
                    if (as == '0') {
                        continue;
                    }
                    const SimulationResult& s = *pin.evaluation->response(c, p).result.value;
                    for (int quantity = 0; quantity < 3; ++quantity) {
                        // [0]: the completed responses; [1]: with the diverged ones.
                        auto& ranges = m_pinRanges[static_cast<std::size_t>(quantity)];
                        for (const double v :
                             responseCurve(static_cast<Quantity>(quantity), s).second) {
                            if (!std::isfinite(v)) {
                                continue;
                            }
                            for (std::size_t k = as == 'd' ? 1 : 0; k < 2; ++k) {
                                ranges[k].first = std::min(ranges[k].first, v);
                                ranges[k].second = std::max(ranges[k].second, v);
                            }
                        }
                    }
                }
            }
        }
    }
    const auto& range = m_pinRanges[static_cast<std::size_t>(q)][withDiverged ? 1 : 0];
    lo = std::min(lo, range.first);
    hi = std::max(hi, range.second);
}

void ResponsePlots::pinsHover(Quantity q, double t, QStringList& plain, QStringList& rich) const {
    // One entry a pin, its controllers after its name: "A: Deadbeat 0.5, LQR 0.49".
    for (const PinnedCurves& pin : m_pins) {
        const Evaluation& e = *pin.evaluation;
        QStringList plainValues, richValues;
        for (Controller c : kControllers) {
            QStringList values;
            for (Plant p : kPlants) {
                if (shownAs(&e, c, p) != '0') {
                    values << hoverValue(q, *e.response(c, p).result.value, e.input.period, t);
                }
            }
            if (values.isEmpty()) {
                continue;
            }
            const QString name = controllerShortName(c);
            const QString joined = values.join(QStringLiteral(" | "));
            plainValues << name + QLatin1Char(' ') + joined;
            richValues << QStringLiteral("<span style=\"color:%1\">%2</span>&nbsp;%3")
                              .arg(controllerColor(c).name(), name.toHtmlEscaped(),
                                   joined.toHtmlEscaped());
        }
        if (!plainValues.isEmpty()) {
            plain << pin.name + QStringLiteral(": ") + plainValues.join(QStringLiteral(", "));
            rich << QStringLiteral("<i>%1:</i> ").arg(pin.name.toHtmlEscaped()) +
                        richValues.join(QStringLiteral(", "));
        }
    }
}

} // namespace armtune::ui
