// The Loop panel and the margins in the gains table: the panel is a dock beside the gains, with
// a Bode and a Nyquist plot of each shown controller; on the paper's example the table and
// the curves agree with core/margins (docs/method.md section 8: the deadbeat's gain margin
// 1.387 at pi/T, the LQR's crossovers at 2.827 and 13.297 rad/s); a delay that destabilizes
// the deadbeat replaces its margins with a note; the toolbar toggles hide the curves; curves
// that run off to infinity are cut, not drawn across the view.

#include "compare.h"

#include "colors.h"
#include "document.h"
#include "evaluator.h"
#include "exporter.h"
#include "gains_panel.h"
#include "loop_panel.h"
#include "loop_response.h"
#include "main_window.h"
#include "parameter_panel.h"

#include <qcustomplot.h>

#include <QCheckBox>
#include <QDockWidget>
#include <QFile>
#include <QLabel>
#include <QMenuBar>
#include <QSignalSpy>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace armtune;
using namespace armtune::ui;

namespace {

constexpr Controller kLoops[] = {Controller::Deadbeat, Controller::Lqr};

/// The frequencies where the graph's dB value changes sign, interpolated linearly in log ω.
std::vector<double> zeroDbCrossings(const QCPGraph* g) {
    std::vector<double> out;
    auto it = g->data()->constBegin();
    if (it == g->data()->constEnd()) {
        return out;
    }
    double w0 = it->key, v0 = it->value;
    for (++it; it != g->data()->constEnd(); ++it) {
        const double w1 = it->key, v1 = it->value;
        if ((v0 < 0.0) != (v1 < 0.0)) {
            const double t = v0 / (v0 - v1);
            out.push_back(w0 * std::pow(w1 / w0, t));
        }
        w0 = w1;
        v0 = v1;
    }
    return out;
}

const LoopMargins& coreMargins(const MainWindow& w, Controller c) {
    const ControllerMargins& m = w.evaluator()->evaluation().margins;
    return c == Controller::Deadbeat ? *m.deadbeat : *m.lqr;
}

int visibleGraphsWithData(const QCustomPlot* plot, QCPAxisRect* rect) {
    int n = 0;
    for (int i = 0; i < plot->graphCount(); ++i) {
        const QCPGraph* g = plot->graph(i);
        if (g->keyAxis()->axisRect() == rect && g->visible() && g->dataCount() > 100) {
            ++n;
        }
    }
    return n;
}

/// The graph's value at a key it holds.
double valueAtKey(const QCPGraph* g, double key) {
    const auto it = g->data()->findBegin(key, false);
    return it == g->data()->constEnd() ? NAN : it->value;
}

/// At each crossover of `m` the phase graph reads -180 deg + its phase margin, mod 360.
void expectPhaseMargins(const QCPGraph* phase, const LoopMargins& m) {
    QVERIFY(!m.crossovers.empty());
    for (const Crossover& c : m.crossovers) {
        ARMTUNE_COMPARE_ABS(
            std::remainder(valueAtKey(phase, c.frequency) + 180.0 - c.phaseMargin, 360.0), 0.0,
            1e-6);
    }
}

QString readFile(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString();
}

} // namespace

class TestLoopPanel : public QObject {
    Q_OBJECT
private slots:
    void panelIsADockBesideTheGains();
    void bodeAndNyquistPerController();
    void gainsTableShowsMargins();
    void exportedGainTableHasMargins();
    void magnitudeCrossesZeroDbAtCoreCrossovers();
    void delayReplacesDeadbeatMarginsWithNote();
    void undesignedControllerShowsNote();
    void togglesHideCurves();
    void nyquistCutAtInfinity();
    void curvesAloneRedrawnWhenTheAxesStay();
};

void TestLoopPanel::panelIsADockBesideTheGains() {
    MainWindow w;
    auto* dock = w.findChild<QDockWidget*>("loopDock");
    QVERIFY(dock);
    QCOMPARE(dock->widget(), static_cast<QWidget*>(w.loop()));
    QCOMPARE(dock->windowTitle(), QStringLiteral("Loop"));
    QCOMPARE(w.dockWidgetArea(dock), Qt::RightDockWidgetArea);
    auto* gains = w.findChild<QDockWidget*>("gainsDock");
    QVERIFY(w.tabifiedDockWidgets(gains).contains(dock));
    // Listed in the View menu like the other docks.
    QMenu* view = nullptr;
    for (QAction* a : w.menuBar()->actions()) {
        if (a->text() == QStringLiteral("&View")) {
            view = a->menu();
        }
    }
    QVERIFY(view);
    QVERIFY(view->actions().contains(dock->toggleViewAction()));
}

