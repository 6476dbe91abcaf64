// The window's gain schedule (issue 19.8's window face): the setpoint check box gives the
// sweep's --schedule rows, and the points whose design has warnings are marked.

#include "gain_schedule.h"

#include "design_input.h"
#include "sweep.h"

#include <qcustomplot.h>

#include <QCheckBox>
#include <QTest>

#include <cmath>

using namespace armtune;
using namespace armtune::ui;

class TestGainSchedule : public QObject {
    Q_OBJECT
private slots:
    void setpointFollowsTheOperatingPoint();
    void warnedPointsAreMarked();
};

namespace {

std::vector<GainRow> rowsOf(const DesignInput& in, bool follows) {
    return sweepGains(in, GridSpec{-3.0, 3.0, 61}, GridSpec{in.period, in.period, 1}, 1, follows);
}

/// Waits until the panel's worker has drawn the rows of its latest input.
bool settled(const GainSchedulePanel& p) {
    return QTest::qWaitFor([&p] { return !p.isBusy() && !p.rows().empty(); }, 30000);
}

} // namespace

void TestGainSchedule::setpointFollowsTheOperatingPoint() {
    GainSchedulePanel panel(rowsOf);
    panel.invalidate(presetInput(Preset::Paper), presetInput(Preset::Paper).operatingPoint());
    panel.resize(500, 400);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    QVERIFY(settled(panel));
    QCOMPARE(panel.rows().size(), std::size_t(61));
    QCOMPARE(panel.rows()[10].setpoint, 0.5); // the design's setpoint everywhere
    auto* box = panel.findChild<QCheckBox*>("scheduleSetpointFollows");
    QVERIFY(box);
    QVERIFY(!panel.setpointFollows());
    QTest::mouseClick(box, Qt::LeftButton, {}, QPoint(8, box->height() / 2));
    QVERIFY(panel.setpointFollows());
    QVERIFY(panel.isBusy()); // recomputed on the worker
    QVERIFY(settled(panel));
    for (const GainRow& r : panel.rows()) {
        QCOMPARE(r.setpoint, r.theta0);
    }
    // theta_r = theta_0 changes the feed-forward (u_ss + K1 theta_r), not the gains.
    const std::vector<GainRow> fixed = rowsOf(presetInput(Preset::Paper), false);
    QCOMPARE(panel.rows()[10].lqrK, fixed[10].lqrK);
    QVERIFY(panel.rows()[10].lqrFeedForward != fixed[10].lqrFeedForward);
}

void TestGainSchedule::warnedPointsAreMarked() {
    // The paper's example has no warning on this grid; near its singular period (0.4788 s at
    // theta_0 = 0.5) the barely stable LQR is marked.
    GainSchedulePanel good(rowsOf);
    good.invalidate(presetInput(Preset::Paper), presetInput(Preset::Paper).operatingPoint());
    good.show();
    QVERIFY(QTest::qWaitForWindowExposed(&good));
    QVERIFY(settled(good));
    int marked = 0;
    for (int i = 0; i < good.plot()->graphCount(); ++i) {
        if (good.plot()->graph(i)->name() == "design has warnings") {
            marked += good.plot()->graph(i)->dataCount();
        }
    }
    QCOMPARE(marked, 0);
    DesignInput near = presetInput(Preset::Paper);
    near.period = 0.4788355;
    GainSchedulePanel bad(rowsOf);
    bad.invalidate(near, near.operatingPoint());
    bad.show();
    QVERIFY(QTest::qWaitForWindowExposed(&bad));
    QVERIFY(settled(bad));
    std::size_t warnedRows = 0;
    for (const GainRow& r : bad.rows()) {
        warnedRows += r.warnings.empty() ? 0 : 1;
    }
    QVERIFY(warnedRows > 0);
    marked = 0;
    for (int i = 0; i < bad.plot()->graphCount(); ++i) {
        if (bad.plot()->graph(i)->name() == "design has warnings") {
            marked += bad.plot()->graph(i)->dataCount();
        }
    }
    QVERIFY2(marked > 0, qPrintable(QString::number(warnedRows)));
}

QTEST_MAIN(TestGainSchedule)
#include "test_gain_schedule.moc"
