// The response plots of the design window under the offscreen platform: a long response is
// decimated to the plot's pixel columns (and resampled for a zoom, an export and a wider
// window), and a redraw of the curves' layer alone shows what a full replot shows; a click
// that does not pan keeps the axes fitted to new responses, a drag makes the view manual until
// "Reset view" (issue 11.2).

#include "plot_checks.h"

#include "evaluator.h"
#include "main_window.h"
#include "parameter_panel.h"
#include "response_plots.h"

#include <qcustomplot.h>

#include <QPushButton>
#include <QTest>

#include <algorithm>
#include <cmath>

using namespace armtune;
using namespace armtune::ui;
using armtune::test::allFinite;

class TestResponsePlots : public QObject {
    Q_OBJECT
private slots:
    void curvesAreDecimatedToPixels();
    void curvesLayerAloneDrawsTheSame();
    void aClickKeepsTheViewAutomatic();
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
    w.setDesign(in);
    QTRY_VERIFY_WITH_TIMEOUT(!w.evaluator()->isBusy(), 10000);
    QCOMPARE(w.evaluator()->evaluation().input, in);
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
    w.resize(1300, 900);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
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
    w.resize(1500, 950);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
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
    w.setDesign(in);
    QTRY_VERIFY_WITH_TIMEOUT(!w.evaluator()->isBusy(), 10000);
    QCOMPARE(w.evaluator()->evaluation().input, in);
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
    w.setDesign(presetInput(Preset::Paper)); // T = 0.1: |u| <= 0.17 N m
    QCOMPARE(plots->axisRect(Quantity::Torque)->axis(QCPAxis::atLeft)->range(), dragged);
    QTest::mouseClick(reset, Qt::LeftButton);
    QVERIFY(!plots->isManualView());
    QVERIFY(!reset->isVisible());
    const QCPRange fitted = plots->axisRect(Quantity::Torque)->axis(QCPAxis::atLeft)->range();
    QVERIFY2(fitted.upper < 1.0, qPrintable(QString::number(fitted.upper)));
}

QTEST_MAIN(TestResponsePlots)
#include "test_response_plots.moc"
