// armtune-cli as a scripting user meets it (issue 19, points 3-6, 8, 11-13): exit statuses
// and messages when a controller cannot be designed, warnings on every command, the sweep's
// condition columns, streaming and schedule, --output through links and devices, - for
// standard input and output, each command's help, the parser's messages, and the header's
// prefix, inputs and warnings.

#include "cli_run.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QSet>
#include <QTemporaryDir>
#include <QTest>

#include <sys/stat.h>
#include <unistd.h>

using armtune::test::json;
using armtune::test::Run;
using armtune::test::runCli;

namespace {

/// The paper's arm sampled at its first singular period (docs/method.md section 3): neither
/// the deadbeat nor the LQR can be designed.
const QString kSingularPeriod = QStringLiteral("0.47883553707136794");

/// runCli with `input` on standard input.
Run runCliWithInput(const QStringList& args, const QByteArray& input) {
    return runCli(args, &input);
}

QByteArray readAll(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

void writeAll(const QString& path, const QByteArray& data) {
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(data);
}

/// The CSV's rows as cells, split at commas (the cells tested here hold no quoted commas).
QList<QStringList> csvRows(const QByteArray& text) {
    QList<QStringList> rows;
    for (const QByteArray& line : text.trimmed().split('\n')) {
        rows.append(QString::fromUtf8(line).split(','));
    }
    return rows;
}

} // namespace

class TestCliScripting : public QObject {
    Q_OBJECT
private slots:
    void failedDesignExitsThree();
    void simulateBlamesTheDesign();
    void sweepCountsFailures();
    void everyCommandWarns();
    void sweepShowsConditioning();
    void sweepSchedule();
    void sweepLastPointIsExact();
    void sweepStreams();
    void outputFollowsLinks();
    void outputToDevicesAndDash();
    void longFileNames();
    void designFromStandardInput();
    void eachCommandHasItsHelp();
    void parserMessages_data();
    void parserMessages();
    void designFileMessages();
    void headerPrefix();
    void headerDescribesItself();
    void longSimulationIsAnnounced();
};

void TestCliScripting::failedDesignExitsThree() {
    const Run j = runCli({"design", "--period", kSingularPeriod, "--format", "json"});
    QCOMPARE(j.exitCode, 3);
    QVERIFY2(j.err.contains("the time-optimal (deadbeat) controller could not be designed: "
                            "the sampling period T = 0.4788355371 s is singular"),
             j.err.constData());
    QVERIFY(j.err.contains("the steady-state LQR could not be designed: no stabilizing"));
    // ... saying what the Riccati iterations reached (README, "Solver budgets").
    QVERIFY2(j.err.contains("; the doubling algorithm converged in "), j.err.constData());
    // The report is still written, with the errors in it.
    const QJsonObject report = json(j.out);
    QVERIFY(report["deadbeat"].toObject()["error"].toString().contains("singular"));
    // A header without gains is not written.
    const Run h = runCli({"design", "--period", kSingularPeriod, "--format", "header"});
    QCOMPARE(h.exitCode, 3);
    QVERIFY(h.out.isEmpty());
    QVERIFY(h.err.contains("the header needs every controller's gains; nothing written"));
    // Margins without a controller to give them.
    QCOMPARE(runCli({"margins", "--period", kSingularPeriod}).exitCode, 3);
    // A design that works exits 0 with nothing on stderr.
    const Run ok = runCli({"design", "--format", "json"});
    QCOMPARE(ok.exitCode, 0);
    QVERIFY2(ok.err.isEmpty(), ok.err.constData());
}

void TestCliScripting::simulateBlamesTheDesign() {
    const Run r = runCli({"simulate", "--period", kSingularPeriod, "--controller", "deadbeat"});
    QCOMPARE(r.exitCode, 3);
    QVERIFY(r.out.isEmpty());
    QVERIFY2(r.err.contains("simulate: the time-optimal (deadbeat) controller could not be "
                            "designed"),
             r.err.constData());
    QVERIFY(!r.err.contains("--controller"));
    // The uncontrolled arm needs no design.
    const Run none = runCli({"simulate", "--period", kSingularPeriod, "--controller", "none"});
    QCOMPARE(none.exitCode, 0);
    QVERIFY(none.out.contains("\nt,theta,omega,u\n")); // after the inputs' # lines
}

void TestCliScripting::sweepCountsFailures() {
    const QStringList args{"sweep", "--theta0", "0.5:0.5:1", "--period",
                           kSingularPeriod + ":0.5:3"};
    const Run r = runCli(args);
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.err.contains("sweep: at 1 of 3 grid points a controller could not be designed "
                            "(deadbeat at 1, LQR at 1)"),
             r.err.constData());
    const Run strict = runCli(args + QStringList{"--strict"});
    QCOMPARE(strict.exitCode, 3);
    QCOMPARE(strict.out, r.out); // the rows are written all the same
    QVERIFY(strict.err.contains("armtune-cli: error: sweep: at 1 of 3"));
}

