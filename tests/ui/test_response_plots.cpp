// The response plots of the design window under the offscreen platform: a long response is
// decimated to the plot's pixel columns (and resampled for a zoom, an export and a wider
// window), and a redraw of the curves' layer alone shows what a full replot shows; a click
// that does not pan keeps the axes fitted to new responses, a drag makes the view manual until
// "Reset view" (issue 11.2).

#include "plot_checks.h"

#include "colors.h"

#include "document.h"
#include "evaluator.h"
#include "fields.h"
#include "figure_export.h"
#include "main_window.h"
#include "parameter_panel.h"
#include "response_plots.h"

#include <qcustomplot.h>

#include <QApplication>
#include <QPushButton>
#include <QTest>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

using namespace armtune;
using namespace armtune::ui;
using armtune::test::allFinite;
using armtune::test::layoutProblems;
using armtune::test::legendHas;
using armtune::test::legendsOverAxes;
using armtune::test::smallestFont;

namespace {

/// Shows `w` at `size` and waits until it is on screen.
bool shown(MainWindow& w, QSize size) {
    w.resize(size);
    w.show();
    return QTest::qWaitForWindowExposed(&w);
}

/// Sets the design and waits until the window shows its evaluation.
bool evaluated(MainWindow& w, const DesignInput& in) {
    w.setDesign(in);
    return QTest::qWaitFor(
        [&] { return !w.evaluator()->isBusy() && w.evaluator()->evaluation().input == in; });
}

} // namespace

class TestResponsePlots : public QObject {
    Q_OBJECT
private slots:
    void curvesAreDecimatedToPixels();
    void curvesLayerAloneDrawsTheSame();
    void aClickKeepsTheViewAutomatic();
    void aDivergedResponseKeepsTheOthersInView();
    void hidingACurveRefitsTheView();
    void aNewDesignGetsAFittedView();
    void theViewStaysInTheSimulatedSpan();
    void theReadoutFollowsTheDesign();
    void torqueLimitAndDisturbanceTorqueAreDrawn();
    void legendsHideNoCurve();
    void paperFigureNamesItsLines();
    void aConstantAxisHasDistinctTicks();
    void figuresFitSmallSizes();
    void printedFiguresHaveReadableText();
    void captionsUseTheWindowsSymbols();
};

void TestResponsePlots::curvesAreDecimatedToPixels() {
    // N = 10000 samples x 10 substeps: the shown curve holds at most two points per pixel
    // column (and so does an export at its own width), keeps the extremes of the RK4 trace,
    // and a zoom resamples the visible range from the full trace.
    MainWindow w;
    w.resize(1500, 950);
    w.show();
    DesignInput in = presetInput(Preset::Paper);
    in.simulation.duration = 10000 * in.period;
    QVERIFY(evaluated(w, in));
    ResponsePlots* plots = w.plots();
    const QCPGraph* g = plots->graph(Quantity::Velocity, Controller::None, Plant::Nonlinear);
    const SimulationResult& s =
        *w.evaluator()->evaluation().response(Controller::None, Plant::Nonlinear).result.value;
    QCOMPARE(s.fineTime.size(), std::size_t(100003));
    const int columns = plots->axisRect(Quantity::Velocity)->width();
    QVERIFY(columns > 100);
    QVERIFY2(g->dataCount() <= 2 * columns + 2, qPrintable(QString::number(g->dataCount())));
    bool found = false;
    const QCPRange shown = g->getValueRange(found);
    QVERIFY(found);
    QCOMPARE(shown.upper, *std::max_element(s.fineVelocity.begin(), s.fineVelocity.end()));
    QCOMPARE(shown.lower, *std::min_element(s.fineVelocity.begin(), s.fineVelocity.end()));
    QVERIFY(allFinite(g));
    // Zoomed to 0.5 s (500 RK4 points): every point of the trace in range is drawn.
    plots->axisRect(Quantity::Velocity)->axis(QCPAxis::atBottom)->setRange(3.0, 3.5);
    int inRange = 0;
    for (double t : s.fineTime) {
        inRange += t >= 3.0 && t <= 3.5;
    }
    QCOMPARE(g->dataCount(), inRange + 2); // and the neighbour on each side
    // Resampled for an export 4000 columns wide, and back.
    plots->resetView();
    plots->resample(4000);
    QVERIFY(g->dataCount() > 2 * columns + 2 && g->dataCount() <= 8002);
    plots->resample(0);
    QVERIFY(g->dataCount() <= 2 * columns + 2);
}

