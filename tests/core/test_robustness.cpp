// Robustness (docs/method.md section 9): a real arm equal to the model reproduces the
// design's own responses; on the linear plant the loop gain scales exactly with 1/mass ratio,
// so the deadbeat fails just below the ratio 1/GM = 0.72104 and holds just above; the Monte
// Carlo draws are reproducible from the seed and independent of the threads.

#include "compare.h"

#include "evaluation.h"
#include "robustness.h"
#include "robustness_draw.h"

#include <QTest>

using namespace armtune;

class TestRobustness : public QObject {
    Q_OBJECT
private slots:
    void modelPointIsTheDesign();
    void lighterRodBreaksTheDeadbeatAtItsGainMargin();
    void delayAxis();
    void monteCarloIsReproducible();
    void refusesRatiosOutOfRange();
    void aRaisedStopEndsTheStudy();
    void runStudySaysWhatHappened();
};

void TestRobustness::modelPointIsTheDesign() {
    const DesignInput in = presetInput(Preset::Paper);
    const Evaluation e = evaluate(in);
    for (Plant p : {Plant::Nonlinear, Plant::Linear}) {
        const std::vector<RobustnessRow> rows = mismatchMap(
            in, GridSpec{1.0, 1.0, 1}, GridSpec{1.0, 1.0, 1}, SecondAxis::LengthRatio, p);
        QCOMPARE(rows.size(), std::size_t{2});
        for (const RobustnessRow& r : rows) {
            const ResponseMetrics& m = e.response(r.controller, p).metrics;
            QCOMPARE(r.peakTorque, m.peakTorque);
            QCOMPARE(r.cost, m.cost);
            QCOMPARE(r.settlingTime, m.settlingTime);
            QVERIFY(r.stable);
        }
        const LoopMargins& db = *e.margins.deadbeat;
        QCOMPARE(*rows[0].gainMargin, *db.gainMargin);
    }
}

void TestRobustness::lighterRodBreaksTheDeadbeatAtItsGainMargin() {
    // The mass enters the linear model through C2 = 3/(m l^2) only (C1 = (3g/2l) cos theta_0
    // does not depend on it), so the real arm's loop gain is L / ratio: the deadbeat, whose
    // gain margin is 1.386882097 (docs/method.md section 8.3), fails at ratio 1/1.386882097.
    const DesignInput in = presetInput(Preset::Paper);
    const double edge = 1.0 / 1.386882097;
    const std::vector<RobustnessRow> rows =
        mismatchMap(in, GridSpec{edge - 5e-4, edge + 5e-4, 2}, GridSpec{1.0, 1.0, 1},
                    SecondAxis::LengthRatio, Plant::Linear);
    QCOMPARE(rows.size(), std::size_t{4});
    QCOMPARE(rows[0].controller, Controller::Deadbeat);
    QVERIFY(!rows[0].gainMargin); // 0.7205: loop gain x 1.3879, the real loop is unstable
    QVERIFY(rows[2].stable);      // 0.7215: x 1.3860
    ARMTUNE_COMPARE_REL(*rows[2].gainMargin, 1.386882097 * rows[2].massRatio, 1e-8);
    // So slowly, there, that 9 s do not show it; at 0.6 the response diverges.
    const std::vector<RobustnessRow> light = mismatchMap(
        in, GridSpec{0.6, 0.6, 1}, GridSpec{1.0, 1.0, 1}, SecondAxis::LengthRatio, Plant::Linear);
    QVERIFY(!light[0].stable);
    // A heavier payload only slows it down.
    DesignInput loaded = in;
    loaded.arm.payload = 0.02;
    const std::vector<RobustnessRow> heavy =
        mismatchMap(loaded, GridSpec{1.0, 1.3, 2}, GridSpec{1.0, 1.0, 1}, SecondAxis::LengthRatio,
                    Plant::Linear);
    QVERIFY(heavy[2].stable && heavy[2].gainMargin);
}

void TestRobustness::delayAxis() {
    const DesignInput in = presetInput(Preset::Paper);
    const std::vector<RobustnessRow> rows = mismatchMap(
        in, GridSpec{1.0, 1.0, 1}, GridSpec{0.0, 0.05, 2}, SecondAxis::Delay, Plant::Nonlinear);
    QCOMPARE(rows.size(), std::size_t{4});
    QCOMPARE(rows[2].delay, 0.05);
    QVERIFY(rows[0].stable && !rows[2].stable); // 0.5 T of delay: the deadbeat diverges
    QVERIFY(rows[3].stable);                    // the LQR holds
}

