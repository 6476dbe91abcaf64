// Soak test (issue 6): 10^4 random edits in one window, through the same controls the user
// has: parameter changes over each control's whole range, the switches, undo and redo, and
// save/open round trips. No crash, no leak (the sanitizer pass of scripts/test checks leaks),
// resident memory that stays put, and at the end a window whose evaluation equals a fresh
// computation of its final input, bit for bit.

#include "compare.h"

#include "design_file.h"
#include "document.h"
#include "evaluation.h"
#include "evaluator.h"
#include "explorer.h"
#include "explorer_panel.h"
#include "gains_panel.h"
#include "loop_panel.h"
#include "main_window.h"
#include "parameter_control.h"
#include "parameter_panel.h"
#include "resident_memory.h"
#include "robustness_evaluator.h"
#include "robustness_panel.h"

#include "sanitizer.h"
#include <QCheckBox>

#include <QComboBox>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include <cmath>
#include <random>

using namespace armtune;
using namespace armtune::ui;

/// The input the panel's controls show: `in` with every control's value read back. A value
/// that follows a model field while it does not apply shows the model's (kept when it does),
/// and θ0 shows θr while the model is linearized at the setpoint.
DesignInput shownByPanel(const ParameterPanel& panel, DesignInput in) {
    for (const FieldSpec& f : designFields()) {
        const QString key = QString::fromLatin1(f.key);
        if (const ParameterControl* c = panel.control(key)) {
            const char* shown = f.follows[0] != '\0'                   ? f.follows
                                : std::string(f.offWord) == "setpoint" ? "setpoint"
                                                                       : "";
            const bool showsModel =
                shown[0] != '\0' && !f.appliesTo(in) && c->value() == findField(shown)->get(in);
            f.set(in, showsModel ? f.get(in) : c->value());
        } else if (const QCheckBox* box = panel.check(key)) {
            const bool on = box->isChecked();
            f.set(in, f.type == FieldType::Boolean ? (on ? 1.0 : 0.0) : (on ? 0.0 : 1.0));
        } else if (const QComboBox* combo = panel.choice(key)) {
            f.set(in, combo->currentIndex());
        }
    }
    return in;
}

class TestSoak : public QObject {
    Q_OBJECT
private slots:
    void tenThousandEdits();
    void tenThousandEditsWithThePanelsShown();
};

