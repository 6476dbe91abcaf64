// The real arm beside the model (docs/method.md section 7): a real arm equal to the model's
// gives today's responses bit for bit; Coulomb friction leaves the LQR loop at rest within
// F / k_s of the target and keeps RK4's order; the encoder's error stays within one count; the
// noise is reproducible from its seed; a fractional computation delay on the linear plant is
// the exact sampled recursion; and the free mass's deadbeat loop loses stability between 0.29
// and 0.31 samples of delay, as the spectral radius of that recursion says.

#include "compare.h"

#include "arm_model.h"
#include "design.h"
#include "discretization.h"
#include "simulation.h"

#include <Eigen/Eigenvalues>
#include <QTest>

#include "validation.h"

#include <algorithm>
#include <cmath>
#include <random>

using namespace armtune;

namespace {

DesignInput quiet() {
    DesignInput in = presetInput(Preset::Paper);
    in.disturbances.clear();
    return in;
}

bool sameResponse(const SimulationResult& a, const SimulationResult& b) {
    return a.time == b.time && a.angle == b.angle && a.velocity == b.velocity &&
           a.torque == b.torque && a.fineTime == b.fineTime && a.fineAngle == b.fineAngle &&
           a.fineVelocity == b.fineVelocity && a.status == b.status;
}

/// The largest |theta(k) - x(k)| over the samples, x from the recursion of a delayed linear
/// loop (docs/method.md section 7.3): x(k+1) = G x(k) + G(T - f) H(f) v(k-m-1) + H(T - f) v(k-m).
double delayedRecursionError(const DesignInput& in, const Design& d, const SimulationResult& r,
                             std::size_t m, double f) {
    const LinearModel& lm = d.model;
    const DiscreteModel whole = discretize(lm, in.period);
    // f = 0: nothing before the switch, the whole period after it.
    const DiscreteModel first = f > 0.0 ? discretize(lm, f) : DiscreteModel{};
    const DiscreteModel rest = f > 0.0 ? discretize(lm, in.period - f) : whole;
    const LqrDesign& lqr = *d.lqr.value;
    const double pre =
        holdingTorque(in.arm, lm, in.simulation.initialAngle, HoldingTorque::LinearModel);
    std::vector<double> u;
    Eigen::Vector2d x(in.simulation.initialAngle - lm.theta0, in.simulation.initialVelocity);
    double worst = 0.0;
    for (std::size_t k = 0; k < r.time.size(); ++k) {
        worst = std::max(worst, std::abs(x(0) + lm.theta0 - r.angle[k]));
        u.push_back(lqr.feedForward - lqr.K.dot(Eigen::Vector2d(x(0) + lm.theta0, x(1))));
        const double now = k >= m ? u[k - m] : pre;
        const double before = k >= m + 1 ? u[k - m - 1] : pre;
        x = whole.G * x + rest.G * first.H * (before - lm.u0) + rest.H * (now - lm.u0);
    }
    return worst;
}

/// The spectral radius of the free mass's deadbeat loop with a delay of f T (0 <= f < 1):
/// the state (x(k), u(k-1)).
double delayedDeadbeatRadius(const DesignInput& in, const Design& d, double f) {
    const DiscreteModel whole = discretize(d.model, in.period);
    const DiscreteModel first = discretize(d.model, f * in.period);
    const DiscreteModel rest = discretize(d.model, (1.0 - f) * in.period);
    const Eigen::RowVector2d K = d.deadbeat.value->K;
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    A.topLeftCorner<2, 2>() = whole.G - rest.H * K;
    A.topRightCorner<2, 1>() = rest.G * first.H;
    A.bottomLeftCorner<1, 2>() = -K;
    return A.eigenvalues().cwiseAbs().maxCoeff();
}

} // namespace

class TestRealArm : public QObject {
    Q_OBJECT
private slots:
    void realArmEqualToModelIsBitForBit();
    void mismatchActsOnTheNonlinearPlantOnly();
    void frictionRestsWithinStiffnessBand_data();
    void frictionRestsWithinStiffnessBand();
    void frictionSticksExactly();
    void frictionKeepsRk4Order();
    void encoderErrorWithinOneCount();
    void noiseIsReproducible();
    void differenceVelocity();
    void fractionalDelayIsTheSampledRecursion_data();
    void fractionalDelayIsTheSampledRecursion();
    void delayedNonlinearConverges();
    void deadbeatDelayMargin();
    void wholeSampleDelayShiftsTheTorque();
    void envelopeOfRealArms();
};

