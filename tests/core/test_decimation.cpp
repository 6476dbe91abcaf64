// Min/max decimation for drawing (minMaxIndices): no more points than columns allow, every
// column's extremes kept, the neighbours outside the range kept, short ranges untouched.

#include "compare.h"

#include "decimation.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace armtune;

class TestDecimation : public QObject {
    Q_OBJECT
private slots:
    void shortRangesPassThrough();
    void keepsEveryColumnsExtremes();
    void visibleRangeWithNeighbours();
    void keepsAJump();
    void smoothColumnsNeedOnePoint();
    void heldStepsNeedOnePoint();
};

void TestDecimation::shortRangesPassThrough() {
    const std::vector<double> t{0, 1, 2, 3, 4}, y{0, 5, -1, 2, 0};
    std::vector<std::size_t> out{99};
    minMaxIndices(t.data(), y.data(), t.size(), 0.0, 4.0, 100, out);
    QCOMPARE(out, (std::vector<std::size_t>{0, 1, 2, 3, 4}));
    minMaxIndices(t.data(), y.data(), 0, 0.0, 4.0, 100, out);
    QVERIFY(out.empty());
}

void TestDecimation::keepsEveryColumnsExtremes() {
    // A fast oscillation under a slow one, 100001 points drawn in 500 columns.
    const std::size_t n = 100001, columns = 500;
    std::vector<double> t(n), y(n);
    for (std::size_t i = 0; i < n; ++i) {
        t[i] = 10.0 * static_cast<double>(i) / (n - 1);
        y[i] = std::sin(t[i]) + 0.1 * std::sin(377.0 * t[i]);
    }
    std::vector<std::size_t> out;
    minMaxIndices(t.data(), y.data(), n, 0.0, 10.0, columns, out);
    QVERIFY(out.size() <= 2 * columns + 2);
    QVERIFY(std::is_sorted(out.begin(), out.end()));
    QVERIFY(std::adjacent_find(out.begin(), out.end()) == out.end());
    QCOMPARE(out.front(), std::size_t(0));
    QCOMPARE(out.back(), n - 1);
    // In each column the kept points reach the raw minimum and maximum.
    std::vector<double> rawLo(columns, INFINITY), rawHi(columns, -INFINITY);
    std::vector<double> keptLo(columns, INFINITY), keptHi(columns, -INFINITY);
    // Column of a point as documented: c with c w <= t < (c + 1) w, w = 10 / columns.
    const double w = 10.0 / static_cast<double>(columns);
    auto column = [&](std::size_t i) {
        std::size_t c = 0;
        while (c + 1 < columns && t[i] >= static_cast<double>(c + 1) * w) {
            ++c;
        }
        return c;
    };
    for (std::size_t i = 1; i + 1 < n; ++i) {
        rawLo[column(i)] = std::min(rawLo[column(i)], y[i]);
        rawHi[column(i)] = std::max(rawHi[column(i)], y[i]);
    }
    for (std::size_t i : out) {
        if (i > 0 && i + 1 < n) {
            keptLo[column(i)] = std::min(keptLo[column(i)], y[i]);
            keptHi[column(i)] = std::max(keptHi[column(i)], y[i]);
        }
    }
    for (std::size_t c = 0; c < columns; ++c) {
        QCOMPARE(keptLo[c], rawLo[c]);
        QCOMPARE(keptHi[c], rawHi[c]);
    }
}

void TestDecimation::visibleRangeWithNeighbours() {
    const std::size_t n = 10001;
    std::vector<double> t(n), y(n);
    for (std::size_t i = 0; i < n; ++i) {
        t[i] = 0.001 * static_cast<double>(i);
        y[i] = std::cos(3.0 * t[i]);
    }
    std::vector<std::size_t> out;
    minMaxIndices(t.data(), y.data(), n, 2.0005, 3.0, 100, out);
    QCOMPARE(out.front(), std::size_t(2000)); // the last point before 2.0005 s
    QCOMPARE(out.back(), std::size_t(3001));  // the first after 3 s
    QVERIFY(out.size() <= 202);
}

void TestDecimation::keepsAJump() {
    // An output disturbance repeats a time with two values: both stay.
    std::vector<double> t, y;
    for (int i = 0; i <= 5000; ++i) {
        t.push_back(0.001 * i);
        y.push_back(0.5);
        if (i == 3000) {
            t.push_back(0.001 * i);
            y.push_back(0.55);
        }
    }
    std::vector<std::size_t> out;
    minMaxIndices(t.data(), y.data(), t.size(), 0.0, 5.0, 50, out);
    double top = 0.0;
    for (std::size_t i : out) {
        top = std::max(top, y[i]);
    }
    QCOMPARE(top, 0.55);
    QVERIFY(out.size() <= 102);
}

void TestDecimation::smoothColumnsNeedOnePoint() {
    // A slow ramp with one fast wiggle: with a resolution, the smooth columns keep only their
    // first point, the wiggle keeps its extremes; no column's values stray from what is drawn
    // by more than the resolution.
    const std::size_t n = 100001, columns = 1000;
    std::vector<double> t(n), y(n);
    for (std::size_t i = 0; i < n; ++i) {
        t[i] = static_cast<double>(i) / (n - 1);
        y[i] = t[i] + (t[i] > 0.5 && t[i] < 0.51 ? 0.2 * std::sin(6000.0 * t[i]) : 0.0);
    }
    const double resolution = 0.01;
    std::vector<std::size_t> thin, full;
    minMaxIndices(t.data(), y.data(), n, 0.0, 1.0, columns, thin, resolution);
    minMaxIndices(t.data(), y.data(), n, 0.0, 1.0, columns, full);
    QVERIFY2(thin.size() < columns + 40, qPrintable(QString::number(thin.size())));
    QVERIFY(full.size() > 2 * columns - 10);
    double top = -1.0;
    for (std::size_t i : thin) {
        top = std::max(top, y[i]);
    }
    QCOMPARE(top, *std::max_element(y.begin(), y.end())); // in the wiggle: kept
    // Away from the wiggle the ramp rises 0.001 a column: one point each, and every raw value
    // lies within the resolution of the nearest kept point before it.
    std::size_t last = 0;
    for (std::size_t i = 1; i + 1 < n; ++i) {
        while (last + 1 < thin.size() && thin[last + 1] <= i) {
            ++last;
        }
        if (t[i] < 0.49 || t[i] > 0.52) {
            ARMTUNE_COMPARE_ABS(y[i], y[thin[last]], resolution);
        }
    }
}

void TestDecimation::heldStepsNeedOnePoint() {
    // A torque that settles: every held value is redrawn within the resolution.
    std::vector<double> y;
    for (int k = 0; k <= 1000; ++k) {
        y.push_back(k < 3 ? 0.1 * k : 0.07 + 1e-6 * std::exp(-0.1 * k) + (k == 500 ? 0.01 : 0.0));
    }
    std::vector<std::size_t> idx(y.size());
    for (std::size_t i = 0; i < idx.size(); ++i) {
        idx[i] = i;
    }
    thinSteps(y.data(), idx, 1e-4);
    QCOMPARE(idx, (std::vector<std::size_t>{0, 1, 2, 3, 500, 501, 1000}));
    // The step drawn through the kept points is within the resolution everywhere.
    std::size_t last = 0;
    for (std::size_t i = 0; i < y.size(); ++i) {
        while (last + 1 < idx.size() && idx[last + 1] <= i) {
            ++last;
        }
        ARMTUNE_COMPARE_ABS(y[i], y[idx[last]], 1e-4);
    }
}

QTEST_APPLESS_MAIN(TestDecimation)
#include "test_decimation.moc"
