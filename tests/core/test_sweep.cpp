// Gain sweeps: every grid point equals the single design at that point, threads do not
// change the result, grids parse and refuse bad text.

#include "compare.h"

#include "design.h"
#include "number_format.h"
#include "report.h"
#include "sweep.h"

#include <QTest>

using namespace armtune;

class TestSweep : public QObject {
    Q_OBJECT
private slots:
    void matchesSingleDesigns();
    void threadsGiveTheSameRows();
    void reportsFailuresPerRow();
    void parsesGrids();
    void refusesBadGrids();
    void csvAndJson();
    void streamsInOrder();
    void scheduleAndConditioning();
};

void TestSweep::matchesSingleDesigns() {
    const DesignInput base = presetInput(Preset::Paper);
    const std::vector<GainRow> rows =
        sweepGains(base, GridSpec{-3.0, 3.0, 13}, GridSpec{0.01, 0.2, 4}, 2);
    QCOMPARE(rows.size(), std::size_t(52));
    for (const GainRow& r : rows) {
        DesignInput in = base;
        in.linearization = Linearization::AtTheta0;
        in.theta0 = r.theta0;
        in.period = r.period;
        const Design d = computeDesign(in);
        QCOMPARE(r.deadbeatOk, d.deadbeat.ok());
        QCOMPARE(r.lqrOk, d.lqr.ok());
        if (r.deadbeatOk) {
            QCOMPARE(r.deadbeatK, d.deadbeat.value->K); // the same computation: exactly equal
            QCOMPARE(r.deadbeatFeedForward, d.deadbeat.value->feedForward);
        }
        if (r.lqrOk) {
            QCOMPARE(r.lqrK, d.lqr.value->K);
        }
    }
    // theta0 varies fastest; the paper's point theta0 = 0 is in the grid (docs/method.md section
    // 4).
    ARMTUNE_COMPARE_ABS(rows[6].theta0, 0.0, 1e-15);
    ARMTUNE_COMPARE_ABS(rows[13].period, 0.01 + (0.2 - 0.01) / 3, 1e-15);
    const std::vector<GainRow> paper =
        sweepGains(base, GridSpec{0.0, 0.0, 1}, GridSpec{0.1, 0.1, 1});
    ARMTUNE_COMPARE_REL(paper[0].deadbeatK(0), 0.1686230312, 1e-9);
    ARMTUNE_COMPARE_REL(paper[0].lqrK(1), 0.02852407840, 1e-9);
}

void TestSweep::threadsGiveTheSameRows() {
    const DesignInput base = presetInput(Preset::Paper);
    const std::vector<GainRow> one =
        sweepGains(base, GridSpec{-3, 3, 500}, GridSpec{0.05, 0.5, 3}, 1);
    const std::vector<GainRow> two =
        sweepGains(base, GridSpec{-3, 3, 500}, GridSpec{0.05, 0.5, 3}, 2);
    QCOMPARE(one.size(), two.size());
    for (std::size_t i = 0; i < one.size(); ++i) {
        QCOMPARE(one[i].theta0, two[i].theta0);
        QCOMPARE(one[i].lqrK, two[i].lqrK);
        QCOMPARE(one[i].deadbeatError, two[i].deadbeatError);
    }
}

void TestSweep::reportsFailuresPerRow() {
    // T = 0.4788355371 s is singular at theta0 = 0.5 (docs/method.md section 4): that row carries
    // the deadbeat's error, the others are designed.
    const std::vector<GainRow> rows = sweepGains(presetInput(Preset::Paper), GridSpec{0.4, 0.5, 2},
                                                 GridSpec{0.4788355371, 0.4788355371, 1});
    QVERIFY(rows[0].deadbeatOk);
    QVERIFY(!rows[1].deadbeatOk);
    QVERIFY(QString::fromStdString(rows[1].deadbeatError).contains("singular"));
    QVERIFY(rows[1].lqrOk);
    const std::string csv = sweepReport(rows, ReportFormat::Csv);
    // In its own column (deadbeatError), quoted for the commas in it.
    QVERIFY(csv.find(",\"the sampling period T = 0.4788355371 s is singular") != std::string::npos);
}

void TestSweep::parsesGrids() {
    const GridSpec g = parseGrid("-1.5:1.5:7");
    ARMTUNE_COMPARE_ABS(g.from, -1.5, 0.0);
    ARMTUNE_COMPARE_ABS(g.to, 1.5, 0.0);
    QCOMPARE(g.count, 7);
    ARMTUNE_COMPARE_ABS(g.at(3), 0.0, 0.0);
    ARMTUNE_COMPARE_ABS(g.at(6), 1.5, 0.0);
    QCOMPARE(parseGrid("0.1:0.1:1").count, 1);
    // The last point is TO exactly: -1.5 + 2.8 * 7 / 7 rounds to 1.2999999999999998.
    QCOMPARE(parseGrid("-1.5:1.3:8").at(7), 1.3);
    QCOMPARE(parseGrid("1e7:1e7:1").count, 1);
    QCOMPARE(parseGrid("0:1:10000000").count, 10000000);
}

