// Deadbeat: both poles at 0, so (G - HK)^2 = 0 and the linear model reaches the target in
// exactly two steps from any state; closed forms against Ackermann; singular sampling.

#include "compare.h"
#include "design_grid.h"

#include "deadbeat.h"
#include "design.h"
#include "simulation.h"

#include <QTest>

#include <Eigen/LU>

#include <random>

using namespace armtune;
using armtune::test::designGrid;

namespace {
/// The closed-loop matrix in the scaled state (theta, T omega), where both entries have the
/// unit rad and the same size, so a norm is meaningful.
Eigen::Matrix2d scaledClosedLoop(const Design& d) {
    const double T = d.discrete.period;
    const Eigen::Matrix2d S = Eigen::Vector2d(1.0, T).asDiagonal();
    const Eigen::Matrix2d Si = Eigen::Vector2d(1.0, 1.0 / T).asDiagonal();
    return S * (d.discrete.G - d.discrete.H * d.deadbeat.value->K) * Si;
}
} // namespace

class TestDeadbeat : public QObject {
    Q_OBJECT
private slots:
    void nilpotentAndTwoSteps_data() { armtune::test::addGridRows(); }
    void nilpotentAndTwoSteps();
    void closedFormMatchesAckermann_data() { armtune::test::addGridRows(); }
    void closedFormMatchesAckermann();
    void freeMassClosedForm();
    void singularSampling_data();
    void singularSampling();
    void singularPeriodsList();
    void otherControllerSurvivesSingularDeadbeat();
};

void TestDeadbeat::nilpotentAndTwoSteps() {
    QFETCH(int, index);
    const DesignInput base = designGrid()[static_cast<std::size_t>(index)].input;
    const Design d = computeDesign(base);
    QVERIFY2(d.deadbeat.ok(), d.deadbeat.error.c_str());
    // (G - HK)^2 = 0 (STYLE.md), in the scaled state.
    // Rounding in G - HK is relative to |G| + |HK|, which can be far larger than |G - HK|
    // (T = 1 s above horizontal: |G| ~ 450), so that is the scale.
    const Eigen::Matrix2d M = scaledClosedLoop(d);
    const double T = base.period;
    const Eigen::Matrix2d S = Eigen::Vector2d(1.0, T).asDiagonal();
    const Eigen::Matrix2d Si = Eigen::Vector2d(1.0, 1.0 / T).asDiagonal();
    const double parts =
        (S * d.discrete.G * Si).norm() + (S * d.discrete.H * d.deadbeat.value->K * Si).norm();
    const double scale = parts * parts;
    ARMTUNE_VERIFY_BELOW((M * M).norm() / scale, 1e-13);

    // From seeded arbitrary initial states, the linear plant is at (theta_r, 0) at t = 2T.
    std::mt19937 rng(static_cast<unsigned>(index) + 1u);
    std::uniform_real_distribution<double> angle(-1.0, 1.0), rate(-5.0, 5.0);
    for (int trial = 0; trial < 4; ++trial) {
        DesignInput in = base;
        in.disturbances.clear();
        in.simulation.duration = 3 * in.period;
        in.simulation.initialAngle = angle(rng);
        in.simulation.initialVelocity = rate(rng);
        const SimulationResult r = simulate(in, d, Plant::Linear, Controller::Deadbeat);
        QCOMPARE(r.angle.size(), std::size_t(4));
        // The initial error in the scaled state sets the scale of what is left at 2T.
        const double e0 = std::hypot(in.simulation.initialAngle - in.setpoint,
                                     in.period * in.simulation.initialVelocity) +
                          std::abs(in.setpoint - d.model.theta0);
        const double tol = 1e-11 * e0 * scale;
        for (std::size_t k = 2; k < 4; ++k) {
            ARMTUNE_COMPARE_ABS(r.angle[k], in.setpoint, tol);
            ARMTUNE_COMPARE_ABS(in.period * r.velocity[k], 0.0, tol);
        }
    }
}

void TestDeadbeat::closedFormMatchesAckermann() {
    QFETCH(int, index);
    DesignInput in = designGrid()[static_cast<std::size_t>(index)].input;
    in.arm.damping = 0.0;
    const Design d = computeDesign(in); // closed form (no damping)
    QVERIFY2(d.deadbeat.ok(), d.deadbeat.error.c_str());
    Eigen::Matrix2d ctrb;
    ctrb << d.discrete.H, d.discrete.G * d.discrete.H;
    const Eigen::RowVector2d ackermann =
        Eigen::RowVector2d(0.0, 1.0) * ctrb.inverse() * d.discrete.G * d.discrete.G;
    const Eigen::RowVector2d& K = d.deadbeat.value->K;
    // Compare in the scaled state: K1 and K2 T have the same unit.
    const double T = in.period;
    const double scale = std::abs(ackermann(0)) + std::abs(ackermann(1) / T);
    ARMTUNE_COMPARE_ABS(K(0), ackermann(0), 1e-9 * scale);
    ARMTUNE_COMPARE_ABS(K(1) / T, ackermann(1) / T, 1e-9 * scale);
}

