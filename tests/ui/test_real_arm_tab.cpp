// The window's face of the real arm under the offscreen platform: the Real arm tab holds the
// real arm's and the sensor's fields (and the Parameters tab none of them); "same as the model"
// shows the model's value and, unchecked, starts from it in one undo step; the θ plot draws the
// angle the controller measured as held samples wherever the sensor is not ideal, in the window,
// at an export's resolution and in the paper's figure.

#include "arm_model.h"
#include "compare.h"
#include "plot_checks.h"

#include "colors.h"
#include "document.h"
#include "evaluator.h"
#include "figure_export.h"
#include "main_window.h"
#include "parameter_panel.h"
#include "parameter_section.h"
#include "response_plots.h"

#include <qcustomplot.h>

#include <QCheckBox>
#include <QComboBox>
#include <QScrollArea>
#include <QScrollBar>
#include <QSlider>
#include <QTabWidget>
#include <QTest>
#include <QUndoStack>

#include <cmath>
#include <memory>

using namespace armtune;
using namespace armtune::ui;
using armtune::test::allFinite;
using armtune::test::legendHas;

namespace {

/// The measured angle as a 64-count encoder reads it (rounded down to a count), written into
/// one response of a copy of `e`: a measured angle that does not depend on core's sensor.
std::shared_ptr<const Evaluation> withMeasured(const Evaluation& e, Controller c, Plant p) {
    auto copy = std::make_shared<Evaluation>(e);
    SimulationResult& s = *copy->responses[Evaluation::index(c, p)].result.value;
    const double count = 2.0 * kPi / 64.0;
    s.measuredAngle.resize(s.angle.size());
    for (std::size_t k = 0; k < s.angle.size(); ++k) {
        s.measuredAngle[k] = std::floor(s.angle[k] / count) * count;
    }
    return copy;
}

/// Every point of `g` is a sample (t_k, theta_m(k)) of `s`: the staircase of the held samples.
void verifyHeldSamples(const QCPGraph* g, const SimulationResult& s, double period) {
    QVERIFY(g->dataCount() > 0);
    QVERIFY(allFinite(g));
    QCOMPARE(g->lineStyle(), QCPGraph::lsStepLeft);
    for (auto it = g->data()->constBegin(); it != g->data()->constEnd(); ++it) {
        const auto k = static_cast<std::size_t>(std::llround(it->key / period));
        QVERIFY2(k < s.time.size(), qPrintable(QString::number(it->key)));
        ARMTUNE_COMPARE_ABS(it->key, s.time[k], 0.0);
        ARMTUNE_COMPARE_ABS(it->value, s.measuredAngle[k], 0.0);
    }
}

} // namespace

class TestRealArmTab : public QObject {
    Q_OBJECT
private slots:
    void tabHoldsTheRealArmFields();
    void sameShowsTheModelsValue();
    void uncheckingSameStartsAtTheModel();
    void measuredAngleIsDrawnHeld();
    void measuredAngleOfAnEncoder();
};

