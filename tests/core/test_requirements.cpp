// Requirements (docs/method.md section 12): the text form, each figure measured on the paper's
// example (the margins of section 8.3), the mismatch box and a robust requirement that one
// corner breaks, the design file, the tuner and the explorer's Pareto front.

#include "design.h"
#include "design_file.h"
#include "evaluation.h"
#include "explorer.h"
#include "requirement.h"
#include "requirements_check.h"
#include "robustness.h"
#include "sweep.h"
#include "tuner.h"
#include "validation.h"

#include <QTest>

#include <cmath>
#include <limits>
#include <set>

using namespace armtune;

namespace {

Requirement req(const char* text) { return parseRequirement(text); }

/// The verdict of one requirement on controller c of `in`.
RequirementResult checkOne(const DesignInput& in, const char* text, Controller c = Controller::Lqr,
                           Plant plant = Plant::Nonlinear) {
    const Design design = computeDesign(in);
    const std::vector<RequirementResult> r = checkRequirements(in, design, c, plant, {req(text)});
    return r.at(0);
}

bool dominates(const ExplorePoint& a, const ExplorePoint& b) {
    return *a.settlingTime <= *b.settlingTime && a.peakTorque <= b.peakTorque &&
           (*a.settlingTime < *b.settlingTime || a.peakTorque < b.peakTorque);
}

} // namespace

class TestRequirements : public QObject {
    Q_OBJECT
private slots:
    void textForm();
    void textErrorsNameTheValidOnes();
    void marginsAreSection8();
    void responseFigures();
    void boxPointsAreTheGrid();
    void robustFailsWhereOneCornerFails();
    void robustAgreesWithTheMismatchMap();
    void designFileKeepsRequirements();
    void tuneMeetsWhatThePaperMisses();
    void tuneInfeasibleGivesTheClosest();
    void designsTogetherAreEachAlone();
    void paretoFrontByBruteForce();
    void paretoTies();
};

void TestRequirements::textForm() {
    for (const char* text :
         {"settling<=0.8", "rise<=0.3", "overshoot<=5", "steady-error<=0.001", "peak-torque<=0.2",
          "recovery<=1.5", "gain-margin>=2", "phase-margin>=45", "delay-margin>=0.5T",
          "delay-margin>=0.02", "sensitivity-peak<=2", "robust:settling<=0.8",
          "robust:delay-margin>=0.5T"}) {
        const Requirement r = parseRequirement(text);
        QCOMPARE(QString::fromStdString(requirementExpression(r)), QString(text));
    }
    const Requirement d = req("robust:delay-margin>=0.5T");
    QVERIFY(d.robust && d.inSamples);
    QCOMPARE(d.kind, RequirementKind::DelayMargin);
    QCOMPARE(d.bound, 0.5);
    QCOMPARE(QString(requirementUnit(d)), QString("T"));
    QCOMPARE(req("steady-error<=1e-3").bound, 1e-3);
    // Found by fuzz_requirements: the text form kept 10 digits, so it read back as another
    // bound; it is exact now.
    const Requirement fine = req("settling<=0.12345678912345");
    QCOMPARE(QString::fromStdString(requirementExpression(fine)),
             QString("settling<=0.12345678912345"));
    QVERIFY(parseRequirement(requirementExpression(fine)) == fine);
    QVERIFY(!isUpperBound(RequirementKind::PhaseMargin));
    QVERIFY(isUpperBound(RequirementKind::SensitivityPeak));
}

void TestRequirements::textErrorsNameTheValidOnes() {
    auto message = [](const char* text) -> QString {
        try {
            parseRequirement(text);
        } catch (const std::invalid_argument& e) {
            return QString::fromStdString(e.what());
        }
        return {};
    };
    QVERIFY(message("setling<=1").contains("valid: settling, rise, overshoot"));
    QVERIFY(message("settling>=1").contains("settling takes <="));
    QVERIFY(message("phase-margin<=45").contains("phase-margin takes >="));
    QVERIFY(message("settling<=-1").contains("(0, 10000] s"));
    QVERIFY(message("gain-margin>=0.5").contains("[1, 1000000]"));
    QVERIFY(message("settling<=0.5T").contains("not a number"));
    QVERIFY(message("settling<=").contains("not a number"));
    QVERIFY(message("settling").contains("[robust:]KIND<=BOUND"));
    QVERIFY(message("robust:").contains("[robust:]KIND<=BOUND"));
    QVERIFY(message("settling<=nan").contains("must be in"));
}

