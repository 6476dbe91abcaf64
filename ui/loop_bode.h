#pragma once

#include "loop_response.h"

#include <array>
#include <memory>
#include <optional>
#include <vector>

class QCPAxisRect;
class QCPGraph;
class QCPItemLine;
class QCPItemStraightLine;
class QCPItemText;
class QCustomPlot;
class QWidget;

namespace armtune::ui {

class CurveLayer;

/// The Bode plot of the Loop panel: 20 log10 |L| over a log frequency axis and angle L below
/// it, with the 0 dB line, the odd multiples of 180° (−180° and its aliases of the unwrapped
/// phase) and a line at π/T; for each loop its gain crossovers (dots on both, each phase
/// margin drawn from the curve to −180°, the reported one labelled) and its gain margin (from
/// |L| to 0 dB at its frequency, labelled; at the left edge when it is at ω = 0).
class LoopBode {
public:
    /// The loops drawn: 0 the deadbeat, 1 the LQR.
    static constexpr int kLoops = static_cast<int>(std::size(kLoopControllers));

    /// Builds the plot, a child of `parent`.
    explicit LoopBode(QWidget* parent);
    ~LoopBode();

    QCustomPlot* plot() const { return m_plot; }
    QCPGraph* magnitude(int loop) const { return m_loops[loop].magnitude; }
    QCPGraph* phase(int loop) const { return m_loops[loop].phase; }
    /// The dots at the gain crossovers on the magnitude plot.
    QCPGraph* crossovers(int loop) const { return m_loops[loop].crossMagnitude; }
    /// The gain margin's label ("GM 1.39"; hidden when there is none).
    QCPItemText* gainMarginLabel(int loop) const { return m_loops[loop].gmText; }

    /// A pinned design's loops (ui/pins.h): its line style's slot and a response a loop (empty
    /// for none).
    struct PinnedLoops {
        int slot = 0;
        std::array<LoopResponse, kLoops> responses;
    };
    /// Draws the pinned designs' loops under the current ones, each in pinnedPen() (lighter, in
    /// its pin's dash pattern), while its loop is visible; no margins are marked on them. The
    /// graphs of the pins drawn before are removed.
    void setPinnedLoops(const std::vector<PinnedLoops>& pins);
    int pinnedCount() const { return static_cast<int>(m_pinned.size()); }
    /// A pin's |L| and angle L graphs (pin by its index in setPinnedLoops()'s list).
    QCPGraph* pinnedMagnitude(int pin, int loop) const {
        return m_pinned[static_cast<std::size_t>(pin)][static_cast<std::size_t>(loop)][0];
    }
    QCPGraph* pinnedPhase(int pin, int loop) const {
        return m_pinned[static_cast<std::size_t>(pin)][static_cast<std::size_t>(loop)][1];
    }

    /// Draws `response`; `margins` (null for none: an unstable loop or no controller) marks
    /// its crossovers and its gain margin.
    void setLoop(int loop, const LoopResponse& response, const LoopMargins* margins);
    void setLoopVisible(int loop, bool visible);
    /// The requirements' bounds (docs/method.md section 12): a gain margin g as the line at
    /// −20 log10 g dB (|L| at the phase crossover must stay below it), a phase margin φ as the
    /// line at −180° + φ (angle L at the gain crossover must stay above it); none hides each.
    void setMarginBounds(std::optional<double> gainMargin, std::optional<double> phaseMargin);
    /// The two bound lines: 0 on the magnitude, 1 on the phase.
    QCPItemStraightLine* marginBound(int i) const { return m_bounds[static_cast<std::size_t>(i)]; }
    /// The frequency axis [lowest, π/T, a little beyond] and the line at π/T.
    void setBand(double lowest, double nyquist);
    /// Value ranges that hold what the visible loops draw.
    void fitRanges();
    /// Draws what changed (see CurveLayer).
    void replot();

private:
    struct Loop {
        QCPGraph* magnitude = nullptr;
        QCPGraph* phase = nullptr;
        QCPGraph* crossMagnitude = nullptr;
        QCPGraph* crossPhase = nullptr;
        std::vector<QCPItemLine*> phaseMargins; ///< one a crossover, spares hidden
        QCPItemText* pmText = nullptr;
        QCPItemLine* gmLine = nullptr;
        QCPItemText* gmText = nullptr;
        bool visible = true;
        bool marked = false; ///< margins drawn
        int crossoverCount = 0;
    };

    std::array<QCPItemStraightLine*, 2> m_bounds{};
    std::array<QCPItemText*, 2> m_boundTexts{};

    void buildAxes();
    void buildGuides();
    void buildLoop(int loop);
    QCPItemLine* phaseMarginLine(int loop, std::size_t index);
    void markCrossovers(int loop, const LoopResponse& response, const LoopMargins& margins);
    void markGainMargin(int loop, const LoopMargins& margins);
    void showMarkers(int loop);
    /// Places a label at frequency x on the top or bottom edge of its axis rect, to the right
    /// of x in the left part of the axis and to its left beyond.
    void placeLabel(QCPItemText* text, double x, bool top) const;
    /// Keeps two labels on one edge apart (once the plot is laid out, again at each layout).
    void layoutLabels();

    QCustomPlot* m_plot = nullptr;
    std::unique_ptr<CurveLayer> m_curves; ///< the loops' curves, markers and the line at π/T
    QCPAxisRect* m_magnitudeRect = nullptr;
    QCPAxisRect* m_phaseRect = nullptr;
    std::array<Loop, kLoops> m_loops;
    /// [pin][loop][magnitude, phase]
    std::vector<std::array<std::array<QCPGraph*, 2>, kLoops>> m_pinned;
    std::array<QCPItemStraightLine*, 2> m_nyquistLines{};
    QCPItemText* m_nyquistText = nullptr;
    double m_lowest = 1e-2;
    double m_nyquist = 31.4;
};

} // namespace armtune::ui
