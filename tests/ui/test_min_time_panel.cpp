// The window's Minimum time tab (docs/method.md section 10): the move time against u_max and the
// torque sequence within the +-u_max band for the current design, the design's limit followed,
// a clear message when the setpoint is unreachable, and the tab beside the gain schedule.

#include "min_time_panel.h"

#include "main_window.h"

#include <qcustomplot.h>

#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace armtune;
using namespace armtune::ui;

class TestMinTimePanel : public QObject {
    Q_OBJECT
private slots:
    void curveAndTorque();
    void unreachableSaysWhy();
    void ownLimitWhenTheDesignHasNone();
    void tabInTheWindow();
};

namespace {

DesignInput limited(double umax) {
    DesignInput in = presetInput(Preset::Paper);
    in.simulation.limitTorque = true;
    in.simulation.maxTorque = umax;
    return in;
}

} // namespace

void TestMinTimePanel::curveAndTorque() {
    MinTimePanel panel;
    panel.resize(500, 600);
    panel.invalidate(limited(0.1));
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    QCOMPARE(panel.limit(), 0.1);
    QVERIFY(!panel.limitBox()->isEnabled()); // the design's limit rules
    QVERIFY(panel.study().linear && panel.study().nonlinear);
    QVERIFY(panel.message().isEmpty());
    // The curve: 24 limits from just above the holding torque 0.0719 N m, the move time never
    // longer for a larger limit, down to the deadbeat's 2 samples (0.2 s) at the top.
    const std::vector<MinTimeLimitRow>& curve = panel.curve();
    QCOMPARE(curve.size(), std::size_t(24));
    QVERIFY(curve.front().umax > 0.0719 && curve.front().umax < 0.0727);
    for (std::size_t i = 1; i < curve.size(); ++i) {
        QVERIFY(curve[i].reachable);
        QVERIFY(curve[i].time <= curve[i - 1].time + 1e-12);
    }
    QCOMPARE(curve.back().samples, 2);
    // The plot: the curve graphs hold the rows, the torque graph the sequence (its steps plus
    // the last step's end), every value within the band.
    QCustomPlot* plot = panel.plot();
    QCOMPARE(plot->graph(0)->dataCount(), 24);
    const int samples = panel.study().linear->samples;
    QCOMPARE(plot->graph(1)->dataCount(), samples + 1);
    for (auto it = plot->graph(1)->data()->begin(); it != plot->graph(1)->data()->end(); ++it) {
        QVERIFY(std::abs(it->value) <= 0.1);
    }
    QVERIFY(panel.lastMilliseconds() > 0.0);
    qInfo("recompute: %.1f ms", panel.lastMilliseconds());
    // A new design: recomputed.
    panel.invalidate(limited(5.0));
    QCOMPARE(panel.study().linear->samples, 2);
}

void TestMinTimePanel::unreachableSaysWhy() {
    MinTimePanel panel;
    panel.resize(500, 600);
    panel.invalidate(limited(0.05));
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    QVERIFY(!panel.study().linear);
    QVERIFY2(panel.message().contains("holding torque"), qPrintable(panel.message()));
    QVERIFY(panel.message().startsWith("Unreachable"));
    QCOMPARE(panel.plot()->graph(1)->dataCount(), 0);
    // The curve is still drawn: it starts above the holding torque.
    QCOMPARE(panel.plot()->graph(0)->dataCount(), 24);
}

void TestMinTimePanel::ownLimitWhenTheDesignHasNone() {
    MinTimePanel panel;
    panel.resize(500, 600);
    panel.invalidate(presetInput(Preset::Paper)); // no torque limit
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    QVERIFY(panel.limitBox()->isEnabled());
    panel.limitBox()->setValue(0.2);
    QCOMPARE(panel.limit(), 0.2);
    QCOMPARE(panel.study().umax, 0.2);
    panel.limitBox()->setValue(0.06);
    QVERIFY(panel.message().contains("holding torque"));
}

void TestMinTimePanel::tabInTheWindow() {
    QTemporaryDir dir;
    QSettings settings(dir.filePath("s.ini"), QSettings::IniFormat);
    MainWindow w(&settings);
    w.resize(1400, 900);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    auto* dock = w.findChild<QDockWidget*>("minTimeDock");
    QVERIFY(dock);
    QCOMPARE(dock->widget(), static_cast<QWidget*>(w.minTime()));
    // Closed at first (a sixth tab would be elided in the right column), then opened from the
    // View menu as a tab beside the gain schedule.
    QVERIFY(dock->isHidden());
    QVERIFY(!w.minTime()->study().linear.has_value()); // nothing computed while closed
    dock->toggleViewAction()->trigger();
    QVERIFY(dock->isVisible());
    QVERIFY(w.tabifiedDockWidgets(dock).contains(w.findChild<QDockWidget*>("scheduleDock")));
    // Opened from the menu, its tab comes to the front (not a new tab behind the current one),
    // and it computes.
    QTRY_VERIFY(!w.minTime()->visibleRegion().isEmpty());
    QVERIFY(w.findChild<QDockWidget*>("gainsDock")->widget()->visibleRegion().isEmpty());
    QTRY_VERIFY(w.minTime()->study().linear.has_value() || !w.minTime()->message().isEmpty());
}

QTEST_MAIN(TestMinTimePanel)
#include "test_min_time_panel.moc"
