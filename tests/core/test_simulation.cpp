// Responses: exactness of the linear plant, the uncontrolled arm oscillating without decay,
// disturbances at the configured instants, RK4 against the linear model for small motions,
// torque limit, finite horizon ending, divergence stopping cleanly (also between samples), and
// the lanes: responses integrated together equal each alone, and the lane kernel is RK4.

#include "compare.h"

#include "design.h"
#include "evaluation.h"
#include "lane_integrator.h"
#include "simulation.h"

#include <QTest>

#include <algorithm>
#include <atomic>
#include <cmath>

using namespace armtune;

class TestSimulation : public QObject {
    Q_OBJECT
private slots:
    void sampleGridAndSizes();
    void aCancelScopeStopsTheSimulation();
    void uncontrolledOscillatesWithoutDecay();
    void linearFineTraceIsExact();
    void disturbancesAtConfiguredInstants();
    void nonlinearMatchesLinearForSmallMotion();
    void nonlinearRk4Converges();
    void realArmHoldingTorqueSettlesOnTarget();
    void offTargetIsSaid();
    void messagesUseTheWindowsWords();
    void torqueLimitClips();
    void torqueLimitThatCannotHoldIsSaid();
    void finiteHorizonEnds();
    void divergenceStopsCleanly();
    void parsesNames();
    void reusesBuffers();
    void togetherEqualsAlone_data();
    void togetherEqualsAlone();
    void laneKernelIsClassicalRk4_data();
    void laneKernelIsClassicalRk4();
    void cleanup() { useLaneKernel(laneKernels().front()); }
    void divergenceBetweenSamplesStops();
};

void TestSimulation::sampleGridAndSizes() {
    const DesignInput in = presetInput(Preset::Paper);
    const Design d = computeDesign(in);
    const SimulationResult r = simulate(in, d, Plant::Nonlinear, Controller::Lqr);
    const std::size_t n = 90; // 9 s at T = 0.1 s
    QCOMPARE(r.time.size(), n + 1);
    QCOMPARE(r.angle.size(), n + 1);
    QCOMPARE(r.torque.size(), n + 1);
    ARMTUNE_COMPARE_ABS(r.time.back(), 9.0, 1e-12);
    // Every RK4 step, plus one repeated time per disturbance.
    QCOMPARE(r.fineTime.size(), n * 10 + 1 + in.disturbances.size());
    QVERIFY(std::is_sorted(r.fineTime.begin(), r.fineTime.end()));
    // The fine trace passes through the samples.
    for (std::size_t k = 0; k <= n; k += 7) {
        const auto it = std::find(r.fineTime.begin(), r.fineTime.end(), r.time[k]);
        QVERIFY(it != r.fineTime.end());
    }
    QCOMPARE(r.status, SimulationStatus::Completed);
    QVERIFY(r.message.empty());
}

void TestSimulation::uncontrolledOscillatesWithoutDecay() {
    // A step torque u = u_ss on the linear model linearized at the setpoint: from rest at 0,
    // theta(t) = theta_r (1 - cos(w t)) between 0 and 2 theta_r, forever (docs/method.md section
    // 5).
    DesignInput in = presetInput(Preset::Paper);
    in.disturbances.clear();
    in.simulation.duration = 20.0;
    const Design d = computeDesign(in);
    const SimulationResult r = simulate(in, d, Plant::Linear, Controller::None);
    const double w = std::sqrt(d.model.C1);
    for (std::size_t k = 0; k < r.time.size(); ++k) {
        ARMTUNE_COMPARE_ABS(r.angle[k], 0.5 * (1.0 - std::cos(w * r.time[k])), 1e-12);
        ARMTUNE_COMPARE_ABS(r.velocity[k], 0.5 * w * std::sin(w * r.time[k]), 1e-11);
        ARMTUNE_COMPARE_ABS(r.torque[k], d.holdingTorque, 0.0);
    }
}

