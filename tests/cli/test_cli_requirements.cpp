// armtune-cli check, tune and explore as processes (README.md, "Requirements"): exit codes and
// lines for passing, failing and malformed requirements, robust: failing at one corner, a tuned
// design that passes check, an infeasible tune, the explorer's columns and its front.

#include "cli_run.h"

#include <QElapsedTimer>
#include <QJsonArray>
#include <QTemporaryDir>
#include <QTest>

using armtune::test::json;
using armtune::test::Run;
using armtune::test::runCli;

class TestCliRequirements : public QObject {
    Q_OBJECT
private slots:
    void checkPassesAndFails();
    void checkRejectsBadRequirements();
    void checkRobust();
    void checkJsonAndDesignFile();
    void tuneThenCheck();
    void tuneInfeasible();
    void tuneTimeBudget();
    void explore();
};

void TestCliRequirements::checkPassesAndFails() {
    // docs/method.md section 8.3: the paper's LQR has a delay margin of 0.803 samples and a
    // gain margin of 1.83; section 5: it settles in 1.8 s on the arm.
    const Run ok = runCli({"check", "--require", "delay-margin>=0.5T", "--require",
                           "gain-margin>=1.8", "--require", "peak-torque<=0.2"});
    QCOMPARE(ok.exitCode, 0);
    const QList<QByteArray> lines = ok.out.trimmed().split('\n');
    QCOMPARE(lines.size(), 3);
    QVERIFY(lines[0].startsWith("PASS  delay-margin>=0.5T"));
    QVERIFY(lines[0].contains("measured 0.803175 T, bound 0.5 T"));
    QVERIFY(lines[1].contains("measured 1.82922, bound 1.8"));
    QVERIFY(lines[2].startsWith("PASS  peak-torque<=0.2"));
    const Run fail =
        runCli({"check", "--require", "settling<=0.8", "--require", "delay-margin>=0.5T"});
    QCOMPARE(fail.exitCode, 1);
    QVERIFY(fail.out.startsWith("FAIL  settling<=0.8"));
    QVERIFY(fail.out.contains("measured 1.8 s, bound 0.8 s, misses by 125 %"));
    QVERIFY(fail.out.contains("PASS  delay-margin>=0.5T"));
    // The deadbeat settles in two samples.
    const Run db = runCli({"check", "--controller", "deadbeat", "--require", "settling<=0.8"});
    QCOMPARE(db.exitCode, 0);
    QVERIFY(db.out.contains("measured 0.2 s"));
    // A controller beyond the paper is turned on by naming it: the LQI (qi = 1) is still
    // 0.0101 rad from the setpoint 3 s after the last disturbance.
    const Run lqi = runCli({"check", "--controller", "lqi", "--require", "steady-error<=0.02"});
    QCOMPARE(lqi.exitCode, 0);
    QVERIFY(lqi.out.contains("measured 0.0100697 rad"));
}

void TestCliRequirements::checkRejectsBadRequirements() {
    const Run unknown = runCli({"check", "--require", "setling<=0.8"});
    QCOMPARE(unknown.exitCode, 2);
    QVERIFY(unknown.err.contains("unknown kind 'setling' (valid: settling, rise, overshoot, "
                                 "steady-error, peak-torque, recovery, gain-margin, "
                                 "phase-margin, delay-margin, sensitivity-peak)"));
    const Run op = runCli({"check", "--require", "phase-margin<=45"});
    QCOMPARE(op.exitCode, 2);
    QVERIFY(op.err.contains("phase-margin takes >="));
    const Run range = runCli({"check", "--require", "overshoot<=-1"});
    QCOMPARE(range.exitCode, 2);
    QVERIFY(range.err.contains("[0, 10000] %"));
    const Run none = runCli({"check"});
    QCOMPARE(none.exitCode, 2);
    QVERIFY(none.err.contains("check needs a requirement"));
    const Run box = runCli({"check", "--require", "robust:settling<=2", "--delay-max", "0.5"});
    QCOMPARE(box.exitCode, 2);
    QVERIFY(box.err.contains("--delay-max"));
    QVERIFY(box.err.contains("at most 3 sampling periods"));
    const Run format = runCli({"check", "--require", "settling<=2", "--format", "csv"});
    QCOMPARE(format.exitCode, 2);
    QVERIFY(format.out.isEmpty());
}