void TestCliScripting::everyCommandWarns() {
    // Below the 0.0719 N m that holds the arm at the setpoint: design, simulate and plot say so.
    const QByteArray holding = "torque limit: u_max = 0.01 N m is below the";
    for (const QString& command : {QStringLiteral("design"), QStringLiteral("simulate")}) {
        const Run r = runCli({command, "--umax", "0.01"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.err.contains(holding), qPrintable(command + ": " + r.err));
    }
    QTemporaryDir dir;
    const Run plot = runCli({"plot", "--umax", "0.01", "--output", dir.filePath("u.png")});
    QCOMPARE(plot.exitCode, 0);
    QVERIFY2(plot.err.contains(holding), plot.err.constData());
    // A diverged response and a missing controller, in plot.
    const Run over = runCli({"plot", "--period", "0.4788355", "--output", dir.filePath("o.png")});
    QVERIFY2(over.err.contains("warning: Time-optimal (deadbeat), on the nonlinear arm: the "
                               "response diverged at t = 0.574603 s"),
             over.err.constData());
    // Only what the figure shows: --plant linear leaves the nonlinear arm's out.
    const Run linear = runCli(
        {"plot", "--period", "0.4788355", "--plant", "linear", "--output", dir.filePath("l.png")});
    QVERIFY2(!linear.err.contains("on the nonlinear arm: the response diverged"),
             linear.err.constData());
    const Run missing =
        runCli({"plot", "--period", kSingularPeriod, "--output", dir.filePath("m.png")});
    QCOMPARE(missing.exitCode, 3);
    QVERIFY(missing.err.contains("could not be designed"));
    QVERIFY(QFileInfo(dir.filePath("m.png")).size() > 0); // the figure of what there is
}

void TestCliScripting::sweepShowsConditioning() {
    // The grid: the deadbeat's K2 swings between -1.3e5 and 1.2e5 within 1e-7 s of a
    // singular period; each row says how ill-conditioned it is.
    const Run r = runCli({"sweep", "--theta0", "0.5:0.5:1", "--period", "0.4788355:0.4788356:5"});
    QCOMPARE(r.exitCode, 0);
    const QList<QStringList> rows = csvRows(r.out);
    const QStringList head = rows[0];
    QCOMPARE(
        head.join(','),
        QStringLiteral("theta0,setpoint,period,C1,steadyStateTorque,deadbeatK1,deadbeatK2,"
                       "deadbeatFeedForward,deadbeatConditionHGHScaled,lqrK1,lqrK2,lqrFeedForward,"
                       "lqrResidual,lqrStabilityMargin,warningCount,warnings,deadbeatError,"
                       "lqrError"));
    QCOMPARE(rows.size(), 6);
    const int cond = head.indexOf("deadbeatConditionHGHScaled");
    const int count = head.indexOf("warningCount");
    const int k2 = head.indexOf("deadbeatK2");
    int warned = 0;
    double largestK2 = 0.0;
    for (int i = 1; i < rows.size(); ++i) {
        largestK2 = std::max(largestK2, std::abs(rows[i][k2].toDouble()));
        if (!rows[i][cond].isEmpty()) {
            QVERIFY(rows[i][cond].toDouble() > 1e5); // every point is near singular
        }
        warned += rows[i][count].toInt() > 0 ? 1 : 0;
    }
    QVERIFY(largestK2 > 1e5);
    QVERIFY2(warned > 0, r.out.constData());
    QVERIFY(r.err.contains(QByteArray::number(warned) + " of 5 grid points have warnings"));
    // JSON has the same names.
    const Run j = runCli({"sweep", "--theta0", "0.5:0.5:1", "--period", "0.4788355:0.4788356:5",
                          "--format", "json"});
    const QJsonArray list = QJsonDocument::fromJson(j.out).array();
    QCOMPARE(list.size(), 5);
    const QJsonObject first = list[0].toObject();
    for (const QString& name : head) {
        QVERIFY2(first.contains(name), qPrintable(name));
    }
    QCOMPARE(first.size(), head.size());
}

void TestCliScripting::sweepSchedule() {
    // --schedule: each point holds the arm where it is linearized, as design does with
    // --setpoint X --theta0 X.
    const Run r = runCli({"sweep", "--theta0", "0.2:0.8:3", "--schedule", "--format", "json"});
    QCOMPARE(r.exitCode, 0);
    const QJsonArray list = QJsonDocument::fromJson(r.out).array();
    QCOMPARE(list.size(), 3);
    const QJsonObject mid = list[1].toObject();
    QCOMPARE(mid["setpoint"].toDouble(), 0.5);
    QCOMPARE(mid["theta0"].toDouble(), 0.5);
    const QJsonObject d =
        json(runCli({"design", "--setpoint", "0.5", "--theta0", "0.5", "--format", "json"}).out);
    const QJsonObject db = d["deadbeat"].toObject();
    QCOMPARE(mid["deadbeatK1"].toDouble(), db["K"].toArray()[0].toDouble());
    QCOMPARE(mid["deadbeatK2"].toDouble(), db["K"].toArray()[1].toDouble());
    // Without it the setpoint stays the design's (0.5 rad in the paper's example).
    const Run fixed = runCli({"sweep", "--theta0", "0.2:0.8:3", "--format", "json"});
    QCOMPARE(QJsonDocument::fromJson(fixed.out).array()[0].toObject()["setpoint"].toDouble(), 0.5);
}

void TestCliScripting::sweepLastPointIsExact() {
    // -1.5 + 2.8 * 7 / 7 is 1.2999999999999998 in doubles; the last point is TO itself.
    const Run r = runCli({"sweep", "--theta0", "-1.5:1.3:8"});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.out.trimmed().split('\n').last().startsWith("1.3,"), r.out.constData());
    const Run one = runCli({"sweep", "--theta0", "0:1:1"});
    QCOMPARE(one.exitCode, 2);
    QVERIFY2(one.err.contains("has one point, so FROM and TO must be equal"), one.err.constData());
    QCOMPARE(runCli({"sweep", "--theta0", "0.3:0.3:1"}).exitCode, 0);
}

