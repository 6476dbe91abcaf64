// Every worker of the window under the offscreen platform (issue 17, thread safety): the
// evaluation, the robustness map and Monte Carlo, the tuner, the explorer and the gain
// schedule each take a burst of requests, compute at most the one in flight and the newest,
// and show the newest's result; and a window whose workers all run heavy jobs is destroyed
// in under a second (scripts/test runs this test under ThreadSanitizer too, and under
// AddressSanitizer, whose leak check at exit finds anything a stopped worker left behind).

#include "sanitizer.h"

#include "document.h"
#include "evaluator.h"
#include "explorer_panel.h"
#include "gain_schedule.h"
#include "mailbox.h"
#include "main_window.h"
#include "requirement.h"
#include "requirements_panel.h"
#include "robustness_evaluator.h"
#include "robustness_panel.h"
#include "tuner.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QLineEdit>
#include <QMessageBox>
#include <QSettings>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <memory>
#include <thread>
#include <utility>
#include <vector>

using namespace armtune;
using namespace armtune::ui;

namespace {

constexpr int kBurst = 12;
constexpr int kTimeout = 120000; // ms: a sanitizer build under load; never a timing assertion

/// The close bound: 1 s, the issue's; the sanitizer builds run the same code 5-80x slower, so
/// there the bound is 10 s (their point is the races and the leaks, not the time).
constexpr qint64 kCloseBoundMs = test::kSanitized ? 10000 : 1000;

DesignInput withSetpoint(double setpoint) {
    DesignInput in = presetInput(Preset::Paper);
    in.setpoint = setpoint;
    return in;
}

/// A shown window that discards its changes at close, with a heavy design (4000 samples a
/// response, so the evaluation runs on its worker) and these requirements; null if it was
/// never exposed.
std::unique_ptr<MainWindow> heavyWindow(QSettings* settings,
                                        std::vector<Requirement> requirements) {
    auto w = std::make_unique<MainWindow>(settings);
    w->setSaveQuestion([] { return QMessageBox::Discard; });
    w->show();
    if (!QTest::qWaitForWindowExposed(w.get())) {
        return nullptr;
    }
    DesignInput in = w->document()->input();
    in.simulation.duration = 400.0;
    in.requirements = std::move(requirements);
    w->document()->replace(in, "heavy");
    return w;
}

} // namespace

class TestWorkers : public QObject {
    Q_OBJECT
private slots:
    void evaluationBurst();
    void robustnessBurst();
    void tunerBurst();
    void explorerBurst();
    void scheduleBurst();
    void scheduleHiddenWaits();
    void closingStopsEveryWorker();
    void mailboxDeliversInOrder();
    void mailboxDeletedDropsItsCalls();
};

void TestWorkers::evaluationBurst() {
    Evaluator e;
    DesignInput in = presetInput(Preset::Paper);
    in.simulation.duration = 400.0; // 4000 samples x 10 substeps: in the background
    const int before = e.evaluationCount();
    for (int i = 0; i < kBurst; ++i) {
        in.q1 = 1.0 + 0.5 * i;
        e.setInput(in);
    }
    QVERIFY(e.isBusy());
    QTRY_VERIFY_WITH_TIMEOUT(!e.isBusy(), kTimeout);
    QVERIFY2(e.evaluationCount() - before <= 2,
             qPrintable(QString::number(e.evaluationCount() - before)));
    QCOMPARE(e.evaluation().input, in);
}

void TestWorkers::robustnessBurst() {
    RobustnessEvaluator e;
    RobustnessRequest r;
    r.massRatio = {0.6, 1.4, 15};
    r.second = {0.6, 1.4, 15};
    r.monteCarlo = true;
    r.arms = 200;
    for (int i = 0; i < kBurst; ++i) {
        r.input = robustnessInput(withSetpoint(0.3 + 0.02 * i));
        e.setRequest(r);
    }
    QVERIFY(e.isBusy());
    QTRY_VERIFY_WITH_TIMEOUT(!e.isBusy(), kTimeout);
    QVERIFY2(e.computations() <= 2, qPrintable(QString::number(e.computations())));
    QVERIFY(e.result());
    QVERIFY(e.result()->request == r);
    QVERIFY(!e.result()->preview());
    QCOMPARE(e.result()->map.size(), std::size_t{15 * 15 * 2});
    QVERIFY(e.result()->monteCarlo.has_value());
    // The newest map is core's, cell by cell.
    const std::vector<RobustnessRow> core =
        mismatchMap(r.input, r.massRatio, r.second, r.axis, r.plant, 1, false);
    QCOMPARE(e.result()->map.size(), core.size());
    for (std::size_t i = 0; i < core.size(); ++i) {
        QCOMPARE(e.result()->map[i].cost, core[i].cost);
    }
}

