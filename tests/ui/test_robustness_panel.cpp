// The Robustness tab under the offscreen platform: its maps hold the cells core computes, an
// unstable cell is hatched (the paper's deadbeat on a rod 40 % lighter), a click on a cell
// sets the real arm there in one undo step, a drag storm ends with the last input's map after
// few computations, a hidden tab computes nothing, and the Monte Carlo band reaches the
// response plots with its summary in the table. The studies run on every core, at a lower
// priority than the window's thread.

#include "compare.h"

#include "document.h"
#include "evaluator.h"
#include "main_window.h"
#include "response_plots.h"
#include "robustness_map.h"
#include "robustness_panel.h"

#include <qcustomplot.h>

#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableWidget>
#include <QTest>
#include <QUndoStack>

#include <QThread>

#include <algorithm>
#include <cmath>
#include <thread>

#ifdef __linux__
#include <sys/resource.h>
#include <unistd.h>
#endif

using namespace armtune;
using namespace armtune::ui;

namespace {

constexpr int kTimeout = 60000; // ms: a debug build under load; never a timing assertion

/// Sets a panel's grid (both axes from..to, n x n).
void setGrid(RobustnessPanel& p, double from, double to, int n) {
    for (int a = 0; a < 2; ++a) {
        p.from(a)->setValue(from);
        p.to(a)->setValue(to);
        p.count(a)->setValue(n);
    }
}

/// Waits until the panel shows the result of its current request.
bool settled(const RobustnessPanel& p) {
    return QTest::qWaitFor(
        [&p] {
            return !p.evaluator()->isBusy() && p.evaluator()->result() &&
                   p.evaluator()->result()->request == p.request();
        },
        kTimeout);
}

QDockWidget* raiseRobustness(MainWindow& w) {
    auto* dock = w.findChild<QDockWidget*>("robustnessDock");
    dock->raise();
    return dock;
}

} // namespace

class TestRobustnessPanel : public QObject {
    Q_OBJECT
private slots:
    void mapHoldsTheCoreCells();
    void unstableCellIsHatched();
    void clickSetsTheRealArmInOneStep();
    void dragStormEndsWithTheLastInput();
    void hiddenTabComputesNothing();
    void monteCarloBandReachesThePlots();
    void studiesRunBelowTheWindow();
    void previewSizes();
    void longResponsesShowAPreviewFirst();
    void aNewerDesignStopsTheWholeMap();
    void hoverDoesNotMoveTheMap();
};

void TestRobustnessPanel::mapHoldsTheCoreCells() {
    RobustnessPanel panel;
    panel.resize(700, 600);
    panel.show();
    DesignInput in = presetInput(Preset::Paper);
    in.realArm.friction = 0.001; // kept by the map, unlike the real mass and length
    panel.setInput(in);
    setGrid(panel, 0.8, 1.2, 5);
    panel.setShown(true);
    QVERIFY(settled(panel));
    const std::vector<RobustnessRow> direct =
        mismatchMap(in, GridSpec{0.8, 1.2, 5}, GridSpec{0.8, 1.2, 5}, SecondAxis::LengthRatio,
                    Plant::Nonlinear, 1);
    QCOMPARE(direct.size(), std::size_t{50});
    RobustnessMap* map = panel.map();
    int settledCells = 0;
    for (int row = 0; row < 5; ++row) {
        for (int col = 0; col < 5; ++col) {
            for (Controller c : {Controller::Deadbeat, Controller::Lqr}) {
                const RobustnessRow& d = direct[2 * (5 * row + col) + (c == Controller::Lqr)];
                const RobustnessRow* shown = map->row(c, {col, row});
                QVERIFY(shown);
                QCOMPARE(shown->massRatio, d.massRatio);
                QCOMPARE(shown->lengthRatio, d.lengthRatio);
                QCOMPARE(shown->peakTorque, d.peakTorque);
                const double cell = map->timeMap(c)->data()->cell(col, row);
                if (d.stable && d.settlingTime) {
                    QCOMPARE(cell, *d.settlingTime);
                    ++settledCells;
                } else {
                    QVERIFY2(std::isnan(cell), "only a settled cell has a colour");
                }
            }
        }
    }
    QVERIFY(settledCells > 0);
    // The model itself, in the middle, settles as the design does (docs/method.md 4: 0.2 s).
    QCOMPARE(map->timeMap(Controller::Deadbeat)->data()->cell(2, 2), 0.2);
    QCOMPARE(map->colorScale()->label(), QStringLiteral("settling time (s)"));
    QVERIFY(map->describe(Controller::Deadbeat, {2, 2}).contains("mass ratio 1.000"));
    QVERIFY(map->describe(Controller::Deadbeat, {2, 2}).contains("settles in 0.2 s"));
}

