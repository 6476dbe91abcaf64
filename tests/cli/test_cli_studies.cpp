// armtune-cli as a process, the real arm's flags and the studies: the sensor's columns, the
// margins command, the robustness maps and Monte Carlo, and the band.

#include "cli_run.h"
#include "compare.h"

#include <QJsonArray>
#include <QTemporaryDir>
#include <QTest>

using armtune::test::csvData;
using armtune::test::json;
using armtune::test::Run;
using armtune::test::runCli;

class TestCliStudies : public QObject {
    Q_OBJECT
private slots:
    void realArmFlags();
    void sensorColumns();
    void marginsCommand();
    void robustnessCommand();
    void robustnessBand();
};

void TestCliStudies::realArmFlags() {
    // A real arm 20 % heavier than the model: saved, read back, and "same" returns to the model.
    QTemporaryDir dir;
    const QString path = dir.filePath("heavy.json");
    const Run r = runCli({"design", "--true-mass", "0.12", "--friction", "0.002", "--save", path,
                          "--format", "json"});
    QCOMPARE(r.exitCode, 0);
    const QJsonObject real = json(r.out)["input"].toObject()["realArm"].toObject();
    QCOMPARE(real["sameMass"].toBool(), false);
    QCOMPARE(real["mass"].toDouble(), 0.12);
    QCOMPARE(real["sameLength"].toBool(), true);
    QCOMPARE(real["friction"].toDouble(), 0.002);
    const Run back =
        runCli({"design", "--design", path, "--true-mass", "same", "--format", "json"});
    QCOMPARE(back.exitCode, 0);
    QCOMPARE(json(back.out)["input"].toObject()["realArm"].toObject()["sameMass"].toBool(), true);
    // The real arm moves the nonlinear responses only.
    const Run model = runCli({"simulate", "--plant", "linear", "--controller", "lqr"});
    const Run heavy =
        runCli({"simulate", "--plant", "linear", "--controller", "lqr", "--true-mass", "0.12"});
    QCOMPARE(csvData(heavy.out), csvData(model.out));
    QVERIFY(heavy.out != model.out); // the inputs before the series say which arm
    const QStringList nonlinear{"simulate", "--plant", "nonlinear", "--controller", "lqr"};
    const Run heavyNl = runCli(nonlinear + QStringList{"--true-mass", "0.12"});
    QCOMPARE(heavyNl.exitCode, 0);
    QVERIFY(heavyNl.out != runCli(nonlinear).out);
}

void TestCliStudies::sensorColumns() {
    const Run ideal = runCli({"simulate", "--controller", "lqr"});
    QVERIFY(csvData(ideal.out).startsWith("t,theta,omega,u\n"));
    const Run enc = runCli({"simulate", "--controller", "lqr", "--encoder-counts", "64"});
    QCOMPARE(enc.exitCode, 0);
    const QList<QByteArray> lines = csvData(enc.out).trimmed().split('\n');
    QCOMPARE(lines[0], QByteArray("t,theta,omega,u,measured_theta"));
    const double count = 2.0 * 3.141592653589793 / 64;
    for (int i = 1; i < lines.size(); ++i) {
        const QList<QByteArray> cells = lines[i].split(',');
        const double theta = cells[1].toDouble(), measured = cells[4].toDouble();
        QVERIFY(theta - measured >= 0.0 && theta - measured < count);
    }
    // The same seed, the same response; another seed, another one.
    const QStringList noisy{"simulate", "--noise", "0.001", "--format", "json"};
    const Run a = runCli(noisy + QStringList{"--seed", "3"});
    const Run b = runCli(noisy + QStringList{"--seed", "3"});
    const Run c = runCli(noisy + QStringList{"--seed", "4"});
    QCOMPARE(a.exitCode, 0);
    QCOMPARE(a.out, b.out);
    QVERIFY(a.out != c.out);
    QCOMPARE(json(a.out)["measured_theta"].toArray().size(), 91);
}

