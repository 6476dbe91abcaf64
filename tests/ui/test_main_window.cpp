// The design window under the offscreen platform: controls recompute everything, the gains
// panel shows docs/method.md's values, the plant switch and toggles change the curves, a
// singular period is reported on the deadbeat while the LQR keeps working, disturbance markers
// sit at the configured instants, and no NaN reaches a plot.

#include "arm_model.h"
#include "compare.h"
#include "plot_checks.h"

#include "arm_view.h"
#include "colors.h"
#include "document.h"
#include "evaluator.h"
#include "gains_panel.h"
#include "main_window.h"
#include "paper_panel.h"
#include "parameter_control.h"
#include "parameter_panel.h"
#include "pole_plot.h"
#include "response_plots.h"
#include "validation.h"
#include "version.h"

#include <qcustomplot.h>

#include <QAbstractButton>
#include <QAbstractSpinBox>
#include <QCheckBox>
#include <QClipboard>
#include <QComboBox>
#include <QDockWidget>
#include <QItemSelectionModel>
#include <QLineEdit>
#include <QMessageBox>
#include <QScrollBar>
#include <QSignalSpy>
#include <QSlider>
#include <QTabBar>
#include <QTableView>
#include <QTableWidget>
#include <QTest>
#include <QUndoStack>

using namespace armtune;
using namespace armtune::ui;
using armtune::test::allFinite;

namespace {
double valueAt(const QCPGraph* g, double key) {
    const auto it = g->data()->findBegin(key, false);
    return it == g->data()->constEnd() ? NAN : it->value;
}
} // namespace

class TestMainWindow : public QObject {
    Q_OBJECT
private slots:
    void opensOnPaperExample();
    void helpMenuAndCopy();
    void poleHoverTellsStackedPolesApart();
    void badEntriesSayWhy();
    void periodSliderRecomputes();
    void arrowKeysStepByTheValuesScale();
    void gainsTableKeepsSelection();
    void plantSwitchChangesCurves();
    void togglesHideResponses();
    void singularPeriodKeepsLqr();
    void failedRiccatiSaysWhatItReached();
    void disturbanceMarkers();
    void invalidInputKeepsLastGood();
    void hoverShowsValues();
    void armScrubberMovesCursor();
    void polesAndPaperPanel();
    void divergenceNeverPlotsNan();
    void controlsHoldExactValuesAndTooltips();
    void everyControlHasATooltip();
};

void TestMainWindow::opensOnPaperExample() {
    MainWindow w;
    QVERIFY(w.document()->input() == presetInput(Preset::Paper));
    // docs/method.md section 4, paper's example.
    QCOMPARE(w.gains()->cell("K1", Controller::Deadbeat), QStringLiteral("0.1853829893"));
    QCOMPARE(w.gains()->cell("K2", Controller::Deadbeat), QStringLiteral("0.04250701642"));
    QCOMPARE(w.gains()->cell("feed-forward", Controller::Deadbeat), QStringLiteral("0.1646053254"));
    QCOMPARE(w.gains()->cell("K1", Controller::Lqr), QStringLiteral("-0.07196384809"));
    QCOMPARE(w.gains()->cell("K2", Controller::Lqr), QStringLiteral("0.02912818067"));
    QCOMPARE(w.gains()->cell("feed-forward", Controller::Lqr), QStringLiteral("0.03593190675"));
    QCOMPARE(w.gains()->cell("pole 1", Controller::Lqr), QStringLiteral("0.8115616905"));
    QCOMPARE(w.gains()->cell("pole 2", Controller::Lqr), QStringLiteral("0.001092206296"));
    // Issue 11.18: rounding noise reads 0, the deadbeat's double pole "0 (double)" (it was
    // "0 + 1.43e-08i"), and its steady-state error of -2.22e-16 on the nonlinear arm 0.
    QCOMPARE(w.gains()->cell("pole 1", Controller::Deadbeat), QStringLiteral("0 (double)"));
    QCOMPARE(w.gains()->cell("pole 2", Controller::Deadbeat), QStringLiteral("0 (double)"));
    QCOMPARE(w.gains()->cell("steady-state error", Controller::Deadbeat), QStringLiteral("0"));
    QCOMPARE(w.gains()->cell("steady-state error", Controller::Lqr), QStringLiteral("0.000231"));
}

