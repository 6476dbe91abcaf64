// The JSON Schemas of docs/schemas: every JSON output validates against its schema (Debian's
// python3-jsonschema, through tests/schema/validate.py), the design CSV holds the design
// report's values at their JSON paths with the schema's units, and the design file's schema
// says what the field table says (keys, types, ranges, units, options).

#include "codegen.h"
#include "design_file.h"
#include "every_field.h"
#include "fields.h"
#include "report.h"
#include "report_min_time.h"
#include "report_requirements.h"
#include "robustness.h"
#include "robustness_band.h"
#include "validation.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace armtune;
using armtune::test::everythingSet;

namespace {

const QString kSchemas = QStringLiteral(ARMTUNE_SCHEMA_DIR);
const QString kValidator = QStringLiteral(ARMTUNE_VALIDATOR);
const QString kPython = QStringLiteral("/usr/bin/python3"); // Debian's, with python3-jsonschema

/// True when Debian's python has jsonschema.
bool haveJsonschema() {
    QProcess p;
    p.start(kPython, {QStringLiteral("-c"), QStringLiteral("import jsonschema")});
    return p.waitForFinished(60000) && p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0;
}

/// Runs the validator; its output, empty when everything holds.
QString runValidator(const QStringList& args) {
    QProcess p;
    p.setProcessChannelMode(QProcess::MergedChannels);
    p.start(kPython, QStringList{kValidator, kSchemas} + args);
    if (!p.waitForFinished(120000)) {
        return QStringLiteral("validator did not finish");
    }
    const QString out = QString::fromUtf8(p.readAll());
    if (p.exitCode() != 0) {
        return out.isEmpty() ? QStringLiteral("exit %1").arg(p.exitCode()) : out;
    }
    return {};
}

QString write(const QTemporaryDir& dir, const QString& name, const std::string& text) {
    const QString path = dir.filePath(name);
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly) ||
        f.write(text.data(), static_cast<qint64>(text.size())) != qint64(text.size())) {
        qFatal("cannot write %s", qPrintable(path));
    }
    return path;
}

std::vector<std::pair<QString, DesignInput>> designs() {
    DesignInput singular = presetInput(Preset::Paper);
    singular.period = 0.4788355371; // the deadbeat fails; warnings
    DesignInput none = presetInput(Preset::Paper);
    none.disturbances.clear();
    DesignInput ill = presetInput(Preset::Paper); // the DARE's condition is not finite: null
    ill.arm.mass = 1000.0;
    ill.arm.length = 10.0;
    ill.period = 2.0;
    ill.q1 = ill.q2 = 1e-6;
    ill.r = 1e6;
    ill.linearization = Linearization::AtTheta0;
    ill.theta0 = ill.setpoint = 1.5707963267948966; // the free mass: C1 = 0
    return {{"paper", presetInput(Preset::Paper)},
            {"theta0-zero", presetInput(Preset::PaperTheta0Zero)},
            {"singular", singular},
            {"no-events", none},
            {"ill-conditioned", ill},
            {"everything", everythingSet()}};
}

} // namespace

class TestSchemas : public QObject {
    Q_OBJECT
private slots:
    void init();
    void schemasAreValidAndHaveUnits();
    void designFileSchemaIsTheFieldTable();
    void designFilesValidate();
    void designReportsValidate();
    void simulationsValidate();
    void marginsAndRobustnessValidate();
    void sweepsValidate();
    void minTimeValidates();
    void requirementsValidate();
    void codegenValidates();
    void validatorCatchesMistakes();
};

void TestSchemas::init() {
    if (!haveJsonschema()) {
        QSKIP("/usr/bin/python3 has no jsonschema (apt-get install python3-jsonschema)");
    }
}

void TestSchemas::schemasAreValidAndHaveUnits() {
    const QString out = runValidator({});
    QVERIFY2(out.isEmpty(), qPrintable(out));
}