void TestRequirements::marginsAreSection8() {
    // docs/method.md section 8.3: the paper's LQR, no delay.
    const DesignInput paper;
    const RequirementResult gm = checkOne(paper, "gain-margin>=1.8");
    QVERIFY(gm.pass);
    QVERIFY(std::abs(*gm.measure.value - 1.829215471) < 1e-8);
    QVERIFY(!checkOne(paper, "gain-margin>=1.83").pass);
    const RequirementResult pm = checkOne(paper, "phase-margin>=45");
    QVERIFY(!pm.pass);
    QVERIFY(std::abs(*pm.measure.value - -56.09451204) < 1e-7);
    const RequirementResult dm = checkOne(paper, "delay-margin>=0.5T");
    QVERIFY(dm.pass);
    QVERIFY(std::abs(*dm.measure.value - 0.8031745219) < 1e-9);
    const RequirementResult dms = checkOne(paper, "delay-margin>=0.081");
    QVERIFY(!dms.pass);
    QVERIFY(std::abs(*dms.measure.value - 0.08031745219) < 1e-10);
    QVERIFY(std::abs(dms.violation - (0.081 - 0.08031745219) / 0.081) < 1e-9);
    const RequirementResult ms = checkOne(paper, "sensitivity-peak<=2.21");
    QVERIFY(ms.pass);
    QVERIFY(std::abs(*ms.measure.value - 2.205959169) < 1e-8);
    const RequirementResult db = checkOne(paper, "sensitivity-peak<=2", Controller::Deadbeat);
    QVERIFY(!db.pass);
    QVERIFY(std::abs(*db.measure.value - 3.584766800) < 1e-8);
    // The finite-horizon LQR's gain changes with k: no loop to break, so no margin passes.
    const RequirementResult finite = checkOne(paper, "gain-margin>=1", Controller::LqrFinite);
    QVERIFY(!finite.pass);
    QVERIFY(!finite.measure.value);
    QCOMPARE(finite.violation, kMissingViolation);
}

void TestRequirements::responseFigures() {
    // The same figures as the Evaluation's metrics of the nonlinear LQR response.
    const DesignInput paper;
    const Evaluation e = evaluate(paper);
    const ResponseMetrics& m = e.response(Controller::Lqr, Plant::Nonlinear).metrics;
    const RequirementResult s = checkOne(paper, "settling<=0.8");
    QVERIFY(!s.pass);
    QCOMPARE(*s.measure.value, *m.settlingTime);
    QCOMPARE(*m.settlingTime, 1.8);
    QCOMPARE(s.violation, (1.8 - 0.8) / 0.8);
    QCOMPARE(*checkOne(paper, "peak-torque<=0.2").measure.value, m.peakTorque);
    QCOMPARE(*checkOne(paper, "rise<=1").measure.value, *m.riseTime);
    QCOMPARE(*checkOne(paper, "steady-error<=1").measure.value, std::abs(*m.steadyStateError));
    const RequirementResult rec = checkOne(paper, "recovery<=1");
    QCOMPARE(*rec.measure.value, std::max(*m.recoveryTimes[0], *m.recoveryTimes[1]));
    QVERIFY(!rec.pass);
    // Without a disturbance a recovery bound has nothing to fail.
    DesignInput quiet = paper;
    quiet.disturbances.clear();
    const RequirementResult none = checkOne(quiet, "recovery<=0.1");
    QVERIFY(none.pass && none.measure.vacuous);
    // The uncontrolled arm never settles: a settling bound fails with the reason.
    const RequirementResult open = checkOne(paper, "settling<=100", Controller::None);
    QVERIFY(!open.pass);
    QVERIFY(!open.measure.value);
    QVERIFY(!open.measure.why.empty());
    // A disabled requirement is not checked.
    Requirement off = req("settling<=0.8");
    off.enabled = false;
    QVERIFY(checkRequirements(paper, computeDesign(paper), Controller::Lqr, Plant::Linear, {off})
                .empty());
}