void TestSimulation::linearFineTraceIsExact() {
    // Between samples the linear model's trace is the exact ZOH solution: for the uncontrolled
    // arm from rest, theta(t) = theta_r (1 - cos(w t)) at every substep too.
    DesignInput in = presetInput(Preset::Paper);
    in.disturbances.clear();
    in.simulation.duration = 3.0;
    const Design d = computeDesign(in);
    const SimulationResult r = simulate(in, d, Plant::Linear, Controller::None);
    QCOMPARE(r.fineTime.size(), std::size_t(30 * 10 + 1));
    const double w = std::sqrt(d.model.C1);
    for (std::size_t i = 0; i < r.fineTime.size(); ++i) {
        ARMTUNE_COMPARE_ABS(r.fineAngle[i], 0.5 * (1.0 - std::cos(w * r.fineTime[i])), 1e-12);
    }
    // The samples in the fine trace are the samples.
    for (std::size_t k = 0; k < r.time.size(); ++k) {
        ARMTUNE_COMPARE_ABS(r.fineAngle[k * 10], r.angle[k], 0.0);
    }
}

void TestSimulation::disturbancesAtConfiguredInstants() {
    DesignInput in = presetInput(Preset::Paper);
    in.disturbances = {{3.0, 0.1, DisturbanceUnit::FractionOfSetpoint},
                       {6.04, 0.02, DisturbanceUnit::Radians}};
    const Design d = computeDesign(in);
    for (Plant plant : {Plant::Linear, Plant::Nonlinear}) {
        const SimulationResult r = simulate(in, d, plant, Controller::Deadbeat);
        QCOMPARE(r.disturbanceSamples, (std::vector<std::size_t>{30, 61}));
        // The deadbeat has settled at 0.5 before each jump; the jump is seen at the sample.
        ARMTUNE_COMPARE_ABS(r.angle[29], 0.5, plant == Plant::Linear ? 1e-12 : 1e-9);
        ARMTUNE_COMPARE_ABS(r.angle[30] - r.angle[29], 0.05, plant == Plant::Linear ? 1e-12 : 1e-9);
        ARMTUNE_COMPARE_ABS(r.angle[61] - r.angle[60], 0.02, plant == Plant::Linear ? 1e-12 : 1e-9);
        // And removed again two samples later on the linear model.
        if (plant == Plant::Linear) {
            ARMTUNE_COMPARE_ABS(r.angle[32], 0.5, 1e-12);
            ARMTUNE_COMPARE_ABS(r.angle[63], 0.5, 1e-12);
        }
    }
}

void TestSimulation::nonlinearMatchesLinearForSmallMotion() {
    // Starting 1 mrad from the setpoint the arm stays in the linear range: the two plants agree
    // to second order in the deviation (about 1e-6 rad here).
    DesignInput in = presetInput(Preset::Paper);
    in.disturbances.clear();
    in.simulation.initialAngle = 0.499;
    in.simulation.duration = 3.0;
    const Design d = computeDesign(in);
    const SimulationResult lin = simulate(in, d, Plant::Linear, Controller::Lqr);
    const SimulationResult non = simulate(in, d, Plant::Nonlinear, Controller::Lqr);
    double worst = 0.0;
    for (std::size_t k = 0; k < lin.angle.size(); ++k) {
        worst = std::max(worst, std::abs(lin.angle[k] - non.angle[k]));
    }
    ARMTUNE_VERIFY_BELOW(worst, 1e-6);
    QVERIFY(worst > 0.0); // they are different plants
}

void TestSimulation::nonlinearRk4Converges() {
    // Halving the RK4 step shrinks the error ~16x (fourth order): compare 5, 10, 20 substeps.
    DesignInput in = presetInput(Preset::Paper);
    in.disturbances.clear();
    in.simulation.duration = 2.0;
    const Design d = computeDesign(in);
    auto endAngle = [&](int substeps) {
        DesignInput x = in;
        x.simulation.substeps = substeps;
        return simulate(x, d, Plant::Nonlinear, Controller::None).angle.back();
    };
    const double a5 = endAngle(5), a10 = endAngle(10), a20 = endAngle(20), a80 = endAngle(80);
    const double e10 = std::abs(a10 - a80), e20 = std::abs(a20 - a80), e5 = std::abs(a5 - a80);
    QVERIFY2(e5 / e10 > 10.0 && e10 / e20 > 10.0,
             qPrintable(QStringLiteral("%1 %2 %3").arg(e5).arg(e10).arg(e20)));
}

