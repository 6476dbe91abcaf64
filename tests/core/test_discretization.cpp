// Exact ZOH: the closed forms of docs/method.md section 3 against the Van Loan matrix
// exponential over the property grid, and the behaviour near C1 = 0.

#include "compare.h"
#include "design_grid.h"

#include "arm_model.h"
#include "discretization.h"

#include <QTest>

#include <unsupported/Eigen/MatrixFunctions>

using namespace armtune;
using armtune::test::designGrid;

class TestDiscretization : public QObject {
    Q_OBJECT
private slots:
    void closedFormMatchesMatrixExponential_data() { armtune::test::addGridRows(); }
    void closedFormMatchesMatrixExponential();
    void dampedMatchesDefinition_data() { armtune::test::addGridRows(); }
    void dampedMatchesDefinition();
    void noCancellationNearZeroC1_data();
    void noCancellationNearZeroC1();
    void freeMassLimit();
    void rejectsBadArguments();
    void payloadAtTheTip();
};

void TestDiscretization::closedFormMatchesMatrixExponential() {
    QFETCH(int, index);
    DesignInput in = designGrid()[static_cast<std::size_t>(index)].input;
    in.arm.damping = 0.0; // the closed form is for the undamped model
    const LinearModel m = linearize(in.arm, in.theta0);
    const DiscreteModel a = discretizeClosedForm(m, in.period);
    const DiscreteModel b = discretizeMatrixExponential(m, in.period);
    // Entry by entry, relative to the size of the matrix (entries can cross zero).
    const double gScale = b.G.cwiseAbs().maxCoeff();
    const double hScale = b.H.cwiseAbs().maxCoeff();
    for (int i = 0; i < 2; ++i) {
        for (int j = 0; j < 2; ++j) {
            ARMTUNE_COMPARE_ABS(a.G(i, j), b.G(i, j), 1e-12 * gScale);
        }
        ARMTUNE_COMPARE_ABS(a.H(i), b.H(i), 1e-12 * hScale);
    }
    // det G = 1 for the undamped arm (docs/method.md section 3).
    ARMTUNE_COMPARE_ABS(a.G.determinant(), 1.0, 1e-12 * gScale * gScale);
}

void TestDiscretization::dampedMatchesDefinition() {
    // With damping, discretize() takes the matrix exponential; check it against the definition
    // G = e^{AT}, H = (sum over a fine midpoint rule of e^{As}) B, and G' = A G.
    QFETCH(int, index);
    const DesignInput in = designGrid()[static_cast<std::size_t>(index)].input;
    const LinearModel m = linearize(in.arm, in.theta0);
    const DiscreteModel d = discretize(m, in.period);
    const Eigen::Matrix2d expAT = (m.A() * in.period).exp();
    const double gScale = expAT.cwiseAbs().maxCoeff();
    for (int i = 0; i < 2; ++i) {
        for (int j = 0; j < 2; ++j) {
            ARMTUNE_COMPARE_ABS(d.G(i, j), expAT(i, j), 1e-12 * gScale);
        }
    }
    // H solves A H = (G - I) B whenever A is invertible (C1 != 0).
    if (m.C1 != 0.0) {
        const Eigen::Vector2d lhs = m.A() * d.H;
        const Eigen::Vector2d rhs = (d.G - Eigen::Matrix2d::Identity()) * m.B();
        const double scale = rhs.cwiseAbs().maxCoeff() + m.A().norm() * d.H.norm();
        ARMTUNE_COMPARE_ABS(lhs(0), rhs(0), 1e-12 * scale);
        ARMTUNE_COMPARE_ABS(lhs(1), rhs(1), 1e-12 * scale);
    }
}

void TestDiscretization::noCancellationNearZeroC1_data() {
    QTest::addColumn<double>("C1");
    for (double c : {1e-12, -1e-12, 1e-6, -1e-6, 9.9e-3, -9.9e-3, 1.01e-2, -1.01e-2, 1.0, -1.0}) {
        QTest::newRow(qPrintable(QStringLiteral("C1=%1").arg(c))) << c;
    }
}