void TestRealArm::realArmEqualToModelIsBitForBit() {
    DesignInput in = presetInput(Preset::Paper);
    in.arm.payload = 0.02;
    in.arm.damping = 0.01;
    DesignInput same = in;
    RealArm& r = same.realArm;
    r.sameMass = r.sameLength = r.samePayload = r.sameDamping = r.sameGravity = false;
    r.mass = in.arm.mass;
    r.length = in.arm.length;
    r.payload = in.arm.payload;
    r.damping = in.arm.damping;
    r.gravity = in.arm.gravity;
    const Design d = computeDesign(in);
    for (Plant p : {Plant::Linear, Plant::Nonlinear}) {
        for (Controller c : {Controller::None, Controller::Deadbeat, Controller::Lqr}) {
            const SimulationResult a = simulate(in, d, p, c), b = simulate(same, d, p, c);
            QVERIFY(sameResponse(a, b));
            QVERIFY(a.measuredAngle.empty());
        }
    }
}

void TestRealArm::mismatchActsOnTheNonlinearPlantOnly() {
    DesignInput in = quiet();
    DesignInput heavy = in;
    heavy.realArm.sameMass = false;
    heavy.realArm.mass = 1.2 * in.arm.mass; // 20 % heavier than the model
    const Design d = computeDesign(in);
    QVERIFY(sameResponse(simulate(in, d, Plant::Linear, Controller::Lqr),
                         simulate(heavy, d, Plant::Linear, Controller::Lqr)));
    const SimulationResult a = simulate(heavy, d, Plant::Nonlinear, Controller::Lqr);
    // The law holds the model, not the heavier arm: the arm comes to rest where the law's
    // torque u_ff - K1 theta equals the real arm's gravity torque (found by bisection).
    const LqrDesign& lqr = *d.lqr.value;
    const ArmParameters real = realArmParameters(heavy);
    QCOMPARE(real.mass, heavy.realArm.mass);
    auto net = [&](double theta) {
        return lqr.feedForward - lqr.K(0) * theta - gravityTorque(real, theta);
    };
    double lo = 0.0, hi = in.setpoint;
    QVERIFY(net(lo) > 0.0 && net(hi) < 0.0);
    for (int i = 0; i < 100; ++i) {
        const double mid = 0.5 * (lo + hi);
        (net(mid) > 0.0 ? lo : hi) = mid;
    }
    ARMTUNE_COMPARE_ABS(a.angle.back(), lo, 1e-6);
    QVERIFY(in.setpoint - a.angle.back() > 0.1); // 20 % of mass costs 0.16 rad here
}

void TestRealArm::frictionRestsWithinStiffnessBand_data() {
    QTest::addColumn<double>("setpoint");
    QTest::addColumn<double>("friction");
    QTest::newRow("paper, F = 2 mN m") << 0.5 << 0.002;
    QTest::newRow("paper, F = 5 mN m") << 0.5 << 0.005;
    QTest::newRow("1.2 rad, F = 3 mN m") << 1.2 << 0.003;
    QTest::newRow("-0.8 rad, F = 1 mN m") << -0.8 << 0.001;
}

void TestRealArm::frictionRestsWithinStiffnessBand() {
    QFETCH(double, setpoint);
    QFETCH(double, friction);
    DesignInput in = quiet();
    in.setpoint = setpoint;
    in.simulation.duration = 30.0;
    in.realArm.friction = friction;
    const Design d = computeDesign(in);
    const SimulationResult r = simulate(in, d, Plant::Nonlinear, Controller::Lqr);
    QCOMPARE(r.status, SimulationStatus::Completed);
    const double ks =
        d.lqr.value->K(0) + 0.5 * in.arm.mass * in.arm.gravity * in.arm.length * std::cos(setpoint);
    QVERIFY(ks > 0.0);
    QVERIFY2(std::abs(r.velocity.back()) < 1e-6, qPrintable(QString::number(r.velocity.back())));
    const double error = std::abs(r.angle.back() - setpoint);
    QVERIFY2(
        error <= friction / ks,
        qPrintable(
            QStringLiteral("|theta - theta_r| = %1 > F / k_s = %2").arg(error).arg(friction / ks)));
    // Friction does cost accuracy: without it the error is far smaller.
    DesignInput smooth = in;
    smooth.realArm.friction = 0.0;
    const SimulationResult s = simulate(smooth, d, Plant::Nonlinear, Controller::Lqr);
    QVERIFY(std::abs(s.angle.back() - setpoint) < 0.2 * error);
}

