#pragma once

#include <cstddef>
#include <vector>

/// @file
/// Min/max decimation of a sampled curve for drawing: never more points than pixels.

namespace armtune {

/// The indices of the points of (t[i], y[i]), i < n (t non-decreasing), to draw over
/// [t0, t1] in `columns` pixel columns of width w = (t1 - t0) / columns (column c holds the
/// points with t0 + c w <= t < t0 + (c + 1) w): in each column the points with the smallest and the
/// largest y, in index order, plus the nearest point outside either end so the line reaches the
/// edges. Every column's vertical extent is kept exactly, so the drawing is the same to a pixel.
/// A column whose values all lie within `resolution` of each other (half a pixel of the value
/// axis, say) is drawn by its first point alone: smooth stretches of a curve then cost one
/// point a column, not two, and no pixel moves by more than `resolution`; 0 keeps two.
/// When the range holds no more than 2 columns + 2 points, all of them. `out` is cleared first
/// (its capacity kept). NaN values are not expected (simulations never store them).
void minMaxIndices(const double* t, const double* y, std::size_t n, double t0, double t1,
                   std::size_t columns, std::vector<std::size_t>& out, double resolution = 0.0);

/// For a curve drawn as steps (each value held until the next point): drops from `indices`
/// (increasing) every point whose value is within `resolution` of the last point kept, except
/// the last, so no step moves by more than `resolution`. A torque held for hundreds of samples
/// then costs one point.
void thinSteps(const double* y, std::vector<std::size_t>& indices, double resolution);

} // namespace armtune