void TestRobustnessPanel::unstableCellIsHatched() {
    // docs/method.md section 9: a rod 28 % lighter breaks the deadbeat; at 0.6 it diverges.
    RobustnessPanel panel;
    panel.resize(700, 600);
    panel.show();
    panel.setInput(presetInput(Preset::Paper));
    setGrid(panel, 0.6, 1.0, 3);
    panel.setShown(true);
    QVERIFY(settled(panel));
    RobustnessMap* map = panel.map();
    const RobustnessRow* light = map->row(Controller::Deadbeat, {0, 2}); // 0.6, length 1
    QVERIFY(light);
    QCOMPARE(light->massRatio, 0.6);
    QCOMPARE(light->lengthRatio, 1.0);
    QVERIFY(!light->stable);
    QVERIFY(std::isnan(map->timeMap(Controller::Deadbeat)->data()->cell(0, 2)));
    QVERIFY(std::isnan(map->statusMap(Controller::Deadbeat)->data()->cell(0, 2)));
    QVERIFY(map->describe(Controller::Deadbeat, {0, 2}).contains("unstable"));
    // On screen the cell shows the hatch (the unstable colour) and no settling colour.
    map->plot()->replot();
    const QImage image = map->plot()->toPixmap().toImage();
    const QPointF centre = map->cellCenter(Controller::Deadbeat, {0, 2});
    int hatch = 0;
    for (int dx = -6; dx <= 6; ++dx) {
        for (int dy = -6; dy <= 6; ++dy) {
            const QColor px = image.pixelColor(centre.toPoint() + QPoint(dx, dy));
            hatch += px.red() > 150 && px.green() < 60 && px.blue() < 80 ? 1 : 0;
        }
    }
    QVERIFY2(hatch > 5, qPrintable(QStringLiteral("%1 hatch pixels").arg(hatch)));
    // The model's cell, stable and settled, is not hatched.
    const QPointF model = map->cellCenter(Controller::Deadbeat, {2, 1});
    const QColor px = image.pixelColor(model.toPoint());
    QVERIFY(!(px.red() > 150 && px.green() < 60));
}

void TestRobustnessPanel::clickSetsTheRealArmInOneStep() {
    MainWindow w;
    w.show();
    raiseRobustness(w);
    RobustnessPanel* panel = w.robustness();
    setGrid(*panel, 0.8, 1.2, 3);
    QTRY_VERIFY_WITH_TIMEOUT(panel->isShown(), kTimeout);
    QVERIFY(settled(*panel));
    const DesignInput before = w.document()->input();
    QVERIFY(before.realArm.sameMass && before.realArm.sameLength);
    QUndoStack* undo = w.document()->undoStack();
    const int steps = undo->count();
    QCustomPlot* plot = panel->map()->plot();
    const QPoint at = panel->map()->cellCenter(Controller::Lqr, {2, 0}).toPoint(); // 1.2, 0.8
    QTest::mouseClick(plot, Qt::LeftButton, {}, at);
    const DesignInput& after = w.document()->input();
    QVERIFY(!after.realArm.sameMass && !after.realArm.sameLength);
    ARMTUNE_COMPARE_REL(after.realArm.mass, 1.2 * before.arm.mass, 1e-12);
    ARMTUNE_COMPARE_REL(after.realArm.length, 0.8 * before.arm.length, 1e-12);
    QCOMPARE(undo->count(), steps + 1);
    QCOMPARE(undo->undoText(), QStringLiteral("Change real arm from the robustness map"));
    // The map does not change with the real arm; the cross moves there.
    QVERIFY(!panel->evaluator()->isBusy());
    ARMTUNE_COMPARE_REL(panel->map()->cross(Controller::Lqr)->data()->at(0)->key, 1.2, 1e-12);
    ARMTUNE_COMPARE_REL(panel->map()->cross(Controller::Lqr)->data()->at(0)->value, 0.8, 1e-12);
    undo->undo();
    QVERIFY(w.document()->input() == before);
    QCOMPARE(undo->count() - undo->index(), 1); // one step undone
}

