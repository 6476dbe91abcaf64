// LQR: the DARE solution's residual, symmetry, definiteness and stability over the property
// grid; the finite-horizon recursion (eq. 26) converging to it; the paper's form of eq. (26)
// and of the gain against the forms used; and every documented throw.

#include "compare.h"
#include "design_grid.h"

#include "design.h"
#include "diagnostics.h"
#include "lqr.h"
#include "margins.h"

#include <QTest>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <cmath>
#include <limits>

using namespace armtune;
using armtune::test::designGrid;

namespace {
double spectralRadius(const Eigen::Matrix2d& M) {
    return Eigen::EigenSolver<Eigen::Matrix2d>(M, false).eigenvalues().cwiseAbs().maxCoeff();
}
} // namespace

class TestLqr : public QObject {
    Q_OBJECT
private slots:
    void dareProperties_data();
    void dareProperties();
    void finiteHorizonConverges_data() { armtune::test::addGridRows(); }
    void finiteHorizonConverges();
    void paperRecursionForm();
    void finiteHorizonLastGainIsZero();
    void paperConvergenceFigures();
    void throwsOnBadWeights();
    void throwsWhenNotStabilizable();
    void throwsWithoutStabilizingSolution();
    void cheapControlFindsTheRealSolution();
    void highPrecisionReferences_data();
    void highPrecisionReferences();
    void longHorizonEqualsFullRecursion();
    void dareNEqualsTwoByTwo_data() { armtune::test::addGridRows(); }
    void dareNEqualsTwoByTwo();
    void augmentedDare_data();
    void augmentedDare();
    void dareNThrows();
};

void TestLqr::dareProperties_data() {
    QTest::addColumn<int>("index");
    QTest::addColumn<double>("q1");
    QTest::addColumn<double>("q2");
    QTest::addColumn<double>("r");
    const std::vector<armtune::test::GridPoint> grid = designGrid();
    const struct {
        const char* name;
        double q1, q2, r;
    } weights[] = {{"Q=diag(4,1) R=1", 4, 1, 1}, {"Q=diag(1e3,0) R=1e-2", 1e3, 0, 1e-2}};
    for (const auto& w : weights) {
        for (std::size_t i = 0; i < grid.size(); ++i) {
            QTest::newRow(qPrintable(grid[i].name + " " + w.name))
                << static_cast<int>(i) << w.q1 << w.q2 << w.r;
        }
    }
}