void TestMainWindow::periodSliderRecomputes() {
    MainWindow w;
    QSignalSpy spy(w.evaluator(), &Evaluator::evaluated);
    ParameterControl* period = w.parameters()->control("period");
    QVERIFY(period);
    // Dragging the slider: every position recomputes at once, with the slider's value.
    QSlider* slider = period->slider();
    const int start = slider->value();
    slider->setValue(start + 100);
    QCOMPARE(spy.count(), 1);
    const double dragged = w.document()->input().period;
    QVERIFY(dragged > 0.1);
    ARMTUNE_COMPARE_ABS(w.evaluator()->evaluation().input.period, dragged, 0.0);
    QVERIFY(w.gains()->cell("K1", Controller::Deadbeat) != QStringLiteral("0.1853829893"));
    slider->setValue(start + 50);
    QCOMPARE(spy.count(), 2);
    // Typing the paper's period back gives docs/method.md's values.
    period->spinBox()->setValue(0.1);
    QCOMPARE(spy.count(), 3);
    ARMTUNE_COMPARE_ABS(w.document()->input().period, 0.1, 0.0);
    QCOMPARE(w.gains()->cell("K1", Controller::Deadbeat), QStringLiteral("0.1853829893"));
    QCOMPARE(w.gains()->cell("K1", Controller::Lqr), QStringLiteral("-0.07196384809"));
    // The last value is what is shown.
    QCOMPARE(w.evaluator()->evaluation().input, w.document()->input());
}

// Up and Down in a field's spin box move it by a tenth of its order of magnitude, one undo
// step each; a whole number moves by 1.
void TestMainWindow::arrowKeysStepByTheValuesScale() {
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    NumberSpinBox* period = w.parameters()->control("period")->spinBox();
    period->setFocus();
    QTest::keyClick(period, Qt::Key_Up);
    ARMTUNE_COMPARE_REL(w.document()->input().period, 0.11, 1e-15);
    QTest::keyClick(period, Qt::Key_Down);
    ARMTUNE_COMPARE_REL(w.document()->input().period, 0.1, 1e-15);
    QTest::keyClick(period, Qt::Key_Down); // below 0.1 the order of magnitude is 0.01
    ARMTUNE_COMPARE_REL(w.document()->input().period, 0.099, 1e-15);
    NumberSpinBox* mass = w.parameters()->control("arm.mass")->spinBox();
    mass->setFocus();
    QTest::keyClick(mass, Qt::Key_Up);
    ARMTUNE_COMPARE_REL(w.document()->input().arm.mass, presetInput(Preset::Paper).arm.mass + 0.01,
                        1e-15);
    NumberSpinBox* horizon = w.parameters()->control("horizon")->spinBox();
    const double n = w.document()->input().horizon;
    horizon->setFocus();
    QTest::keyClick(horizon, Qt::Key_Up);
    QCOMPARE(double(w.document()->input().horizon), n + 1);
    w.document()->undoStack()->undo();
    QCOMPARE(double(w.document()->input().horizon), n);
}

