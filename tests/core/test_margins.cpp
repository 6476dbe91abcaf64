// Stability margins (docs/method.md section 8): the paper's example and the free mass against
// the reference values there; and properties over a grid of designs and delays: at the gain
// margin (and the lower one) a closed-loop pole is on the unit circle, a crossover has
// |L| = 1, Ms is the maximum of 1/|1 + L| on a dense grid, and one whole sample of delay
// puts the free mass's deadbeat loop at a spectral radius of about 1.525.

#include "compare.h"

#include "design.h"
#include "evaluation.h"
#include "margins.h"

#include <QTest>

#include <cmath>

using namespace armtune;

namespace {

struct Loops {
    Design design;
    DelayedPlant plant;
};

Loops loops(const DesignInput& in) {
    Loops l{computeDesign(in), {}};
    l.plant = delayedPlant(l.design.model, l.design.discrete, in.sensor.delay);
    return l;
}

} // namespace

class TestMargins : public QObject {
    Q_OBJECT
private slots:
    void paperDeadbeat();
    void paperLqr();
    void freeMassDeadbeat_data();
    void freeMassDeadbeat();
    void properties_data();
    void properties();
    void openLoopUnstableHasLowerGainMargin();
    void delayMarginIsAPhaseLag();
    void evaluationKeepsMarginsUpToDate();
};

void TestMargins::paperDeadbeat() {
    const Loops l = loops(presetInput(Preset::Paper));
    const LoopMargins m = loopMargins(l.plant, l.design.deadbeat.value->K);
    QVERIFY(m.stable);
    // docs/method.md section 8.3.
    ARMTUNE_COMPARE_REL(*m.gainMargin, 1.386882097, 1e-9);
    ARMTUNE_COMPARE_REL(*m.gainMarginFrequency, kPi / 0.1, 1e-15); // at pi/T
    QVERIFY(!m.lowerGainMargin);
    QCOMPARE(m.crossovers.size(), std::size_t{1});
    ARMTUNE_COMPARE_REL(*m.phaseMargin, 27.97953772, 1e-9);
    ARMTUNE_COMPARE_REL(*m.phaseMarginFrequency, 18.14963855, 1e-9);
    ARMTUNE_COMPARE_REL(*m.delayMarginSamples, 0.2690604857, 1e-9);
    ARMTUNE_COMPARE_REL(*m.delayMargin, 0.02690604857, 1e-9);
    ARMTUNE_COMPARE_REL(m.sensitivityPeak, 3.5847668, 1e-7);
    ARMTUNE_COMPARE_REL(m.modulusMargin, 1.0 / m.sensitivityPeak, 1e-15);
}

void TestMargins::paperLqr() {
    const Loops l = loops(presetInput(Preset::Paper));
    const LoopMargins m = loopMargins(l.plant, l.design.lqr.value->K);
    QVERIFY(m.stable);
    // K1 < 0: the loop gain is negative at low frequency, and the gain margin is at z = 1.
    ARMTUNE_COMPARE_REL(*m.gainMargin, 1.829215471, 1e-9);
    QCOMPARE(*m.gainMarginFrequency, 0.0);
    QCOMPARE(m.crossovers.size(), std::size_t{2});
    ARMTUNE_COMPARE_REL(m.crossovers[0].frequency, 2.827246736, 1e-9);
    ARMTUNE_COMPARE_REL(m.crossovers[0].phaseMargin, -56.09451204, 1e-9);
    ARMTUNE_COMPARE_REL(m.crossovers[1].frequency, 13.29714143, 1e-9);
    ARMTUNE_COMPARE_REL(m.crossovers[1].phaseMargin, 61.19146402, 1e-9);
    ARMTUNE_COMPARE_REL(*m.phaseMargin, -56.09451204, 1e-9); // the least in magnitude
    ARMTUNE_COMPARE_REL(*m.delayMarginSamples, 0.8031745219, 1e-9);
    // |S| is largest at z = 1: 1 / |1 + L(1)|.
    ARMTUNE_COMPARE_REL(m.sensitivityPeak, 2.205959169, 1e-8);
    QCOMPARE(m.sensitivityPeakFrequency, 0.0);
}

void TestMargins::freeMassDeadbeat_data() {
    QTest::addColumn<double>("period");
    for (double T : {0.01, 0.1, 0.37, 1.5}) {
        QTest::addRow("T = %g s", T) << T;
    }
}

