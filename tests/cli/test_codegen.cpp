// armtune-cli codegen (README.md, "Controller code"; docs/method.md section 13): the generated C
// compiles under cc -std=c99 -Wall -Wextra -Werror -pedantic in float and double, and run over
// its test vectors it returns simulate()'s torques: in double to the last bit, in float within
// 4 ulp of the law's own scale. Plus its bad input, its failed writes and the C++ view of the
// header.

#include "cli_run.h"

#include "arm_model.h"
#include "codegen.h"
#include "control_law.h"
#include "design.h"
#include "design_file.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace armtune;
using armtune::test::Run;
using armtune::test::runCli;

namespace {

const QString kCc = QStringLiteral(ARMTUNE_C_COMPILER);
const QString kCxx = QStringLiteral(ARMTUNE_CXX_COMPILER);
const QString kHarness = QStringLiteral(ARMTUNE_CODEGEN_HARNESS);

/// Runs a program; its exit code (-1 when it did not finish or crashed) and merged output.
int runProgram(const QString& program, const QStringList& args, QByteArray* output = nullptr) {
    QProcess p;
    p.setProcessChannelMode(QProcess::MergedChannels);
    p.start(program, args);
    if (!p.waitForFinished(120000) || p.exitStatus() != QProcess::NormalExit) {
        p.kill();
        return -1;
    }
    if (output) {
        *output = p.readAll();
    }
    return p.exitCode();
}

/// The rows of test_vectors.csv.
std::vector<TestVector> readVectors(const QString& path) {
    QFile f(path);
    std::vector<TestVector> rows;
    if (!f.open(QIODevice::ReadOnly)) {
        return rows;
    }
    const QList<QByteArray> lines = f.readAll().split('\n');
    if (lines.isEmpty() || lines[0] != "theta,omega,torque") {
        return rows;
    }
    for (int i = 1; i < lines.size(); ++i) {
        const QList<QByteArray> cells = lines[i].split(',');
        if (cells.size() == 3) {
            rows.push_back({cells[0].toDouble(), cells[1].toDouble(), cells[2].toDouble()});
        }
    }
    return rows;
}

/// The sum of the magnitudes of the terms the law adds at sample k (its feed-forward, each
/// gain times its state, its past torques, its integral): the scale at which a precision's
/// rounding acts, whatever the cancellation between them.
double termScale(const ControlLaw& law, std::size_t k, const Eigen::Vector2d& x,
                 const LawState& s) {
    switch (law.kind) {
    case LawKind::Table:
        return k < law.size ? std::abs(law.feedForward[k]) + std::abs(law.gains[k](0) * x(0)) +
                                  std::abs(law.gains[k](1) * x(1))
                            : std::abs(law.after);
    case LawKind::Integral:
        // u^ + K1 theta^ - K1 theta + K2 omega^ - K2 omega - Ki z: the measured and the
        // reference states are terms of their own (each is rounded to the precision).
        return std::abs(s.referenceTorque) +
               std::abs(law.gain(0)) * (std::abs(x(0)) + std::abs(s.reference[0])) +
               std::abs(law.gain(1)) * (std::abs(x(1)) + std::abs(s.reference[1])) +
               std::abs(law.integralGain * s.integral);
    default: {
        double scale =
            std::abs(law.constant) + std::abs(law.gain(0) * x(0)) + std::abs(law.gain(1) * x(1));
        for (int j = 0; j < law.memory; ++j) {
            scale += std::abs(law.memoryGain[j] * s.memory[j]);
        }
        return scale;
    }
    }
}

/// One unit in the last place of a float at the magnitude of x (x > 0, normal).
double floatUlp(double x) { return std::ldexp(1.0, std::ilogb(x) - 23); }

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

} // namespace

class TestCodegen : public QObject {
    Q_OBJECT
private slots:
    void vectorsReproducedInC();
    void headerWorksFromCpp();
    void rejectsBadInput();
    void failedWriteKeepsFiles();
    void jsonSummary();
};

