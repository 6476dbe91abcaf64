// The window's face of the controllers beyond the paper (docs/method.md section 9), under the
// offscreen platform: each switch of the Controllers page adds its controller's toolbar toggle,
// its curves on both plants and its column in the gain table (with the gains of core's design),
// and takes them away again when it is turned off; the page, the toolbar and the table still
// fit 1280 x 720; the hidden curves are kept in the settings.

#include "compare.h"
#include "plot_checks.h"

#include "colors.h"
#include "design.h"
#include "document.h"
#include "evaluator.h"
#include "format.h"
#include "gains_model.h"
#include "gains_panel.h"
#include "main_window.h"
#include "parameter_panel.h"
#include "response_plots.h"

#include <qcustomplot.h>

#include <QAction>
#include <QCheckBox>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QTabBar>
#include <QTabWidget>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <QToolBar>

#include <cmath>
#include <vector>

using namespace armtune;
using namespace armtune::ui;
using armtune::test::allFinite;
using armtune::test::legendHas;

namespace {

/// A switch of the Controllers page and the controllers it turns on.
struct Switch {
    const char* key;
    std::vector<Controller> controllers;
};

const Switch kSwitches[] = {
    {"controllers.compensateDelay", {Controller::DeadbeatDelay, Controller::LqrDelay}},
    {"controllers.lqi", {Controller::Lqi}},
    {"controllers.scheduled", {Controller::Scheduled}},
};

/// The paper's example with one sample of computation delay (tau = T = 0.1 s), so that the
/// delay-compensated laws carry one delayed torque (p = 1), and a move from 0 to 0.5 rad.
DesignInput delayedPaper() {
    DesignInput in = presetInput(Preset::Paper);
    in.sensor.delay = 0.1;
    return in;
}

/// The column of `c` as the window shows it: visible, and every row's text.
bool columnShown(const MainWindow& w, Controller c) {
    return !w.gains()->table()->isColumnHidden(GainsModel::column(c));
}

/// The K of `c` in core's design of `in` (its K1, K2, then the gains on the extra states).
std::vector<double> coreGains(const DesignInput& in, Controller c) {
    const Design d = computeDesign(in);
    const Outcome<AugmentedDesign>* a = c == Controller::DeadbeatDelay ? &d.deadbeatDelay
                                        : c == Controller::LqrDelay    ? &d.lqrDelay
                                        : c == Controller::Lqi         ? &d.lqi
                                                                       : nullptr;
    if (a) {
        if (!a->ok()) {
            return {};
        }
        return std::vector<double>(a->value->K.data(), a->value->K.data() + a->value->K.size());
    }
    if (!d.scheduled.ok()) {
        return {};
    }
    const Eigen::RowVector2d& K = d.scheduled.value->gains.back(); // at the setpoint
    return {K(0), K(1)};
}

/// The legend names `c`: by its name, or with more than four controllers shown by its short
/// name.
bool inLegend(const MainWindow& w, Controller c) {
    return legendHas(w.plots()->legend(), controllerName(c)) ||
           legendHas(w.plots()->legend(), controllerShortName(c));
}

/// Everything of `c` is gone from the window: toggle, curves, column.
void verifyHidden(const MainWindow& w, Controller c) {
    QTRY_VERIFY2(!w.controllerToggle(c)->isVisible(), qPrintable(controllerName(c)));
    QVERIFY(!columnShown(w, c));
    for (Plant p : kPlants) {
        QVERIFY(!w.plots()->graph(Quantity::Angle, c, p)->visible());
        QCOMPARE(w.plots()->graph(Quantity::Angle, c, p)->dataCount(), 0);
    }
    QVERIFY(!inLegend(w, c));
    QVERIFY(!w.gains()->tableText().contains(
        w.gains()->model()->headerData(GainsModel::column(c), Qt::Horizontal).toString()));
}

} // namespace

class TestControllersWindow : public QObject {
    Q_OBJECT
private slots:
    void pageHoldsTheControllerFields();
    void eachSwitchShowsItsController();
    void gainsAreCoresDesign();
    void scheduledEqualsTheLqrAtTheSetpoint();
    void everythingOnFits();
    void hiddenCurvesAreKept();
};

