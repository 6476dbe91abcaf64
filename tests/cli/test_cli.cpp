// armtune-cli as a process: outputs, formats, exit codes and the one-line errors (the real
// arm's and the studies' commands are in test_cli_studies.cpp).

#include "compare.h"

#include <QDir>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include "cli_run.h"

using armtune::test::csvData;
using armtune::test::json;
using armtune::test::Run;
using armtune::test::runCli;

class TestCli : public QObject {
    Q_OBJECT
private slots:
    void designJsonPaper();
    void designJsonTheta0Zero();
    void designFlagsOverridePreset();
    void designFormats();
    void designFromFile();
    void singularPeriodKeepsLqr();
    void finiteHorizonThatEndsTooSoonIsSaid();
    void warningsSayWhatIsNotFinite();
    void simulateCsv();
    void simulateNonlinearFine();
    void helpAndVersion();
    void badInput_data();
    void badInput();
    void outputFailures();
    void outputFile();
    void saveDesignRoundTrip();
    void sweepMatchesDesign();
    void sweepRefusesBadGrids();
    void plotFormats();
    void plotFailures();
    void headerFormat();
    void torqueDisturbanceFlags();
};

void TestCli::designJsonPaper() {
    const Run r = runCli({"design", "--format", "json"});
    QCOMPARE(r.exitCode, 0);
    QVERIFY(r.err.isEmpty());
    const QJsonObject j = json(r.out);
    // docs/method.md section 4, paper's example.
    ARMTUNE_COMPARE_REL(j["model"].toObject()["C1"].toDouble(), 43.04542466, 1e-9);
    ARMTUNE_COMPARE_REL(j["model"].toObject()["G"].toArray()[0].toArray()[1].toDouble(),
                        0.09297859850, 1e-9);
    ARMTUNE_COMPARE_REL(j["deadbeat"].toObject()["K"].toArray()[1].toDouble(), 0.04250701642, 1e-9);
    ARMTUNE_COMPARE_REL(j["deadbeat"].toObject()["feedForward"].toDouble(), 0.1646053254, 1e-9);
    ARMTUNE_COMPARE_REL(j["lqr"].toObject()["K"].toArray()[0].toDouble(), -0.07196384809, 1e-9);
    ARMTUNE_COMPARE_REL(j["lqr"].toObject()["K"].toArray()[1].toDouble(), 0.02912818067, 1e-9);
    QVERIFY(j["lqr"].toObject()["residual"].toDouble() < 1e-12);
    QCOMPARE(j["lqr"].toObject()["P"].toArray().size(), 2);
    QCOMPARE(j["deadbeat"].toObject()["poles"].toArray().size(), 2);
    // Conditioning: the example is well conditioned, so no warnings.
    const QJsonObject c = j["conditioning"].toObject();
    const double cond = c["deadbeat"].toObject()["conditionHGHScaled"].toDouble();
    QVERIFY2(cond > 1.0 && cond < 10.0, qPrintable(QString::number(cond)));
    QVERIFY(c["deadbeat"].toObject()["twoStepResidual"].toDouble() < 1e-15);
    QVERIFY(c["lqr"].toObject()["errorEstimate"].toDouble() < 1e-13);
    ARMTUNE_COMPARE_REL(c["lqr"].toObject()["stabilityMargin"].toDouble(), 1.0 - 0.8115616905,
                        1e-9);
    QVERIFY(j["warnings"].toArray().isEmpty());
}

void TestCli::designJsonTheta0Zero() {
    const Run r = runCli({"design", "--preset", "paper-theta0-zero", "--format", "json"});
    QCOMPARE(r.exitCode, 0);
    const QJsonObject j = json(r.out);
    // docs/method.md section 4, second regression case.
    ARMTUNE_COMPARE_REL(j["model"].toObject()["C1"].toDouble(), 49.05, 1e-9);
    ARMTUNE_COMPARE_REL(j["deadbeat"].toObject()["feedForward"].toDouble(), 0.1593115156, 1e-9);
    ARMTUNE_COMPARE_REL(j["lqr"].toObject()["K"].toArray()[0].toDouble(), -0.08969977534, 1e-9);
    QVERIFY(!j.contains("paper")); // the printed numbers are for the other reading
}