void TestCliRequirements::checkRobust() {
    // gain-margin>=1.6 holds on the model (1.83) and fails on the arm 20 % lighter (1.46).
    const QStringList args{"check", "--require", "gain-margin>=1.6", "--require",
                           "robust:gain-margin>=1.6"};
    const Run r = runCli(args + QStringList{"--mass-spread", "0.2"});
    QCOMPARE(r.exitCode, 1);
    const QList<QByteArray> lines = r.out.trimmed().split('\n');
    QVERIFY(lines[0].startsWith("PASS  gain-margin>=1.6"));
    QVERIFY(lines[1].startsWith("FAIL  robust:gain-margin>=1.6"));
    QVERIFY(lines[1].contains("measured 1.46337"));
    QVERIFY(lines[1].contains("worst of 3 arms at mass x0.8"));
    const Run narrow = runCli(args + QStringList{"--mass-spread", "0.1"});
    QCOMPARE(narrow.exitCode, 0);
    // Mass, length, payload and delay: 3^4 arms.
    const Run all = runCli(args + QStringList{"--mass-spread", "0.1", "--length-spread", "0.1",
                                              "--payload-max", "0.01", "--delay-max", "0.01"});
    QVERIFY(all.out.contains("worst of 81 arms"));
}

void TestCliRequirements::checkJsonAndDesignFile() {
    QTemporaryDir dir;
    const QString path = dir.filePath("req.json");
    // --save keeps the requirements and the box in the design file ...
    const Run saved =
        runCli({"design", "--require", "settling<=0.8", "--require", "robust:delay-margin>=0.5T",
                "--mass-spread", "0.15", "--save", path, "--format", "json"});
    QCOMPARE(saved.exitCode, 0);
    // ... which check reads; its JSON has one object a requirement.
    const Run r = runCli({"check", "--design", path, "--format", "json"});
    QCOMPARE(r.exitCode, 1);
    const QJsonObject j = json(r.out);
    QCOMPARE(j["pass"].toBool(), false);
    QCOMPARE(j["controller"].toString(), QString("lqr"));
    QCOMPARE(j["plant"].toString(), QString("nonlinear"));
    const QJsonArray list = j["requirements"].toArray();
    QCOMPARE(list.size(), 2);
    QCOMPARE(list[0].toObject()["value"].toDouble(), 1.8);
    QCOMPARE(list[0].toObject()["unit"].toString(), QString("s"));
    QCOMPARE(list[1].toObject()["robust"].toBool(), true);
    QCOMPARE(list[1].toObject()["points"].toInt(), 3);
    QCOMPARE(list[1].toObject()["unit"].toString(), QString("T"));
    // --require replaces the file's list; --no-requirements drops it.
    const Run replaced = runCli({"check", "--design", path, "--require", "settling<=2"});
    QCOMPARE(replaced.exitCode, 0);
    QCOMPARE(replaced.out.count('\n'), 1);
    const Run dropped = runCli({"check", "--design", path, "--no-requirements"});
    QCOMPARE(dropped.exitCode, 2);
}

void TestCliRequirements::tuneThenCheck() {
    QTemporaryDir dir;
    const QString path = dir.filePath("tuned.json");
    const QStringList require{"--require", "settling<=0.8",    "--require", "peak-torque<=0.2",
                              "--require", "phase-margin>=30", "--require", "delay-margin>=0.5T",
                              "--require", "overshoot<=5"};
    // The paper's weights miss them ...
    QCOMPARE(runCli(QStringList{"check"} + require).exitCode, 1);
    // ... the tuned design meets them, and check says so with the same requirements.
    const Run t =
        runCli(QStringList{"tune", "--vary", "q1,q2,r,period", "--output", path} + require);
    QCOMPARE(t.exitCode, 0);
    QVERIFY(t.out.startsWith("Design found (every requirement holds):"));
    QVERIFY(t.out.contains(" evaluations, seed 1"));
    QCOMPARE(t.out.count("PASS  "), 5);
    const Run c = runCli({"check", "--design", path});
    QCOMPARE(c.exitCode, 0);
    QCOMPARE(c.out.count("PASS  "), 5);
    // The same seed, the same design (the JSON of the run).
    const Run j1 = runCli(QStringList{"tune", "--vary", "q1,r", "--format", "json"} + require);
    const Run j2 = runCli(QStringList{"tune", "--vary", "q1,r", "--format", "json"} + require);
    QCOMPARE(j1.out, j2.out);
    QCOMPARE(json(j1.out)["seed"].toInt(), 1);
    QVERIFY(json(j1.out)["fields"].toObject().contains("q1"));
    // A bad --vary names the valid fields.
    const Run bad = runCli(QStringList{"tune", "--vary", "q3"} + require);
    QCOMPARE(bad.exitCode, 2);
    QVERIFY(bad.err.contains("valid: q1, q2, r, qi, period"));
}

