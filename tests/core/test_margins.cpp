// Stability margins (docs/method.md section 8): the paper's example and the free mass against
// the reference values there; and properties over a grid of designs and delays: at the gain
// margin (and the lower one) a closed-loop pole is on the unit circle, a crossover has
// |L| = 1, Ms is the maximum of 1/|1 + L| on a dense grid, and one whole sample of delay
// puts the free mass's deadbeat loop at a spectral radius of about 1.525.

#include "compare.h"

#include "design.h"
#include "evaluation.h"
#include "lqr.h"
#include "margins.h"
#include "simulation.h"

#include <QTest>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <random>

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
    void delayAugmentedIsTheRecursion_data();
    void delayAugmentedIsTheRecursion();
    void dynamicLawMargins_data();
    void dynamicLawMargins();
    void staticLawIsTheGain();
    void generalLawIsItsTransferFunction();
    void badLawIsRefused();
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

void TestMargins::delayAugmentedIsTheRecursion_data() {
    QTest::addColumn<double>("delay"); // in periods
    QTest::addColumn<int>("p");        // ceil(delay / T)
    for (const auto& [delay, p] : {std::pair{0.0, 0}, {0.25, 1}, {1.0, 1}, {1.5, 2}, {3.0, 3}}) {
        QTest::addRow("delay %g T", delay) << delay << p;
    }
}

void TestMargins::delayAugmentedIsTheRecursion() {
    // docs/method.md section 8.4: stepping [x; u(k-1) ... u(k-p)] gives the x(k) of the
    // DelayedPlant recursion x(k+1) = G x + H0 u(k-m) + H1 u(k-m-1) for any inputs, and of
    // the simulation (the linear plant's exact ZOH with the delay inside the period, section
    // 7.3) for the open-loop step torque.
    QFETCH(double, delay);
    QFETCH(int, p);
    DesignInput in = presetInput(Preset::Paper);
    in.arm.damping = 0.01;
    in.sensor.delay = delay * in.period;
    in.simulation.initialAngle = 0.2;
    in.simulation.initialVelocity = 0.3;
    in.simulation.duration = 2.5;
    in.disturbances.clear();
    const Loops l = loops(in);
    const AugmentedModel a = delayAugmented(l.plant);
    QCOMPARE(a.delayStates, p);
    QCOMPARE(a.size(), 2 + p);
    QCOMPARE(a.Gamma.size(), Eigen::Index{2 + p});
    // Any inputs: random torques, and random ones before k = 0.
    std::mt19937_64 rng(14);
    std::uniform_real_distribution<double> draw(-1.0, 1.0);
    const int n = 40, m = l.plant.wholeSamples;
    std::vector<double> u(static_cast<std::size_t>(n + p)); // u[j + p] = u(j), j = -p ... n-1
    for (double& v : u) {
        v = draw(rng);
    }
    auto input = [&](int j) { return u[static_cast<std::size_t>(j + p)]; };
    Eigen::Vector2d x(0.1, -0.4);
    Eigen::VectorXd z(2 + p);
    z.head<2>() = x;
    for (int i = 1; i <= p; ++i) {
        z(1 + i) = input(-i);
    }
    for (int k = 0; k < n; ++k) {
        x = l.plant.G * x + l.plant.H0 * input(k - m) +
            (p > m ? Eigen::Vector2d(l.plant.H1 * input(k - m - 1)) : Eigen::Vector2d::Zero());
        z = a.Phi * z + a.Gamma * input(k);
        ARMTUNE_VERIFY_BELOW((z.head<2>() - x).norm(), 1e-13 * (1.0 + x.norm()));
    }
    // The simulation of the step torque u_ss on the linear plant; before the first command
    // arrives it holds the torque that keeps the model at rest at theta(0) (section 7.3).
    const SimulationResult r = simulate(in, l.design, Plant::Linear, Controller::None);
    const LinearModel& model = l.design.model;
    const double hold = model.C1 / model.C2 * (in.simulation.initialAngle - model.theta0);
    z.setConstant(hold); // the delayed torques, as deviations from u0
    z(0) = in.simulation.initialAngle - model.theta0;
    z(1) = in.simulation.initialVelocity;
    const double v = l.design.holdingTorque - model.u0;
    double largest = 0.0;
    for (std::size_t k = 0; k < r.angle.size(); ++k) {
        largest = std::max(largest, std::abs(r.angle[k] - model.theta0));
        ARMTUNE_COMPARE_ABS(r.angle[k] - model.theta0, z(0), 1e-12 * std::max(1.0, largest));
        ARMTUNE_COMPARE_ABS(r.velocity[k], z(1), 1e-11 * std::max(1.0, largest));
        z = a.Phi * z + a.Gamma * v;
    }
    QCOMPARE(r.angle.size(), std::size_t{26});
}

