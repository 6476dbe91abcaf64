// validate(): every field out of range is reported with its name and range; valid inputs pass.

#include "compare.h"

#include "design.h"
#include "validation.h"

#include <QTest>

#include <functional>

using namespace armtune;

using Mutation = std::function<void(DesignInput&)>;
Q_DECLARE_METATYPE(Mutation)

class TestValidation : public QObject {
    Q_OBJECT
private slots:
    void presetsAreValid();
    void reportsField_data();
    void reportsField();
    void reportsEveryProblem();
    void computeDesignRefusesInvalid();
};

void TestValidation::presetsAreValid() {
    QVERIFY(validate(presetInput(Preset::Paper)).empty());
    QVERIFY(validate(presetInput(Preset::PaperTheta0Zero)).empty());
}

namespace {
/// One row of reportsField: `name`, its mutation, the field reported and part of the message.
void row(const char* name, Mutation m, const char* field, const char* range) {
    QTest::newRow(name) << m << QString::fromLatin1(field) << QString::fromLatin1(range);
}

/// The arm, the linearization, the period, the setpoint, the weights and the horizon.
void addDesignRows() {
    const double nan = std::nan("");
    const double inf = INFINITY;
    row(
        "mass 0", [](DesignInput& i) { i.arm.mass = 0; }, "arm.mass", "[0.001, 1000] kg");
    row(
        "mass nan", [nan](DesignInput& i) { i.arm.mass = nan; }, "arm.mass", "(got nan)");
    row(
        "mass huge", [](DesignInput& i) { i.arm.mass = 1e4; }, "arm.mass", "[0.001, 1000]");
    row(
        "length negative", [](DesignInput& i) { i.arm.length = -0.3; }, "arm.length",
        "[0.01, 10] m");
    row(
        "gravity negative", [](DesignInput& i) { i.arm.gravity = -1; }, "arm.gravity", "[0, 100]");
    row(
        "damping inf", [inf](DesignInput& i) { i.arm.damping = inf; }, "arm.damping", "(got inf)");
    row(
        "theta0 beyond pi",
        [](DesignInput& i) {
            i.linearization = Linearization::AtTheta0;
            i.theta0 = 4;
        },
        "theta0", "[-3.14159");
    row(
        "period 0", [](DesignInput& i) { i.period = 0; }, "period", "[0.0001, 2] s");
    row(
        "period 3", [](DesignInput& i) { i.period = 3; }, "period", "(got 3)");
    row(
        "setpoint -4", [](DesignInput& i) { i.setpoint = -4; }, "setpoint", "rad");
    row(
        "q1 negative", [](DesignInput& i) { i.q1 = -1; }, "q1", "[0, 1000000]");
    row(
        "q2 nan", [nan](DesignInput& i) { i.q2 = nan; }, "q2", "(got nan)");
    row(
        "r zero", [](DesignInput& i) { i.r = 0; }, "r", "[1e-06, 1000000]");
    row(
        "horizon 0", [](DesignInput& i) { i.horizon = 0; }, "horizon", "[1, 100000] samples");
    row(
        "horizon 1e6", [](DesignInput& i) { i.horizon = 1000000; }, "horizon", "(got 1000000)");
}

/// The simulation: duration, substeps, torque limit and initial state.
void addSimulationRows() {
    row(
        "duration negative", [](DesignInput& i) { i.simulation.duration = -1; },
        "simulation.duration", "[0.0001, 10000] s");
    row(
        "duration below one sample",
        [](DesignInput& i) {
            i.simulation.duration = 0.04;
            i.disturbances.clear();
        },
        "simulation.duration", "at least one sampling period");
    row(
        "too many samples",
        [](DesignInput& i) {
            i.period = 1e-4;
            i.simulation.duration = 1000;
        },
        "simulation.duration", "samples; at most 1000000");
    row(
        "substeps 0", [](DesignInput& i) { i.simulation.substeps = 0; }, "simulation.substeps",
        "[1, 1000]");
    row(
        "too many steps",
        [](DesignInput& i) {
            i.period = 1e-3;
            i.simulation.duration = 900;
            i.simulation.substeps = 1000;
        },
        "simulation.substeps", "integration steps");
    row(
        "umax 0 when limited",
        [](DesignInput& i) {
            i.simulation.limitTorque = true;
            i.simulation.maxTorque = 0;
        },
        "simulation.maxTorque", "N m");
    row(
        "initial angle", [](DesignInput& i) { i.simulation.initialAngle = 7; },
        "simulation.initialAngle", "rad");
    row(
        "initial velocity", [](DesignInput& i) { i.simulation.initialVelocity = 1e4; },
        "simulation.initialVelocity", "rad/s");
}

/// The disturbances.
void addDisturbanceRows() {
    row(
        "disturbance time huge", [](DesignInput& i) { i.disturbances[1].time = 2e4; },
        "disturbances[1].time", "[0, 10000] s");
    row(
        "disturbance negative time", [](DesignInput& i) { i.disturbances[0].time = -1; },
        "disturbances[0].time", "(got -1)");
    row(
        "disturbance fraction", [](DesignInput& i) { i.disturbances[0].size = 11; },
        "disturbances[0].size", "[-10, 10]");
    row(
        "disturbance rad",
        [](DesignInput& i) {
            i.disturbances[0].unit = DisturbanceUnit::Radians;
            i.disturbances[0].size = 7;
        },
        "disturbances[0].size", "rad");
    row(
        "too many disturbances", [](DesignInput& i) { i.disturbances.assign(1001, Disturbance{}); },
        "disturbances", "at most 1000");
}
} // namespace

void TestValidation::reportsField_data() {
    QTest::addColumn<Mutation>("mutate");
    QTest::addColumn<QString>("field");
    QTest::addColumn<QString>("range"); // part of the message
    addDesignRows();
    addSimulationRows();
    addDisturbanceRows();
}

void TestValidation::reportsField() {
    QFETCH(Mutation, mutate);
    QFETCH(QString, field);
    QFETCH(QString, range);
    DesignInput in = presetInput(Preset::Paper);
    mutate(in);
    const std::vector<ValidationIssue> issues = validate(in);
    QCOMPARE(issues.size(), std::size_t(1));
    QCOMPARE(QString::fromStdString(issues[0].field), field);
    QVERIFY2(QString::fromStdString(issues[0].message).contains(range), issues[0].message.c_str());
}

void TestValidation::reportsEveryProblem() {
    DesignInput in;
    in.arm.mass = -1;
    in.period = 0;
    in.r = -1;
    const std::vector<ValidationIssue> issues = validate(in);
    QCOMPARE(issues.size(), std::size_t(3));
    QCOMPARE(issues[0].field, std::string("arm.mass"));
    QCOMPARE(issues[1].field, std::string("period"));
    QCOMPARE(issues[2].field, std::string("r"));
    QVERIFY(describe(issues).find("arm.mass: must be in") == 0);
}

void TestValidation::computeDesignRefusesInvalid() {
    DesignInput in;
    in.period = -1;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, computeDesign(in));
    try {
        computeDesign(in);
    } catch (const std::invalid_argument& e) {
        QVERIFY2(QString::fromLatin1(e.what()).contains("period: must be in"), e.what());
    }
}

QTEST_APPLESS_MAIN(TestValidation)
#include "test_validation.moc"