void TestLoopPanel::bodeAndNyquistPerController() {
    MainWindow w;
    LoopPanel* loop = w.loop();
    QCustomPlot* bode = loop->bodePlot();
    QCOMPARE(bode->axisRectCount(), 2);
    QCPAxisRect* magnitude = bode->axisRect(0);
    QCPAxisRect* phase = bode->axisRect(1);
    QCOMPARE(magnitude->axis(QCPAxis::atBottom)->scaleType(), QCPAxis::stLogarithmic);
    QCOMPARE(loop->magnitudeGraph(Controller::Deadbeat)->keyAxis()->axisRect(), magnitude);
    QCOMPARE(loop->phaseGraph(Controller::Lqr)->keyAxis()->axisRect(), phase);
    QCOMPARE(visibleGraphsWithData(bode, magnitude), 2);
    QCOMPARE(visibleGraphsWithData(bode, phase), 2);
    // From a small frequency to pi/T (31.4 rad/s for T = 0.1 s), in the controllers' colours.
    const double nyquist = kPi / 0.1;
    for (Controller c : kLoops) {
        const QCPGraph* g = loop->magnitudeGraph(c);
        QCOMPARE(g->pen().color(), controllerColor(c));
        ARMTUNE_COMPARE_REL((g->data()->constEnd() - 1)->key, nyquist, 1e-12);
        ARMTUNE_VERIFY_BELOW(g->data()->constBegin()->key, 0.01 * nyquist);
        QVERIFY(magnitude->axis(QCPAxis::atBottom)->range().upper >= nyquist);
        QVERIFY(!loop->nyquistCurves(c).empty());
        QCOMPARE(loop->nyquistCurves(c).front()->pen().color(), controllerColor(c));
        QVERIFY(loop->sensitivityCircle(c)->visible());
        QVERIFY(loop->hasMargins(c));
    }
    // The phase of the deadbeat ends at -180 deg at pi/T, where its gain margin is read.
    const QCPGraph* db = loop->phaseGraph(Controller::Deadbeat);
    ARMTUNE_COMPARE_ABS(std::remainder((db->data()->constEnd() - 1)->value + 180.0, 360.0), 0.0,
                        1e-6);
    // The Ms circle has radius 1/Ms around -1.
    const QCPCurve* ms = loop->sensitivityCircle(Controller::Deadbeat);
    const auto first = ms->data()->constBegin();
    const double radius = std::hypot(first->key + 1.0, first->value);
    ARMTUNE_COMPARE_REL(radius, 1.0 / 3.58477, 1e-4);
}

void TestLoopPanel::gainsTableShowsMargins() {
    MainWindow w;
    GainsPanel* g = w.gains();
    // docs/method.md section 8: the paper's example.
    QCOMPARE(g->cell("gain margin", Controller::Deadbeat), QStringLiteral("1.387 at 31.42 rad/s"));
    QCOMPARE(g->cell("phase margin", Controller::Deadbeat), QStringLiteral("28.0° at 18.15 rad/s"));
    QCOMPARE(g->cell("Ms", Controller::Deadbeat), QStringLiteral("3.585"));
    // 27.98 deg at 18.15 rad/s: 0.4883 rad / 18.15 rad/s = 26.9 ms, 0.269 samples of 0.1 s.
    QCOMPARE(g->cell("delay margin", Controller::Deadbeat),
             QStringLiteral("0.269 samples, 26.9 ms"));
    QCOMPARE(g->cell("gain margin", Controller::Lqr), QStringLiteral("1.829 at 0 rad/s"));
    // The LQR's margin is its crossover of least |PM|; the tooltip lists both.
    QCOMPARE(g->cell("phase margin", Controller::Lqr), QStringLiteral("-56.1° at 2.827 rad/s"));
    const QAbstractItemModel* cells = g->table()->model();
    const QModelIndex lqrPm =
        cells->index(GainsModel::row("phase margin"), GainsModel::column(Controller::Lqr));
    const QString tip = cells->data(lqrPm, Qt::ToolTipRole).toString();
    QVERIFY2(tip.contains("-56.1° at 2.827 rad/s") && tip.contains("+61.2° at 13.3 rad/s"),
             qPrintable(tip));
    // The finite horizon and the open loop have none.
    for (const char* row : {"gain margin", "phase margin", "delay margin", "Ms"}) {
        QCOMPARE(g->cell(row, Controller::LqrFinite), QStringLiteral("–"));
        QCOMPARE(g->cell(row, Controller::None), QStringLiteral("–"));
    }
    // The other rows are as they were.
    QCOMPARE(cells->rowCount(), 18); // with the extra gains (hidden for the paper's laws)
    QCOMPARE(g->cell("K1", Controller::Deadbeat), QStringLiteral("0.1853829893"));
    QCOMPARE(g->cell("pole 2", Controller::Lqr), QStringLiteral("0.001092206296"));
    QCOMPARE(cells->headerData(GainsModel::row("gain margin"), Qt::Vertical).toString(),
             QStringLiteral("Gain margin"));
    QCOMPARE(cells->headerData(GainsModel::row("Ms"), Qt::Vertical).toString(),
             QStringLiteral("Sensitivity Ms"));
}