void TestLqr::dareProperties() {
    QFETCH(int, index);
    QFETCH(double, q1);
    QFETCH(double, q2);
    QFETCH(double, r);
    DesignInput in = designGrid()[static_cast<std::size_t>(index)].input;
    in.q1 = q1;
    in.q2 = q2;
    in.r = r;
    const Design d = computeDesign(in);
    QVERIFY2(d.lqr.ok(), d.lqr.error.c_str());
    const LqrDesign& l = *d.lqr.value;
    const Eigen::Matrix2d Q = Eigen::Vector2d(q1, q2).asDiagonal();
    // The reported residual is the real one, and below 1e-12 relative.
    ARMTUNE_COMPARE_REL(l.residual, dareResidual(d.discrete.G, d.discrete.H, Q, r, l.P), 0.0);
    ARMTUNE_VERIFY_BELOW(l.residual, 1e-12);
    // P symmetric positive semi-definite.
    ARMTUNE_COMPARE_ABS(l.P(0, 1), l.P(1, 0), 0.0);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(l.P, Eigen::EigenvaluesOnly);
    QVERIFY2(eig.eigenvalues()(0) >= -1e-12 * eig.eigenvalues()(1),
             qPrintable(QString::number(eig.eigenvalues()(0))));
    // Closed loop stable, and the reported poles are its eigenvalues.
    const Eigen::Matrix2d closed = d.discrete.G - d.discrete.H * l.K;
    ARMTUNE_VERIFY_BELOW(spectralRadius(closed), 1.0 - 1e-15);
    // Against Eigen's general solver, within that solver's accuracy: its eigenvalues are off
    // by up to about eps ||M||^2 / rho when they are small next to the matrix (T = 1 s puts
    // both near 1e-3 here). And the poles' product against det(G - HK) in quadruple precision
    // (double products are exact in its 113-bit mantissa).
    const double rho = std::max(std::abs(l.poles[0]), std::abs(l.poles[1]));
    ARMTUNE_COMPARE_ABS(rho, spectralRadius(closed),
                        std::max(1e-12 * rho, 4e-16 * closed.squaredNorm() / rho));
    const __float128 det = static_cast<__float128>(closed(0, 0)) * closed(1, 1) -
                           static_cast<__float128>(closed(0, 1)) * closed(1, 0);
    ARMTUNE_COMPARE_REL(std::abs(l.poles[0] * l.poles[1]), std::abs(static_cast<double>(det)),
                        1e-13);
    // K equals the paper's R^-1 H' G^-T (F - Q) at the fixed point (docs/method.md section 3).
    // That form inverts G and subtracts Q from P, so it loses digits where Q dominates P
    // (Q = diag(1e3, 0), R = 1e-2 here loses up to 7); ArmTune uses (R + H'PH)^-1 H'PG, and
    // the two are compared on the paper's weights only.
    if (q1 != 4.0) {
        return;
    }
    const Eigen::Matrix2d GinvT = d.discrete.G.transpose().inverse();
    const Eigen::RowVector2d paperK = (d.discrete.H.transpose() * GinvT * (l.P - Q)) / r;
    const double T = in.period;
    const double scale = std::abs(l.K(0)) + std::abs(l.K(1) / T);
    const double condG = d.discrete.G.norm() * d.discrete.G.inverse().norm();
    ARMTUNE_COMPARE_ABS(paperK(0), l.K(0), 1e-10 * condG * scale);
    ARMTUNE_COMPARE_ABS(paperK(1) / T, l.K(1) / T, 1e-10 * condG * scale);
}

void TestLqr::finiteHorizonConverges() {
    QFETCH(int, index);
    DesignInput in = designGrid()[static_cast<std::size_t>(index)].input;
    const Design steady = computeDesign(in);
    QVERIFY2(steady.lqr.ok(), steady.lqr.error.c_str());
    // F(k) approaches P like rho^(2(N-k)), rho the closed-loop spectral radius: choose N so that
    // rho^(2N) < 1e-14.
    const double rho =
        std::max(std::abs(steady.lqr.value->poles[0]), std::abs(steady.lqr.value->poles[1]));
    in.horizon =
        static_cast<int>(std::min(1e5, std::ceil(std::log(1e-14) / (2 * std::log(rho))) + 5));
    const Design d = computeDesign(in);
    QVERIFY2(d.finiteLqr.ok(), d.finiteLqr.error.c_str());
    const FiniteHorizonLqr& f = *d.finiteLqr.value;
    const LqrDesign& l = *steady.lqr.value;
    ARMTUNE_VERIFY_BELOW((f.F0 - l.P).norm() / l.P.norm(), 1e-9);
    const double T = in.period;
    const double scale = std::abs(l.K(0)) + std::abs(l.K(1) / T);
    ARMTUNE_COMPARE_ABS(f.gains.front()(0), l.K(0), 1e-9 * scale);
    ARMTUNE_COMPARE_ABS(f.gains.front()(1) / T, l.K(1) / T, 1e-9 * scale);
}

void TestLqr::paperRecursionForm() {
    // Eq. (26) as printed, F(k) = Q + G' F(k+1) [I + H R^-1 H' F(k+1)]^-1 G, gives the same
    // F(0) as the Joseph form used.
    const DesignInput in = presetInput(Preset::Paper);
    const Design d = computeDesign(in);
    const Eigen::Matrix2d& G = d.discrete.G;
    const Eigen::Vector2d& H = d.discrete.H;
    const Eigen::Matrix2d Q = Eigen::Vector2d(in.q1, in.q2).asDiagonal();
    Eigen::Matrix2d F = Eigen::Matrix2d::Zero();
    for (int k = in.horizon - 1; k >= 0; --k) {
        F = Q + G.transpose() * F *
                    (Eigen::Matrix2d::Identity() + H * H.transpose() * F / in.r).inverse() * G;
    }
    const Eigen::Matrix2d& F0 = d.finiteLqr.value->F0;
    for (int i = 0; i < 2; ++i) {
        for (int j = 0; j < 2; ++j) {
            ARMTUNE_COMPARE_REL(F0(i, j), F(i, j), 1e-12);
        }
    }
}