namespace {
void sameResponse(const Response& a, const Response& b) {
    QCOMPARE(a.result.ok(), b.result.ok());
    QCOMPARE(a.result.error, b.result.error);
    if (!a.result.ok()) {
        return;
    }
    const SimulationResult& x = *a.result.value;
    const SimulationResult& y = *b.result.value;
    QCOMPARE(x.angle, y.angle);
    QCOMPARE(x.velocity, y.velocity);
    QCOMPARE(x.torque, y.torque);
    QCOMPARE(x.fineTime, y.fineTime);
    QCOMPARE(x.fineAngle, y.fineAngle);
    QCOMPARE(x.status, y.status);
    QCOMPARE(a.metrics.cost, b.metrics.cost);
}

/// The designs of `shown` and `fresh`: the same gains (and P), bit for bit.
void sameDesign(const Evaluation& shown, const Evaluation& fresh) {
    QCOMPARE(shown.design.deadbeat.ok(), fresh.design.deadbeat.ok());
    if (fresh.design.deadbeat.ok()) {
        QCOMPARE(shown.design.deadbeat.value->K, fresh.design.deadbeat.value->K);
    }
    QCOMPARE(shown.design.lqr.ok(), fresh.design.lqr.ok());
    if (fresh.design.lqr.ok()) {
        QCOMPARE(shown.design.lqr.value->K, fresh.design.lqr.value->K);
        QCOMPARE(shown.design.lqr.value->P, fresh.design.lqr.value->P);
    }
}

/// The soak's random draws: one generator and one distribution, drawn from in a fixed order.
struct Draws {
    std::mt19937_64 rng{6};
    std::uniform_real_distribution<double> unit{0.0, 1.0};
    double operator()() { return unit(rng); }
};

/// A random value over the control's range (periods from 5 ms, horizons up to 2000), one of
/// its ends 5 % of the time.
double randomValue(const ParameterSpec& s, Draws& draw) {
    const double lo = s.name == "period" ? 5e-3 : s.min;
    const double hi = s.name == "period" ? 1.0 : s.name == "horizon" ? 2000.0 : s.max;
    const double x = draw();
    if (draw() < 0.05) {
        return x < 0.5 ? lo : hi; // the ends of the valid range
    }
    if (s.scale == SliderScale::Logarithmic && lo > 0.0) {
        return std::exp(std::log(lo) + x * (std::log(hi) - std::log(lo)));
    }
    return lo + x * (hi - lo);
}

struct SoakCounts {
    int edits = 0, undos = 0, redos = 0, trips = 0;
};

/// One random operation: a control edit (62 %), a switch (4 %), undo (15 %), redo (15 %) or a
/// save/open round trip of `file` (4 %). A failed round trip is fatal
/// (QTest::currentTestFailed() after the call).
void randomOperation(MainWindow& w, const QList<ParameterControl*>& controls, const QString& file,
                     Draws& draw, SoakCounts& n) {
    QUndoStack* undo = w.document()->undoStack();
    const double pick = draw();
    if (pick < 0.62) {
        ParameterControl* c =
            controls[static_cast<int>(draw() * controls.size()) % controls.size()];
        c->setValue(randomValue(c->spec(), draw));
        ++n.edits;
    } else if (pick < 0.66) {
        const double which = draw();
        if (which < 0.4) {
            w.parameters()->linearizeAtSetpoint()->toggle();
        } else if (which < 0.7) {
            w.parameters()->limitTorque()->toggle();
        } else {
            QComboBox* h = w.parameters()->holdingTorque();
            h->setCurrentIndex((h->currentIndex() + 1) % h->count());
        }
        ++n.edits;
    } else if (pick < 0.81) {
        if (undo->canUndo()) {
            undo->undo();
            ++n.undos;
        }
    } else if (pick < 0.96) {
        if (undo->canRedo()) {
            undo->redo();
            ++n.redos;
        }
    } else {
        const DesignInput before = w.document()->input();
        QVERIFY(w.saveFileAs(file));
        QVERIFY(w.openFile(file));
        QCOMPARE(w.document()->input(), before);
        ++n.trips;
    }
}
} // namespace

void TestSoak::tenThousandEdits() {
    QTemporaryDir dir;
    QSettings settings(dir.filePath("settings.ini"), QSettings::IniFormat);
    MainWindow w(&settings);
    w.setErrorSink([](const QString&) {}); // refused edits are part of the soak
    w.setSaveQuestion([] { return QMessageBox::Discard; });
    w.resize(1200, 800);
    // Not shown: the soak is about state, not pixels (the other ui tests draw), and 10^4
    // replots would be most of its time.
    // Short responses and horizons, so 10^4 evaluations stay quick also in the sanitizer pass
    // (a Debug build, 20 times slower): 0.5 s with periods from 5 ms, horizons up to 2000
    // (test_envelope covers the extremes). The base design is opened from a file, so no undo
    // brings back the 9 s default.
    DesignInput base = presetInput(Preset::Paper);
    base.simulation.duration = 0.5;
    const QString file = dir.filePath("soak.json");
    writeDesignFile(file.toStdString(), base);
    QVERIFY(w.openFile(file));
    QList<ParameterControl*> controls;
    for (ParameterControl* c : w.parameters()->findChildren<ParameterControl*>()) {
        if (c->spec().name != "simulation.duration" && c->spec().name != "simulation.substeps") {
            controls << c;
        }
    }
    QVERIFY(controls.size() >= 12);
    Draws draw;
    QUndoStack* undo = w.document()->undoStack();
    const double startMegabytes = residentMegabytes();
    SoakCounts n;
    // 10^4 edits; 2500 of the same sequence in the sanitizer build (support/sanitizer.h).
    const int total = test::kSanitized ? 2500 : 10000;
    for (int i = 0; i < total; ++i) {
        randomOperation(w, controls, file, draw, n);
        if (QTest::currentTestFailed()) {
            return; // a failed save/open round trip ends the test
        }
        // The window always ends up showing the input it was given: long designs run in the
        // background (undo can bring back the 9 s duration), so wait for it now and then; in
        // between, edits arrive while it computes, as in a drag.
        if (i % 97 == 0) {
            QTRY_VERIFY_WITH_TIMEOUT(!w.evaluator()->isBusy(), 30000);
            QCOMPARE(w.evaluator()->evaluation().input, w.document()->input());
            QCOMPARE(shownByPanel(*w.parameters(), w.document()->input()), w.document()->input());
        }
    }
    const auto [edits, undos, redos, trips] = n;
    qInfo("%d edits, %d undos, %d redos, %d save/open round trips; resident %.0f -> %.0f MB", edits,
          undos, redos, trips, startMegabytes, residentMegabytes());
    QVERIFY(edits > total / 2 && undos > total / 20 && redos > total / 100 && trips > total / 50);
    // The end state equals a fresh computation of the final input.
    QTRY_VERIFY_WITH_TIMEOUT(!w.evaluator()->isBusy(), 30000);
    const DesignInput last = w.document()->input();
    QCOMPARE(w.evaluator()->evaluation().input, last);
    const Evaluation fresh = evaluate(last);
    const Evaluation& shown = w.evaluator()->evaluation();
    sameDesign(shown, fresh);
    if (QTest::currentTestFailed()) {
        return;
    }
    for (std::size_t k = 0; k < fresh.responses.size(); ++k) {
        sameResponse(shown.responses[k], fresh.responses[k]);
    }
    QCOMPARE(shown.warnings(), fresh.warnings());
    // Undoing everything returns to the state of the last file opened.
    while (undo->canUndo()) {
        undo->undo();
    }
    QTRY_VERIFY_WITH_TIMEOUT(!w.evaluator()->isBusy(), 30000);
    QCOMPARE(w.document()->input(), readDesignFile(file.toStdString()));
    // No growth beyond the buffers of the largest design seen. (Under AddressSanitizer freed
    // memory sits in its quarantine, so there the leak check at exit is the test.)
#if !ARMTUNE_SANITIZED
    QVERIFY2(residentMegabytes() < startMegabytes + 100.0,
             qPrintable(QString::number(residentMegabytes())));
#endif
}