void TestLoopPanel::exportedGainTableHasMargins() {
    MainWindow w;
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    for (const char* name : {"gains.csv", "gains.md", "gains.json"}) {
        const QString path = dir.filePath(QString::fromLatin1(name));
        QCOMPARE(exportGainTable(w.evaluator()->evaluation(), path), QString());
        const QString text = readFile(path);
        QVERIFY2(text.contains("gain margin") || text.contains("gainMargin") ||
                     text.contains("gain_margin"),
                 name);
        QVERIFY2(text.contains("1.3868"), name); // the deadbeat's gain margin
    }
}

void TestLoopPanel::magnitudeCrossesZeroDbAtCoreCrossovers() {
    MainWindow w;
    for (Controller c : kLoops) {
        const LoopMargins& m = coreMargins(w, c);
        const std::vector<double> crossings = zeroDbCrossings(w.loop()->magnitudeGraph(c));
        QCOMPARE(crossings.size(), m.crossovers.size());
        for (std::size_t i = 0; i < crossings.size(); ++i) {
            ARMTUNE_COMPARE_REL(crossings[i], m.crossovers[i].frequency, 1e-6);
        }
        // There the phase is -180 deg + PM (mod 360).
        expectPhaseMargins(w.loop()->phaseGraph(c), m);
        // The dots sit on them.
        const QCPGraph* dots = w.loop()->crossoverDots(c);
        QCOMPARE(static_cast<std::size_t>(dots->dataCount()), m.crossovers.size());
        ARMTUNE_COMPARE_REL(dots->data()->constBegin()->key, m.crossovers[0].frequency, 1e-12);
    }
    // docs/method.md section 8: the LQR crosses 0 dB twice, the deadbeat once.
    const std::vector<double> lqr = zeroDbCrossings(w.loop()->magnitudeGraph(Controller::Lqr));
    QCOMPARE(lqr.size(), std::size_t{2});
    ARMTUNE_COMPARE_REL(lqr[0], 2.827, 1e-3);
    ARMTUNE_COMPARE_REL(lqr[1], 13.297, 1e-3);
    QCOMPARE(zeroDbCrossings(w.loop()->magnitudeGraph(Controller::Deadbeat)).size(),
             std::size_t{1});
}

void TestLoopPanel::delayReplacesDeadbeatMarginsWithNote() {
    MainWindow w;
    LoopPanel* loop = w.loop();
    QCOMPARE(loop->summary(Controller::Deadbeat),
             QStringLiteral("Time-optimal: GM 1.387 · PM 28.0° · DM 26.9 ms (0.269 T) · Ms 3.585"));
    auto* line = loop->findChild<QLabel*>("loopMargins-deadbeat");
    QVERIFY(line);
    QVERIFY2(line->toolTip().contains("GM 1.387 at 31.42 rad/s · PM 28.0° at 18.15 rad/s"),
             qPrintable(line->toolTip()));
    QVERIFY2(loop->summary(Controller::Lqr).contains("PM -56.1°, +61.2°"),
             qPrintable(loop->summary(Controller::Lqr)));
    DesignInput in = presetInput(Preset::Paper);
    in.sensor.delay = 0.05;
    w.setDesign(in);
    QVERIFY(!coreMargins(w, Controller::Deadbeat).stable);
    const QString note = loop->summary(Controller::Deadbeat);
    QVERIFY2(note.contains("unstable") && note.contains("50 ms"), qPrintable(note));
    QVERIFY2(!note.contains("GM") && !note.contains("PM"), qPrintable(note));
    QVERIFY2(line->text().contains(colors::warning().name()), qPrintable(line->text()));
    QVERIFY(!loop->hasMargins(Controller::Deadbeat));
    QVERIFY(!loop->sensitivityCircle(Controller::Deadbeat)->visible());
    QVERIFY(!loop->crossoverDots(Controller::Deadbeat)->visible());
    QCOMPARE(w.gains()->cell("gain margin", Controller::Deadbeat), QStringLiteral("unstable loop"));
    QCOMPARE(w.gains()->cell("phase margin", Controller::Deadbeat), QStringLiteral("–"));
    QCOMPARE(w.gains()->cell("Ms", Controller::Deadbeat), QStringLiteral("–"));
    // The LQR keeps its margins, those of the delayed loop, and its curves are the delayed
    // loop's: 0 dB where core finds the crossovers, the phase margins there.
    const LoopMargins& lqr = coreMargins(w, Controller::Lqr);
    QVERIFY(lqr.stable);
    QVERIFY(loop->hasMargins(Controller::Lqr));
    const std::vector<double> crossings = zeroDbCrossings(loop->magnitudeGraph(Controller::Lqr));
    QCOMPARE(crossings.size(), lqr.crossovers.size());
    ARMTUNE_COMPARE_REL(crossings.back(), lqr.crossovers.back().frequency, 1e-6);
    QVERIFY(std::abs(lqr.crossovers.back().frequency - 13.297) > 0.01); // moved by the delay
    expectPhaseMargins(loop->phaseGraph(Controller::Lqr), lqr);
    QVERIFY(loop->summary(Controller::Lqr).contains("GM"));
    // Without the delay, the deadbeat's margins return.
    w.setDesign(presetInput(Preset::Paper));
    QVERIFY(loop->hasMargins(Controller::Deadbeat));
    QVERIFY(loop->crossoverDots(Controller::Deadbeat)->visible());
    QCOMPARE(w.gains()->cell("Ms", Controller::Deadbeat), QStringLiteral("3.585"));
}