void TestRealArm::frictionSticksExactly() {
    // An output jump kicks the arm; it slips, stops and sticks: then the velocity is exactly 0
    // and the angle does not move at all, until the torque breaks it loose.
    DesignInput in = presetInput(Preset::Paper);
    in.realArm.friction = 0.005;
    const Design d = computeDesign(in);
    const SimulationResult r = simulate(in, d, Plant::Nonlinear, Controller::Lqr);
    std::size_t stuck = 0;
    for (std::size_t i = 1; i < r.fineTime.size(); ++i) {
        if (r.fineVelocity[i] == 0.0 && r.fineVelocity[i - 1] == 0.0 &&
            r.fineTime[i] != r.fineTime[i - 1]) {
            QCOMPARE(r.fineAngle[i], r.fineAngle[i - 1]);
            ++stuck;
        }
    }
    QVERIFY2(stuck > 100, qPrintable(QString::number(stuck)));
    // The uncontrolled arm (a step torque) swings, and with friction it loses energy at each
    // swing: its amplitude shrinks, where without friction it keeps it.
    const SimulationResult u = simulate(in, d, Plant::Nonlinear, Controller::None);
    const auto peak = [&u](std::size_t from, std::size_t to) {
        return *std::max_element(u.angle.begin() + static_cast<std::ptrdiff_t>(from),
                                 u.angle.begin() + static_cast<std::ptrdiff_t>(to));
    };
    QVERIFY(peak(60, 90) < peak(0, 30));
}

void TestRealArm::frictionKeepsRk4Order() {
    // The stick-slip events are stepped to, so the error still falls as h^4: doubling the
    // substeps divides the change by about 16.
    DesignInput in = presetInput(Preset::Paper);
    in.realArm.friction = 0.004;
    const Design d = computeDesign(in);
    auto endState = [&](int substeps) {
        DesignInput s = in;
        s.simulation.substeps = substeps;
        const SimulationResult r = simulate(s, d, Plant::Nonlinear, Controller::Lqr);
        return Eigen::Vector2d(r.angle[45], r.velocity[45]); // 4.5 s: through slips and sticks
    };
    const Eigen::Vector2d a = endState(4), b = endState(8), c = endState(16), ref = endState(256);
    const double e1 = (a - ref).norm(), e2 = (b - ref).norm(), e3 = (c - ref).norm();
    QVERIFY2(e1 / e2 > 10.0 && e2 / e3 > 10.0,
             qPrintable(QStringLiteral("errors %1 %2 %3").arg(e1).arg(e2).arg(e3)));
}

void TestRealArm::encoderErrorWithinOneCount() {
    DesignInput in = presetInput(Preset::Paper);
    in.sensor.encoderCounts = 256;
    const double count = 2.0 * kPi / 256;
    const Design d = computeDesign(in);
    for (Plant p : {Plant::Linear, Plant::Nonlinear}) {
        for (Controller c : {Controller::Deadbeat, Controller::Lqr}) {
            const SimulationResult r = simulate(in, d, p, c);
            QCOMPARE(r.measuredAngle.size(), r.angle.size());
            for (std::size_t k = 0; k < r.angle.size(); ++k) {
                const double e = r.angle[k] - r.measuredAngle[k];
                QVERIFY(e >= 0.0 && e < count); // an encoder counts down to the count below
                const double counts = r.measuredAngle[k] / count;
                ARMTUNE_COMPARE_ABS(counts, std::round(counts), 1e-9);
            }
            // The loop settles within one count of the target.
            QVERIFY(std::abs(r.angle.back() - in.setpoint) < count);
        }
    }
}

void TestRealArm::noiseIsReproducible() {
    DesignInput in = presetInput(Preset::Paper);
    in.sensor.noise = 0.002;
    in.sensor.seed = 7;
    const Design d = computeDesign(in);
    const SimulationResult a = simulate(in, d, Plant::Nonlinear, Controller::Lqr);
    const SimulationResult b = simulate(in, d, Plant::Nonlinear, Controller::Lqr);
    QVERIFY(sameResponse(a, b));
    QCOMPARE(a.measuredAngle, b.measuredAngle);
    // The same draws on either plant and for every controller.
    const SimulationResult lin = simulate(in, d, Plant::Linear, Controller::Deadbeat);
    double mean = 0.0, square = 0.0;
    for (std::size_t k = 0; k < a.angle.size(); ++k) {
        const double na = a.measuredAngle[k] - a.angle[k];
        ARMTUNE_COMPARE_ABS(lin.measuredAngle[k] - lin.angle[k], na, 1e-12);
        mean += na;
        square += na * na;
    }
    const double n = static_cast<double>(a.angle.size());
    mean /= n;
    const double sd = std::sqrt(square / n - mean * mean);
    QVERIFY2(sd > 0.0015 && sd < 0.0025, qPrintable(QString::number(sd)));
    in.sensor.seed = 8;
    const SimulationResult c = simulate(in, d, Plant::Nonlinear, Controller::Lqr);
    QVERIFY(c.angle != a.angle);
}