void TestCodegen::vectorsReproducedInC() {
    QTemporaryDir dir;
    const QStringList cases[] = {
        {}, // the paper's example: no limit, ideal sensor
        // the limit clips, a computation delay of half a period, an encoder, noise and the
        // backward-difference velocity
        {"--umax", "0.15", "--delay", "0.05", "--encoder-counts", "4096", "--noise", "1e-4",
         "--velocity", "difference"},
        // 2.5 periods of delay (three past torques), the LQI without anti-windup, a heavier
        // real arm with friction
        {"--umax", "0.12", "--delay", "0.25", "--anti-windup", "off", "--true-mass", "0.12",
         "--friction", "0.01"},
        // another arm: its own mass, length, period and weights, from theta = 0.2 moving
        {"--mass",
         "0.3",
         "--length",
         "0.5",
         "--period",
         "0.02",
         "--q1",
         "50",
         "--r",
         "0.1",
         "--setpoint",
         "1.2",
         "--initial-angle",
         "0.2",
         "--initial-velocity",
         "-0.5",
         "--horizon",
         "40",
         "--umax",
         "1.5",
         "--duration",
         "4"}};
    const char* controllers[] = {"deadbeat",       "lqr",      "lqr-finite", "lqi",
                                 "deadbeat-delay", "lqr-delay"};
    int runs = 0;
    std::size_t saturated = 0, samples = 0;
    double worstFloat = 0.0; // in ulp of the law's scale
    for (std::size_t c = 0; c < std::size(cases); ++c) {
        for (const char* controller : controllers) {
            for (const char* precision : {"double", "float"}) {
                const QString name = QStringLiteral("c%1-%2-%3").arg(c).arg(controller, precision);
                const QString out = dir.filePath(name);
                const QString design = out + ".json";
                const Run gen =
                    runCli(QStringList{"codegen", "--controller", controller, "--precision",
                                       precision, "--output", out, "--save", design} +
                           cases[c]);
                QVERIFY2(gen.exitCode == 0, qPrintable(name + ": " + gen.err));
                QByteArray log;
                QVERIFY2(
                    runProgram(kCc,
                               {"-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-I" + out,
                                kHarness, out + "/armtune_controller.c", "-o", out + "/run"},
                               &log) == 0,
                    qPrintable(name + ": " + log));
                QVERIFY2(log.isEmpty(), qPrintable(name + ": " + log)); // not a warning
                QByteArray printed;
                QCOMPARE(runProgram(out + "/run", {out + "/test_vectors.csv"}, &printed), 0);
                const std::vector<TestVector> rows = readVectors(out + "/test_vectors.csv");
                const QList<QByteArray> lines = printed.trimmed().split('\n');
                QVERIFY2(rows.size() > 40, qPrintable(name));
                QCOMPARE(static_cast<std::size_t>(lines.size()), rows.size());

                // The law replayed in C++ over the same measured states: the scale of its
                // terms at each sample, and whether the limit clipped.
                const DesignInput in = readDesignFile(design.toStdString());
                const Design d = computeDesign(in);
                const Controller which = parseController(controller);
                const ControlLaw law = controlLaw(in, d, which);
                LawState state;
                law.start(
                    state,
                    holdingTorque(in.arm, d.model, in.simulation.initialAngle,
                                  HoldingTorque::RealArm),
                    Eigen::Vector2d(in.simulation.initialAngle, in.simulation.initialVelocity));
                for (std::size_t k = 0; k < rows.size(); ++k) {
                    const Eigen::Vector2d x(rows[k].theta, rows[k].omega);
                    const double scale = termScale(law, k, x, state);
                    const double raw = law.torque(k, x, state);
                    const double applied =
                        in.simulation.limitTorque
                            ? std::clamp(raw, -in.simulation.maxTorque, in.simulation.maxTorque)
                            : raw;
                    law.update(state, x, raw, applied);
                    QVERIFY2(sameBits(applied, rows[k].torque),
                             qPrintable(name + QStringLiteral(": the vectors are not the law at "
                                                              "k = %1")
                                                   .arg(k)));
                    const QList<QByteArray> cells = lines[static_cast<int>(k)].split(' ');
                    QCOMPARE(cells.size(), 2);
                    const double got = cells[0].toDouble();
                    const bool clipped = raw != applied;
                    QCOMPARE(cells[1].toInt(), clipped ? 1 : 0);
                    saturated += clipped ? 1 : 0;
                    if (std::strcmp(precision, "double") == 0) {
                        QVERIFY2(sameBits(got, rows[k].torque),
                                 qPrintable(name + QStringLiteral(": k = %1: %2 != %3")
                                                       .arg(k)
                                                       .arg(got, 0, 'g', 17)
                                                       .arg(rows[k].torque, 0, 'g', 17)));
                    } else {
                        const double ulps = std::abs(got - rows[k].torque) / floatUlp(scale);
                        worstFloat = std::max(worstFloat, ulps);
                        QVERIFY2(ulps <= 4.0, qPrintable(name + QStringLiteral(": k = %1: %2 "
                                                                               "ulp")
                                                                    .arg(k)
                                                                    .arg(ulps)));
                    }
                }
                samples += rows.size();
                ++runs;
            }
        }
    }
    QCOMPARE(runs, 48);
    QVERIFY(saturated > 0); // the limit's branch was exercised
    qInfo("%d generated controllers compiled and run over %zu samples (%zu clipped): double "
          "bit for bit, float within %.2f ulp of the law's scale",
          runs, samples, saturated, worstFloat);
}