void TestLoopPanel::undesignedControllerShowsNote() {
    MainWindow w;
    // docs/method.md: the first singular period; the deadbeat cannot be designed there.
    w.parameters()->control("period")->setValue(0.4788355371);
    QVERIFY(!w.evaluator()->evaluation().design.deadbeat.ok());
    LoopPanel* loop = w.loop();
    const QString note = loop->summary(Controller::Deadbeat);
    QVERIFY2(note.contains("not designed") && note.contains("singular"), qPrintable(note));
    QCOMPARE(loop->magnitudeGraph(Controller::Deadbeat)->dataCount(), 0);
    QVERIFY(loop->nyquistCurves(Controller::Deadbeat).empty());
    QVERIFY(!loop->hasMargins(Controller::Deadbeat));
    QCOMPARE(w.gains()->cell("gain margin", Controller::Deadbeat), QStringLiteral("–"));
    // The LQR is still drawn, to pi/T of the new period.
    QVERIFY(loop->magnitudeGraph(Controller::Lqr)->dataCount() > 100);
    ARMTUNE_COMPARE_REL((loop->magnitudeGraph(Controller::Lqr)->data()->constEnd() - 1)->key,
                        kPi / 0.4788355371, 1e-12);
}

void TestLoopPanel::togglesHideCurves() {
    MainWindow w;
    LoopPanel* loop = w.loop();
    w.controllerToggle(Controller::Deadbeat)->setChecked(false);
    QVERIFY(!loop->magnitudeGraph(Controller::Deadbeat)->visible());
    QVERIFY(!loop->phaseGraph(Controller::Deadbeat)->visible());
    QVERIFY(!loop->crossoverDots(Controller::Deadbeat)->visible());
    QVERIFY(!loop->sensitivityCircle(Controller::Deadbeat)->visible());
    for (const QCPCurve* piece : loop->nyquistCurves(Controller::Deadbeat)) {
        QVERIFY(!piece->visible());
    }
    auto* line = loop->findChild<QLabel*>("loopMargins-deadbeat");
    QVERIFY(line && line->isHidden());
    QCOMPARE(visibleGraphsWithData(loop->bodePlot(), loop->bodePlot()->axisRect(0)), 1);
    QVERIFY(loop->magnitudeGraph(Controller::Lqr)->visible());
    // A new evaluation keeps it hidden; toggling on shows it again.
    w.setDesign(presetInput(Preset::PaperTheta0Zero));
    QVERIFY(!loop->magnitudeGraph(Controller::Deadbeat)->visible());
    w.controllerToggle(Controller::Deadbeat)->setChecked(true);
    QVERIFY(loop->magnitudeGraph(Controller::Deadbeat)->visible());
    QVERIFY(loop->nyquistCurves(Controller::Deadbeat).front()->visible());
    QVERIFY(!line->isHidden());
    w.controllerToggle(Controller::Lqr)->setChecked(false);
    QVERIFY(!loop->magnitudeGraph(Controller::Lqr)->visible());
    QVERIFY(!loop->nyquistCurves(Controller::Lqr).front()->visible());
}

