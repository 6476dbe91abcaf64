// Design files: round trips, every refusal with its field (and line for syntax errors), and
// atomic writes that leave an existing file intact when they fail.

#include "compare.h"

#include "atomic_file.h"
#include "design_file.h"
#include "fields.h"
#include "validation.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <csignal>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace armtune;

namespace {
std::string readAll(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        return {};
    }
    return f.readAll().toStdString();
}
/// The paper's design with one member replaced.
std::string withMember(const std::string& key, const std::string& value) {
    std::string text = designToJson(presetInput(Preset::Paper));
    const std::string needle = "\"" + key + "\": ";
    const auto pos = text.find(needle);
    const auto end = text.find_first_of(",\n", pos + needle.size());
    return text.substr(0, pos + needle.size()) + value + text.substr(end);
}
} // namespace

class TestDesignFile : public QObject {
    Q_OBJECT
private slots:
    void roundTrip();
    void roundTripEveryField();
    void everyTableFieldRoundTrips();
    void widthBelongsToPulses();
    void defaultsForMissingFields();
    void refuses_data();
    void refuses();
    void syntaxErrorHasLine();
    void refusesHugeFile();
    void fileErrorsNamePath();
    void atomicWriteKeepsOldFileOnFailure();
    void atomicWriteToFullDevice();
    void atomicWritePreservesMode();
    void crashDuringWriteKeepsOldFile();
    void examplesLoad();
};

void TestDesignFile::roundTrip() {
    for (Preset p : {Preset::Paper, Preset::PaperTheta0Zero}) {
        const DesignInput in = presetInput(p);
        QVERIFY(designFromJson(designToJson(in)) == in);
    }
}

void TestDesignFile::roundTripEveryField() {
    DesignInput in;
    in.arm = {0.37, 1.25, 3.71, 0.0123};
    in.linearization = Linearization::AtTheta0;
    in.theta0 = -0.1234567890123;
    in.period = 0.0375;
    in.setpoint = 1.1;
    in.q1 = 1e-6;
    in.q2 = 0;
    in.r = 123.456;
    in.horizon = 777;
    in.holdingTorque = HoldingTorque::RealArm;
    in.simulation = {4.5, 17, true, 0.25, -0.3, 1.5};
    in.disturbances = {{0.5, -0.05, DisturbanceUnit::Radians},
                       {1.0, 0.3, DisturbanceUnit::FractionOfSetpoint}};
    QTemporaryDir dir;
    const std::string path = dir.filePath("design.json").toStdString();
    writeDesignFile(path, in);
    const DesignInput back = readDesignFile(path);
    QVERIFY(back == in); // exact: doubles are written shortest-round-trip
    QVERIFY(back != presetInput(Preset::Paper));
}

void TestDesignFile::everyTableFieldRoundTrips() {
    // Each field of the table, moved off its default alone, is written, read back exactly and
    // seen by ==: no field can be forgotten by the file or by equality.
    for (const FieldSpec& f : designFields()) {
        DesignInput in;
        f.setSwitch(in, true);
        const double v = f.isNumeric() ? (f.range.min + f.range.max == 0.0 ? 0.75 * f.range.max
                                          : f.type == FieldType::Integer   ? 7.0
                                                                           : f.typical.max)
                                       : 1.0 - defaultValue(f);
        f.set(in, v);
        clampToLimits(in);
        QVERIFY2(validate(in).empty(), f.key);
        QVERIFY2(in != DesignInput{}, f.key);
        const DesignInput back = designFromJson(designToJson(in));
        QVERIFY2(back == in, f.key);
        ARMTUNE_COMPARE_ABS(f.get(back), f.get(in), 0.0);
    }
}

void TestDesignFile::widthBelongsToPulses() {
    // Issue 18: a width kept on an output jump is not written and not compared, so a design
    // and its file agree; on a pulse it is both.
    DesignInput in;
    in.disturbances = {{1.0, 0.1, DisturbanceUnit::FractionOfSetpoint}};
    in.disturbances[0].width = 5.3;
    QVERIFY(designToJson(in).find("width") == std::string::npos);
    QVERIFY(designFromJson(designToJson(in)) == in);
    in.disturbances[0] = {1.0, 0.05, DisturbanceUnit::NewtonMetres, DisturbanceKind::TorquePulse,
                          5.3};
    QVERIFY(designToJson(in).find("\"width\": 5.3") != std::string::npos);
    DesignInput other = in;
    other.disturbances[0].width = 0.5;
    QVERIFY(other != in);
    QVERIFY(designFromJson(designToJson(in)) == in);
}

