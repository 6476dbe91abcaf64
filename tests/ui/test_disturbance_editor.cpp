// The disturbance table by keyboard on the real view (issue 19.15): typing replaces a cell's
// text, Tab goes on with the text selected, Up steps as often as it is pressed, an edit is one
// undo step, the rows stay in time order with the edited row's cell current, % <-> rad keeps
// the jump, an entry out of range is refused with its range, events after the run are marked;
// a percentage of a zero setpoint says that it is none (19.23); labels of events close in time
// do not overprint.

#include "design_input.h"
#include "disturbance_editor.h"
#include "disturbance_model.h"
#include "document.h"
#include "main_window.h"
#include "response_plots.h"

#include <qcustomplot.h>

#include <QAbstractSpinBox>
#include <QApplication>
#include <QComboBox>
#include <QDockWidget>
#include <QTableView>
#include <QTest>
#include <QUndoStack>

#include <cmath>

using namespace armtune;
using namespace armtune::ui;

namespace {

/// The main window with the disturbances' dock raised and the window active (keys go to the
/// focus widget, as a keyboard's do).
bool showEditor(MainWindow& w) {
    w.show();
    w.activateWindow();
    if (!QTest::qWaitForWindowActive(&w)) {
        return false;
    }
    QDockWidget* dock = w.findChild<QDockWidget*>("disturbancesDock");
    dock->raise();
    return QTest::qWaitFor([dock] { return dock->widget()->isVisible(); });
}

/// Clicks the cell (row, column) of the table, where a user would.
void clickCell(QTableView* table, int row, int column) {
    const QRect cell = table->visualRect(table->model()->index(row, column));
    QTest::mouseClick(table->viewport(), Qt::LeftButton, {}, cell.center());
    QApplication::processEvents();
}

/// Types into whatever has the keyboard focus.
void type(const QString& text) {
    QWidget* focus = QApplication::focusWidget();
    QVERIFY(focus);
    QTest::keyClicks(focus, text);
}

void press(Qt::Key key) {
    QWidget* focus = QApplication::focusWidget();
    QVERIFY(focus);
    QTest::keyClick(focus, key);
    QApplication::processEvents(); // Enter commits once the box has read its text
}

const Disturbance& eventOf(const MainWindow& w, std::size_t i) {
    return w.document()->input().disturbances.at(i);
}

QString cellText(QTableView* table, int row, int column) {
    return table->model()->index(row, column).data().toString();
}

} // namespace

class TestDisturbanceEditor : public QObject {
    Q_OBJECT
private slots:
    void typingReplacesTheCellsText();
    void upStepsAsOftenAsPressed();
    void theEditedRowMovesWithItsTime();
    void percentToRadiansKeepsTheJump();
    void outOfRangeIsRefusedWithItsRange();
    void eventsAfterTheRunAreMarked();
    void percentOfAZeroSetpointSaysSo();
    void labelsOfCloseEventsDoNotOverprint();
};

void TestDisturbanceEditor::typingReplacesTheCellsText() {
    // Issue 19.15: click a time cell, type 4, Tab twice, type 9, Enter: 910 % was applied.
    MainWindow w;
    QVERIFY(showEditor(w));
    QTableView* table = w.disturbances()->table();
    const int steps = w.document()->undoStack()->count();
    clickCell(table, 0, DisturbanceModel::Time);
    type("4");
    press(Qt::Key_Tab);
    QCOMPARE(eventOf(w, 0).time, 4.0); // applied, the row kept (4 s is before 6 s)
    press(Qt::Key_Tab);
    type("9");
    press(Qt::Key_Return);
    QCOMPARE(eventOf(w, 0).size, 0.09);
    QCOMPARE(eventOf(w, 0).unit, DisturbanceUnit::FractionOfSetpoint);
    QCOMPARE(cellText(table, 0, DisturbanceModel::Size), QStringLiteral("9"));
    QCOMPARE(eventOf(w, 1).size, 0.2); // the other event as it was
    // One undo step per applied value (the kind's Tab changed nothing), and undo goes back.
    QCOMPARE(w.document()->undoStack()->count(), steps + 2);
    // Enter keeps the cell open: Up three times, Enter, and the size is 12 %.
    QVERIFY(qobject_cast<QAbstractSpinBox*>(QApplication::focusWidget()));
    for (int i = 0; i < 3; ++i) {
        press(Qt::Key_Up);
    }
    press(Qt::Key_Enter);
    QCOMPARE(eventOf(w, 0).size, 0.12);
    QCOMPARE(w.document()->undoStack()->count(), steps + 3);
    w.document()->undoStack()->undo();
    w.document()->undoStack()->undo();
    QCOMPARE(eventOf(w, 0).size, 0.1);
    QCOMPARE(cellText(table, 0, DisturbanceModel::Size), QStringLiteral("10"));
    QCOMPARE(eventOf(w, 0).time, 4.0);
}