void TestLoopPanel::nyquistCutAtInfinity() {
    MainWindow w;
    // The paper's arm is undamped: L passes through infinity at its resonance. The curve comes
    // in pieces, every point near -1, and the view stays a window around -1.
    const std::vector<QCPCurve*> pieces = w.loop()->nyquistCurves(Controller::Deadbeat);
    QVERIFY(pieces.size() >= 2);
    for (const QCPCurve* piece : pieces) {
        for (auto it = piece->data()->constBegin(); it != piece->data()->constEnd(); ++it) {
            QVERIFY(std::isfinite(it->key) && std::isfinite(it->value));
            ARMTUNE_VERIFY_BELOW(std::hypot(it->key + 1.0, it->value), kNyquistClip * 1.000001);
        }
    }
    QCustomPlot* nyquist = w.loop()->nyquistPlot();
    QVERIFY(nyquist->xAxis->range().contains(-1.0) && nyquist->xAxis->range().contains(1.0));
    // Cut to the view with a margin of a quarter of it: no point far outside, which QCPCurve
    // would draw along the border.
    const QCPRange x = nyquist->xAxis->range(), y = nyquist->yAxis->range();
    for (Controller c : kLoops) {
        for (const QCPCurve* piece : w.loop()->nyquistCurves(c)) {
            for (auto it = piece->data()->constBegin(); it != piece->data()->constEnd(); ++it) {
                QVERIFY(std::abs(it->key - x.center()) <= 0.75 * x.size() * 1.000001);
                QVERIFY(std::abs(it->value - y.center()) <= 0.75 * y.size() * 1.000001);
            }
        }
    }
    ARMTUNE_VERIFY_BELOW(nyquist->xAxis->range().size(), 12.0);
    // A free mass (no gravity): |L| grows without bound as omega -> 0; still a window.
    DesignInput in = presetInput(Preset::Paper);
    in.arm.gravity = 0.0;
    w.setDesign(in);
    for (Controller c : kLoops) {
        QVERIFY(!w.loop()->nyquistCurves(c).empty());
    }
    ARMTUNE_VERIFY_BELOW(nyquist->xAxis->range().size(), 12.0);
    ARMTUNE_VERIFY_BELOW(nyquist->yAxis->range().size(), 12.0);
    QVERIFY(nyquist->xAxis->range().contains(-1.0));
    // The magnitude axis holds 0 dB and stops short of the resonance's spike.
    const QCPRange db = w.loop()->bodePlot()->axisRect(0)->axis(QCPAxis::atLeft)->range();
    QVERIFY(db.contains(0.0));
    ARMTUNE_VERIFY_BELOW(db.upper, 70.0);
}

void TestLoopPanel::curvesAloneRedrawnWhenTheAxesStay() {
    // A small change (q1 4 -> 4.5, as a slider drag) keeps every axis range: only the curves'
    // layer is drawn again, and it shows what a full replot shows.
    LoopPanel panel;
    panel.resize(700, 420);
    DesignInput in = presetInput(Preset::Paper);
    const Evaluation a = evaluate(in);
    in.q1 = 4.5;
    const Evaluation b = evaluate(in);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    panel.setEvaluation(a);
    QCoreApplication::processEvents();
    const QImage before = panel.grab().toImage();
    const QCPRange phase = panel.bodePlot()->axisRect(1)->axis(QCPAxis::atLeft)->range();
    const QCPRange re = panel.nyquistPlot()->xAxis->range();
    QSignalSpy bodeFull(panel.bodePlot(), &QCustomPlot::afterReplot);
    QSignalSpy nyquistFull(panel.nyquistPlot(), &QCustomPlot::afterReplot);
    panel.setEvaluation(b);
    QCoreApplication::processEvents();
    QCOMPARE(bodeFull.count(), 0);
    QCOMPARE(nyquistFull.count(), 0);
    QCOMPARE(panel.bodePlot()->axisRect(1)->axis(QCPAxis::atLeft)->range(), phase);
    QCOMPARE(panel.nyquistPlot()->xAxis->range(), re);
    const QImage partial = panel.grab().toImage();
    QVERIFY(partial != before); // the curves moved
    panel.bodePlot()->replot(QCustomPlot::rpImmediateRefresh);
    panel.nyquistPlot()->replot(QCustomPlot::rpImmediateRefresh);
    QCOMPARE(partial, panel.grab().toImage());
}

QTEST_MAIN(TestLoopPanel)
#include "test_loop_panel.moc"