void TestCli::designFlagsOverridePreset() {
    // --theta0 0 on the paper preset is the theta0 = 0 case; --gravity 0 makes C1 = 0.
    const Run a = runCli({"design", "--theta0=0", "--format", "json"});
    ARMTUNE_COMPARE_REL(json(a.out)["deadbeat"].toObject()["K"].toArray()[0].toDouble(),
                        0.1686230312, 1e-9);
    const Run b = runCli({"design", "--gravity", "0", "--format", "json"});
    QCOMPARE(b.exitCode, 0);
    const QJsonObject j = json(b.out);
    ARMTUNE_COMPARE_ABS(j["model"].toObject()["C1"].toDouble(), 0.0, 0.0);
    ARMTUNE_COMPARE_REL(j["deadbeat"].toObject()["K"].toArray()[0].toDouble(), 1.0 / (327 * 0.01),
                        1e-12);
    const Run c =
        runCli({"design", "--mass",    "0.2",      "--length",  "0.5", "--period",   "0.05",
                "--q1",   "10",        "--q2",     "0.5",       "--r", "2",          "--setpoint",
                "1",      "--damping", "0.01",     "--horizon", "30",  "--duration", "4",
                "--umax", "2",         "--format", "json"});
    QCOMPARE(c.exitCode, 0);
    const QJsonObject in = json(c.out)["input"].toObject();
    ARMTUNE_COMPARE_ABS(in["arm"].toObject()["mass"].toDouble(), 0.2, 0.0);
    ARMTUNE_COMPARE_ABS(in["arm"].toObject()["damping"].toDouble(), 0.01, 0.0);
    ARMTUNE_COMPARE_ABS(in["simulation"].toObject()["maxTorque"].toDouble(), 2.0, 0.0);
    QCOMPARE(in["simulation"].toObject()["limitTorque"].toBool(), true);
    QCOMPARE(in["horizon"].toInt(), 30);
    ARMTUNE_COMPARE_REL(json(c.out)["model"].toObject()["C2"].toDouble(), 3.0 / (0.2 * 0.25),
                        1e-15);
}

void TestCli::designFormats() {
    const Run md = runCli({"design"});
    QCOMPARE(md.exitCode, 0);
    QVERIFY(md.out.startsWith("# ArmTune design"));
    QVERIFY(md.out.contains("| K1 | -0.07196384809 | N m/rad |"));
    const Run csv = runCli({"design", "--format", "csv"});
    QVERIFY(csv.out.startsWith("section,quantity,value,unit\n"));
    const Run tex = runCli({"design", "--format", "latex"});
    QVERIFY(tex.out.contains("\\begin{longtable}"));
}

void TestCli::designFromFile() {
    QTemporaryDir dir;
    const QString path = dir.filePath("d.json");
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(
        R"({"format": "armtune-design", "version": 1, "linearization": "theta0", "theta0": 0})");
    f.close();
    const Run r = runCli({"design", "--design", path, "--format", "json"});
    QCOMPARE(r.exitCode, 0);
    ARMTUNE_COMPARE_REL(json(r.out)["model"].toObject()["C1"].toDouble(), 49.05, 1e-9);
}

void TestCli::singularPeriodKeepsLqr() {
    const Run r = runCli({"design", "--period", "0.4788355371", "--format", "json"});
    QCOMPARE(r.exitCode, 3); // the deadbeat could not be designed (issue 19.3)
    QVERIFY(r.err.contains("armtune-cli: error: the time-optimal (deadbeat) controller could not "
                           "be designed: the sampling period T = 0.4788355371 s is singular"));
    const QJsonObject j = json(r.out);
    QVERIFY(j["deadbeat"].toObject()["error"].toString().contains("nearest singular periods"));
    QCOMPARE(j["lqr"].toObject()["K"].toArray().size(), 2);
    // The LQR exists but is barely stable there (pole -0.9999999994): a warning on stderr, one
    // line each, and in the report.
    QVERIFY2(
        r.err.contains("armtune-cli: warning: LQR: a closed-loop pole is at |z| = 0.999999999"),
        r.err.constData());
    QVERIFY(r.err.contains("warning: LQR: the Riccati solution P is accurate to about"));
    QCOMPARE(j["warnings"].toArray().size(), 2);
    QVERIFY(j["conditioning"].toObject()["lqr"].toObject()["stabilityMargin"].toDouble() < 1e-9);
    const Run s = runCli({"simulate", "--period", "0.4788355371", "--controller", "deadbeat"});
    QCOMPARE(s.exitCode, 3);
    // In the user's words, without core's function names (issue 11.19), and without blaming
    // --controller (issue 19.3).
    QVERIFY2(s.err.contains("simulate: the time-optimal (deadbeat) controller could not be "
                            "designed: the sampling period T = 0.4788355371 s is singular"),
             s.err.constData());
    QVERIFY(!s.err.contains("--controller") && !s.err.contains("Deadbeat("));
    QCOMPARE(s.err.count('\n'), 1);
}

