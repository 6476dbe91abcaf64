#pragma once

#include "evaluation.h"
#include "margins.h"

#include <QPointF>
#include <QVector>

#include <iterator>
#include <vector>

/// @file
/// The loop gain L(e^{jωT}) of core/margins.h sampled for the Loop panel's Bode and Nyquist
/// plots: what is drawn, computed from a published Evaluation (its design and its delay), never
/// by designing again.

namespace armtune::ui {

/// The loops the Loop panel draws (its Bode and Nyquist plots and its margins lines), in order.
inline constexpr Controller kLoopControllers[] = {Controller::Deadbeat, Controller::Lqr};

/// The frequency response of one loop, ready to draw. Every value is finite.
struct LoopResponse {
    QVector<double> frequency;   ///< rad/s, ascending, on [lowest, π/T]
    QVector<double> magnitudeDb; ///< 20 log10 |L|, limited to ±kMagnitudeLimitDb
    /// angle L in degrees, unwrapped: it starts in (−180°, 180°] and moves by less than 180°
    /// between neighbours, except through a pole on the unit circle (the undamped arm's
    /// resonance), where it falls by 180° (the contour passes the pole on its outside).
    QVector<double> phaseDeg;
    /// (Re L, Im L) for ω > 0, in pieces: a piece ends where the curve leaves the disc of radius
    /// kNyquistClip around −1 (through infinity at an undamped resonance, or towards ω → 0 for a
    /// free mass), the next one starts where it comes back, both cut at the circle.
    std::vector<QVector<QPointF>> nyquist;
};

/// |L| beyond this (in dB) is drawn at it.
inline constexpr double kMagnitudeLimitDb = 200.0;
/// The Nyquist curve is kept within this distance of −1.
inline constexpr double kNyquistClip = 100.0;
/// The log-spaced frequencies of a response, before the margins' and the resonance's.
inline constexpr int kResponsePoints = 300;

/// The lowest frequency drawn: 10⁻³ π/T, or half the lowest nonzero frequency of a crossover,
/// a gain margin or the peak sensitivity of either loop when that is lower (down to 10⁻⁶ π/T).
double lowestFrequency(const Evaluation& evaluation);

/// The plant every loop of `evaluation` sees: its sampled model with its computation delay.
DelayedPlant loopPlant(const Evaluation& evaluation);

/// L of the gain K on `plant` at kResponsePoints log-spaced frequencies on [lowest, π/T], the
/// frequencies of `margins` (so that a marker sits on its curve) and a cluster around the arm's
/// resonance when it lies in that band (where |L| peaks, or passes through infinity).
LoopResponse loopResponse(const DelayedPlant& plant, const Eigen::RowVector2d& K, double lowest,
                          const LoopMargins* margins);

} // namespace armtune::ui
