// The check scripts of `armtune-cli design --format python` and `--format octave` (issue 16,
// "Check it in the tools the lab already uses"): run with Debian's python3 (python3-scipy)
// over the example designs and a seeded grid of random ones, and with GNU Octave with and
// without its control package where octave is installed; each must pass, and fail, naming
// the quantity, when one embedded ArmTune number or one model parameter is changed.

#include "cli_run.h"
#include "compare.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QProcessEnvironment>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <random>

using armtune::test::Run;
using armtune::test::runCli;

namespace {

/// The paper's arm sampled at its first singular period (docs/method.md section 3): neither
/// the deadbeat nor the LQR can be designed.
const QString kSingularPeriod = QStringLiteral("0.47883553707136794");

/// The numbers each script compares: A 4, B 2, u0, u_ss, G 4, H 2, deadbeat K 2 and u_ff,
/// LQR P 4, K 2 and u_ff, finite K(0) 2 and u_ff(0).
constexpr int kComparedNumbers = 27;

/// A script's run: its exit status, its output and how long it took.
struct ScriptRun {
    int exitCode = -1; ///< -1: did not finish within two minutes; -2: crashed
    QByteArray out, err;
    double seconds = 0.0;
};

ScriptRun runProgram(const QString& program, const QStringList& args,
                     const QProcessEnvironment& env = QProcessEnvironment::systemEnvironment()) {
    QProcess p;
    p.setProcessEnvironment(env);
    QElapsedTimer timer;
    timer.start();
    p.start(program, args);
    ScriptRun r;
    if (!p.waitForFinished(120000)) {
        p.kill();
        p.waitForFinished();
        return r;
    }
    r.seconds = static_cast<double>(timer.nsecsElapsed()) * 1e-9;
    r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2;
    r.out = p.readAllStandardOutput();
    r.err = p.readAllStandardError();
    return r;
}

/// A python3 that imports numpy and scipy.linalg: Debian's /usr/bin/python3 first (the one on
/// PATH may be a pyenv one without scipy), then the one on PATH; empty when neither does.
QString findPython() {
    QStringList candidates{QStringLiteral("/usr/bin/python3")};
    const QString onPath = QStandardPaths::findExecutable(QStringLiteral("python3"));
    if (!onPath.isEmpty()) {
        candidates << onPath;
    }
    for (const QString& c : candidates) {
        if (QFile::exists(c) && runProgram(c, {"-c", "import numpy, scipy.linalg"}).exitCode == 0) {
            return c;
        }
    }
    return {};
}

/// octave-cli (or octave) on PATH; empty when not installed.
QString findOctave() {
    for (const char* name : {"octave-cli", "octave"}) {
        const QString p = QStandardPaths::findExecutable(QString::fromLatin1(name));
        if (!p.isEmpty()) {
            return p;
        }
    }
    return {};
}

QByteArray readAll(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

bool writeAll(const QString& path, const QByteArray& data) {
    QFile f(path);
    return f.open(QIODevice::WriteOnly | QIODevice::Truncate) && f.write(data) == data.size();
}

/// The largest relative difference a script printed ("Largest relative difference 1.2e-16").
double largestDifference(const QByteArray& out) {
    static const QRegularExpression re(QStringLiteral("Largest relative difference (\\S+) \\("));
    const QRegularExpressionMatch m = re.match(QString::fromUtf8(out));
    bool ok = false;
    const double v = m.hasMatch() ? m.captured(1).toDouble(&ok) : std::nan("");
    return ok ? v : std::nan("");
}

/// The table row of `label` as (ArmTune, script); NaNs when there is none.
std::pair<double, double> tableRow(const QByteArray& out, const QString& label) {
    for (const QByteArray& line : out.split('\n')) {
        const QString l = QString::fromUtf8(line);
        if (l.startsWith(label + ' ')) {
            const QStringList cells =
                l.mid(label.size()).split(QLatin1Char(' '), Qt::SkipEmptyParts);
            if (cells.size() >= 3) {
                return {cells[0].toDouble(), cells[1].toDouble()};
            }
        }
    }
    return {std::nan(""), std::nan("")};
}

/// `script` with the first number on the line that starts with `start` multiplied by
/// `factor` (17 significant digits); empty when there is no such line.
QByteArray perturbed(const QByteArray& script, const QByteArray& start, double factor) {
    QList<QByteArray> lines = script.split('\n');
    static const QRegularExpression number(
        QStringLiteral("-?[0-9]+(\\.[0-9]*)?([eE][-+]?[0-9]+)?"));
    for (QByteArray& line : lines) {
        if (line.startsWith(start)) {
            const QString l = QString::fromUtf8(line);
            const QRegularExpressionMatch m = number.match(l, start.size());
            if (!m.hasMatch()) {
                return {};
            }
            const double changed = m.captured(0).toDouble() * factor;
            line = (l.left(m.capturedStart()) + QString::number(changed, 'g', 17) +
                    l.mid(m.capturedEnd()))
                       .toUtf8();
            return lines.join('\n');
        }
    }
    return {};
}

/// Writes the design's script in `format` to `path` through --output; true when it did.
bool writeScript(const QStringList& design, const QString& format, const QString& path) {
    const Run r =
        runCli(QStringList{"design"} + design + QStringList{"--format", format, "--output", path});
    if (r.exitCode != 0) {
        qWarning("armtune-cli exited %d: %s", r.exitCode, r.err.constData());
    }
    return r.exitCode == 0 && QFile::exists(path);
}

QString number(double x) { return QString::number(x, 'g', 17); }

/// What the runs saw, for the summary at the end.
struct Figures {
    double worst = 0.0, slowest = 0.0, total = 0.0;
    int runs = 0;
    void add(double difference, double seconds) {
        worst = std::max(worst, difference);
        slowest = std::max(slowest, seconds);
        total += seconds;
        ++runs;
    }
};

} // namespace

class TestCliCheckScripts : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void cleanupTestCase();
    void formatsAreDesignOnly();
    void unavailableControllerWritesNothing();
    void outputMatchesStandardOutput();
    void pythonPasses_data();
    void pythonPasses();
    void pythonAgreesWhereTheDareIsHard();
    void pythonCatchesAMismatch();
    void octavePasses_data();
    void octavePasses();
    void octaveCatchesAMismatch();

private:
    /// Runs the design's script in `format` with `program` and checks that it passes (or,
    /// The design's script in `format`, run with `program`, passes.
    void checkPasses(const QStringList& design, const QString& format, const QString& program,
                     const QProcessEnvironment& env, Figures& figures, QByteArray* output);