void TestWorkers::tunerBurst() {
    RequirementsPanel p;
    std::vector<DesignInput> applied;
    connect(&p, &RequirementsPanel::applyRequested, this,
            [&applied](const DesignInput& after) { applied.push_back(after); });
    DesignInput in = presetInput(Preset::Paper);
    for (int i = 0; i < kBurst; ++i) {
        in.requirements = {parseRequirement("settling<=" + std::to_string(0.7 + 0.02 * i))};
        p.setInput(in);
        p.startTune();
    }
    QVERIFY(p.isTuning());
    QTRY_VERIFY_WITH_TIMEOUT(!p.isTuning(), kTimeout);
    QCOMPARE(p.tuneRuns(), 2); // the first, stopped by the second, then the newest
    QCOMPARE(applied.size(), std::size_t{1});
    const DesignInput& after = applied.front();
    QCOMPARE(after.requirements, in.requirements);
    // The newest request's design: core's tuner on it, with the same seed.
    TuneSpec spec;
    spec.plant = Plant::Nonlinear;
    spec.seed = static_cast<std::uint64_t>(in.sensor.seed);
    spec.vary = parseTuneVariables("q1,q2,r", in, Controller::Lqr);
    const TuneResult core = tune(in, spec);
    QVERIFY(p.lastResult());
    QCOMPARE(p.lastResult()->input.q1, core.input.q1);
    QCOMPARE(p.lastResult()->input.r, core.input.r);
    QCOMPARE(after.q1, core.input.q1);
}

void TestWorkers::explorerBurst() {
    ExplorerPanel p;
    p.rGrid()->setText("0.01:100:15");
    p.q1Grid()->setText("0.1:100:15");
    p.setShown(true);
    DesignInput in = presetInput(Preset::Paper);
    for (int i = 0; i < kBurst; ++i) {
        in.r = 1.0 + 0.1 * i;
        p.setInput(in);
    }
    QVERIFY(p.isBusy());
    QTRY_VERIFY_WITH_TIMEOUT(!p.isBusy(), kTimeout);
    QVERIFY2(p.computations() <= 2, qPrintable(QString::number(p.computations())));
    QCOMPARE(p.points().size(), std::size_t{15 * 15 + 1});
    QCOMPARE(p.points().back().r, in.r); // the last point is the current design
    ExploreSpec here;
    here.r = {in.r, in.r, 1};
    here.q1 = {in.q1, in.q1, 1};
    here.period = {in.period, in.period, 1};
    here.logarithmic = false;
    QCOMPARE(p.points().back().peakTorque, explore(in, here, 1).front().peakTorque);
}

void TestWorkers::scheduleBurst() {
    int calls = 0; // on the worker thread, one at a time
    GainSchedulePanel p([&calls](const DesignInput& in, bool follows) {
        ++calls;
        return Evaluator::gainScheduleOf(in, 181, follows);
    });
    p.invalidate(presetInput(Preset::Paper), presetInput(Preset::Paper).operatingPoint());
    p.show();
    QVERIFY(QTest::qWaitForWindowExposed(&p));
    QTRY_VERIFY_WITH_TIMEOUT(!p.isBusy(), kTimeout);
    const int before = p.computations();
    DesignInput in;
    for (int i = 0; i < kBurst; ++i) {
        in = withSetpoint(0.3 + 0.02 * i);
        in.arm.mass = 0.1 + 0.01 * i;
        p.invalidate(in, in.operatingPoint());
    }
    QVERIFY(p.isBusy());
    QTRY_VERIFY_WITH_TIMEOUT(!p.isBusy(), kTimeout);
    QVERIFY2(p.computations() - before <= 2,
             qPrintable(QString::number(p.computations() - before)));
    QCOMPARE(calls, p.computations());
    QCOMPARE(p.shownInput(), in);
    const std::vector<GainRow> core = Evaluator::gainScheduleOf(in, 181, false);
    QCOMPARE(p.rows().size(), core.size());
    QCOMPARE(p.rows()[120].lqrK, core[120].lqrK);
}

