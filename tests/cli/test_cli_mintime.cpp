// armtune-cli mintime as a process (docs/method.md section 10): one limit as JSON and CSV,
// the sweep over limits, the unreachable cases' exit status and messages, bad flags.

#include "cli_run.h"
#include "compare.h"

#include <QJsonArray>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using armtune::test::csvData;
using armtune::test::json;
using armtune::test::Run;
using armtune::test::runCli;

class TestCliMinTime : public QObject {
    Q_OBJECT
private slots:
    void oneLimit();
    void csvMatchesJson();
    void sweepOverLimits();
    void unreachableAndBadFlags();
    void help();
};

void TestCliMinTime::oneLimit() {
    const Run r = runCli({"mintime", "--umax", "0.1"});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.err.isEmpty(), r.err.constData());
    const QJsonObject j = json(r.out);
    QCOMPARE(j["umax"].toDouble(), 0.1);
    QCOMPARE(j["input"].toObject()["simulation"].toObject()["maxTorque"].toDouble(), 0.1);
    const QJsonObject linear = j["linear"].toObject();
    const int n = linear["samples"].toInt();
    QVERIFY(n >= 2);
    QCOMPARE(linear["torque"].toArray().size(), n);
    ARMTUNE_COMPARE_ABS(linear["time"].toDouble(), 0.1 * n, 1e-12);
    for (const QJsonValue u : linear["torque"].toArray()) {
        QVERIFY(std::abs(u.toDouble()) <= 0.1);
    }
    ARMTUNE_COMPARE_ABS(linear["final"].toArray()[0].toDouble(), 0.5, 1e-9);
    ARMTUNE_COMPARE_ABS(linear["final"].toArray()[1].toDouble(), 0.0, 1e-9);
    const QJsonObject nonlinear = j["nonlinear"].toObject();
    QVERIFY(nonlinear["converged"].toBool());
    QVERIFY(nonlinear["iterations"].toInt() >= 1);
    QVERIFY(std::abs(nonlinear["finalError"].toArray()[0].toDouble()) <= 1e-6);
    QVERIFY(std::abs(nonlinear["finalError"].toArray()[1].toDouble()) <= 1e-5);
    // A larger limit is never slower; a huge one is the deadbeat's two samples.
    const Run fast = runCli({"mintime", "--umax", "50"});
    QCOMPARE(json(fast.out)["linear"].toObject()["samples"].toInt(), 2);
}

void TestCliMinTime::csvMatchesJson() {
    const Run j = runCli({"mintime", "--umax", "0.1", "--format", "json"});
    QTemporaryDir dir;
    const QString path = dir.filePath("move.csv");
    const Run c = runCli({"mintime", "--umax", "0.1", "--format", "csv", "--output", path});
    QCOMPARE(c.exitCode, 0);
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QList<QByteArray> lines = csvData(f.readAll()).trimmed().split('\n');
    QCOMPARE(lines[0], QByteArray("k,t,u_linear,u_nonlinear"));
    const QJsonArray torque = json(j.out)["linear"].toObject()["torque"].toArray();
    QCOMPARE(lines.size() - 1, torque.size());
    for (int k = 0; k < torque.size(); ++k) {
        QCOMPARE(lines[k + 1].split(',')[2].toDouble(), torque[k].toDouble());
    }
}

void TestCliMinTime::sweepOverLimits() {
    const Run r = runCli({"mintime", "--umax", "0.05:1:12", "--format", "json"});
    QCOMPARE(r.exitCode, 0);
    const QJsonArray rows = QJsonDocument::fromJson(r.out).array();
    QCOMPARE(rows.size(), 12);
    // 0.05 N m is below the holding torque 0.0719 N m: a row that says so, and a warning.
    QCOMPARE(rows[0].toObject()["reachable"].toBool(), false);
    QVERIFY(rows[0].toObject()["samples"].isNull());
    QVERIFY(rows[0].toObject()["message"].toString().contains("holding torque"));
    QVERIFY(r.err.contains("unreachable at 1 of 12"));
    int previous = 1 << 30;
    for (int i = 1; i < rows.size(); ++i) {
        const QJsonObject row = rows[i].toObject();
        QVERIFY(row["reachable"].toBool());
        QVERIFY(row["samples"].toInt() <= previous);
        previous = row["samples"].toInt();
        QVERIFY(row["nonlinearConverged"].toBool());
    }
    QCOMPARE(rows.last().toObject()["umax"].toDouble(), 1.0);
    const Run csv = runCli({"mintime", "--umax", "0.05:1:12", "--format", "csv"});
    QCOMPARE(csv.exitCode, 0);
    const QList<QByteArray> lines = csv.out.trimmed().split('\n');
    QCOMPARE(lines.size(), 13);
    QVERIFY(lines[0].startsWith("umax,reachable,samples,time,nonlinear_samples"));
    QVERIFY(lines[1].startsWith("0.05,false,,,"));
}

void TestCliMinTime::unreachableAndBadFlags() {
    const Run low = runCli({"mintime", "--umax", "0.05"});
    QCOMPARE(low.exitCode, 3);
    QVERIFY(low.out.isEmpty());
    QVERIFY2(low.err.contains("holding torque") && low.err.contains("--umax"), low.err.constData());
    // Above horizontal from rest at 0: no N up to the bound.
    const Run far = runCli({"mintime", "--umax", "0.2", "--setpoint", "2.5"});
    QCOMPARE(far.exitCode, 3);
    QVERIFY2(far.err.contains("1000 samples"), far.err.constData());
    const Run none = runCli({"mintime"});
    QCOMPARE(none.exitCode, 2);
    QVERIFY(none.err.contains("--umax"));
    QCOMPARE(runCli({"mintime", "--umax", "off"}).exitCode, 2);
    QCOMPARE(runCli({"mintime", "--umax", "-1"}).exitCode, 2);
    QCOMPARE(runCli({"mintime", "--umax", "0:1:3"}).exitCode, 2);
    QCOMPARE(runCli({"mintime", "--umax", "0.1:1:20000"}).exitCode, 2);
    QCOMPARE(runCli({"mintime", "--umax", "0.1", "--format", "markdown"}).exitCode, 2);
    QCOMPARE(runCli({"mintime", "--umax", "0.1", "--plant", "linear"}).exitCode, 2);
}

void TestCliMinTime::help() {
    const Run r = runCli({"mintime", "--help"});
    QCOMPARE(r.exitCode, 0);
    QVERIFY(r.out.startsWith("Usage: armtune-cli mintime"));
    QVERIFY(r.out.contains("FROM:TO:COUNT"));
    QVERIFY(runCli({"--help"}).out.contains("mintime"));
}

QTEST_APPLESS_MAIN(TestCliMinTime)
#include "test_cli_mintime.moc"