    QTemporaryDir m_dir;
    QString m_python, m_octave;
    Figures m_pythonFigures, m_octaveFigures, m_octaveNoControlFigures;
};

void TestCliCheckScripts::initTestCase() {
    QVERIFY(m_dir.isValid());
    m_python = findPython();
    m_octave = findOctave();
    qInfo("python: %s; octave: %s", m_python.isEmpty() ? "none with scipy" : qPrintable(m_python),
          m_octave.isEmpty() ? "none" : qPrintable(m_octave));
}

void TestCliCheckScripts::cleanupTestCase() {
    auto summary = [](const char* what, const Figures& f) {
        if (f.runs > 0) {
            qInfo("%s: %d runs, largest relative difference %.3g, %.3f s a run on average, "
                  "slowest %.3f s",
                  what, f.runs, f.worst, f.total / f.runs, f.slowest);
        }
    };
    summary("python", m_pythonFigures);
    summary("octave with the control package", m_octaveFigures);
    summary("octave without it", m_octaveNoControlFigures);
}

void TestCliCheckScripts::formatsAreDesignOnly() {
    for (const QString& format : {QStringLiteral("octave"), QStringLiteral("python")}) {
        for (const QString& command :
             {QStringLiteral("simulate"), QStringLiteral("margins"), QStringLiteral("sweep")}) {
            const QStringList grid =
                command == "sweep" ? QStringList{"--theta0", "0:1:2"} : QStringList{};
            const Run r = runCli(QStringList{command} + grid + QStringList{"--format", format});
            QCOMPARE(r.exitCode, 2);
            QVERIFY2(r.err.contains((format + " is a format of design only").toUtf8()),
                     r.err.constData());
        }
    }
    const Run unknown = runCli({"design", "--format", "matlab"});
    QCOMPARE(unknown.exitCode, 2);
    QVERIFY2(unknown.err.contains("valid: json, csv, markdown, latex, header, octave, python"),
             unknown.err.constData());
    QVERIFY(runCli({"design", "--help"}).out.contains("octave: a GNU Octave / MATLAB script"));
}