void TestMainWindow::gainsTableKeepsSelection() {
    MainWindow w;
    QTableView* table = w.gains()->table();
    const QAbstractItemModel* cells = table->model();
    QCOMPARE(cells->rowCount(), 18);   // with the extra gains (hidden for the paper's laws)
    QCOMPARE(cells->columnCount(), 9); // the paper's four shown, the five beyond it off
    // Headers: the quantities with their units, the controllers in their colours.
    QCOMPARE(cells->headerData(0, Qt::Vertical).toString(), QStringLiteral("K1 (N m/rad)"));
    QCOMPARE(cells->headerData(1, Qt::Horizontal).toString(), QStringLiteral("LQR"));
    QCOMPARE(cells->headerData(1, Qt::Horizontal, Qt::ForegroundRole).value<QBrush>().color(),
             controllerColor(Controller::Lqr));
    QCOMPARE(cells->headerData(1, Qt::Horizontal, Qt::ToolTipRole).toString(),
             controllerName(Controller::Lqr));
    // A cell's tooltip explains it, or repeats its text.
    const QModelIndex lqrK1 = cells->index(0, 1);
    QCOMPARE(cells->data(lqrK1).toString(), QStringLiteral("-0.07196384809"));
    QCOMPARE(cells->data(lqrK1, Qt::ToolTipRole).toString(), QStringLiteral("-0.07196384809"));
    // A number's tip starts with all its digits (a narrow column shows fewer).
    QCOMPARE(cells->data(cells->index(2, 1), Qt::ToolTipRole).toString(),
             QStringLiteral("0.03593190675 — u_ff = u_ss + K1 θr"));
    // Dragging a slider changes the cells in place: no reset, the selection stays.
    table->setCurrentIndex(lqrK1);
    QSignalSpy resets(cells, &QAbstractItemModel::modelReset);
    QSignalSpy changes(cells, &QAbstractItemModel::dataChanged);
    QSlider* slider = w.parameters()->control("q1")->slider();
    slider->setSliderDown(true);
    slider->setValue(slider->value() + 20);
    slider->setSliderDown(false);
    QCOMPARE(resets.count(), 0);
    QVERIFY(changes.count() > 0);
    QVERIFY(cells->data(lqrK1).toString() != QStringLiteral("-0.07196384809"));
    QCOMPARE(table->currentIndex(), lqrK1);
    QVERIFY(table->selectionModel()->isSelected(lqrK1));
    // The columns share the table's width (issue 11.15): each at least as wide as its header,
    // together no wider than the table, so there is nothing to scroll sideways to.
    QVERIFY(table->isColumnHidden(2)); // the finite horizon, with its toggle off
    w.resize(1280, 720);               // (the offscreen screen is 800 px wide: too narrow for that)
    w.findChild<QAction*>("resetLayout")->trigger();
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    int total = 0;
    for (int c = 0; c < 4; ++c) {
        if (!table->isColumnHidden(c)) {
            QVERIFY(table->columnWidth(c) >= table->horizontalHeader()->sectionSizeHint(c));
            total += table->columnWidth(c);
        }
    }
    QVERIFY2(total <= table->viewport()->width(),
             qPrintable(QStringLiteral("%1 > %2").arg(total).arg(table->viewport()->width())));
}

void TestMainWindow::plantSwitchChangesCurves() {
    MainWindow w;
    ResponsePlots* plots = w.plots();
    QCPGraph* lin = plots->graph(Quantity::Angle, Controller::Deadbeat, Plant::Linear);
    QCPGraph* non = plots->graph(Quantity::Angle, Controller::Deadbeat, Plant::Nonlinear);
    QVERIFY(non->visible() && !lin->visible()); // opens on the nonlinear arm
    w.plantChoice()->setCurrentIndex(0);
    QCOMPARE(plots->plantMode(), PlantMode::Linear);
    QVERIFY(lin->visible() && !non->visible());
    QVERIFY(w.gains()->table()->parentWidget()->findChild<QLabel*>() != nullptr);
    // The linear model reaches the setpoint exactly at 2T, the nonlinear arm does not; a
    // hidden curve holds no points (only what is shown is resampled).
    ARMTUNE_COMPARE_ABS(valueAt(lin, 0.2), 0.5, 1e-12);
    QCOMPARE(non->dataCount(), 0);
    // The metrics follow the plant: overshoot 0 on the linear model (to round-off), 1.72 % on
    // the arm.
    bool isNumber = false;
    const double linearOvershoot =
        w.gains()->cell("overshoot", Controller::Deadbeat).toDouble(&isNumber);
    QVERIFY(isNumber && std::abs(linearOvershoot) < 1e-9);
    w.plantChoice()->setCurrentIndex(1);
    QCOMPARE(w.gains()->cell("overshoot", Controller::Deadbeat), QStringLiteral("1.72"));
    w.plantChoice()->setCurrentIndex(2);
    QVERIFY(lin->visible() && non->visible());
    QVERIFY(std::abs(valueAt(non, 0.2) - 0.5) > 1e-4);
    QCOMPARE(lin->pen().style(), Qt::DashLine);
    QCOMPARE(non->pen().style(), Qt::SolidLine);
}