// A sweep that ends after the panel was hidden leaves the newest input for when it is shown
// again, as every other input that comes while it is hidden.
void TestWorkers::scheduleHiddenWaits() {
    std::atomic<bool> hold{true};
    GainSchedulePanel p([&hold](const DesignInput& in, bool follows) {
        while (hold) {
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
        return Evaluator::gainScheduleOf(in, 181, follows);
    });
    p.show();
    QVERIFY(QTest::qWaitForWindowExposed(&p));
    p.invalidate(withSetpoint(0.3), withSetpoint(0.3).operatingPoint()); // held on the worker
    QVERIFY(p.isBusy());
    const DesignInput newest = withSetpoint(0.7);
    p.invalidate(newest, newest.operatingPoint()); // pending behind it
    const int started = p.computations();
    p.hide();
    hold = false;
    QTRY_VERIFY_WITH_TIMEOUT(!p.isBusy(), kTimeout);
    QTest::qWait(50);
    QCOMPARE(p.computations(), started); // nothing computed while hidden
    p.show();
    QTRY_VERIFY_WITH_TIMEOUT(p.computations() == started + 1 && !p.isBusy(), kTimeout);
    QCOMPARE(p.shownInput(), newest);
}

void TestWorkers::closingStopsEveryWorker() {
    QTemporaryDir dir;
    QSettings settings(dir.filePath("settings.ini"), QSettings::IniFormat);
    qint64 idleMs = 0;
    {
        // The same window and design with no worker running: what destroying the widgets
        // costs by itself.
        std::unique_ptr<MainWindow> idle = heavyWindow(&settings, {});
        QVERIFY(idle);
        QTRY_VERIFY_WITH_TIMEOUT(!idle->evaluator()->isBusy(), kTimeout);
        QElapsedTimer clock;
        clock.start();
        QVERIFY(idle->close());
        idle.reset();
        idleMs = clock.elapsed();
    }
    std::unique_ptr<MainWindow> w = heavyWindow(&settings, {parseRequirement("settling<=0.8")});
    QVERIFY(w);
    // A fine map (41 x 41 arms) with a Monte Carlo of 2000 arms.
    RobustnessPanel* robustness = w->robustness();
    for (int a = 0; a < 2; ++a) {
        robustness->count(a)->setValue(41);
    }
    robustness->monteCarloToggle()->setChecked(true);
    robustness->armsBox()->setValue(2000);
    robustness->setShown(true);
    // The explorer on a 40 x 40 grid, the tuner, and the gain schedule.
    w->explorer()->rGrid()->setText("0.01:100:40");
    w->explorer()->q1Grid()->setText("0.1:100:40");
    w->explorer()->setShown(true);
    w->requirements()->startTune();
    w->schedule()->setShown(true);
    QTRY_VERIFY_WITH_TIMEOUT(!w->evaluator()->isBusy() || w->evaluator()->evaluationCount() > 1,
                             kTimeout);
    QTest::qWait(200); // every worker in the middle of its job
    QVERIFY(robustness->evaluator()->isBusy());
    QVERIFY(w->explorer()->isBusy());
    QVERIFY(w->requirements()->isTuning());
    QElapsedTimer clock;
    clock.start();
    QVERIFY(w->close());
    const qint64 closed = clock.elapsed();
    w.reset();
    const qint64 ms = clock.elapsed();
    qInfo("closing the window with every worker busy took %lld ms (close() %lld ms; idle, the "
          "same window took %lld ms)",
          static_cast<long long>(ms), static_cast<long long>(closed),
          static_cast<long long>(idleMs));
    QVERIFY2(ms < kCloseBoundMs, qPrintable(QString::number(ms)));
}

// The handoff every worker above uses: calls posted from a worker thread, each with a payload
// the worker filled, run on the window's thread in order with the payload whole. The window's
// thread stays busy in processEvents meanwhile, the case in which ThreadSanitizer missed Qt's
// own synchronization of queued lambdas (mailbox.h); under TSan this case checks that the
// handoff is synchronized where TSan sees it.
void TestWorkers::mailboxDeliversInOrder() {
    constexpr int kCalls = test::kSanitized ? 2000 : 20000;
    Mailbox box;
    std::vector<int> order;
    order.reserve(kCalls);
    bool whole = true;
    std::thread worker([&box, &order, &whole] {
        for (int i = 0; i < kCalls; ++i) {
            auto payload = std::make_shared<std::vector<int>>(16, i); // written here
            box.post([&order, &whole, i, payload] {
                order.push_back(i);
                whole =
                    whole && payload->size() == 16 && payload->front() == i && payload->back() == i;
            });
        }
    });
    QElapsedTimer clock;
    clock.start();
    while (static_cast<int>(order.size()) < kCalls && clock.elapsed() < kTimeout) {
        QCoreApplication::processEvents(); // awake: takes the events without waiting for them
    }
    worker.join();
    QCoreApplication::processEvents();
    QCOMPARE(static_cast<int>(order.size()), kCalls);
    QVERIFY(std::is_sorted(order.begin(), order.end()));
    QCOMPARE(order.back(), kCalls - 1);
    QVERIFY(whole);
    QCOMPARE(box.pending(), std::size_t(0));
}

// A mailbox deleted with calls still queued drops them, as Qt drops a deleted receiver's events.
void TestWorkers::mailboxDeletedDropsItsCalls() {
    int ran = 0;
    auto box = std::make_unique<Mailbox>();
    std::thread worker([&box, &ran] {
        for (int i = 0; i < 10; ++i) {
            box->post([&ran] { ++ran; });
        }
    });
    worker.join();
    QCOMPARE(box->pending(), std::size_t(10));
    box.reset();
    QCoreApplication::processEvents();
    QCOMPARE(ran, 0);
    Mailbox kept; // and one that lives runs them
    kept.post([&ran] { ++ran; });
    kept.post([&ran] { ran *= 10; });
    QTRY_COMPARE(ran, 10);
}

QTEST_MAIN(TestWorkers)
#include "test_workers.moc"