void TestRequirements::boxPointsAreTheGrid() {
    DesignInput in;
    in.robust = {0.2, 0.0, 0.0, 0.0};
    QCOMPARE(boxPoints(in).size(), std::size_t(3));
    in.robust = {0.0, 0.0, 0.0, 0.0};
    QCOMPARE(boxPoints(in).size(), std::size_t(1));
    in.robust = {0.2, 0.1, 0.05, 0.02};
    const std::vector<BoxPoint> p = boxPoints(in);
    QCOMPARE(p.size(), std::size_t(81));
    std::set<std::tuple<double, double, double, double>> seen;
    for (const BoxPoint& b : p) {
        seen.insert({b.massRatio, b.lengthRatio, b.payload, b.delay});
    }
    QCOMPARE(seen.size(), std::size_t(81));
    for (double m : {0.8, 1.2}) {
        for (double l : {0.9, 1.1}) {
            for (double pay : {0.0, 0.05}) {
                for (double d : {0.0, 0.02}) {
                    QVERIFY(seen.count({m, l, pay, d}) == 1); // every corner
                }
            }
        }
    }
    QVERIFY(seen.count({1.0, 1.0, 0.0, 0.0}) == 1); // the design itself
    // The delay runs from the design's own.
    in.sensor.delay = 0.01;
    in.robust = {0.0, 0.0, 0.0, 0.03};
    const std::vector<BoxPoint> d = boxPoints(in);
    QCOMPARE(d.size(), std::size_t(3));
    QCOMPARE(d.front().delay, 0.01);
    QCOMPARE(d.back().delay, 0.03);
    const DesignInput real = realArmAtBoxPoint(in, {1.2, 0.9, 0.05, 0.02});
    QCOMPARE(realArmParameters(real).mass, in.arm.mass * 1.2);
    QCOMPARE(realArmParameters(real).length, in.arm.length * 0.9);
    QCOMPARE(realArmParameters(real).payload, 0.05);
    QCOMPARE(real.sensor.delay, 0.02);
    QCOMPARE(real.arm.mass, in.arm.mass); // the model stays
}

void TestRequirements::robustFailsWhereOneCornerFails() {
    // Mass within +-20 %: the LQR's gain margin is 1.46 on the light arm, 1.83 on the model and
    // 2.20 on the heavy one, so gain-margin>=1.6 holds on the design and fails at one corner.
    DesignInput in;
    in.robust = {0.2, 0.0, 0.0, 0.0};
    QVERIFY(checkOne(in, "gain-margin>=1.6").pass);
    const RequirementResult r = checkOne(in, "robust:gain-margin>=1.6");
    QVERIFY(!r.pass);
    QCOMPARE(r.points, 3);
    QCOMPARE(QString::fromStdString(r.where), QString("mass x0.8"));
    // ...the light arm's own margin: that arm as the model gives the same loop.
    DesignInput light = realArmAtBoxPoint(in, {0.8, 1.0, 0.0, 0.0});
    const ControllerMargins lm = controllerMarginsOnRealArm(light, computeDesign(in));
    QCOMPARE(*r.measure.value, *lm.lqr->gainMargin);
    QVERIFY(std::abs(*r.measure.value - 1.46337) < 1e-5);
    // The design's own real arm counts too: 30 % lighter than the model, outside a +-10 %
    // box, it fails the robust requirement as it fails the plain one.
    DesignInput lighter = in;
    lighter.robust.massSpread = 0.1;
    lighter.realArm.sameMass = false;
    lighter.realArm.mass = 0.7 * in.arm.mass;
    QVERIFY(!checkOne(lighter, "settling<=5").pass);
    const RequirementResult own = checkOne(lighter, "robust:settling<=5");
    QVERIFY(!own.pass);
    QCOMPARE(QString::fromStdString(own.where), QString("the design's own real arm"));
    // Shrink the box to +-10 % and every arm passes.
    in.robust.massSpread = 0.1;
    QVERIFY(checkOne(in, "robust:gain-margin>=1.6").pass);
    // On the nonlinear arm the light corner diverges (the model's holding torque throws it over
    // the top): a robust settling bound fails there with the reason.
    in.robust.massSpread = 0.2;
    const RequirementResult s = checkOne(in, "robust:settling<=5");
    QVERIFY(!s.pass);
    QVERIFY(!s.measure.value);
    QCOMPARE(QString::fromStdString(s.measure.why), QString("the response diverges"));
}