void TestCliScripting::sweepStreams() {
    // The largest grid allowed: rows arrive while it runs, and memory stays bounded. (Before
    // streaming, 10^7 points took 3.7 GB and wrote nothing for minutes.)
    QProcess p;
    p.start(QStringLiteral(ARMTUNE_CLI_PATH),
            {"sweep", "--theta0", "-1:1:10000", "--period", "0.05:0.2:1000"});
    QVERIFY(p.waitForStarted());
    // Four blocks of 8192 rows out of 10^7: rows stream long before the grid is done. (No
    // time is asserted: under the sanitizers in Debug, beside the soak test, 90 000 rows took
    // 50 s; 30 000 take 0.3 s in the normal build.)
    constexpr qint64 wanted = 4 * 8192;
    QByteArray out;
    qint64 lines = 0;
    QElapsedTimer clock;
    clock.start();
    while (lines < wanted && clock.elapsed() < 240000 && p.state() == QProcess::Running) {
        p.waitForReadyRead(1000);
        const QByteArray chunk = p.readAllStandardOutput();
        lines += chunk.count('\n');
        if (out.size() < 4096) {
            out += chunk;
        }
    }
    // VmHWM: the peak resident memory so far.
    const QByteArray status = readAll(QStringLiteral("/proc/%1/status").arg(p.processId()));
    p.kill();
    p.waitForFinished();
    QVERIFY2(lines >= wanted, qPrintable(QString::number(lines) + " lines in 240 s"));
    QVERIFY(out.startsWith("theta0,setpoint,period,"));
    const QRegularExpressionMatch m =
        QRegularExpression("VmHWM:\\s+(\\d+) kB").match(QString::fromLatin1(status));
    QVERIFY2(m.hasMatch(), status.constData());
    const double megabytes = m.captured(1).toDouble() / 1024.0;
#if defined(__SANITIZE_ADDRESS__)
    const double limit = 400.0; // AddressSanitizer's shadow memory and quarantine
#else
    const double limit = 100.0;
#endif
    qInfo("sweep of 10^7 points: %lld rows in %lld ms, peak resident %.1f MB", lines,
          static_cast<long long>(clock.elapsed()), megabytes);
    QVERIFY2(megabytes < limit, qPrintable(QString::number(megabytes) + " MB"));
}