// Issue 17: the soak again with the window on screen and the three panels that compute in the
// background visible at once (the Loop panel's plots, the Robustness map, the trade-off
// explorer; floated out of their tab group so that none hides another). Every edit reaches
// them all while their workers run, are stopped and start again; the events are processed
// after every tenth edit, so that they also draw. At the end each shows the last edit's
// values, and resident memory over the last thousand edits is within 5 % of the first
// thousand's.
void TestSoak::tenThousandEditsWithThePanelsShown() {
    MainWindow w;
    w.setErrorSink([](const QString&) {});
    w.setSaveQuestion([] { return QMessageBox::Discard; });
    w.resize(1280, 720);
    DesignInput base = presetInput(Preset::Paper);
    base.simulation.duration = 0.5;
    w.setDesign(base);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    int x = 0;
    for (const char* name : {"loopDock", "robustnessDock", "explorerDock"}) {
        auto* dock = w.findChild<QDockWidget*>(name);
        QVERIFY(dock);
        dock->setFloating(true);
        dock->show();
        dock->setGeometry(x, 400, 420, 320);
        x += 430;
        QVERIFY(QTest::qWaitForWindowExposed(dock));
        QVERIFY(dock->widget()->isVisible());
    }
    QTRY_VERIFY(w.robustness()->isShown());
    QList<ParameterControl*> controls;
    for (ParameterControl* c : w.parameters()->findChildren<ParameterControl*>()) {
        if (c->spec().name != "simulation.duration" && c->spec().name != "simulation.substeps") {
            controls << c;
        }
    }
    Draws draw;
    // 10^4 edits; 300 of the same sequence in the sanitizer builds (where they take 50 s a
    // thousand), where memory is not measured (AddressSanitizer's quarantine holds what was
    // freed).
    const int total = test::kSanitized ? 300 : 10000;
    std::vector<double> megabytes, atRest;
    QElapsedTimer clock;
    clock.start();
    for (int i = 0; i < total; ++i) {
        ParameterControl* c =
            controls[static_cast<int>(draw() * controls.size()) % controls.size()];
        c->setValue(randomValue(c->spec(), draw));
        if (i % 10 == 9) {
            // As the application's event loop does, with the deferred deletions (which a bare
            // processEvents() outside a loop leaves queued: QLabel's text controls pile up).
            QCoreApplication::processEvents();
            QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
        }
        if (i % 50 == 49) {
            megabytes.push_back(residentMegabytes());
        }
        if (i % 1000 == 999 || i + 1 == total) {
            // At rest after each thousand: what the window keeps, without the working sets
            // of the studies in flight (which the peaks above include).
            QTRY_VERIFY_WITH_TIMEOUT(!w.evaluator()->isBusy() &&
                                         !w.robustness()->evaluator()->isBusy() &&
                                         !w.explorer()->isBusy(),
                                     60000);
            QTest::qWait(50);
            atRest.push_back(residentMegabytes());
        }
    }
    const double editSeconds = clock.elapsed() / 1000.0;
    // Idle: every panel on the last edit's design.
    const DesignInput last = w.document()->input();
    QTRY_VERIFY_WITH_TIMEOUT(!w.evaluator()->isBusy(), 60000);
    QTRY_VERIFY_WITH_TIMEOUT(!w.robustness()->evaluator()->isBusy(), 60000);
    QTRY_VERIFY_WITH_TIMEOUT(!w.explorer()->isBusy(), 60000);
    QCoreApplication::processEvents();
    QCOMPARE(w.evaluator()->evaluation().input, last);
    QCOMPARE(shownByPanel(*w.parameters(), last), last);
    const Evaluation fresh = evaluate(last);
    LoopPanel loop;
    loop.setEvaluation(fresh);
    for (Controller c : {Controller::Deadbeat, Controller::Lqr}) {
        QCOMPARE(w.loop()->summary(c), loop.summary(c));
    }
    const auto robust = w.robustness()->evaluator()->result();
    QVERIFY(robust);
    QVERIFY(!robust->preview());
    QCOMPARE(robust->request.input, robustnessInput(last));
    QVERIFY(!w.explorer()->points().empty());
    const ExplorePoint& here = w.explorer()->points().back(); // the current design's point
    QCOMPARE(here.r, last.r);
    QCOMPARE(here.q1, last.q1);
    QCOMPARE(here.period, last.period);
    ExploreSpec one;
    one.r = {last.r, last.r, 1};
    one.q1 = {last.q1, last.q1, 1};
    one.period = {last.period, last.period, 1};
    one.logarithmic = false;
    one.controller = Controller::Lqr;
    one.plant = Plant::Nonlinear;
    const ExplorePoint again = explore(last, one).front();
    QCOMPARE(here.designed, again.designed);
    QCOMPARE(here.settlingTime, again.settlingTime);
    QCOMPARE(here.peakTorque, again.peakTorque);
    // A thousand edits' samples (all of them when there are fewer, as in the sanitizer builds).
    const std::size_t perThousand = std::min<std::size_t>(1000 / 50, megabytes.size());
    QVERIFY(perThousand > 0);
    auto peak = [&](std::size_t from) { // the highest of a thousand edits' samples
        return *std::max_element(megabytes.begin() + static_cast<std::ptrdiff_t>(from),
                                 megabytes.begin() +
                                     static_cast<std::ptrdiff_t>(from + perThousand));
    };
    for (std::size_t k = 0; k + perThousand <= megabytes.size(); k += perThousand) {
        qInfo("edits %zu to %zu: resident at most %.1f MB", k / perThousand * 1000,
              k / perThousand * 1000 + 999, peak(k));
    }
    const double first = peak(0), lastThousand = peak(megabytes.size() - perThousand);
    QString rest;
    for (double mb : atRest) {
        rest += QString::number(mb, 'f', 1) + " ";
    }
    qInfo("%d edits with the panels shown in %.1f s; robustness computed %d, stopped %d; "
          "resident at most %.1f MB over the first thousand, %.1f MB over the last (%+.2f %%); "
          "at rest after each thousand: %s MB",
          total, editSeconds, w.robustness()->evaluator()->computations(),
          w.robustness()->evaluator()->stopped(), first, lastThousand,
          100.0 * (lastThousand - first) / first, qPrintable(rest));
#if !ARMTUNE_SANITIZED
    // The growth the issue bounds: at rest after the first thousand edits and after the last
    // (the peaks, with whatever the studies hold in flight at a sample, vary by ±1.5 MB).
    QVERIFY2(atRest.back() < 1.05 * atRest.front(),
             qPrintable(QString("%1 MB -> %2 MB").arg(atRest.front()).arg(atRest.back())));
#endif
}

QTEST_MAIN(TestSoak)
#include "test_soak.moc"