void TestMainWindow::togglesHideResponses() {
    MainWindow w;
    ResponsePlots* plots = w.plots();
    QCPGraph* g = plots->graph(Quantity::Torque, Controller::Deadbeat, Plant::Nonlinear);
    QVERIFY(g->visible());
    w.controllerToggle(Controller::Deadbeat)->setChecked(false);
    QVERIFY(!g->visible());
    QVERIFY(!plots->graph(Quantity::Angle, Controller::Deadbeat, Plant::Nonlinear)->visible());
    w.controllerToggle(Controller::LqrFinite)->setChecked(true);
    QVERIFY(plots->graph(Quantity::Angle, Controller::LqrFinite, Plant::Nonlinear)->visible());
    // Torque is drawn as zero-order-hold steps.
    QCOMPARE(g->lineStyle(), QCPGraph::lsStepLeft);
    // The finite horizon's warning (N = 100 samples end at 1 s at T = 0.01, issue 11.21) is
    // shown while its controller is, and not while it is hidden.
    w.parameters()->control("period")->setValue(0.01);
    auto saysFinite = [&w] {
        return w.gains()->warnings().join(' ').contains(QStringLiteral("LQR, finite horizon"));
    };
    QVERIFY(saysFinite());
    w.controllerToggle(Controller::LqrFinite)->setChecked(false);
    QVERIFY(!saysFinite());
    w.controllerToggle(Controller::LqrFinite)->setChecked(true);
    QVERIFY(saysFinite());
}

void TestMainWindow::singularPeriodKeepsLqr() {
    MainWindow w;
    w.parameters()->control("period")->setValue(0.4788355371); // docs/method.md: first singular T
    const QString err = w.gains()->error(Controller::Deadbeat);
    QVERIFY2(err.contains("singular"), qPrintable(err));
    QVERIFY2(err.contains("0.4788355371 s"), qPrintable(err));
    QVERIFY2(!err.contains("designDeadbeat"), qPrintable(err)); // issue 11.19
    // The undo step says what the panel calls the field.
    QCOMPARE(w.document()->undoStack()->undoText(), QStringLiteral("Change Sampling period T"));
    QCOMPARE(w.gains()->cell("K1", Controller::Deadbeat), QStringLiteral("–"));
    auto* errors = w.gains()->findChild<QLabel*>("controllerErrors");
    QVERIFY(errors && !errors->isHidden());
    // The LQR keeps working.
    QVERIFY(w.gains()->error(Controller::Lqr).isEmpty());
    bool ok = false;
    w.gains()->cell("K1", Controller::Lqr).toDouble(&ok);
    QVERIFY(ok);
    QVERIFY(w.plots()->graph(Quantity::Angle, Controller::Lqr, Plant::Nonlinear)->visible());
    QVERIFY(!w.plots()->graph(Quantity::Angle, Controller::Deadbeat, Plant::Nonlinear)->visible());
    QVERIFY(w.poles()->poles(Controller::Deadbeat).isEmpty());
    QCOMPARE(w.poles()->poles(Controller::Lqr).size(), 2);
    // But the LQR has a pole at -0.9999999994 there, and P carries a condition of 1e9: the
    // window says so in words.
    const QString warned = w.gains()->warnings().join('\n');
    QVERIFY2(warned.contains("barely stable") && warned.contains("0.999999999"),
             qPrintable(warned));
    QVERIFY2(warned.contains("Riccati solution P is accurate to about"), qPrintable(warned));
    // Back to a regular period: the deadbeat returns, the warnings go.
    w.parameters()->control("period")->setValue(0.1);
    QVERIFY(w.gains()->error(Controller::Deadbeat).isEmpty());
    QVERIFY(errors->isHidden());
    QVERIFY(w.gains()->warnings().isEmpty());
}

void TestMainWindow::failedRiccatiSaysWhatItReached() {
    // Q = 0 on the undamped arm below horizontal: its oscillation is on the unit circle and
    // unseen by Q, so no stabilizing P exists. The window says why and what the iterations
    // reached (README, "Solver budgets"), and the deadbeat and its responses stay.
    MainWindow w;
    w.parameters()->control("q1")->setValue(0.0);
    w.parameters()->control("q2")->setValue(0.0);
    const QString err = w.gains()->error(Controller::Lqr);
    QVERIFY2(err.contains("no stabilizing solution"), qPrintable(err));
    QVERIFY2(err.contains("the doubling algorithm ") && err.contains(" iteration"),
             qPrintable(err));
    auto* errors = w.gains()->findChild<QLabel*>("controllerErrors");
    QVERIFY(errors && !errors->isHidden());
    QVERIFY(errors->text().contains("the doubling algorithm "));
    QVERIFY(w.gains()->error(Controller::Deadbeat).isEmpty());
    QVERIFY(w.plots()->graph(Quantity::Angle, Controller::Deadbeat, Plant::Nonlinear)->visible());
    QVERIFY(!w.plots()->graph(Quantity::Angle, Controller::Lqr, Plant::Nonlinear)->visible());
}