void TestMargins::dynamicLawMargins_data() {
    QTest::addColumn<double>("delay"); // in periods
    QTest::addColumn<bool>("integrator");
    for (const double delay : {0.25, 1.0, 1.5, 3.0}) {
        QTest::addRow("compensated LQR, delay %g T", delay) << delay << false;
    }
    QTest::addRow("LQI") << 0.0 << true;
    QTest::addRow("LQI compensated, delay 1.5 T") << 1.5 << true;
}

void TestMargins::dynamicLawMargins() {
    // A law designed by the DARE on the augmented model (Q = diag(q1, q2, 0 ... [, qi])), its
    // loop broken at the plant input with the law's memory inside the controller
    // (docs/method.md section 8.4): the loop is stable, its radius at k = 1 is that of
    // Phi - Gamma K, a closed-loop pole is on the unit circle at the gain margin(s), and
    // |L| = 1 at the crossovers. C(z) is checked against its closed form.
    QFETCH(double, delay);
    QFETCH(bool, integrator);
    DesignInput in = presetInput(Preset::Paper);
    in.sensor.delay = delay * in.period;
    const Loops l = loops(in);
    AugmentedModel a = delayAugmented(l.plant);
    if (integrator) {
        a = integralAugmented(a);
    }
    const int n = a.size();
    const Eigen::MatrixXd Q = augmentedWeights(a, in.q1, in.q2, 0.5);
    const DareSolutionN s = solveDare(a.Phi, a.Gamma, Q, in.r);
    const DynamicLaw law = augmentedLaw(a, s.K);
    QCOMPARE(law.states(), n - 2);
    // The dedicated helpers build the same law.
    if (!integrator || a.delayStates == 0) {
        const DynamicLaw own = integrator ? integralLaw(s.K, in.period) : delayCompensationLaw(s.K);
        QCOMPARE(own.Ac, law.Ac);
        QCOMPARE(own.Bx, law.Bx);
        QCOMPARE(own.Bu, law.Bu);
        QCOMPARE(own.Kc, law.Kc);
    }
    // C(z) in closed form at z = e^{j w T}: (zI - S)^-1 e1 = (z^-1 ... z^-p) for the delay
    // line, so C = Kx / (1 + sum Kc_i z^-i); C = Kx + Kc [T 0] / (z - 1) for the integrator.
    for (const double w : {0.7, 5.0, 20.0}) {
        const std::complex<double> zc = std::polar(1.0, w * in.period);
        std::complex<double> c0 = s.K(0), c1 = s.K(1), den = 1.0;
        for (int i = 1; i <= a.delayStates; ++i) {
            den += s.K(1 + i) * std::pow(zc, -i);
        }
        if (integrator) {
            c0 += s.K(n - 1) * in.period / (zc - 1.0);
        }
        const std::array<std::complex<double>, 2> P = delayedResolvent(l.plant, w);
        const std::complex<double> expected = (c0 * P[0] + c1 * P[1]) / den;
        ARMTUNE_VERIFY_BELOW(std::abs(loopGain(l.plant, law, w) - expected),
                             1e-12 * std::abs(expected));
    }
    // k = 1: the closed loop is Phi - Gamma K (with the law's copy of the delay line, whose
    // difference from the plant's decays in p steps: extra poles at 0).
    const Eigen::MatrixXd closed = a.Phi - a.Gamma * s.K;
    const double rho =
        Eigen::EigenSolver<Eigen::MatrixXd>(closed, false).eigenvalues().cwiseAbs().maxCoeff();
    ARMTUNE_COMPARE_ABS(closedLoopRadius(l.plant, law), rho, 1e-9);
    const LoopMargins m = loopMargins(l.plant, law);
    QVERIFY(m.stable);
    // Compensated, stable where the paper's LQR with the same delay is not (one sample or
    // more: its delay margin is 0.80 samples, docs/method.md section 8.3).
    if (delay >= 1.0) {
        QVERIFY(closedLoopRadius(l.plant, l.design.lqr.value->K) > 1.0);
    }
    QVERIFY(m.gainMargin);
    ARMTUNE_COMPARE_ABS(closedLoopRadius(l.plant, law, *m.gainMargin), 1.0, 1e-9);
    QVERIFY(closedLoopRadius(l.plant, law, *m.gainMargin * (1 - 1e-6)) < 1.0);
    QVERIFY(closedLoopRadius(l.plant, law, *m.gainMargin * (1 + 1e-6)) > 1.0);
    if (m.lowerGainMargin) {
        ARMTUNE_COMPARE_ABS(closedLoopRadius(l.plant, law, *m.lowerGainMargin), 1.0, 1e-9);
        QVERIFY(closedLoopRadius(l.plant, law, *m.lowerGainMargin * (1 + 1e-6)) < 1.0);
    }
    QVERIFY(m.phaseMargin);
    ARMTUNE_COMPARE_ABS(std::abs(loopGain(l.plant, law, *m.phaseMarginFrequency)), 1.0, 1e-10);
    for (const Crossover& c : m.crossovers) {
        ARMTUNE_COMPARE_ABS(std::abs(loopGain(l.plant, law, c.frequency)), 1.0, 1e-10);
    }
    ARMTUNE_COMPARE_REL(1.0 / std::abs(1.0 + loopGain(l.plant, law, m.sensitivityPeakFrequency)),
                        m.sensitivityPeak, 1e-12);
}