void TestRealArmTab::tabHoldsTheRealArmFields() {
    MainWindow w;
    QTabWidget* tabs = w.parameters()->pages();
    QCOMPARE(tabs->count(), 3);
    QCOMPARE(tabs->tabText(0), QStringLiteral("Parameters"));
    QCOMPARE(tabs->tabText(1), QStringLiteral("Real arm"));
    QCOMPARE(tabs->tabText(2), QStringLiteral("Controllers")); // test_controllers_window
    QWidget* parameters = tabs->widget(0);
    QWidget* real = tabs->widget(1);
    QWidget* controllers = tabs->widget(2);
    // By key, not by the table's page, so that a field on the wrong page is caught too.
    int realFields = 0;
    for (const FieldSpec& f : designFields()) {
        if (f.group[0] == '\0') {
            continue;
        }
        const QString key = QString::fromLatin1(f.key);
        // The robust requirements' box of real arms is on the Real arm tab too.
        const bool isReal =
            key.startsWith("realArm.") || key.startsWith("sensor.") || key.startsWith("robust.");
        const bool isController = key.startsWith("controllers.");
        realFields += isReal;
        const QWidget* onReal = real->findChild<QWidget*>(key);
        const QWidget* onParameters = parameters->findChild<QWidget*>(key);
        const QWidget* onControllers = controllers->findChild<QWidget*>(key);
        QVERIFY2(isReal         ? onReal && !onParameters && !onControllers
                 : isController ? onControllers && !onReal && !onParameters
                                : onParameters && !onReal && !onControllers,
                 qPrintable(key));
    }
    // 5 switches, 5 values, friction; delay, counts, noise, seed, ω; the box's 4
    QCOMPARE(realFields, 20);
    QStringList titles;
    for (const ParameterSection* section : real->findChildren<ParameterSection*>()) {
        titles << section->title();
    }
    QCOMPARE(titles,
             QStringList({"Real arm", "Sensor and timing", "Robust requirements: the box"}));
    for (const ParameterSection* section : parameters->findChildren<ParameterSection*>()) {
        QVERIFY2(!titles.contains(section->title()), qPrintable(section->title()));
    }
    // At 1280 x 720 the tab fits the dock: nothing is cut off or scrolled sideways.
    w.resize(1280, 720);
    w.show();
    w.parameters()->showPage(FieldSpec::Page::RealArm);
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY2(w.width() <= 1280, qPrintable(QString::number(w.width())));
    QCOMPARE(tabs->currentWidget(), real);
    auto* scroll = qobject_cast<QScrollArea*>(real);
    QVERIFY(scroll);
    QVERIFY(!scroll->horizontalScrollBar()->isVisible());
    QVERIFY(scroll->widget()->minimumSizeHint().width() <= scroll->viewport()->width());
}

void TestRealArmTab::sameShowsTheModelsValue() {
    MainWindow w;
    DesignInput in = presetInput(Preset::Paper);
    in.realArm.mass = 0.5; // kept, and not used while the switch says "same"
    in.realArm.length = 0.7;
    w.setDesign(in);
    int followers = 0;
    for (const FieldSpec& f : designFields()) {
        if (f.follows[0] == '\0') {
            continue;
        }
        ++followers;
        ParameterControl* c = w.parameters()->control(f.key);
        QCheckBox* same = w.parameters()->check(f.switchKey);
        QVERIFY2(c && same, f.key);
        QVERIFY(c->isAncestorOf(same)); // drawn with its value
        QVERIFY(same->isChecked() && same->isEnabled());
        QVERIFY(!c->isEditable() && !c->slider()->isEnabled() && !c->spinBox()->isEnabled());
        ARMTUNE_COMPARE_ABS(c->value(), findField(f.follows)->get(in), 0.0);
    }
    QCOMPARE(followers, 5);
    // It follows the model's value as that changes.
    w.parameters()->control("arm.mass")->spinBox()->setValue(0.3);
    ParameterControl* mass = w.parameters()->control("realArm.mass");
    ARMTUNE_COMPARE_ABS(mass->value(), 0.3, 0.0);
    ARMTUNE_COMPARE_ABS(mass->spinBox()->value(), 0.3, 0.0);
    ARMTUNE_COMPARE_ABS(w.document()->input().realArm.mass, 0.5, 0.0);
    ARMTUNE_COMPARE_ABS(w.parameters()->control("realArm.length")->value(), 0.3, 0.0); // l
}

