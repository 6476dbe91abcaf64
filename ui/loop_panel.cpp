#include "loop_panel.h"

#include "arm_model.h"
#include "colors.h"
#include "format.h"
#include "loop_bode.h"
#include "loop_nyquist.h"
#include "loop_response.h"

#include <qcustomplot.h>

#include <QLabel>
#include <QSplitter>
#include <QVBoxLayout>

namespace armtune::ui {

namespace {

QString lineHelp() {
    return LoopPanel::tr("The loop broken at the torque input, with the computation delay: gain "
                         "margin GM, phase margin PM of each gain crossover, delay margin DM (in "
                         "ms and in periods T), peak sensitivity Ms = max |1/(1 + L)|");
}

/// " at 31.42 rad/s" (" at ω = 0" for 0) when `frequencies`, else nothing.
QString at(double omega, bool frequencies) {
    if (!frequencies) {
        return QString();
    }
    return omega > 0.0 ? LoopPanel::tr(" at %1 rad/s").arg(formatValue(omega, 4))
                       : LoopPanel::tr(" at ω = 0");
}

/// "GM 1.387 · PM 28.0° · DM 26.9 ms (0.269 T) · Ms 3.585"; with `frequencies`, each margin's
/// frequency after it.
QString marginsText(const LoopMargins& m, bool frequencies) {
    QStringList parts;
    if (m.gainMargin) {
        parts << LoopPanel::tr("GM %1").arg(formatValue(*m.gainMargin, 4)) +
                     at(*m.gainMarginFrequency, frequencies);
    } else {
        parts << LoopPanel::tr("no finite GM");
    }
    if (m.phaseMargin) {
        QString pm = LoopPanel::tr("PM %1").arg(formatDegrees(*m.phaseMargin)) +
                     at(*m.phaseMarginFrequency, frequencies);
        for (const Crossover& c : m.crossovers) {
            if (c.frequency != *m.phaseMarginFrequency) {
                pm += QStringLiteral(", ") + formatDegrees(c.phaseMargin, true) +
                      at(c.frequency, frequencies);
            }
        }
        parts << pm;
        parts << LoopPanel::tr("DM %1 ms (%2 T)")
                     .arg(formatWhole(*m.delayMargin * 1e3), formatWhole(*m.delayMarginSamples));
    } else {
        parts << LoopPanel::tr("no gain crossover");
    }
    parts << LoopPanel::tr("Ms %1").arg(formatValue(m.sensitivityPeak, 4)) +
                 at(m.sensitivityPeakFrequency, frequencies);
    return parts.join(QStringLiteral(" · "));
}

/// The constant gain of the deadbeat or the LQR; null when it was not designed.
const Eigen::RowVector2d* gain(const Design& d, Controller c) {
    if (c == Controller::Deadbeat) {
        return d.deadbeat.ok() ? &d.deadbeat.value->K : nullptr;
    }
    return d.lqr.ok() ? &d.lqr.value->K : nullptr;
}

QString shortName(Controller c) {
    return c == Controller::Deadbeat ? LoopPanel::tr("Time-optimal") : LoopPanel::tr("LQR");
}

/// The margins of controller c, or the note that replaces them.
QString lineText(Controller c, const Evaluation& e, bool frequencies, bool& note) {
    const std::optional<LoopMargins>& m =
        c == Controller::Deadbeat ? e.margins.deadbeat : e.margins.lqr;
    const std::string& error =
        c == Controller::Deadbeat ? e.design.deadbeat.error : e.design.lqr.error;
    note = !m || !m->stable;
    if (!m) {
        return LoopPanel::tr("not designed, no loop: %1")
            .arg(error.empty() ? QStringLiteral("–") : QString::fromStdString(error));
    }
    if (!m->stable) {
        const double delay = e.input.sensor.delay;
        return delay > 0.0 ? LoopPanel::tr("the closed loop is unstable with the %1 ms "
                                           "computation delay: no margins")
                                 .arg(formatWhole(delay * 1e3, 4))
                           : LoopPanel::tr("the closed loop is unstable: no margins");
    }
    return marginsText(*m, frequencies);
}

} // namespace

LoopPanel::LoopPanel(QWidget* parent) : QWidget(parent) {
    setObjectName("loopPanel");
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->setSpacing(2);
    for (int i = 0; i < 2; ++i) {
        auto* line = new QLabel(this);
        line->setObjectName(QStringLiteral("loopMargins-") + toString(kLoopControllers[i]));
        line->setWordWrap(true);
        line->setTextFormat(Qt::RichText);
        line->setTextInteractionFlags(Qt::TextSelectableByMouse);
        line->setFont(QFont(font().family(), 8));
        line->setToolTip(lineHelp());
        layout->addWidget(line);
        m_lines[static_cast<std::size_t>(i)] = line;
    }
    m_pinsLine = new QLabel(this);
    m_pinsLine->setObjectName("loopPins");
    m_pinsLine->setWordWrap(true);
    m_pinsLine->setFont(QFont(font().family(), 8));
    m_pinsLine->setToolTip(tr("The pinned designs' loops on the Bode plot, in their pins' line "
                              "styles; their margins are in their columns of the gain table"));
    m_pinsLine->hide();
    layout->addWidget(m_pinsLine);
    auto* splitter = new QSplitter(Qt::Horizontal, this);
    splitter->setChildrenCollapsible(false);
    m_bode = std::make_unique<LoopBode>(splitter);
    m_nyquist = std::make_unique<LoopNyquist>(splitter);
    m_bode->plot()->setToolTip(tr("Bode plot of L(e^{jωT}) up to π/T; drag to pan, wheel to zoom, "
                                  "double-click to refit"));
    m_nyquist->plot()->setToolTip(
        tr("Nyquist plot of L(e^{jωT}): solid for ω in (0, π/T], faint for −ω; the point −1, the "
           "unit circle and, dashed, the circles of radius 1/Ms around −1. Drag to pan, wheel to "
           "zoom, double-click to refit"));
    splitter->addWidget(m_bode->plot());
    splitter->addWidget(m_nyquist->plot());
    splitter->setStretchFactor(0, 3);
    splitter->setStretchFactor(1, 2);
    layout->addWidget(splitter, 1);
}

LoopPanel::~LoopPanel() = default;

int LoopPanel::loop(Controller c) { return c == Controller::Lqr ? 1 : 0; }

void LoopPanel::setEvaluation(const Evaluation& e) {
    const DelayedPlant plant = loopPlant(e);
    const double lowest = lowestFrequency(e);
    m_bode->setBand(lowest, kPi / e.input.period);
    m_bode->setMarginBounds(strictestBound(e.input.requirements, RequirementKind::GainMargin),
                            strictestBound(e.input.requirements, RequirementKind::PhaseMargin));
    for (int i = 0; i < 2; ++i) {
        const auto k = static_cast<std::size_t>(i);
        const Controller c = kLoopControllers[i];
        const std::optional<LoopMargins>& m = i == 0 ? e.margins.deadbeat : e.margins.lqr;
        const Eigen::RowVector2d* K = gain(e.design, c);
        const LoopResponse r = K && m ? loopResponse(plant, *K, lowest, &*m) : LoopResponse();
        const LoopMargins* shown = m && m->stable ? &*m : nullptr;
        m_bode->setLoop(i, r, shown);
        m_nyquist->setLoop(i, r, shown);
        m_marked[k] = shown != nullptr;
        showLine(i, e);
    }
    m_bode->fitRanges();
    m_nyquist->fitRanges();
    replot();
}

void LoopPanel::setPins(const std::vector<Pin>& pins) {
    std::vector<LoopBode::PinnedLoops> loops;
    QStringList names;
    for (const Pin& pin : pins) {
        const Evaluation& e = *pin.evaluation;
        const DelayedPlant plant = loopPlant(e);
        const double lowest = lowestFrequency(e);
        LoopBode::PinnedLoops pinned;
        pinned.slot = pin.slot;
        for (int i = 0; i < LoopBode::kLoops; ++i) {
            const Controller c = kLoopControllers[i];
            const std::optional<LoopMargins>& m =
                c == Controller::Deadbeat ? e.margins.deadbeat : e.margins.lqr;
            const Eigen::RowVector2d* K = gain(e.design, c);
            if (K && m) {
                pinned.responses[static_cast<std::size_t>(i)] =
                    loopResponse(plant, *K, lowest, &*m);
            }
        }
        loops.push_back(std::move(pinned));
        names << tr("%1 %2").arg(pin.name, pinStyleName(pin.slot));
    }
    m_bode->setPinnedLoops(loops);
    m_pinsLine->setText(names.isEmpty()
                            ? QString()
                            : tr("Pinned, lighter: %1").arg(names.join(QStringLiteral(" · "))));
    m_pinsLine->setVisible(!names.isEmpty());
    m_bode->fitRanges();
    replot();
}

QString LoopPanel::pinsLine() const { return m_pinsLine->text(); }

QCPGraph* LoopPanel::pinnedMagnitudeGraph(int pin, Controller c) const {
    if (pin < 0 || pin >= m_bode->pinnedCount() ||
        (c != Controller::Deadbeat && c != Controller::Lqr)) {
        return nullptr;
    }
    return m_bode->pinnedMagnitude(pin, loop(c));
}

void LoopPanel::showLine(int i, const Evaluation& e) {
    const auto k = static_cast<std::size_t>(i);
    const Controller c = kLoopControllers[i];
    bool note = false;
    m_plain[k] = shortName(c) + QStringLiteral(": ") + lineText(c, e, false, note);
    m_lines[k]->setToolTip(controllerName(c) + QStringLiteral(": ") + lineText(c, e, true, note) +
                           QStringLiteral("\n\n") + lineHelp());
    const int colon = m_plain[k].indexOf(QLatin1Char(':'));
    const QString html =
        QStringLiteral("<span style='color:%1'><b>%2</b></span><span style='color:%3'>%4</span>")
            .arg(controllerColor(c).name(), m_plain[k].left(colon).toHtmlEscaped(),
                 note ? colors::warning().name() : palette().color(QPalette::WindowText).name(),
                 m_plain[k].mid(colon).toHtmlEscaped());
    if (m_lines[k]->text() != html) { // a label lays its rich text out again
        m_lines[k]->setText(html);
    }
}

void LoopPanel::setControllerVisible(Controller c, bool visible) {
    if (c != Controller::Deadbeat && c != Controller::Lqr) {
        return;
    }
    const int i = loop(c);
    m_visible[static_cast<std::size_t>(i)] = visible;
    m_lines[static_cast<std::size_t>(i)]->setVisible(visible);
    m_bode->setLoopVisible(i, visible);
    m_nyquist->setLoopVisible(i, visible);
    m_bode->fitRanges();
    m_nyquist->fitRanges();
    replot();
}

bool LoopPanel::isControllerVisible(Controller c) const {
    return (c == Controller::Deadbeat || c == Controller::Lqr) &&
           m_visible[static_cast<std::size_t>(loop(c))];
}

void LoopPanel::replot() {
    if (!isVisible()) {
        m_stale = true; // drawn when shown
        return;
    }
    m_stale = false;
    m_bode->replot();
    m_nyquist->replot();
}

void LoopPanel::showEvent(QShowEvent* event) {
    QWidget::showEvent(event);
    if (m_stale) {
        replot();
    }
}

QCustomPlot* LoopPanel::bodePlot() const { return m_bode->plot(); }
QCustomPlot* LoopPanel::nyquistPlot() const { return m_nyquist->plot(); }
QCPGraph* LoopPanel::magnitudeGraph(Controller c) const { return m_bode->magnitude(loop(c)); }
QCPGraph* LoopPanel::phaseGraph(Controller c) const { return m_bode->phase(loop(c)); }
QCPGraph* LoopPanel::crossoverDots(Controller c) const { return m_bode->crossovers(loop(c)); }
std::vector<QCPCurve*> LoopPanel::nyquistCurves(Controller c) const {
    return m_nyquist->pieces(loop(c));
}
QCPCurve* LoopPanel::sensitivityCircle(Controller c) const {
    return m_nyquist->sensitivityCircle(loop(c));
}
QString LoopPanel::summary(Controller c) const {
    return m_plain[static_cast<std::size_t>(loop(c))];
}
bool LoopPanel::hasMargins(Controller c) const {
    return m_marked[static_cast<std::size_t>(loop(c))];
}

} // namespace armtune::ui
