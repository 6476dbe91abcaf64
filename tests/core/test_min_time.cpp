// Minimum-time control under the torque limit (docs/method.md section 10): the least N, its
// bound and end point on the linear model, N - 1 infeasible (by the solver, and for the free
// mass by the closed-form reach umax T^2 floor(N^2/4) / J), N falling to the deadbeat's 2, the
// unreachable cases, and the refinement on the nonlinear arm.

#include "compare.h"

#include "design.h"
#include "min_time.h"
#include "min_time_study.h"

#include <QElapsedTimer>
#include <QTest>

#include <cmath>
#include <stdexcept>
#include <string>

using namespace armtune;

namespace {

Eigen::Vector2d start(const DesignInput& in) {
    return {in.simulation.initialAngle, in.simulation.initialVelocity};
}

/// The free mass: no gravity, no damping, so the model is the double integrator theta'' = u/J.
DesignInput freeMass() {
    DesignInput in = presetInput(Preset::Paper);
    in.arm.gravity = 0.0;
    return in;
}

/// The largest rest-to-rest move of the sampled double integrator in N samples under
/// |u| <= umax. theta(N) - theta(0) = (T^2/J) sum_k (N - k - 1/2) u_k and omega(N) = 0 forces
/// sum_k u_k = 0, so the move is -(T^2/J) sum_k k u_k: largest with +umax on the first
/// floor(N/2) samples, -umax on the last floor(N/2) (and 0 in the middle for odd N), which
/// gives umax T^2 floor(N^2/4) / J with J = m l^2 / 3.
double freeMassReach(const DesignInput& in, double umax, int N) {
    const double J = in.arm.mass * in.arm.length * in.arm.length / 3.0;
    return umax * in.period * in.period * std::floor(N * N / 4.0) / J;
}

/// Checks a linear sequence: N samples, the bound, the end point to 1e-9.
void checkLinear(const MinTimeProblem& p, const Eigen::Vector2d& x0, const MinTimeSequence& s) {
    QCOMPARE(static_cast<int>(s.torque.size()), s.samples);
    for (double u : s.torque) {
        QVERIFY2(std::abs(u) <= p.umax, qPrintable(QString::number(u, 'g', 17)));
    }
    // The end state by an independent recurrence (not linearEndState).
    Eigen::Vector2d X(x0(0) - p.model.theta0, x0(1));
    for (double u : s.torque) {
        X = p.discrete.G * X + p.discrete.H * (u - p.model.u0);
    }
    ARMTUNE_COMPARE_ABS(X(0) + p.model.theta0, p.setpoint, 1e-9);
    ARMTUNE_COMPARE_ABS(X(1), 0.0, 1e-9);
    ARMTUNE_COMPARE_ABS(s.final(0), p.setpoint, 1e-9);
    ARMTUNE_COMPARE_ABS(s.time, s.samples * p.discrete.period, 1e-12);
}

} // namespace

class TestMinTime : public QObject {
    Q_OBJECT
private slots:
    void leastSamplesOnTheLinearModel_data();
    void leastSamplesOnTheLinearModel();
    void searchFromAKnownBound();
    void freeMassMatchesClosedFormReach();
    void fallsToTheDeadbeat();
    void unreachableIsFastAndSaysWhy();
    void fixedHorizon();
    void nonlinearRefinement_data();
    void nonlinearRefinement();
};

void TestMinTime::leastSamplesOnTheLinearModel_data() {
    QTest::addColumn<double>("setpoint");
    QTest::addColumn<double>("umax");
    QTest::addColumn<double>("damping");
    QTest::newRow("paper 0.1 N m") << 0.5 << 0.1 << 0.0;
    QTest::newRow("paper 0.08 N m") << 0.5 << 0.08 << 0.0;
    QTest::newRow("paper 0.3 N m") << 0.5 << 0.3 << 0.0;
    QTest::newRow("damped") << 0.5 << 0.1 << 0.01;
    // Above horizontal the linear model's gravity pushes away from theta_r: from rest at 0 it
    // needs 0.3 N m more than the holding torque, so 0.2 N m is unreachable there (below).
    QTest::newRow("above horizontal 2.5 rad") << 2.5 << 0.5 << 0.0;
    QTest::newRow("above horizontal 2.5 rad, 1 N m") << 2.5 << 1.0 << 0.0;
    QTest::newRow("backwards -1 rad") << -1.0 << 0.2 << 0.0;
}

