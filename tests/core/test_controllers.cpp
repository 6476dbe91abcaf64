// The controllers beyond the paper (docs/method.md section 11): the delay-compensated deadbeat
// reaches the setpoint at rest in exactly 2 + ceil(tau/T) samples on the delayed linear model;
// the delay-compensated LQR is stable where the paper's LQR is not; the LQR with integral action
// leaves no steady error under a torque step or a wrong mass, and its conditional integration
// removes the overshoot of a wound-up integrator; the scheduled LQR equals the LQR when the move
// is nil.

#include "compare.h"

#include "control_law.h"
#include "design.h"
#include "evaluation.h"
#include "margins.h"
#include "metrics.h"
#include "simulation.h"

#include <QTest>

#include <algorithm>
#include <cmath>

using namespace armtune;

namespace {

DesignInput quiet() {
    DesignInput in = presetInput(Preset::Paper);
    in.disturbances.clear();
    return in;
}

/// quiet() with the minimum-time law on under u_max = 0.15 N m.
DesignInput minTimeUnderALimit() {
    DesignInput in = quiet();
    in.controllers.minTime = true;
    in.simulation.limitTorque = true;
    in.simulation.maxTorque = 0.15;
    return in;
}

double spectralRadius(const std::vector<std::complex<double>>& poles) {
    double r = 0.0;
    for (const auto& p : poles) {
        r = std::max(r, std::abs(p));
    }
    return r;
}

/// The largest |theta - theta_r| and |omega| from sample `from` on.
std::pair<double, double> offTarget(const SimulationResult& r, double setpoint, std::size_t from) {
    double angle = 0.0, velocity = 0.0;
    for (std::size_t k = from; k < r.angle.size(); ++k) {
        angle = std::max(angle, std::abs(r.angle[k] - setpoint));
        velocity = std::max(velocity, std::abs(r.velocity[k]));
    }
    return {angle, velocity};
}

} // namespace

class TestControllers : public QObject {
    Q_OBJECT

private slots:
    void offByDefault() {
        const Design d = computeDesign(quiet());
        for (Controller c : {Controller::DeadbeatDelay, Controller::LqrDelay, Controller::Lqi,
                             Controller::MinTime, Controller::Scheduled}) {
            QVERIFY(controllerOff(d, c));
            QVERIFY(designError(d, c).empty());
            const std::string why = controllerUnavailable(d, c);
            QVERIFY2(why.find("is off (turn it on with --") != std::string::npos, why.c_str());
        }
    }

    void compensatedDeadbeatReachesInTwoPlusP_data() {
        QTest::addColumn<double>("delaySamples");
        QTest::addColumn<int>("memory");
        QTest::newRow("0.25 T") << 0.25 << 1;
        QTest::newRow("0.5 T") << 0.5 << 1;
        QTest::newRow("T") << 1.0 << 1;
        QTest::newRow("1.5 T") << 1.5 << 2;
        QTest::newRow("2 T") << 2.0 << 2;
        QTest::newRow("2.7 T") << 2.7 << 3;
        QTest::newRow("3 T") << 3.0 << 3;
    }
    void compensatedDeadbeatReachesInTwoPlusP() {
        QFETCH(double, delaySamples);
        QFETCH(int, memory);
        DesignInput in = quiet();
        in.controllers.compensateDelay = true;
        in.sensor.delay = delaySamples * in.period;
        const Design d = computeDesign(in);
        QVERIFY2(d.deadbeatDelay.ok(), d.deadbeatDelay.error.c_str());
        QCOMPARE(d.deadbeatDelay.value->memory, memory);
        const int n = 2 + memory; // 2 + ceil(tau / T)
        QCOMPARE(d.deadbeatDelay.value->reachSamples, n);
        // Phi - Gamma K is nilpotent: its n-th power vanishes (its eigenvalues, of a
        // defective zero, are computed only to the n-th root of round-off).
        const AugmentedModel dm =
            delayAugmented(delayedPlant(d.model, d.discrete, in.sensor.delay));
        Eigen::MatrixXd closed = dm.Phi - dm.Gamma * d.deadbeatDelay.value->K, power = closed;
        for (int j = 1; j < n; ++j) {
            power = power * closed;
        }
        QVERIFY2(power.norm() < 1e-9 * std::pow(closed.norm(), n),
                 qPrintable(QString::number(power.norm())));
        const SimulationResult r = simulate(in, d, Plant::Linear, Controller::DeadbeatDelay);
        QCOMPARE(r.status, SimulationStatus::Completed);
        // At rest on the setpoint from sample n on, to round-off ...
        const auto [angle, velocity] = offTarget(r, in.setpoint, static_cast<std::size_t>(n));
        QVERIFY2(angle < 1e-9 && velocity < 1e-9,
                 qPrintable(QString("off by %1 rad, %2 rad/s").arg(angle).arg(velocity)));
        // ... and not one sample earlier.
        const auto before = offTarget(r, in.setpoint, static_cast<std::size_t>(n - 1));
        QVERIFY(before.first > 1e-3 || before.second > 1e-3);
    }