void TestRequirements::robustAgreesWithTheMismatchMap() {
    // The worst settling time over a mass and length box on the linear plant is the worst of
    // the mismatch map's rows over the same arms (a separate path through robustness.cpp).
    DesignInput in;
    in.robust = {0.1, 0.1, 0.0, 0.0};
    const RequirementResult r =
        checkOne(in, "robust:overshoot<=50", Controller::Lqr, Plant::Linear);
    const std::vector<RobustnessRow> rows =
        mismatchMap(in, GridSpec{0.9, 1.1, 3}, GridSpec{0.9, 1.1, 3}, SecondAxis::LengthRatio,
                    Plant::Linear, 1);
    double worst = -1.0;
    for (const RobustnessRow& row : rows) {
        if (row.controller == Controller::Lqr) {
            QVERIFY(row.overshoot.has_value());
            worst = std::max(worst, *row.overshoot);
        }
    }
    QCOMPARE(r.points, 9);
    QCOMPARE(*r.measure.value, worst);
}

void TestRequirements::designFileKeepsRequirements() {
    DesignInput in;
    in.requirements = {req("settling<=0.8"), req("robust:delay-margin>=0.5T"),
                       req("phase-margin>=30")};
    in.requirements[2].enabled = false;
    in.robust = {0.25, 0.1, 0.02, 0.03};
    const DesignInput back = designFromJson(designToJson(in));
    QVERIFY(back == in);
    QCOMPARE(back.requirements.size(), std::size_t(3));
    QVERIFY(!back.requirements[2].enabled);
    QCOMPARE(back.robust.payloadMax, 0.02);
    // A change of a requirement is a change of the design input (undo, modified state).
    DesignInput other = in;
    other.requirements[0].bound = 0.9;
    QVERIFY(other != in);
    // A bad bound names the requirement.
    std::string text = designToJson(in);
    text.replace(text.find("0.8"), 3, "-0.8");
    try {
        designFromJson(text);
        QFAIL("a negative settling bound was read");
    } catch (const DesignFileError& e) {
        QCOMPARE(QString::fromStdString(e.field()), QString("requirements[0].bound"));
        QVERIFY(QString(e.what()).contains("(0, 10000] s"));
    }
    // A requirement says what it guards: no kind or no bound is refused, not defaulted.
    for (const char* missing : {R"({"kind": "phase-margin"})", R"({"bound": 1})"}) {
        const std::string file = std::string(R"({"format": "armtune-design", "version": 5, )") +
                                 R"("requirements": [)" + missing + "]}";
        QVERIFY_THROWS_EXCEPTION(DesignFileError, designFromJson(file));
    }
    // The box's delay is at most 3 T, as the delay.
    DesignInput far = in;
    far.robust.delayMax = 0.4;
    QCOMPARE(QString::fromStdString(validate(far).at(0).field), QString("robust.delayMax"));
}