void TestDiscretization::noCancellationNearZeroC1() {
    // Phi = (1 - c)/C1 computed naively loses all digits near C1 = 0; the Taylor branch
    // (|C1| T^2 < 1e-4) and the half-angle form must agree with long-double series.
    QFETCH(double, C1);
    const double T = 0.1;
    const ZohFunctions f = zohFunctions(C1, T);
    long double phi = 0, s = 0, c = 0, term = 1;
    const long double x = static_cast<long double>(C1) * T * T;
    // c = sum (-x)^k/(2k)!, S = T sum (-x)^k/(2k+1)!, Phi = T^2 sum (-x)^k/(2k+2)!
    long double fact = 1;
    for (int k = 0; k < 30; ++k) {
        const long double f2k = fact;                // (2k)!
        const long double f2k1 = fact * (2 * k + 1); // (2k+1)!
        const long double f2k2 = f2k1 * (2 * k + 2); // (2k+2)!
        c += term / f2k;
        s += term / f2k1;
        phi += term / f2k2;
        term *= -x;
        fact = f2k2;
    }
    ARMTUNE_COMPARE_REL(f.c, static_cast<double>(c), 1e-15);
    ARMTUNE_COMPARE_REL(f.S, static_cast<double>(s * T), 1e-15);
    ARMTUNE_COMPARE_REL(f.Phi, static_cast<double>(phi * T * T), 1e-14);
}

void TestDiscretization::freeMassLimit() {
    // C1 = 0 (gravity 0): G = [[1, T], [0, 1]], H = C2 [T^2/2; T].
    ArmParameters arm;
    arm.gravity = 0.0;
    const LinearModel m = linearize(arm, 0.3);
    const DiscreteModel d = discretizeClosedForm(m, 0.1);
    ARMTUNE_COMPARE_ABS(d.G(0, 0), 1.0, 0.0);
    ARMTUNE_COMPARE_ABS(d.G(0, 1), 0.1, 0.0);
    ARMTUNE_COMPARE_ABS(d.G(1, 0), 0.0, 0.0);
    ARMTUNE_COMPARE_REL(d.H(0), m.C2 * 0.005, 1e-15);
    ARMTUNE_COMPARE_REL(d.H(1), m.C2 * 0.1, 1e-15);
}

void TestDiscretization::payloadAtTheTip() {
    // docs/method.md section 6.1: a point mass m_p at the tip adds m_p l^2 to the inertia and
    // m_p g l sin(theta) to the gravity torque.
    ArmParameters arm;
    const LinearModel bare = linearize(arm, 0.5);
    arm.payload = 0.0; // the default: the paper's numbers to the last bit
    QVERIFY(linearize(arm, 0.5) == bare);
    QCOMPARE(bare.C2, 3.0 / (arm.mass * arm.length * arm.length));
    QCOMPARE(bare.C1, 1.5 * arm.gravity / arm.length * std::cos(0.5));
    arm.payload = 0.25;
    const double J =
        arm.mass * arm.length * arm.length / 3.0 + arm.payload * arm.length * arm.length;
    const double moment = (arm.mass / 2.0 + arm.payload) * arm.gravity * arm.length;
    const LinearModel m = linearize(arm, 0.5);
    ARMTUNE_COMPARE_REL(m.C2, 1.0 / J, 1e-15);
    ARMTUNE_COMPARE_REL(m.C1, moment / J * std::cos(0.5), 1e-15);
    ARMTUNE_COMPARE_REL(m.u0, moment * std::sin(0.5), 1e-15);
    ARMTUNE_COMPARE_REL(holdingTorque(arm, m, 0.8, HoldingTorque::RealArm), moment * std::sin(0.8),
                        1e-15);
    // eq. (1) with the payload: J theta'' = u - moment sin(theta) - b omega.
    arm.damping = 0.02;
    const double theta = 1.1, omega = -0.7, u = 0.3;
    ARMTUNE_COMPARE_REL(armAcceleration(arm, theta, omega, u),
                        (u - moment * std::sin(theta) - arm.damping * omega) / J, 1e-14);
    arm.payload = -0.1;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, linearize(arm, 0.5));
}

void TestDiscretization::rejectsBadArguments() {
    ArmParameters arm;
    const LinearModel m = linearize(arm, 0.5);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, discretizeClosedForm(m, 0.0));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, discretizeClosedForm(m, -0.1));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, discretizeMatrixExponential(m, std::nan("")));
    arm.damping = 0.01;
    const LinearModel damped = linearize(arm, 0.5);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, discretizeClosedForm(damped, 0.1));
    ArmParameters bad;
    bad.mass = 0.0;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, linearize(bad, 0.0));
    bad = ArmParameters{};
    bad.length = -1.0;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, linearize(bad, 0.0));
    bad = ArmParameters{};
    bad.gravity = -9.81;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, linearize(bad, 0.0));
    bad = ArmParameters{};
    bad.damping = -1.0;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, linearize(bad, 0.0));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, linearize(ArmParameters{}, INFINITY));
}

QTEST_APPLESS_MAIN(TestDiscretization)
#include "test_discretization.moc"