void TestMainWindow::disturbanceMarkers() {
    MainWindow w;
    QCOMPARE(w.plots()->markerTimes(), (QVector<double>{3.0, 6.0}));
    QCOMPARE(w.plots()->markerLabels(), (QStringList{"+10 %", "+20 %"}));
    DesignInput in = presetInput(Preset::Paper);
    in.disturbances = {{1.5, -0.05, DisturbanceUnit::Radians}};
    w.setDesign(in);
    QCOMPARE(w.plots()->markerTimes(), (QVector<double>{1.5}));
    QCOMPARE(w.plots()->markerLabels(), (QStringList{"−0.05 rad"}));
    // One past the end of the run is not drawn.
    in.disturbances.push_back({20.0, 0.1, DisturbanceUnit::FractionOfSetpoint});
    w.setDesign(in);
    QCOMPARE(w.plots()->markerTimes(), (QVector<double>{1.5}));
}

void TestMainWindow::invalidInputKeepsLastGood() {
    {
        // The controls keep cross-field limits too: the duration cannot go below one period,
        // shortening the period caps the duration at 1e6 samples, and the substeps at 2e7
        // integration steps (the panel alone: nothing is simulated).
        Document doc;
        ParameterPanel panel;
        connectPanel(&panel, &doc);
        ParameterControl* duration = panel.control("simulation.duration");
        duration->setValue(0.01);
        ARMTUNE_COMPARE_ABS(doc.input().simulation.duration, 0.1, 0.0);
        duration->setValue(1e4);
        panel.control("period")->setValue(1e-4);
        ARMTUNE_COMPARE_REL(doc.input().simulation.duration, 100.0, 1e-12);
        panel.control("simulation.substeps")->setValue(1000);
        QCOMPARE(doc.input().simulation.substeps, 20);
        QVERIFY(validate(doc.input()).empty());
    }
    MainWindow w;
    // What core still rejects is a message, and the last good evaluation stays.
    QSignalSpy rejected(w.evaluator(), &Evaluator::rejected);
    DesignInput bad = presetInput(Preset::Paper);
    bad.simulation.duration = 0.01;
    w.evaluator()->setInput(bad);
    QCOMPARE(rejected.count(), 1);
    QVERIFY(w.statusText().contains("simulation.duration"));
    QVERIFY(w.statusText().contains("Showing the last valid design"));
    QCOMPARE(w.evaluator()->evaluation().input, presetInput(Preset::Paper));
    QCOMPARE(w.gains()->cell("K1", Controller::Deadbeat), QStringLiteral("0.1853829893"));
    w.evaluator()->setInput(presetInput(Preset::Paper));
    QVERIFY(!w.statusText().contains("Not applied"));
}

void TestMainWindow::hoverShowsValues() {
    MainWindow w;
    w.plantChoice()->setCurrentIndex(0);
    w.plots()->hoverAt(Quantity::Angle, 0.2);
    const QString text = w.plots()->hoverText();
    QVERIFY2(text.contains("t = 0.2 s"), qPrintable(text));
    QVERIFY2(text.contains("Deadbeat 0.5 ·"), qPrintable(text));
    w.plots()->hoverAt(Quantity::Torque, 0.05);
    QVERIFY2(w.plots()->hoverText().contains("Deadbeat 0.16461 ·"),
             qPrintable(w.plots()->hoverText()));
}

void TestMainWindow::armScrubberMovesCursor() {
    MainWindow w;
    QSignalSpy spy(w.arm(), &ArmPanel::timeChanged);
    w.arm()->scrubber()->setValue(500); // half of the 9 s run
    QCOMPARE(spy.count(), 1);
    ARMTUNE_COMPARE_ABS(w.arm()->time(), 4.5, 1e-12);
    // The drawing shows the selected response (LQR on the nonlinear arm) at that time.
    const SimulationResult& r =
        *w.evaluator()->evaluation().response(Controller::Lqr, Plant::Nonlinear).result.value;
    ARMTUNE_COMPARE_ABS(w.arm()->drawing()->theta(), r.angle[45], 1e-12);
    w.arm()->setPlaying(true);
    QVERIFY(w.arm()->isPlaying());
    w.arm()->setPlaying(false);
    QVERIFY(!w.arm()->isPlaying());
}

