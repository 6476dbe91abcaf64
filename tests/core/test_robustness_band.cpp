// The Monte Carlo band (docs/method.md section 9): with spread 0 (no friction, no delay)
// every drawn arm is the model, so the band collapses onto the design's own response bit for
// bit; with a spread it holds the nominal response, it grows with the arms drawn (the draws
// of N arms begin with those of fewer), it does not depend on the threads, and it is the
// envelope of the single responses of the drawn arms that did not diverge.

#include "compare.h"

#include "evaluation.h"
#include "metrics.h"
#include "report.h"
#include "robustness_band.h"
#include "robustness_draw.h"

#include <QTest>

using namespace armtune;

class TestRobustnessBand : public QObject {
    Q_OBJECT
private slots:
    void spreadZeroIsTheNominalResponse_data();
    void spreadZeroIsTheNominalResponse();
    void holdsTheNominalResponse();
    void growsWithTheArmsAndIgnoresThreads();
    void isTheEnvelopeOfTheArmsThatHeld();
    void delayedArmsKeepTheSamples();
    void reports();
    void refusesBadDraws();
};

void TestRobustnessBand::spreadZeroIsTheNominalResponse_data() {
    QTest::addColumn<Plant>("plant");
    QTest::newRow("nonlinear") << Plant::Nonlinear;
    QTest::newRow("linear") << Plant::Linear;
}

void TestRobustnessBand::spreadZeroIsTheNominalResponse() {
    QFETCH(Plant, plant);
    const DesignInput in = presetInput(Preset::Paper);
    const Evaluation e = evaluate(in);
    const RobustnessBand band = monteCarloBand(in, 7, 0.0, 3, plant, 2);
    QCOMPARE(band.arms, 7);
    for (Controller c : {Controller::Deadbeat, Controller::Lqr}) {
        const SimulationResult& s = *e.response(c, plant).result.value;
        const ControllerBand& b = *band.of(c);
        QCOMPARE(b.arms, 7);
        QCOMPARE(b.unstable, 0);
        QCOMPARE(band.time, s.time);
        QCOMPARE(b.angleMin, s.angle); // exact: operator== of the vectors
        QCOMPARE(b.angleMax, s.angle);
        QCOMPARE(band.fineTime, s.fineTime);
        QCOMPARE(b.fineMin, s.fineAngle);
        QCOMPARE(b.fineMax, s.fineAngle);
    }
}

void TestRobustnessBand::holdsTheNominalResponse() {
    // Not a theorem for a random draw, but for this one (100 arms within +-20 %) the arms
    // lie on both sides of the model at every sample after the start.
    const DesignInput in = presetInput(Preset::Paper);
    const Evaluation e = evaluate(in);
    const RobustnessBand band = monteCarloBand(in, 100, 0.2, 1, Plant::Nonlinear, 2);
    for (Controller c : {Controller::Deadbeat, Controller::Lqr}) {
        const SimulationResult& s = *e.response(c, Plant::Nonlinear).result.value;
        const ControllerBand& b = *band.of(c);
        QCOMPARE(b.angleMin.size(), s.angle.size());
        double widest = 0.0;
        for (std::size_t k = 0; k < s.angle.size(); ++k) {
            ARMTUNE_VERIFY_BELOW(b.angleMin[k], s.angle[k]);
            ARMTUNE_VERIFY_BELOW(s.angle[k], b.angleMax[k]);
            widest = std::max(widest, b.angleMax[k] - b.angleMin[k]);
        }
        QVERIFY2(widest > 0.01, "a spread of 20 % widens the band");
        for (std::size_t k = 0; k < b.fineMin.size(); ++k) {
            ARMTUNE_VERIFY_BELOW(b.fineMin[k], b.fineMax[k]);
        }
    }
}

void TestRobustnessBand::growsWithTheArmsAndIgnoresThreads() {
    DesignInput in = presetInput(Preset::Paper);
    in.realArm.friction = 0.002;
    const RobustnessBand few = monteCarloBand(in, 20, 0.3, 5, Plant::Nonlinear, 1);
    const RobustnessBand many = monteCarloBand(in, 60, 0.3, 5, Plant::Nonlinear, 1);
    const RobustnessBand threaded = monteCarloBand(in, 60, 0.3, 5, Plant::Nonlinear, 3);
    for (Controller c : {Controller::Deadbeat, Controller::Lqr}) {
        const ControllerBand& f = *few.of(c);
        const ControllerBand& m = *many.of(c);
        QVERIFY(m.angleMin.size() >= f.angleMin.size());
        for (std::size_t k = 0; k < f.angleMin.size(); ++k) {
            ARMTUNE_VERIFY_BELOW(m.angleMin[k], f.angleMin[k]);
            ARMTUNE_VERIFY_BELOW(f.angleMax[k], m.angleMax[k]);
        }
        QCOMPARE(threaded.of(c)->angleMin, m.angleMin);
        QCOMPARE(threaded.of(c)->angleMax, m.angleMax);
        QCOMPARE(threaded.of(c)->fineMax, m.fineMax);
        QCOMPARE(threaded.of(c)->unstable, m.unstable);
    }
}

