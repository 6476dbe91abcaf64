// Gain sweeps: every grid point equals the single design at that point, threads do not
// change the result, grids parse and refuse bad text.

#include "compare.h"

#include "design.h"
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
    QVERIFY(csv.find("\"deadbeat: the sampling period") != std::string::npos);
}

void TestSweep::parsesGrids() {
    const GridSpec g = parseGrid("-1.5:1.5:7");
    ARMTUNE_COMPARE_ABS(g.from, -1.5, 0.0);
    ARMTUNE_COMPARE_ABS(g.to, 1.5, 0.0);
    QCOMPARE(g.count, 7);
    ARMTUNE_COMPARE_ABS(g.at(3), 0.0, 0.0);
    ARMTUNE_COMPARE_ABS(g.at(6), 1.5, 0.0);
    QCOMPARE(parseGrid("0.1:0.1:1").count, 1);
}

void TestSweep::refusesBadGrids() {
    for (const char* bad :
         {"", "1:2", "1:2:0", "1:2:1.5", "a:2:3", "1:2:3:4", "nan:1:2", "1:2:-1"}) {
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, parseGrid(bad));
    }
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
    QVERIFY(csv.rfind(
                "theta0,T,C1,u_ss,deadbeat_K1,deadbeat_K2,deadbeat_R,lqr_K1,lqr_K2,lqr_uff,error\n",
                0) == 0);
    QCOMPARE(std::count(csv.begin(), csv.end(), '\n'), 4L);
    const std::string json = sweepReport(rows, ReportFormat::Json);
    QVERIFY(json.find("\"deadbeat\"") != std::string::npos);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, sweepReport(rows, ReportFormat::Latex));
}

QTEST_APPLESS_MAIN(TestSweep)
#include "test_sweep.moc"
