// Benchmarks (reported, never asserted): a full recompute of the paper's example in core, and
// a slider change to a finished replot in the design window (offscreen). Prints one line per
// figure, "name: median unit". "bench_recompute loop" prints the Loop panel's figures alone.

#include "document.h"
#include "evaluation.h"
#include "lane_integrator.h"
#include "loop_panel.h"
#include "main_window.h"
#include "margins.h"
#include "parameter_panel.h"
#include "recovery.h"
#include "response_plots.h"
#include "robustness.h"
#include "robustness_map.h"
#include "robustness_panel.h"
#include "sweep.h"

#include <qcustomplot.h>

#include "resident_memory.h"
#include <QApplication>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QSpinBox>

#include "evaluator.h"
#include <QFile>
#include <QSlider>
#include <QTemporaryDir>

#include <algorithm>
#ifdef __GLIBC__
#include <malloc.h>
#endif
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

using namespace armtune;

namespace {
double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

/// Median of `runs` timings of f(i); between runs (untimed) `between()`.
template <class F, class G> double medianMicroseconds(int runs, F&& f, G&& between) {
    std::vector<double> times;
    QElapsedTimer t;
    for (int i = 0; i < runs; ++i) {
        t.start();
        f(i);
        times.push_back(t.nsecsElapsed() / 1e3);
        between();
    }
    return median(times);
}

template <class F> double medianMicroseconds(int runs, F&& f) {
    return medianMicroseconds(runs, f, [] {});
}

/// "full recompute N=...": evaluate() of the paper's example with N samples; with `realArm`,
/// on a real arm with Coulomb friction, angle noise and a fractional computation delay; with
/// `beyond`, the five controllers beyond the paper on as well (docs/method.md sections 10, 11:
/// a delay of 0.05 s compensated, the LQI, the minimum-time law under u_max = 0.15 N m, the
/// scheduled LQR from 0 to the setpoint).
void benchFullRecompute(int n, bool realArm = false, bool beyond = false) {
    DesignInput in = presetInput(Preset::Paper);
    in.simulation.duration = n * in.period;
    if (realArm) {
        in.realArm.friction = 0.003;
        in.sensor.noise = 1e-3;
        in.sensor.delay = 0.0234; // not on the substep grid
    }
    if (beyond) {
        in.sensor.delay = 0.05;
        in.simulation.limitTorque = true;
        in.simulation.maxTorque = 0.15;
        in.controllers.compensateDelay = true;
        in.controllers.lqi = true;
        in.controllers.minTime = true;
        in.controllers.scheduled = true;
    }
    const int runs = n >= 10000 ? 21 : 101;
    // As the window does: into the arrays of an earlier evaluation, the design recomputed.
    Evaluation e;
    evaluate(in, nullptr, e);
    volatile double sink = 0;
    const double us = medianMicroseconds(runs, [&](int i) {
        in.q1 = 4.0 + 1e-3 * (i % 2); // a real change every run
        evaluate(in, nullptr, e);
        sink =
            sink + e.responses[Evaluation::index(Controller::Lqr, Plant::Nonlinear)].metrics.cost;
    });
    std::printf("full recompute N=%d%s: %.1f us\n", n,
                beyond    ? " (controllers beyond the paper on)"
                : realArm ? " (friction, noise, delay)"
                          : "",
                us);
}

/// "margins of both controllers": controllerMargins() of the paper's example (the sweep of
/// L and every refinement).
void benchMargins() {
    const DesignInput in = presetInput(Preset::Paper);
    const Design d = computeDesign(in);
    volatile double sink = 0;
    const double us = medianMicroseconds(2001, [&](int) {
        const ControllerMargins m = controllerMargins(in, d);
        sink = sink + m.lqr->sensitivityPeak;
    });
    std::printf("margins of both controllers: %.1f us\n", us);
}

/// "mismatch map 41 x 41" and "Monte Carlo of 1000 arms": both controllers on the nonlinear
/// arm at the paper's N = 90, on all cores.
void benchRobustness() {
    const DesignInput in = presetInput(Preset::Paper);
    std::vector<double> map, mapMargins, mc;
    for (int run = 0; run < 5; ++run) {
        QElapsedTimer t;
        t.start();
        const auto rows = mismatchMap(in, GridSpec{0.5, 1.5, 41}, GridSpec{0.5, 1.5, 41},
                                      SecondAxis::LengthRatio, Plant::Nonlinear, 0, false);
        map.push_back(t.nsecsElapsed() / 1e6);
        t.start();
        const auto withMargins = mismatchMap(in, GridSpec{0.5, 1.5, 41}, GridSpec{0.5, 1.5, 41},
                                             SecondAxis::LengthRatio, Plant::Nonlinear);
        mapMargins.push_back(t.nsecsElapsed() / 1e6);
        t.start();
        const MonteCarloResult r = monteCarlo(in, 1000, 0.2, 1, Plant::Nonlinear);
        mc.push_back(t.nsecsElapsed() / 1e6);
        if (rows.size() != 2u * 41 * 41 || withMargins.size() != rows.size() ||
            r.rows.size() != 2000u) {
            std::printf("robustness: wrong row count\n");
        }
    }
    std::printf("mismatch map 41 x 41, both controllers, nonlinear, N = 90 (the window's, no "
                "margins): %.1f ms\n",
                median(map));
    std::printf("the same map with every cell's margins (armtune-cli robustness): %.1f ms\n",
                median(mapMargins));
    std::printf("Monte Carlo of 1000 arms, both controllers: %.1f ms\n", median(mc));
}

/// "sweep of 10^6 designs": a gain sweep of 10^6 designs (both controllers' gains) on all
/// cores. False when the sweep did not return every row.
bool benchSweep() {
    const DesignInput base = presetInput(Preset::Paper);
    std::vector<double> times;
    for (int run = 0; run < 3; ++run) {
        QElapsedTimer t;
        t.start();
        const std::vector<GainRow> rows =
            sweepGains(base, GridSpec{-3.0, 3.0, 1000}, GridSpec{0.01, 0.3, 1000}, 0);
        times.push_back(t.nsecsElapsed() / 1e6);
        if (rows.size() != 1000000u) {
            return false;
        }
    }
    std::printf("sweep of 10^6 designs on %u threads: %.0f ms\n",
                std::max(1u, std::thread::hardware_concurrency()), median(times));
    return true;
}

/// A design window on the paper's example with N samples, and its "finished replot": the
/// response plot has drawn the new responses once (its drawn() signal: a full replot, or the
/// curves layer alone when nothing else changed), with whatever else the event loop does
/// before that (large designs are evaluated in the background, the other panels update).
class WindowBench {
public:
    explicit WindowBench(int n) : n_(n) {
        w_.resize(1500, 950);
        w_.show();
        DesignInput in = presetInput(Preset::Paper);
        in.simulation.duration = n * in.period;
        QObject::connect(w_.plots(), &ui::ResponsePlots::drawn, [this] { replotted_ = true; });
        w_.setDesign(in);
        replotted_ = false;
        finish();
        idle();
        q1_ = w_.parameters()->control("q1");
    }