void TestCliScripting::outputFollowsLinks() {
    QTemporaryDir dir;
    const QString target = dir.filePath("target.csv");
    const QString link = dir.filePath("link.csv");
    writeAll(target, "old\n");
    QVERIFY(QFile::link(target, link));
    QCOMPARE(runCli({"simulate", "--output", link}).exitCode, 0);
    QVERIFY(QFileInfo(link).isSymLink());
    QVERIFY(readAll(target).contains("\nt,theta,omega,u\n"));
    // A dangling link creates its target.
    const QString dangling = dir.filePath("dangling.csv");
    QVERIFY(QFile::link(dir.filePath("new.csv"), dangling));
    QCOMPARE(runCli({"simulate", "--output", dangling}).exitCode, 0);
    QVERIFY(QFileInfo(dangling).isSymLink());
    QVERIFY(readAll(dir.filePath("new.csv")).contains("\nt,theta"));
    // No temporary file is left behind.
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden | QDir::System).size(), 4);
}

void TestCliScripting::outputToDevicesAndDash() {
    const QByteArray expected = runCli({"design", "--format", "csv"}).out;
    for (const QString& path :
         {QStringLiteral("-"), QStringLiteral("/dev/stdout"), QStringLiteral("/proc/self/fd/1")}) {
        const Run r = runCli({"design", "--format", "csv", "--output", path});
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(r.out, expected);
    }
    // Standard output redirected to a file: written there, the file stays the one opened
    // (before, /dev/stdout was renamed over with a new regular file).
    QTemporaryDir dir;
    const QString file = dir.filePath("out.csv");
    QProcess p;
    p.setStandardOutputFile(file);
    p.start(QStringLiteral(ARMTUNE_CLI_PATH),
            {"design", "--format", "csv", "--output", "/dev/stdout"});
    QVERIFY(p.waitForFinished(60000));
    QCOMPARE(p.exitCode(), 0);
    QCOMPARE(readAll(file), expected);
    // A FIFO is written in place.
    const QString fifo = dir.filePath("pipe");
    QCOMPARE(::mkfifo(fifo.toLocal8Bit().constData(), 0600), 0);
    QProcess writer;
    writer.start(QStringLiteral(ARMTUNE_CLI_PATH), {"design", "--format", "csv", "--output", fifo});
    QFile reader(fifo);
    QVERIFY(reader.open(QIODevice::ReadOnly));
    const QByteArray fromFifo = reader.readAll();
    QVERIFY(writer.waitForFinished(60000));
    QCOMPARE(writer.exitCode(), 0);
    QCOMPARE(fromFifo, expected);
    QVERIFY(QFileInfo(fifo).exists() && !QFileInfo(fifo).isFile());
    // plot needs a file name, --save cannot be standard output.
    QCOMPARE(runCli({"plot", "--output", "-"}).exitCode, 2);
    QCOMPARE(runCli({"design", "--save", "-"}).exitCode, 2);
}

void TestCliScripting::longFileNames() {
    QTemporaryDir dir;
    const QString name = QString(250, 'a') + ".csv"; // 254 bytes, within the 255 of a name
    const Run r = runCli({"simulate", "--output", dir.filePath(name)});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY(readAll(dir.filePath(name)).contains("\nt,theta"));
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(), 1);
}