void TestRealArmTab::uncheckingSameStartsAtTheModel() {
    MainWindow w;
    QUndoStack* undo = w.document()->undoStack();
    ParameterPanel* panel = w.parameters();
    panel->control("arm.mass")->spinBox()->setValue(0.2);
    ARMTUNE_COMPARE_ABS(w.document()->input().arm.mass, 0.2, 0.0);
    const int steps = undo->count();
    QCheckBox* same = panel->check("realArm.sameMass");
    ParameterControl* mass = panel->control("realArm.mass");
    same->click(); // off: the real arm's own mass, from the model's
    QVERIFY(!w.document()->input().realArm.sameMass);
    ARMTUNE_COMPARE_ABS(w.document()->input().realArm.mass, 0.2, 0.0);
    QCOMPARE(undo->count(), steps + 1);
    QCOMPARE(undo->undoText(), QStringLiteral("Change Real mass same as the model"));
    QVERIFY(mass->isEditable());
    ARMTUNE_COMPARE_ABS(mass->value(), 0.2, 0.0);
    // Now the model's mass moves alone.
    panel->control("arm.mass")->spinBox()->setValue(0.25);
    ARMTUNE_COMPARE_ABS(w.document()->input().realArm.mass, 0.2, 0.0);
    ARMTUNE_COMPARE_ABS(mass->value(), 0.2, 0.0);
    ARMTUNE_COMPARE_ABS(w.evaluator()->evaluation().input.realArm.mass, 0.2, 0.0);
    // One undo each: the model's mass, then the switch and the copy together.
    undo->undo();
    undo->undo();
    QVERIFY(w.document()->input().realArm.sameMass);
    ARMTUNE_COMPARE_ABS(w.document()->input().realArm.mass, DesignInput{}.realArm.mass, 0.0);
    QVERIFY(same->isChecked());
    QVERIFY(!mass->isEditable());
    ARMTUNE_COMPARE_ABS(mass->value(), 0.2, 0.0);
    // Checking it again returns to the model.
    undo->redo();
    QVERIFY(!same->isChecked());
    same->click();
    QVERIFY(w.document()->input().realArm.sameMass);
    ARMTUNE_COMPARE_ABS(realArmParameters(w.document()->input()).mass, 0.2, 0.0);
    QVERIFY(!mass->isEditable());
}

void TestRealArmTab::measuredAngleIsDrawnHeld() {
    // The plot alone, with a measured angle written into one response.
    ResponsePlots plots;
    plots.resize(1200, 900);
    const auto ideal = std::make_shared<const Evaluation>(evaluate(presetInput(Preset::Paper)));
    plots.setEvaluation(ideal);
    for (Controller c : kControllers) {
        for (Plant p : kPlants) {
            QVERIFY(!plots.measuredGraph(c, p)->visible());
            QCOMPARE(plots.measuredGraph(c, p)->dataCount(), 0);
        }
    }
    QVERIFY(!legendHas(plots.legend(), "measured"));

    const auto measured = withMeasured(*ideal, Controller::Lqr, Plant::Nonlinear);
    plots.setEvaluation(measured);
    QCPGraph* g = plots.measuredGraph(Controller::Lqr, Plant::Nonlinear);
    QVERIFY(g->visible());
    QCOMPARE(g->pen().color(), controllerColor(Controller::Lqr));
    QCOMPARE(g->pen().style(), Qt::DotLine);
    QCOMPARE(g->valueAxis(),
             plots.graph(Quantity::Angle, Controller::Lqr, Plant::Nonlinear)->valueAxis());
    verifyHeldSamples(g, *measured->response(Controller::Lqr, Plant::Nonlinear).result.value,
                      measured->input.period);
    QVERIFY(legendHas(plots.legend(), "measured θ"));
    QVERIFY(!plots.measuredGraph(Controller::Deadbeat, Plant::Nonlinear)->visible());
    QVERIFY(!plots.measuredGraph(Controller::Lqr, Plant::Linear)->visible()); // plant not shown
    plots.hoverAt(Quantity::Angle, 1.0);
    QVERIFY2(plots.hoverText().contains("(θm "), qPrintable(plots.hoverText()));
    // Hidden with its response, legend entry and all.
    plots.setControllerVisible(Controller::Lqr, false);
    QVERIFY(!g->visible());
    QCOMPARE(g->dataCount(), 0);
    QVERIFY(!legendHas(plots.legend(), "measured"));
}