    int runs() const { return n_ >= 10000 ? 21 : 51; }

    void finish() {
        while (!replotted_ || w_.evaluator()->isBusy()) {
            QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents);
        }
    }

    /// The rest of the window repaints, outside the timed part.
    static void idle() {
        QCoreApplication::sendPostedEvents();
        QCoreApplication::processEvents();
    }

    /// "slider change to replot N=...".
    void sliderChange() {
        const double us = medianMicroseconds(
            runs(),
            [&](int i) {
                replotted_ = false;
                q1_->setValue(i % 2 ? 4.0 : 4.5);
                finish();
            },
            idle);
        std::printf("slider change to replot N=%d: %.2f ms\n", n_, us / 1e3);
    }

    /// "slider drag step to replot N=...": the same while the slider is held (a drag draws
    /// without antialiasing).
    void sliderDrag() {
        QSlider* slider = q1_->slider();
        slider->setSliderDown(true);
        const int start = slider->value();
        const double drag = medianMicroseconds(
            runs(),
            [&](int i) {
                replotted_ = false;
                slider->setValue(start + (i % 2 ? 7 : -7));
                finish();
            },
            idle);
        slider->setSliderDown(false);
        std::printf("slider drag step to replot N=%d: %.2f ms\n", n_, drag / 1e3);
    }

