// Designs side by side: a pinned design stays on the plots, in the gain table and on the Bode
// plot through later edits, undo and redo; restoring it is one undoable step; removing it
// removes every trace of it (graphs, legend entry, columns, Bode loops, exported figures); a
// fifth pin is refused and said so; a rename shows wherever the pin is named.

#include "compare.h"

#include "colors.h"
#include "document.h"
#include "evaluator.h"
#include "figure_export.h"
#include "gains_model.h"
#include "gains_panel.h"
#include "loop_bode.h"
#include "loop_panel.h"
#include "main_window.h"
#include "parameter_control.h"
#include "parameter_panel.h"
#include "pins.h"
#include "pins_panel.h"
#include "response_plots.h"

#include <qcustomplot.h>

#include <QAbstractSpinBox>
#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QHeaderView>
#include <QImage>
#include <QListWidget>
#include <QPushButton>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include <algorithm>
#include <set>

using namespace armtune;
using namespace armtune::ui;

namespace {

QAction* action(const MainWindow& w, const char* name) {
    QAction* a = w.findChild<QAction*>(QString::fromLatin1(name));
    if (!a) {
        qFatal("no action %s", name);
    }
    return a;
}

/// The names of a legend's entries.
QStringList legendNames(const QCPLegend* legend) {
    QStringList names;
    for (int i = 0; i < legend->itemCount(); ++i) {
        if (auto* item = qobject_cast<QCPPlottableLegendItem*>(legend->item(i))) {
            names << item->plottable()->name();
        }
    }
    return names;
}

/// How many points of `g` are not points of the trace (t, y): decimation keeps points of the
/// trace, so a graph drawn from it has none.
int pointsOffTrace(const QCPGraph* g, const std::vector<double>& t, const std::vector<double>& y) {
    int off = 0;
    for (auto it = g->data()->constBegin(); it != g->data()->constEnd(); ++it) {
        const auto at = std::lower_bound(t.begin(), t.end(), it->key);
        const auto i = static_cast<std::size_t>(at - t.begin());
        bool on = false;
        for (std::size_t k = i; k < t.size() && t[k] == it->key && !on; ++k) {
            on = y[k] == it->value; // a trace may hold one time twice (a jump)
        }
        off += on ? 0 : 1;
    }
    return off;
}

QByteArray readAll(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

/// A window whose export dialogs are answered: the default size, the file `path`.
struct Harness {
    Harness() {
        window.setImageSizeQuestion([](ImageSize&, bool& custom) {
            custom = false;
            return true;
        });
        window.setFileChooser([this](const QString&, const QString&, bool) { return path; });
        window.setErrorSink([this](const QString& m) { errors << m; });
    }
    MainWindow window;
    QString path;
    QStringList errors;
};

} // namespace

class TestPins : public QObject {
    Q_OBJECT
private slots:
    void pinsModel();
    void pinSurvivesEditsAndUndo();
    void restoreIsOneUndoStep();
    void removingAPinRemovesEveryTrace();
    void fifthPinIsRefused();
    void renameShowsInLegendAndTable();
    void pinsFollowTogglesAndPlant();
    void pinsListEditsThePins();
    void viewHoldsThePins();
    void ctrlPPins();
    void windowWithTwoPins();
};

void TestPins::pinsModel() {
    Pins pins;
    const auto e = std::make_shared<const Evaluation>(evaluate(DesignInput{}));
    QCOMPARE(pins.add(nullptr), -1);
    QCOMPARE(pins.count(), 0);
    for (int i = 0; i < Pins::kMaxPins; ++i) {
        QCOMPARE(pins.add(e), i);
    }
    QVERIFY(pins.isFull());
    QCOMPARE(pins.add(e), -1);
    QCOMPARE(pins.count(), Pins::kMaxPins);
    QStringList names;
    std::set<int> used;
    for (const Pin& p : pins.pins()) {
        names << p.name;
        used.insert(p.slot);
    }
    QCOMPARE(names, (QStringList{"A", "B", "C", "D"}));
    QCOMPARE(used.size(), std::size_t(4));
    // A freed slot and letter are the next pin's.
    QVERIFY(pins.remove(1));
    QCOMPARE(pins.add(e), 3);
    QCOMPARE(pins.pins()[3].name, QStringLiteral("B"));
    QCOMPARE(pins.pins()[3].slot, 1);
    // Renames: trimmed, cut, never empty, never another pin's name.
    QVERIFY(pins.rename(0, QStringLiteral("  slow   LQR ")));
    QCOMPARE(pins.pins()[0].name, QStringLiteral("slow LQR"));
    QVERIFY(pins.rename(0, QString(40, QLatin1Char('x'))));
    QCOMPARE(pins.pins()[0].name.size(), Pins::kMaxNameLength);
    QVERIFY(!pins.rename(0, QStringLiteral("   ")));
    QVERIFY(!pins.rename(0, QStringLiteral("C")));
    QVERIFY(!pins.rename(7, QStringLiteral("E")));
    QVERIFY(!pins.remove(-1));
    QCOMPARE(pins.count(), 4);
    pins.clear();
    QCOMPARE(pins.count(), 0);
    // The styles: lighter than the controller's colour, one dash pattern a slot.
    QVERIFY(pinnedColor(Controller::Lqr).lightness() >
            controllerColor(Controller::Lqr).lightness());
    QVERIFY(pinnedPen(Controller::Lqr, 0).dashPattern() !=
            pinnedPen(Controller::Lqr, 1).dashPattern());
}

void TestPins::pinSurvivesEditsAndUndo() {
    MainWindow w;
    QUndoStack* undo = w.document()->undoStack();
    const int steps = undo->count();
    action(w, "pinDesign")->trigger();
    QCOMPARE(w.pins()->count(), 1);
    QCOMPARE(undo->count(), steps); // not a step of the design
    QVERIFY(w.statusText().contains(QStringLiteral("“A”")));
    const Pin pin = w.pins()->pins()[0];
    // docs/method.md section 4: the paper's LQR, pinned.
    QCOMPARE(w.gains()->pinnedCell(0, "K1", Controller::Lqr), QStringLiteral("-0.07196384809"));
    QCOMPARE(w.gains()->pinnedCell(0, "K1", Controller::Deadbeat), QStringLiteral("0.1853829893"));
    const SimulationResult paper = *pin.evaluation->response(Controller::Lqr, Plant::Nonlinear)
                                        .result.value; // a copy: the trace at pin time
    const QCPGraph* pinned =
        w.plots()->pinnedGraph(0, Quantity::Angle, Controller::Lqr, Plant::Nonlinear);
    const QCPGraph* current = w.plots()->graph(Quantity::Angle, Controller::Lqr, Plant::Nonlinear);
    QVERIFY(pinned->visible());
    QVERIFY(pinned->data()->size() > 10);
    QCOMPARE(pointsOffTrace(pinned, paper.fineTime, paper.fineAngle), 0);
    QCOMPARE(pinned->pen().color(), pinnedColor(Controller::Lqr));

    // An edit: the current LQR changes, the pinned one does not.
    w.document()->setField("r", 0.05, false);
    QVERIFY(w.gains()->cell("K1", Controller::Lqr) != QStringLiteral("-0.07196384809"));
    QCOMPARE(w.gains()->pinnedCell(0, "K1", Controller::Lqr), QStringLiteral("-0.07196384809"));
    QVERIFY(pointsOffTrace(current, paper.fineTime, paper.fineAngle) > 0);
    QVERIFY(pinned->data()->size() > 10);
    QCOMPARE(pointsOffTrace(pinned, paper.fineTime, paper.fineAngle), 0);
    const QString editedK1 = w.gains()->cell("K1", Controller::Lqr);

    // Undo and redo move the design; the pin stays as it is.
    undo->undo();
    QVERIFY(w.document()->input() == presetInput(Preset::Paper));
    QCOMPARE(w.gains()->cell("K1", Controller::Lqr), QStringLiteral("-0.07196384809"));
    undo->redo();
    QCOMPARE(w.gains()->cell("K1", Controller::Lqr), editedK1);
    QCOMPARE(w.pins()->count(), 1);
    QCOMPARE(w.pins()->pins()[0].id, pin.id);
    QVERIFY(w.pins()->pins()[0].evaluation == pin.evaluation);
    QVERIFY(w.pins()->pins()[0].input() == presetInput(Preset::Paper));
    QCOMPARE(w.gains()->pinnedCell(0, "K1", Controller::Lqr), QStringLiteral("-0.07196384809"));
    QCOMPARE(pointsOffTrace(pinned, paper.fineTime, paper.fineAngle), 0);
    // The pinned arrays were never computed into (the evaluator reuses only what nobody holds).
    const SimulationResult& now =
        *pin.evaluation->response(Controller::Lqr, Plant::Nonlinear).result.value;
    QVERIFY(now.fineAngle == paper.fineAngle);
    // A new design leaves the pins too.
    w.document()->newDesign();
    QCOMPARE(w.pins()->count(), 1);
}

void TestPins::restoreIsOneUndoStep() {
    MainWindow w;
    QUndoStack* undo = w.document()->undoStack();
    QVERIFY(w.pinDesign());
    w.document()->setField("r", 0.05, false);
    w.document()->setField("q1", 3.0, false);
    const DesignInput edited = w.document()->input();
    const int steps = undo->count();
    w.pinsPanel()->setCurrentPin(0);
    w.pinsPanel()->restoreButton()->click();
    QVERIFY(w.document()->input() == presetInput(Preset::Paper));
    QCOMPARE(undo->count(), steps + 1);
    QVERIFY2(undo->undoText().contains(QStringLiteral("pin “A”")), qPrintable(undo->undoText()));
    QCOMPARE(w.gains()->cell("K1", Controller::Lqr), QStringLiteral("-0.07196384809"));
    // Restoring what is the design already is no step.
    w.restorePin(0);
    QCOMPARE(undo->count(), steps + 1);
    undo->undo();
    QVERIFY(w.document()->input() == edited);
    QCOMPARE(w.pins()->count(), 1);
    undo->redo();
    QVERIFY(w.document()->input() == presetInput(Preset::Paper));
    w.restorePin(5); // out of range: nothing
    QCOMPARE(undo->count(), steps + 1);
}

void TestPins::removingAPinRemovesEveryTrace() {
    QTemporaryDir dir;
    Harness h;
    MainWindow& w = h.window;
    QCustomPlot* plot = w.plots()->plot();
    QCustomPlot* bode = w.loop()->bodePlot();
    const int graphs = plot->graphCount();
    const int legend = static_cast<int>(legendNames(w.plots()->legend()).size());
    const int columns = w.gains()->model()->columnCount();
    const int bodeGraphs = bode->graphCount();
    QVERIFY(w.pinDesign());
    w.document()->setField("r", 0.05, false);
    QVERIFY(w.pinDesign());
    w.document()->setField("r", 20.0, false);
    // Each pin: three quantities of every response and a legend line; a block of columns; two
    // loops of two curves on the Bode plot.
    const int perPin = 3 * static_cast<int>(kControllers.size() * kPlants.size()) + 1;
    QCOMPARE(plot->graphCount(), graphs + 2 * perPin);
    QCOMPARE(legendNames(w.plots()->legend()).size(), legend + 2);
    QVERIFY(legendNames(w.plots()->legend()).contains(QStringLiteral("A (pinned)")));
    QVERIFY(legendNames(w.plots()->legend()).contains(QStringLiteral("B (pinned)")));
    QCOMPARE(w.gains()->model()->columnCount(), columns + 2 * GainsModel::kColumnCount);
    QCOMPARE(bode->graphCount(), bodeGraphs + 2 * 2 * LoopBode::kLoops);
    QCOMPARE(w.loop()->pinsLine(), QStringLiteral("Pinned, lighter: A dashed · B dotted"));
    // The hover read-out: the pins' values after the current design's, one entry a pin.
    w.plots()->hoverAt(Quantity::Angle, 1.0);
    const QString hover = w.plots()->hoverText();
    const QString valueB = ResponsePlots::hoverValue(
        Quantity::Angle,
        *w.pins()->pins()[1].evaluation->response(Controller::Lqr, Plant::Nonlinear).result.value,
        0.1, 1.0);
    QVERIFY2(hover.contains(QStringLiteral(" · A: Uncontrolled ")), qPrintable(hover));
    QVERIFY2(hover.contains(QStringLiteral(", LQR ") + valueB), qPrintable(hover));
    QVERIFY(
        valueB !=
        ResponsePlots::hoverValue(
            Quantity::Angle,
            *w.evaluator()->evaluation().response(Controller::Lqr, Plant::Nonlinear).result.value,
            0.1, 1.0));
    // The three LQRs differ in the table: the pins' and the current one.
    const QString kA = w.gains()->pinnedCell(0, "K1", Controller::Lqr);
    const QString kB = w.gains()->pinnedCell(1, "K1", Controller::Lqr);
    QCOMPARE(kA, QStringLiteral("-0.07196384809"));
    QVERIFY(kB != kA && kB != w.gains()->cell("K1", Controller::Lqr));
    // Side by side: each controller's column, then the pins' (in the view and in Copy).
    const QHeaderView* header = w.gains()->table()->horizontalHeader();
    const int lqr = header->visualIndex(GainsModel::column(Controller::Lqr));
    QCOMPARE(header->visualIndex(GainsModel::pinnedColumn(0, Controller::Lqr)), lqr + 1);
    QCOMPARE(header->visualIndex(GainsModel::pinnedColumn(1, Controller::Lqr)), lqr + 2);
    const QString head = w.gains()->tableText().section(QLatin1Char('\n'), 0, 0);
    QVERIFY2(head.contains(QStringLiteral("\tLQR\tA: LQR\tB: LQR\t")), qPrintable(head));
    QVERIFY(w.gains()->tableText().section(QLatin1Char('\n'), 1, 1).contains(kA));
    // Both pins are in the exported plot and the paper's figure.
    h.path = dir.filePath("plot.svg");
    action(w, "exportPlot")->trigger();
    QVERIFY2(h.errors.isEmpty(), qPrintable(h.errors.join('\n')));
    QVERIFY(readAll(h.path).contains("A (pinned)"));
    QVERIFY(readAll(h.path).contains("B (pinned)"));
    h.path = dir.filePath("figure.svg");
    action(w, "exportPaperFigure")->trigger();
    QVERIFY(readAll(h.path).contains("A (pinned)"));
    QVERIFY(readAll(h.path).contains("B (pinned)"));

    // Remove A from the list: every trace of it goes, B stays.
    w.pinsPanel()->setCurrentPin(0);
    w.pinsPanel()->removeButton()->click();
    QCOMPARE(w.pins()->count(), 1);
    QCOMPARE(w.pins()->pins()[0].name, QStringLiteral("B"));
    QCOMPARE(plot->graphCount(), graphs + perPin);
    QCOMPARE(w.plots()->pinCount(), 1);
    QCOMPARE(legendNames(w.plots()->legend()).size(), legend + 1);
    QVERIFY(!legendNames(w.plots()->legend()).contains(QStringLiteral("A (pinned)")));
    QVERIFY(legendNames(w.plots()->legend()).contains(QStringLiteral("B (pinned)")));
    QCOMPARE(w.gains()->model()->columnCount(), columns + GainsModel::kColumnCount);
    QCOMPARE(w.gains()->pinnedCell(0, "K1", Controller::Lqr), kB);
    QCOMPARE(w.gains()
                 ->model()
                 ->headerData(GainsModel::pinnedColumn(0, Controller::Lqr), Qt::Horizontal)
                 .toString(),
             QStringLiteral("B: LQR"));
    QVERIFY(!w.gains()->tableText().contains(QStringLiteral("A: ")));
    QCOMPARE(bode->graphCount(), bodeGraphs + 2 * LoopBode::kLoops);
    QCOMPARE(w.loop()->pinsLine(), QStringLiteral("Pinned, lighter: B dotted"));
    w.plots()->hoverAt(Quantity::Angle, 1.0);
    QVERIFY(!w.plots()->hoverText().contains(QStringLiteral("A: ")));
    action(w, "exportPlot")->trigger();
    QVERIFY(!readAll(h.path).contains("A (pinned)"));
    QVERIFY(readAll(h.path).contains("B (pinned)"));
    h.path = dir.filePath("figure2.svg");
    action(w, "exportPaperFigure")->trigger();
    QVERIFY(!readAll(h.path).contains("A (pinned)"));
    QVERIFY(readAll(h.path).contains("B (pinned)"));
    // The last one: back to the window without pins, the line under the plots hidden.
    w.pins()->remove(0);
    QCOMPARE(plot->graphCount(), graphs);
    QCOMPARE(legendNames(w.plots()->legend()).size(), legend);
    QCOMPARE(w.gains()->model()->columnCount(), columns);
    QCOMPARE(bode->graphCount(), bodeGraphs);
    QVERIFY(w.loop()->pinsLine().isEmpty());
    QVERIFY(w.pinsPanel()->isHidden());
}

void TestPins::fifthPinIsRefused() {
    MainWindow w;
    for (int i = 0; i < Pins::kMaxPins; ++i) {
        w.document()->setField("r", 0.1 * (i + 1), false);
        QVERIFY(w.pinDesign());
    }
    const int graphs = w.plots()->plot()->graphCount();
    action(w, "pinDesign")->trigger();
    QCOMPARE(w.pins()->count(), Pins::kMaxPins);
    QVERIFY2(w.statusText().startsWith(QStringLiteral("Not pinned: 4 designs are pinned already")),
             qPrintable(w.statusText()));
    QVERIFY(!w.pinDesign());
    QCOMPARE(w.plots()->plot()->graphCount(), graphs);
    // Four pins in the table, each its own R: K1 of their LQRs all differ.
    std::set<QString> gains;
    for (int i = 0; i < Pins::kMaxPins; ++i) {
        gains.insert(w.gains()->pinnedCell(i, "K1", Controller::Lqr));
    }
    QCOMPARE(gains.size(), std::size_t(Pins::kMaxPins));
    // One removed, one more can be pinned.
    w.pins()->remove(2);
    QVERIFY(w.pinDesign());
    QCOMPARE(w.pins()->pins()[3].name, QStringLiteral("C"));
}

void TestPins::renameShowsInLegendAndTable() {
    MainWindow w;
    QVERIFY(w.pinDesign());
    w.document()->setField("r", 0.05, false);
    QVERIFY(w.pinDesign());
    QVERIFY(w.pins()->rename(0, QStringLiteral("R = 1")));
    QVERIFY(legendNames(w.plots()->legend()).contains(QStringLiteral("R = 1 (pinned)")));
    QVERIFY(!legendNames(w.plots()->legend()).contains(QStringLiteral("A (pinned)")));
    const GainsModel* model = w.gains()->model();
    QCOMPARE(
        model->headerData(GainsModel::pinnedColumn(0, Controller::Lqr), Qt::Horizontal).toString(),
        QStringLiteral("R = 1: LQR"));
    QCOMPARE(model->headerData(GainsModel::pinnedColumn(1, Controller::Deadbeat), Qt::Horizontal)
                 .toString(),
             QStringLiteral("B: Time-optimal"));
    QVERIFY(model
                ->headerData(GainsModel::pinnedColumn(0, Controller::Lqr), Qt::Horizontal,
                             Qt::ToolTipRole)
                .toString()
                .contains(QStringLiteral("R = 1")));
    QCOMPARE(w.loop()->pinsLine(), QStringLiteral("Pinned, lighter: R = 1 dashed · B dotted"));
    QCOMPARE(w.pinsPanel()->list()->item(0)->text(), QStringLiteral("R = 1"));
    // The rename kept the cells (the table was not computed again from another design).
    QCOMPARE(w.gains()->pinnedCell(0, "K1", Controller::Lqr), QStringLiteral("-0.07196384809"));
}

void TestPins::pinsFollowTogglesAndPlant() {
    MainWindow w;
    QVERIFY(w.pinDesign());
    ResponsePlots* plots = w.plots();
    auto pinned = [plots](Controller c, Plant p) {
        return plots->pinnedGraph(0, Quantity::Torque, c, p);
    };
    QVERIFY(pinned(Controller::Lqr, Plant::Nonlinear)->visible());
    QVERIFY(!pinned(Controller::Lqr, Plant::Linear)->visible());
    QVERIFY(!pinned(Controller::LqrFinite, Plant::Nonlinear)->visible()); // hidden at first
    QVERIFY(w.gains()->isPinnedColumnShown(0, Controller::Lqr));
    QVERIFY(!w.gains()->isPinnedColumnShown(0, Controller::LqrFinite));
    QVERIFY(!w.gains()->isPinnedColumnShown(0, Controller::Lqi)); // off in the pinned design
    QVERIFY(w.loop()->pinnedMagnitudeGraph(0, Controller::Lqr)->visible());
    QVERIFY(w.loop()->pinnedMagnitudeGraph(0, Controller::Lqr)->data()->size() > 100);
    // The LQR's toggle hides its pinned curves, column and loop too.
    w.controllerToggle(Controller::Lqr)->setChecked(false);
    QVERIFY(!w.loop()->pinnedMagnitudeGraph(0, Controller::Lqr)->visible());
    QVERIFY(w.loop()->pinnedMagnitudeGraph(0, Controller::Deadbeat)->visible());
    QVERIFY(!pinned(Controller::Lqr, Plant::Nonlinear)->visible());
    QVERIFY(pinned(Controller::Lqr, Plant::Nonlinear)->data()->isEmpty());
    QVERIFY(!w.gains()->isPinnedColumnShown(0, Controller::Lqr));
    QVERIFY(w.gains()->isPinnedColumnShown(0, Controller::Deadbeat));
    w.controllerToggle(Controller::Lqr)->setChecked(true);
    QVERIFY(pinned(Controller::Lqr, Plant::Nonlinear)->visible());
    QVERIFY(!pinned(Controller::Lqr, Plant::Nonlinear)->data()->isEmpty());
    // Both plants: the pin's linear model too, thinner.
    w.plantChoice()->setCurrentIndex(2);
    QVERIFY(pinned(Controller::Lqr, Plant::Linear)->visible());
    QVERIFY(pinned(Controller::Lqr, Plant::Linear)->pen().widthF() <
            pinned(Controller::Lqr, Plant::Nonlinear)->pen().widthF());
    // The pinned metrics follow the plant chosen (the linear model's with index 0): the cost
    // of the paper's LQR differs on the two plants.
    const QString nonlinear = w.gains()->pinnedCell(0, "cost J", Controller::Lqr);
    w.plantChoice()->setCurrentIndex(0);
    const QString linear = w.gains()->pinnedCell(0, "cost J", Controller::Lqr);
    QVERIFY(!linear.isEmpty() && !nonlinear.isEmpty());
    QVERIFY2(linear != nonlinear, qPrintable(linear));
    QCOMPARE(linear, w.gains()->cell("cost J", Controller::Lqr)); // the same design as now
}

void TestPins::pinsListEditsThePins() {
    MainWindow w;
    QVERIFY(w.pinsPanel()->isHidden());
    QVERIFY(w.pinDesign());
    w.document()->setField("r", 0.05, false);
    QVERIFY(w.pinDesign());
    QListWidget* list = w.pinsPanel()->list();
    QCOMPARE(list->count(), 2);
    QVERIFY(!w.pinsPanel()->isHidden());
    QCOMPARE(w.pinsPanel()->currentPin(), 1); // the new pin is selected
    // A rename typed into the list (what a double click or F2 opens).
    list->item(0)->setText(QStringLiteral("paper"));
    QCOMPARE(w.pins()->pins()[0].name, QStringLiteral("paper"));
    QVERIFY(legendNames(w.plots()->legend()).contains(QStringLiteral("paper (pinned)")));
    // Another pin's name is refused, said so, and the item shows the name kept.
    list->item(1)->setText(QStringLiteral("paper"));
    QCOMPARE(w.pins()->pins()[1].name, QStringLiteral("B"));
    QCOMPARE(list->item(1)->text(), QStringLiteral("B"));
    QVERIFY2(w.statusText().contains(QStringLiteral("Another pin is named “paper”")),
             qPrintable(w.statusText()));
    // Delete on the list removes the pin selected.
    w.pinsPanel()->setCurrentPin(0);
    QTest::keyClick(list, Qt::Key_Delete);
    QCOMPARE(w.pins()->count(), 1);
    QCOMPARE(w.pins()->pins()[0].name, QStringLiteral("B"));
    QCOMPARE(list->count(), 1);
    QCOMPARE(list->item(0)->text(), QStringLiteral("B"));
}

void TestPins::viewHoldsThePins() {
    // A pin of a higher setpoint keeps the θ axis up to its curves after the setpoint is
    // lowered; once removed, the view fits the current design alone.
    MainWindow w;
    w.document()->setField("setpoint", 1.2, false);
    QVERIFY(w.pinDesign());
    double pinnedTop = -INFINITY;
    for (Controller c : {Controller::Deadbeat, Controller::Lqr}) {
        for (const double v : w.pins()
                                  ->pins()[0]
                                  .evaluation->response(c, Plant::Nonlinear)
                                  .result.value->fineAngle) {
            pinnedTop = std::max(pinnedTop, v);
        }
    }
    QVERIFY(pinnedTop > 1.2);
    w.document()->setField("setpoint", 0.2, false);
    w.controllerToggle(Controller::None)->setChecked(false); // its swing would range the axis
    const QCPAxis* theta = w.plots()->axisRect(Quantity::Angle)->axis(QCPAxis::atLeft);
    QVERIFY2(theta->range().upper >= pinnedTop, qPrintable(QString::number(theta->range().upper)));
    w.pins()->remove(0);
    QVERIFY2(theta->range().upper < 0.5 * pinnedTop,
             qPrintable(QString::number(theta->range().upper)));
}

void TestPins::ctrlPPins() {
    MainWindow w;
    QVERIFY(w.shortcutsText().contains(QStringLiteral("Pin the design")));
    QVERIFY(w.shortcutsText().contains(QStringLiteral("Ctrl+P")));
    w.show();
    w.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&w));
    QTest::keyClick(&w, Qt::Key_P, Qt::ControlModifier);
    QCOMPARE(w.pins()->count(), 1);
    // From a spin box with focus too, after what was typed there is committed.
    QAbstractSpinBox* spin = w.parameters()->control("r")->spinBox();
    spin->setFocus();
    spin->selectAll();
    QTest::keyClicks(spin, QStringLiteral("50"));
    QTest::keyClick(spin, Qt::Key_P, Qt::ControlModifier);
    QCOMPARE(w.pins()->count(), 2);
    ARMTUNE_COMPARE_ABS(w.pins()->pins()[1].input().r, 50.0, 0.0);
    QCOMPARE(w.document()->undoStack()->count(), 1); // the typed R; no step for the pins
}