void TestLqr::finiteHorizonLastGainIsZero() {
    DesignInput in = presetInput(Preset::Paper);
    in.horizon = 5;
    const Design d = computeDesign(in);
    const FiniteHorizonLqr& f = *d.finiteLqr.value;
    QCOMPARE(f.horizon(), 5);
    QVERIFY(f.gains.back().isZero(0.0)); // F(N) = 0
    ARMTUNE_COMPARE_ABS(f.feedForward.back(), d.holdingTorque, 0.0);
    // F(N-1) = Q, so K(N-2) = (R + H'QH)^-1 H'QG.
    const Eigen::Matrix2d Q = Eigen::Vector2d(4.0, 1.0).asDiagonal();
    const Eigen::RowVector2d k =
        d.discrete.H.transpose() * Q * d.discrete.G / (1.0 + d.discrete.H.dot(Q * d.discrete.H));
    ARMTUNE_COMPARE_REL(f.gains[3](0), k(0), 1e-14);
    ARMTUNE_COMPARE_REL(f.gains[3](1), k(1), 1e-14);
}

void TestLqr::paperConvergenceFigures() {
    // docs/method.md section 3: the recursion is within 5e-5 of the DARE gains at N = 20. Its
    // "1e-9 at N of about 40" is loose: the gain error shrinks by lambda_1^2 per step
    // (lambda_1 = 0.8116, the slow closed-loop pole), 1.1e-8 at N = 40, and is below 1e-9 from
    // N = 47 on. Check the figures and the rate.
    DesignInput in = presetInput(Preset::Paper);
    const Design steady = computeDesign(in);
    const Eigen::RowVector2d K = steady.lqr.value->K;
    auto gainError = [&](int N) {
        in.horizon = N;
        return (computeDesign(in).finiteLqr.value->gains.front() - K).cwiseAbs().maxCoeff();
    };
    ARMTUNE_VERIFY_BELOW(gainError(20), 5e-5);
    ARMTUNE_VERIFY_BELOW(gainError(47), 1e-9);
    const double lambda1 = 0.8115616905; // docs/method.md section 4
    ARMTUNE_COMPARE_REL(gainError(40) / gainError(30), std::pow(lambda1, 20), 1e-2);
}

void TestLqr::throwsOnBadWeights() {
    const Design d = computeDesign(presetInput(Preset::Paper));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, designLqr(d.discrete, 4, 1, 0.0, 0.5, 0));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, designLqr(d.discrete, 4, 1, -1.0, 0.5, 0));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, designLqr(d.discrete, -1, 1, 1.0, 0.5, 0));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             designLqr(d.discrete, 4, std::nan(""), 1.0, 0.5, 0));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             designFiniteHorizonLqr(d.discrete, 4, 1, 1.0, 0, 0.5, 0));
    Eigen::Matrix2d indefinite;
    indefinite << 1, 2, 2, 1; // eigenvalues 3 and -1
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             solveDare(d.discrete.G, d.discrete.H, indefinite, 1.0));
    Eigen::Matrix2d asymmetric;
    asymmetric << 1, 0.5, 0, 1;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             solveDare(d.discrete.G, d.discrete.H, asymmetric, 1.0));
}

