// Values below their accuracy (issue 11, point 18; docs/method.md section 6.4): the bound on
// how far the eigenvalues of a 2 x 2 matrix move, the accuracy of closed-loop poles and of a
// response at rest, and the text that shows rounding noise as 0 and real values as they are.

#include "compare.h"

#include "accuracy.h"
#include "deadbeat.h"
#include "evaluation.h"
#include "matrix2.h"
#include "number_format.h"

#include <QTest>

#include <cmath>
#include <complex>
#include <limits>
#include <random>

using namespace armtune;

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

using Complex = std::complex<long double>;

/// The eigenvalues of M in long double (eps 1e-19), from the characteristic polynomial: the
/// reference the double-precision bound is checked against.
std::array<Complex, 2> eigenvaluesLong(const Eigen::Matrix2d& M, const Eigen::Matrix2d& E) {
    const long double a = static_cast<long double>(M(0, 0)) + E(0, 0);
    const long double b = static_cast<long double>(M(0, 1)) + E(0, 1);
    const long double c = static_cast<long double>(M(1, 0)) + E(1, 0);
    const long double d = static_cast<long double>(M(1, 1)) + E(1, 1);
    const long double m = 0.5L * (a + d);
    const Complex root = std::sqrt(Complex(0.25L * (a - d) * (a - d) + b * c));
    return {m + root, m - root};
}

/// The larger of the two distances between the eigenvalues of M and of M + E, matched the
/// better of the two ways.
double eigenvalueShift(const Eigen::Matrix2d& M, const Eigen::Matrix2d& E) {
    const auto l = eigenvaluesLong(M, Eigen::Matrix2d::Zero());
    const auto p = eigenvaluesLong(M, E);
    const long double straight = std::max(std::abs(l[0] - p[0]), std::abs(l[1] - p[1]));
    const long double crossed = std::max(std::abs(l[0] - p[1]), std::abs(l[1] - p[0]));
    return static_cast<double>(std::min(straight, crossed));
}

} // namespace

class TestAccuracy : public QObject {
    Q_OBJECT
private slots:
    void eigenvalueBoundHolds_data();
    void eigenvalueBoundHolds();
    void eigenvaluesNearDoubleZero();
    void deadbeatPolesWithinTheirAccuracy();
    void restAndSampleAccuracy();
    void formatsToAccuracy();
    void formatsPolePairs();
};

void TestAccuracy::eigenvalueBoundHolds_data() {
    QTest::addColumn<Eigen::Matrix2d>("A");
    auto add = [](const char* name, double a, double b, double c, double d) {
        Eigen::Matrix2d A;
        A << a, b, c, d;
        QTest::newRow(name) << A;
    };
    add("Jordan block at 0", 0.0, 1.0, 0.0, 0.0);
    add("nilpotent, the scaled deadbeat loop", 0.5, 0.25, -1.0, -0.5);
    add("Jordan block at 0.9", 0.9, 2.0, 0.0, 0.9);
    add("simple real, the paper's LQR poles", 0.8115616905, 0.3, 0.0, 0.001092206296);
    add("simple, far from normal", 0.8, 100.0, 0.0, 0.7);
    add("complex pair 0.9 +- 0.3i", 0.9, -0.3, 0.3, 0.9);
    add("near double pole at 1", 0.99999999994, 1.999984508, -6e-11, 0.99998450815);
}

void TestAccuracy::eigenvalueBoundHolds() {
    // For E of norm delta in seeded random directions and along each entry (the worst
    // direction of a triangular matrix), the eigenvalues of A + E are within the bound; and the
    // bound is no more than 4 times the worst shift seen (2.84 for the complex pair), so it is
    // tight.
    QFETCH(Eigen::Matrix2d, A);
    std::mt19937_64 rng(1811);
    std::normal_distribution<double> normal;
    for (double delta : {1e-12, 1e-9, 1e-6, 1e-3}) {
        const double bound = eigenvalueAccuracy2(A, delta);
        double worst = 0.0;
        std::vector<Eigen::Matrix2d> directions;
        for (int k = 0; k < 4; ++k) {
            Eigen::Matrix2d E = Eigen::Matrix2d::Zero();
            E(k / 2, k % 2) = 1.0;
            directions.push_back(E);
            directions.push_back(-E);
        }
        for (int k = 0; k < 400; ++k) {
            directions.push_back(Eigen::Matrix2d::NullaryExpr([&] { return normal(rng); }));
        }
        for (const Eigen::Matrix2d& E : directions) {
            const double shift = eigenvalueShift(A, delta * E / E.norm());
            worst = std::max(worst, shift);
            QVERIFY2(shift <= bound, qPrintable(QStringLiteral("delta %1: shift %2 > bound %3")
                                                    .arg(delta)
                                                    .arg(shift)
                                                    .arg(bound)));
        }
        QVERIFY2(
            bound <= 4.0 * worst,
            qPrintable(
                QStringLiteral("delta %1: bound %2, worst %3").arg(delta).arg(bound).arg(worst)));
    }
    QCOMPARE(eigenvalueAccuracy2(A, 0.0), 0.0);
}