void TestCodegen::headerWorksFromCpp() {
    // The header declares the interface extern "C": a C++17 program calls the C object.
    QTemporaryDir dir;
    const QString out = dir.filePath("lqi");
    QCOMPARE(runCli({"codegen", "--controller", "lqi", "--umax", "0.15", "--output", out}).exitCode,
             0);
    QByteArray log;
    QVERIFY2(runProgram(kCc,
                        {"-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-c",
                         out + "/armtune_controller.c", "-o", out + "/controller.o"},
                        &log) == 0,
             log.constData());
    QVERIFY2(
        runProgram(kCxx,
                   {"-std=c++17", "-Wall", "-Wextra", "-Werror", "-pedantic", "-x", "c++",
                    "-I" + out, kHarness, "-x", "none", out + "/controller.o", "-o", out + "/run"},
                   &log) == 0,
        log.constData());
    QByteArray printed;
    QCOMPARE(runProgram(out + "/run", {out + "/test_vectors.csv"}, &printed), 0);
    const std::vector<TestVector> rows = readVectors(out + "/test_vectors.csv");
    const QList<QByteArray> lines = printed.trimmed().split('\n');
    QCOMPARE(static_cast<std::size_t>(lines.size()), rows.size());
    for (std::size_t k = 0; k < rows.size(); ++k) {
        QVERIFY(sameBits(lines[static_cast<int>(k)].split(' ')[0].toDouble(), rows[k].torque));
    }
}

void TestCodegen::rejectsBadInput() {
    QTemporaryDir dir;
    const QString out = dir.filePath("x");
    const Run none = runCli({"codegen", "--output", out});
    QCOMPARE(none.exitCode, 2);
    QVERIFY(none.err.contains("--controller: codegen needs the controller to write: "
                              "--controller deadbeat, lqr, lqr-finite, lqi, deadbeat-delay or "
                              "lqr-delay"));
    const Run minTime =
        runCli({"codegen", "--controller", "min-time", "--umax", "0.15", "--output", out});
    QCOMPARE(minTime.exitCode, 2);
    QVERIFY(minTime.err.contains("--controller: min-time has no C form; codegen writes deadbeat"));
    const Run unknown = runCli({"codegen", "--controller", "pid", "--output", out});
    QCOMPARE(unknown.exitCode, 2);
    QVERIFY(unknown.err.contains("unknown controller 'pid'"));
    const Run precision =
        runCli({"codegen", "--controller", "lqr", "--precision", "half", "--output", out});
    QCOMPARE(precision.exitCode, 2);
    QVERIFY(precision.err.contains("--precision: unknown precision 'half' (valid: float, "
                                   "double)"));
    const Run noOutput = runCli({"codegen", "--controller", "lqr"});
    QCOMPARE(noOutput.exitCode, 2);
    QVERIFY(noOutput.err.contains("--output: codegen needs --output DIR"));
    const Run stdoutOut = runCli({"codegen", "--controller", "lqr", "--output", "-"});
    QCOMPARE(stdoutOut.exitCode, 2);
    const Run format =
        runCli({"codegen", "--controller", "lqr", "--format", "csv", "--output", out});
    QCOMPARE(format.exitCode, 2);
    QVERIFY(format.err.contains("--format: codegen reports"));
    const Run field = runCli({"codegen", "--controller", "lqr", "--mass", "-1", "--output", out});
    QCOMPARE(field.exitCode, 2);
    QVERIFY(field.err.contains("--mass"));
    QVERIFY(!QFileInfo::exists(out)); // nothing was created by any of them
}