void TestLqr::throwsWhenNotStabilizable() {
    // An unstable mode that the input cannot reach: A = diag(2, 0.5), B = [0; 1].
    const Eigen::Matrix2d A = Eigen::Vector2d(2.0, 0.5).asDiagonal();
    const Eigen::Vector2d B(0.0, 1.0);
    QVERIFY_THROWS_EXCEPTION(std::runtime_error, solveDare(A, B, Eigen::Matrix2d::Identity(), 1.0));
    // The arm sampled exactly at T = 2 pi / w (docs/method.md: k even, H = 0, G = I): its modes
    // are on the unit circle and unreachable. (A T typed to ten digits is only nearly
    // singular: there the LQR exists, with large gains.)
    DiscreteModel d;
    d.G = Eigen::Matrix2d::Identity();
    d.H = Eigen::Vector2d::Zero();
    d.period = 2 * 0.4788355371;
    QVERIFY_THROWS_EXCEPTION(std::runtime_error, designLqr(d, 4, 1, 1, 0.5, 0));
    // k odd: S = 0, G = -I, H = C2 [2/C1; 0]: the velocity direction is unreachable.
    d.G = -Eigen::Matrix2d::Identity();
    d.H = Eigen::Vector2d(327 * 2 / 43.04542466, 0.0);
    QVERIFY_THROWS_EXCEPTION(std::runtime_error, designLqr(d, 4, 1, 1, 0.5, 0));
}

void TestLqr::throwsWithoutStabilizingSolution() {
    // Q = 0 on the undamped arm (modes on the unit circle, unobservable): P = 0 solves the DARE
    // but does not stabilize.
    const Design d = computeDesign(presetInput(Preset::Paper));
    QVERIFY_THROWS_EXCEPTION(std::runtime_error, designLqr(d.discrete, 0, 0, 1, 0.5, 0));
    try {
        designLqr(d.discrete, 0, 0, 1, 0.5, 0);
    } catch (const std::runtime_error& e) {
        QVERIFY2(QString::fromLatin1(e.what()).contains("no stabilizing solution"), e.what());
    }
    // With Q = 0 an unstable arm (above horizontal) still has a stabilizing solution: the
    // minimum-energy one, which mirrors the unstable pole.
    DesignInput up = presetInput(Preset::Paper);
    up.setpoint = 2.5;
    const Design du = computeDesign(up);
    const LqrDesign l = designLqr(du.discrete, 0, 0, 1, 2.5, 0);
    // Both poles at e^{-sT}: a double eigenvalue is only accurate to sqrt(eps), so check the
    // characteristic polynomial z^2 - 2 e^{-sT} z + e^{-2sT} instead.
    const double mirrored = std::exp(-std::sqrt(-du.model.C1) * up.period);
    const Eigen::Matrix2d closed = du.discrete.G - du.discrete.H * l.K;
    ARMTUNE_COMPARE_REL(closed.trace(), 2.0 * mirrored, 1e-12);
    ARMTUNE_COMPARE_REL(closed.determinant(), mirrored * mirrored, 1e-11);
}

void TestLqr::cheapControlFindsTheRealSolution() {
    // Found by the envelope test: m = 1e-3 kg, l = 1 cm, T = 2 s, Q = diag(1e6, 1e6), R = 1e-6.
    // Doubling stopped after two steps on a matrix that is no solution (relative residual
    // 3.6e-4, P close to Q) whose gain happened to stabilize. The reference is the Riccati
    // recursion iterated 200000 times in long double from P = Q (residual 4e-17).
    DesignInput in = presetInput(Preset::Paper);
    in.linearization = Linearization::AtTheta0;
    in.theta0 = in.setpoint = 0.0;
    in.arm.mass = 1e-3;
    in.arm.length = 1e-2;
    in.period = 2.0;
    in.q1 = in.q2 = 1e6;
    in.r = 1e-6;
    const Design d = computeDesign(in);
    QVERIFY2(d.lqr.ok(), d.lqr.error.c_str());
    const LqrDesign& l = *d.lqr.value;
    ARMTUNE_VERIFY_BELOW(l.residual, 1e-15);
    ARMTUNE_COMPARE_REL(l.P(0, 0), 25661077.118147251, 1e-12);
    ARMTUNE_COMPARE_REL(l.P(0, 1), 500000.00000000142, 1e-12);
    ARMTUNE_COMPARE_REL(l.P(1, 1), 1010137.4323109364, 1e-12);
}