void TestMainWindow::polesAndPaperPanel() {
    MainWindow w;
    const QVector<QPointF> lqr = w.poles()->poles(Controller::Lqr);
    QCOMPARE(lqr.size(), 2);
    // docs/method.md section 4: LQR closed-loop eigenvalues.
    ARMTUNE_COMPARE_REL(std::max(lqr[0].x(), lqr[1].x()), 0.8115616905, 1e-9);
    ARMTUNE_COMPARE_REL(std::min(lqr[0].x(), lqr[1].x()), 0.001092206296, 1e-9);
    QTableWidget* t = w.paper()->table();
    QCOMPARE(t->rowCount(), 7);
    bool foundErratum = false;
    for (int r = 0; r < t->rowCount(); ++r) {
        if (t->item(r, 0)->text() == "LQR K1") {
            foundErratum = t->item(r, 3)->text().startsWith("Erratum: decimal point slipped");
            QCOMPARE(t->item(r, 1)->text(), QStringLiteral("-0.71963"));
            QCOMPARE(t->item(r, 2)->text(), QStringLiteral("-0.07196384809"));
        }
    }
    QVERIFY(foundErratum);
    w.parameters()->control("period")->setValue(0.05);
    QCOMPARE(t->rowCount(), 0);
}

void TestMainWindow::divergenceNeverPlotsNan() {
    MainWindow w;
    w.plantChoice()->setCurrentIndex(0);                // metrics of the linear model
    w.parameters()->control("setpoint")->setValue(2.2); // above horizontal: the open loop runs away
    const Response& r = w.evaluator()->evaluation().response(Controller::None, Plant::Linear);
    QCOMPARE(r.result.value->status, SimulationStatus::Diverged);
    QCOMPARE(w.gains()->cell("diagnostic", Controller::None), QStringLiteral("diverged"));
    for (Quantity q : {Quantity::Angle, Quantity::Velocity, Quantity::Torque}) {
        for (Controller c : kControllers) {
            for (Plant p : kPlants) {
                QVERIFY(allFinite(w.plots()->graph(q, c, p)));
            }
        }
    }
    const QAbstractItemModel* cells = w.gains()->table()->model();
    for (int row = 0; row < cells->rowCount(); ++row) {
        for (int col = 0; col < cells->columnCount(); ++col) {
            const QVariant item = cells->data(cells->index(row, col));
            QVERIFY(item.isValid());
            const QString text = item.toString();
            QVERIFY2(!text.contains("nan") && !text.contains("inf"), qPrintable(text));
        }
    }
}

void TestMainWindow::controlsHoldExactValuesAndTooltips() {
    ParameterPanel panel;
    for (const FieldSpec& f : designFields()) {
        if (!f.isNumeric() || f.group[0] == '\0') {
            continue;
        }
        const ParameterSpec s = parameterSpec(f);
        ParameterControl* c = panel.control(s.name);
        QVERIFY2(c, qPrintable(s.name));
        // Tooltips say what it is, its unit and its range.
        QVERIFY2(c->slider()->toolTip().contains("Valid range"), qPrintable(s.name));
        // The control cannot produce a value outside the valid range.
        c->setValue(s.max * 10 + 10);
        QVERIFY(c->value() <= s.max);
        c->setValue(s.min - 10);
        QVERIFY(c->value() >= s.min);
    }
    // Degrees on screen, rad inside, exactly.
    ParameterControl* sp = panel.control("setpoint");
    sp->setValue(0.5);
    ARMTUNE_COMPARE_ABS(sp->value(), 0.5, 0.0);
    ARMTUNE_COMPARE_REL(sp->spinBox()->value(), 0.5 * 180 / kPi, 1e-15);
    sp->spinBox()->setValue(90.0);
    ARMTUNE_COMPARE_REL(sp->value(), kPi / 2, 1e-15);
    // The log slider spans decades.
    ParameterControl* r = panel.control("r");
    r->slider()->setValue(0);
    ARMTUNE_COMPARE_REL(r->value(), 1e-6, 1e-12);
    r->slider()->setValue(r->slider()->maximum());
    ARMTUNE_COMPARE_REL(r->value(), 1e6, 1e-12);
}