void TestMinTime::leastSamplesOnTheLinearModel() {
    QFETCH(double, setpoint);
    QFETCH(double, umax);
    QFETCH(double, damping);
    DesignInput in = presetInput(Preset::Paper);
    in.setpoint = setpoint;
    in.arm.damping = damping;
    const MinTimeProblem p = minTimeProblem(in, umax);
    const MinTimeSequence s = solveMinTime(p, start(in));
    QVERIFY(s.samples >= 2);
    checkLinear(p, start(in), s);
    std::vector<double> shorter;
    QVERIFY(!solveFixedHorizon(p, start(in), s.samples - 1, shorter));
    // The sequence is bang-bang-like: all but at most two torques at +-umax or at u_ss (the
    // LP's basic solution, docs/method.md section 10).
    int inside = 0;
    for (double u : s.torque) {
        const bool onBound = std::abs(std::abs(u) - umax) < 1e-9 * umax;
        const bool holding = std::abs(u - p.holdingTorque) < 1e-6 * umax;
        inside += onBound || holding ? 0 : 1;
    }
    QVERIFY2(inside <= 2, qPrintable(QString::number(inside)));
}

void TestMinTime::searchFromAKnownBound() {
    // A caller that knows every N below `atLeast` infeasible (the shrinking horizon that broke)
    // gets the same least N for any atLeast <= N; a wrong bound gives atLeast itself, the
    // first feasible N from there (feasibility is monotone in N).
    DesignInput in = presetInput(Preset::Paper);
    for (const double umax : {0.08, 0.1, 0.3}) {
        const MinTimeProblem p = minTimeProblem(in, umax);
        const MinTimeSequence least = solveMinTime(p, start(in));
        for (int atLeast = 1; atLeast <= least.samples; ++atLeast) {
            const MinTimeSequence s = solveMinTime(p, start(in), kMinTimeMaxSamples, atLeast);
            QCOMPARE(s.samples, least.samples);
            checkLinear(p, start(in), s);
        }
        const MinTimeSequence later =
            solveMinTime(p, start(in), kMinTimeMaxSamples, least.samples + 3);
        QCOMPARE(later.samples, least.samples + 3);
        checkLinear(p, start(in), later);
    }
}

void TestMinTime::freeMassMatchesClosedFormReach() {
    const DesignInput in = freeMass();
    const double d = in.setpoint - in.simulation.initialAngle;
    int checked = 0;
    for (double umax = 0.002; umax < 2.0; umax *= 1.37) {
        // The closed form's least N: the first whose reach covers the move.
        int expected = 2;
        while (freeMassReach(in, umax, expected) < d) {
            ++expected;
        }
        if (std::abs(freeMassReach(in, umax, expected) / d - 1.0) < 1e-6) {
            continue; // on the boundary: the LP's tolerance decides
        }
        const MinTimeProblem p = minTimeProblem(in, umax);
        QCOMPARE(p.model.C1, 0.0);
        const MinTimeSequence s = solveMinTime(p, start(in));
        QCOMPARE(s.samples, expected);
        checkLinear(p, start(in), s);
        std::vector<double> torque;
        QVERIFY(!solveFixedHorizon(p, start(in), expected - 1, torque));
        ++checked;
    }
    QVERIFY(checked > 15);
}

