#pragma once

#include "evaluation.h"
#include "pins.h"

#include <QWidget>

#include <array>
#include <memory>
#include <vector>

class QCPCurve;
class QCPGraph;
class QCustomPlot;
class QLabel;

namespace armtune::ui {

class LoopBode;
class LoopNyquist;

/// The Loop panel: the loop gain L(e^{jωT}) of the deadbeat and of the LQR (broken at the
/// torque input, with the computation delay; core/margins.h), each in its colour while its
/// toolbar toggle is on. A line per controller gives its margins (gain margin, phase margin
/// of each crossover, delay margin, Ms), or a note when the loop is unstable or the controller
/// could not be designed; below, the Bode plot (LoopBode) and the Nyquist plot (LoopNyquist).
/// The curves are computed from the published Evaluation (its design and delay) on a few
/// hundred frequencies each, never by designing again; while the panel is hidden its plots
/// are filled but drawn only when it is shown.
class LoopPanel : public QWidget {
    Q_OBJECT
public:
    explicit LoopPanel(QWidget* parent = nullptr);
    ~LoopPanel() override;

    /// Shows the loops of `evaluation`.
    void setEvaluation(const Evaluation& evaluation);
    /// Draws the pinned designs' loops on the Bode plot, lighter and in each pin's dash
    /// pattern (computed here once, from each pin's evaluation), and names them in a line
    /// under the margins ("Pinned, lighter: A dashed · B dotted"), hidden without pins.
    void setPins(const std::vector<Pin>& pins);
    /// The |L| graph of pin `pin`'s loop of c (the deadbeat or the LQR), nullptr for none.
    QCPGraph* pinnedMagnitudeGraph(int pin, Controller c) const;
    /// The line naming the pins (empty without pins).
    QString pinsLine() const;
    /// Shows or hides a controller's curves and line (the deadbeat and the LQR; the others
    /// have no loop here and are ignored).
    void setControllerVisible(Controller c, bool visible);
    bool isControllerVisible(Controller c) const;

    QCustomPlot* bodePlot() const;
    LoopBode* bode() const { return m_bode.get(); }
    QCustomPlot* nyquistPlot() const;
    /// A controller's graphs (the deadbeat or the LQR): 20 log10 |L| and angle L over ω, the
    /// dots at its gain crossovers (0 dB), and the pieces of its Nyquist curve.
    QCPGraph* magnitudeGraph(Controller c) const;
    QCPGraph* phaseGraph(Controller c) const;
    QCPGraph* crossoverDots(Controller c) const;
    std::vector<QCPCurve*> nyquistCurves(Controller c) const;
    QCPCurve* sensitivityCircle(Controller c) const;
    /// The line shown for a controller, as plain text: its margins or the note that replaces
    /// them.
    QString summary(Controller c) const;
    /// True when the controller's margins are drawn (designed, and its loop stable).
    bool hasMargins(Controller c) const;

protected:
    void showEvent(QShowEvent* event) override;

private:
    static int loop(Controller c);
    /// The line of a loop: its margins, or the note that replaces them.
    void showLine(int loop, const Evaluation& evaluation);
    void replot();

    std::unique_ptr<LoopBode> m_bode;
    std::unique_ptr<LoopNyquist> m_nyquist;
    std::array<QLabel*, 2> m_lines{};
    QLabel* m_pinsLine = nullptr;
    std::array<QString, 2> m_plain;
    std::array<bool, 2> m_visible{true, true};
    std::array<bool, 2> m_marked{};
    bool m_stale = false; ///< filled while hidden, not drawn yet
};

} // namespace armtune::ui