void TestSimulation::realArmHoldingTorqueSettlesOnTarget() {
    // Linearized at 0 but tracking 0.5 rad: with the linear model's holding torque the real arm
    // settles off target, with the real arm's it settles on it (docs/method.md section 3).
    DesignInput in = presetInput(Preset::PaperTheta0Zero);
    in.disturbances.clear();
    in.simulation.duration = 20.0;
    Design d = computeDesign(in);
    const double offLinear = simulate(in, d, Plant::Nonlinear, Controller::Lqr).angle.back() - 0.5;
    in.holdingTorque = HoldingTorque::RealArm;
    d = computeDesign(in);
    ARMTUNE_COMPARE_ABS(d.holdingTorque, 0.5 * std::sin(0.5) * 0.3, 1e-15);
    const double offReal = simulate(in, d, Plant::Nonlinear, Controller::Lqr).angle.back() - 0.5;
    QVERIFY2(std::abs(offLinear) > 1e-3, qPrintable(QString::number(offLinear)));
    ARMTUNE_VERIFY_BELOW(std::abs(offReal), 1e-9);
}

void TestSimulation::offTargetIsSaid() {
    // Issue 19.24: linearized at theta_0 = 0 for a 0.5 rad target, the linear model's holding
    // torque leaves the real arm off target (the LQR at 0.583 rad): a design warning says
    // where each controller settles and what to do. Linearized at the setpoint, or with the
    // real arm's holding torque, it settles on target and nothing is said.
    DesignInput in = presetInput(Preset::PaperTheta0Zero);
    Evaluation e = evaluate(in);
    const std::string w = e.offTargetWarning();
    QVERIFY2(w.find("the nonlinear arm settles off target (") == 0, w.c_str());
    QVERIFY2(w.find("(Time-optimal (deadbeat) at 0.51 rad; LQR at 0.583 rad; LQR, finite "
                    "horizon at 0.584 rad; for theta_r = 0.5 rad)") != std::string::npos,
             w.c_str());
    QVERIFY2(w.find("linearized at theta_0 = 0 rad") != std::string::npos, w.c_str());
    QVERIFY2(w.find("holding torque of the real arm") != std::string::npos, w.c_str());
    const std::vector<std::string> all = e.warnings();
    QVERIFY(std::find(all.begin(), all.end(), w) != all.end());
    const double lqrEnd = e.response(Controller::Lqr, Plant::Nonlinear).result.value->angle.back();
    ARMTUNE_COMPARE_ABS(lqrEnd, 0.583, 5e-4); // what the warning says, to its digits
    in.holdingTorque = HoldingTorque::RealArm;
    QCOMPARE(evaluate(in).offTargetWarning(), std::string());
    in.holdingTorque = HoldingTorque::LinearModel;
    in.linearization = Linearization::AtSetpoint;
    QCOMPARE(evaluate(in).offTargetWarning(), std::string());
    QVERIFY(evaluate(presetInput(Preset::Paper)).warnings().empty());
}

void TestSimulation::messagesUseTheWindowsWords() {
    // Issue 19.20: the warnings name the controllers and plants as the window does, never by
    // core's names ("none", "lqr-finite", "plant").
    DesignInput in = presetInput(Preset::Paper);
    in.setpoint = 3.0;
    in.simulation.duration = 100.0;
    in.disturbances.clear();
    in.simulation.initialAngle = 2.9;
    const Design d = computeDesign(in);
    const std::string m = simulate(in, d, Plant::Linear, Controller::None).message;
    QVERIFY2(m.find("Uncontrolled, on the linear model: the response diverged at t = ") == 0,
             m.c_str());
    QCOMPARE(std::string(controllerWords(Controller::LqrFinite)),
             std::string("LQR, finite horizon"));
    QCOMPARE(std::string(plantWords(Plant::Nonlinear)), std::string("nonlinear arm"));
    DesignInput singular = presetInput(Preset::Paper);
    singular.period = 0.4788355371;
    const std::string u = controllerUnavailable(computeDesign(singular), Controller::Deadbeat);
    QVERIFY2(u.find("Time-optimal (deadbeat) is not available: the sampling period T = ") == 0,
             u.c_str());
}

void TestSimulation::torqueLimitClips() {
    DesignInput in = presetInput(Preset::Paper);
    in.simulation.limitTorque = true;
    in.simulation.maxTorque = 0.1; // the deadbeat wants 0.1646 N m at t = 0
    const Design d = computeDesign(in);
    const SimulationResult r = simulate(in, d, Plant::Linear, Controller::Deadbeat);
    double peak = 0.0;
    for (double u : r.torque) {
        peak = std::max(peak, std::abs(u));
    }
    ARMTUNE_COMPARE_ABS(peak, 0.1, 0.0);
    ARMTUNE_COMPARE_ABS(r.torque[0], 0.1, 0.0);
    QVERIFY(std::abs(r.angle[2] - 0.5) > 1e-3); // no longer deadbeat
}

