// The window's face of the requirements (docs/method.md section 12), under the offscreen
// platform: the Requirements tab edits the design's list (one undo step an edit, a bad bound
// refused with its range), each requirement is a row of the gains table with PASS or FAIL and
// the measured value per controller, the bounds are drawn on the responses and the Bode plot,
// and the tuner runs on a worker with a progress bar and Cancel, its result one undo step.

#include "colors.h"
#include "document.h"
#include "evaluator.h"
#include "gains_model.h"
#include "gains_panel.h"
#include "loop_bode.h"
#include "loop_panel.h"
#include "main_window.h"
#include "requirements_check.h"
#include "requirements_panel.h"
#include "response_plots.h"

#include <qcustomplot.h>

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QHeaderView>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollBar>
#include <QTableView>
#include <QTest>
#include <QUndoStack>

#include <cmath>

using namespace armtune;
using namespace armtune::ui;

namespace {

Requirement req(const char* text) { return parseRequirement(text); }

/// The gains table's cell of requirement row `i` (after the quantities) and controller c.
QString verdict(const MainWindow& w, int i, Controller c) {
    const GainsModel* m = w.gains()->model();
    return m->index(GainsModel::kRowCount + i, GainsModel::column(c)).data().toString();
}

/// Sets the five requirements the tuner cases search for, as one step; returns the design.
DesignInput requireFive(MainWindow& w) {
    DesignInput in = w.document()->input();
    in.requirements = {req("settling<=0.8"), req("peak-torque<=0.2"), req("phase-margin>=30"),
                       req("delay-margin>=0.5T"), req("overshoot<=5")};
    w.document()->replace(in, "requirements");
    return in;
}

} // namespace

class TestRequirementsWindow : public QObject {
    Q_OBJECT
private slots:
    void editsAreUndoSteps();
    void verdictsInTheGainsTable();
    void boundsAreDrawn();
    void everyKindFitsTheTable();
    void tuneAppliesOneStep();
    void tuneCancels();
    void tuneSaysItsBudgetEnded();
};

void TestRequirementsWindow::editsAreUndoSteps() {
    MainWindow w;
    RequirementsPanel* p = w.requirements();
    QVERIFY2(p->minimumSizeHint().width() <= 240, // the left column at 1280 x 720
             qPrintable(QString::number(p->minimumSizeHint().width())));
    // Closed at the first start; Design > Requirements and tuner opens it in front.
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QDockWidget* dock = w.findChild<QDockWidget*>("requirementsDock");
    QVERIFY(!dock->isVisible());
    w.findChild<QAction*>("showRequirements")->trigger();
    QTRY_VERIFY(dock->isVisible() && !dock->visibleRegion().isEmpty());
    QVERIFY(!p->tuneButton()->isEnabled()); // nothing to tune to
    p->addRequirement();
    QCOMPARE(w.document()->input().requirements.size(), std::size_t(1));
    QCOMPARE(w.document()->input().requirements[0], typicalRequirement(RequirementKind::Settling));
    QVERIFY(p->tuneButton()->isEnabled());
    RequirementsModel* m = p->model();
    // The bound, typed in the table.
    QVERIFY(m->setData(m->index(0, RequirementsModel::kBound), QStringLiteral("0.8")));
    QCOMPARE(w.document()->input().requirements[0].bound, 0.8);
    // Out of range: refused with the range, the last good bound kept.
    QVERIFY(!m->setData(m->index(0, RequirementsModel::kBound), QStringLiteral("-1")));
    QVERIFY2(p->message().contains("(0, 10000] s"), qPrintable(p->message()));
    QCOMPARE(w.document()->input().requirements[0].bound, 0.8);
    // The kind: a delay margin starts at half a sample, in samples.
    QVERIFY(m->setData(m->index(0, RequirementsModel::kKind), RequirementsModel::kDelayInSamples));
    QCOMPARE(QString::fromStdString(requirementExpression(w.document()->input().requirements[0])),
             QString("delay-margin>=0.5T"));
    QCOMPARE(m->index(0, RequirementsModel::kBound).data().toString(), QString("0.5 T"));
    QVERIFY(m->setData(m->index(0, RequirementsModel::kKind),
                       static_cast<int>(RequirementKind::DelayMargin))); // in seconds
    QVERIFY(!w.document()->input().requirements[0].inSamples);
    QCOMPARE(m->index(0, RequirementsModel::kBound).data().toString(), QString("0.05 s"));
    QVERIFY(m->setData(m->index(0, RequirementsModel::kRobust), Qt::Checked, Qt::CheckStateRole));
    QVERIFY(w.document()->input().requirements[0].robust);
    // Every edit was one step: undo walks back to no requirement.
    QUndoStack* undo = w.document()->undoStack();
    for (int i = 0; i < 6; ++i) {
        undo->undo();
    }
    QVERIFY(w.document()->input().requirements.empty());
    QCOMPARE(m->rowCount(), 0);
    undo->redo();
    QCOMPARE(m->rowCount(), 1);
    // Remove takes the selected row.
    p->table()->setCurrentIndex(m->index(0, 0));
    p->removeSelected();
    QVERIFY(w.document()->input().requirements.empty());
}