void TestDesignFile::defaultsForMissingFields() {
    const DesignInput in =
        designFromJson(R"({"format": "armtune-design", "version": 1, "period": 0.05})");
    DesignInput expected;
    expected.period = 0.05;
    QVERIFY(in == expected);
    // A version 2 file (before the real arm and the sensor): the real arm is the model, the
    // sensor ideal.
    const DesignInput v2 = designFromJson(
        R"({"format": "armtune-design", "version": 2, "arm": {"mass": 0.2, "payload": 0.1}})");
    QCOMPARE(v2.arm.mass, 0.2);
    QVERIFY(v2.realArm.sameMass && v2.realArm.samePayload && v2.realArm.friction == 0.0);
    QVERIFY(v2.sensor.ideal());
    QCOMPARE(realArmParameters(v2).mass, 0.2);
    QCOMPARE(realArmParameters(v2).payload, 0.1);
}

void TestDesignFile::refuses_data() {
    QTest::addColumn<QByteArray>("text"); // bytes: the UTF-8 row must not be re-encoded
    QTest::addColumn<QString>("field");
    QTest::addColumn<QString>("message");
    auto row = [](const char* name, const std::string& text, const char* field,
                  const char* message) {
        QTest::newRow(name) << QByteArray::fromStdString(text) << QString::fromLatin1(field)
                            << QString::fromLatin1(message);
    };
    row("not an object", "[1, 2]", "(top level)", "must be an object");
    row("wrong format", R"({"format": "other", "version": 1})", "format", "not an ArmTune design");
    row("no version", R"({"format": "armtune-design"})", "version", "missing");
    row("newer version", R"({"format": "armtune-design", "version": 6})", "version",
        "newer than this ArmTune reads");
    row("unknown top-level key", withMember("period", "0.1, \"perod\": 0.2"), "perod",
        "unknown field");
    row("unknown nested key", withMember("damping", "0, \"inertia\": 1"), "arm.inertia",
        "unknown field");
    row("duplicate key", withMember("period", "0.1, \"period\": 0.2"), "period", "duplicate key");
    row("string for number", withMember("mass", "\"heavy\""), "arm.mass",
        "must be a number (got a string)");
    row("null for number", withMember("q1", "null"), "q1", "must be a number (got a null)");
    row("float for integer", withMember("horizon", "10.5"), "horizon", "whole number");
    row("bad choice", withMember("linearization", "\"origin\""), "linearization",
        "\"setpoint\", \"theta0\"");
    row("out of range", withMember("period", "5"), "period", "must be in [0.0001, 2] s");
    row("huge number", withMember("period", "1e999"), "", "not valid JSON");
    row("disturbances not array",
        R"({"format": "armtune-design", "version": 1, "disturbances": {}})", "disturbances",
        "must be an array");
    row("disturbance bad unit",
        R"({"format": "armtune-design", "version": 1, "disturbances": [{"time": 1, "size": 0.1, "unit": "deg"}]})",
        "disturbances[0].unit", "\"fraction\", \"rad\"");
    row(
        "too many disturbances",
        R"({"format": "armtune-design", "version": 1, "disturbances": [)" +
            [] {
                std::string s;
                for (int i = 0; i < 1001; ++i)
                    s += (i ? "," : "") + std::string("{}");
                return s;
            }() +
            "]}",
        "disturbances", "at most 1000");
    row("deep nesting", std::string(40, '[') + std::string(40, ']'), "", "nested deeper than 16");
    row("not UTF-8", "{\"format\": \"armtune-design\", \"version\": 1, \"x\": \"\xff\"}", "",
        "not valid UTF-8");
    // What the hand-written UTF-8 check caught, nlohmann_json's lexer refuses too.
    row("UTF-8 overlong", "{\"format\": \"armtune-design\", \"version\": 1, \"x\": \"\xc0\xaf\"}",
        "", "not valid UTF-8");
    row("UTF-8 surrogate",
        "{\"format\": \"armtune-design\", \"version\": 1, \"x\": \"\xed\xa0\x80\"}", "",
        "not valid UTF-8");
    row("UTF-8 beyond U+10FFFF",
        "{\"format\": \"armtune-design\", \"version\": 1, \"x\": \"\xf4\x90\x80\x80\"}", "",
        "not valid UTF-8");
    row("UTF-8 truncated", "{\"format\": \"armtune-design\", \"version\": 1, \"x\": \"\xe2\x82\"}",
        "", "not valid UTF-8");
    row("UTF-8 outside a string", "{\"format\": \"armtune-design\", \"version\": 1}\xc3\xa9", "",
        "not valid JSON");
    // Found by scripts/fuzz (issue 18): a width means nothing for an output jump or a step.
    row("width on an output jump",
        R"({"format": "armtune-design", "version": 1, "disturbances": [{"width": 5.3}]})",
        "disturbances[0].width", "only a torque pulse has a width");
    row("width on a torque step",
        R"({"format": "armtune-design", "version": 1, "disturbances": [{"kind": "torque-step", "size": 0.1, "width": 1}]})",
        "disturbances[0].width", "only a torque pulse has a width");
    row("empty", "", "", "not valid JSON");
    row("trailing garbage", designToJson(presetInput(Preset::Paper)) + "x", "", "not valid JSON");
}