void TestAccuracy::eigenvaluesNearDoubleZero() {
    // The deadbeat loop of test_envelope's corner m = 1e-3, l = 0.01, T = 1e-4 (theta_0 = 0) in
    // the scaled state, formed as closedLoopPoleAccuracy() forms it: a double eigenvalue at 0.
    // eigenvalues2() gave 1.1e-16 and 9.4e-4 (the smaller as det / larger, with the larger
    // rounding noise); both are within sqrt(eps) ||A|| of 0.
    DiscreteModel m;
    m.G << 1.000007357509022, 0.00010000024525018045, 0.14715036088564054, 1.000007357509022;
    m.H << 0.15000018393759021, 3000.007357505413;
    m.period = 1e-4;
    const Eigen::RowVector2d K(3.3333782958363405, 0.00050000122624909782);
    const Eigen::Matrix2d S = Eigen::Vector2d(1.0, 1e-4).asDiagonal();
    const Eigen::Matrix2d Si = Eigen::Vector2d(1.0, 1e4).asDiagonal();
    const Eigen::Matrix2d A = S * m.G * Si - (S * m.H) * (K * Si);
    const auto l = eigenvalues2(A);
    const double noise = std::sqrt(kEps) * A.norm();
    QVERIFY2(std::abs(l[0]) <= noise && std::abs(l[1]) <= noise,
             qPrintable(QStringLiteral("%1, %2").arg(std::abs(l[0])).arg(std::abs(l[1]))));
    QVERIFY(std::abs(l[0]) >= std::abs(l[1]));
    QVERIFY(closedLoopPoleAccuracy(m, K, 0.0) >= std::max(std::abs(l[0]), std::abs(l[1])));
}

void TestAccuracy::deadbeatPolesWithinTheirAccuracy() {
    // The paper's deadbeat (docs/method.md section 6.4): poles 0 +- 1.43e-8i at T = 0.1 s,
    // 1.75e-8 and -1.78e-8 at T = 0.01 s, both within an accuracy of about 4e-7 = 25 times the
    // noise (the gains' error 100 eps cond is a bound, the envelope's worst is 0.31 eps cond).
    for (double T : {0.1, 0.01}) {
        DesignInput in = presetInput(Preset::Paper);
        in.period = T;
        const Evaluation e = evaluate(in);
        const Design& d = e.design;
        const DeadbeatDesign& db = *d.deadbeat.value;
        const double accuracy = e.diagnostics.deadbeat->poleAccuracy;
        QCOMPARE(accuracy, closedLoopPoleAccuracy(d.discrete, db.K,
                                                  kDeadbeatGainUlps * kEps *
                                                      e.diagnostics.deadbeat->condition));
        QVERIFY(std::abs(db.poles[0]) > 1e-9 && std::abs(db.poles[1]) > 1e-9);
        QVERIFY(std::abs(db.poles[0]) < accuracy && std::abs(db.poles[1]) < accuracy);
        QVERIFY2(accuracy < 1e-6, qPrintable(QString::number(accuracy)));
        // The LQR's poles are simple and known to about 1e-14.
        const double lqr = e.diagnostics.lqr->poleAccuracy;
        QCOMPARE(lqr, closedLoopPoleAccuracy(d.discrete, d.lqr.value->K, 0.0));
        QVERIFY2(lqr > 0.0 && lqr < 1e-13, qPrintable(QString::number(lqr)));
    }
}

void TestAccuracy::restAndSampleAccuracy() {
    ARMTUNE_COMPARE_REL(restAccuracy(0.5, 0.5 + 4 * kEps), 16.0 * kEps * (0.5 + 4 * kEps), 1e-15);
    ARMTUNE_COMPARE_REL(restAccuracy(-2.0, 0.1), 32.0 * kEps, 1e-15);
    ARMTUNE_COMPARE_REL(sampleAccuracy({0.0, 4.819343991, -8.9e-16}), 16.0 * kEps * 4.819343991,
                        1e-15);
    QCOMPARE(sampleAccuracy({}), 0.0);
}