namespace {

/// A DARE with its stabilizing solution computed in high precision.
struct DareReference {
    const char* name;
    double G[4]; ///< row by row
    double H[2];
    double q1, q2, r;
    double P[3]; ///< P(0, 0), P(0, 1), P(1, 1)
    double K[2];
};

// G, H are ArmTune's sampled models (armtune-cli design --format json, printed to 17 digits)
// of the two designs below; the DARE is tested on them as exact data. The references P and K
// are its stabilizing solution computed with mpmath at 60 digits: Newton (Hewer) iteration
// from ArmTune's gain on exactly these doubles until the gain changed by less than 1e-50
// relative (absolute residual 3e-56 and 8e-48, closed-loop poles inside the unit circle),
// rounded to 20 digits.
const DareReference kDareReferences[] = {
    // Case A: m = 2.2155373782205254, l = 0.086726169246598692, g = 5.7516921833094381,
    // T = 0.19557324494937456, damping 0.07832279907271042, payload 0.62176116588993546,
    // theta0 = 3.1372912486866911. A pole at 0.9999924 (Stein condition 6.6e4) and A'PA 190
    // times P: the old solver's P(0, 0) was 3.5e-6 relative off.
    {"A: pole at 0.9999924",
     {2.312852688995404, 0.16298132630886253, 13.742985476718864, 1.0651835227498037},
     {1.5217599610290842, 15.929833726796895},
     1.3287046111469028e-06,
     1333.7548418393833,
     2.4265595090647702e-06,
     {0.4124992199308710564, 0.025255412772836454406, 1333.7563881165531636},
     {0.8627230009045001912, 0.066867395430889831727}},
    // Case B: m = 0.013014231194282418, l = 0.050875891202293494, g = 28.13540986490831,
    // T = 0.8007153830554332, payload 8.316858498778757, theta0 = -2.4986190915212454. Stein
    // condition 44, but G is near 2e8 and A'PA 8e14 times P: the old P was 3e-5 relative off.
    {"B: G near 2e8",
     {10369535.746683205, 492834.6643102474, 218181226.6639784, 10369535.746683205},
     {1087510.0962800453, 22881864.289208923},
     5.993067097300672e-06,
     0.0010467547698748965,
     0.0008941095405238565,
     {0.14586820923023234042, 0.0069324177082857165175, 0.0013762329345862022771},
     {9.5351160976115707886, 0.45317706172417238524}},
};

} // namespace

void TestLqr::highPrecisionReferences_data() {
    QTest::addColumn<int>("index");
    for (std::size_t i = 0; i < std::size(kDareReferences); ++i) {
        QTest::newRow(kDareReferences[i].name) << static_cast<int>(i);
    }
}