void TestCliCheckScripts::unavailableControllerWritesNothing() {
    // As --format header: a script needs the deadbeat, the LQR and the finite horizon.
    const QString path = m_dir.filePath("singular.py");
    QVERIFY(writeAll(path, "old\n"));
    for (const QString& format : {QStringLiteral("python"), QStringLiteral("octave")}) {
        const Run r =
            runCli({"design", "--period", kSingularPeriod, "--format", format, "--output", path});
        QCOMPARE(r.exitCode, 3);
        QVERIFY2(r.err.contains(("--format " + format +
                                 ": the script checks the deadbeat, the "
                                 "LQR and the finite-horizon LQR")
                                    .toUtf8()),
                 r.err.constData());
        QVERIFY(r.err.contains("nothing written"));
        QVERIFY(r.err.contains("could not be designed: the sampling period T"));
        QCOMPARE(readAll(path), QByteArray("old\n")); // untouched
        QVERIFY(runCli({"design", "--period", kSingularPeriod, "--format", format}).out.isEmpty());
    }
}

void TestCliCheckScripts::outputMatchesStandardOutput() {
    for (const QString& format : {QStringLiteral("python"), QStringLiteral("octave")}) {
        const QString path = m_dir.filePath("paper." + format);
        QVERIFY(writeAll(path, "old\n"));
        QVERIFY(writeScript({"--preset", "paper"}, format, path));
        const QByteArray written = readAll(path);
        QCOMPARE(written, runCli({"design", "--preset", "paper", "--format", format}).out);
        // The paper's numbers (docs/method.md section 3.5), 17 digits, and the model's
        // parameters; the real arm's fields do not enter.
        QVERIFY(written.contains("-0.07196384809"));
        QVERIFY(written.contains("m = 0.1019367991845056"));
        QVERIFY(written.contains("theta0 = theta_r"));
        // The real arm's fields only change the simulated plant: no code line reads them.
        for (const QByteArray& line : written.split('\n')) {
            if (!line.startsWith(format == "python" ? "#" : "%")) {
                QVERIFY2(!line.contains("true") && !line.contains("friction"), line.constData());
            }
        }
        QVERIFY(written.contains("the command line that designs it again: armtune-cli design"));
        QVERIFY(written.contains(("--format " + format + "\n").toUtf8()));
    }
    const QByteArray octave = readAll(m_dir.filePath("paper.octave"));
    // The common subset of Octave and MATLAB: % comments; in code no '#', !=, ++, +=,
    // endif / endfor / end_try_catch, double-quoted strings or printf.
    for (const QByteArray& raw : octave.split('\n')) {
        const QByteArray line = raw.trimmed();
        if (line.startsWith('%')) {
            continue;
        }
        for (const char* bad : {"#", "!=", "++", "+=", "endif", "endfor", "end_try_catch", "\""}) {
            QVERIFY2(!line.contains(bad), line.constData());
        }
        QVERIFY2(!line.startsWith("printf"), line.constData());
    }
}