void TestCodegen::failedWriteKeepsFiles() {
    QTemporaryDir dir;
    // The folder cannot be made: its parent is a file.
    QFile plain(dir.filePath("plain"));
    QVERIFY(plain.open(QIODevice::WriteOnly));
    plain.close();
    const Run parent =
        runCli({"codegen", "--controller", "lqr", "--output", plain.fileName() + "/code"});
    QCOMPARE(parent.exitCode, 2);
    QVERIFY(parent.err.contains("--output: cannot create the folder"));
    // A folder with an earlier export, whose test_vectors.csv cannot be replaced (it is a
    // folder): nothing is written, the earlier header and source stay as they were.
    const QString out = dir.filePath("code");
    QCOMPARE(runCli({"codegen", "--controller", "lqr", "--output", out}).exitCode, 0);
    QFile header(out + "/armtune_controller.h");
    QVERIFY(header.open(QIODevice::ReadOnly));
    const QByteArray before = header.readAll();
    header.close();
    QVERIFY(QFile::remove(out + "/test_vectors.csv"));
    QVERIFY(QDir(out).mkdir("test_vectors.csv"));
    const Run blocked =
        runCli({"codegen", "--controller", "deadbeat", "--output", out}); // another law
    QCOMPARE(blocked.exitCode, 2);
    QVERIFY2(blocked.err.contains("test_vectors.csv"), blocked.err.constData());
    QVERIFY(header.open(QIODevice::ReadOnly));
    QCOMPARE(header.readAll(), before);
    QCOMPARE(QDir(out).entryList(QDir::Files | QDir::Hidden).size(), 2); // no temporary left
}

void TestCodegen::jsonSummary() {
    QTemporaryDir dir;
    const QString out = dir.filePath("db");
    const Run r = runCli({"codegen", "--controller", "deadbeat", "--umax", "0.15", "--precision",
                          "float", "--format", "json", "--output", out});
    QCOMPARE(r.exitCode, 0);
    const QJsonObject j = armtune::test::json(r.out);
    QCOMPARE(j["controller"].toString(), QStringLiteral("deadbeat"));
    QCOMPARE(j["precision"].toString(), QStringLiteral("float"));
    QCOMPARE(j["samples"].toInt(), 91);          // 9 s at T = 0.1 s, k = 0 ... 90
    QVERIFY(j["saturatedSamples"].toInt() >= 1); // the deadbeat's first torque is clipped
    const QJsonArray files = j["files"].toArray();
    QCOMPARE(files.size(), 3);
    for (const QJsonValue& f : files) {
        QCOMPARE(QFileInfo(f["path"].toString()).size(), f["bytes"].toInteger());
    }
    QFile header(out + "/armtune_controller.h");
    QVERIFY(header.open(QIODevice::ReadOnly));
    const QByteArray text = header.readAll().replace("\n *     ", " ");
    QVERIFY(text.contains("typedef float armtune_real;"));
    QVERIFY(text.contains("#define ARMTUNE_CONTROLLER_MAX_TORQUE 0.15f /* N m */"));
    // The command line that generates it again (wrapped in the comment).
    QVERIFY(text.contains("--controller deadbeat"));
    QVERIFY(text.contains("--precision float"));
    QVERIFY(text.contains("--umax 0.14999999999999999"));
}

QTEST_APPLESS_MAIN(TestCodegen)
#include "test_codegen.moc"