void TestRobustnessPanel::dragStormEndsWithTheLastInput() {
    RobustnessPanel panel;
    panel.setInput(presetInput(Preset::Paper));
    setGrid(panel, 0.8, 1.2, 5);
    panel.setShown(true);
    QVERIFY(settled(panel));
    const int before = panel.evaluator()->computations();
    DesignInput in = presetInput(Preset::Paper);
    for (int i = 0; i < 50; ++i) {
        in.setpoint = 0.3 + 0.004 * i; // a slider drag, faster than the map
        panel.setInput(in);
    }
    QVERIFY(settled(panel));
    const int ran = panel.evaluator()->computations() - before;
    QVERIFY2(ran >= 1 && ran <= 4, qPrintable(QStringLiteral("%1 computations").arg(ran)));
    QCOMPARE(panel.evaluator()->result()->request.input.setpoint, in.setpoint);
    const std::vector<RobustnessRow> direct =
        mismatchMap(in, GridSpec{0.8, 1.2, 5}, GridSpec{0.8, 1.2, 5}, SecondAxis::LengthRatio,
                    Plant::Nonlinear, 1);
    const RobustnessRow* shown = panel.map()->row(Controller::Lqr, {3, 1});
    QCOMPARE(shown->peakTorque, direct[2 * (5 * 1 + 3) + 1].peakTorque);
    QCOMPARE(shown->cost, direct[2 * (5 * 1 + 3) + 1].cost);
}

void TestRobustnessPanel::hiddenTabComputesNothing() {
    MainWindow w;
    w.show();
    RobustnessPanel* panel = w.robustness();
    QVERIFY(!panel->isShown()); // the Gains tab is in front
    for (int i = 0; i < 10; ++i) {
        w.document()->setField(QStringLiteral("setpoint"), 0.4 + 0.01 * i, true);
    }
    w.document()->endDrag();
    setGrid(*panel, 0.7, 1.3, 4);
    QCOMPARE(panel->evaluator()->computations(), 0);
    QVERIFY(!panel->evaluator()->result());
    raiseRobustness(w); // shown: computed once, for the design as it is now
    QTRY_VERIFY_WITH_TIMEOUT(panel->isShown(), kTimeout);
    QVERIFY(settled(*panel));
    QCOMPARE(panel->evaluator()->computations(), 1);
    QCOMPARE(panel->evaluator()->result()->request.input.setpoint, 0.49);
}

void TestRobustnessPanel::monteCarloBandReachesThePlots() {
    MainWindow w;
    w.show();
    raiseRobustness(w);
    RobustnessPanel* panel = w.robustness();
    setGrid(*panel, 0.9, 1.1, 2);
    panel->armsBox()->setValue(20);
    panel->seedBox()->setValue(4);
    panel->monteCarloToggle()->setChecked(true);
    QTRY_VERIFY_WITH_TIMEOUT(panel->isShown(), kTimeout);
    QVERIFY(settled(*panel));
    const MonteCarloResult direct =
        monteCarlo(w.document()->input(), 20, 0.2, 4, Plant::Nonlinear, 1);
    const QString stable =
        QStringLiteral("%1 % of 20").arg(100.0 * direct.lqr->fractionStable, 0, 'g', 4);
    QCOMPARE(panel->summaryTable()->item(0, 1)->text(), stable);
    QVERIFY(panel->summaryTable()->isVisible());
    ResponsePlots* plots = w.plots();
    for (Controller c : {Controller::Deadbeat, Controller::Lqr}) {
        QCPGraph* lo = plots->bandGraph(c, false);
        QCPGraph* hi = plots->bandGraph(c, true);
        QVERIFY(lo->visible() && hi->visible());
        QVERIFY(hi->data()->size() > 50);
        QCOMPARE(hi->channelFillGraph(), lo);
        QCOMPARE(hi->data()->size(), lo->data()->size());
        for (int i = 0; i < hi->data()->size(); ++i) {
            ARMTUNE_VERIFY_BELOW(lo->data()->at(i)->value, hi->data()->at(i)->value);
        }
    }
    // A new design withdraws the band until its own is computed; turning it off removes it.
    w.document()->setField(QStringLiteral("setpoint"), 0.45, false);
    QVERIFY(!plots->bandGraph(Controller::Lqr, true)->visible());
    QVERIFY(settled(*panel));
    QVERIFY(plots->bandGraph(Controller::Lqr, true)->visible());
    panel->monteCarloToggle()->setChecked(false);
    QVERIFY(!plots->bandGraph(Controller::Lqr, true)->visible());
}