void TestControllersWindow::pageHoldsTheControllerFields() {
    MainWindow w;
    QTabWidget* tabs = w.parameters()->pages();
    QCOMPARE(tabs->count(), 3);
    QCOMPARE(tabs->tabText(2), QStringLiteral("Controllers"));
    int fields = 0;
    for (const FieldSpec& f : designFields()) {
        if (f.page != FieldSpec::Page::Controllers) {
            continue;
        }
        ++fields;
        QVERIFY2(tabs->widget(2)->findChild<QWidget*>(QString::fromLatin1(f.key)), f.key);
    }
    QCOMPARE(fields, 7); // 4 switches; qi, anti-windup, schedule points
    // A value is greyed while its switch is off.
    QVERIFY(!w.parameters()->control("controllers.qi")->isEditable());
    w.parameters()->check("controllers.lqi")->click();
    QVERIFY(w.document()->input().controllers.lqi);
    QVERIFY(w.parameters()->control("controllers.qi")->isEditable());
}

void TestControllersWindow::eachSwitchShowsItsController() {
    MainWindow w;
    w.resize(1280, 720);
    w.setDesign(delayedPaper());
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    for (const Switch& s : kSwitches) {
        for (Controller c : s.controllers) {
            verifyHidden(w, c);
        }
        QCheckBox* on = w.parameters()->check(s.key);
        QVERIFY2(on && !on->isChecked(), s.key);
        on->click(); // through the panel's control, as the user does
        for (Controller c : s.controllers) {
            const QString name = controllerName(c);
            QCheckBox* toggle = w.controllerToggle(c);
            // (The toolbar lays its widgets out on its next event.)
            QTRY_VERIFY2(toggle->isVisible() && toggle->isChecked(), qPrintable(name));
            QVERIFY(columnShown(w, c));
            QVERIFY(w.gains()->error(c).isEmpty());
            // Its curves on the plant shown, finite, in its colour and in the legend.
            for (Quantity q : {Quantity::Angle, Quantity::Velocity, Quantity::Torque}) {
                const QCPGraph* g = w.plots()->graph(q, c, Plant::Nonlinear);
                // (A held torque is thinned to what the axis resolves: with one sample of
                // delay the uncompensated deadbeat's grows to 23 N m, and flattens the others.)
                const int least = q == Quantity::Torque ? 1 : 10;
                QVERIFY2(g->visible() && g->dataCount() > least,
                         qPrintable(name + QStringLiteral(" %1").arg(g->dataCount())));
                QVERIFY(allFinite(g));
                QCOMPARE(g->pen().color(), controllerColor(c));
            }
            QVERIFY(!w.plots()->graph(Quantity::Angle, c, Plant::Linear)->visible());
            QVERIFY(inLegend(w, c));
            // And on the linear model when both plants are shown.
            w.plantChoice()->setCurrentIndex(static_cast<int>(PlantMode::Both));
            QVERIFY(w.plots()->graph(Quantity::Angle, c, Plant::Linear)->dataCount() > 10);
            w.plantChoice()->setCurrentIndex(static_cast<int>(PlantMode::Nonlinear));
            // Its toggle hides its curves and its column, and shows them again.
            toggle->click();
            QVERIFY(!w.plots()->graph(Quantity::Angle, c, Plant::Nonlinear)->visible());
            QVERIFY(!columnShown(w, c));
            QVERIFY(!inLegend(w, c));
            toggle->click();
            QVERIFY(w.plots()->graph(Quantity::Angle, c, Plant::Nonlinear)->dataCount() > 10);
            QVERIFY(columnShown(w, c));
            // Its metrics on the nonlinear arm: the peak torque and the cost, numbers.
            for (const char* row : {"peak |u|", "cost J"}) {
                bool number = false;
                w.gains()->cell(row, c).toDouble(&number);
                QVERIFY2(number, qPrintable(name + ": " + w.gains()->cell(row, c)));
            }
            // Copy the gain table has its column.
            QVERIFY(w.gains()->tableText().contains(
                w.gains()->model()->headerData(GainsModel::column(c), Qt::Horizontal).toString()));
        }
        on->click(); // off again: all of it goes
        for (Controller c : s.controllers) {
            verifyHidden(w, c);
        }
    }
    // The paper's own were there throughout, and the extra gains' row is gone with the last.
    QVERIFY(w.controllerToggle(Controller::Lqr)->isVisible());
    QVERIFY(w.gains()->table()->isRowHidden(GainsModel::row("extra gains")));
}