void TestPins::windowWithTwoPins() {
    // The window as the user sees it: two pins of other weights under the current design. Their
    // lighter blue is the colour of an antialiased edge of the current LQR's blue, so the plot is
    // compared with itself without the pins: they add that tone.
    MainWindow w;
    w.resize(1280, 720);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.document()->setField("q1", 40.0, false);
    QVERIFY(w.pinDesign());
    QVERIFY(w.pins()->rename(0, QStringLiteral("q1 = 40")));
    w.document()->setField("r", 0.02, false);
    QVERIFY(w.pinDesign());
    QVERIFY(w.pins()->rename(1, QStringLiteral("q1 = 40, R = 0.02")));
    w.document()->setField("q1", 4.0, false);
    w.document()->setField("r", 1.0, false);
    const QColor light = pinnedColor(Controller::Lqr);
    auto lightPixels = [&w, &light] {
        w.plots()->plot()->replot(); // what the queued replot draws
        const QImage plot = w.plots()->plot()->grab().toImage();
        int count = 0;
        for (int y = 0; y < plot.height(); ++y) {
            for (int x = 0; x < plot.width(); ++x) {
                const QColor c = plot.pixelColor(x, y);
                count += std::abs(c.red() - light.red()) <= 12 &&
                         std::abs(c.green() - light.green()) <= 12 &&
                         std::abs(c.blue() - light.blue()) <= 12;
            }
        }
        return count;
    };
    const int pinned = lightPixels();
    const QString path = QDir::temp().filePath(QStringLiteral("armtune-pins-window.png"));
    QVERIFY(w.grab().save(path));
    qInfo("window with two pins: %s", qPrintable(path));
    w.pins()->clear();
    const int without = lightPixels();
    QVERIFY2(pinned > without + 100,
             qPrintable(QStringLiteral("%1 with the pins, %2 without").arg(pinned).arg(without)));
}

QTEST_MAIN(TestPins)
#include "test_pins.moc"