void TestSweep::refusesBadGrids() {
    for (const char* bad :
         {"", "1:2", "1:2:0", "1:2:1.5", "a:2:3", "1:2:3:4", "nan:1:2", "1:2:-1", "0:1:1"}) {
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, parseGrid(bad));
    }
    // Each message says which part is wrong.
    auto message = [](const char* text) {
        try {
            parseGrid(text);
        } catch (const std::invalid_argument& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    QCOMPARE(
        message("0:1:10000001"),
        std::string("COUNT '10000001' in '0:1:10000001' must be a whole number in [1, 10000000]"));
    QCOMPARE(message("0:x:3"), std::string("TO 'x' in '0:x:3' is not a finite number"));
    QCOMPARE(message("0:1:1"),
             std::string("'0:1:1' has one point, so FROM and TO must be equal (0:0:1), or give "
                         "COUNT >= 2 to include TO"));
    QCOMPARE(message("1:2"), std::string("'1:2' must be FROM:TO:COUNT, e.g. 0:1.5:31"));
    const DesignInput base = presetInput(Preset::Paper);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             sweepGains(base, GridSpec{-4, 0, 3}, GridSpec{0.1, 0.1, 1}));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             sweepGains(base, GridSpec{0, 1, 3}, GridSpec{0.1, 3, 2}));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             sweepGains(base, GridSpec{0, 1, 10000}, GridSpec{0.1, 0.2, 10000}));
}

void TestSweep::csvAndJson() {
    const std::vector<GainRow> rows =
        sweepGains(presetInput(Preset::Paper), GridSpec{0, 1, 3}, GridSpec{0.1, 0.1, 1});
    const std::string csv = sweepReport(rows, ReportFormat::Csv);
    QVERIFY(csv.rfind("theta0,setpoint,period,C1,steadyStateTorque,deadbeatK1,deadbeatK2,"
                      "deadbeatFeedForward,deadbeatConditionHGHScaled,lqrK1,lqrK2,lqrFeedForward,"
                      "lqrResidual,lqrStabilityMargin,warningCount,warnings,deadbeatError,"
                      "lqrError\n",
                      0) == 0);
    QCOMPARE(std::count(csv.begin(), csv.end(), '\n'), 4L);
    // Round-trip digits: the row's K1 reads back to the same double.
    const std::string second = csv.substr(csv.find('\n') + 1);
    const std::string k1 = second.substr(0, second.find('\n'));
    QVERIFY(k1.find(formatExact(rows[0].deadbeatK(0))) != std::string::npos);
    const std::string json = sweepReport(rows, ReportFormat::Json);
    QVERIFY(json.rfind("[\n{\"theta0\":0.0,\"setpoint\":0.5,", 0) == 0);
    QVERIFY(json.find("\"warnings\":[]") != std::string::npos);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, sweepReport(rows, ReportFormat::Latex));
}

void TestSweep::streamsInOrder() {
    // Streamed in small blocks on two threads, the text is the in-memory report's.
    const DesignInput base = presetInput(Preset::Paper);
    const SweepSpec spec{GridSpec{-3, 3, 101}, GridSpec{0.05, 0.5, 7}, false};
    std::string streamed = sweepHead(ReportFormat::Csv);
    std::size_t writes = 0;
    streamSweep(
        base, spec, 2,
        [](const GainRow& r, std::size_t i) { return sweepRow(r, i, ReportFormat::Csv); },
        [&](const std::string& text) {
            streamed += text;
            ++writes;
        },
        50);
    const std::vector<GainRow> rows = sweepGains(base, spec.theta0, spec.period, 1);
    QCOMPARE(streamed, sweepReport(rows, ReportFormat::Csv));
    QVERIFY(writes >= 707 / 50); // block by block
    // A failing write stops the sweep and is passed on.
    std::size_t calls = 0;
    QVERIFY_THROWS_EXCEPTION(std::runtime_error,
                             streamSweep(
                                 base, spec, 2,
                                 [](const GainRow&, std::size_t) { return std::string("x"); },
                                 [&](const std::string&) {
                                     ++calls;
                                     throw std::runtime_error("disk full");
                                 },
                                 50));
    QCOMPARE(calls, std::size_t(1));
}

void TestSweep::scheduleAndConditioning() {
    // setpointFollows: theta_r = theta0 at each point, as a design at that setpoint.
    DesignInput base = presetInput(Preset::Paper);
    const SweepSpec spec{GridSpec{0.2, 0.8, 3}, GridSpec{0.1, 0.1, 1}, true};
    std::vector<GainRow> rows(3);
    streamSweep(
        base, spec, 1,
        [&rows](const GainRow& r, std::size_t i) {
            rows[i] = r;
            return std::string();
        },
        [](const std::string&) {});
    DesignInput at = base;
    at.setpoint = 0.8;
    at.linearization = Linearization::AtSetpoint;
    const Design d = computeDesign(at);
    QCOMPARE(rows[2].setpoint, 0.8);
    QCOMPARE(rows[2].deadbeatK, d.deadbeat.value->K);
    QCOMPARE(rows[2].deadbeatFeedForward, d.deadbeat.value->feedForward);
    QCOMPARE(rows[2].lqrFeedForward, d.lqr.value->feedForward);
    QVERIFY(rows[2].warnings.empty());
    // Near a singular period the condition shows it, and the design's warning is in the row.
    const std::vector<GainRow> near =
        sweepGains(base, GridSpec{0.5, 0.5, 1}, GridSpec{0.4788355, 0.4788355, 1});
    QVERIFY(near[0].deadbeatCondition > 1e5);
    QVERIFY(near[0].lqrStabilityMargin < 1e-6);
    QCOMPARE(near[0].warnings.size(), std::size_t(1));
    QVERIFY(QString::fromStdString(near[0].warnings[0]).contains("barely stable"));
}

QTEST_APPLESS_MAIN(TestSweep)
#include "test_sweep.moc"