void TestDisturbanceEditor::upStepsAsOftenAsPressed() {
    // Issue 19.15: Up three times in a time cell stopped after one step (the cells were
    // rebuilt and the focus lost).
    MainWindow w;
    QVERIFY(showEditor(w));
    QTableView* table = w.disturbances()->table();
    const int steps = w.document()->undoStack()->count();
    clickCell(table, 0, DisturbanceModel::Time); // 3 s
    for (int i = 0; i < 3; ++i) {
        press(Qt::Key_Up);
    }
    press(Qt::Key_Return);
    QVERIFY2(std::abs(eventOf(w, 0).time - 3.3) < 1e-12, qPrintable(cellText(table, 0, 0)));
    QCOMPARE(w.document()->undoStack()->count(), steps + 1); // the three steps: one edit
}

void TestDisturbanceEditor::theEditedRowMovesWithItsTime() {
    // The rows are sorted when a time is applied; the current cell follows the row.
    MainWindow w;
    QVERIFY(showEditor(w));
    QTableView* table = w.disturbances()->table();
    clickCell(table, 0, DisturbanceModel::Time); // the +10 % at 3 s
    type("7");
    press(Qt::Key_Tab);
    QCOMPARE(eventOf(w, 0).time, 6.0);
    QCOMPARE(eventOf(w, 1).time, 7.0);
    QCOMPARE(eventOf(w, 1).size, 0.1);
    QCOMPARE(table->currentIndex(), table->model()->index(1, DisturbanceModel::Kind));
    QVERIFY(table->selectionModel()->isRowSelected(1, {}));
    QVERIFY(qobject_cast<QComboBox*>(QApplication::focusWidget())); // its kind's editor
    press(Qt::Key_Tab);
    type("5");
    press(Qt::Key_Return);
    QCOMPARE(eventOf(w, 1).size, 0.05); // the moved event
    QCOMPARE(eventOf(w, 0).size, 0.2);
    // By Enter the cell stays open and goes with its row: 6 s -> 8 s passes the 7 s event.
    clickCell(table, 0, DisturbanceModel::Time);
    type("8");
    press(Qt::Key_Enter);
    QCOMPARE(eventOf(w, 1).time, 8.0);
    QCOMPARE(eventOf(w, 1).size, 0.2);
    QCOMPARE(table->currentIndex(), table->model()->index(1, DisturbanceModel::Time));
    auto* box = qobject_cast<QAbstractSpinBox*>(QApplication::focusWidget());
    QVERIFY(box);
    QTRY_COMPARE(box->geometry().center(),
                 table->visualRect(table->model()->index(1, DisturbanceModel::Time)).center());
    press(Qt::Key_Up);
    press(Qt::Key_Enter);
    QCOMPARE(eventOf(w, 1).time, 8.1);
    QCOMPARE(eventOf(w, 0).time, 7.0);
}