void TestCli::finiteHorizonThatEndsTooSoonIsSaid() {
    // Issue 11.21: at T = 0.01 the N = 100 samples of the finite horizon end at 1 s, long
    // before the response settles (it overshoots and never does): a warning says so. At the
    // paper's T = 0.1 they reach past the 9 s, and at N = 900 they reach the end: none.
    const Run shortHorizon = runCli({"design", "--period", "0.01", "--format", "json"});
    QCOMPARE(shortHorizon.exitCode, 0);
    QVERIFY2(shortHorizon.err.contains("warning: LQR, finite horizon: its N = 100 samples end at "
                                       "1 s, before the response on the linear model and the "
                                       "nonlinear arm has settled"),
             shortHorizon.err.constData());
    for (const QStringList& args :
         {QStringList{"design"}, QStringList{"design", "--period", "0.01", "--horizon", "900"}}) {
        const Run r = runCli(args);
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(!r.err.contains("finite horizon"), r.err.constData());
    }
}

void TestCli::warningsSayWhatIsNotFinite() {
    // Issue 11, point 24: a heavy free mass (theta_0 = pi/2) with cheap weights puts the LQR's
    // two poles near 1, where the DARE's Stein operator is singular to working precision; a
    // tiny arm above horizontal with T = 2 s makes cond([H GH]) 1.6e51. Neither may print
    // "inf" or "-35 of 16 digits", on stderr, in the JSON warnings or in the report rows.
    const QRegularExpression notFinite(QStringLiteral("\\b(nan|inf)\\b"),
                                       QRegularExpression::CaseInsensitiveOption);
    const Run lqr = runCli({"design", "--format", "json", "--mass", "1000", "--length", "10",
                            "--period", "2", "--q1", "1e-6", "--q2", "1e-6", "--r", "1e6",
                            "--theta0", "1.5707963267948966", "--setpoint", "1.5707963267948966"});
    QCOMPARE(lqr.exitCode, 0);
    QVERIFY2(lqr.err.contains("armtune-cli: warning: LQR: the Riccati solution P may have no "
                              "correct digits (residual 1.1e-16; the condition number is too "
                              "large to estimate)"),
             lqr.err.constData());
    QVERIFY2(!QString::fromUtf8(lqr.err).contains(notFinite), lqr.err.constData());
    const QJsonObject j = json(lqr.out);
    const QJsonObject cond = j["conditioning"].toObject()["lqr"].toObject();
    QVERIFY(cond["dareCondition"].isNull() && cond["errorEstimate"].isNull()); // README: null
    QVERIFY(cond["stabilityMargin"].toDouble() > 0.0);
    for (const QJsonValue& w : j["warnings"].toArray()) {
        QVERIFY2(!w.toString().contains(notFinite), qPrintable(w.toString()));
    }
    const QStringList args = {"design", "--mass",   "0.001",   "--length",   "0.01",   "--period",
                              "2",      "--q1",     "1e6",     "--q2",       "1e6",    "--r",
                              "1e6",    "--theta0", "3.14159", "--setpoint", "3.14159"};
    const Run db = runCli(args);
    QCOMPARE(db.exitCode, 3); // the finite horizon's recursion overflows there
    QVERIFY(db.err.contains("error: the finite-horizon LQR could not be designed: the Riccati "
                            "recursion of the finite horizon overflowed"));
    QVERIFY2(db.err.contains("armtune-cli: warning: deadbeat: cond([H GH]) = 1.56e+51 (scaled "
                             "state): the gains keep no correct digits"),
             db.err.constData());
    QVERIFY2(!db.err.contains(" of 16 digits") && !QString::fromUtf8(db.err).contains(notFinite),
             db.err.constData());
    QVERIFY2(db.out.contains("| LQR DARE condition | too large to estimate |  |\n"),
             db.out.constData());
    QVERIFY2(!QString::fromUtf8(db.out).contains(notFinite), db.out.constData());
    // The header needs the finite horizon too, whose recursion stays finite for N = 5.
    QCOMPARE(runCli(QStringList(args) << "--format"
                                      << "header")
                 .exitCode,
             3);
    const Run header = runCli(QStringList(args) << "--format"
                                                << "header"
                                                << "--horizon"
                                                << "5");
    QCOMPARE(header.exitCode, 0);
    QVERIFY(header.out.contains("#define ARMTUNE_LQR_HORIZON 5"));
    QVERIFY2(!QString::fromUtf8(header.out).contains(notFinite), header.out.constData());
}