void TestResponsePlots::curvesLayerAloneDrawsTheSame() {
    // A small weight change leaves the axes, markers and legend as they were: only the curves'
    // layer is redrawn. What the widget shows must be what a full replot shows.
    MainWindow w;
    QVERIFY(shown(w, QSize(1300, 900)));
    ResponsePlots* plots = w.plots();
    QCustomPlot* plot = plots->plot();
    int full = 0, any = 0;
    connect(plot, &QCustomPlot::afterReplot, [&full] { ++full; });
    connect(plots, &ResponsePlots::drawn, [&any] { ++any; });
    w.parameters()->control("q1")->setValue(4.02);
    QCoreApplication::processEvents();
    const int fullBefore = full, anyBefore = any;
    w.parameters()->control("q1")->setValue(4.04);
    QCOMPARE(any, anyBefore + 1); // drawn, and
    QCOMPARE(full, fullBefore);   // by the curves layer alone
    const QImage partial = plot->grab().toImage();
    plot->replot(QCustomPlot::rpImmediateRefresh);
    const QImage whole = plot->grab().toImage();
    QCOMPARE(partial.size(), whole.size());
    QVERIFY(partial == whole);
    // A change that moves the curves out of the axes refits them: a full replot.
    const int before = full;
    w.parameters()->control("setpoint")->setValue(1.2);
    QVERIFY(full > before);
    // A new period moves a marker to another sample time while the time axis stays 0 ... 2 s:
    // that is a full replot too, and what is shown is what a full replot shows.
    DesignInput in = presetInput(Preset::Paper);
    in.simulation.duration = 2.0;
    in.disturbances = {{0.125, 0.1, DisturbanceUnit::FractionOfSetpoint}};
    w.setDesign(in);
    QCoreApplication::processEvents();
    QCOMPARE(plots->markerTimes().value(0), 0.2);
    // A click on the plot (the start of a pan) keeps the axes as they are from now on.
    QTest::mouseClick(plot, Qt::LeftButton, {}, plot->rect().center());
    w.parameters()->control("period")->setValue(0.05);
    QCOMPARE(plots->markerTimes().value(0), 0.15);
    const QImage moved = plot->grab().toImage();
    plot->replot(QCustomPlot::rpImmediateRefresh);
    QVERIFY(moved == plot->grab().toImage());
    // A wider window resamples for its new width.
    const QCPGraph* g = plots->graph(Quantity::Angle, Controller::None, Plant::Nonlinear);
    in.simulation.duration = 200.0; // 20000 fine points
    w.setDesign(in);
    QTRY_VERIFY(!w.evaluator()->isBusy());
    plots->resetView(); // the whole duration again
    QCoreApplication::processEvents();
    const int narrow = plots->axisRect(Quantity::Angle)->width();
    QVERIFY(g->dataCount() <= 2 * narrow + 2);
    w.resize(1900, 900);
    QTRY_VERIFY(plots->axisRect(Quantity::Angle)->width() > narrow + 200);
    QTRY_VERIFY(g->dataCount() > 2 * narrow + 2);
    QVERIFY(g->dataCount() <= 2 * plots->axisRect(Quantity::Angle)->width() + 2);
}