void TestRequirementsWindow::verdictsInTheGainsTable() {
    MainWindow w;
    DesignInput in = w.document()->input();
    in.requirements = {req("settling<=0.8"), req("delay-margin>=0.5T"),
                       req("robust:gain-margin>=1.6")};
    w.document()->replace(in, "requirements");
    const GainsModel* m = w.gains()->model();
    QTRY_COMPARE(m->rowCount(), GainsModel::kRowCount + 3);
    // On the nonlinear arm the LQR settles in 1.8 s, the deadbeat in 0.2 s (section 5); the
    // LQR's delay margin is 0.803 samples (section 8.3); 20 % lighter its gain margin is 1.46.
    QTRY_COMPARE(verdict(w, 0, Controller::Lqr), QString("✗ 1.8"));
    QCOMPARE(verdict(w, 0, Controller::Deadbeat), QString("✓ 0.2"));
    QCOMPARE(verdict(w, 1, Controller::Lqr), QString("✓ 0.8032"));
    QCOMPARE(verdict(w, 2, Controller::Lqr), QString("✗ 1.463"));
    QVERIFY(m->index(GainsModel::kRowCount + 2, GainsModel::column(Controller::Lqr))
                .data(Qt::ToolTipRole)
                .toString()
                .contains("worst of 3 arms at mass x0.8"));
    QCOMPARE(m->index(GainsModel::kRowCount, GainsModel::column(Controller::Lqr))
                 .data(Qt::ForegroundRole)
                 .value<QBrush>()
                 .color(),
             colors::fail());
    QCOMPARE(m->headerData(GainsModel::kRowCount, Qt::Vertical).toString(),
             QString("settling ≤ 0.8 s"));
    // The same verdicts as core's check.
    const Design design = computeDesign(in);
    const std::vector<RequirementResult> core =
        checkRequirements(in, design, Controller::Lqr, Plant::Nonlinear, in.requirements);
    QCOMPARE(core[2].pass, false);
    // A disabled requirement leaves the table; the copied table has the rows.
    in.requirements[1].enabled = false;
    w.document()->replace(in, "requirements");
    QTRY_COMPARE(m->rowCount(), GainsModel::kRowCount + 2);
    QVERIFY(w.gains()->tableText().contains("settling ≤ 0.8 s"));
    w.document()->undoStack()->undo();
    QTRY_COMPARE(m->rowCount(), GainsModel::kRowCount + 3);
}

void TestRequirementsWindow::boundsAreDrawn() {
    MainWindow w;
    const ResponsePlots::RequirementLines& lines = w.plots()->requirementLines();
    QVERIFY(!lines.settlingTime->visible());
    DesignInput in = w.document()->input();
    in.requirements = {req("settling<=0.8"),    req("settling<=1.2"),  req("overshoot<=5"),
                       req("peak-torque<=0.2"), req("gain-margin>=2"), req("phase-margin>=30")};
    w.document()->replace(in, "requirements");
    QTRY_VERIFY(lines.settlingTime->visible());
    QCOMPARE(lines.settlingTime->point1->coords().x(), 0.8); // the strictest
    // The band of the metrics: +-2 % of the 0.5 rad step around theta_r.
    QCOMPARE(lines.settlingBand[0]->point1->coords().y(), 0.5 + 0.01);
    QCOMPARE(lines.settlingBand[1]->point1->coords().y(), 0.5 - 0.01);
    QCOMPARE(lines.overshoot->point1->coords().y(), 0.5 + 0.05 * 0.5);
    QCOMPARE(lines.peakTorque[0]->point1->coords().y(), 0.2);
    QCOMPARE(lines.peakTorque[1]->point1->coords().y(), -0.2);
    QVERIFY(lines.torqueText->visible());
    // The u axis shows the bound when the torque comes near it (0.083 of 0.2 N m does not).
    in.requirements.push_back(req("peak-torque<=0.1"));
    w.document()->replace(in, "requirements");
    QTRY_COMPARE(lines.peakTorque[0]->point1->coords().y(), 0.1);
    QCPAxis* u = w.plots()->axisRect(Quantity::Torque)->axis(QCPAxis::atLeft);
    QVERIFY2(u->range().upper >= 0.1, qPrintable(QString::number(u->range().upper)));
    // The margins' bounds on the Bode plot: -20 log10 2 dB and -180 + 30 deg.
    w.loop()->setEvaluation(*w.evaluator()->sharedEvaluation());
    QCPItemStraightLine* gm = w.loop()->bode()->marginBound(0);
    QCPItemStraightLine* pm = w.loop()->bode()->marginBound(1);
    QVERIFY(gm->visible() && pm->visible());
    QVERIFY(std::abs(gm->point1->coords().y() - -20.0 * std::log10(2.0)) < 1e-12);
    QCOMPARE(pm->point1->coords().y(), -150.0);
    // Without requirements nothing is drawn.
    in.requirements.clear();
    w.document()->replace(in, "requirements");
    QTRY_VERIFY(!lines.settlingTime->visible());
    QVERIFY(!lines.peakTorque[0]->visible() && !lines.overshoot->visible());
    w.loop()->setEvaluation(*w.evaluator()->sharedEvaluation());
    QVERIFY(!gm->visible() && !pm->visible());
}