void TestLqr::highPrecisionReferences() {
    QFETCH(int, index);
    const DareReference& ref = kDareReferences[static_cast<std::size_t>(index)];
    Eigen::Matrix2d G, P;
    G << ref.G[0], ref.G[1], ref.G[2], ref.G[3];
    P << ref.P[0], ref.P[1], ref.P[1], ref.P[2];
    const Eigen::Vector2d H(ref.H[0], ref.H[1]);
    const Eigen::RowVector2d K(ref.K[0], ref.K[1]);
    const Eigen::Matrix2d Q = Eigen::Vector2d(ref.q1, ref.q2).asDiagonal();
    const double r = ref.r;
    // The forward error E of P solves E - Ac' E Ac = -residual to first order, so
    // ||E|| <= ||(I - Ac' (x) Ac')^-1|| ||residual||; the residual of the best double P, in
    // Joseph form, is a few eps ||P|| (that of the rounded reference: 3e-17 ||P|| in both
    // cases), hence the bound 10 eps times the Stein condition: 1.5e-10 for A, 1e-13 for B
    // (measured 1.2e-15 and 5.9e-17; the old solver's 1.1e-9 and 3.2e-5; scipy's
    // solve_discrete_are 4.6e-14 and 3.6e-9).
    const double eps = std::numeric_limits<double>::epsilon();
    const Eigen::Matrix2d Ac = G - H * K;
    const double condition = steinOperator(Ac).inverse().norm();
    const DareSolution s = solveDare(G, H, Q, r);
    ARMTUNE_VERIFY_BELOW((s.P - P).norm() / P.norm(), 10.0 * eps * condition);
    // Entrywise, P(0, 0) of case A is 3300 times smaller than P(1, 1): measured 3.9e-12
    // relative off (old solver 3.5e-6, scipy 1.5e-10).
    ARMTUNE_COMPARE_REL(s.P(0, 0), P(0, 0), 1e-10);
    // The gain: to first order dK = (R + H'PH)^-1 H' dP Ac, with no factor ||G||; measured
    // 9e-17 and 1.9e-16 relative (old 1.2e-11 and 3.8e-13).
    const Eigen::RowVector2d gain = (H.transpose() * s.P * G) / (r + H.dot(s.P * H));
    ARMTUNE_VERIFY_BELOW((gain - K).norm() / K.norm(), 1e-14);
    // The n-state solver (augmented models, docs/method.md section 8.4) is the same template.
    const DareSolutionN n =
        solveDare(Eigen::MatrixXd(G), Eigen::VectorXd(H), Eigen::MatrixXd(Q), r);
    ARMTUNE_VERIFY_BELOW((n.P - P).norm() / P.norm(), 10.0 * eps * condition);
    ARMTUNE_VERIFY_BELOW((n.K - K).norm() / K.norm(), 1e-14);
}

void TestLqr::longHorizonEqualsFullRecursion() {
    // designFiniteHorizonLqr stops computing once F(k) is a fixed point to the last bit and
    // copies the gain; the table must equal the recursion run over every step.
    const DesignInput in = presetInput(Preset::Paper);
    const Design d = computeDesign(in);
    const int N = 5000;
    const FiniteHorizonLqr f =
        designFiniteHorizonLqr(d.discrete, in.q1, in.q2, in.r, N, in.setpoint, d.holdingTorque);
    const Eigen::Matrix2d& G = d.discrete.G;
    const Eigen::Vector2d& H = d.discrete.H;
    const Eigen::Matrix2d Q = Eigen::Vector2d(in.q1, in.q2).asDiagonal();
    Eigen::Matrix2d F = Eigen::Matrix2d::Zero();
    for (int k = N - 1; k >= 0; --k) {
        const Eigen::RowVector2d K = (H.transpose() * F * G) / (in.r + H.dot(F * H));
        const Eigen::Matrix2d Ac = G - H * K;
        const Eigen::Matrix2d next = Q + in.r * K.transpose() * K + Ac.transpose() * F * Ac;
        F = 0.5 * (next + next.transpose());
        QCOMPARE(f.gains[static_cast<std::size_t>(k)], K);
    }
    QCOMPARE(f.F0, F);
}

void TestLqr::dareNEqualsTwoByTwo() {
    // The n-state solver (the same template on dynamic matrices, with Eigen's general eigen
    // solver and LU inverse in place of the 2 x 2 closed forms) on the arm's own model gives
    // the 2 x 2 solver's P and K, over the property grid and both weightings of
    // dareProperties.
    QFETCH(int, index);
    DesignInput in = designGrid()[static_cast<std::size_t>(index)].input;
    for (const Eigen::Vector3d& w : {Eigen::Vector3d(4, 1, 1), Eigen::Vector3d(1e3, 0, 1e-2)}) {
        in.q1 = w(0);
        in.q2 = w(1);
        in.r = w(2);
        const Design d = computeDesign(in);
        QVERIFY2(d.lqr.ok(), d.lqr.error.c_str());
        const Eigen::Matrix2d Q = Eigen::Vector2d(in.q1, in.q2).asDiagonal();
        const DareSolutionN n = solveDare(Eigen::MatrixXd(d.discrete.G),
                                          Eigen::VectorXd(d.discrete.H), Eigen::MatrixXd(Q), in.r);
        const LqrDesign& l = *d.lqr.value;
        ARMTUNE_VERIFY_BELOW(n.residual, kDareResidualBound);
        // Where the DARE is well conditioned the two agree to 1e-12; where it is not (th0 = 2,
        // T = 1 s: Stein condition 2.7e4) rounding differs in the last digits of every step and
        // the two differ by up to about 0.1 condition x eps (2.5e-10 there), so the bound is
        // 1e3 condition x eps: a loose check of the ill-conditioned corner, a tight one
        // elsewhere.
        const double eps = std::numeric_limits<double>::epsilon();
        const double tolerance = std::max(1e-12, 1e3 * diagnose(in, d).lqr->condition * eps);
        ARMTUNE_VERIFY_BELOW((n.P - l.P).norm() / l.P.norm(), tolerance);
        ARMTUNE_VERIFY_BELOW((n.K - l.K).norm() / l.K.norm(), tolerance);
    }
}