void TestMargins::freeMassDeadbeat() {
    // The deadbeat law on a free mass is the same loop in samples whatever T (docs/method.md
    // section 8.3): L(-1) = -3/4, so GM = 4/3 and Ms = 4 at pi/T.
    QFETCH(double, period);
    DesignInput in = presetInput(Preset::Paper);
    in.arm.gravity = 0.0;
    in.period = period;
    const Loops l = loops(in);
    const LoopMargins m = loopMargins(l.plant, l.design.deadbeat.value->K);
    ARMTUNE_COMPARE_REL(*m.gainMargin, 4.0 / 3.0, 1e-9);
    ARMTUNE_COMPARE_REL(*m.gainMarginFrequency, kPi / period, 1e-12);
    ARMTUNE_COMPARE_REL(*m.phaseMargin, 23.90571178, 1e-8);
    ARMTUNE_COMPARE_REL(*m.phaseMarginFrequency * period, 1.779413017, 1e-8);
    ARMTUNE_COMPARE_REL(*m.delayMarginSamples, 0.2344780985, 1e-8);
    ARMTUNE_COMPARE_REL(m.sensitivityPeak, 4.0, 1e-9);
    // One whole sample of delay: unstable, spectral radius about 1.525.
    const DelayedPlant late = delayedPlant(l.design.model, l.design.discrete, period);
    ARMTUNE_COMPARE_ABS(closedLoopRadius(late, l.design.deadbeat.value->K), 1.525, 5e-4);
    QVERIFY(!loopMargins(late, l.design.deadbeat.value->K).stable);
}

void TestMargins::properties_data() {
    QTest::addColumn<double>("setpoint");
    QTest::addColumn<double>("period");
    QTest::addColumn<double>("damping");
    QTest::addColumn<double>("delay"); // in periods
    for (double setpoint : {0.5, 1.4, -0.3}) {
        for (double period : {0.02, 0.1, 0.3}) {
            for (double damping : {0.0, 0.01}) {
                for (double delay : {0.0, 0.1, 0.5, 1.0}) {
                    QTest::addRow("theta_r %g, T %g, b %g, delay %g T", setpoint, period, damping,
                                  delay)
                        << setpoint << period << damping << delay;
                }
            }
        }
    }
}

void TestMargins::properties() {
    QFETCH(double, setpoint);
    QFETCH(double, period);
    QFETCH(double, damping);
    QFETCH(double, delay);
    DesignInput in = presetInput(Preset::Paper);
    in.setpoint = setpoint;
    in.period = period;
    in.arm.damping = damping;
    in.sensor.delay = delay * period;
    const Loops l = loops(in);
    int checked = 0;
    for (const Eigen::RowVector2d& K :
         {l.design.deadbeat.value->K, Eigen::RowVector2d(l.design.lqr.value->K)}) {
        const LoopMargins m = loopMargins(l.plant, K);
        QCOMPARE(m.stable, closedLoopRadius(l.plant, K) < 1.0);
        if (!m.stable) {
            continue;
        }
        ++checked;
        if (m.gainMargin) { // a closed-loop pole on the unit circle there, inside just below
            ARMTUNE_COMPARE_ABS(closedLoopRadius(l.plant, K, *m.gainMargin), 1.0, 1e-7);
            QVERIFY(closedLoopRadius(l.plant, K, *m.gainMargin * (1 - 1e-4)) < 1.0);
            QVERIFY(closedLoopRadius(l.plant, K, *m.gainMargin * (1 + 1e-4)) > 1.0);
        } else { // none below 1e6: stable all the way up to there
            QVERIFY(closedLoopRadius(l.plant, K, 2.0) < 1.0);
        }
        for (const Crossover& c : m.crossovers) {
            ARMTUNE_COMPARE_ABS(std::abs(loopGain(l.plant, K, c.frequency)), 1.0, 1e-10);
        }
        double dense = 0.0; // Ms on 20000 points
        for (int i = 0; i <= 20000; ++i) {
            const double w = kPi / period * i / 20000.0;
            dense = std::max(dense, 1.0 / std::abs(1.0 + loopGain(l.plant, K, w)));
        }
        // No point of the dense grid above Ms, and Ms is attained at its frequency.
        QVERIFY2(
            m.sensitivityPeak >= dense * (1 - 1e-12),
            qPrintable(QStringLiteral("Ms %1, dense grid %2").arg(m.sensitivityPeak).arg(dense)));
        ARMTUNE_COMPARE_REL(1.0 / std::abs(1.0 + loopGain(l.plant, K, m.sensitivityPeakFrequency)),
                            m.sensitivityPeak, 1e-12);
    }
    QVERIFY(checked > 0 || delay >= 0.5); // without delay both loops are stable
}