void TestRobustnessBand::isTheEnvelopeOfTheArmsThatHeld() {
    // The paper's example, 40 arms within +-30 %: some of each controller's responses
    // diverge or never come to rest. The band is the least and greatest theta of the others,
    // each simulated alone on its real arm; the unstable ones are counted.
    const DesignInput in = presetInput(Preset::Paper);
    const Design design = computeDesign(in);
    const RobustnessBand band = monteCarloBand(in, 40, 0.3, 2, Plant::Nonlinear, 2);
    const std::vector<RobustnessRow> arms = drawRealArms(in, 40, 0.3, 2);
    for (Controller c : {Controller::Deadbeat, Controller::Lqr}) {
        std::vector<double> lo, hi;
        int unstable = 0, diverged = 0;
        for (const RobustnessRow& arm : arms) {
            const DesignInput real = realArmAt(in, arm);
            const SimulationResult r = simulate(real, design, Plant::Nonlinear, c);
            const bool completed = r.status == SimulationStatus::Completed;
            diverged += completed ? 0 : 1;
            if (!completed ||
                !computeMetrics(r, real, design.holdingTorque).steadyStateError.has_value()) {
                ++unstable;
                continue;
            }
            if (lo.empty()) {
                lo = hi = r.angle;
            }
            for (std::size_t k = 0; k < r.angle.size(); ++k) {
                lo[k] = std::min(lo[k], r.angle[k]);
                hi[k] = std::max(hi[k], r.angle[k]);
            }
        }
        const ControllerBand& b = *band.of(c);
        QVERIFY2(diverged > 0 && unstable > diverged, "arms that diverge, and that never rest");
        QCOMPARE(b.arms, 40);
        QCOMPARE(b.unstable, unstable);
        QCOMPARE(b.angleMin, lo);
        QCOMPARE(b.angleMax, hi);
    }
}

void TestRobustnessBand::delayedArmsKeepTheSamples() {
    // Delays drawn in [0, tau] move the fine trace's switch points from arm to arm: the
    // envelope is then given at the samples only.
    DesignInput in = presetInput(Preset::Paper);
    in.sensor.delay = 0.015;
    const RobustnessBand band = monteCarloBand(in, 30, 0.1, 2, Plant::Linear, 2);
    QCOMPARE(band.time.size(), std::size_t{91});
    const ControllerBand& lqr = *band.lqr;
    QCOMPARE(lqr.angleMin.size(), std::size_t{91});
    QVERIFY(band.fineTime.empty());
    QVERIFY(lqr.fineMin.empty());
    for (std::size_t k = 0; k < lqr.angleMin.size(); ++k) {
        ARMTUNE_VERIFY_BELOW(lqr.angleMin[k], lqr.angleMax[k]);
    }
}

void TestRobustnessBand::reports() {
    const DesignInput in = presetInput(Preset::Paper);
    const RobustnessBand band = monteCarloBand(in, 5, 0.1, 1, Plant::Nonlinear, 1);
    const std::string csv = bandReport(band, ReportFormat::Csv);
    QVERIFY(csv.rfind("t,deadbeat_theta_min,deadbeat_theta_max,lqr_theta_min,lqr_theta_max\n", 0) ==
            0);
    QCOMPARE(std::count(csv.begin(), csv.end(), '\n'), std::ptrdiff_t{92}); // header + 91
    const std::string json = bandReport(band, ReportFormat::Json);
    QVERIFY(json.find("\"thetaMin\"") != std::string::npos);
    QVERIFY(json.find("nan") == std::string::npos);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, bandReport(band, ReportFormat::Markdown));
}

void TestRobustnessBand::refusesBadDraws() {
    const DesignInput in = presetInput(Preset::Paper);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             monteCarloBand(in, 0, 0.2, 1, Plant::Nonlinear));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             monteCarloBand(in, 10, 1.0, 1, Plant::Nonlinear));
    DesignInput bad = in;
    bad.period = -1.0;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             monteCarloBand(bad, 10, 0.1, 1, Plant::Nonlinear));
}

QTEST_APPLESS_MAIN(TestRobustnessBand)
#include "test_robustness_band.moc"
