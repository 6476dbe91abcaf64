// Benchmarks of the Robustness tab (reported, never asserted): a 41 x 41 mismatch map of both
// controllers from a design change to the drawn map (the worker's compute, then the draw on
// the GUI thread), and the Monte Carlo study of 1000 arms with its band (core's monteCarlo(),
// without and with the band, and the band drawn on the response plots). Prints "name: median
// unit".

#include "response_plots.h"
#include "robustness_band.h"
#include "robustness_map.h"
#include "robustness_panel.h"

#include <qcustomplot.h>

#include <QApplication>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QSpinBox>
#include <QTest>

#include <algorithm>
#include <cstdio>
#include <vector>

using namespace armtune;
using namespace armtune::ui;

namespace {
double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

void benchMap(int runs) {
    RobustnessPanel panel;
    panel.resize(700, 600);
    panel.show();
    for (int a = 0; a < 2; ++a) {
        panel.count(a)->setValue(41);
    }
    std::vector<double> compute, draw, total;
    DesignInput in = presetInput(Preset::Paper);
    panel.setInput(in);
    for (int i = 0; i < runs; ++i) {
        in.setpoint = 0.5 + 0.01 * i; // a new design each run
        QElapsedTimer t;
        t.start();
        panel.setInput(in);
        panel.setShown(true);
        while (panel.evaluator()->isBusy()) { // woken by the worker's queued result (qWaitFor
            QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents); // polls in 10 ms)
        }
        const double computed = t.nsecsElapsed() / 1e6;
        QElapsedTimer d;
        d.start();
        panel.map()->plot()->replot(); // what the queued replot does, timed
        draw.push_back(d.nsecsElapsed() / 1e6);
        compute.push_back(computed);
        total.push_back(t.nsecsElapsed() / 1e6);
    }
    std::printf("robustness map 41x41 compute (%u threads, nonlinear): %.0f ms\n",
                panel.evaluator()->threads(), median(compute));
    std::printf("robustness map 41x41 draw: %.1f ms\n", median(draw));
    std::printf("robustness map 41x41 change to drawn map: %.0f ms\n", median(total));
}

void benchMonteCarlo(int runs, unsigned threads) {
    const DesignInput in = presetInput(Preset::Paper);
    std::vector<double> study, band, draw;
    ResponsePlots plots;
    plots.resize(900, 700);
    plots.show();
    plots.setEvaluation(std::make_shared<const Evaluation>(evaluate(in)));
    for (int i = 0; i < runs; ++i) {
        QElapsedTimer t;
        t.start();
        const MonteCarloResult r = monteCarlo(in, 1000, 0.2, 1 + i, Plant::Nonlinear, threads);
        study.push_back(t.nsecsElapsed() / 1e6);
        t.start();
        RobustnessBand collected; // the window's study: the rows and the band in one pass
        const MonteCarloResult both =
            monteCarlo(in, 1000, 0.2, 1 + i, Plant::Nonlinear, threads, &collected);
        band.push_back(t.nsecsElapsed() / 1e6);
        auto b = std::make_shared<const RobustnessBand>(std::move(collected));
        t.start();
        plots.setBand(b);
        plots.plot()->replot(); // what the queued replot does, timed
        draw.push_back(t.nsecsElapsed() / 1e6);
        (void)r;
        (void)both;
    }
    std::printf("monte carlo 1000 arms, rows and summary (%u threads): %.0f ms\n", threads,
                median(study));
    std::printf("monte carlo 1000 arms with the band, one pass (%u threads): %.0f ms\n", threads,
                median(band));
    std::printf("monte carlo band draw on the response plots: %.1f ms\n", median(draw));
}
} // namespace

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    benchMap(11); // the first few runs warm up (allocations, the CPU's clock)
    benchMonteCarlo(3, 1);
    return 0;
}