void TestMinTime::fallsToTheDeadbeat() {
    const DesignInput in = presetInput(Preset::Paper);
    const Design d = computeDesign(in);
    QVERIFY(d.deadbeat.ok());
    int previous = 1 << 30;
    for (double umax = 0.075; umax < 100.0; umax *= 1.5) {
        const MinTimeSequence s = solveMinTime(minTimeProblem(in, umax), start(in));
        QVERIFY2(s.samples <= previous, qPrintable(QString::number(umax)));
        previous = s.samples;
    }
    QCOMPARE(previous, 2);
    // With the limit out of the way the 2-sample sequence is unique: the deadbeat's torques
    // u = R - K x (eq. 14) from the start and from its state after one sample.
    const MinTimeProblem p = minTimeProblem(in, 100.0);
    const MinTimeSequence s = solveMinTime(p, start(in));
    QCOMPARE(s.samples, 2);
    const DeadbeatDesign& db = *d.deadbeat.value;
    const Eigen::Vector2d x0 = start(in);
    const double u0 = db.feedForward - db.K * x0;
    const Eigen::Vector2d X1 = p.discrete.G * Eigen::Vector2d(x0(0) - p.model.theta0, x0(1)) +
                               p.discrete.H * (u0 - p.model.u0);
    const double u1 = db.feedForward - db.K * Eigen::Vector2d(X1(0) + p.model.theta0, X1(1));
    ARMTUNE_COMPARE_REL(s.torque[0], u0, 1e-9);
    ARMTUNE_COMPARE_REL(s.torque[1], u1, 1e-9);
}

void TestMinTime::unreachableIsFastAndSaysWhy() {
    const DesignInput in = presetInput(Preset::Paper);
    QElapsedTimer timer;
    timer.start();
    // Below the holding torque (m/2) g l sin(0.5) = 0.0719 N m.
    const MinTimeProblem low = minTimeProblem(in, 0.07);
    try {
        solveMinTime(low, start(in));
        QFAIL("no exception below the holding torque");
    } catch (const std::runtime_error& e) {
        const std::string what = e.what();
        QVERIFY2(what.find("--umax") != std::string::npos, e.what());
        QVERIFY2(what.find("holding torque") != std::string::npos, e.what());
    }
    // Above horizontal, from 2.6 rad to 2.5 rad with 0.0898 N m (the holding torque is
    // 0.08977 N m): 12 samples, so not within a bound of 5.
    DesignInput above = in;
    above.setpoint = 2.5;
    const MinTimeProblem tight = minTimeProblem(above, 0.0898);
    const Eigen::Vector2d from(2.6, 0.0);
    try {
        solveMinTime(tight, from, 5);
        QFAIL("no exception within 5 samples");
    } catch (const std::runtime_error& e) {
        const std::string what = e.what();
        QVERIFY2(what.find("5 samples") != std::string::npos, e.what());
        QVERIFY2(what.find("bound") != std::string::npos, e.what());
    }
    const MinTimeSequence s = solveMinTime(tight, from);
    QCOMPARE(s.samples, 12);
    checkLinear(tight, from, s);
    // From rest at 0 the linear model about 2.5 rad needs about 0.39 N m at the start (its
    // gravity term C1 (theta - theta_r) / C2): no N up to the bound reaches it with 0.2 N m.
    try {
        solveMinTime(minTimeProblem(above, 0.2), start(in));
        QFAIL("no exception from 0 to 2.5 rad with 0.2 N m");
    } catch (const std::runtime_error& e) {
        QVERIFY2(std::string(e.what()).find(std::to_string(kMinTimeMaxSamples) + " samples") !=
                     std::string::npos,
                 e.what());
    }
    QVERIFY2(timer.elapsed() < 2000, qPrintable(QString::number(timer.elapsed())));
    // Bad arguments.
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             solveMinTime(minTimeProblem(in, 0.0), start(in)));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             solveMinTime(minTimeProblem(in, std::nan("")), start(in)));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             solveMinTime(minTimeProblem(in, 1.0), start(in), 0));
    // At the setpoint at rest: nothing to do.
    const MinTimeSequence none =
        solveMinTime(minTimeProblem(in, 1.0), Eigen::Vector2d(in.setpoint, 0.0));
    QCOMPARE(none.samples, 0);
    QVERIFY(none.torque.empty());
}