void TestDisturbanceEditor::percentToRadiansKeepsTheJump() {
    // 20 % of theta_r = 0.5 rad is 0.1 rad: the unit changes, the jump stays.
    MainWindow w;
    QAbstractItemModel* model = w.disturbances()->model();
    QVERIFY(model->setData(model->index(1, DisturbanceModel::Kind), 1)); // Jump (rad)
    QCOMPARE(eventOf(w, 1).unit, DisturbanceUnit::Radians);
    QCOMPARE(eventOf(w, 1).size, 0.1);
    QCOMPARE(model->index(1, DisturbanceModel::Kind).data().toString(),
             QStringLiteral("Jump (rad)"));
    QVERIFY(model->setData(model->index(1, DisturbanceModel::Kind), 0)); // and back
    QCOMPARE(eventOf(w, 1).unit, DisturbanceUnit::FractionOfSetpoint);
    QCOMPARE(eventOf(w, 1).size, 0.2);
    // A torque has no common unit with a jump: a torque's own default.
    QVERIFY(model->setData(model->index(1, DisturbanceModel::Kind), 3));
    QCOMPARE(eventOf(w, 1).kind, DisturbanceKind::TorquePulse);
    QCOMPARE(eventOf(w, 1).size, 0.01);
}

void TestDisturbanceEditor::outOfRangeIsRefusedWithItsRange() {
    // The rad box took 10^6 and clamped it to 2 pi without a word.
    MainWindow w;
    QVERIFY(showEditor(w));
    QTableView* table = w.disturbances()->table();
    QAbstractItemModel* model = table->model();
    QVERIFY(model->setData(model->index(0, DisturbanceModel::Kind), 1)); // 0.05 rad
    const int steps = w.document()->undoStack()->count();
    clickCell(table, 0, DisturbanceModel::Size);
    type("1000000");
    press(Qt::Key_Return);
    QCOMPARE(eventOf(w, 0).size, 0.05);
    QCOMPARE(w.document()->undoStack()->count(), steps);
    QCOMPARE(w.disturbances()->message(),
             QStringLiteral("Event 1, size (rad): 1000000 is not valid here (-6.283185307 … "
                            "6.283185307 rad): kept 0.05."));
    // By Tab too, and a time below 0; a good value clears the message.
    clickCell(table, 0, DisturbanceModel::Time);
    type("-5");
    press(Qt::Key_Tab);
    QCOMPARE(eventOf(w, 0).time, 3.0);
    QCOMPARE(w.disturbances()->message(),
             QStringLiteral("Event 1, time t (s): -5 is not valid here (0 … 10000 s): kept 3."));
    QVERIFY(!model->setData(model->index(0, DisturbanceModel::Width), 1.0)); // a jump's
    QVERIFY(model->setData(model->index(0, DisturbanceModel::Size), 0.25));
    QCOMPARE(eventOf(w, 0).size, 0.25);
    QVERIFY(w.disturbances()->message().isEmpty());
}

void TestDisturbanceEditor::eventsAfterTheRunAreMarked() {
    MainWindow w;
    DesignInput in = w.document()->input();
    in.simulation.duration = 5.0;
    w.document()->replace(in, "duration");
    QAbstractItemModel* model = w.disturbances()->model();
    const QModelIndex late = model->index(1, DisturbanceModel::Time); // 6 s
    QVERIFY(late.data(Qt::ForegroundRole).isValid());
    QVERIFY2(late.data(Qt::ToolTipRole)
                 .toString()
                 .startsWith("After the end of the run (T_end = 5 s): not reached."),
             qPrintable(late.data(Qt::ToolTipRole).toString()));
    const QModelIndex early = model->index(0, DisturbanceModel::Time); // 3 s
    QVERIFY(!early.data(Qt::ForegroundRole).isValid());
    QVERIFY(!early.data(Qt::ToolTipRole).toString().contains("end of the run"));
    QVERIFY(!w.disturbances()->model()->isReached(1));
    // Not drawn as if it happened.
    QTRY_COMPARE(w.plots()->markerTimes(), QVector<double>({3.0}));
    // A longer run reaches it again.
    in.simulation.duration = 9.0;
    w.document()->replace(in, "duration");
    QVERIFY(!late.data(Qt::ForegroundRole).isValid());
    QTRY_COMPARE(w.plots()->markerTimes(), QVector<double>({3.0, 6.0}));
}

