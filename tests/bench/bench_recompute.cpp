// Benchmarks (reported, never asserted): a full recompute of the paper's example in core, and
// a slider change to a finished replot in the design window (offscreen). Prints one line per
// figure, "name: median unit".

#include "evaluation.h"
#include "lane_integrator.h"
#include "main_window.h"
#include "parameter_panel.h"
#include "response_plots.h"
#include "sweep.h"

#include <qcustomplot.h>

#include "resident_memory.h"
#include <QApplication>
#include <QElapsedTimer>

#include "evaluator.h"
#include <QFile>
#include <QSlider>

#include <algorithm>
#include <cstdio>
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
} // namespace

int main(int argc, char** argv) {
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    std::printf("lane kernel: %s\n", laneKernel());
    for (int n : {100, 1000, 10000}) {
        DesignInput in = presetInput(Preset::Paper);
        in.simulation.duration = n * in.period;
        const int runs = n >= 10000 ? 21 : 101;
        // As the window does: into the arrays of an earlier evaluation, the design recomputed.
        Evaluation e;
        evaluate(in, nullptr, e);
        volatile double sink = 0;
        const double us = medianMicroseconds(runs, [&](int i) {
            in.q1 = 4.0 + 1e-3 * (i % 2); // a real change every run
            evaluate(in, nullptr, e);
            sink = sink +
                   e.responses[Evaluation::index(Controller::Lqr, Plant::Nonlinear)].metrics.cost;
        });
        std::printf("full recompute N=%d: %.1f us\n", n, us);
    }
    {
        // A gain sweep of 10^6 designs (both controllers' gains) on all cores.
        const DesignInput base = presetInput(Preset::Paper);
        std::vector<double> times;
        for (int run = 0; run < 3; ++run) {
            QElapsedTimer t;
            t.start();
            const std::vector<GainRow> rows =
                sweepGains(base, GridSpec{-3.0, 3.0, 1000}, GridSpec{0.01, 0.3, 1000}, 0);
            times.push_back(t.nsecsElapsed() / 1e6);
            if (rows.size() != 1000000u) {
                return 1;
            }
        }
        std::printf("sweep of 10^6 designs on %u threads: %.0f ms\n",
                    std::max(1u, std::thread::hardware_concurrency()), median(times));
    }
    for (int n : {1000, 10000}) {
        ui::MainWindow w;
        w.resize(1500, 950);
        w.show();
        DesignInput in = presetInput(Preset::Paper);
        in.simulation.duration = n * in.period;
        // "Finished replot": the response plot has drawn the new responses once (its drawn()
        // signal: a full replot, or the curves layer alone when nothing else changed), with
        // whatever else the event loop does before that (large designs are evaluated in the
        // background, the other panels update).
        bool replotted = false;
        QObject::connect(w.plots(), &ui::ResponsePlots::drawn, [&replotted] { replotted = true; });
        auto finish = [&] {
            while (!replotted || w.evaluator()->isBusy()) {
                QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents);
            }
        };
        auto idle = [] { // the rest of the window repaints, outside the timed part
            QCoreApplication::sendPostedEvents();
            QCoreApplication::processEvents();
        };
        w.setDesign(in);
        replotted = false;
        finish();
        idle();
        ui::ParameterControl* q1 = w.parameters()->control("q1");
        const double us = medianMicroseconds(
            n >= 10000 ? 21 : 51,
            [&](int i) {
                replotted = false;
                q1->setValue(i % 2 ? 4.0 : 4.5);
                finish();
            },
            idle);
        std::printf("slider change to replot N=%d: %.2f ms\n", n, us / 1e3);
        // The same while the slider is held (a drag draws without antialiasing).
        QSlider* slider = q1->slider();
        slider->setSliderDown(true);
        const int start = slider->value();
        const double drag = medianMicroseconds(
            n >= 10000 ? 21 : 51,
            [&](int i) {
                replotted = false;
                slider->setValue(start + (i % 2 ? 7 : -7));
                finish();
            },
            idle);
        slider->setSliderDown(false);
        std::printf("slider drag step to replot N=%d: %.2f ms\n", n, drag / 1e3);
        // And until every panel of the window has repainted.
        const double window = medianMicroseconds(
            n >= 10000 ? 21 : 51,
            [&](int i) {
                replotted = false;
                q1->setValue(i % 2 ? 4.0 : 4.5);
                finish();
                idle();
            },
            [] {});
        std::printf("slider change to whole window repainted N=%d: %.2f ms\n", n, window / 1e3);
        if (n == 10000) {
            std::printf("resident memory with the window at N=10000: %.0f MB\n",
                        armtune::ui::residentMegabytes());
        }
    }
    return 0;
}