void TestDesignFile::refuses() {
    QFETCH(QByteArray, text);
    QFETCH(QString, field);
    QFETCH(QString, message);
    try {
        designFromJson(text.toStdString());
        QFAIL("accepted a bad design");
    } catch (const DesignFileError& e) {
        QCOMPARE(QString::fromStdString(e.field()), field);
        QVERIFY2(QString::fromStdString(e.what()).contains(message), e.what());
    }
}

void TestDesignFile::syntaxErrorHasLine() {
    const std::string text =
        "{\n  \"format\": \"armtune-design\",\n  \"version\": 1,\n  \"period\": 0.1,,\n}";
    try {
        designFromJson(text);
        QFAIL("accepted bad JSON");
    } catch (const DesignFileError& e) {
        QCOMPARE(e.line(), 4);
    }
    QTemporaryDir dir;
    const QString path = dir.filePath("bad.json");
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(text.c_str());
    f.close();
    try {
        readDesignFile(path.toStdString());
        QFAIL("accepted bad JSON");
    } catch (const DesignFileError& e) {
        QVERIFY2(QString::fromStdString(e.what()).startsWith(path + ":4: "), e.what());
    }
}

void TestDesignFile::refusesHugeFile() {
    QTemporaryDir dir;
    const QString path = dir.filePath("huge.json");
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(QByteArray(static_cast<int>(kMaxDesignFileBytes) + 10, ' '));
    f.close();
    QVERIFY_THROWS_EXCEPTION(DesignFileError, readDesignFile(path.toStdString()));
    QVERIFY_THROWS_EXCEPTION(DesignFileError,
                             designFromJson(std::string(kMaxDesignFileBytes + 1, ' ')));
}

void TestDesignFile::fileErrorsNamePath() {
    try {
        readDesignFile("/nonexistent/armtune.json");
        QFAIL("read a missing file");
    } catch (const DesignFileError& e) {
        QVERIFY2(QString::fromLatin1(e.what()).contains("/nonexistent/armtune.json"), e.what());
        QVERIFY2(QString::fromLatin1(e.what()).contains("No such file"), e.what());
    }
    QVERIFY_THROWS_EXCEPTION(DesignFileError, readDesignFile("/tmp"));
}

void TestDesignFile::atomicWriteKeepsOldFileOnFailure() {
    QTemporaryDir dir;
    const QString path = dir.filePath("keep.json");
    writeDesignFile(path.toStdString(), presetInput(Preset::Paper));
    const std::string before = readAll(path);
    // A folder nobody can write to (root ignores modes, so use a folder that does not exist and
    // a path whose folder is a file).
    QVERIFY_THROWS_EXCEPTION(
        std::runtime_error,
        writeDesignFile(dir.filePath("missing/x.json").toStdString(), presetInput(Preset::Paper)));
    QVERIFY_THROWS_EXCEPTION(std::runtime_error, writeDesignFile((path + "/x.json").toStdString(),
                                                                 presetInput(Preset::Paper)));
    if (geteuid() != 0) {
        QVERIFY(QFile::setPermissions(dir.path(), QFileDevice::ReadOwner | QFileDevice::ExeOwner));
        QVERIFY_THROWS_EXCEPTION(
            std::runtime_error,
            writeDesignFile(path.toStdString(), presetInput(Preset::PaperTheta0Zero)));
        QFile::setPermissions(dir.path(), QFileDevice::ReadOwner | QFileDevice::WriteOwner |
                                              QFileDevice::ExeOwner);
    }
    QCOMPARE(readAll(path), before);
    // No temporary files are left behind.
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files), QStringList{"keep.json"});
}