void TestCliScripting::designFromStandardInput() {
    QTemporaryDir dir;
    const QString path = dir.filePath("d.json");
    QCOMPARE(runCli({"design", "--mass", "0.2", "--save", path}).exitCode, 0);
    const QByteArray fromFile = runCli({"design", "--design", path, "--format", "json"}).out;
    const Run r = runCliWithInput({"design", "--design", "-", "--format", "json"}, readAll(path));
    QCOMPARE(r.exitCode, 0);
    QCOMPARE(r.out, fromFile);
    const Run bad = runCliWithInput({"design", "--design", "-"}, "{\"format\": 1}");
    QCOMPARE(bad.exitCode, 2);
    QVERIFY2(bad.err.contains("--design: standard input: format: must be"), bad.err.constData());
}

void TestCliScripting::eachCommandHasItsHelp() {
    QSet<QByteArray> texts;
    for (const char* name : {"design", "simulate", "margins", "robustness", "sweep", "plot"}) {
        const QString c = QString::fromLatin1(name);
        const Run r = runCli({c, "--help"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.out.startsWith("Usage: armtune-cli " + c.toUtf8() + " "), r.out.constData());
        QVERIFY(r.out.contains("--mass KG"));   // the design options, with ranges
        QVERIFY(!r.out.contains("(default )")); // every option says its default
        texts.insert(r.out);
        QCOMPARE(runCli({"help", c}).out, r.out);
    }
    QCOMPARE(texts.size(), 6);
    const QByteArray design = runCli({"design", "--help"}).out;
    QVERIFY(design.contains("--prefix NAME"));
    // Options only a switch brings in say the value they start from, those off say their word.
    QVERIFY(design.contains("1/(rad s)^2 (default 1)\n"));
    QVERIFY(design.contains("anti-windup (default conditional)\n"));
    QVERIFY(design.contains("in [2, 200] points (default 9)\n"));
    QVERIFY(design.contains("kg, or same (default same)\n"));
    QVERIFY(runCli({"simulate", "--help"}).out.contains("the controller (default lqr)"));
    QVERIFY(runCli({"sweep", "--help"}).out.contains("at most 10000000 points"));
    QVERIFY(runCli({"robustness", "--help"}).out.contains("0 to 1024 (default 0: all cores)"));
    const QByteArray plot = runCli({"plot", "--help"}).out;
    QVERIFY(plot.contains("pixels in a PNG, points in a PDF"));
    const QByteArray all = runCli({"--help"}).out;
    QVERIFY(all.contains("[--format markdown|json|csv|latex|header|octave|python]"));
    QVERIFY(all.contains("[--output FILE] [--save DESIGN.json]\n  armtune-cli simulate"));
    QVERIFY(
        all.contains("[--format csv|json|markdown|latex] [--output FILE] [--save DESIGN.json]"));
    QVERIFY(all.contains("Exit status: 0 success; 2 bad input"));
}

void TestCliScripting::parserMessages_data() {
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("message");
    QTest::newRow("unknown flag last")
        << QStringList{"design", "--bogus"} << "unknown flag '--bogus' for design";
    QTest::newRow("a flag of another command")
        << QStringList{"design", "--controller", "lqr"} << "unknown flag '--controller' for design";
    QTest::newRow("switch with a value")
        << QStringList{"design", "--no-disturbances=yes"}
        << "--no-disturbances takes no value (got '--no-disturbances=yes')";
    QTest::newRow("after --") << QStringList{"design", "--", "x"}
                              << "unexpected argument 'x' after --";
    QTest::newRow("no command") << QStringList{}
                                << "missing command: design, simulate, margins, robustness, "
                                   "sweep, mintime, check, tune, explore, codegen or plot";
    QTest::newRow("grid too large") << QStringList{"sweep", "--theta0", "0:1:10000001"}
                                    << "must be a whole number in [1, 10000000]";
    QTest::newRow("grid FROM") << QStringList{"sweep", "--theta0", "x:1:3"}
                               << "FROM 'x' in 'x:1:3' is not a finite number";
    QTest::newRow("prefix without header")
        << QStringList{"design", "--prefix", "ARM2"} << "--prefix: names the header's constants";
    QTest::newRow("bad prefix") << QStringList{"design", "--format", "header", "--prefix", "arm"}
                                << "--prefix: 'arm' must be 1 to 32 upper-case letters";
    QTest::newRow("plot format") << QStringList{"plot", "--format", "csv", "--output", "x.png"}
                                 << "unknown flag '--format' for plot";
}

void TestCliScripting::parserMessages() {
    QFETCH(QStringList, args);
    QFETCH(QString, message);
    const Run r = runCli(args);
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains(message.toUtf8()), r.err.constData());
    // No message names an internal function ("designDeadbeat:", "sweepGains:").
    QVERIFY2(!QString::fromUtf8(r.err).contains(QRegularExpression("\\b[a-z]+[A-Z]\\w*: ")),
             r.err.constData());
    // `--` alone ends the flags.
    QCOMPARE(runCli({"design", "--format", "json", "--"}).exitCode, 0);
}