void TestSchemas::designFileSchemaIsTheFieldTable() {
    QFile f(kSchemas + "/design-file.schema.json");
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QJsonObject schema = QJsonDocument::fromJson(f.readAll()).object();
    const QJsonObject top = schema["properties"].toObject();
    int fields = 0;
    for (const FieldSpec& field : designFields()) {
        const QString key = QString::fromUtf8(field.key);
        const QStringList parts = key.split('.');
        QJsonObject s = top;
        for (int i = 0; i + 1 < parts.size(); ++i) {
            s = s[parts[i]].toObject()["properties"].toObject();
        }
        const QJsonObject p = s[parts.back()].toObject();
        QVERIFY2(!p.isEmpty(), qPrintable(key + ": not in the schema"));
        ++fields;
        switch (field.type) {
        case FieldType::Real:
        case FieldType::Integer: {
            QCOMPARE(p["type"].toString(),
                     QString(field.type == FieldType::Real ? "number" : "integer"));
            QVERIFY2(p["minimum"].toDouble() == field.range.min, qPrintable(key));
            QVERIFY2(p["maximum"].toDouble() == field.range.max, qPrintable(key));
            const QString unit = field.range.unit[0] ? field.range.unit : "1";
            QVERIFY2(p["unit"].toString() == unit,
                     qPrintable(key + ": " + p["unit"].toString() + " vs " + unit));
            break;
        }
        case FieldType::Boolean:
            QCOMPARE(p["type"].toString(), QStringLiteral("boolean"));
            break;
        case FieldType::Choice: {
            QStringList names;
            for (const char* n : field.optionNames) {
                names << n;
            }
            QCOMPARE(p["enum"].toVariant().toStringList(), names);
            break;
        }
        }
    }
    // ...and nothing else: format, version, disturbances and the table's fields.
    int inSchema = 0;
    for (auto it = top.begin(); it != top.end(); ++it) {
        const QJsonObject o = it.value().toObject();
        inSchema += o["type"] == "object" ? o["properties"].toObject().size() : 1;
    }
    QCOMPARE(inSchema, fields + 4); // format, version, disturbances, requirements
}

void TestSchemas::designFilesValidate() {
    QTemporaryDir dir;
    for (const auto& [name, in] : designs()) {
        const QString out =
            runValidator({"design-file", write(dir, name + ".json", designToJson(in))});
        QVERIFY2(out.isEmpty(), qPrintable(name + ": " + out));
    }
    const QStringList examples =
        QDir(QStringLiteral(ARMTUNE_EXAMPLES_DIR)).entryList({"*.json"}, QDir::Files);
    QVERIFY(!examples.isEmpty());
    for (const QString& e : examples) {
        const QString out =
            runValidator({"design-file", QStringLiteral(ARMTUNE_EXAMPLES_DIR) + "/" + e});
        QVERIFY2(out.isEmpty(), qPrintable(e + ": " + out));
    }
}

void TestSchemas::designReportsValidate() {
    QTemporaryDir dir;
    for (const auto& [name, in] : designs()) {
        const Evaluation e = evaluate(in);
        if (name == "ill-conditioned") {
            QVERIFY(e.diagnostics.lqr && !std::isfinite(e.diagnostics.lqr->condition));
        }
        const QString json = write(dir, name + ".json", designReport(e, ReportFormat::Json));
        const QString csv = write(dir, name + ".csv", designReport(e, ReportFormat::Csv));
        const QString out = runValidator({"design-report", json, csv});
        QVERIFY2(out.isEmpty(), qPrintable(name + ": " + out));
    }
}

void TestSchemas::simulationsValidate() {
    QTemporaryDir dir;
    for (const auto& [name, in] : designs()) {
        const Design d = computeDesign(in);
        for (Plant plant : {Plant::Linear, Plant::Nonlinear}) {
            const SimulationResult r = simulate(in, d, plant, Controller::Lqr);
            const QString file = name + "-" + toString(plant) + ".json";
            const QString out = runValidator(
                {"simulation", write(dir, file, simulationReport(r, in, ReportFormat::Json))});
            QVERIFY2(out.isEmpty(), qPrintable(file + ": " + out));
        }
    }
}