void TestCliCheckScripts::checkPasses(const QStringList& design, const QString& format,
                                      const QString& program, const QProcessEnvironment& env,
                                      Figures& figures, QByteArray* output) {
    const QString path = m_dir.filePath(format == "python" ? "check.py" : "check.m");
    QVERIFY(writeScript(design, format, path));
    const ScriptRun r = runProgram(
        program, format == "python" ? QStringList{path} : QStringList{"--no-gui", "--norc", path},
        env);
    // On a failure: the design and the rows that differ.
    QByteArray differing;
    for (const QByteArray& line : r.out.split('\n')) {
        if (line.contains("<-- differs") || line.startsWith("LQR: ")) {
            differing += line + '\n';
        }
    }
    QVERIFY2(r.exitCode == 0, qPrintable(design.join(' ') + '\n' + differing + r.err));
    QVERIFY2(r.out.contains(QStringLiteral("ArmTune check passed: %1 numbers agree within 1e-09")
                                .arg(kComparedNumbers)
                                .toUtf8()),
             r.out.constData());
    const double worst = largestDifference(r.out);
    QVERIFY2(worst >= 0.0 && worst <= 1e-9, r.out.constData());
    figures.add(worst, r.seconds);
    qInfo("%s: largest relative difference %.3g, %.3f s", qPrintable(design.join(' ')), worst,
          r.seconds);
    if (output) {
        *output = r.out;
    }
}

void TestCliCheckScripts::pythonPasses_data() {
    QTest::addColumn<QStringList>("design");
    const QDir examples(QStringLiteral(ARMTUNE_EXAMPLES_DIR));
    const QStringList files = examples.entryList({"*.json"}, QDir::Files, QDir::Name);
    QVERIFY(files.size() >= 4);
    for (const QString& f : files) {
        QTest::newRow(qPrintable("example " + f)) << QStringList{"--design", examples.filePath(f)};
    }
    QTest::newRow("above horizontal, Q = 0")
        << QStringList{"--preset", "paper", "--setpoint", "2.5", "--q1", "0", "--q2", "0"};
    QTest::newRow("paper, damping, payload, real-arm holding")
        << QStringList{"--preset", "paper",    "--damping", "0.05",      "--payload",
                       "0.2",      "--theta0", "0.3",       "--holding", "real-arm"};
    // Seeded random designs over the window's ranges of core/fields.cpp (its sliders' spans,
    // inside the valid ranges; the weights over their whole valid range): mass, length,
    // period and the weights log-uniform, angles uniform in [-pi, pi], damping and payload
    // zero or uniform, the linearization at the setpoint or at theta0.
    std::mt19937 rng(16);
    auto uniform = [&](double lo, double hi) {
        return std::uniform_real_distribution<double>(lo, hi)(rng);
    };
    auto logUniform = [&](double lo, double hi) {
        return std::exp(uniform(std::log(lo), std::log(hi)));
    };
    const double pi = 3.141592653589793;
    for (int i = 0; i < 20; ++i) {
        QStringList d{"--mass",     number(logUniform(0.01, 10.0)),
                      "--length",   number(logUniform(0.05, 3.0)),
                      "--gravity",  number(uniform(0.0, 20.0)),
                      "--period",   number(logUniform(0.001, 1.0)),
                      "--setpoint", number(uniform(-pi, pi)),
                      "--q1",       number(logUniform(1e-6, 1e6)),
                      "--q2",       number(logUniform(1e-6, 1e6)),
                      "--r",        number(logUniform(1e-6, 1e6)),
                      "--horizon",  QString::number(static_cast<int>(uniform(1.0, 500.0)))};
        d << "--damping" << (uniform(0, 1) < 0.5 ? QStringLiteral("0") : number(uniform(0, 0.2)));
        d << "--payload" << (uniform(0, 1) < 0.5 ? QStringLiteral("0") : number(uniform(0, 1)));
        d << "--theta0"
          << (uniform(0, 1) < 0.5 ? QStringLiteral("setpoint") : number(uniform(-pi, pi)));
        d << "--holding" << (uniform(0, 1) < 0.5 ? "linear-model" : "real-arm");
        d << "--no-disturbances"
          << "--duration"
          << "1";
        QTest::newRow(qPrintable(QStringLiteral("random %1").arg(i))) << d;
    }
}