    void uncompensatedDeadbeatIsUnstableWithOneSampleOfDelay() {
        DesignInput in = quiet();
        in.controllers.compensateDelay = true;
        in.sensor.delay = in.period;
        const Design d = computeDesign(in);
        const DelayedPlant plant = delayedPlant(d.model, d.discrete, in.sensor.delay);
        QVERIFY(closedLoopRadius(plant, d.deadbeat.value->K) > 1.0);
        const SimulationResult paper = simulate(in, d, Plant::Linear, Controller::Deadbeat);
        const SimulationResult compensated =
            simulate(in, d, Plant::Linear, Controller::DeadbeatDelay);
        QVERIFY(offTarget(paper, in.setpoint, paper.angle.size() - 10).first > 1.0 ||
                paper.status == SimulationStatus::Diverged);
        QVERIFY(offTarget(compensated, in.setpoint, 3).first < 1e-9);
    }

    void compensatedLqrIsStableWhereThePapersIsNot() {
        DesignInput in = quiet();
        in.q1 = 1e4; // a fast LQR, near the deadbeat
        in.controllers.compensateDelay = true;
        in.sensor.delay = 2.0 * in.period;
        const Design d = computeDesign(in);
        const DelayedPlant plant = delayedPlant(d.model, d.discrete, in.sensor.delay);
        QVERIFY(closedLoopRadius(plant, d.lqr.value->K) > 1.0);
        QVERIFY2(d.lqrDelay.ok(), d.lqrDelay.error.c_str());
        QVERIFY(spectralRadius(d.lqrDelay.value->poles) < 1.0);
        QCOMPARE(d.lqrDelay.value->memory, 2);
        in.simulation.duration = 20.0;
        const SimulationResult r = simulate(in, d, Plant::Linear, Controller::LqrDelay);
        QCOMPARE(r.status, SimulationStatus::Completed);
        QVERIFY(offTarget(r, in.setpoint, r.angle.size() - 20).first < 1e-9);
        const SimulationResult paper = simulate(in, d, Plant::Linear, Controller::Lqr);
        QVERIFY(paper.status == SimulationStatus::Diverged ||
                offTarget(paper, in.setpoint, paper.angle.size() - 20).first > 0.1);
    }

    void delayCompensationWithoutDelayIsThePapersLaw() {
        DesignInput in = quiet();
        in.controllers.compensateDelay = true;
        const Design d = computeDesign(in);
        QCOMPARE(d.lqrDelay.value->memory, 0);
        ARMTUNE_COMPARE_REL(d.lqrDelay.value->K(0), d.lqr.value->K(0), 1e-10);
        ARMTUNE_COMPARE_REL(d.lqrDelay.value->K(1), d.lqr.value->K(1), 1e-10);
        ARMTUNE_COMPARE_REL(d.deadbeatDelay.value->K(0), d.deadbeat.value->K(0), 1e-10);
        ARMTUNE_COMPARE_REL(d.deadbeatDelay.value->K(1), d.deadbeat.value->K(1), 1e-10);
        ARMTUNE_COMPARE_REL(d.deadbeatDelay.value->feedForward, d.deadbeat.value->feedForward,
                            1e-10);
    }