void TestSimulation::torqueLimitThatCannotHoldIsSaid() {
    // Holding the arm at 0.5 rad takes (1/2) m g l sin(0.5) = 0.0719 N m; a limit of 0.05 N m
    // cannot: the clipped arm falls back, and the evaluation says why in words. At 0.1 N m it
    // can, and nothing is said.
    DesignInput in = presetInput(Preset::Paper);
    in.simulation.limitTorque = true;
    in.simulation.maxTorque = 0.05;
    Evaluation e = evaluate(in);
    const std::vector<std::string> w = e.warnings();
    QVERIFY(std::any_of(w.begin(), w.end(), [](const std::string& s) {
        return s.find("torque limit: u_max = 0.05 N m is below the 0.0719") != std::string::npos &&
               s.find("no controller can hold it") != std::string::npos;
    }));
    const SimulationResult& r = *e.response(Controller::Lqr, Plant::Nonlinear).result.value;
    QVERIFY(std::abs(r.angle.back() - 0.5) > 0.1); // it does not get there
    in.simulation.maxTorque = 0.1;
    e = evaluate(in);
    QVERIFY(e.diagnostics.warnings.empty());
}

void TestSimulation::finiteHorizonEnds() {
    DesignInput in = presetInput(Preset::Paper);
    in.horizon = 10;
    in.disturbances.clear();
    const Design d = computeDesign(in);
    const SimulationResult r = simulate(in, d, Plant::Linear, Controller::LqrFinite);
    const FiniteHorizonLqr& f = *d.finiteLqr.value;
    for (std::size_t k = 0; k < 10; ++k) {
        const double expected =
            f.feedForward[k] - f.gains[k].dot(Eigen::Vector2d(r.angle[k], r.velocity[k]));
        ARMTUNE_COMPARE_ABS(r.torque[k], expected, 1e-15);
    }
    for (std::size_t k = 10; k < r.torque.size(); ++k) {
        ARMTUNE_COMPARE_ABS(r.torque[k], d.holdingTorque, 0.0);
    }
}

void TestSimulation::divergenceStopsCleanly() {
    // Above horizontal with no control the linear model grows like e^{s t}: it is stopped when
    // it leaves the envelope, with a message, and every stored value is finite.
    DesignInput in = presetInput(Preset::Paper);
    in.setpoint = 3.0;
    in.simulation.duration = 100.0;
    in.disturbances.clear();
    in.simulation.initialAngle = 2.9;
    const Design d = computeDesign(in);
    const SimulationResult r = simulate(in, d, Plant::Linear, Controller::None);
    QCOMPARE(r.status, SimulationStatus::Diverged);
    QVERIFY(r.time.size() < 1001);
    QVERIFY(QString::fromStdString(r.message).contains("diverged at t = "));
    for (std::size_t k = 0; k < r.angle.size(); ++k) {
        QVERIFY(std::isfinite(r.angle[k]) && std::isfinite(r.velocity[k]) &&
                std::isfinite(r.torque[k]));
    }
    // The nonlinear arm just swings (a pendulum): bounded, completed.
    const SimulationResult swing = simulate(in, d, Plant::Nonlinear, Controller::None);
    QCOMPARE(swing.status, SimulationStatus::Completed);
}

void TestSimulation::parsesNames() {
    QCOMPARE(parsePlant("nonlinear"), Plant::Nonlinear);
    QCOMPARE(parseController("lqr-finite"), Controller::LqrFinite);
    QCOMPARE(std::string(toString(Controller::Deadbeat)), std::string("deadbeat"));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, parsePlant("linearish"));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, parseController("pid"));
}

void TestSimulation::reusesBuffers() {
    // Simulating into a used result keeps its arrays: no allocation on a recompute of the
    // same size, and the same values as a fresh simulation.
    DesignInput in = presetInput(Preset::Paper);
    const Design d = computeDesign(in);
    SimulationResult r;
    SimulationScratch scratch;
    simulate(in, d, Plant::Nonlinear, Controller::Lqr, r, scratch);
    const double* fine = r.fineAngle.data();
    const double* samples = r.angle.data();
    in.simulation.initialAngle = 0.1;
    simulate(in, d, Plant::Nonlinear, Controller::Lqr, r, scratch);
    QCOMPARE(r.fineAngle.data(), fine);
    QCOMPARE(r.angle.data(), samples);
    const SimulationResult fresh = simulate(in, d, Plant::Nonlinear, Controller::Lqr);
    QCOMPARE(r.angle, fresh.angle);
    QCOMPARE(r.fineTime, fresh.fineTime);
    QCOMPARE(r.disturbanceSamples, fresh.disturbanceSamples);
}