void TestMinTime::fixedHorizon() {
    const DesignInput in = presetInput(Preset::Paper);
    const MinTimeProblem p = minTimeProblem(in, 0.1);
    const MinTimeSequence s = solveMinTime(p, start(in));
    // Any longer horizon is feasible too (hold u_ss at the end), with no larger sum |u - u_ss|.
    double previousCost = 1e300;
    for (int N = s.samples; N < s.samples + 5; ++N) {
        std::vector<double> u;
        QVERIFY(solveFixedHorizon(p, start(in), N, u));
        QCOMPARE(static_cast<int>(u.size()), N);
        checkLinear(p, start(in),
                    MinTimeSequence{N, N * in.period, u, linearEndState(p, start(in), u), ""});
        double cost = 0.0;
        for (double uk : u) {
            cost += std::abs(uk - p.holdingTorque);
        }
        QVERIFY(cost <= previousCost * (1.0 + 1e-9));
        previousCost = cost;
    }
    std::vector<double> u{42.0};
    QVERIFY(!solveFixedHorizon(p, start(in), 0, u));
    QCOMPARE(u.size(), std::size_t{1}); // untouched
}

void TestMinTime::nonlinearRefinement_data() {
    QTest::addColumn<double>("setpoint");
    QTest::addColumn<double>("umax");
    QTest::newRow("paper 0.1 N m") << 0.5 << 0.1;
    QTest::newRow("paper 0.3 N m") << 0.5 << 0.3;
    QTest::newRow("paper 5 N m") << 0.5 << 5.0;
    QTest::newRow("large move 2.5 rad") << 2.5 << 0.5;
    QTest::newRow("1.5 rad") << 1.5 << 0.2;
    QTest::newRow("backwards -1 rad") << -1.0 << 0.2;
}

void TestMinTime::nonlinearRefinement() {
    QFETCH(double, setpoint);
    QFETCH(double, umax);
    DesignInput in = presetInput(Preset::Paper);
    in.setpoint = setpoint;
    const MinTimeProblem p = minTimeProblem(in, umax);
    const MinTimeSequence s = solveMinTime(p, start(in));
    const MinTimeNonlinear r =
        refineMinTimeNonlinear(p, in.arm, in.simulation.substeps, start(in), s);
    QVERIFY2(r.converged, r.message.c_str());
    QVERIFY(r.iterations >= 1);
    QVERIFY(r.samples >= s.samples - 1);
    QCOMPARE(static_cast<int>(r.torque.size()), r.samples);
    for (double u : r.torque) {
        QVERIFY(std::abs(u) <= umax);
    }
    // The end state by an independent RK4 of eq. (1) (written out here, not rk4Step).
    const double J = in.arm.mass * in.arm.length * in.arm.length / 3.0;
    const double a = 1.5 * in.arm.gravity / in.arm.length;
    const auto f = [&](double th, double u) { return u / J - a * std::sin(th); };
    double th = start(in)(0), om = start(in)(1);
    const int n = in.simulation.substeps;
    const double h = in.period / n;
    for (double u : r.torque) {
        for (int i = 0; i < n; ++i) {
            const double k1t = om, k1w = f(th, u);
            const double k2t = om + 0.5 * h * k1w, k2w = f(th + 0.5 * h * k1t, u);
            const double k3t = om + 0.5 * h * k2w, k3w = f(th + 0.5 * h * k2t, u);
            const double k4t = om + h * k3w, k4w = f(th + h * k3t, u);
            th += h / 6 * (k1t + 2 * k2t + 2 * k3t + k4t);
            om += h / 6 * (k1w + 2 * k2w + 2 * k3w + k4w);
        }
    }
    ARMTUNE_VERIFY_BELOW(std::abs(th - setpoint), 1e-6);
    ARMTUNE_VERIFY_BELOW(std::abs(om), 1e-5);
    ARMTUNE_COMPARE_ABS(r.finalError(0), th - setpoint, 1e-12);
    ARMTUNE_COMPARE_ABS(r.finalError(1), om, 1e-12);
}

QTEST_APPLESS_MAIN(TestMinTime)
#include "test_min_time.moc"