    /// "slider change to whole window repainted N=...": until every panel of the window has
    /// repainted.
    void wholeWindow() {
        const double window = medianMicroseconds(
            runs(),
            [&](int i) {
                replotted_ = false;
                q1_->setValue(i % 2 ? 4.0 : 4.5);
                finish();
                idle();
            },
            [] {});
        std::printf("slider change to whole window repainted N=%d: %.2f ms\n", n_, window / 1e3);
    }

    /// "slider change until the responses, the loop and the robustness map have repainted
    /// N=...": the Loop tab in front and the Robustness panel docked below the plots, both shown;
    /// timed to the map's first repaint for the new design (a preview when the map is beyond
    /// kPreviewAbove) and to its whole map.
    void withStudies() {
        ui::RobustnessPanel* panel = w_.robustness();
        auto* loop = w_.findChild<QDockWidget*>("loopDock");
        auto* robust = w_.findChild<QDockWidget*>("robustnessDock");
        loop->raise();
        w_.addDockWidget(Qt::BottomDockWidgetArea, robust); // out of the tabs, below the plots
        robust->show();
        QCoreApplication::processEvents();
        for (int a = 0; a < 2; ++a) {
            panel->count(a)->setValue(41);
        }
        bool first = false, whole = false;
        QObject::connect(panel->map()->plot(), &QCustomPlot::afterReplot, [&] {
            const auto& r = panel->map()->result();
            if (r && r->asked == panel->request()) {
                first = true;
                whole = whole || !r->preview();
            }
        });
        auto settle = [&] {
            while (!first || !replotted_ || w_.evaluator()->isBusy()) {
                QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents);
            }
            idle();
        };
        replotted_ = first = whole = false;
        q1_->setValue(4.25);
        settle(); // the panels' first showing
        std::vector<double> toFirst, toWhole;
        for (int i = 0; i < (n_ >= 10000 ? 5 : 11); ++i) {
            while (panel->evaluator()->isBusy() || !whole) { // the last map, wholly
                QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents);
            }
            idle();
            replotted_ = first = whole = false;
            QElapsedTimer t;
            t.start();
            q1_->setValue(i % 2 ? 4.0 : 4.5);
            settle();
            toFirst.push_back(t.nsecsElapsed() / 1e6);
            while (panel->evaluator()->isBusy() || !whole) {
                QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents);
            }
            toWhole.push_back(t.nsecsElapsed() / 1e6);
        }
        const auto& shown = panel->map()->result();
        const std::optional<ui::RobustnessRequest> preview = ui::previewOf(shown->asked);
        std::printf(
            "slider change until the responses, loop and robustness map have repainted "
            "N=%d: %.1f ms (%s)\n",
            n_, median(toFirst),
            preview ? qPrintable(QStringLiteral("a %1 x %1 preview").arg(preview->massRatio.count))
                    : "the whole 41 x 41 map");
        std::printf("the same until the whole 41 x 41 map N=%d: %.1f ms (%u threads)\n", n_,
                    median(toWhole), panel->evaluator()->threads());
    }

private:
    const int n_;
    ui::MainWindow w_;
    bool replotted_ = false;
    ui::ParameterControl* q1_ = nullptr;
};