void TestResponsePlots::aClickKeepsTheViewAutomatic() {
    MainWindow w;
    QVERIFY(shown(w, QSize(1500, 950)));
    ResponsePlots* plots = w.plots();
    QCustomPlot* plot = plots->plot();
    auto* reset = plots->findChild<QPushButton*>("resetView");
    QVERIFY(reset);
    QVERIFY(!reset->isVisible());
    const QPoint omega = plots->axisRect(Quantity::Velocity)->rect().center();
    QTest::mouseClick(plot, Qt::LeftButton, {}, omega); // a click: nothing panned
    QVERIFY(!plots->isManualView());
    // T = 0.02: the deadbeat asks for a torque spike of several N m on the nonlinear arm
    // (3.834), against 0.17 at T = 0.1; the u axis must show it.
    DesignInput in = presetInput(Preset::Paper);
    in.period = 0.02;
    QVERIFY(evaluated(w, in));
    const double peak = w.evaluator()
                            ->evaluation()
                            .response(Controller::Deadbeat, Plant::Nonlinear)
                            .metrics.peakTorque;
    QVERIFY2(peak > 3.0, qPrintable(QString::number(peak)));
    const QCPRange u = plots->axisRect(Quantity::Torque)->axis(QCPAxis::atLeft)->range();
    QVERIFY2(u.upper >= peak || -u.lower >= peak,
             qPrintable(QString("u axis %1 ... %2").arg(u.lower).arg(u.upper)));
    // A real drag makes the view manual: new responses keep it, and a button resets it.
    QTest::mousePress(plot, Qt::LeftButton, {}, omega);
    QTest::mouseMove(plot, omega + QPoint(60, 30));
    QTest::mouseRelease(plot, Qt::LeftButton, {}, omega + QPoint(60, 30));
    QVERIFY(plots->isManualView());
    QVERIFY(reset->isVisible());
    const QCPRange dragged = plots->axisRect(Quantity::Torque)->axis(QCPAxis::atLeft)->range();
    w.document()->setField("period", 0.1, false); // an edit, |u| <= 0.17 N m
    QTRY_VERIFY_WITH_TIMEOUT(!w.evaluator()->isBusy(), 10000);
    QCOMPARE(w.evaluator()->evaluation().input, presetInput(Preset::Paper));
    QCOMPARE(plots->axisRect(Quantity::Torque)->axis(QCPAxis::atLeft)->range(), dragged);
    QTest::mouseClick(reset, Qt::LeftButton);
    QVERIFY(!plots->isManualView());
    QVERIFY(!reset->isVisible());
    const QCPRange fitted = plots->axisRect(Quantity::Torque)->axis(QCPAxis::atLeft)->range();
    QVERIFY2(fitted.upper < 1.0, qPrintable(QString::number(fitted.upper)));
}