QTEST_MAIN(TestRobustnessPanel)
#include "test_robustness_panel.moc"

void TestRobustnessPanel::studiesRunBelowTheWindow() {
#ifndef __linux__
    QSKIP("the nice value of a thread is Linux's");
#else
    // The premise: a thread lowered by lowerStudyThread() starts its threads (core's study
    // threads are std::thread) at the same nice value, while the caller's stays where it was.
    const int window = getpriority(PRIO_PROCESS, static_cast<id_t>(gettid()));
    int lowered = -100, child = -100;
    std::thread([&] {
        lowered = lowerStudyThread();
        std::thread([&] { child = getpriority(PRIO_PROCESS, static_cast<id_t>(gettid())); }).join();
    }).join();
    QCOMPARE(lowered, std::max(window, kStudyNice));
    QCOMPARE(child, lowered);
    QCOMPARE(getpriority(PRIO_PROCESS, static_cast<id_t>(gettid())), window);

    RobustnessPanel panel;
    panel.resize(700, 600);
    panel.show();
    setGrid(panel, 0.8, 1.2, 3);
    panel.setInput(presetInput(Preset::Paper));
    panel.setShown(true);
    QVERIFY(settled(panel));
    QCOMPARE(panel.evaluator()->threads(),
             static_cast<unsigned>(std::max(1, QThread::idealThreadCount())));
    QCOMPARE(panel.evaluator()->workerNice(), std::max(window, kStudyNice));
#endif
}

void TestRobustnessPanel::previewSizes() {
    RobustnessRequest q;
    q.input = robustnessInput(presetInput(Preset::Paper)); // N = 90
    q.massRatio.count = q.second.count = 41;
    QVERIFY(!previewOf(q)); // 41 * 41 * 90 = 151,290: the whole at once
    q.input.simulation.duration = 1000 * q.input.period;
    const std::optional<RobustnessRequest> p = previewOf(q);
    QVERIFY(p);
    QCOMPARE(p->massRatio.count, 5); // floor(sqrt(25000 / 1000))
    QCOMPARE(p->second.count, 5);
    QCOMPARE(p->massRatio.from, q.massRatio.from);
    QCOMPARE(p->second.to, q.second.to);
    q.monteCarlo = true;
    q.arms = 1000;
    const std::optional<RobustnessRequest> both = previewOf(q);
    QVERIFY(both);
    QCOMPARE(both->massRatio.count, 3); // half the cost each: sqrt(12.5), 12 arms
    QCOMPARE(both->arms, 12);
    QCOMPARE(both->seed, q.seed);
}

