#include "decimation.h"

#include <algorithm>
#include <cmath>

namespace armtune {

void minMaxIndices(const double* t, const double* y, std::size_t n, double t0, double t1,
                   std::size_t columns, std::vector<std::size_t>& out, double resolution) {
    out.clear();
    if (n == 0) {
        return;
    }
    // [lo, hi): the points inside [t0, t1] and one neighbour on each side.
    std::size_t lo = static_cast<std::size_t>(std::lower_bound(t, t + n, t0) - t);
    std::size_t hi = static_cast<std::size_t>(std::upper_bound(t, t + n, t1) - t);
    lo = lo > 0 ? lo - 1 : 0;
    hi = std::min(n, hi + 1);
    if (hi <= lo) {
        return;
    }
    if (columns == 0 || !(t1 > t0) || hi - lo <= 2 * columns + 2) {
        for (std::size_t i = lo; i < hi; ++i) {
            out.push_back(i);
        }
        return;
    }
    // Column c holds the points with t0 + c w <= t < t0 + (c + 1) w (the last one also those up
    // to t1); its end is found by bisection, so the per-point work is the min/max alone.
    const double w = (t1 - t0) / static_cast<double>(columns);
    out.push_back(lo);
    const std::size_t last = hi - 1; // the neighbour past t1 (or the last point)
    std::size_t i = lo + 1;
    for (std::size_t c = 0; c < columns && i < last; ++c) {
        const std::size_t end =
            c + 1 == columns
                ? last
                : static_cast<std::size_t>(
                      std::lower_bound(t + i, t + last, t0 + static_cast<double>(c + 1) * w) - t);
        if (end == i) {
            continue;
        }
        std::size_t low = i, high = i;
        double yLow = y[i], yHigh = y[i];
        for (std::size_t j = i + 1; j < end; ++j) {
            const double v = y[j];
            if (v < yLow) {
                yLow = v;
                low = j;
            }
            if (v > yHigh) {
                yHigh = v;
                high = j;
            }
        }
        if (yHigh - yLow <= resolution) {
            out.push_back(i);
        } else {
            const std::size_t a = std::min(low, high), b = std::max(low, high);
            out.push_back(a);
            if (b != a) {
                out.push_back(b);
            }
        }
        i = end;
    }
    if (last > lo) {
        out.push_back(last);
    }
}

void thinSteps(const double* y, std::vector<std::size_t>& indices, double resolution) {
    if (indices.size() < 3) {
        return;
    }
    std::size_t kept = 1; // indices[0] stays
    for (std::size_t k = 1; k + 1 < indices.size(); ++k) {
        if (std::abs(y[indices[k]] - y[indices[kept - 1]]) > resolution) {
            indices[kept++] = indices[k];
        }
    }
    indices[kept++] = indices.back();
    indices.resize(kept);
}

} // namespace armtune