void TestRequirements::tuneMeetsWhatThePaperMisses() {
    // The paper's LQR settles in 1.8 s on the arm; ask for 0.8 s with the torque, the phase
    // margin, half a sample of delay margin and no overshoot to speak of.
    DesignInput in;
    in.requirements = {req("settling<=0.8"), req("peak-torque<=0.2"), req("phase-margin>=30"),
                       req("delay-margin>=0.5T"), req("overshoot<=5")};
    const Design paper = computeDesign(in);
    QVERIFY(
        !allPass(checkRequirements(in, paper, Controller::Lqr, Plant::Nonlinear, in.requirements)));
    TuneSpec spec;
    spec.vary = parseTuneVariables("q1,q2,r,period", in, Controller::Lqr);
    int calls = 0;
    const TuneResult t = tune(in, spec, [&](int done, int budget) {
        ++calls;
        QVERIFY(done <= budget);
    });
    QVERIFY(t.feasible);
    QVERIFY(t.evaluations > 100 && t.evaluations <= 2000);
    QCOMPARE(calls, t.evaluations);
    // The design found passes an independent check with the same requirements.
    const Design tuned = computeDesign(t.input);
    const std::vector<RequirementResult> again =
        checkRequirements(t.input, tuned, Controller::Lqr, Plant::Nonlinear, t.input.requirements);
    QVERIFY(allPass(again));
    for (std::size_t i = 0; i < again.size(); ++i) {
        QCOMPARE(*again[i].measure.value, *t.results[i].measure.value);
    }
    QVERIFY(t.input.period >= 0.02 && t.input.period <= 0.2);
    // The same seed gives the same design; another seed searches elsewhere.
    const TuneResult same = tune(in, spec);
    QVERIFY(same.input == t.input);
    QCOMPARE(same.evaluations, t.evaluations);
    spec.seed = 7;
    const TuneResult other = tune(in, spec);
    QVERIFY(other.feasible);
    QVERIFY(!(other.input == t.input));
}

void TestRequirements::tuneInfeasibleGivesTheClosest() {
    // Settling in one sample with a tenth of the torque: no weight does it.
    DesignInput in;
    in.requirements = {req("settling<=0.1"), req("peak-torque<=0.01")};
    TuneSpec spec;
    spec.vary = parseTuneVariables("q1,r", in, Controller::Lqr);
    spec.globalEvaluations = 300;
    spec.localEvaluations = 100;
    const TuneResult t = tune(in, spec);
    QVERIFY(!t.feasible);
    QCOMPARE(t.results.size(), std::size_t(2));
    double violation = 0.0;
    for (const RequirementResult& r : t.results) {
        violation += r.violation;
    }
    QVERIFY(violation > 0.0);
    // The closest is no farther than where it started.
    const std::vector<RequirementResult> start = checkRequirements(
        in, computeDesign(in), Controller::Lqr, Plant::Nonlinear, in.requirements);
    double startViolation = 0.0;
    for (const RequirementResult& r : start) {
        startViolation += r.violation;
    }
    QVERIFY(violation <= startViolation);
    // Bad --vary lists name the problem.
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, parseTuneVariables("q3", in, Controller::Lqr));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             parseTuneVariables("r", in, Controller::Deadbeat));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, parseTuneVariables("r,r", in, Controller::Lqr));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             parseTuneVariables("r:10:1", in, Controller::Lqr));
    QCOMPARE(parseTuneVariables("period", in, Controller::Deadbeat).at(0).low, 0.02);
    // A given range outside the field's is refused, not clipped; a weight of 0 has a range.
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             parseTuneVariables("r:-5:10", in, Controller::Lqr));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             parseTuneVariables("period:0:1", in, Controller::Lqr));
    DesignInput zero = in;
    zero.q2 = 0.0;
    const TuneVariable q2 = parseTuneVariables("q2", zero, Controller::Lqr).at(0);
    QCOMPARE(q2.low, 1e-3);
    QCOMPARE(q2.high, 1e3);
    // The period's floor keeps a delay within 3 T.
    DesignInput delayed = in;
    delayed.sensor.delay = 0.1;
    QCOMPARE(parseTuneVariables("period", delayed, Controller::Lqr).at(0).low, 0.1 / 3.0);
}