void TestRequirementsWindow::everyKindFitsTheTable() {
    // At 1280 x 720 (the screen of this test) the gains table scrolls down, never sideways,
    // with a requirement of every kind, robust ones included.
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    DesignInput in = w.document()->input();
    for (const char* text :
         {"settling<=0.8", "rise<=0.3", "overshoot<=5", "steady-error<=0.001", "peak-torque<=0.2",
          "recovery<=1", "gain-margin>=2", "phase-margin>=45", "delay-margin>=0.5T",
          "sensitivity-peak<=2", "robust:delay-margin>=0.02", "robust:sensitivity-peak<=2.5"}) {
        in.requirements.push_back(req(text));
    }
    w.document()->replace(in, "requirements");
    QTRY_COMPARE(w.gains()->model()->rowCount(), GainsModel::kRowCount + 12);
    QTableView* table = w.gains()->table();
    QTRY_VERIFY(!table->horizontalScrollBar()->isVisible());
    for (int r = GainsModel::kRowCount; r < table->model()->rowCount(); ++r) { // none clipped
        QVERIFY(table->rowHeight(r) >= table->verticalHeader()->sectionSizeHint(r));
    }
    QCOMPARE(w.gains()->model()->headerData(GainsModel::kRowCount + 11, Qt::Vertical).toString(),
             QString("Ms ≤ 2.5\nrobust"));
}

void TestRequirementsWindow::tuneAppliesOneStep() {
    MainWindow w;
    const DesignInput in = requireFive(w);
    RequirementsPanel* p = w.requirements();
    p->varyBox("period")->setChecked(true);
    const int steps = w.document()->undoStack()->count();
    QVERIFY(p->tuneButton()->isEnabled());
    int moves = 0; // the bar moves while it runs (every 40 ms at most, 100 ms at least)
    QObject::connect(p->progress(), &QProgressBar::valueChanged, [&moves] { ++moves; });
    p->tuneButton()->click();
    QVERIFY(p->isTuning());
    QVERIFY(!p->tuneButton()->isEnabled() && p->cancelButton()->isEnabled());
    QTRY_VERIFY_WITH_TIMEOUT(!p->isTuning(), 60000);
    QVERIFY(p->lastResult() && p->lastResult()->feasible);
    QVERIFY2(moves >= 3, qPrintable(QString::number(moves)));
    QCOMPARE(p->progress()->value(), p->progress()->maximum());
    // One step, which sets the four fields of the design the tuner found (core's, same seed).
    QCOMPARE(w.document()->undoStack()->count(), steps + 1);
    TuneSpec spec;
    spec.vary = parseTuneVariables("q1,q2,r,period", in, Controller::Lqr);
    const TuneResult core = tune(in, spec);
    QCOMPARE(w.document()->input().q1, core.input.q1);
    QCOMPARE(w.document()->input().r, core.input.r);
    QCOMPARE(w.document()->input().period, core.input.period);
    QTRY_VERIFY(verdict(w, 0, Controller::Lqr).startsWith("✓"));
    w.document()->undoStack()->undo();
    QCOMPARE(w.document()->input().q1, 4.0);
    QCOMPARE(w.document()->input().period, 0.1);
}

void TestRequirementsWindow::tuneCancels() {
    MainWindow w;
    DesignInput in = w.document()->input();
    in.requirements = {req("settling<=0.8")};
    w.document()->replace(in, "requirements");
    RequirementsPanel* p = w.requirements();
    const DesignInput before = w.document()->input();
    p->tuneButton()->click();
    p->cancelButton()->click();
    QTRY_VERIFY_WITH_TIMEOUT(!p->isTuning(), 30000);
    QVERIFY(!p->lastResult());
    QVERIFY2(p->message().contains("canceled"), qPrintable(p->message()));
    QVERIFY(w.document()->input() == before);
    QVERIFY(p->tuneButton()->isEnabled());
}

// Issue 17: a search stopped by its time budget says so in the panel, with what it reached,
// and the closest or best design it found is still offered.
void TestRequirementsWindow::tuneSaysItsBudgetEnded() {
    MainWindow w;
    requireFive(w);
    RequirementsPanel* p = w.requirements();
    p->setTimeBudget(0.05); // the whole search takes seconds
    p->tuneButton()->click();
    QTRY_VERIFY_WITH_TIMEOUT(!p->isTuning(), 60000);
    QVERIFY(p->lastResult());
    QVERIFY(p->lastResult()->evaluations < 2000);
    QVERIFY2(p->message().contains("the tuner stopped at its time budget of 0.05 s after") &&
                 p->message().contains("the best design found by then is kept"),
             qPrintable(p->message()));
    QCOMPARE(QString::fromStdString(p->lastResult()->message).isEmpty(), false);
}

QTEST_MAIN(TestRequirementsWindow)
#include "test_requirements_window.moc"