void TestDisturbanceEditor::percentOfAZeroSetpointSaysSo() {
    // Issue 19.23: at theta_r = 0 the markers said "+10 %" and "+20 %" and nothing happened.
    MainWindow w;
    QVERIFY(w.disturbances()->note().isEmpty());
    DesignInput in = w.document()->input();
    in.setpoint = 0.0;
    w.document()->replace(in, "setpoint");
    QTRY_COMPARE(w.plots()->markerLabels(),
                 QStringList({QString::fromUtf8("+10 % of θr = 0: none"),
                              QString::fromUtf8("+20 % of θr = 0: none")}));
    QVERIFY(w.disturbances()->note().contains("Jump (rad)"));
    QAbstractItemModel* model = w.disturbances()->model();
    QVERIFY(model->index(0, DisturbanceModel::Size)
                .data(Qt::ToolTipRole)
                .toString()
                .contains(QString::fromUtf8("A percentage of θr = 0 is 0 rad")));
    // Rad is offered: in rad a jump acts, and the note goes.
    QVERIFY(model->setData(model->index(0, DisturbanceModel::Kind), 1));
    QVERIFY(model->setData(model->index(1, DisturbanceModel::Kind), 1));
    QVERIFY(model->setData(model->index(0, DisturbanceModel::Size), 0.05));
    QVERIFY(w.disturbances()->note().isEmpty());
    QTRY_COMPARE(w.plots()->markerLabels().value(0), QStringLiteral("+0.05 rad"));
    // Back to % cannot keep 0.05 rad (no percentage of 0 is): refused, said why.
    QVERIFY(!model->setData(model->index(0, DisturbanceModel::Kind), 0));
    QVERIFY(w.disturbances()->message().contains(QString::fromUtf8("no percentage of θr = 0")));
    QCOMPARE(eventOf(w, 0).unit, DisturbanceUnit::Radians);
}

void TestDisturbanceEditor::labelsOfCloseEventsDoNotOverprint() {
    MainWindow w;
    w.resize(1280, 720);
    DesignInput in = w.document()->input();
    in.disturbances = {{3.0, 0.1, DisturbanceUnit::FractionOfSetpoint},
                       {3.3, 0.2, DisturbanceUnit::FractionOfSetpoint},
                       {6.0, 0.2, DisturbanceUnit::FractionOfSetpoint}};
    w.document()->replace(in, "events");
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    ResponsePlots* plots = w.plots();
    QTRY_COMPARE(plots->markerTimes().size(), 3);
    plots->plot()->replot();
    std::vector<std::vector<QRectF>> boxes(3); // per plot
    for (int i = 0; i < plots->plot()->itemCount(); ++i) {
        auto* text = qobject_cast<QCPItemText*>(plots->plot()->item(i));
        if (!text || !text->visible() || !text->text().endsWith("%")) {
            continue;
        }
        const QRectF box(text->topLeft->pixelPosition(), text->bottomRight->pixelPosition());
        for (int q = 0; q < 3; ++q) {
            if (text->clipAxisRect() == plots->axisRect(static_cast<Quantity>(q))) {
                boxes[static_cast<std::size_t>(q)].push_back(box);
            }
        }
    }
    for (const auto& plot : boxes) {
        QCOMPARE(plot.size(), std::size_t(3));
        // 0.3 s apart: closer than a label is wide, so the second goes under the first.
        QVERIFY(plot[1].left() - plot[0].left() < plot[0].width());
        for (std::size_t a = 0; a < plot.size(); ++a) {
            for (std::size_t b = a + 1; b < plot.size(); ++b) {
                QVERIFY2(!plot[a].intersects(plot[b]),
                         qPrintable(QStringLiteral("label %1 over label %2").arg(a).arg(b)));
            }
        }
        QCOMPARE(plot[2].top(), plot[0].top()); // 6 s is far enough: on the first line
    }
}

QTEST_MAIN(TestDisturbanceEditor)
#include "test_disturbance_editor.moc"