void TestRobustnessPanel::longResponsesShowAPreviewFirst() {
    // N = 2000 and a 9 x 9 map: 162,000 arm-samples, beyond kPreviewAbove. The panel shows
    // the 3 x 3 preview (floor(sqrt(25000 / 2000)) = 3), then the whole map, which is core's.
    RobustnessPanel panel;
    panel.resize(700, 600);
    panel.show();
    setGrid(panel, 0.7, 1.3, 9);
    DesignInput in = presetInput(Preset::Paper);
    in.simulation.duration = 2000 * in.period;
    std::vector<std::shared_ptr<const RobustnessResult>> published;
    connect(panel.evaluator(), &RobustnessEvaluator::computed, this,
            [&published](std::shared_ptr<const RobustnessResult> r) { published.push_back(r); });
    panel.setInput(in);
    panel.setShown(true);
    QVERIFY(settled(panel));
    QCOMPARE(published.size(), std::size_t{2});
    const auto first = published.front();
    const auto last = published.back();
    QVERIFY(first->preview());
    QCOMPARE(first->request.massRatio.count, 3);
    QCOMPARE(first->map.size(), std::size_t{3 * 3 * 2});
    QVERIFY(first->asked == panel.request());
    QVERIFY(!last->preview());
    QCOMPARE(last->map.size(), std::size_t{9 * 9 * 2});
    QVERIFY(panel.statusText().startsWith(QStringLiteral("9 × 9 real arms")));
    const std::vector<RobustnessRow> direct =
        mismatchMap(robustnessInput(in), GridSpec{0.7, 1.3, 9}, GridSpec{0.7, 1.3, 9},
                    SecondAxis::LengthRatio, Plant::Nonlinear, 1, false);
    const RobustnessRow* shown = panel.map()->row(Controller::Deadbeat, {8, 0});
    QCOMPARE(shown->cost, direct[2 * 8].cost);
    QCOMPARE(shown->settlingTime, direct[2 * 8].settlingTime);
    // The preview's corner is the same real arm (both grids end at 0.7 and 1.3).
    QCOMPARE(first->map[2 * 2].massRatio, 1.3);
    QCOMPARE(first->map[2 * 2].cost, direct[2 * 8].cost);
}

void TestRobustnessPanel::aNewerDesignStopsTheWholeMap() {
    // A drag on a long response: the next design comes as soon as the preview of the first is
    // on screen, while its whole map (21 x 21 at N = 2000, on one thread: well over 100 ms,
    // against the 10 ms the test's event loop may take to pass the preview on) is computed.
    // That map is stopped on the way and never published; the next design's (N = 90, no
    // preview) is.
    RobustnessPanel panel;
    panel.evaluator()->setThreads(1);
    setGrid(panel, 0.7, 1.3, 21);
    DesignInput in = presetInput(Preset::Paper);
    in.simulation.duration = 2000 * in.period;
    std::vector<std::shared_ptr<const RobustnessResult>> published;
    bool moved = false;
    const DesignInput next = presetInput(Preset::Paper);
    connect(panel.evaluator(), &RobustnessEvaluator::computed, this,
            [&](std::shared_ptr<const RobustnessResult> r) {
                published.push_back(r);
                if (!moved) { // the first preview is drawn: the slider moves on
                    moved = true;
                    panel.setInput(next);
                }
            });
    panel.setInput(in);
    panel.setShown(true);
    QTRY_VERIFY_WITH_TIMEOUT(moved, kTimeout);
    QVERIFY(settled(panel));
    QCOMPARE(panel.evaluator()->stopped(), 1);
    QCOMPARE(panel.evaluator()->computations(), 2);
    QCOMPARE(published.size(), std::size_t{2}); // the first's preview, the next's whole map
    QVERIFY(published[0]->preview());
    QCOMPARE(published[0]->asked.input.simulation.duration, in.simulation.duration);
    QVERIFY(!published[1]->preview());
    QCOMPARE(published[1]->request.input.simulation.duration, next.simulation.duration);
    QCOMPARE(published[1]->map.size(), std::size_t{21 * 21 * 2});
}

void TestRobustnessPanel::hoverDoesNotMoveTheMap() {
    // The read-out under the maps grew from one line to two when a cell's description
    // wrapped, and the maps shrank under the pointer: a click then pressed one cell and
    // released on another, and set no real arm (seen under Xvfb at 1280 x 720). The dock's
    // size there is about 505 x 380.
    RobustnessPanel panel;
    panel.resize(505, 380);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    setGrid(panel, 0.6, 1.4, 5);
    panel.setInput(presetInput(Preset::Paper));
    panel.setShown(true);
    QVERIFY(settled(panel));
    QCoreApplication::processEvents();
    QCustomPlot* plot = panel.map()->plot();
    const QSize before = plot->size();
    const QString hint = panel.map()->readout();
    const QPoint at = panel.map()->cellCenter(Controller::Deadbeat, {4, 0}).toPoint();
    QTest::mouseMove(plot, at);
    QTRY_VERIFY(panel.map()->readout() != hint);
    QVERIFY2(panel.map()->readout().size() > 80, qPrintable(panel.map()->readout())); // wraps
    QCoreApplication::sendPostedEvents();
    QCoreApplication::processEvents();
    QCOMPARE(plot->size(), before);
}