void TestCliScripting::designFileMessages() {
    QTemporaryDir dir;
    auto refuse = [&](const QByteArray& text) {
        const QString path = dir.filePath("f.json");
        writeAll(path, text);
        return QString::fromUtf8(runCli({"design", "--design", path}).err);
    };
    const QString missing = refuse("{\"format\": \"armtune-design\"}");
    QVERIFY2(missing.contains("version: missing"), qPrintable(missing));
    const QString text = refuse("{\"format\": \"armtune-design\", \"version\": \"3\"}");
    QVERIFY2(text.contains("version: must be a whole number, the format version (got a string)"),
             qPrintable(text));
    const QString array = refuse("{\"format\": \"armtune-design\", \"version\": 3, \"arm\": []}");
    QVERIFY2(array.contains("(got an array)"), qPrintable(array));
    const QString dup = refuse("{\"format\": \"armtune-design\",\n\"version\": 3,\n"
                               "\"arm\": {\"mass\": 0.1,\n\"mass\": 0.2}}");
    QVERIFY2(dup.contains("f.json:4: duplicate key \"mass\""), qPrintable(dup));
}

void TestCliScripting::headerPrefix() {
    const Run a = runCli({"design", "--format", "header", "--prefix", "ARM2"});
    QCOMPARE(a.exitCode, 0);
    QVERIFY(a.out.contains("#ifndef ARM2_GAINS_H"));
    QVERIFY(a.out.contains("#define ARM2_LQR_K1 "));
    QVERIFY(!a.out.contains("ARMTUNE_"));
    // Two designs in one C program and one C++ program, warning-free: the build compiles
    // tests/cli/two_headers.c and .cpp with -Wall -Wextra -Werror (test_header_two).
}

void TestCliScripting::headerDescribesItself() {
    // The header's comment carries the command line that designs it again: run it.
    const Run h = runCli({"design", "--format", "header", "--mass", "0.12", "--umax", "0.05",
                          "--disturbance", "2:0.05Nm/0.3", "--initial-angle", "0.1"});
    QCOMPARE(h.exitCode, 0);
    const QString text = QString::fromUtf8(h.out);
    const int start = text.indexOf("armtune-cli design ");
    const int end = text.indexOf("--format header", start);
    QVERIFY(start > 0 && end > start);
    QString line = text.mid(start, end - start);
    line.replace(QRegularExpression("\\n \\*\\s+"), " ");
    QStringList args = line.split(' ', Qt::SkipEmptyParts).mid(1);
    QVERIFY(args.contains("--umax") && args.contains("2:0.05Nm/0.3"));
    const Run again = runCli(args + QStringList{"--format", "header"});
    QCOMPARE(again.exitCode, 0);
    QCOMPARE(again.out, h.out);
    // And its warnings: 0.05 N m cannot hold the 0.12 kg arm.
    QVERIFY2(text.contains(" * Warnings (as armtune-cli design prints them):\n * - torque limit:"),
             qPrintable(text));
}

void TestCliScripting::longSimulationIsAnnounced() {
    // 3 x 10^5 samples: the note comes before the work; at the default 90 samples, none.
    const Run r = runCli({"simulate", "--duration", "3000", "--period", "0.01", "--controller",
                          "none", "--output", "/dev/null"});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.err.contains("note: 300000 samples (--duration / --period) x 1 response"),
             r.err.constData());
    QVERIFY(runCli({"simulate"}).err.isEmpty());
}

QTEST_GUILESS_MAIN(TestCliScripting)
#include "test_cli_scripting.moc"