void TestCliCheckScripts::pythonPasses() {
    QFETCH(QStringList, design);
    if (m_python.isEmpty()) {
        QSKIP("no python3 with numpy and scipy (Debian: apt-get install python3-scipy)");
    }
    checkPasses(design, "python", m_python, QProcessEnvironment::systemEnvironment(),
                m_pythonFigures, nullptr);
}

void TestCliCheckScripts::pythonAgreesWhereTheDareIsHard() {
    // Random design 3: an angle weight of 1e-6 leaves a closed-loop pole at 0.9999924, and
    // max |P| = 1334. Before the DARE's Joseph-form polishing (docs/method.md section 6.5)
    // ArmTune's P(1,1) was 0.41250067, 1.1e-9 of max |P| off the 60-digit solution 0.41249922
    // (which scipy matches to 1e-10), and this check failed on it alone. Now both agree with
    // the 60-digit value, and the check passes.
    if (m_python.isEmpty()) {
        QSKIP("no python3 with numpy and scipy (Debian: apt-get install python3-scipy)");
    }
    const QString path = m_dir.filePath("precision.py");
    QVERIFY(writeScript({"--mass",
                         "2.2155373782205254",
                         "--length",
                         "0.086726169246598692",
                         "--gravity",
                         "5.7516921833094381",
                         "--period",
                         "0.19557324494937456",
                         "--setpoint",
                         "0.47774439200625851",
                         "--q1",
                         "1.3287046111469028e-06",
                         "--q2",
                         "1333.7548418393833",
                         "--r",
                         "2.4265595090647702e-06",
                         "--horizon",
                         "319",
                         "--damping",
                         "0.07832279907271042",
                         "--payload",
                         "0.62176116588993546",
                         "--theta0",
                         "3.1372912486866911",
                         "--holding",
                         "real-arm",
                         "--no-disturbances"},
                        "python", path));
    const ScriptRun r = runProgram(m_python, {path});
    QVERIFY2(r.exitCode == 0, r.out.constData());
    QVERIFY(r.out.contains("ArmTune check passed"));
    // P(1,1) of the 60-digit Newton iteration (tests/core/test_lqr.cpp, case A).
    const auto [armtune, computed] = tableRow(r.out, "LQR P(1,1)");
    ARMTUNE_COMPARE_REL(armtune, 0.4124992199308710564, 1e-10);
    ARMTUNE_COMPARE_REL(computed, 0.4124992199308710564, 1e-9);
    const auto [k1, k1Script] = tableRow(r.out, "LQR K(1)");
    ARMTUNE_COMPARE_REL(k1Script, k1, 1e-10);
}

void TestCliCheckScripts::pythonCatchesAMismatch() {
    if (m_python.isEmpty()) {
        QSKIP("no python3 with numpy and scipy (Debian: apt-get install python3-scipy)");
    }
    const QString path = m_dir.filePath("mismatch.py");
    QVERIFY(writeScript({"--preset", "paper"}, "python", path));
    const QByteArray script = readAll(path);
    const ScriptRun good = runProgram(m_python, {path});
    QCOMPARE(good.exitCode, 0);
    const auto [armtune, computed] = tableRow(good.out, "LQR K(1)");
    QVERIFY(std::abs(armtune - computed) <= 1e-9 * std::abs(armtune));

    // One of ArmTune's numbers off by 1e-6 relative: exit 1, the quantity named, and the
    // script's own column as before (it is computed, not copied).
    QVERIFY(writeAll(path, perturbed(script, "at_lqr_K = ", 1.0 + 1e-6)));
    const ScriptRun bad = runProgram(m_python, {path});
    QCOMPARE(bad.exitCode, 1);
    QVERIFY2(bad.err.contains("ArmTune check FAILED: LQR K(1) off by more than 1e-09 relative"),
             bad.err.constData());
    QVERIFY(bad.out.contains("<-- differs"));
    const auto [armtuneBad, computedBad] = tableRow(bad.out, "LQR K(1)");
    QCOMPARE(computedBad, computed);
    QVERIFY(std::abs(armtuneBad / armtune - 1.0 - 1e-6) < 1e-12);

    // A model parameter off by 1e-6: the script's numbers follow it and the model's fail.
    QVERIFY(writeAll(path, perturbed(script, "m = ", 1.0 + 1e-6)));
    const ScriptRun model = runProgram(m_python, {path});
    QCOMPARE(model.exitCode, 1);
    // Without a payload the mass leaves A alone (C1 = 3g/(2l)) and scales B = (0, 3/(m l^2)).
    QVERIFY2(model.err.contains("FAILED: B(2), u0, u_ss, H(1), H(2), deadbeat K(1)"),
             model.err.constData());
    QVERIFY(!model.err.contains("A(2,1)"));
    QVERIFY(tableRow(model.out, "LQR K(1)").second != computed);
}