void TestCliRequirements::tuneInfeasible() {
    QTemporaryDir dir;
    const QString path = dir.filePath("never.json");
    const Run t = runCli({"tune", "--vary", "q1,r", "--require", "settling<=0.1", "--require",
                          "peak-torque<=0.01", "--output", path});
    QCOMPARE(t.exitCode, 1);
    QVERIFY(t.out.startsWith("No design meets every requirement; the closest:"));
    QVERIFY(t.out.contains("FAIL  "));
    QVERIFY(t.out.contains("misses by"));
    QVERIFY(t.err.contains("--output is not written"));
    QVERIFY(!QFile::exists(path));
}

void TestCliRequirements::tuneTimeBudget() {
    // 2000 evaluations of 2000 samples of 10 RK4 steps take seconds; a budget of 0.2 s stops
    // the search, with a warning on stderr and the note in the report (README, "Solver
    // budgets"). The exit status is the result's: the closest design misses.
    const QStringList design{"--period",   "0.01", "--duration", "20",
                             "--substeps", "10",   "--require",  "settling<=0.5"};
    QElapsedTimer timer;
    timer.start();
    const Run t = runCli(QStringList{"tune", "--vary", "q1,r", "--max-seconds", "0.2"} + design);
    const qint64 ms = timer.elapsed();
    QVERIFY2(t.err.contains("armtune-cli: warning: tune: the tuner stopped at its time budget of "
                            "0.2 s after "),
             t.err.constData());
    QVERIFY(t.out.contains("Note: the tuner stopped at its time budget of 0.2 s"));
    QVERIFY(t.exitCode == 0 || t.exitCode == 1);
    QVERIFY2(ms < 20000, QByteArray::number(ms)); // the budget, and one start-up and report
    const Run j = runCli(
        QStringList{"tune", "--vary", "q1,r", "--max-seconds", "0.2", "--format", "json"} + design);
    QVERIFY(json(j.out)["message"].toString().startsWith("the tuner stopped at its time budget"));
    // Without a budget reached the message is null.
    const Run quick =
        runCli({"tune", "--vary", "r", "--require", "settling<=5", "--format", "json"});
    QCOMPARE(quick.exitCode, 0);
    QVERIFY(json(quick.out)["message"].isNull());
    for (const char* bad : {"0", "-1", "1e9", "soon"}) {
        const Run b = runCli(QStringList{"tune", "--vary", "r", "--max-seconds", bad} + design);
        QCOMPARE(b.exitCode, 2);
        QVERIFY2(b.err.contains("--max-seconds: "), b.err.constData());
    }
}

void TestCliRequirements::explore() {
    const Run r = runCli({"explore", "--r", "0.1:10:5", "--q1", "1:100:4", "--require",
                          "settling<=1.5", "--threads", "2"});
    QCOMPARE(r.exitCode, 0);
    const QList<QByteArray> lines = r.out.trimmed().split('\n');
    QCOMPARE(lines.size(), 21);
    QCOMPARE(lines[0], QByteArray("r,q1,period,designed,settling_time,peak_torque,delay_margin,"
                                  "cost,meets,pareto,error"));
    QVERIFY(lines[1].startsWith("0.1,1,0.1,true,"));
    QVERIFY(r.out.contains(",true,true,")); // a design that meets and is on the front
    const Run j = runCli({"explore", "--r", "1:1:1", "--q1", "4:4:1", "--format", "json"});
    QCOMPARE(j.exitCode, 0);
    const QJsonObject p = QJsonDocument::fromJson(j.out).array()[0].toObject();
    QCOMPARE(p["settlingTime"].toDouble(), 1.8);
    QCOMPARE(p["pareto"].toBool(), true);
    // A plain --r is the design's weight, a grid is explored; a bad grid names its flag.
    const Run plain = runCli({"explore", "--r", "2", "--q1", "4:4:1"});
    QCOMPARE(plain.exitCode, 2);
    QVERIFY(plain.err.contains("--r FROM:TO:COUNT"));
    const Run bad = runCli({"explore", "--r", "0:1:3", "--q1", "4:4:1"});
    QCOMPARE(bad.exitCode, 2);
    QVERIFY(bad.err.contains("--r: 0 is outside"));
    const Run deadbeat =
        runCli({"explore", "--r", "1:2:2", "--q1", "4:4:1", "--controller", "deadbeat"});
    QCOMPARE(deadbeat.exitCode, 2);
}

QTEST_APPLESS_MAIN(TestCliRequirements)
#include "test_cli_requirements.moc"