    void shippedLawsKeepTheirMargins() {
        // controllerMargins() of the laws the design ships, against docs/method.md sections
        // 8.4 and 11.1 (the paper's example, q1 = 4, q2 = 1, R = 1): the compensated laws at
        // tau = T and 1.5 T, and the LQI with qi = 0.5, whose integrator runs over T.
        auto at = [](double delaySamples) {
            DesignInput in = presetInput(Preset::Paper);
            in.sensor.delay = delaySamples * in.period;
            in.controllers.compensateDelay = delaySamples > 0.0;
            in.controllers.lqi = delaySamples == 0.0;
            in.controllers.qi = 0.5;
            return controllerMargins(in, computeDesign(in));
        };
        const ControllerMargins one = at(1.0);
        QVERIFY(one.deadbeatDelay && one.deadbeatDelay->stable && one.deadbeatDelay->gainMargin);
        ARMTUNE_COMPARE_ABS(*one.deadbeatDelay->gainMargin, 1.40, 5e-3);
        ARMTUNE_COMPARE_ABS(*one.deadbeatDelay->lowerGainMargin, 0.68, 5e-3);
        ARMTUNE_COMPARE_ABS(*one.deadbeatDelay->delayMargin, 0.052, 5e-4);
        QVERIFY(one.lqrDelay && one.lqrDelay->stable && one.lqrDelay->gainMargin);
        ARMTUNE_COMPARE_ABS(*one.lqrDelay->gainMargin, 1.34374, 5e-6);
        ARMTUNE_COMPARE_ABS(*one.lqrDelay->phaseMargin, -34.578, 5e-4);
        ARMTUNE_COMPARE_ABS(*one.lqrDelay->phaseMarginFrequency, 3.0811, 5e-5);
        ARMTUNE_COMPARE_ABS(one.lqrDelay->sensitivityPeak, 3.9092, 5e-5);
        ARMTUNE_COMPARE_ABS(*one.lqrDelay->delayMargin, 0.135, 5e-4);
        const ControllerMargins oneAndHalf = at(1.5);
        QVERIFY(oneAndHalf.lqrDelay && oneAndHalf.lqrDelay->lowerGainMargin);
        ARMTUNE_COMPARE_ABS(*oneAndHalf.lqrDelay->gainMargin, 1.3356, 5e-5);
        ARMTUNE_COMPARE_ABS(*oneAndHalf.lqrDelay->lowerGainMargin, 0.484975, 5e-7);
        ARMTUNE_COMPARE_ABS(oneAndHalf.lqrDelay->sensitivityPeak, 3.9797, 5e-5);
        const ControllerMargins none = at(0.0);
        QVERIFY(none.lqi && none.lqi->stable && none.lqi->gainMargin && none.lqi->phaseMargin);
        ARMTUNE_COMPARE_ABS(*none.lqi->gainMargin, 1.99083, 5e-6);
        ARMTUNE_COMPARE_ABS(*none.lqi->phaseMargin, 59.450, 5e-4);
        ARMTUNE_COMPARE_ABS(*none.lqi->phaseMarginFrequency, 13.384, 5e-4);
        ARMTUNE_COMPARE_ABS(none.lqi->sensitivityPeak, 2.0093, 5e-5);
        ARMTUNE_COMPARE_ABS(*none.lqi->delayMargin, 0.0775, 5e-5);
        QVERIFY(!none.deadbeatDelay && !none.lqrDelay); // off without the switch
    }

    void lqiRemovesTheSteadyErrorOfATorqueStep() {
        DesignInput in = quiet();
        in.controllers.lqi = true;
        in.simulation.duration = 60.0;
        in.disturbances = {{5.0, 0.05, DisturbanceUnit::NewtonMetres, DisturbanceKind::TorqueStep}};
        const Design d = computeDesign(in);
        QVERIFY2(d.lqi.ok(), d.lqi.error.c_str());
        QVERIFY(spectralRadius(d.lqi.value->poles) < 1.0);
        const SimulationResult lqi = simulate(in, d, Plant::Linear, Controller::Lqi);
        const SimulationResult lqr = simulate(in, d, Plant::Linear, Controller::Lqr);
        const double lqiError = std::abs(lqi.angle.back() - in.setpoint);
        const double lqrError = std::abs(lqr.angle.back() - in.setpoint);
        QVERIFY2(lqiError < 1e-9, qPrintable(QString::number(lqiError)));
        QVERIFY2(lqrError > 1e-3, qPrintable(QString::number(lqrError))); // the LQR keeps one
    }

    void lqiOnAnExactModelIsTheLqr() {
        DesignInput in = quiet();
        in.controllers.lqi = true;
        in.simulation.limitTorque = true;
        in.simulation.maxTorque = 0.09; // the holding torque is 0.07 N m
        in.q1 = 100.0;
        in.r = 1e-4; // a fast loop: the torque saturates at first
        const Design d = computeDesign(in);
        const SimulationResult lqi = simulate(in, d, Plant::Linear, Controller::Lqi);
        const SimulationResult lqr = simulate(in, d, Plant::Linear, Controller::Lqr);
        QVERIFY(*std::max_element(lqr.torque.begin(), lqr.torque.end()) == 0.09);
        QCOMPARE(d.lqi.value->feedForward, d.lqr.value->feedForward); // what the table shows
        for (std::size_t k = 0; k < lqr.angle.size(); ++k) {
            ARMTUNE_COMPARE_ABS(lqi.angle[k], lqr.angle[k], 1e-12);
            ARMTUNE_COMPARE_ABS(lqi.torque[k], lqr.torque[k], 1e-12);
        }
    }