void TestCliStudies::marginsCommand() {
    const Run j = runCli({"margins", "--format", "json"});
    QCOMPARE(j.exitCode, 0);
    const QJsonObject db = json(j.out)["deadbeat"].toObject();
    ARMTUNE_COMPARE_REL(db["gainMargin"].toDouble(), 1.386882097, 1e-9); // docs/method.md 8.3
    ARMTUNE_COMPARE_REL(db["delayMarginSamples"].toDouble(), 0.2690604857, 1e-9);
    QVERIFY(db["lowerGainMargin"].isNull());
    const QJsonObject lqr = json(j.out)["lqr"].toObject();
    QCOMPARE(lqr["crossovers"].toArray().size(), 2);
    ARMTUNE_COMPARE_REL(lqr["phaseMargin"].toDouble(), -56.09451204, 1e-9);
    // The design report carries the same object.
    const Run d = runCli({"design", "--format", "json"});
    QCOMPARE(json(d.out)["margins"].toObject()["deadbeat"].toObject()["gainMargin"].toDouble(),
             db["gainMargin"].toDouble());
    // CSV: a row per controller; a delay that destabilizes the deadbeat leaves it unstable,
    // its margins empty.
    const Run c = runCli({"margins", "--format", "csv", "--delay", "0.05"});
    QCOMPARE(c.exitCode, 0);
    const QList<QByteArray> lines = c.out.trimmed().split('\n');
    QCOMPARE(lines.size(), 3);
    QVERIFY(lines[0].startsWith("controller,stable,gain_margin,"));
    QVERIFY(lines[1].startsWith("deadbeat,false,,"));
    QVERIFY(lines[2].startsWith("lqr,true,"));
    const Run m = runCli({"margins"});
    QVERIFY(m.out.contains("| margins (lqr) | crossover 2 frequency | 13.29714143 | rad/s |\n"
                           "| margins (lqr) | crossover 2 phase margin | 61.19146402 | deg |\n"));
}

void TestCliStudies::robustnessCommand() {
    const Run map = runCli({"robustness", "--mass-ratio", "0.6:1.4:3", "--length-ratio", "1:1:1"});
    QCOMPARE(map.exitCode, 0);
    const QList<QByteArray> lines = map.out.trimmed().split('\n');
    QCOMPARE(lines.size(), 7); // header, 3 ratios x 2 controllers
    QVERIFY(
        lines[0].startsWith("mass_ratio,length_ratio,payload_ratio,friction,delay,controller,"));
    QVERIFY(lines[3].startsWith("1,1,1,0,0,deadbeat,true,0.2,")); // the model itself
    const QStringList mc{"robustness", "--monte-carlo", "8", "--format", "json", "--seed", "3"};
    const Run a = runCli(mc), b = runCli(mc);
    QCOMPARE(a.exitCode, 0);
    QCOMPARE(a.out, b.out);
    const QJsonObject j = json(a.out);
    QCOMPARE(j["rows"].toArray().size(), 16);
    QCOMPARE(j["summary"].toObject()["lqr"].toObject()["arms"].toInt(), 8);
    const Run csv = runCli({"robustness", "--monte-carlo", "8"});
    QVERIFY(csv.err.contains("armtune-cli: deadbeat: "));
    QVERIFY(csv.err.contains("arms stable"));
}

void TestCliStudies::robustnessBand() {
    // With spread 0 every arm is the model: the band is the nominal response of simulate.
    const Run zero = runCli({"robustness", "--monte-carlo", "3", "--spread", "0", "--band"});
    QCOMPARE(zero.exitCode, 0);
    const QList<QByteArray> lines = zero.out.trimmed().split('\n');
    QCOMPARE(lines.size(), 92); // header, t = 0 ... 9 s at T = 0.1 s
    QCOMPARE(lines[0], QByteArray("t,deadbeat_theta_min,deadbeat_theta_max,lqr_theta_min,"
                                  "lqr_theta_max"));
    const Run lqr = runCli({"simulate", "--plant", "nonlinear", "--controller", "lqr"});
    const QList<QByteArray> nominal = csvData(lqr.out).trimmed().split('\n');
    QCOMPARE(nominal.size(), lines.size());
    for (int k = 1; k < lines.size(); ++k) {
        const QList<QByteArray> band = lines[k].split(','), sim = nominal[k].split(',');
        QCOMPARE(band[0].toDouble(), sim[0].toDouble()); // t
        QCOMPARE(band[3].toDouble(), sim[1].toDouble()); // theta, exactly
        QCOMPARE(band[4].toDouble(), sim[1].toDouble());
    }
    // A spread: JSON, reproducible, min <= max, and wider than a point after the step.
    const QStringList args{"robustness", "--monte-carlo", "20",  "--band", "--seed",
                           "4",          "--format",      "json"};
    const Run a = runCli(args), b = runCli(args);
    QCOMPARE(a.exitCode, 0);
    QCOMPARE(a.out, b.out);
    const QJsonObject j = json(a.out);
    QCOMPARE(j["arms"].toInt(), 20);
    QCOMPARE(j["time"].toArray().size(), 91);
    const QJsonObject deadbeat = j["deadbeat"].toObject();
    QCOMPARE(deadbeat["arms"].toInt(), 20);
    const QJsonArray lo = deadbeat["thetaMin"].toArray(), hi = deadbeat["thetaMax"].toArray();
    QCOMPARE(lo.size(), 91);
    QCOMPARE(hi.size(), 91);
    for (int k = 0; k < lo.size(); ++k) {
        ARMTUNE_VERIFY_BELOW(lo[k].toDouble(), hi[k].toDouble());
    }
    QVERIFY(hi[2].toDouble() - lo[2].toDouble() > 0.01); // at 0.2 s the arms differ
}

QTEST_APPLESS_MAIN(TestCliStudies)
#include "test_cli_studies.moc"
