// Metrics on hand-made responses whose figures are known, and on the paper's deadbeat.

#include "compare.h"

#include "design.h"
#include "metrics.h"

#include <QTest>

using namespace armtune;

namespace {
SimulationResult response(const std::vector<double>& angle, double T = 0.1) {
    SimulationResult r;
    for (std::size_t k = 0; k < angle.size(); ++k) {
        r.time.push_back(static_cast<double>(k) * T);
        r.angle.push_back(angle[k]);
        r.velocity.push_back(0.0);
        r.torque.push_back(0.0);
    }
    return r;
}
DesignInput unitStep() {
    DesignInput in;
    in.setpoint = 1.0;
    in.disturbances.clear();
    return in;
}
} // namespace

class TestMetrics : public QObject {
    Q_OBJECT
private slots:
    void riseOvershootSettling();
    void notSettled();
    void recoveryAfterDisturbances();
    void costAndPeakTorque();
    void paperDeadbeat();
};

void TestMetrics::riseOvershootSettling() {
    // 0, 0.5, 1.1, 1.05, 1.01, 1.0, ... : 10 % at t = 0.02, 90 % at 0.1 + 0.4/0.6 * 0.1.
    SimulationResult r = response({0, 0.5, 1.1, 1.05, 1.01, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0});
    const ResponseMetrics m = computeMetrics(r, unitStep(), 0.0);
    QVERIFY(m.riseTime && m.settlingTime && m.overshoot && m.steadyStateError);
    ARMTUNE_COMPARE_ABS(*m.riseTime, (0.1 + 0.4 / 0.6 * 0.1) - 0.02, 1e-15);
    ARMTUNE_COMPARE_ABS(*m.overshoot, 10.0, 1e-12);
    ARMTUNE_COMPARE_ABS(*m.settlingTime, 0.4, 1e-15); // 1.05 at 0.3 is outside 2 %, 1.01 in
    ARMTUNE_COMPARE_ABS(*m.steadyStateError, 0.0, 0.0);
}

void TestMetrics::notSettled() {
    // An undamped oscillation never settles and has no steady state.
    std::vector<double> y;
    for (int k = 0; k <= 100; ++k) {
        y.push_back(1.0 - std::cos(0.7 * k));
    }
    const ResponseMetrics m = computeMetrics(response(y), unitStep(), 0.0);
    QVERIFY(!m.settlingTime);
    QVERIFY(!m.steadyStateError);
    QVERIFY(m.overshoot && *m.overshoot > 90.0);
}

void TestMetrics::recoveryAfterDisturbances() {
    std::vector<double> y(40, 1.0);
    y[0] = 0.0;
    y[10] = 1.1; // disturbance at sample 10, back in band at 12
    y[11] = 1.03;
    y[20] = 1.2; // at 20, never back before 30
    for (int k = 21; k < 30; ++k) {
        y[static_cast<std::size_t>(k)] = 1.1;
    }
    y[30] = 1.3; // at 30, back at 33
    y[31] = 1.2;
    y[32] = 1.05;
    SimulationResult r = response(y);
    r.disturbanceSamples = {10, 20, 30};
    const ResponseMetrics m = computeMetrics(r, unitStep(), 0.0);
    QCOMPARE(m.recoveryTimes.size(), std::size_t(3));
    QVERIFY(m.recoveryTimes[0] && !m.recoveryTimes[1] && m.recoveryTimes[2]);
    ARMTUNE_COMPARE_ABS(*m.recoveryTimes[0], 0.2, 1e-15);
    ARMTUNE_COMPARE_ABS(*m.recoveryTimes[2], 0.3, 1e-15);
    ARMTUNE_COMPARE_ABS(*m.settlingTime, 0.1, 1e-15); // before the first disturbance
}

void TestMetrics::costAndPeakTorque() {
    SimulationResult r = response({0.0, 0.5, 1.0});
    r.velocity = {0.0, 2.0, 0.0};
    r.torque = {3.0, -1.0, 7.0}; // the last torque is never applied
    DesignInput in = unitStep();
    in.q1 = 4.0;
    in.q2 = 1.0;
    in.r = 2.0;
    const ResponseMetrics m = computeMetrics(r, in, 1.0);
    ARMTUNE_COMPARE_ABS(m.peakTorque, 3.0, 0.0);
    // 1/2 [4*1 + 0 + 2*(1-3)^2] + 1/2 [4*0.25 + 1*4 + 2*(1+1)^2]
    ARMTUNE_COMPARE_ABS(m.cost, 0.5 * (4 + 8) + 0.5 * (1 + 4 + 8), 1e-15);
}

void TestMetrics::paperDeadbeat() {
    const DesignInput in = presetInput(Preset::Paper);
    const Design d = computeDesign(in);
    const SimulationResult r = simulate(in, d, Plant::Linear, Controller::Deadbeat);
    const ResponseMetrics m = computeMetrics(r, in, d.holdingTorque);
    ARMTUNE_COMPARE_ABS(*m.settlingTime, 0.2, 1e-15);       // two samples
    ARMTUNE_COMPARE_ABS(*m.riseTime, 0.18 - 0.02, 1e-12);   // 0.25 at T: linear pieces
    ARMTUNE_COMPARE_ABS(m.peakTorque, 0.1646053254, 1e-10); // R at rest at 0
    QCOMPARE(m.recoveryTimes.size(), std::size_t(2));
    ARMTUNE_COMPARE_ABS(*m.recoveryTimes[0], 0.2, 1e-12);
    ARMTUNE_COMPARE_ABS(*m.recoveryTimes[1], 0.2, 1e-12);
    ARMTUNE_COMPARE_ABS(*m.steadyStateError, 0.0, 1e-12);
}

QTEST_APPLESS_MAIN(TestMetrics)
#include "test_metrics.moc"