    void lqiRemovesTheSteadyErrorOfAWrongMass_data() {
        QTest::addColumn<double>("factor");
        QTest::newRow("-30 %") << 0.7;
        QTest::newRow("+30 %") << 1.3;
    }
    void lqiRemovesTheSteadyErrorOfAWrongMass() {
        QFETCH(double, factor);
        DesignInput in = quiet();
        in.controllers.lqi = true;
        in.simulation.duration = 100.0;
        in.realArm.sameMass = false;
        in.realArm.mass = factor * in.arm.mass;
        const Design d = computeDesign(in);
        const SimulationResult lqi = simulate(in, d, Plant::Nonlinear, Controller::Lqi);
        const SimulationResult lqr = simulate(in, d, Plant::Nonlinear, Controller::Lqr);
        const double lqiError = std::abs(lqi.angle.back() - in.setpoint);
        QVERIFY2(lqiError < 1e-9, qPrintable(QString::number(lqiError)));
        QVERIFY(std::abs(lqr.angle.back() - in.setpoint) > 1e-3);
    }

    void conditionalIntegrationPreventsWindup() {
        // A torque pulse the limited motor cannot hold against: the arm sags for 3 s while the
        // torque stays clipped at u_max; the unprotected integrator winds up meanwhile.
        DesignInput in = quiet();
        in.controllers.lqi = true;
        in.controllers.qi = 100.0;
        in.simulation.limitTorque = true;
        in.simulation.maxTorque = 0.12; // the holding torque is 0.07 N m
        in.simulation.duration = 40.0;
        in.disturbances = {
            {5.0, -0.1, DisturbanceUnit::NewtonMetres, DisturbanceKind::TorquePulse, 3.0}};
        const Design d = computeDesign(in);
        auto afterPulse = [&](const SimulationResult& r) {
            double most = -INFINITY;
            for (std::size_t k = 0; k < r.angle.size(); ++k) {
                if (r.time[k] >= 8.0) {
                    most = std::max(most, r.angle[k]);
                }
            }
            return most - in.setpoint;
        };
        for (Plant p : kPlants) {
            in.controllers.antiWindup = AntiWindup::Conditional;
            const SimulationResult held = simulate(in, d, p, Controller::Lqi);
            in.controllers.antiWindup = AntiWindup::Off;
            const SimulationResult wound = simulate(in, d, p, Controller::Lqi);
            const double with = afterPulse(held), without = afterPulse(wound);
            QVERIFY2(without > 2.0 * with,
                     qPrintable(QString("%1: overshoot after the pulse %2 rad with conditional "
                                        "integration, %3 rad without")
                                    .arg(toString(p))
                                    .arg(with)
                                    .arg(without)));
            QCOMPARE(held.status, SimulationStatus::Completed);
            QVERIFY(std::abs(held.angle.back() - in.setpoint) < 1e-6);
        }
    }

    void minTimeReachesTheSetpointInItsSamplesThenHolds() {
        DesignInput in = minTimeUnderALimit();
        const Design d = computeDesign(in);
        QVERIFY2(d.minTime.ok(), d.minTime.error.c_str());
        const int N = d.minTime.value->plan.samples;
        QVERIFY(N > 2);
        const SimulationResult r = simulate(in, d, Plant::Linear, Controller::MinTime);
        QCOMPARE(r.status, SimulationStatus::Completed);
        for (double u : r.torque) {
            QVERIFY(std::abs(u) <= 0.15);
        }
        // The torques of the plan, re-solved at each sample from where the arm is.
        for (int k = 0; k < N; ++k) {
            ARMTUNE_COMPARE_ABS(r.torque[k], d.minTime.value->plan.torque[k], 1e-7);
        }
        const auto [angle, velocity] = offTarget(r, in.setpoint, static_cast<std::size_t>(N));
        QVERIFY2(angle < 1e-9 && velocity < 1e-9, qPrintable(QString::number(angle)));
        QVERIFY(offTarget(r, in.setpoint, static_cast<std::size_t>(N - 1)).first > 1e-6);
        // The deadbeat's two samples need more torque than the limit gives.
        in.simulation.limitTorque = false;
        const SimulationResult free = simulate(in, d, Plant::Linear, Controller::Deadbeat);
        QVERIFY(std::abs(free.torque[0]) > 0.15);
    }