void TestAccuracy::formatsToAccuracy() {
    // Noise reads 0: the deadbeat's pole at T = 0.01 s, a steady-state error of one ulp of 0.5.
    QCOMPARE(formatToAccuracy(1.747316032582309e-08, 4.95e-07), std::string("0"));
    QCOMPARE(formatToAccuracy(-2.220446049250313e-16, restAccuracy(0.5, 0.5)), std::string("0"));
    QCOMPARE(formatToAccuracy(1e-9, 1e-9), std::string("0"));
    // Real values keep their digits (docs/method.md section 6.4: the LQR pole at T = 0.01 s).
    QCOMPARE(formatToAccuracy(0.9801402564758315, 1.5e-14), std::string("0.9801402565"));
    QCOMPARE(formatToAccuracy(0.0002127469676, 1.8e-15), std::string("0.0002127469676"));
    // ... down to the first place whose unit is at least the accuracy.
    QCOMPARE(formatToAccuracy(0.5000000123, 1.5e-8), std::string("0.5"));
    QCOMPARE(formatToAccuracy(0.123456789, 1e-8), std::string("0.12345679"));
    QCOMPARE(formatToAccuracy(-3e-12, 1e-12), std::string("-3e-12"));
    QCOMPARE(formatToAccuracy(0.001455882964296308, 2e-13), std::string("0.001455882964"));
    // No accuracy, or none estimated: as computed; not finite: "-".
    QCOMPARE(formatToAccuracy(1.747316032582309e-08, 0.0), std::string("1.747316033e-08"));
    QCOMPARE(formatToAccuracy(1.5, std::numeric_limits<double>::infinity()), std::string("1.5"));
    QCOMPARE(formatToAccuracy(1.5, std::nan("")), std::string("1.5"));
    QCOMPARE(formatToAccuracy(std::numeric_limits<double>::infinity(), 1.0), std::string("-"));
    QCOMPARE(formatToAccuracy(std::nan(""), 1.0), std::string("-"));
    QCOMPARE(formatCondition(std::numeric_limits<double>::infinity()),
             std::string("too large to estimate"));
    QCOMPARE(formatCondition(12.41741186, 3), std::string("12.4"));
}

void TestAccuracy::formatsPolePairs() {
    using C = std::complex<double>;
    using Pair = std::array<std::string, 2>;
    const Pair doubleZero{"0 (double)", "0 (double)"};
    // The paper's deadbeat at T = 0.1 s and 0.01 s (their accuracies about 3.7e-7, 4.9e-7).
    QCOMPARE(
        formatPolePair({C(0.0, 1.4274183966940046e-08), C(0.0, -1.4274183966940046e-08)}, 3.66e-7),
        doubleZero);
    QCOMPARE(formatPolePair({C(1.747316032582309e-08), C(-1.7769708432069358e-08)}, 4.95e-7),
             doubleZero);
    // Two real poles (the paper's LQR, docs/method.md section 4) and a complex pair keep theirs.
    QCOMPARE(formatPolePair({C(0.8115616905296554), C(0.001092206296068062)}, 1.56e-14),
             (Pair{"0.8115616905", "0.001092206296"}));
    QCOMPARE(formatPolePair({C(0.79, 0.61), C(0.79, -0.61)}, 1e-15),
             (Pair{"0.79 + 0.61i", "0.79 - 0.61i"}));
    // A heavy free mass's LQR: 0.99999225 +- 7.7e-6i known to about 1e-9, 9 and 4 digits.
    QCOMPARE(formatPolePair({C(0.9999922540449397, 7.745918324829711e-06),
                             C(0.9999922540449397, -7.745918324829711e-06)},
                            1e-9),
             (Pair{"0.999992254 + 7.746e-06i", "0.999992254 - 7.746e-06i"}));
    // A double pole elsewhere: its mean, to its accuracy.
    QCOMPARE(formatPolePair({C(0.5 + 1e-9), C(0.5 - 1e-9)}, 1e-8),
             (Pair{"0.5 (double)", "0.5 (double)"}));
}

QTEST_APPLESS_MAIN(TestAccuracy)
#include "test_accuracy.moc"