void TestDeadbeat::freeMassClosedForm() {
    // C1 = 0: K1 = 1/(C2 T^2), K2 = 3/(2 C2 T) (docs/method.md section 3).
    DesignInput in;
    in.arm.gravity = 0.0;
    const Design d = computeDesign(in);
    const double C2 = d.model.C2, T = in.period;
    ARMTUNE_COMPARE_REL(d.deadbeat.value->K(0), 1.0 / (C2 * T * T), 1e-14);
    ARMTUNE_COMPARE_REL(d.deadbeat.value->K(1), 3.0 / (2.0 * C2 * T), 1e-14);
    ARMTUNE_COMPARE_REL(d.deadbeat.value->controllability, 1.0, 1e-14);
}

void TestDeadbeat::singularSampling_data() {
    QTest::addColumn<int>("preset");
    QTest::addColumn<double>("period");
    QTest::addColumn<QString>("nearest");
    // docs/method.md section 4: first singular T 0.4788355371 s (paper), 0.4485701465 s (theta0 =
    // 0).
    QTest::newRow("paper k=1") << int(Preset::Paper) << 0.4788355371 << "0.4788355371 s";
    QTest::newRow("paper k=2") << int(Preset::Paper) << 2 * 0.4788355371 << "0.957671074";
    QTest::newRow("theta0=0 k=1") << int(Preset::PaperTheta0Zero) << 0.4485701465
                                  << "0.4485701465 s";
}

void TestDeadbeat::singularSampling() {
    QFETCH(int, preset);
    QFETCH(double, period);
    QFETCH(QString, nearest);
    DesignInput in = presetInput(static_cast<Preset>(preset));
    in.period = period;
    const LinearModel m = linearize(in.arm, in.operatingPoint());
    const DiscreteModel d = discretize(m, period);
    QVERIFY_THROWS_EXCEPTION(std::runtime_error, designDeadbeat(m, d, in.setpoint, 0.0));
    try {
        designDeadbeat(m, d, in.setpoint, 0.0);
    } catch (const std::runtime_error& e) {
        const QString msg = QString::fromStdString(e.what());
        QVERIFY2(msg.contains("singular"), qPrintable(msg));
        QVERIFY2(msg.contains(nearest), qPrintable(msg));
        QVERIFY2(msg.startsWith("the sampling period T = "), qPrintable(msg));
    }
    // A period 1 % away is regular again.
    QVERIFY(designDeadbeat(m, discretize(m, period * 1.01), in.setpoint, 0.0).K.allFinite());
}

void TestDeadbeat::singularPeriodsList() {
    const LinearModel m = linearize(ArmParameters{}, 0.5);
    const std::vector<double> p = singularPeriods(m, 0.1, 2);
    QCOMPARE(p.size(), std::size_t(2));
    ARMTUNE_COMPARE_REL(p[0], 0.4788355371, 1e-9);
    ARMTUNE_COMPARE_REL(p[1], 2 * 0.4788355371, 1e-9);
    const std::vector<double> mid = singularPeriods(m, 1.2, 2); // between k = 2 and k = 3
    ARMTUNE_COMPARE_REL(mid[0], 2 * 0.4788355371, 1e-9);
    ARMTUNE_COMPARE_REL(mid[1], 3 * 0.4788355371, 1e-9);
    // Above horizontal (C1 < 0) and free mass (C1 = 0): never singular.
    QVERIFY(singularPeriods(linearize(ArmParameters{}, 2.5), 0.1).empty());
    ArmParameters free;
    free.gravity = 0.0;
    QVERIFY(singularPeriods(linearize(free, 0.0), 0.1).empty());
}

void TestDeadbeat::otherControllerSurvivesSingularDeadbeat() {
    DesignInput in = presetInput(Preset::Paper);
    in.period = 0.4788355371;
    const Design d = computeDesign(in);
    QVERIFY(!d.deadbeat.ok());
    QVERIFY(QString::fromStdString(d.deadbeat.error).contains("0.4788355371 s"));
    QVERIFY2(d.lqr.ok(), d.lqr.error.c_str());
    QVERIFY(d.lqr.value->residual < 1e-12);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             simulate(in, d, Plant::Linear, Controller::Deadbeat));
    const SimulationResult r = simulate(in, d, Plant::Linear, Controller::Lqr);
    QCOMPARE(r.status, SimulationStatus::Completed);
}

QTEST_APPLESS_MAIN(TestDeadbeat)
#include "test_deadbeat.moc"
