#pragma once

#include <qcustomplot.h>

#include <cmath>

/// @file
/// Checks on what a QCustomPlot graph holds, for the ui tests.

namespace armtune::test {

/// True when every point of `g` has a finite key and value (no NaN reaches a plot).
inline bool allFinite(const QCPGraph* g) {
    for (auto it = g->data()->constBegin(); it != g->data()->constEnd(); ++it) {
        if (!std::isfinite(it->key) || !std::isfinite(it->value)) {
            return false;
        }
    }
    return true;
}

} // namespace armtune::test