void TestControllersWindow::gainsAreCoresDesign() {
    MainWindow w;
    DesignInput in = delayedPaper();
    in.controllers.compensateDelay = true;
    in.controllers.lqi = true;
    w.setDesign(in);
    const GainsPanel* g = w.gains();
    QVERIFY(!g->table()->isRowHidden(GainsModel::row("extra gains")));
    for (Controller c : {Controller::DeadbeatDelay, Controller::LqrDelay, Controller::Lqi}) {
        const std::vector<double> K = coreGains(in, c);
        QCOMPARE(K.size(), std::size_t{3}); // theta, omega and one more state
        QCOMPARE(g->cell("K1", c), formatValue(K[0]));
        QCOMPARE(g->cell("K2", c), formatValue(K[1]));
        const QString extra = g->cell("extra gains", c);
        QCOMPARE(extra, (c == Controller::Lqi ? QStringLiteral("Ki ") : QStringLiteral("Ku ")) +
                            formatValue(K[2], 6));
        // Three poles: the spectral radius and their count, every pole in the tip.
        QCOMPARE(g->cell("pole 2", c), QStringLiteral("3 poles"));
        const QString radius = g->cell("pole 1", c);
        QVERIFY2(radius.startsWith(QStringLiteral("|z| ≤ ")), qPrintable(radius));
        const double rho = radius.mid(6).toDouble();
        QVERIFY2(rho >= 0.0 && rho < 1.0, qPrintable(radius)); // a stable loop
    }
    // The compensated deadbeat puts its three poles at 0 and reaches the setpoint at rest in
    // 2 + ceil(tau / T) = 3 samples (docs/method.md section 9; the statement).
    QCOMPARE(g->cell("pole 1", Controller::DeadbeatDelay), QStringLiteral("|z| ≤ 0"));
    QCOMPARE(g->cell("diagnostic", Controller::DeadbeatDelay),
             QStringLiteral("at rest in 3 samples"));
    // The LQI's integral removes the steady error the LQR keeps on the nonlinear arm under the
    // paper's disturbances (its settled error reads 0 to its accuracy, or is smaller).
    const double lqr = std::abs(g->cell("steady-state error", Controller::Lqr).toDouble());
    const double lqi = std::abs(g->cell("steady-state error", Controller::Lqi).toDouble());
    QVERIFY2(lqi <= lqr, qPrintable(QStringLiteral("%1 %2").arg(lqi).arg(lqr)));
    // The uncompensated laws keep their columns beside them.
    QVERIFY(columnShown(w, Controller::Deadbeat) && columnShown(w, Controller::Lqr));
}

void TestControllersWindow::scheduledEqualsTheLqrAtTheSetpoint() {
    // Linearized at the setpoint (the paper's), the schedule's last point is the LQR's own
    // design: its gains at the setpoint are the LQR column's, digit for digit.
    MainWindow w;
    DesignInput in = presetInput(Preset::Paper);
    in.controllers.scheduled = true;
    w.setDesign(in);
    const GainsPanel* g = w.gains();
    for (const char* row : {"K1", "K2", "feed-forward", "pole 1", "pole 2"}) {
        QCOMPARE(g->cell(row, Controller::Scheduled), g->cell(row, Controller::Lqr));
    }
    QCOMPARE(g->cell("K1", Controller::Scheduled),
             formatValue(coreGains(in, Controller::Scheduled)[0]));
    // The tip lists every point of the schedule, from theta(0) = 0 to theta_r = 0.5 rad.
    const GainsModel* m = g->model();
    const QString tip =
        m->data(m->index(GainsModel::row("K1"), GainsModel::column(Controller::Scheduled)),
                Qt::ToolTipRole)
            .toString();
    QCOMPARE(tip.count(QStringLiteral("θ0 ")), in.controllers.schedulePoints);
    QVERIFY2(tip.contains(QStringLiteral("θ0 0 rad")) && tip.contains(QStringLiteral("θ0 0.5 rad")),
             qPrintable(tip));
    QCOMPARE(g->cell("extra gains", Controller::Scheduled), QStringLiteral("–"));
    QVERIFY(g->table()->isRowHidden(GainsModel::row("extra gains"))); // no law has any
}