void TestMargins::staticLawIsTheGain() {
    // n_c = 0: the constant gain's numbers, exactly (over delays with and without fraction).
    for (const double delay : {0.0, 0.03, 0.1}) {
        DesignInput in = presetInput(Preset::Paper);
        in.sensor.delay = delay;
        const Loops l = loops(in);
        const Eigen::RowVector2d K = l.design.lqr.value->K;
        const LoopMargins a = loopMargins(l.plant, K), b = loopMargins(l.plant, staticLaw(K));
        QCOMPARE(b.stable, a.stable);
        QCOMPARE(b.gainMargin, a.gainMargin);
        QCOMPARE(b.phaseMargin, a.phaseMargin);
        QCOMPARE(b.delayMargin, a.delayMargin);
        QCOMPARE(b.sensitivityPeak, a.sensitivityPeak);
        QCOMPARE(b.crossovers.size(), a.crossovers.size());
        QCOMPARE(closedLoopRadius(l.plant, staticLaw(K), 1.3), closedLoopRadius(l.plant, K, 1.3));
        QCOMPARE(loopGain(l.plant, staticLaw(K), 3.0), loopGain(l.plant, K, 3.0));
    }
}

void TestMargins::generalLawIsItsTransferFunction() {
    // The margins evaluate C(z) as a ratio of characteristic polynomials (docs/method.md
    // section 8.4); here it is checked against C = (Kx + Kc R Bx) / (1 + Kc R Bu) with
    // R = (zI - Ac)^-1 from a complex LU, for laws of every size with general Ac, Bx, Bu (Ac
    // scaled to a spectral radius of 0.8), a delay line's nilpotent Ac, and an integrator near
    // z = 1 (the lowest frequencies of the sweep).
    DesignInput in = presetInput(Preset::Paper);
    in.sensor.delay = 0.03;
    const Loops l = loops(in);
    std::mt19937_64 rng(20261218);
    std::normal_distribution<double> gauss;
    auto random = [&](Eigen::Index rows, Eigen::Index cols, double scale) {
        Eigen::MatrixXd m(rows, cols);
        for (Eigen::Index i = 0; i < m.size(); ++i) {
            m(i) = scale * gauss(rng);
        }
        return m;
    };
    using Complex = std::complex<double>;
    int checked = 0;
    for (int n = 1; n <= kMaxLawStates; ++n) {
        for (int kind = 0; kind < 3; ++kind) {
            DynamicLaw law;
            law.Kx = random(1, 2, 10.0);
            law.Kc = random(1, n, 0.3);
            law.Bx = random(n, 2, 0.3);
            law.Bu = random(n, 1, 0.3);
            if (kind == 0) {
                law.Ac = random(n, n, 1.0);
                const double rho = Eigen::EigenSolver<Eigen::MatrixXd>(law.Ac, false)
                                       .eigenvalues()
                                       .cwiseAbs()
                                       .maxCoeff();
                law.Ac *= 0.8 / rho;
            } else if (kind == 1) { // a delay line: ones below the diagonal
                law.Ac = Eigen::MatrixXd::Zero(n, n);
                law.Ac.diagonal(-1).setOnes();
            } else { // an integrator on the first state
                law.Ac = 0.5 * Eigen::MatrixXd::Identity(n, n);
                law.Ac(0, 0) = 1.0;
            }
            for (const double w : {1e-4, 0.01, 0.7, 5.0, 20.0, 31.0}) {
                const Complex z = std::polar(1.0, w * in.period);
                const Eigen::MatrixXcd M =
                    z * Eigen::MatrixXcd::Identity(n, n) - law.Ac.cast<Complex>();
                const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(M);
                const Eigen::MatrixXcd rx = lu.solve(law.Bx.cast<Complex>());
                const Eigen::VectorXcd ru = lu.solve(law.Bu.cast<Complex>());
                const Eigen::RowVector2cd top =
                    law.Kx.cast<Complex>() + law.Kc.cast<Complex>() * rx;
                const Complex den = 1.0 + (law.Kc.cast<Complex>() * ru)(0);
                const std::array<Complex, 2> P = delayedResolvent(l.plant, w);
                const Complex expected = (top(0) * P[0] + top(1) * P[1]) / den;
                const Complex got = loopGain(l.plant, law, w);
                QVERIFY2(std::abs(got - expected) <= 1e-11 * std::abs(expected),
                         qPrintable(QStringLiteral("n_c %1, kind %2, w %3: |diff| %4 of %5")
                                        .arg(n)
                                        .arg(kind)
                                        .arg(w)
                                        .arg(std::abs(got - expected))
                                        .arg(std::abs(expected))));
                ++checked;
            }
        }
    }
    QCOMPARE(checked, kMaxLawStates * 3 * 6);
    // At z = 1 exactly the integrator's C is infinite (Bu = 0: the denominator is z - 1).
    const DynamicLaw integrator = integralLaw(Eigen::RowVector3d(1.0, 0.5, 0.2), in.period);
    QVERIFY(!std::isfinite(std::abs(loopGain(l.plant, integrator, 0.0))));
}