void TestRobustness::monteCarloIsReproducible() {
    DesignInput in = presetInput(Preset::Paper);
    in.realArm.friction = 0.002;
    in.sensor.delay = 0.01;
    const MonteCarloResult a = monteCarlo(in, 60, 0.2, 7, Plant::Nonlinear, 1);
    const MonteCarloResult b = monteCarlo(in, 60, 0.2, 7, Plant::Nonlinear, 2);
    QCOMPARE(a.rows.size(), std::size_t{120});
    QCOMPARE(b.rows.size(), a.rows.size());
    for (std::size_t i = 0; i < a.rows.size(); ++i) {
        QCOMPARE(a.rows[i].massRatio, b.rows[i].massRatio);
        QCOMPARE(a.rows[i].cost, b.rows[i].cost);
        QVERIFY(a.rows[i].massRatio >= 0.8 && a.rows[i].massRatio <= 1.2);
        QVERIFY(a.rows[i].friction >= 0.0 && a.rows[i].friction <= 0.002);
        QVERIFY(a.rows[i].delay >= 0.0 && a.rows[i].delay <= 0.01);
    }
    QCOMPARE(a.deadbeat->arms, 60);
    int stable = 0;
    for (const RobustnessRow& r : a.rows) {
        stable += r.controller == Controller::Lqr && r.stable ? 1 : 0;
    }
    QCOMPARE(a.lqr->fractionStable, stable / 60.0);
    QVERIFY(a.lqr->p95PeakTorque >= a.lqr->medianPeakTorque);
    const MonteCarloResult c = monteCarlo(in, 60, 0.2, 8, Plant::Nonlinear, 1);
    QVERIFY(c.rows[0].massRatio != a.rows[0].massRatio);
}

void TestRobustness::refusesRatiosOutOfRange() {
    const DesignInput in = presetInput(Preset::Paper);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             mismatchMap(in, GridSpec{1e-4, 1.0, 2}, GridSpec{1.0, 1.0, 1},
                                         SecondAxis::LengthRatio, Plant::Nonlinear));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             mismatchMap(in, GridSpec{1.0, 1.0, 1}, GridSpec{0.0, 0.5, 2},
                                         SecondAxis::Delay, Plant::Nonlinear)); // > 3 T
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, monteCarlo(in, 10, 1.5, 1, Plant::Nonlinear));
}

QTEST_APPLESS_MAIN(TestRobustness)
void TestRobustness::aRaisedStopEndsTheStudy() {
    const DesignInput in = presetInput(Preset::Paper);
    const GridSpec g{0.8, 1.2, 5};
    std::atomic<bool> stop{false};
    QCOMPARE(
        mismatchMap(in, g, g, SecondAxis::LengthRatio, Plant::Nonlinear, 2, false, &stop).size(),
        std::size_t{50}); // lowered: the whole study
    stop = true;
    QVERIFY_THROWS_EXCEPTION(StudyStopped, mismatchMap(in, g, g, SecondAxis::LengthRatio,
                                                       Plant::Nonlinear, 2, false, &stop));
    QVERIFY_THROWS_EXCEPTION(StudyStopped,
                             monteCarlo(in, 20, 0.2, 1, Plant::Nonlinear, 2, nullptr, &stop));
}

void TestRobustness::runStudySaysWhatHappened() {
    std::atomic<int> done{0};
    QVERIFY(runStudy(100, 2, [&](unsigned, std::size_t) { ++done; }));
    QCOMPARE(done.load(), 100);
    // Job 10 raises the stop: the rest are skipped, and runStudy says so though the flag is
    // lowered again before anyone looks at it.
    std::atomic<bool> stop{false};
    done = 0;
    const bool whole = runStudy(
        100, 1,
        [&](unsigned, std::size_t j) {
            ++done;
            stop = stop || j == 10;
        },
        &stop);
    stop = false;
    QVERIFY(!whole);
    QCOMPARE(done.load(), 11);
    // A job that throws: the exception reaches the caller after every thread has ended.
    QVERIFY_THROWS_EXCEPTION(std::runtime_error, runStudy(100, 2, [](unsigned, std::size_t j) {
                                 if (j == 7) {
                                     throw std::runtime_error("job 7");
                                 }
                             }));
}

#include "test_robustness.moc"