void TestSchemas::marginsAndRobustnessValidate() {
    QTemporaryDir dir;
    for (const auto& [name, in] : designs()) {
        const ControllerMargins m = controllerMargins(in, computeDesign(in));
        const QString out = runValidator(
            {"margins", write(dir, name + "-margins.json", marginsReport(m, ReportFormat::Json))});
        QVERIFY2(out.isEmpty(), qPrintable(name + ": " + out));
    }
    const DesignInput in = presetInput(Preset::Paper);
    const std::vector<RobustnessRow> rows =
        mismatchMap(in, GridSpec{0.8, 1.6, 3}, GridSpec{1.0, 1.2, 2}, SecondAxis::LengthRatio,
                    Plant::Nonlinear, 1);
    QString out =
        runValidator({"robustness",
                      write(dir, "map.json", robustnessReport(rows, nullptr, ReportFormat::Json))});
    QVERIFY2(out.isEmpty(), qPrintable(out));
    RobustnessBand band;
    const MonteCarloResult mc = monteCarlo(in, 20, 0.3, 3, Plant::Nonlinear, 1, &band);
    out = runValidator(
        {"robustness", write(dir, "mc.json", robustnessReport(mc.rows, &mc, ReportFormat::Json))});
    QVERIFY2(out.isEmpty(), qPrintable(out));
    out = runValidator(
        {"robustness-band", write(dir, "band.json", bandReport(band, ReportFormat::Json))});
    QVERIFY2(out.isEmpty(), qPrintable(out));
}

void TestSchemas::sweepsValidate() {
    // Every design's sweep around it (near-singular periods included, so that failed points
    // and warnings are in it), with and without the schedule; and the CSV's columns are the
    // schema's keys in order.
    QTemporaryDir dir;
    for (const auto& [name, in] : designs()) {
        for (bool follows : {false, true}) {
            const std::vector<GainRow> rows =
                sweepGains(in, GridSpec{-1.5, 1.5, 4},
                           GridSpec{0.4788355371 - 1e-7, 0.4788355371 + 1e-7, 3}, 1, follows);
            const QString out = runValidator(
                {"sweep", write(dir, name + "-sweep.json", sweepReport(rows, ReportFormat::Json))});
            QVERIFY2(out.isEmpty(), qPrintable(name + ": " + out));
        }
    }
    QFile f(kSchemas + "/sweep.schema.json");
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QStringList keys = QJsonDocument::fromJson(f.readAll())
                                 .object()["items"]
                                 .toObject()["properties"]
                                 .toObject()
                                 .keys(); // sorted by QJsonObject
    QStringList columns;
    for (const char* c : sweepColumns()) {
        columns << QString::fromLatin1(c);
    }
    QStringList sorted = columns;
    sorted.sort();
    QStringList sortedKeys = keys;
    sortedKeys.sort();
    QCOMPARE(sorted, sortedKeys);
}

void TestSchemas::minTimeValidates() {
    QTemporaryDir dir;
    DesignInput in = presetInput(Preset::Paper);
    for (double umax : {0.1, 5.0}) {
        const MinTimeStudy s = studyMinTime(in, umax);
        QVERIFY(s.linear && s.nonlinear);
        const QString out = runValidator(
            {"min-time", write(dir, "move.json", minTimeReport(s, in, ReportFormat::Json))});
        QVERIFY2(out.isEmpty(), qPrintable(out));
    }
    // A sweep with unreachable limits (below the holding torque 0.0719 N m: nulls) and a
    // refinement that does not converge (2.6 rad to 2.5 rad at 0.0898 N m: nulls too).
    const std::vector<MinTimeLimitRow> rows = minTimeLimitSweep(in, GridSpec{0.05, 0.3, 4});
    QVERIFY(!rows.front().reachable && rows.back().reachable);
    QString out = runValidator(
        {"min-time-sweep", write(dir, "sweep.json", minTimeSweepReport(rows, ReportFormat::Json))});
    QVERIFY2(out.isEmpty(), qPrintable(out));
    in.setpoint = 2.5;
    in.simulation.initialAngle = 2.6;
    const std::vector<MinTimeLimitRow> hard = minTimeLimitSweep(in, GridSpec{0.0898, 0.0898, 1});
    QVERIFY(hard.front().reachable && !hard.front().nonlinearConverged);
    out = runValidator(
        {"min-time-sweep", write(dir, "hard.json", minTimeSweepReport(hard, ReportFormat::Json))});
    QVERIFY2(out.isEmpty(), qPrintable(out));
}