// Every kernel this CPU has (AVX2, SSE4, scalar) is checked, not just the fastest.
static void kernelRows() {
    QTest::addColumn<QString>("kernel");
    for (const std::string& k : laneKernels()) {
        QTest::newRow(k.c_str()) << QString::fromStdString(k);
    }
}

void TestSimulation::togetherEqualsAlone_data() { kernelRows(); }

void TestSimulation::laneKernelIsClassicalRk4_data() { kernelRows(); }

void TestSimulation::togetherEqualsAlone() {
    QFETCH(QString, kernel);
    QVERIFY(useLaneKernel(kernel.toStdString()));
    // The four controllers integrated together in lanes give, bit for bit, what each gives
    // alone, also when one lane stops early: above horizontal the uncontrolled linear model
    // diverges while the controllers hold. So do eight responses, whose second group of four
    // lanes is integrated side by side with the first (kSimulationLanes).
    static_assert(kSimulationLanes == 8, "the eight lanes below");
    for (bool above : {false, true}) {
        DesignInput in = presetInput(Preset::Paper);
        if (above) {
            in.setpoint = 3.0;
            in.simulation.initialAngle = 2.9;
            in.simulation.duration = 40.0;
        }
        const Design d = computeDesign(in);
        const Controller cs[] = {Controller::None,      Controller::Deadbeat, Controller::Lqr,
                                 Controller::LqrFinite, Controller::Lqr,      Controller::None,
                                 Controller::Deadbeat,  Controller::LqrFinite};
        for (const auto& [p, count] : {std::pair{Plant::Linear, 4}, std::pair{Plant::Nonlinear, 4},
                                       std::pair{Plant::Nonlinear, 8}}) {
            SimulationResult r[8];
            SimulationResult* out[8];
            for (int i = 0; i < 8; ++i) {
                out[i] = &r[i];
            }
            SimulationScratch scratch;
            simulateTogether(in, d, p, cs, out, static_cast<std::size_t>(count), scratch);
            for (int i = 0; i < count; ++i) {
                const SimulationResult alone = simulate(in, d, p, cs[i]);
                QCOMPARE(r[i].angle, alone.angle);
                QCOMPARE(r[i].fineAngle, alone.fineAngle);
                QCOMPARE(r[i].fineVelocity, alone.fineVelocity);
                QCOMPARE(r[i].fineTime, alone.fineTime);
                QCOMPARE(r[i].torque, alone.torque);
                QCOMPARE(r[i].status, alone.status);
                QCOMPARE(r[i].message, alone.message);
            }
            if (above && p == Plant::Linear) {
                QCOMPARE(r[0].status, SimulationStatus::Diverged);
                QCOMPARE(r[2].status, SimulationStatus::Completed);
            }
        }
    }
}

void TestSimulation::laneKernelIsClassicalRk4() {
    // The lane kernel rearranges RK4 (see integrateLanes); it must be the textbook method:
    // here against k1 ... k4 written out with std::sin, over 3 s of the uncontrolled arm
    // (900 steps of a lightly damped swing) and of the LQR.
    QFETCH(QString, kernel);
    QVERIFY(useLaneKernel(kernel.toStdString()));
    QCOMPARE(QString(laneKernel()), kernel);
    DesignInput in = presetInput(Preset::Paper);
    in.arm.damping = 0.01;
    in.simulation.duration = 3.0;
    in.disturbances.clear();
    const Design d = computeDesign(in);
    for (Controller c : {Controller::None, Controller::Lqr}) {
        const SimulationResult r = simulate(in, d, Plant::Nonlinear, c);
        const int substeps = in.simulation.substeps;
        const double h = in.period / substeps;
        double theta = in.simulation.initialAngle, omega = in.simulation.initialVelocity;
        double worst = 0.0;
        for (std::size_t k = 0; k + 1 < r.time.size(); ++k) {
            const double u = r.torque[k]; // the law itself is checked elsewhere
            auto f = [&](double th, double om) { return armAcceleration(in.arm, th, om, u); };
            for (int s = 0; s < substeps; ++s) {
                const double k1t = omega, k1w = f(theta, omega);
                const double k2t = omega + h / 2 * k1w, k2w = f(theta + h / 2 * k1t, k2t);
                const double k3t = omega + h / 2 * k2w, k3w = f(theta + h / 2 * k2t, k3t);
                const double k4t = omega + h * k3w, k4w = f(theta + h * k3t, k4t);
                theta += h / 6 * (k1t + 2 * k2t + 2 * k3t + k4t);
                omega += h / 6 * (k1w + 2 * k2w + 2 * k3w + k4w);
            }
            worst = std::max({worst, std::abs(theta - r.angle[k + 1]),
                              std::abs(omega - r.velocity[k + 1]) * in.period});
            theta = r.angle[k + 1]; // restart from the kernel's sample, as the law does
            omega = r.velocity[k + 1];
        }
        ARMTUNE_VERIFY_BELOW(worst, 1e-14);
    }
}