void TestRequirements::designsTogetherAreEachAlone() {
    // The explorer integrates four designs of one model at once: each response is the one
    // simulate() gives that design alone, bit for bit, on both plants.
    const DesignInput base;
    for (Plant plant : kPlants) {
        DesignInput ins[4];
        Design designs[4];
        const Design* together[4];
        SimulationResult results[4];
        SimulationResult* out[4];
        for (int i = 0; i < 4; ++i) {
            ins[i] = base;
            ins[i].r = std::pow(10.0, i - 1.5);
            ins[i].q1 = 1.0 + i;
            designs[i] = computeDesign(ins[i]);
            together[i] = &designs[i];
            out[i] = &results[i];
        }
        SimulationScratch scratch;
        simulateDesigns(ins[0], together, plant, Controller::Lqr, out, 4, scratch);
        for (int i = 0; i < 4; ++i) {
            const SimulationResult alone = simulate(ins[i], designs[i], plant, Controller::Lqr);
            QVERIFY(results[i].angle == alone.angle);
            QVERIFY(results[i].torque == alone.torque);
            QCOMPARE(results[i].status, alone.status);
        }
        // Another period is another model.
        DesignInput other = base;
        other.period = 0.05;
        const Design d = computeDesign(other);
        together[1] = &d;
        QVERIFY_THROWS_EXCEPTION(
            std::invalid_argument,
            simulateDesigns(ins[0], together, plant, Controller::Lqr, out, 2, scratch));
    }
}

void TestRequirements::paretoFrontByBruteForce() {
    DesignInput in;
    in.requirements = {req("settling<=1.5")};
    ExploreSpec spec;
    spec.r = {0.01, 100.0, 9};
    spec.q1 = {0.1, 100.0, 7};
    spec.period = {0.05, 0.1, 2};
    const std::vector<ExplorePoint> points = explore(in, spec, 2);
    QCOMPARE(points.size(), std::size_t(9 * 7 * 2));
    int front = 0, meets = 0;
    for (const ExplorePoint& p : points) {
        QVERIFY(p.designed);
        bool dominated = false;
        if (p.settlingTime) {
            for (const ExplorePoint& q : points) {
                dominated = dominated || (q.settlingTime && dominates(q, p));
            }
        }
        QCOMPARE(p.pareto, p.settlingTime.has_value() && !dominated);
        front += p.pareto ? 1 : 0;
        QCOMPARE(p.meets, p.settlingTime.has_value() && *p.settlingTime <= 1.5);
        meets += p.meets ? 1 : 0;
    }
    QVERIFY(front >= 3);
    QVERIFY(meets > 0 && meets < int(points.size()));
    // The grid point at the paper's weights and period is the paper's LQR.
    spec.r = {1.0, 1.0, 1};
    spec.q1 = {4.0, 4.0, 1};
    spec.period = {0.1, 0.1, 1};
    const ExplorePoint paper = explore(in, spec, 1).at(0);
    QCOMPARE(*paper.settlingTime, 1.8);
    QVERIFY(std::abs(*paper.delayMargin - 0.08031745219) < 1e-10);
    // Threads do not change a result.
    spec.r = {0.01, 100.0, 9};
    spec.q1 = {0.1, 100.0, 7};
    const std::vector<ExplorePoint> one = explore(in, spec, 1), two = explore(in, spec, 2);
    for (std::size_t i = 0; i < one.size(); ++i) {
        QCOMPARE(one[i].peakTorque, two[i].peakTorque);
        QCOMPARE(one[i].pareto, two[i].pareto);
    }
}

void TestRequirements::paretoTies() {
    // Copies share a verdict; a point with the same torque and a later settling is dominated.
    auto point = [](double s, double t) {
        ExplorePoint p;
        p.designed = true;
        p.settlingTime = s;
        p.peakTorque = t;
        return p;
    };
    std::vector<ExplorePoint> p{point(1, 5), point(1, 5), point(2, 5),   point(2, 5),
                                point(2, 3), point(3, 3), point(0.5, 9), point(3, 1)};
    ExplorePoint never = point(0, 0);
    never.settlingTime.reset();
    p.push_back(never);
    markPareto(p);
    const std::vector<bool> want{true, true, false, false, true, false, true, true, false};
    for (std::size_t i = 0; i < p.size(); ++i) {
        QVERIFY2(p[i].pareto == want[i], qPrintable(QString::number(i)));
    }
}

QTEST_APPLESS_MAIN(TestRequirements)
#include "test_requirements.moc"