    void minTimeCorrectsADisturbanceOnTheWay() {
        DesignInput in = minTimeUnderALimit();
        in.disturbances = {{0.2, 0.05, DisturbanceUnit::Radians}}; // during the move
        const Design d = computeDesign(in);
        const int N = d.minTime.value->plan.samples;
        const SimulationResult r = simulate(in, d, Plant::Linear, Controller::MinTime);
        // Reached at rest all the same, a sample or two later at most, and held.
        const auto [angle, velocity] = offTarget(r, in.setpoint, static_cast<std::size_t>(N + 2));
        QVERIFY2(angle < 1e-9 && velocity < 1e-9, qPrintable(QString::number(angle)));
        // On the nonlinear arm the LQR finishes what the linear plan leaves.
        const SimulationResult arm = simulate(in, d, Plant::Nonlinear, Controller::MinTime);
        QVERIFY(std::abs(arm.angle.back() - in.setpoint) < 1e-6);
    }

    void minTimeReplansThenHandsOverToTheLqr() {
        // A joint that never moves (a mismatch no model knows): each sample the remaining
        // horizon is infeasible from x0, so the law searches the least N again (N itself, from
        // the broken horizon up), at most kMinTimeReplans times; then the LQR holds.
        DesignInput in = minTimeUnderALimit();
        const Design d = computeDesign(in);
        QVERIFY2(d.minTime.ok(), d.minTime.error.c_str());
        const MinTimeDesign& m = *d.minTime.value;
        const ControlLaw law = controlLaw(in, d, Controller::MinTime);
        const Eigen::Vector2d x0(in.simulation.initialAngle, 0.0);
        LawState s;
        law.start(s, m.plan.torque.front(), x0);
        std::vector<int> replans;
        for (std::size_t k = 0; k < 12; ++k) {
            const double u = law.torque(k, x0, s);
            QVERIFY(std::abs(u) <= 0.15 || s.remaining == 0);
            if (s.remaining > 0) {
                QCOMPARE(s.remaining, m.plan.samples); // searched again: the same least N
            }
            law.update(s, x0, u, std::clamp(u, -0.15, 0.15));
            replans.push_back(s.replans);
        }
        QCOMPARE(s.replans, kMinTimeReplans);
        QCOMPARE(s.remaining, 0);
        QCOMPARE(replans.front(), 0); // the design's plan from x0 first
        QCOMPARE(replans.back(), kMinTimeReplans);
        QCOMPARE(law.torque(12, x0, s), m.hold.feedForward - m.hold.K.dot(x0)); // the LQR's
    }

    void minTimeNeedsTheTorqueLimit() {
        DesignInput in = quiet();
        in.controllers.minTime = true;
        const Design d = computeDesign(in);
        QVERIFY(!d.minTime.ok());
        QVERIFY2(d.minTime.error.find("--umax") != std::string::npos, d.minTime.error.c_str());
    }

    void scheduleWithoutAMoveIsTheLqr() {
        DesignInput in = presetInput(Preset::Paper); // with the paper's output jumps
        in.controllers.scheduled = true;
        in.simulation.initialAngle = in.setpoint;
        const Design d = computeDesign(in);
        QVERIFY2(d.scheduled.ok(), d.scheduled.error.c_str());
        for (Plant p : kPlants) {
            const SimulationResult s = simulate(in, d, p, Controller::Scheduled);
            const SimulationResult l = simulate(in, d, p, Controller::Lqr);
            QVERIFY(s.angle == l.angle);
            QVERIFY(s.velocity == l.velocity);
            QVERIFY(s.torque == l.torque);
        }
    }

    void scheduleInterpolatesBetweenItsPoints() {
        DesignInput in = quiet();
        in.controllers.scheduled = true;
        in.controllers.schedulePoints = 5;
        in.setpoint = 1.5;
        const Design d = computeDesign(in);
        const GainSchedule& s = *d.scheduled.value;
        QCOMPARE(s.angles.size(), std::size_t(5));
        QCOMPARE(s.angles.front(), 0.0);
        QCOMPARE(s.angles.back(), 1.5);
        // At the last point the schedule is the LQR linearized at the setpoint.
        Eigen::RowVector2d K;
        double uff = 0.0;
        s.at(1.5, K, uff);
        QCOMPARE(K(0), d.lqr.value->K(0));
        QCOMPARE(uff, d.lqr.value->feedForward);
        s.at(0.5 * (s.angles[1] + s.angles[2]), K, uff);
        ARMTUNE_COMPARE_REL(K(0), 0.5 * (s.gains[1](0) + s.gains[2](0)), 1e-14);
        s.at(-1.0, K, uff); // beyond the start: the first point's
        QCOMPARE(K(0), s.gains[0](0));
    }
};

QTEST_APPLESS_MAIN(TestControllers)
#include "test_controllers.moc"