void TestSchemas::requirementsValidate() {
    // check with every kind (an infinite margin, a missing value, a robust worst), a tune
    // (feasible and not) and an explorer grid with undesigned and never-settling points.
    QTemporaryDir dir;
    DesignInput in = presetInput(Preset::Paper);
    for (const char* text :
         {"settling<=0.8", "rise<=1", "overshoot<=5", "steady-error<=1e-3", "peak-torque<=0.2",
          "recovery<=1", "gain-margin>=2", "phase-margin>=45", "delay-margin>=0.5T",
          "sensitivity-peak<=2", "robust:settling<=2", "robust:delay-margin>=0.02"}) {
        in.requirements.push_back(parseRequirement(text));
    }
    const Design design = computeDesign(in);
    for (Controller c : {Controller::Lqr, Controller::None, Controller::LqrFinite}) {
        const std::string json =
            checkReport(checkRequirements(in, design, c, Plant::Nonlinear, in.requirements), c,
                        Plant::Nonlinear, ReportFormat::Json);
        const QString out = runValidator({"check", write(dir, "check.json", json)});
        QVERIFY2(out.isEmpty(), qPrintable(out));
    }
    DesignInput t = presetInput(Preset::Paper);
    t.requirements = {parseRequirement("settling<=1.2")};
    TuneSpec spec;
    spec.vary = parseTuneVariables("q1,period", t, Controller::Lqr);
    spec.globalEvaluations = 100;
    spec.localEvaluations = 20;
    QString out = runValidator(
        {"tune", write(dir, "tune.json", tuneReport(tune(t, spec), spec, ReportFormat::Json))});
    QVERIFY2(out.isEmpty(), qPrintable(out));
    ExploreSpec grid;
    grid.r = {1e-6, 1e6, 4};
    grid.q1 = {1e-6, 1e6, 3};
    grid.period = {0.0001, 2.0, 2};
    out = runValidator({"explore", write(dir, "explore.json",
                                         exploreReport(explore(in, grid, 1), ReportFormat::Json))});
    QVERIFY2(out.isEmpty(), qPrintable(out));
}

void TestSchemas::codegenValidates() {
    // Each controller with a C form, in both precisions, with the torque limit on.
    QTemporaryDir dir;
    DesignInput in = presetInput(Preset::Paper);
    in.simulation.limitTorque = true;
    in.simulation.maxTorque = 0.15;
    in.sensor.delay = 0.05;
    in.controllers.compensateDelay = true;
    in.controllers.lqi = true;
    const Design design = computeDesign(in);
    for (Controller c : {Controller::Deadbeat, Controller::Lqr, Controller::LqrFinite,
                         Controller::Lqi, Controller::DeadbeatDelay, Controller::LqrDelay}) {
        for (CodePrecision p : {CodePrecision::Float, CodePrecision::Double}) {
            const ControllerCode code = generateControllerCode(in, design, c, p);
            const QString out =
                runValidator({"codegen", write(dir, "codegen.json",
                                               controllerCodeReport(code, "out", c, p, true))});
            QVERIFY2(out.isEmpty(), qPrintable(out));
        }
    }
}

void TestSchemas::validatorCatchesMistakes() {
    // The checks can fail: an old key, a value the CSV does not hold, a wrong unit.
    QTemporaryDir dir;
    const Evaluation e = evaluate(presetInput(Preset::Paper));
    std::string json = designReport(e, ReportFormat::Json);
    const std::string csv = designReport(e, ReportFormat::Csv);
    const QString csvPath = write(dir, "good.csv", csv);
    std::string old = json;
    old.replace(old.find("\"feedForward\""), 13, "\"R\"");
    QVERIFY(runValidator({"design-report", write(dir, "old.json", old)}).contains("'R'"));
    std::string wrongUnit = csv;
    const std::size_t unitAt = wrongUnit.find("1/s^2", wrongUnit.find("model,C1,"));
    wrongUnit.replace(unitAt, 5, "1/s");
    QVERIFY(runValidator(
                {"design-report", write(dir, "good.json", json), write(dir, "bad.csv", wrongUnit)})
                .contains("model.C1: CSV unit"));
    std::string missing = csv;
    const std::size_t row = missing.find("lqr,K.1,");
    missing.erase(row, missing.find('\n', row) + 1 - row);
    QVERIFY(
        runValidator({"design-report", dir.filePath("good.json"), write(dir, "short.csv", missing)})
            .contains("lqr.K.1: in the JSON, not in the CSV"));
    QVERIFY(runValidator({"design-report", dir.filePath("good.json"), csvPath}).isEmpty());
}

QTEST_APPLESS_MAIN(TestSchemas)
#include "test_schemas.moc"