void TestMainWindow::everyControlHasATooltip() {
    MainWindow w;
    w.show();
    QStringList missing;
    const QList<QWidget*> widgets = w.findChildren<QWidget*>();
    for (QWidget* widget : widgets) {
        const bool control =
            qobject_cast<QAbstractSpinBox*>(widget) ||
            (qobject_cast<QAbstractSlider*>(widget) && !qobject_cast<QScrollBar*>(widget)) ||
            qobject_cast<QComboBox*>(widget) || qobject_cast<QAbstractButton*>(widget);
        // Qt's own: dock title buttons, the toolbar extension, a table's corner, tab scrolling.
        if (!control || widget->objectName().startsWith("qt_") ||
            qobject_cast<QTabBar*>(widget->parentWidget()) ||
            QByteArray(widget->metaObject()->className()) == "QTableCornerButton") {
            continue;
        }
        if (widget->toolTip().isEmpty()) {
            missing << QStringLiteral("%1 '%2'").arg(widget->metaObject()->className(),
                                                     widget->objectName());
        }
    }
    QVERIFY2(missing.isEmpty(), qPrintable(missing.join(", ")));
}

void TestMainWindow::helpMenuAndCopy() {
    // Issue 11.11: Help has About (version, paper, licence), the keyboard shortcuts and Reset
    // layout; Edit > Copy the gain table puts the table on the clipboard, tab-separated.
    MainWindow w;
    w.resize(1500, 950);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.evaluator()->evaluation().input == presetInput(Preset::Paper));
    auto* about = w.findChild<QAction*>("about");
    QVERIFY(about && w.findChild<QAction*>("shortcuts") && w.findChild<QAction*>("resetLayout"));
    about->trigger();
    auto* box = w.findChild<QMessageBox*>("information");
    QVERIFY(box && box->isVisible());
    QVERIFY(box->text().contains(ARMTUNE_VERSION));
    QVERIFY(box->text().contains("Soliman"));
    QVERIFY(box->text().contains("General Public License"));
    box->close();
    const QString keys = w.shortcutsText();
    QVERIFY2(keys.contains("Save As") && keys.contains("Ctrl+Shift+S"), qPrintable(keys));
    QVERIFY(keys.contains("Copy the gain table") && keys.contains("Ctrl+Shift+C"));
    // Reset layout: a floated dock comes back, a closed one opens again.
    auto* gains = w.findChild<QDockWidget*>("gainsDock");
    auto* poles = w.findChild<QDockWidget*>("polesDock");
    gains->setFloating(true);
    poles->close();
    w.findChild<QAction*>("resetLayout")->trigger();
    QVERIFY(!gains->isFloating());
    QVERIFY(poles->isVisible());
    QCOMPARE(w.dockWidgetArea(gains), Qt::RightDockWidgetArea);
    QCOMPARE(w.dockWidgetArea(w.findChild<QDockWidget*>("parametersDock")), Qt::LeftDockWidgetArea);
    // Copy: a header row and a row a line, each cell as shown.
    QTableView* table = w.gains()->table();
    w.findChild<QAction*>("copyGainTable")->trigger();
    const QStringList lines = QApplication::clipboard()->text().split('\n', Qt::SkipEmptyParts);
    QVERIFY(lines.size() > 10);
    QVERIFY2(lines[0].startsWith("\tTime-optimal"), qPrintable(lines[0]));
    QVERIFY2(lines[1].startsWith("K1") && lines[1].contains("\t0.1853829893\t-0.07196384809"),
             qPrintable(lines[1]));
    for (const QString& line : lines) {
        QCOMPARE(line.count('\t'), lines[0].count('\t'));
    }
    // The finite horizon's column follows its toggle (off by default), in the copy too.
    QVERIFY(table->isColumnHidden(GainsModel::column(Controller::LqrFinite)));
    QVERIFY(!lines[0].contains("N steps"));
    w.controllerToggle(Controller::LqrFinite)->setChecked(true);
    QVERIFY(!table->isColumnHidden(GainsModel::column(Controller::LqrFinite)));
    QVERIFY(w.gains()->tableText().section('\n', 0, 0).contains("N steps"));
    w.controllerToggle(Controller::LqrFinite)->setChecked(false);
    // Only what is selected, when something is.
    table->selectionModel()->select(table->model()->index(0, 1), QItemSelectionModel::Select);
    QCOMPARE(w.gains()->tableText().split('\n', Qt::SkipEmptyParts).size(), 2);
}