void TestCli::simulateCsv() {
    const Run r = runCli({"simulate", "--controller", "deadbeat", "--plant", "linear"});
    QCOMPARE(r.exitCode, 0);
    QVERIFY(r.out.startsWith("# ArmTune ")); // the inputs first
    const QList<QByteArray> lines = csvData(r.out).trimmed().split('\n');
    QCOMPARE(lines[0], QByteArray("t,theta,omega,u"));
    QCOMPARE(lines.size(), 92);
    const QList<QByteArray> at2T = lines[3].split(',');
    ARMTUNE_COMPARE_ABS(at2T[0].toDouble(), 0.2, 1e-15);
    ARMTUNE_COMPARE_ABS(at2T[1].toDouble(), 0.5, 1e-12);
    ARMTUNE_COMPARE_ABS(at2T[2].toDouble(), 0.0, 1e-11);
}

void TestCli::simulateNonlinearFine() {
    const Run r = runCli({"simulate", "--plant", "nonlinear", "--controller", "none", "--format",
                          "json", "--no-disturbances", "--duration", "1"});
    QCOMPARE(r.exitCode, 0);
    const QJsonObject j = json(r.out);
    QCOMPARE(j["controller"].toString(), QStringLiteral("none"));
    QCOMPARE(j["theta"].toArray().size(), 11);
    const Run d = runCli({"simulate", "--disturbance", "0.5:10%", "--disturbance", "0.8:0.01rad",
                          "--duration", "1"});
    QCOMPARE(d.exitCode, 0);
}

void TestCli::helpAndVersion() {
    const Run h = runCli({"--help"});
    QCOMPARE(h.exitCode, 0);
    QVERIFY(h.out.contains("Usage:"));
    QVERIFY(h.out.contains("--controller none|deadbeat|lqr|lqr-finite"));
    const Run h2 = runCli({"design", "--help"});
    QCOMPARE(h2.exitCode, 0);
    const Run v = runCli({"--version"});
    QCOMPARE(v.exitCode, 0);
    QVERIFY(v.out.startsWith("armtune-cli 0."));
}