void TestCliCheckScripts::octavePasses_data() {
    QTest::addColumn<QStringList>("design");
    QTest::addColumn<bool>("control");
    QTest::addColumn<QString>("method"); ///< how the script found P
    // Octave starts slowly: two designs, each with and without the control package, and one
    // without it only.
    const QStringList paper{"--preset", "paper"};
    const QStringList damped{"--preset", "paper", "--damping",  "0.05", "--payload", "0.2",
                             "--theta0", "2.5",   "--setpoint", "2.2",  "--holding", "real-arm"};
    const QString dlqr = "P by dlqr (";
    const QString doubling = "P by the doubling algorithm in this script (";
    QTest::newRow("paper, control package") << paper << true << dlqr;
    QTest::newRow("paper, no control package") << paper << false << doubling;
    QTest::newRow("damped above horizontal, control package") << damped << true << dlqr;
    QTest::newRow("damped above horizontal, no control package") << damped << false << doubling;
    // Q = 0 above horizontal: the doubling's P does not stabilize, Newton's iteration does.
    QTest::newRow("above horizontal, Q = 0, no control package")
        << QStringList{"--preset", "paper", "--setpoint", "2.5", "--q1", "0", "--q2", "0"} << false
        << QStringLiteral("P by the doubling algorithm in this script, then Newton from the "
                          "deadbeat gain (");
}

void TestCliCheckScripts::octavePasses() {
    QFETCH(QStringList, design);
    QFETCH(bool, control);
    QFETCH(QString, method);
    if (m_octave.isEmpty()) {
        QSKIP("octave is not installed (Debian: apt-get install octave octave-control)");
    }
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    if (!control) {
        env.insert("ARMTUNE_OCTAVE_NO_CONTROL", "1");
    }
    QByteArray out;
    checkPasses(design, "octave", m_octave, env,
                control ? m_octaveFigures : m_octaveNoControlFigures, &out);
    if (QTest::currentTestFailed()) {
        return;
    }
    if (control && !out.contains("P by dlqr")) {
        QSKIP("octave-control is not installed: the LQR was solved in the script "
              "(Debian: apt-get install octave-control)");
    }
    QVERIFY2(out.contains(method.toUtf8()), out.constData());
}

void TestCliCheckScripts::octaveCatchesAMismatch() {
    if (m_octave.isEmpty()) {
        QSKIP("octave is not installed (Debian: apt-get install octave octave-control)");
    }
    const QString path = m_dir.filePath("mismatch.m");
    QVERIFY(writeScript({"--preset", "paper"}, "octave", path));
    QVERIFY(writeAll(path, perturbed(readAll(path), "at_G = ", 1.0 + 1e-6)));
    const ScriptRun bad = runProgram(m_octave, {"--no-gui", "--norc", path});
    QCOMPARE(bad.exitCode, 1);
    QVERIFY2(bad.err.contains("ArmTune check FAILED: G(1,1) off by more than 1e-09 relative"),
             bad.err.constData());
    QVERIFY(bad.out.contains("<-- differs"));
}

QTEST_APPLESS_MAIN(TestCliCheckScripts)
#include "test_cli_check_scripts.moc"