void TestResponsePlots::hidingACurveRefitsTheView() {
    // At 133.6 deg the uncontrolled arm turns on to 625 rad and takes the theta axis; hiding
    // it with its toggle gives the controlled curves the axis back, showing it takes it again;
    // after a zoom by hand the view stays where the user put it.
    MainWindow w;
    QVERIFY(shown(w, QSize(1500, 950)));
    ResponsePlots* plots = w.plots();
    DesignInput in = presetInput(Preset::Paper);
    in.setpoint = 133.6 * M_PI / 180.0;
    QVERIFY(evaluated(w, in));
    QCPAxis* theta = plots->axisRect(Quantity::Angle)->axis(QCPAxis::atLeft);
    QVERIFY2(theta->range().upper > 600.0, qPrintable(QString::number(theta->range().upper)));
    plots->setControllerVisible(Controller::None, false);
    QVERIFY2(theta->range().upper < 10.0, qPrintable(QString::number(theta->range().upper)));
    plots->setControllerVisible(Controller::None, true);
    QVERIFY(theta->range().upper > 600.0);
    plots->setControllerVisible(Controller::None, false);
    QWheelEvent wheel(QPointF(400, 200), plots->mapToGlobal(QPointF(400, 200)), QPoint(),
                      QPoint(0, 120), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(plots->findChild<QCustomPlot*>(), &wheel);
    const QCPRange zoomed = theta->range();
    plots->setControllerVisible(Controller::None, true);
    QCOMPARE(theta->range(), zoomed);
}

void TestResponsePlots::aDivergedResponseKeepsTheOthersInView() {
    // Issue 11.3: at a setpoint of 180 deg the (hidden) uncontrolled linear response diverges
    // at 1.26 s; the plots keep the whole 9 s, and no diverged curve ranges the axes.
    MainWindow w;
    QVERIFY(shown(w, QSize(1500, 950)));
    ResponsePlots* plots = w.plots();
    for (const double degrees : {180.0, 133.6}) {
        DesignInput in = presetInput(Preset::Paper);
        in.setpoint = degrees * M_PI / 180.0;
        QVERIFY(evaluated(w, in));
        const Evaluation& e = w.evaluator()->evaluation();
        QCOMPARE(e.response(Controller::None, Plant::Linear).result.value->status,
                 SimulationStatus::Diverged);
        const QCPRange t = plots->axisRect(Quantity::Angle)->axis(QCPAxis::atBottom)->range();
        QCOMPARE(t.lower, 0.0);
        QCOMPARE(t.upper, in.simulation.duration);
        QVERIFY2(w.statusText().contains("91 samples"), qPrintable(w.statusText()));
        // The theta axis spans the shown responses that completed, and no more (at 133.6 deg
        // the uncontrolled arm, held by the linear model's torque, swings over the top and
        // turns on to 625 rad: a real curve, ranged; the diverged one stays out).
        const QCPRange theta = plots->axisRect(Quantity::Angle)->axis(QCPAxis::atLeft)->range();
        double lo = in.setpoint, hi = in.setpoint;
        for (Controller c : kControllers) {
            const SimulationResult& s = *e.response(c, Plant::Nonlinear).result.value;
            if (plots->graph(Quantity::Angle, c, Plant::Nonlinear)->visible()) {
                QCOMPARE(s.status, SimulationStatus::Completed);
                const auto [min, max] = std::minmax_element(s.fineAngle.begin(), s.fineAngle.end());
                lo = std::min(lo, *min);
                hi = std::max(hi, *max);
            }
        }
        QVERIFY2(theta.lower <= lo && theta.upper >= hi && theta.size() <= 1.2 * (hi - lo),
                 qPrintable(QString("%1 deg: theta axis %2 ... %3, curves %4 ... %5")
                                .arg(degrees)
                                .arg(theta.lower)
                                .arg(theta.upper)
                                .arg(lo)
                                .arg(hi)));
    }
    // Shown, the diverged response is drawn up to where it stopped and marked in the legend.
    plots->setPlantMode(PlantMode::Both);
    const SimulationResult& diverged =
        *w.evaluator()->evaluation().response(Controller::None, Plant::Linear).result.value;
    const QCPGraph* g = plots->graph(Quantity::Angle, Controller::None, Plant::Linear);
    QVERIFY(g->visible());
    QVERIFY(g->dataCount() > 0);
    QCOMPARE(g->data()->at(g->dataCount() - 1)->key, diverged.fineTime.back());
    QVERIFY2(g->name().contains("diverged at"), qPrintable(g->name()));
    QCOMPARE(plots->axisRect(Quantity::Angle)->axis(QCPAxis::atBottom)->range().upper,
             w.evaluator()->evaluation().input.simulation.duration);
}

void TestResponsePlots::aNewDesignGetsAFittedView() {
    // Issue 11.4: a preset, an example or a file replaces the design: the view fits it again,
    // while an edit of a field keeps the user's zoom.
    MainWindow w;
    QVERIFY(shown(w, QSize(1500, 950)));
    ResponsePlots* plots = w.plots();
    QCPAxis* time = plots->axisRect(Quantity::Angle)->axis(QCPAxis::atBottom);
    auto zoomIn = [&] {
        const QPoint at = plots->axisRect(Quantity::Angle)->rect().center();
        QWheelEvent wheel(at, plots->plot()->mapToGlobal(at), QPoint(), QPoint(0, 480),
                          Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(plots->plot(), &wheel);
        QVERIFY(plots->isManualView());
        QVERIFY(time->range().size() < 8.0);
    };
    zoomIn();
    w.findChild<QAction*>("paperExample")->trigger();
    QVERIFY(!plots->isManualView());
    QCOMPARE(time->range().upper, 9.0);
    zoomIn();
    DesignInput in = presetInput(Preset::Paper);
    in.simulation.duration = 12.0;
    QVERIFY(evaluated(w, in));
    QVERIFY(!plots->isManualView());
    QCOMPARE(time->range().upper, 12.0);
    zoomIn();
    const QCPRange zoomed = time->range();
    w.document()->setField("arm.mass", 0.2, false);
    QTRY_VERIFY_WITH_TIMEOUT(!w.evaluator()->isBusy(), 10000);
    QVERIFY(plots->isManualView());
    QCOMPARE(time->range(), zoomed);
}

void TestResponsePlots::theViewStaysInTheSimulatedSpan() {
    // Issue 11.5: neither a wheel zoom nor a drag shows time before 0 or after the span.
    MainWindow w;
    QVERIFY(shown(w, QSize(1500, 950)));
    ResponsePlots* plots = w.plots();
    QCustomPlot* plot = plots->plot();
    QCPAxis* time = plots->axisRect(Quantity::Velocity)->axis(QCPAxis::atBottom);
    const QPoint at = plots->axisRect(Quantity::Velocity)->rect().center();
    auto wheel = [&](int delta, QPoint where) {
        QWheelEvent e(where, plot->mapToGlobal(where), QPoint(), QPoint(0, delta), Qt::NoButton,
                      Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(plot, &e);
    };
    wheel(-1200, at); // zoom out
    QVERIFY(plots->isManualView());
    QCOMPARE(time->range().lower, 0.0);
    QCOMPARE(time->range().upper, 9.0);
    wheel(480, at - QPoint(250, 0)); // zoom in
    const double size = time->range().size();
    QVERIFY2(size < 8.0, qPrintable(QString::number(size)));
    QVERIFY(time->range().lower >= 0.0);
    // Dragged to the right: the view stops at t = 0, with its zoom.
    QTest::mousePress(plot, Qt::LeftButton, {}, at);
    QTest::mouseMove(plot, at + QPoint(400, 0));
    QTest::mouseRelease(plot, Qt::LeftButton, {}, at + QPoint(400, 0));
    QCOMPARE(time->range().lower, 0.0);
    QCOMPARE(time->range().size(), size);
    QTest::mousePress(plot, Qt::LeftButton, {}, at);
    QTest::mouseMove(plot, at - QPoint(1200, 0));
    QTest::mouseRelease(plot, Qt::LeftButton, {}, at - QPoint(1200, 0));
    QCOMPARE(time->range().upper, 9.0);
    // Every plot shows the same time.
    QCOMPARE(plots->axisRect(Quantity::Angle)->axis(QCPAxis::atBottom)->range(), time->range());
}

void TestResponsePlots::theReadoutFollowsTheDesign() {
    // Issue 11.6: the hover read-out follows every new design and visibility, goes back to the
    // hint when the pointer leaves, and its space is reserved: all eight responses' values
    // move neither the plots nor the docks.
    MainWindow w;
    QVERIFY(shown(w, QSize(1280, 720)));
    ResponsePlots* plots = w.plots();
    const QString hint = plots->hoverText();
    QVERIFY(hint.startsWith("Hover over a plot"));
    plots->setControllerVisible(Controller::LqrFinite, true);
    plots->setPlantMode(PlantMode::Both);
    QApplication::processEvents();
    const QSize plotSize = plots->plot()->size();
    plots->hoverAt(Quantity::Angle, 1.0);
    const QString before = plots->hoverText();
    QVERIFY2(before.startsWith("t = 1 s, θ (rad), linear | nonlinear: ") &&
                 before.count(" | ") == 5, // four controllers, and the head
             qPrintable(before));
    QApplication::processEvents();
    QCOMPARE(plots->plot()->size(), plotSize);
    w.document()->setField("arm.mass", 0.2, false);
    QTRY_VERIFY_WITH_TIMEOUT(!w.evaluator()->isBusy(), 10000);
    QCOMPARE(w.evaluator()->evaluation().input.arm.mass, 0.2);
    const QString after = plots->hoverText();
    QVERIFY2(after.startsWith("t = 1 s") && after != before, qPrintable(after));
    plots->setControllerVisible(Controller::Deadbeat, false);
    QVERIFY2(!plots->hoverText().contains("Deadbeat"), qPrintable(plots->hoverText()));
    QVERIFY(plots->hoverText().contains(" · LQR "));
    QEvent leave(QEvent::Leave);
    QApplication::sendEvent(plots->plot(), &leave);
    QCOMPARE(plots->hoverText(), hint);
    w.document()->setField("arm.mass", 0.3, false);
    QTRY_VERIFY_WITH_TIMEOUT(!w.evaluator()->isBusy(), 10000);
    QCOMPARE(plots->hoverText(), hint);
}

void TestResponsePlots::torqueLimitAndDisturbanceTorqueAreDrawn() {
    // Issue 11.8: a torque limit draws +-u_max on the u plot, a torque pulse is shaded over
    // its width on every plot, and the applied disturbance torque is drawn on the u plot.
    MainWindow w;
    QVERIFY(shown(w, QSize(1500, 950)));
    ResponsePlots* plots = w.plots();
    QVERIFY(!plots->torqueLimitLines()[0]->visible());
    QVERIFY(!plots->disturbanceTorqueGraph()->visible());
    DesignInput in = presetInput(Preset::Paper);
    in.simulation.limitTorque = true;
    in.simulation.maxTorque = 0.15; // the deadbeat's first torque is 0.165 N m
    Disturbance pulse;
    pulse.kind = DisturbanceKind::TorquePulse;
    pulse.unit = DisturbanceUnit::NewtonMetres;
    pulse.time = 4.0;
    pulse.size = -0.05;
    pulse.width = 0.35; // acts over the samples at 4.0 ... 4.3 s
    in.disturbances.push_back(pulse);
    QVERIFY(evaluated(w, in));
    for (std::size_t i = 0; i < 2; ++i) {
        const QCPItemStraightLine* line = plots->torqueLimitLines()[i];
        QVERIFY(line->visible());
        QCOMPARE(line->point1->coords().y(), i == 0 ? 0.15 : -0.15);
        QCOMPARE(line->point2->coords().y(), line->point1->coords().y());
    }
    const QCPRange u = plots->axisRect(Quantity::Torque)->axis(QCPAxis::atLeft)->range();
    QVERIFY2(u.lower < -0.15 && u.upper > 0.15,
             qPrintable(QString("%1 %2").arg(u.lower).arg(u.upper)));
    QVERIFY(!plots->markerSpan(0)); // the paper's output jumps have no width
    QVERIFY(!plots->markerSpan(1));
    const auto span = plots->markerSpan(2);
    QVERIFY(span);
    QCOMPARE(span->first, 4.0);
    QCOMPARE(span->second, 4.4);
    const QCPGraph* d = plots->disturbanceTorqueGraph();
    QVERIFY(d->visible());
    QVERIFY(legendHas(plots->legend(), "disturbance torque"));
    auto at = [d](double t) { // the held value at t
        double v = NAN;
        for (auto it = d->data()->constBegin(); it != d->data()->constEnd() && it->key <= t; ++it) {
            v = it->value;
        }
        return v;
    };
    QCOMPARE(at(3.95), 0.0);
    QCOMPARE(at(4.0), -0.05);
    QCOMPARE(at(4.35), -0.05);
    QCOMPARE(at(4.45), 0.0);
    QCOMPARE(at(8.95), 0.0);
    // Without the limit and the pulse, all of it goes.
    QVERIFY(evaluated(w, presetInput(Preset::Paper)));
    QVERIFY(!plots->torqueLimitLines()[1]->visible());
    QVERIFY(!plots->disturbanceTorqueGraph()->visible());
    QVERIFY(!legendHas(plots->legend(), "disturbance torque"));
}

void TestResponsePlots::legendsHideNoCurve() {
    // Issue 11.7: the legends of the response plots, the gain schedule and the paper's figure
    // sit beside the axes, in the window and in every export (they are the same plots).
    MainWindow w;
    QVERIFY(shown(w, QSize(1500, 950)));
    QCustomPlot* responses = w.plots()->plot();
    QCOMPARE(legendsOverAxes(*responses, responses->size()), 0);
    QVERIFY(w.plots()->legend()->itemCount() >= 3);
    w.plots()->setControllerVisible(Controller::LqrFinite, true);
    w.plots()->setPlantMode(PlantMode::Both); // eight entries, two a row
    QCOMPARE(legendsOverAxes(*responses, QSize(800, 600)), 0);
    auto* schedule = w.findChild<QCustomPlot*>("gainSchedulePlot");
    QVERIFY(schedule);
    QCOMPARE(legendsOverAxes(*schedule, QSize(400, 300)), 0);
    const auto paper = buildPaperFigure(w.evaluator()->disturbed(), w.evaluator()->undisturbed(),
                                        PlantMode::Nonlinear);
    QCOMPARE(legendsOverAxes(*paper, QSize(1200, 900)), 0);
}

void TestResponsePlots::paperFigureNamesItsLines() {
    // Issue 19.14: with both plants, a legend says which line is which, in the curves' styles.
    MainWindow w;
    QVERIFY(shown(w, QSize(1500, 950)));
    const Evaluation& e = w.evaluator()->evaluation();
    auto figureLegends = [](QCustomPlot& figure) {
        QList<QCPLegend*> legends;
        for (QCPLayoutElement* element : figure.plotLayout()->elements(true)) {
            if (auto* legend = qobject_cast<QCPLegend*>(element)) {
                legends << legend;
            }
        }
        return legends;
    };
    auto styleOf = [](QCPLegend* legend, const QString& name) {
        for (int i = 0; i < legend->itemCount(); ++i) {
            auto* item = qobject_cast<QCPPlottableLegendItem*>(legend->item(i));
            if (item && item->plottable()->name() == name) {
                return item->plottable()->pen().style();
            }
        }
        return Qt::NoPen;
    };
    const auto both = buildPaperFigure(e, e, PlantMode::Both);
    const QList<QCPLegend*> legends = figureLegends(*both);
    QCOMPARE(legends.size(), 1); // one for the figure
    QCOMPARE(legends[0]->itemCount(), 3);
    QCOMPARE(styleOf(legends[0], "nonlinear arm"), Qt::SolidLine);
    QCOMPARE(styleOf(legends[0], "linear model"), Qt::DashLine);
    QCOMPARE(styleOf(legends[0], "setpoint"), Qt::DashDotLine);
    // The curves are drawn in those styles: the LQR's, solid on the arm and dashed on the model.
    QSet<Qt::PenStyle> lqrStyles;
    for (int i = 0; i < both->graphCount(); ++i) {
        const QCPGraph* g = both->graph(i);
        if (g->dataCount() > 0 && g->pen().color() == controllerColor(Controller::Lqr)) {
            lqrStyles << g->pen().style();
        }
    }
    QCOMPARE(lqrStyles, (QSet<Qt::PenStyle>{Qt::SolidLine, Qt::DashLine}));
    QCOMPARE(legendsOverAxes(*both, QSize(1200, 900)), 0);
    // One plant: its name alone, solid.
    const auto linear = buildPaperFigure(e, e, PlantMode::Linear);
    QCOMPARE(figureLegends(*linear)[0]->itemCount(), 2);
    QCOMPARE(styleOf(figureLegends(*linear)[0], "linear model"), Qt::SolidLine);
    QVERIFY(!legendHas(figureLegends(*linear)[0], "nonlinear"));
}

void TestResponsePlots::aConstantAxisHasDistinctTicks() {
    // Issue 19.14: the uncontrolled arm's torque is constant (u0); its axis read four times
    // "0.0719138" (a range of 2e-9 around it).
    MainWindow w;
    QVERIFY(shown(w, QSize(1500, 950)));
    ResponsePlots* plots = w.plots();
    for (Controller c : {Controller::Deadbeat, Controller::Lqr, Controller::LqrFinite}) {
        plots->setControllerVisible(c, false);
    }
    plots->resetView();
    plots->plot()->replot(QCustomPlot::rpImmediateRefresh);
    const QCPAxis* u = plots->axisRect(Quantity::Torque)->axis(QCPAxis::atLeft);
    const double u0 = w.evaluator()->evaluation().design.holdingTorque;
    QVERIFY(u->range().contains(u0));
    const QVector<QString> labels = u->tickVectorLabels();
    QVERIFY2(labels.size() >= 3, qPrintable(QStringList(labels.begin(), labels.end()).join(' ')));
    QCOMPARE(QSet<QString>(labels.begin(), labels.end()).size(), labels.size());
    // The range: +-5 % around a flat curve, +-1 around 0, 6 % padding otherwise.
    const auto [lo, hi] = paddedRange(u0, u0);
    QVERIFY(std::abs(lo - 0.95 * u0) < 1e-12 && std::abs(hi - 1.05 * u0) < 1e-12);
    QCOMPARE(paddedRange(0.0, 0.0), (std::pair<double, double>(-1.0, 1.0)));
    const auto [from, to] = paddedRange(0.0, 0.5);
    QVERIFY(std::abs(from + 0.03) < 1e-12 && std::abs(to - 0.53) < 1e-12);
}

void TestResponsePlots::figuresFitSmallSizes() {
    // Issue 19.14: at 600 px a panel title was cut ("ryagin's..."), at 400 px the caption was one
    // line past the image, at 500 x 300 the legend stuck out above the theta plot and the
    // caption was cut. Every title and caption line fits its width, nothing leaves the image.
    MainWindow w;
    QVERIFY(shown(w, QSize(1500, 950)));
    const Evaluation& e = w.evaluator()->evaluation();
    const QString caption = figureCaption(e.input);
    // (the paper's figure or the responses, with both plants or the nonlinear arm, size): the
    // paper's six panels need about 450 px of height (`--width 400` keeps the default height),
    // the six entries of both plants' responses 500 x 300. 672 x 504 is the default PDF's
    // layout (504 x 378 pt at 96 dpi).
    const struct {
        bool paper;
        PlantMode plant;
        QSize size;
    } cases[] = {{true, PlantMode::Both, {1200, 900}},     {true, PlantMode::Both, {600, 900}},
                 {true, PlantMode::Both, {400, 900}},      {true, PlantMode::Both, {672, 504}},
                 {false, PlantMode::Both, {1200, 900}},    {false, PlantMode::Both, {600, 450}},
                 {false, PlantMode::Both, {500, 300}},     {false, PlantMode::Both, {672, 504}},
                 {false, PlantMode::Nonlinear, {400, 300}}};
    for (const auto& [paper, plant, size] : cases) {
        const QString at = QStringLiteral(" at %1 x %2").arg(size.width()).arg(size.height());
        w.plots()->setPlantMode(plant);
        auto figure = buildPaperFigure(w.evaluator()->disturbed(), w.evaluator()->undisturbed(),
                                       plant, size.width());
        QCustomPlot* plot = paper ? figure.get() : w.plots()->plot();
        const ExportLayout layout(plot, caption, size);
        QVERIFY(!plot->toPixmap(size.width(), size.height()).isNull());
        const QStringList problems = layoutProblems(*plot, size);
        QVERIFY2(problems.isEmpty(), qPrintable(problems.join("; ") + at));
        const QStringList lines = layout.caption()->text().split('\n');
        QVERIFY2(size.width() >= 1200 || lines.size() > 1, qPrintable(lines.join('|') + at));
        QCOMPARE(lines.join(' '), caption); // wrapped, nothing lost
        for (const QCPAxisRect* rect : plot->axisRects()) {
            QVERIFY2(rect->rect().height() >= 16, qPrintable("a flat plot" + at));
        }
    }
    // Afterwards the window's plot is as it was: no caption row, the legend's own wrap.
    QCOMPARE(w.plots()->plot()->plotLayout()->rowCount(), 4);
    QCOMPARE(w.plots()->legend()->wrap(), 3);
    QCOMPARE(w.plots()->legend()->rowCount(), 1);
}

void TestResponsePlots::printedFiguresHaveReadableText() {
    // Issue 19.14: the default PDF and SVG are 504 x 378 pt (7 x 5.25 in, a two-column paper's
    // full width), where text is printed at its size: at least 8 pt everywhere.
    QCOMPARE(defaultImageSize(ImageFormat::Pdf).width, 504);
    QCOMPARE(defaultImageSize(ImageFormat::Svg).height, 378);
    QCOMPARE(defaultImageSize(ImageFormat::Png).width, 1200);
    MainWindow w;
    QVERIFY(shown(w, QSize(1500, 950)));
    auto paper = buildPaperFigure(w.evaluator()->disturbed(), w.evaluator()->undisturbed(),
                                  PlantMode::Both, 504);
    for (QCustomPlot* plot : {paper.get(), w.plots()->plot()}) {
        const ExportLayout layout(plot, figureCaption(w.evaluator()->evaluation().input),
                                  QSize(504, 378));
        QVERIFY(smallestFont(*plot) >= 8.0);
    }
}

void TestResponsePlots::captionsUseTheWindowsSymbols() {
    // Issue 19.24: a figure's caption writes θr and θ0 as the window and the axes do.
    DesignInput in = presetInput(Preset::Paper);
    QVERIFY(figureCaption(in).startsWith("ArmTune: "));
    QVERIFY(figureCaption(in).contains("θr = 0.5 rad"));
    in.linearization = Linearization::AtTheta0;
    QVERIFY2(figureCaption(in).contains("linearized at θ0"), qPrintable(figureCaption(in)));
    QVERIFY(!figureCaption(in).contains("theta"));
    // The text files keep ASCII.
    QVERIFY(QString::fromStdString(designCaption(in)).contains("linearized at theta_0"));
}

QTEST_MAIN(TestResponsePlots)
#include "test_response_plots.moc"