void TestCli::badInput_data() {
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("message");
    auto row = [](const char* name, const QStringList& args, const char* msg) {
        QTest::newRow(name) << args << QString::fromLatin1(msg);
    };
    row("no command", {}, "missing command");
    row("unknown command", {"fly"}, "unknown command 'fly'");
    row("unknown flag", {"design", "--masss", "1"}, "unknown flag '--masss'");
    row("missing value", {"design", "--mass"}, "--mass: missing value");
    row("not a number", {"design", "--mass", "abc"}, "--mass: 'abc' is not a number");
    row("empty", {"design", "--mass", ""}, "--mass: '' is not a number");
    row("neither a number nor same", {"design", "--true-mass", "sam"},
        "--true-mass: 'sam' is not a number (nor 'same')");
    row("nan", {"design", "--period", "nan"}, "--period: 'nan' is out of the range");
    row("inf", {"design", "--r", "inf"}, "--r: 'inf' is out of the range");
    row("overflow", {"design", "--q1", "1e999"}, "--q1: '1e999' is out of the range");
    row("hex", {"design", "--mass", "0x10"}, "--mass: '0x10' is not a number");
    row("trailing garbage", {"design", "--length", "0.3m"}, "--length: '0.3m' is not a number");
    row("negative mass", {"design", "--mass", "-1"}, "--mass: must be in [0.001, 1000] kg");
    row("zero period", {"design", "--period", "0"}, "--period: must be in [0.0001, 2] s");
    row("horizon not integer", {"design", "--horizon", "1.5"},
        "--horizon: '1.5' is not a whole number");
    row("bad preset", {"design", "--preset", "book"}, "--preset: unknown preset 'book'");
    row("bad format", {"design", "--format", "xml"}, "--format: unknown format 'xml'");
    row("bad plant", {"simulate", "--plant", "rigid"}, "--plant: unknown plant 'rigid'");
    row("bad controller", {"simulate", "--controller", "pid"},
        "--controller: unknown controller 'pid'");
    row("plant on design", {"design", "--plant", "linear"}, "unknown flag '--plant' for design");
    row("missing file", {"design", "--design", "/nonexistent.json"},
        "--design: cannot open '/nonexistent.json'");
    row("preset and design", {"design", "--preset", "paper", "--design", "x"},
        "exclude each other");
    row("bad disturbance", {"design", "--disturbance", "3"},
        "--disturbance: '3' must be TIME:SIZE");
    row("disturbance without unit", {"design", "--disturbance", "3:0.1"}, "needs a unit");
    row("disturbance time huge", {"design", "--disturbance", "2e4:10%"},
        "--disturbance (disturbances[0].time)");
    row("positional", {"design", "paper"}, "unexpected argument 'paper'");
    row("bad holding", {"design", "--holding", "magic"}, "--holding: unknown value 'magic'");
    row("delay over 3 T", {"design", "--delay", "0.5"},
        "--delay: must be at most 3 sampling periods (0.3 s; got 0.5 s)");
    row("bad velocity", {"simulate", "--velocity", "fast"},
        "--velocity: unknown value 'fast' (valid: state,difference)");
    row("fractional counts", {"design", "--encoder-counts", "1.5"}, "not a whole number");
    row("margins as latex", {"margins", "--format", "latex"},
        "--format: margins are written as json, csv or markdown");
    row("robustness without a study", {"robustness"}, "robustness needs either --mass-ratio");
    row("robustness ratio too small",
        {"robustness", "--mass-ratio", "1e-5:1:2", "--length-ratio", "1:1:1"},
        "robustness (--mass-ratio, --length-ratio): realArm.mass: must be in [0.001, 1000] kg");
    row("robustness spread", {"robustness", "--monte-carlo", "5", "--spread", "1"},
        "--spread: must be in [0, 1)");
    row("band without monte carlo",
        {"robustness", "--mass-ratio", "1:1:1", "--length-ratio", "1:1:1", "--band"},
        "--band: the band is that of a Monte Carlo study (--monte-carlo N)");
    row("band with a value", {"robustness", "--monte-carlo", "5", "--band=yes"},
        "--band takes no value");
    row("negative friction", {"design", "--friction", "-1"},
        "--friction: must be in [0, 1000] N m");
    // Issue 19.13: the design and the report into one file would leave only one of them.
    row("save over output",
        {"design", "--save", "/tmp/armtune-same.json", "--output", "/tmp/../tmp/armtune-same.json"},
        "--save: '/tmp/armtune-same.json' is also the --output file");
}

void TestCli::badInput() {
    QFETCH(QStringList, args);
    QFETCH(QString, message);
    const Run r = runCli(args);
    QCOMPARE(r.exitCode, 2);
    QVERIFY(r.out.isEmpty());
    QCOMPARE(r.err.count('\n'), 1); // one line
    QVERIFY2(r.err.startsWith("armtune-cli: "), r.err.constData());
    QVERIFY2(QString::fromUtf8(r.err).contains(message), r.err.constData());
}

void TestCli::outputFailures() {
    const Run full = runCli({"design", "--output", "/dev/full"});
    QCOMPARE(full.exitCode, 2);
    QVERIFY2(full.err.contains("No space left on device"), full.err.constData());
    const Run missing = runCli({"design", "--output", "/nonexistent-folder/x.md"});
    QCOMPARE(missing.exitCode, 2);
    QVERIFY2(missing.err.contains("--output"), missing.err.constData());
    // A bad design file leaves the output untouched.
    QTemporaryDir dir;
    const QString out = dir.filePath("keep.md");
    QFile f(out);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("old");
    f.close();
    const Run bad = runCli({"design", "--mass", "-1", "--output", out});
    QCOMPARE(bad.exitCode, 2);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(f.readAll(), QByteArray("old"));
}