void TestRealArm::differenceVelocity() {
    // With the backward difference the controller sees (theta(k) - theta(k-1)) / T: on the
    // linear plant the response is the recursion of that law.
    DesignInput in = quiet();
    in.sensor.velocity = VelocitySource::Difference;
    const Design d = computeDesign(in);
    const SimulationResult r = simulate(in, d, Plant::Linear, Controller::Lqr);
    QCOMPARE(r.measuredAngle, r.angle);
    const LqrDesign& lqr = *d.lqr.value;
    for (std::size_t k = 1; k < r.angle.size(); ++k) {
        const double omega = (r.angle[k] - r.angle[k - 1]) / in.period;
        ARMTUNE_COMPARE_ABS(r.torque[k], lqr.feedForward - lqr.K(0) * r.angle[k] - lqr.K(1) * omega,
                            1e-15);
    }
    QVERIFY(std::abs(r.angle.back() - in.setpoint) < 1e-3); // the LQR loop still settles
}

void TestRealArm::fractionalDelayIsTheSampledRecursion_data() {
    QTest::addColumn<double>("delay"); // in sampling periods
    QTest::addColumn<int>("substeps");
    QTest::newRow("0.234 T") << 0.234 << 10;
    QTest::newRow("0.5 T, on a substep") << 0.5 << 10;
    QTest::newRow("1 T") << 1.0 << 10;
    QTest::newRow("1.7 T, 3 substeps") << 1.7 << 3;
    QTest::newRow("3 T") << 3.0 << 1;
}

void TestRealArm::fractionalDelayIsTheSampledRecursion() {
    QFETCH(double, delay);
    QFETCH(int, substeps);
    DesignInput in = quiet();
    in.sensor.delay = delay * in.period;
    in.simulation.substeps = substeps;
    in.simulation.initialAngle = 0.1;
    const Design d = computeDesign(in);
    const SimulationResult r = simulate(in, d, Plant::Linear, Controller::Lqr);
    QVERIFY(r.measuredAngle == r.angle);
    const auto m = static_cast<std::size_t>(std::floor(delay + 1e-12));
    const double f = in.sensor.delay - static_cast<double>(m) * in.period;
    const double error = delayedRecursionError(in, d, r, m, std::abs(f) < 1e-12 ? 0.0 : f);
    // Rounding grows with the response: a long delay makes the loop ring or diverge.
    double scale = 1.0;
    for (double theta : r.angle) {
        scale = std::max(scale, std::abs(theta));
    }
    QVERIFY2(error < 1e-12 * scale,
             qPrintable(QStringLiteral("%1 at a largest |theta| of %2").arg(error).arg(scale)));
    QVERIFY(std::is_sorted(r.fineTime.begin(), r.fineTime.end()));
    // The fine trace has a point at every switch t_k + f.
    if (f > 1e-12) {
        const double t = 2 * in.period + f;
        QVERIFY(std::any_of(r.fineTime.begin(), r.fineTime.end(),
                            [t](double x) { return std::abs(x - t) < 1e-12; }));
    }
}

void TestRealArm::delayedNonlinearConverges() {
    // A fractional delay off the substep grid: the nonlinear arm's steps are split at the
    // switch, so RK4 keeps its order.
    DesignInput in = quiet();
    in.sensor.delay = 0.0371;
    const Design d = computeDesign(in);
    auto at = [&](int substeps) {
        DesignInput s = in;
        s.simulation.substeps = substeps;
        return simulate(s, d, Plant::Nonlinear, Controller::Lqr).angle[20];
    };
    const double ref = at(400);
    const double e1 = std::abs(at(5) - ref), e2 = std::abs(at(10) - ref);
    QVERIFY2(e1 / e2 > 12.0, qPrintable(QStringLiteral("%1 %2").arg(e1).arg(e2)));
}

void TestRealArm::deadbeatDelayMargin() {
    // A free mass (g = 0) under the deadbeat law: stable with 0.29 T of delay, unstable with
    // 0.31 T (docs/method.md section 7.3), in the recursion and in the simulation.
    DesignInput in = quiet();
    in.arm.gravity = 0.0;
    in.simulation.duration = 100.0;
    const Design d = computeDesign(in);
    QVERIFY(delayedDeadbeatRadius(in, d, 0.29) < 1.0);
    QVERIFY(delayedDeadbeatRadius(in, d, 0.31) > 1.0);
    auto tail = [&](double f) {
        DesignInput s = in;
        s.sensor.delay = f * in.period;
        const SimulationResult r = simulate(s, d, Plant::Linear, Controller::Deadbeat);
        double worst = 0.0;
        for (std::size_t k = r.angle.size() - 100; k < r.angle.size(); ++k) {
            worst = std::max(worst, std::abs(r.angle[k] - in.setpoint));
        }
        return r.status == SimulationStatus::Completed ? worst : HUGE_VAL;
    };
    QVERIFY(tail(0.29) < 1e-6);
    QVERIFY(tail(0.31) > 0.1);
    QVERIFY(tail(1.0) > 0.1); // one sample of delay: unstable
}