void TestControllersWindow::everythingOnFits() {
    MainWindow w;
    DesignInput in = delayedPaper();
    in.controllers.compensateDelay = in.controllers.lqi = in.controllers.scheduled = true;
    w.setDesign(in);
    w.resize(1280, 720);
    w.show();
    w.parameters()->showPage(FieldSpec::Page::Controllers);
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY2(w.width() <= 1280, qPrintable(QString::number(w.width())));
    // The page: nothing scrolled sideways.
    auto* page = qobject_cast<QScrollArea*>(w.parameters()->pages()->currentWidget());
    QVERIFY(page);
    QVERIFY(!page->horizontalScrollBar()->isVisible());
    QVERIFY(page->widget()->minimumSizeHint().width() <= page->viewport()->width());
    // The toolbar: every toggle of a controller that is on is on it (not in its overflow menu),
    // inside the window.
    for (Controller c : kControllers) {
        QCheckBox* toggle = w.controllerToggle(c);
        const bool on = !controllerOff(w.evaluator()->evaluation().design, c);
        QCOMPARE(toggle->isVisible(), on);
        if (on) {
            const QRect r(toggle->mapTo(&w, QPoint(0, 0)), toggle->size());
            QVERIFY2(w.rect().contains(r), qPrintable(controllerName(c)));
        }
    }
    // The table: the new columns shown, the table within its dock's width.
    QTableView* table = w.gains()->table();
    for (Controller c : {Controller::DeadbeatDelay, Controller::LqrDelay, Controller::Lqi,
                         Controller::Scheduled}) {
        QVERIFY(columnShown(w, c));
        QVERIFY(table->columnWidth(GainsModel::column(c)) > 0);
    }
    QVERIFY(!columnShown(w, Controller::MinTime)); // not wired in core yet: off
    // Seven controllers shown: the legend and the paper's toggles name them briefly, and every
    // action of the toolbar is on it (none in its overflow menu).
    QVERIFY(legendHas(w.plots()->legend(), QStringLiteral("LQR+τ")));
    QCOMPARE(w.controllerToggle(Controller::Deadbeat)->text(), QStringLiteral("Deadbeat"));
    auto* bar = w.findChild<QToolBar*>("viewToolBar");
    QVERIFY(bar);
    for (QAction* action : bar->actions()) {
        if (action->isVisible() && !action->isSeparator()) {
            QWidget* shown = bar->widgetForAction(action);
            QVERIFY2(shown && shown->isVisible(), qPrintable(action->text()));
        }
    }
    // The Controllers tab is not cut: the three tabs fit the dock without scroll buttons.
    QTabBar* tabs = w.parameters()->pages()->tabBar();
    QVERIFY2(
        tabs->sizeHint().width() <= tabs->width(),
        qPrintable(QStringLiteral("%1 > %2").arg(tabs->sizeHint().width()).arg(tabs->width())));
}

void TestControllersWindow::hiddenCurvesAreKept() {
    QTemporaryDir dir;
    const QString ini = dir.filePath("armtune.ini");
    {
        QSettings settings(ini, QSettings::IniFormat);
        MainWindow w(&settings);
        w.setSaveQuestion([] { return QMessageBox::Discard; });
        DesignInput in = presetInput(Preset::Paper);
        in.controllers.lqi = true;
        w.setDesign(in);
        w.controllerToggle(Controller::Lqi)->click(); // hidden
        QVERIFY(!w.plots()->isControllerVisible(Controller::Lqi));
        QVERIFY(w.close());
    }
    QSettings settings(ini, QSettings::IniFormat);
    QVERIFY(settings.value("view/hiddenCurves").toStringList().contains("lqi"));
    MainWindow w(&settings);
    QVERIFY(!w.controllerToggle(Controller::Lqi)->isChecked());
    QVERIFY(!w.plots()->isControllerVisible(Controller::Lqi));
    QVERIFY(w.controllerToggle(Controller::Scheduled)->isChecked());
}

QTEST_MAIN(TestControllersWindow)
#include "test_controllers_window.moc"