void TestCli::outputFile() {
    QTemporaryDir dir;
    const QString out = dir.filePath("series.csv");
    const Run r = runCli({"simulate", "--output", out});
    QCOMPARE(r.exitCode, 0);
    QVERIFY(r.out.isEmpty());
    QFile f(out);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QVERIFY(csvData(f.readAll()).startsWith("t,theta,omega,u\n"));
}

void TestCli::saveDesignRoundTrip() {
    // Flags -> design file -> the same design again.
    QTemporaryDir dir;
    const QString path = dir.filePath("saved.json");
    const Run a = runCli({"design", "--theta0", "0.2", "--period", "0.05", "--damping", "0.01",
                          "--disturbance", "1:5%", "--save", path, "--format", "json"});
    QCOMPARE(a.exitCode, 0);
    const Run b = runCli({"design", "--design", path, "--format", "json"});
    QCOMPARE(b.exitCode, 0);
    QCOMPARE(json(b.out)["input"], json(a.out)["input"]);
    QCOMPARE(json(b.out)["lqr"], json(a.out)["lqr"]);
    const Run c = runCli({"design", "--save", "/nonexistent-folder/x.json"});
    QCOMPARE(c.exitCode, 2);
    QVERIFY(c.err.startsWith("armtune-cli: --save: cannot create"));
}

void TestCli::sweepMatchesDesign() {
    const Run r =
        runCli({"sweep", "--theta0", "-1:1:5", "--period", "0.05:0.1:2", "--format", "csv"});
    QCOMPARE(r.exitCode, 0);
    const QList<QByteArray> lines = r.out.trimmed().split('\n');
    QCOMPARE(lines.size(), 1 + 10);
    // Each row equals a single design at that point: theta0 = 0, T = 0.1 is the 8th row.
    const QList<QByteArray> row = lines[8].split(',');
    ARMTUNE_COMPARE_ABS(row[0].toDouble(), 0.0, 0.0); // theta0
    ARMTUNE_COMPARE_ABS(row[2].toDouble(), 0.1, 0.0); // period
    const Run single = runCli({"design", "--theta0", "0", "--format", "json"});
    const QJsonObject j = json(single.out);
    QCOMPARE(row[5].toDouble(), j["deadbeat"].toObject()["K"].toArray()[0].toDouble());
    QCOMPARE(row[9].toDouble(), j["lqr"].toObject()["K"].toArray()[0].toDouble());
    ARMTUNE_COMPARE_REL(row[9].toDouble(), -0.08969977534, 1e-9); // docs/method.md section 4
    const Run js = runCli({"sweep", "--theta0", "0:0:1", "--format", "json", "--threads", "1"});
    QCOMPARE(js.exitCode, 0);
    QVERIFY(QJsonDocument::fromJson(js.out).isArray());
}

void TestCli::sweepRefusesBadGrids() {
    for (const QStringList& args : {QStringList{"sweep"}, QStringList{"sweep", "--theta0", "0:1"},
                                    QStringList{"sweep", "--theta0", "-5:5:3"},
                                    QStringList{"sweep", "--theta0", "0:1:3", "--format", "latex"},
                                    QStringList{"sweep", "--theta0", "0:1:3", "--threads", "-1"}}) {
        const Run r = runCli(args);
        QCOMPARE(r.exitCode, 2);
        QCOMPARE(r.err.count('\n'), 1);
    }
}