void TestRealArm::wholeSampleDelayShiftsTheTorque() {
    // With a delay of one period the joint gets u(k - 1) over [t_k, t_{k+1}), and before the
    // first command the torque that holds the arm at its initial angle: at rest at 0 that is
    // zero on the nonlinear arm, so the arm does not move in the first period.
    DesignInput in = quiet();
    in.sensor.delay = in.period;
    const Design d = computeDesign(in);
    const SimulationResult r = simulate(in, d, Plant::Nonlinear, Controller::Lqr);
    QCOMPARE(r.angle[1], 0.0);
    QCOMPARE(r.velocity[1], 0.0);
    QVERIFY(r.angle[2] > 0.0);
}

void TestRealArm::envelopeOfRealArms() {
    // 300 real arms drawn over the ranges (fixed seed): mass and length off by up to 10x,
    // friction up to 100 times the holding torque, delays up to 3 T, coarse encoders, noise,
    // both velocity sources. Every response completes or stops with a message, finite.
    std::mt19937_64 draw(20261216);
    auto uniform = [&draw](double lo, double hi) {
        return std::uniform_real_distribution<double>(lo, hi)(draw);
    };
    int stuck = 0, diverged = 0;
    for (int i = 0; i < 300; ++i) {
        DesignInput in = presetInput(Preset::Paper);
        in.period = std::exp(uniform(std::log(0.005), std::log(0.5)));
        in.simulation.duration = 3.0;
        in.simulation.substeps = 1 + static_cast<int>(uniform(0.0, 20.0));
        RealArm& r = in.realArm;
        r.sameMass = uniform(0.0, 1.0) < 0.5;
        r.mass = in.arm.mass * std::exp(uniform(-2.3, 2.3));
        r.sameLength = uniform(0.0, 1.0) < 0.5;
        r.length = std::clamp(in.arm.length * std::exp(uniform(-2.3, 2.3)), 0.01, 10.0);
        r.friction =
            uniform(0.0, 1.0) < 0.3 ? 0.0 : std::exp(uniform(std::log(1e-5), std::log(7.0)));
        in.sensor.delay = uniform(0.0, 1.0) < 0.3 ? 0.0 : uniform(0.0, 3.0 * in.period);
        in.sensor.encoderCounts = uniform(0.0, 1.0) < 0.5 ? 0 : static_cast<int>(uniform(4, 1e5));
        in.sensor.noise = uniform(0.0, 1.0) < 0.5 ? 0.0 : uniform(0.0, 0.05);
        in.sensor.seed = i;
        in.sensor.velocity =
            uniform(0.0, 1.0) < 0.5 ? VelocitySource::State : VelocitySource::Difference;
        QVERIFY(validate(in).empty());
        const Design d = computeDesign(in);
        for (Plant p : {Plant::Linear, Plant::Nonlinear}) {
            for (Controller c : {Controller::None, Controller::Deadbeat, Controller::Lqr}) {
                if (!controllerUnavailable(d, c).empty()) {
                    continue;
                }
                const SimulationResult res = simulate(in, d, p, c);
                const bool done = res.status == SimulationStatus::Completed;
                QVERIFY(done || !res.message.empty());
                diverged += done ? 0 : 1;
                for (const std::vector<double>* v :
                     {&res.angle, &res.velocity, &res.torque, &res.fineAngle, &res.measuredAngle}) {
                    QVERIFY(std::all_of(v->begin(), v->end(),
                                        [](double x) { return std::isfinite(x); }));
                }
                QVERIFY(std::is_sorted(res.fineTime.begin(), res.fineTime.end()));
                if (p == Plant::Nonlinear && r.friction > 0.0 && done &&
                    res.velocity.back() == 0.0) {
                    ++stuck;
                }
            }
        }
    }
    QVERIFY(stuck > 20);    // friction does stop arms
    QVERIFY(diverged > 20); // and delays do destabilize loops: the draws reach both
}

QTEST_APPLESS_MAIN(TestRealArm)
#include "test_real_arm.moc"