/// "loop panel update": LoopPanel::setEvaluation() of the paper's example while the panel is
/// hidden (both loops' curves from loopGain, their markers, the plots' data and ranges;
/// alternately two designs, so every run changes every curve); "loop panel update and draw":
/// the same with the panel shown, until both of its plots have drawn.
void benchLoopPanel() {
    ui::LoopPanel panel;
    panel.resize(700, 420);
    DesignInput in = presetInput(Preset::Paper);
    const Evaluation a = evaluate(in);
    in.q1 = 4.5;
    const Evaluation b = evaluate(in);
    panel.setEvaluation(a);
    const double update =
        medianMicroseconds(201, [&](int i) { panel.setEvaluation(i % 2 ? a : b); });
    std::printf("loop panel update: %.1f us\n", update);
    panel.show();
    QCoreApplication::processEvents();
    const double drawn = medianMicroseconds(101, [&](int i) {
        panel.setEvaluation(i % 2 ? a : b);
        QCoreApplication::processEvents(); // the queued replots and the paint
    });
    std::printf("loop panel update and draw: %.2f ms\n", drawn / 1e3);
}

/// Crash recovery's write (issue 17): the recovery file of the paper's example with one change,
/// written atomically (a temporary, fsync, rename) as the idle timer does; and the
/// malloc_trim the window makes at most once a second, after a thousand edits.
void benchReliability() {
    QTemporaryDir dir;
    ui::MainWindow w;
    w.setErrorSink([](const QString&) {});
    w.enableRecovery(dir.filePath("recovery"));
    ui::Document* doc = w.document();
    const double write = medianMicroseconds(51, [&](int i) {
        doc->setField("arm.mass", 0.1 + 0.001 * (i % 2), false);
        w.recovery()->flush();
    });
    std::printf("recovery file written (atomic, fsync): %.2f ms\n", write / 1e3);
#ifdef __GLIBC__
    for (int i = 0; i < 1000; ++i) {
        doc->setField("arm.length", 0.3 + 0.0001 * i, false);
    }
    QCoreApplication::processEvents();
    const double trim = medianMicroseconds(21, [&](int) { malloc_trim(0); });
    std::printf("malloc_trim after 1000 edits: %.3f ms\n", trim / 1e3);
#endif
    w.recovery()->discard();
}

/// The window's figures for N samples, in this order, and its resident memory at N = 10000.
void benchWindow(int n) {
    WindowBench bench(n);
    bench.sliderChange();
    bench.sliderDrag();
    bench.wholeWindow();
    if (n == 1000) {
        bench.withStudies();
    }
    if (n == 10000) {
        std::printf("resident memory with the window at N=10000: %.0f MB\n",
                    armtune::ui::residentMegabytes());
    }
}
} // namespace

int main(int argc, char** argv) {
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    if (argc > 1 && std::string(argv[1]) == "loop") { // the Loop panel's figures alone
        benchLoopPanel();
        return 0;
    }
    if (argc > 1 && std::string(argv[1]) == "reliability") { // recovery and trim alone
        benchReliability();
        return 0;
    }
    if (argc > 1 && std::string(argv[1]) == "studies") { // the window with the studies alone
        WindowBench(1000).withStudies();
        WindowBench(90).withStudies();
        return 0;
    }
    std::printf("lane kernel: %s\n", laneKernel());
    for (int n : {100, 1000, 10000}) {
        benchFullRecompute(n);
    }
    for (int n : {1000, 10000}) {
        benchFullRecompute(n, true);
    }
    for (int n : {100, 1000}) {
        benchFullRecompute(n, false, true);
    }
    benchMargins();
    benchRobustness();
    if (!benchSweep()) {
        return 1;
    }
    benchLoopPanel();
    benchReliability();
    for (int n : {1000, 10000}) {
        benchWindow(n);
    }
    WindowBench(90).withStudies(); // the paper's own N: the whole map at once
    return 0;
}