void TestCli::plotFormats() {
    QTemporaryDir dir;
    const Run png = runCli({"plot", "--output", dir.filePath("r.png"), "--width", "640", "--height",
                            "480", "--scale", "2"});
    QCOMPARE(png.exitCode, 0);
    QCOMPARE(QImage(dir.filePath("r.png")).size(), QSize(1280, 960));
    const Run svg = runCli({"plot", "--figure", "paper", "--output", dir.filePath("f.svg")});
    QCOMPARE(svg.exitCode, 0);
    QFile f(dir.filePath("f.svg"));
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray text = f.readAll();
    QVERIFY(text.contains("<svg") && text.contains("<polyline"));
    QVERIFY(text.contains("Pontryagin"));
    // Issue 19.14: PDF and SVG default to 504 x 378 pt (7 x 5.25 in), PNG to 1200 x 900 px.
    QVERIFY(text.contains("<svg width=\"177.8mm\" height=\"133.35mm\"")); // 7 x 5.25 in
    const Run pdf = runCli({"plot", "--plant", "both", "--output", dir.filePath("r.pdf")});
    QCOMPARE(pdf.exitCode, 0);
    QFile p(dir.filePath("r.pdf"));
    QVERIFY(p.open(QIODevice::ReadOnly));
    const QByteArray pdfBytes = p.readAll();
    QVERIFY(pdfBytes.startsWith("%PDF-"));
    QVERIFY(pdfBytes.contains("/MediaBox [0 0 504.000000 378.000000]"));
    QCOMPARE(runCli({"plot", "--output", dir.filePath("d.png")}).exitCode, 0);
    QCOMPARE(QImage(dir.filePath("d.png")).size(), QSize(1200, 900));
}

void TestCli::plotFailures() {
    QTemporaryDir dir;
    const Run noOut = runCli({"plot"});
    QCOMPARE(noOut.exitCode, 2);
    QVERIFY(noOut.err.contains("--output"));
    const Run ext = runCli({"plot", "--output", dir.filePath("r.gif")});
    QCOMPARE(ext.exitCode, 2);
    QVERIFY(ext.err.contains(".png, .pdf or .svg"));
    const Run missing = runCli({"plot", "--output", dir.filePath("no/r.png")});
    QCOMPARE(missing.exitCode, 2);
    QVERIFY(missing.err.contains("cannot create"));
    QVERIFY(QDir(dir.path()).entryList(QDir::NoDotAndDotDot | QDir::AllEntries).isEmpty());
    const Run badFigure = runCli({"plot", "--figure", "fig5", "--output", dir.filePath("r.png")});
    QCOMPARE(badFigure.exitCode, 2);
}

void TestCli::headerFormat() {
    const Run h = runCli({"design", "--format", "header"});
    QCOMPARE(h.exitCode, 0);
    QVERIFY(h.out.contains("#ifndef ARMTUNE_GAINS_H"));
    QVERIFY(h.out.contains("#define ARMTUNE_DEADBEAT_K1 0.1853829893"));
    QVERIFY(h.out.contains("#define ARMTUNE_DEADBEAT_GAIN_MARGIN 1.386882097"));
    QVERIFY(h.out.contains("#define ARMTUNE_LQR_DELAY_MARGIN 0.08031745218"));
    // One sample of delay: both loops unstable, no margin constants, the gains still there.
    const Run delayed = runCli({"design", "--delay", "0.1", "--format", "header"});
    QCOMPARE(delayed.exitCode, 0);
    QVERIFY(delayed.out.contains("#define ARMTUNE_LQR_K1"));
    QVERIFY(!delayed.out.contains("_MARGIN "));
    QVERIFY(!delayed.out.contains("SENSITIVITY_PEAK"));
    QCOMPARE(delayed.out.count("the closed loop is unstable with this delay"), 2);
    const Run s = runCli({"simulate", "--format", "header"});
    QCOMPARE(s.exitCode, 2);
    QVERIFY(s.err.contains("header is a format of design only"));
}

void TestCli::torqueDisturbanceFlags() {
    QTemporaryDir dir;
    const QString path = dir.filePath("t.json");
    const Run r = runCli({"design", "--disturbance", "1:0.02Nm/0.3", "--disturbance", "2:-0.01Nm",
                          "--save", path, "--format", "json"});
    QCOMPARE(r.exitCode, 0);
    const QJsonArray events = json(r.out)["input"].toObject()["disturbances"].toArray();
    QCOMPARE(events.size(), 2);
    QCOMPARE(events[0].toObject()["kind"].toString(), QStringLiteral("torque-pulse"));
    QCOMPARE(events[0].toObject()["width"].toDouble(), 0.3);
    QCOMPARE(events[1].toObject()["kind"].toString(), QStringLiteral("torque-step"));
    QCOMPARE(events[1].toObject()["unit"].toString(), QStringLiteral("N m"));
    const Run bad = runCli({"design", "--disturbance", "1:0.02Nm/x"});
    QCOMPARE(bad.exitCode, 2);
}

QTEST_APPLESS_MAIN(TestCli)
#include "test_cli.moc"