void TestSimulation::divergenceBetweenSamplesStops() {
    // A short arm (a = 3 g / 2 l = 1471 1/s^2) sampled at 2 s with one RK4 step a sample: the
    // step is far outside RK4's stability region and the state overflows within a sample. The
    // response stops at the first state out of bounds, and nothing out of bounds or infinite
    // is stored.
    DesignInput in = presetInput(Preset::Paper);
    in.arm.length = 0.01;
    in.period = 2.0;
    in.simulation.substeps = 1;
    in.simulation.duration = 200.0;
    in.disturbances.clear();
    const Design d = computeDesign(in);
    const SimulationResult r = simulate(in, d, Plant::Nonlinear, Controller::None);
    QCOMPARE(r.status, SimulationStatus::Diverged);
    QVERIFY(QString::fromStdString(r.message).contains("stopped there"));
    QVERIFY(r.time.size() < 101);
    for (const std::vector<double>* v : {&r.angle, &r.fineAngle}) {
        for (double x : *v) {
            QVERIFY(std::abs(x) <= kDivergedAngle);
        }
    }
    for (const std::vector<double>* v : {&r.velocity, &r.fineVelocity, &r.torque}) {
        for (double x : *v) {
            QVERIFY(std::isfinite(x));
        }
    }
    QCOMPARE(r.fineTime.size(), r.fineAngle.size());
    QCOMPARE(r.fineTime.size(), r.fineVelocity.size());
}

QTEST_APPLESS_MAIN(TestSimulation)
// Issue 17: a simulation under a SimulationCancelScope whose flag is raised stops at its next
// poll with SimulationCancelled; with the flag down, and outside any scope, it runs to the
// end, bit for bit the same.
void TestSimulation::aCancelScopeStopsTheSimulation() {
    DesignInput in = presetInput(Preset::Paper);
    in.simulation.duration = 500.0; // 5000 samples: two polls after the first
    const Design design = computeDesign(in);
    const SimulationResult plain = simulate(in, design, Plant::Nonlinear, Controller::Lqr);
    QCOMPARE(plain.angle.size(), std::size_t(5001));
    std::atomic<bool> stop{false};
    {
        const SimulationCancelScope scope(&stop);
        const SimulationResult down = simulate(in, design, Plant::Nonlinear, Controller::Lqr);
        QCOMPARE(down.angle, plain.angle);
        QCOMPARE(down.torque, plain.torque);
        stop = true;
        bool stopped = false;
        try {
            (void)simulate(in, design, Plant::Nonlinear, Controller::Lqr);
        } catch (const SimulationCancelled& e) {
            stopped = QString(e.what()).contains("stopped");
        }
        QVERIFY(stopped);
        QVERIFY_THROWS_EXCEPTION(SimulationCancelled, (void)evaluate(in)); // every response
        {
            const SimulationCancelScope inner(nullptr); // nested: none polled inside
            QCOMPARE(simulate(in, design, Plant::Nonlinear, Controller::Lqr).angle, plain.angle);
        }
        QVERIFY_THROWS_EXCEPTION(SimulationCancelled,
                                 (void)simulate(in, design, Plant::Nonlinear, Controller::Lqr));
    }
    QCOMPARE(simulate(in, design, Plant::Nonlinear, Controller::Lqr).angle, plain.angle);
}

#include "test_simulation.moc"