namespace {

/// The Riccati recursion P <- Q + A'PA - A'PB (R + B'PB)^-1 B'PA from P = Q, iterated until
/// it stops changing (an independent check of the doubling: it converges to the stabilizing
/// solution when (A, Q) is detectable, like rho^2 per step).
Eigen::MatrixXd riccatiRecursion(const Eigen::MatrixXd& A, const Eigen::VectorXd& B,
                                 const Eigen::MatrixXd& Q, double R) {
    Eigen::MatrixXd P = Q;
    for (int i = 0; i < 1000000; ++i) {
        const Eigen::VectorXd apb = A.transpose() * P * B;
        Eigen::MatrixXd next =
            Q + A.transpose() * P * A - apb * apb.transpose() / (R + B.dot(P * B));
        next = 0.5 * (next + next.transpose());
        const double change = (next - P).norm();
        P = next;
        if (change <= 1e-16 * P.norm()) {
            break;
        }
    }
    return P;
}

} // namespace

void TestLqr::augmentedDare_data() {
    QTest::addColumn<double>("delay"); // in periods
    QTest::addColumn<bool>("integrator");
    QTest::addColumn<int>("states");
    for (const double delay : {0.25, 1.0, 1.5, 2.5, 3.0}) {
        const int p = static_cast<int>(std::ceil(delay - 1e-9));
        QTest::addRow("delay %g T", delay) << delay << false << 2 + p;
    }
    QTest::addRow("LQI") << 0.0 << true << 3;
    QTest::addRow("LQI, delay 1.5 T") << 1.5 << true << 5;
    QTest::addRow("LQI, delay 2.5 T") << 2.5 << true << 6;
}

void TestLqr::augmentedDare() {
    // The DARE on the delay-augmented (and integrator-augmented) paper arm with
    // Q = diag(q1, q2, 0 ... [, qi]): the delayed torques are not weighted, and their modes
    // (at z = 0) are stable, so (Phi, Q) is detectable (docs/method.md section 8.4).
    QFETCH(double, delay);
    QFETCH(bool, integrator);
    QFETCH(int, states);
    DesignInput in = presetInput(Preset::Paper);
    const Design d = computeDesign(in);
    AugmentedModel a = delayAugmented(delayedPlant(d.model, d.discrete, delay * in.period));
    if (integrator) {
        a = integralAugmented(a);
    }
    QCOMPARE(a.size(), states);
    const Eigen::MatrixXd Q = augmentedWeights(a, in.q1, in.q2, 0.5);
    const DareSolutionN s = solveDare(a.Phi, a.Gamma, Q, in.r);
    ARMTUNE_VERIFY_BELOW(s.residual, 1e-12);
    ARMTUNE_COMPARE_REL(s.residual, dareResidual(a.Phi, a.Gamma, Q, in.r, s.P), 0.0);
    QCOMPARE(s.K.size(), Eigen::Index{states});
    ARMTUNE_VERIFY_BELOW((s.K - dareGain(a.Phi, a.Gamma, in.r, s.P)).norm(), 0.0);
    // P symmetric PSD; the closed loop stable.
    ARMTUNE_VERIFY_BELOW((s.P - s.P.transpose()).norm(), 0.0);
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(s.P, Eigen::EigenvaluesOnly);
    QVERIFY(eig.eigenvalues()(0) >= -1e-12 * eig.eigenvalues().maxCoeff());
    const Eigen::MatrixXd closed = a.Phi - a.Gamma * s.K;
    const double rho =
        Eigen::EigenSolver<Eigen::MatrixXd>(closed, false).eigenvalues().cwiseAbs().maxCoeff();
    ARMTUNE_VERIFY_BELOW(rho, 1.0 - 1e-6);
    // The recursion iterated to convergence.
    const Eigen::MatrixXd ref = riccatiRecursion(a.Phi, a.Gamma, Q, in.r);
    ARMTUNE_VERIFY_BELOW((s.P - ref).norm() / ref.norm(), 1e-11);
    // Without delay or integrator the augmented model is the arm's: the same P as designLqr.
    if (delay == 0.0 && !integrator) {
        ARMTUNE_VERIFY_BELOW((s.P - d.lqr.value->P).norm() / s.P.norm(), 1e-13);
    }
}