void TestMargins::openLoopUnstableHasLowerGainMargin() {
    // Above the horizontal the arm is unstable on its own: too little gain fails as well.
    DesignInput in = presetInput(Preset::Paper);
    in.setpoint = 2.2;
    const Loops l = loops(in);
    const Eigen::RowVector2d K = l.design.lqr.value->K;
    const LoopMargins m = loopMargins(l.plant, K);
    QVERIFY(m.stable);
    QVERIFY(m.lowerGainMargin);
    QVERIFY(*m.lowerGainMargin > 0.0 && *m.lowerGainMargin < 1.0);
    ARMTUNE_COMPARE_ABS(closedLoopRadius(l.plant, K, *m.lowerGainMargin), 1.0, 1e-7);
    QVERIFY(closedLoopRadius(l.plant, K, *m.lowerGainMargin * 0.99) > 1.0);
}

void TestMargins::delayMarginIsAPhaseLag() {
    // The delay margin is the phase margin's lag at the crossover: L e^{-j w tau} = -1 there.
    // Inside the zero-order hold a fractional delay is not a pure phase lag, and the exact
    // sampled loop tolerates more: the free mass's deadbeat is still stable at 0.29 T (its
    // delay margin is 0.234 T), see docs/method.md sections 7.3 and 8.2.
    DesignInput in = presetInput(Preset::Paper);
    in.arm.gravity = 0.0;
    const Loops l = loops(in);
    const Eigen::RowVector2d K = l.design.deadbeat.value->K;
    const LoopMargins m = loopMargins(l.plant, K);
    const std::complex<double> lagged = loopGain(l.plant, K, *m.phaseMarginFrequency) *
                                        std::polar(1.0, -*m.phaseMarginFrequency * *m.delayMargin);
    ARMTUNE_COMPARE_ABS(lagged.real(), -1.0, 1e-9);
    ARMTUNE_COMPARE_ABS(lagged.imag(), 0.0, 1e-9);
    const DelayedPlant exact = delayedPlant(l.design.model, l.design.discrete, 0.29 * in.period);
    QVERIFY(closedLoopRadius(exact, K) < 1.0);
    // A whole-sample extra delay is exact in z: with the delay margin in whole samples the
    // LQR (0.80 samples) is unstable at one sample.
    const Eigen::RowVector2d lqr = l.design.lqr.value->K;
    const LoopMargins ml = loopMargins(l.plant, lqr);
    QVERIFY(*ml.delayMarginSamples < 1.0);
    QVERIFY(closedLoopRadius(delayedPlant(l.design.model, l.design.discrete, in.period), lqr) >
            1.0);
}

void TestMargins::evaluationKeepsMarginsUpToDate() {
    // evaluate() reuses the margins when only the simulation changed, and computes them anew
    // when the delay or the design changed.
    DesignInput in = presetInput(Preset::Paper);
    const Evaluation first = evaluate(in);
    ARMTUNE_COMPARE_REL(*first.margins.deadbeat->gainMargin, 1.386882097, 1e-9);
    in.simulation.duration = 5.0;
    const Evaluation longer = evaluate(in, &first);
    QCOMPARE(*longer.margins.deadbeat->gainMargin, *first.margins.deadbeat->gainMargin);
    in.sensor.delay = 0.01;
    const Evaluation delayed = evaluate(in, &longer);
    const LoopMargins fresh = controllerMargins(in, delayed.design).deadbeat.value();
    QCOMPARE(*delayed.margins.deadbeat->gainMargin, *fresh.gainMargin);
    QVERIFY(*fresh.phaseMargin < *first.margins.deadbeat->phaseMargin); // delay costs phase
    in.q1 = 9.0;
    const Evaluation redesigned = evaluate(in, &delayed);
    QCOMPARE(*redesigned.margins.lqr->phaseMargin,
             *controllerMargins(in, redesigned.design).lqr->phaseMargin);
    QVERIFY(*redesigned.margins.lqr->phaseMargin != *delayed.margins.lqr->phaseMargin);
}

QTEST_APPLESS_MAIN(TestMargins)
#include "test_margins.moc"