void TestDesignFile::atomicWriteToFullDevice() {
    try {
        writeFileAtomically("/dev/full", "data");
        QFAIL("wrote to /dev/full");
    } catch (const std::runtime_error& e) {
        QVERIFY2(QString::fromLatin1(e.what()).contains("No space left on device"), e.what());
    }
    QVERIFY(QFileInfo("/dev/full").exists());
}

void TestDesignFile::atomicWritePreservesMode() {
    QTemporaryDir dir;
    const QString path = dir.filePath("mode.json");
    writeFileAtomically(path.toStdString(), "a");
    struct stat st {};
    QCOMPARE(::stat(path.toLocal8Bit().constData(), &st), 0);
    QCOMPARE(st.st_mode & 0777, 0644u);
    ::chmod(path.toLocal8Bit().constData(), 0600);
    writeFileAtomically(path.toStdString(), "b");
    QCOMPARE(::stat(path.toLocal8Bit().constData(), &st), 0);
    QCOMPARE(st.st_mode & 0777, 0600u);
    QCOMPARE(readAll(path), std::string("b"));
}

void TestDesignFile::crashDuringWriteKeepsOldFile() {
    // A process killed in the middle of a save (SIGKILL: no handler, no cleanup) leaves the
    // previous file whole: the new contents go to a temporary in the same folder first, and
    // only a complete, fsynced temporary is renamed over it.
    QTemporaryDir dir;
    const QString path = dir.filePath("design.json");
    writeDesignFile(path.toStdString(), presetInput(Preset::Paper));
    const std::string before = readAll(path);
    const pid_t child = ::fork();
    QVERIFY(child >= 0);
    if (child == 0) {
        // 512 MB take about a second to write here: long enough to be caught in the middle.
        writeFileAtomically(path.toStdString(), std::string(512u << 20, 'x'));
        ::_exit(0);
    }
    // Wait until the temporary exists and has grown, then kill the writer.
    bool caught = false;
    for (int i = 0; i < 20000 && !caught; ++i) {
        for (const QFileInfo& f :
             QDir(dir.path()).entryInfoList({"design.json.tmp-*"}, QDir::Files)) {
            caught = caught || f.size() > (1 << 20);
        }
        if (!caught) {
            ::usleep(500);
        }
    }
    ::kill(child, SIGKILL);
    int status = 0;
    QCOMPARE(::waitpid(child, &status, 0), child);
    QVERIFY2(caught, "the writer was not caught in the middle of its write");
    QVERIFY(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
    // The old file is intact and still opens; the dead writer's temporary is left beside it
    // (nothing reads it), and the next save works.
    QCOMPARE(readAll(path), before);
    QVERIFY(readDesignFile(path.toStdString()) == presetInput(Preset::Paper));
    writeDesignFile(path.toStdString(), presetInput(Preset::PaperTheta0Zero));
    QVERIFY(readDesignFile(path.toStdString()) == presetInput(Preset::PaperTheta0Zero));
}

void TestDesignFile::examplesLoad() {
    // The example designs shipped in resources/examples are valid, and the two presets are
    // exactly the presets.
    const QDir dir(QStringLiteral(ARMTUNE_EXAMPLES_DIR));
    const QStringList files = dir.entryList({"*.json"}, QDir::Files);
    QVERIFY(files.size() >= 4);
    for (const QString& f : files) {
        const DesignInput in = readDesignFile(dir.filePath(f).toStdString());
        QVERIFY2(validate(in).empty(), qPrintable(f));
    }
    QVERIFY(readDesignFile(dir.filePath("paper.json").toStdString()) == presetInput(Preset::Paper));
    QVERIFY(readDesignFile(dir.filePath("paper-theta0-zero.json").toStdString()) ==
            presetInput(Preset::PaperTheta0Zero));
    // A file written now is byte-identical to the shipped one (the format is stable).
    QCOMPARE(designToJson(presetInput(Preset::Paper)), readAll(dir.filePath("paper.json")));
}

QTEST_APPLESS_MAIN(TestDesignFile)
#include "test_design_file.moc"