void TestMargins::badLawIsRefused() {
    const Loops l = loops(presetInput(Preset::Paper));
    DynamicLaw law = delayCompensationLaw(Eigen::RowVector3d(1.0, 0.5, 0.2));
    law.Ac = Eigen::MatrixXd::Zero(2, 2);
    try {
        loopMargins(l.plant, law);
        QFAIL("no exception");
    } catch (const std::invalid_argument& e) {
        QCOMPARE(QString::fromLatin1(e.what()),
                 QStringLiteral("dynamic law: Ac must be 1 x 1 (got 2 x 2)"));
    }
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             delayCompensationLaw(Eigen::RowVector2d(1.0, 0.5)));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, integralLaw(Eigen::RowVector4d::Ones(), 0.1));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, integralLaw(Eigen::RowVector3d::Ones(), 0.0));
    const AugmentedModel a = delayAugmented(l.plant);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, augmentedWeights(a, 4.0, -1.0));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, augmentedLaw(a, Eigen::RowVector3d::Ones()));
    law = integralLaw(Eigen::RowVector3d(1.0, 0.5, 0.2), 0.1);
    law.Bu(0) = std::nan("");
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, closedLoopRadius(l.plant, law));
}

QTEST_APPLESS_MAIN(TestMargins)
#include "test_margins.moc"