void TestMainWindow::poleHoverTellsStackedPolesApart() {
    // Issue 11.23: the deadbeat's double pole at 0 and the LQR's pole at 0.0011 are drawn on
    // top of each other; hovering there names each with its value.
    MainWindow w;
    w.resize(1500, 950);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    PolePlot* poles = w.findChild<PolePlot*>();
    QVERIFY(poles);
    QCustomPlot* plot = poles->plot();
    const QPoint origin(static_cast<int>(std::lround(plot->xAxis->coordToPixel(0.0))),
                        static_cast<int>(std::lround(plot->yAxis->coordToPixel(0.0))));
    QTest::mouseMove(plot, origin);
    const QString text = poles->readout();
    QVERIFY2(text.contains("Deadbeat pole 1: 0 (double)") &&
                 text.contains("Deadbeat pole 2: 0 (double)") &&
                 text.contains("LQR pole 2: 0.00109221") && !text.contains("LQR pole 1"),
             qPrintable(text));
    const QPoint lqr(static_cast<int>(std::lround(plot->xAxis->coordToPixel(0.8115616905))),
                     origin.y());
    QCOMPARE(poles->polesNear(lqr), QStringLiteral("LQR pole 1: 0.811562"));
    QEvent leave(QEvent::Leave);
    QApplication::sendEvent(plot, &leave);
    QVERIFY2(poles->readout().isEmpty(), qPrintable(poles->readout()));
}

void TestMainWindow::badEntriesSayWhy() {
    // Issue 11.20: -5 kg and T = 0 are refused in place, with the valid range, and the last
    // valid value is kept; 1e9 kg is clamped to the largest mass (1000 kg), with a message.
    MainWindow w;
    w.resize(1500, 950);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    auto type = [](ParameterControl* c, const QString& text) {
        QLineEdit* edit = c->spinBox()->findChild<QLineEdit*>();
        c->spinBox()->setFocus();
        edit->selectAll();
        QTest::keyClicks(edit, text);
        QTest::keyClick(edit, Qt::Key_Return);
    };
    ParameterControl* mass = w.parameters()->control("arm.mass");
    type(mass, "-5");
    // Kept exactly (1/g), not re-read from its ten shown digits.
    const double paperMass = presetInput(Preset::Paper).arm.mass;
    QCOMPARE(mass->value(), paperMass);
    QCOMPARE(w.document()->input().arm.mass, paperMass);
    QVERIFY2(
        mass->entryMessage().contains("-5 is not valid here (0.001 … 1000 kg): kept 0.1019367992"),
        qPrintable(mass->entryMessage()));
    QVERIFY(mass->findChild<QLabel*>("entryMessage")->isVisible());
    // Focus moving on (a second editingFinished) leaves the message where it is.
    w.parameters()->control("arm.length")->spinBox()->setFocus();
    QApplication::processEvents();
    QVERIFY(!mass->entryMessage().isEmpty());
    type(mass, "1e9");
    QCOMPARE(mass->value(), 1000.0);
    QCOMPARE(w.document()->input().arm.mass, 1000.0);
    QVERIFY2(mass->entryMessage().contains("1e9 is above the valid range 0.001 … 1000 kg"),
             qPrintable(mass->entryMessage()));
    type(mass, "0.2");
    QCOMPARE(w.document()->input().arm.mass, 0.2);
    QVERIFY(mass->entryMessage().isEmpty());
    QVERIFY(!mass->findChild<QLabel*>("entryMessage")->isVisible());
    ParameterControl* period = w.parameters()->control("period");
    type(period, "0");
    QCOMPARE(w.document()->input().period, 0.1);
    QVERIFY2(period->entryMessage().contains("0 is not valid here (0.0001 … 2 s): kept 0.1"),
             qPrintable(period->entryMessage()));
    // A slider move is a new value: the message goes.
    period->slider()->setValue(period->slider()->value() + 10);
    QVERIFY(period->entryMessage().isEmpty());
}

QTEST_MAIN(TestMainWindow)
#include "test_main_window.moc"