void TestLqr::dareNThrows() {
    const Design d = computeDesign(presetInput(Preset::Paper));
    const AugmentedModel a = delayAugmented(delayedPlant(d.model, d.discrete, 0.15));
    const Eigen::MatrixXd Q = Eigen::Vector4d(4, 1, 0, 0).asDiagonal();
    auto message = [](auto&& f) {
        try {
            f();
        } catch (const std::invalid_argument& e) {
            return QString::fromLatin1(e.what());
        }
        return QStringLiteral("no exception");
    };
    // Sizes: each names the matrix and the size it must have.
    QCOMPARE(message([&] { solveDare(a.Phi, a.Gamma.head(3).eval(), Q, 1.0); }),
             QStringLiteral("the Riccati equation: B must have 4 entries, one per state (got 3)"));
    QCOMPARE(
        message([&] { solveDare(a.Phi, a.Gamma, Eigen::MatrixXd(Q.topLeftCorner(3, 3)), 1.0); }),
        QStringLiteral("the Riccati equation: Q must be 4 x 4 (got 3 x 3)"));
    QCOMPARE(message([&] { solveDare(Eigen::MatrixXd(a.Phi.leftCols(3)), a.Gamma, Q, 1.0); }),
             QStringLiteral("the Riccati equation: A must be square with 1 to 8 rows (got 4 x 3)"));
    QCOMPARE(message([&] {
                 const Eigen::MatrixXd I9 = Eigen::MatrixXd::Identity(9, 9);
                 solveDare(I9, Eigen::VectorXd(Eigen::VectorXd::Ones(9)), I9, 1.0);
             }),
             QStringLiteral("the Riccati equation: A must be square with 1 to 8 rows (got 9 x 9)"));
    // Weights as the 2 x 2 solver.
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, solveDare(a.Phi, a.Gamma, Q, 0.0));
    Eigen::MatrixXd indefinite = Q;
    indefinite(2, 2) = -1e-3;
    QVERIFY(message([&] {
                solveDare(a.Phi, a.Gamma, indefinite, 1.0);
            }).contains("Q must be positive semi-definite"));
    // An unstable mode the input cannot reach (as throwsWhenNotStabilizable, with a delayed
    // torque): A = diag(2, 0.5) and the delay line, the torque acting on the second state only.
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(3, 3);
    A(0, 0) = 2.0;
    A(1, 1) = 0.5;
    A(1, 2) = 1.0;
    const Eigen::VectorXd B = Eigen::Vector3d(0.0, 0.0, 1.0);
    QVERIFY_THROWS_EXCEPTION(
        std::runtime_error, solveDare(A, B, Eigen::MatrixXd(Eigen::MatrixXd::Identity(3, 3)), 1.0));
}

QTEST_APPLESS_MAIN(TestLqr)
#include "test_lqr.moc"
