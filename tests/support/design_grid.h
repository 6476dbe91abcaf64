#pragma once

// The grid of designs the property tests run over: C1 of both signs and exactly zero (gravity
// 0), damping on and off, T from 1 ms to 1 s. 6 x 3 x 7 x 2 = 252 rows.

#include "design_input.h"

#include <QString>
#include <QTest>

#include <vector>

namespace armtune::test {

struct GridPoint {
    QString name;
    DesignInput input;
};

inline std::vector<GridPoint> designGrid() {
    std::vector<GridPoint> grid;
    // theta_0: C1 > 0 (0, 0.5, 1.2), C1 = 0 (gravity 0), C1 < 0 (2.0, 2.8 rad).
    const double thetas[] = {0.0, 0.5, 1.2, -1.0 /* gravity 0 */, 2.0, 2.8};
    const double dampings[] = {0.0, 0.002, 0.05};
    const double periods[] = {0.001, 0.004, 0.02, 0.1, 0.25, 0.6, 1.0};
    const double lengths[] = {0.3, 1.0};
    for (double theta : thetas) {
        for (double b : dampings) {
            for (double T : periods) {
                for (double l : lengths) {
                    DesignInput in;
                    in.linearization = Linearization::AtTheta0;
                    in.arm.length = l;
                    in.arm.damping = b;
                    in.period = T;
                    if (theta == -1.0) {
                        in.arm.gravity = 0.0;
                        in.theta0 = 0.5;
                    } else {
                        in.theta0 = theta;
                    }
                    const QString name =
                        QStringLiteral("%1 b=%2 T=%3 l=%4")
                            .arg(theta == -1.0 ? QStringLiteral("C1=0")
                                               : QStringLiteral("th0=%1").arg(theta))
                            .arg(b)
                            .arg(T)
                            .arg(l);
                    grid.push_back({name, in});
                }
            }
        }
    }
    return grid;
}

/// Adds one row per grid point with a column "index".
inline void addGridRows() {
    QTest::addColumn<int>("index");
    const std::vector<GridPoint> grid = designGrid();
    for (std::size_t i = 0; i < grid.size(); ++i) {
        QTest::newRow(qPrintable(grid[i].name)) << static_cast<int>(i);
    }
}

} // namespace armtune::test
