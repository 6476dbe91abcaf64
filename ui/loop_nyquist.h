#pragma once

#include "loop_response.h"

#include <QRectF>

#include <array>
#include <memory>
#include <vector>

class QCPCurve;
class QCPGraph;
class QCustomPlot;
class QWidget;

namespace armtune::ui {

class CurveLayer;

/// The Nyquist plot of the Loop panel: (Re L, Im L) for ω in (0, π/T] (solid; its mirror for
/// −ω faint), the unit circle, the point −1 and, for each loop with margins, the circle of
/// radius 1/Ms around −1, at equal scales. The view is a window around −1 that holds the unit
/// circle, the Ms circles and the curves up to kNyquistReach from −1; a curve that runs off
/// to infinity (an undamped resonance, a free mass at ω → 0) is cut where it leaves the disc
/// of kNyquistClip (loop_response.h), so it neither stretches the axes nor draws a chord.
class LoopNyquist {
public:
    static constexpr int kLoops = static_cast<int>(std::size(kLoopControllers));
    /// The curves are kept in view up to this distance from −1.
    static constexpr double kNyquistReach = 2.5;

    explicit LoopNyquist(QWidget* parent);
    ~LoopNyquist();

    QCustomPlot* plot() const { return m_plot; }
    /// The pieces of a loop's curve in view (for ω > 0), cut at the view's edges (with a
    /// margin of a quarter of it) and where the curve leaves the disc of kNyquistClip.
    std::vector<QCPCurve*> pieces(int loop) const;
    /// The Ms circle of a loop (hidden without margins).
    QCPCurve* sensitivityCircle(int loop) const { return m_loops[loop].msCircle; }
    /// The window the view was last fitted to (before the equal scales widen one axis).
    QRectF window() const { return m_window; }

    /// Takes `response` and, with `margins` (null for none), its Ms circle; drawn by the
    /// fitRanges() that follows.
    void setLoop(int loop, const LoopResponse& response, const LoopMargins* margins);
    void setLoopVisible(int loop, bool visible);
    /// Fits the view to what the visible loops draw (see the class comment) and draws them.
    void fitRanges();
    /// Draws what changed (see CurveLayer).
    void replot();

private:
    struct Loop {
        std::vector<QVector<QPointF>> raw; ///< LoopResponse::nyquist
        std::vector<QCPCurve*> pieces;     ///< raw cut to the view; spares hold no points
        std::vector<QCPCurve*> mirrors;
        QCPCurve* msCircle = nullptr;
        int used = 0;
        int usedMirrors = 0;
        bool visible = true;
        bool marked = false;
        double msRadius = 0.0; ///< 1/Ms
        QRectF reach;          ///< the bounding box of its points within kNyquistReach of −1
    };

    QCPCurve* piece(int loop, std::size_t index, bool mirror);
    /// Cuts the loop's curve to the view (with a margin) into its pieces.
    void drawLoop(int loop);
    void redraw();
    void show(int loop);
    /// Equal scales, and the fitted window in view while m_fitted; true when a range changed.
    bool keepAspect();

    QCustomPlot* m_plot = nullptr;
    std::unique_ptr<CurveLayer> m_curves; ///< the loops' curves and Ms circles
    QCPGraph* m_minusOne = nullptr;
    std::array<Loop, kLoops> m_loops;
    QRectF m_window;
    bool m_fitted = false;    ///< the view is the fitted window (not panned or zoomed since)
    bool m_adjusting = false; ///< keepAspect() is setting the ranges
};

} // namespace armtune::ui