void TestRealArmTab::measuredAngleOfAnEncoder() {
    MainWindow w;
    w.resize(1400, 900);
    w.show();
    ResponsePlots* plots = w.plots();
    w.parameters()->control("sensor.encoderCounts")->spinBox()->setValue(64);
    QTRY_VERIFY(!w.evaluator()->isBusy());
    QCOMPARE(w.evaluator()->evaluation().input.sensor.encoderCounts, 64);
    const Evaluation& e = w.evaluator()->evaluation();
    int drawn = 0;
    for (Controller c : {Controller::Deadbeat, Controller::Lqr}) { // the shown controllers
        const SimulationResult& s = *e.response(c, Plant::Nonlinear).result.value;
        QVERIFY(!s.measuredAngle.empty());
        const QCPGraph* g = plots->measuredGraph(c, Plant::Nonlinear);
        QVERIFY(g->visible());
        verifyHeldSamples(g, s, e.input.period);
        ++drawn;
    }
    QCOMPARE(drawn, 2);
    QVERIFY(legendHas(plots->legend(), "measured θ"));
    // Eight responses' values with θm in the read-out: the plots (and so the window) keep
    // their width.
    w.plantChoice()->setCurrentIndex(static_cast<int>(PlantMode::Both));
    w.controllerToggle(Controller::LqrFinite)->setChecked(true);
    const int width = plots->minimumSizeHint().width();
    QApplication::processEvents();
    const int height = plots->plot()->height();
    plots->hoverAt(Quantity::Angle, 1.0);
    QCOMPARE(plots->hoverText().count(QStringLiteral("(θm ")), 8);
    QCOMPARE(plots->minimumSizeHint().width(), width);
    QApplication::processEvents();
    QCOMPARE(plots->plot()->height(), height);
    w.plantChoice()->setCurrentIndex(static_cast<int>(PlantMode::Nonlinear));
    w.controllerToggle(Controller::LqrFinite)->setChecked(false);
    // At an export's width too.
    plots->resample(4000);
    QVERIFY(plots->measuredGraph(Controller::Lqr, Plant::Nonlinear)->dataCount() > 0);
    plots->resample(0);
    // And in the paper's figure.
    auto countMeasured = [](const QCustomPlot& figure) {
        int n = 0;
        for (int i = 0; i < figure.graphCount(); ++i) {
            const QCPGraph* g = figure.graph(i);
            n += g->lineStyle() == QCPGraph::lsStepLeft && g->dataCount() > 0 && allFinite(g);
        }
        return n;
    };
    auto paper = buildPaperFigure(e, e, PlantMode::Nonlinear);
    QVERIFY(countMeasured(*paper) >= 4); // time-optimal and LQR, in both columns
    int legends = 0; // the figure's, which names the measured angle's dotted line too
    for (QCPLayoutElement* element : paper->plotLayout()->elements(true)) {
        if (auto* legend = qobject_cast<QCPLegend*>(element)) {
            QVERIFY(legendHas(legend, "measured θ"));
            ++legends;
        }
    }
    QCOMPARE(legends, 1);

    // The ideal sensor again: nothing measured, nothing drawn.
    w.parameters()->control("sensor.encoderCounts")->spinBox()->setValue(0);
    QTRY_VERIFY(!w.evaluator()->isBusy());
    const Evaluation& ideal = w.evaluator()->evaluation();
    QVERIFY(ideal.input.sensor.ideal());
    for (Controller c : kControllers) {
        for (Plant p : kPlants) {
            QVERIFY(!plots->measuredGraph(c, p)->visible());
            QCOMPARE(plots->measuredGraph(c, p)->dataCount(), 0);
        }
    }
    QVERIFY(!legendHas(plots->legend(), "measured"));
    QCOMPARE(countMeasured(*buildPaperFigure(ideal, ideal, PlantMode::Nonlinear)), 0);
}

QTEST_MAIN(TestRealArmTab)
#include "test_real_arm_tab.moc"
