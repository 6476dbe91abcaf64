// The window on a 1280 x 720 screen (issue 11.12 to 11.17). The test runs on the offscreen
// platform with a configured 1280 x 720 screen (tests/ui/screens/1280x720.json, set by
// tests/CMakeLists.txt): the first start opens within the screen, a geometry saved on a larger
// screen or off its edge is brought back onto it, and every dock's content lies inside the
// window.

#include "design_input.h"
#include "disturbance_editor.h"
#include "document.h"
#include "fields.h"
#include "gains_panel.h"
#include "main_window.h"
#include "paper_panel.h"
#include "parameter_panel.h"
#include "parameter_section.h"
#include "robustness_map.h"
#include "robustness_panel.h"

#include <qcustomplot.h>

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDockWidget>
#include <QHeaderView>
#include <QLayout>
#include <QLineEdit>
#include <QScreen>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QStyle>
#include <QStyleOptionViewItem>
#include <QTabBar>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>
#include <QUndoStack>

using namespace armtune;
using namespace armtune::ui;

namespace {

QString describe(const QRect& r) {
    return QString("%1x%2 at %3,%4").arg(r.width()).arg(r.height()).arg(r.x()).arg(r.y());
}

/// Every visible dock and the central widget lie inside the window's client area.
void verifyNothingClipped(const MainWindow& w) {
    const QRect inside = w.rect();
    QList<const QWidget*> parts{w.centralWidget()};
    for (const QDockWidget* dock : w.findChildren<QDockWidget*>()) {
        if (dock->isVisible() && !dock->visibleRegion().isEmpty()) { // not a hidden tab
            parts << dock;
        }
    }
    for (const QWidget* part : parts) {
        const QRect at(part->mapTo(&w, QPoint(0, 0)), part->size());
        QVERIFY2(inside.contains(at), qPrintable(part->objectName() + " at " + describe(at)));
    }
}

/// Shows `w` with the dock `name` in front of its tabs, once its panel is visible.
bool showWithDock(MainWindow& w, const char* name) {
    w.show();
    if (!QTest::qWaitForWindowExposed(&w)) {
        return false;
    }
    QDockWidget* dock = w.findChild<QDockWidget*>(name);
    dock->raise();
    return QTest::qWaitFor([dock] { return dock->widget()->isVisible(); });
}

} // namespace

class TestWindowFit : public QObject {
    Q_OBJECT
private slots:
    void screenIsSmall();
    void firstStartFitsTheScreen();
    void restoredGeometryIsBroughtOntoTheScreen();
    void paperNotesAreWhole();
    void robustnessMapsAreReadable();
    void commonFieldsFitWithoutScrolling();
    void numbersAreWholeAndSlidersAligned();
    void gainTableFitsItsColumn();
    void aLargeScreenGoesToThePlots();
    void disturbancesFitTheirDock();
    void shortenedNumbersDoNotMislead();
    void anOlderLayoutIsNotRestored();
};

void TestWindowFit::screenIsSmall() {
    // The premise: without it the other tests would pass on any screen.
    QCOMPARE(QGuiApplication::primaryScreen()->availableGeometry(), QRect(0, 0, 1280, 720));
}

void TestWindowFit::firstStartFitsTheScreen() {
    MainWindow w;
    const QRect room = QGuiApplication::primaryScreen()->availableGeometry();
    QVERIFY2(room.contains(w.geometry()), qPrintable(describe(w.geometry())));
    QVERIFY(w.minimumSizeHint().width() <= room.width());
    QVERIFY(w.minimumSizeHint().height() <= room.height());
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    // (The offscreen platform then adds a 2 px frame on every side.)
    QVERIFY(w.width() <= room.width() && w.height() <= room.height());
    verifyNothingClipped(w);
    // The plots keep at least half the width (issue 11.12; 467 of 1280 px before).
    QVERIFY2(2 * w.centralWidget()->width() >= room.width(),
             qPrintable(QString::number(w.centralWidget()->width())));
}

void TestWindowFit::commonFieldsFitWithoutScrolling() {
    // Issue 11.17: the Parameters page scrolled and hid the torque limit and the initial angle.
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    ParameterPanel* panel = w.parameters();
    auto* page = qobject_cast<QScrollArea*>(panel->pages()->widget(0));
    QVERIFY(page);
    QVERIFY(!page->verticalScrollBar()->isVisible());
    QVERIFY(!page->horizontalScrollBar()->isVisible());
    int more = 0;
    for (const FieldSpec& f : designFields()) {
        more += f.more;
        if (f.group[0] == '\0' || f.page != FieldSpec::Page::Parameters) {
            continue;
        }
        const QWidget* field = panel->findChild<QWidget*>(QString::fromLatin1(f.key));
        QVERIFY2(field && field->isVisible() == !f.more, f.key);
    }
    QCOMPARE(more, 13); // every key of core's list names a field
    for (const char* key :
         {"simulation.limitTorque", "simulation.maxTorque", "simulation.initialAngle"}) {
        const QWidget* field = panel->findChild<QWidget*>(QString::fromLatin1(key));
        QVERIFY2(field->isVisible() && !field->visibleRegion().isEmpty(), key);
    }
    // "More" shows the rest, says what it holds while closed, and a changed field is marked.
    ParameterSection* arm = panel->section("Arm");
    QVERIFY(arm);
    QCOMPARE(arm->moreButton()->text(), QStringLiteral("More (3)"));
    QVERIFY(arm->moreButton()->toolTip().contains(QStringLiteral("Gravity g 9.81 m/s²")));
    w.setDesign([] {
        DesignInput in = presetInput(Preset::Paper);
        in.arm.damping = 0.05;
        return in;
    }());
    QCOMPARE(arm->moreButton()->text(), QStringLiteral("More (3) *"));
    QVERIFY(arm->moreButton()->toolTip().contains(QStringLiteral("Damping b 0.05 N m s/rad")));
    QTest::mouseClick(arm->moreButton(), Qt::LeftButton);
    QVERIFY(arm->isExpanded());
    QVERIFY(panel->findChild<QWidget*>("arm.damping")->isVisible());
    QCOMPARE(panel->expandedSections(), QStringList{"Arm"});
}

void TestWindowFit::numbersAreWholeAndSlidersAligned() {
    // Issue 11.14: the spin boxes showed "0.10193679"; 11.16: the sliders were of two widths.
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    for (FieldSpec::Page page : {FieldSpec::Page::Parameters, FieldSpec::Page::RealArm}) {
        w.parameters()->showPage(page);
        QSet<int> widths;
        for (const FieldSpec& f : designFields()) {
            ParameterControl* c = w.parameters()->control(QString::fromLatin1(f.key));
            if (c && f.page == page && c->slider()->isVisible()) {
                widths << c->slider()->width();
            }
        }
        QCOMPARE(widths.size(), 1);
        QVERIFY(*widths.begin() >= 60);
    }
    w.parameters()->showPage(FieldSpec::Page::Parameters);
    for (const auto& [key, text] :
         {std::pair{"arm.mass", "0.1019367992"}, std::pair{"setpoint", "28.64788976"}}) {
        NumberSpinBox* spin = w.parameters()->control(key)->spinBox();
        QCOMPARE(spin->text(), QString::fromLatin1(text));
        QVERIFY2(spin->fontMetrics().horizontalAdvance(spin->text()) <=
                     spin->findChild<QLineEdit*>()->width(),
                 key);
    }
    // Typed with 17 digits: ten of them shown, all of them kept.
    ParameterControl* period = w.parameters()->control("period");
    period->spinBox()->findChild<QLineEdit*>()->selectAll();
    QTest::keyClicks(period->spinBox(), "0.47883553707136794");
    QTest::keyClick(period->spinBox(), Qt::Key_Return);
    QCOMPARE(period->spinBox()->text(), QStringLiteral("0.4788355371"));
    QCOMPARE(period->value(), 0.47883553707136794);
    // Reading the box again (what Ctrl+Z does first, to commit an entry) keeps every digit and
    // pushes no undo step: the shown ten digits stand for the value held.
    const int steps = w.document()->undoStack()->count();
    period->spinBox()->interpretText();
    QCOMPARE(period->value(), 0.47883553707136794);
    QCOMPARE(w.document()->undoStack()->count(), steps);
}

void TestWindowFit::gainTableFitsItsColumn() {
    // Issue 11.15: both scroll bars at the default size, the last row and a header cut.
    for (const QSize size : {QSize(1280, 720), QSize(1560, 960)}) {
        MainWindow w;
        w.resize(size);
        w.findChild<QAction*>("resetLayout")->trigger(); // the first start's layout at this size
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY2(2 * w.centralWidget()->width() >= size.width(),
                 qPrintable(QString::number(w.centralWidget()->width())));
        QTableView* table = w.gains()->table();
        QTRY_VERIFY(!table->horizontalScrollBar()->isVisible());
        const bool large = size.width() > 1500;
        // At 1280 x 720 the table scrolls down (the z-plane and the arm are under it); in the
        // default 1560 x 960 window (on a 1600 x 1000 screen) it is whole.
        QCOMPARE(table->verticalScrollBar()->isVisible(), !large);
        const QFontMetrics metrics(table->font());
        const int padding =
            2 * (table->style()->pixelMetric(QStyle::PM_FocusFrameHMargin, nullptr, table) + 1);
        for (int r = 0; r < table->model()->rowCount(); ++r) {
            for (int c = 0; c < table->model()->columnCount(); ++c) {
                if (table->isColumnHidden(c) || table->isRowHidden(r)) { // the extra gains' row
                    continue;
                }
                const QModelIndex index = table->model()->index(r, c);
                const QString text = index.data().toString();
                QStyleOptionViewItem option;
                option.initFrom(table);
                option.font = table->font();
                option.fontMetrics = metrics;
                option.features = QStyleOptionViewItem::WrapText;
                option.widget = table;
                option.rect = QRect(0, 0, table->columnWidth(c) - 1, 20);
                const QSize needed = table->itemDelegate()->sizeHint(option, index);
                const QString where = QStringLiteral("%1, cell %2, %3: %4")
                                          .arg(describe(QRect(QPoint(), size)))
                                          .arg(r)
                                          .arg(c)
                                          .arg(text);
                QVERIFY2(table->rowHeight(r) >= needed.height(), qPrintable(where));
                bool number = false;
                text.toDouble(&number);
                if (large && number) { // all ten digits where there is room
                    QVERIFY2(table->columnWidth(c) >= metrics.horizontalAdvance(text) + padding,
                             qPrintable(where));
                }
            }
            const QString label = table->model()->headerData(r, Qt::Vertical).toString();
            QVERIFY2(table->rowHeight(r) >= table->verticalHeader()->sectionSizeHint(r),
                     qPrintable(label));
        }
        // The z-plane and the arm side by side on the larger screen, tabbed on the smaller.
        const bool together = w.findChild<QDockWidget*>("polesDock")->isVisible() &&
                              !w.findChild<QDockWidget*>("polesDock")->visibleRegion().isEmpty() &&
                              !w.findChild<QDockWidget*>("armDock")->visibleRegion().isEmpty();
        QCOMPARE(together, large);
        // No dock tab is elided: every tab bar has room for its tabs' own widths.
        for (const QTabBar* bar : w.findChildren<QTabBar*>()) {
            if (bar->isVisible()) {
                QVERIFY2(bar->sizeHint().width() <= bar->width(),
                         qPrintable(QStringLiteral("%1 > %2 for %3")
                                        .arg(bar->sizeHint().width())
                                        .arg(bar->width())
                                        .arg(bar->tabText(0))));
            }
        }
    }
}

void TestWindowFit::disturbancesFitTheirDock() {
    // Issue 11.15: "Width (s" and, at 240 px, "Jum" for "Jump".
    MainWindow w;
    QVERIFY(showWithDock(w, "disturbancesDock"));
    QTableView* table = w.disturbances()->table();
    QTRY_VERIFY(!table->horizontalScrollBar()->isVisible());
    QHeaderView* header = table->horizontalHeader();
    const QAbstractItemModel* model = table->model();
    const int padding = 2 * (table->style()->pixelMetric(QStyle::PM_FocusFrameHMargin) + 1);
    for (int c = 0; c < model->columnCount(); ++c) {
        QVERIFY2(header->sectionSize(c) >= header->sectionSizeHint(c),
                 qPrintable(model->headerData(c, Qt::Horizontal).toString()));
        for (int r = 0; r < model->rowCount(); ++r) {
            // The text as drawn, and the cell's editor once open (the kind's whole choice).
            const QModelIndex index = model->index(r, c);
            const QString text = index.data().toString();
            QVERIFY2(table->fontMetrics().horizontalAdvance(text) + padding <=
                         table->columnWidth(c),
                     qPrintable(text));
            table->setCurrentIndex(index);
            QApplication::processEvents();
            const QWidget* cell = table->indexWidget(index);
            if (!(model->flags(index) & Qt::ItemIsEditable)) {
                continue;
            }
            QVERIFY(cell);
            if (const auto* combo = qobject_cast<const QComboBox*>(cell)) {
                QVERIFY2(combo->width() >= combo->sizeHint().width(),
                         qPrintable(combo->currentText()));
            } else if (const auto* spin = qobject_cast<const QAbstractSpinBox*>(cell)) {
                const QWidget* edit = spin->findChild<QLineEdit*>();
                QVERIFY2(spin->fontMetrics().horizontalAdvance(spin->text()) <= edit->width(),
                         qPrintable(spin->text()));
            }
        }
    }
    // So many events that the table scrolls down: still nothing to scroll sideways to.
    for (int i = 0; i < 30; ++i) {
        w.disturbances()->addEvent();
    }
    QTRY_VERIFY(table->verticalScrollBar()->isVisible());
    QTRY_VERIFY(!table->horizontalScrollBar()->isVisible());
}

void TestWindowFit::shortenedNumbersDoNotMislead() {
    // In a column too narrow for ten digits (issue 11.15): at least five, rounded, and a value
    // that would round to 0 or ±1 keeps the digits that tell it apart (a stable pole at
    // 0.999996 is not on the unit circle). Text and dashes stay as they are.
    const QFontMetrics metrics(QApplication::font());
    QCOMPARE(fitNumber("0.1853829893", metrics, 1), QStringLiteral("0.18538"));
    QCOMPARE(fitNumber("-0.07196384809", metrics, 1), QStringLiteral("-0.071964"));
    QCOMPARE(fitNumber("0.9999961234", metrics, 1), QStringLiteral("0.999996"));
    QCOMPARE(fitNumber("-1.000000412", metrics, 1), QStringLiteral("-1.0000004"));
    QCOMPARE(fitNumber("1.234567891e-05", metrics, 1), QStringLiteral("1.2346e-05"));
    QCOMPARE(fitNumber("0.1853829893", metrics, 1000), QStringLiteral("0.1853829893"));
    for (const char* text : {"0 (double)", "–", "1.387 at 31.42 rad/s", "0.8115616905 + 0.1i"}) {
        QCOMPARE(fitNumber(QString::fromUtf8(text), metrics, 1), QString::fromUtf8(text));
    }
}

void TestWindowFit::aLargeScreenGoesToThePlots() {
    // "Grow gracefully to 4K": the docks stop growing, the plots take the rest.
    MainWindow w;
    w.resize(3840, 2100);
    w.findChild<QAction*>("resetLayout")->trigger();
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY2(w.centralWidget()->width() >= 3840 - 420 - 760 - 40,
             qPrintable(QString::number(w.centralWidget()->width())));
    QVERIFY(!w.gains()->table()->verticalScrollBar()->isVisible());
}

void TestWindowFit::restoredGeometryIsBroughtOntoTheScreen() {
    QTemporaryDir dir;
    const QString ini = dir.filePath("armtune.ini");
    {
        // A session saved on a 1600 x 1000 screen, 20 px low.
        QSettings settings(ini, QSettings::IniFormat);
        MainWindow w(&settings);
        w.setGeometry(0, 20, 1560, 960);
        QVERIFY(w.close());
    }
    QSettings settings(ini, QSettings::IniFormat);
    MainWindow w(&settings);
    const QRect room = QGuiApplication::primaryScreen()->availableGeometry();
    QVERIFY(room.contains(w.geometry()));
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    verifyNothingClipped(w);
    {
        // A small window off the screen's bottom edge keeps its size and moves up.
        w.setGeometry(100, 500, 1275, 700);
        w.close();
    }
    QSettings third(ini, QSettings::IniFormat);
    MainWindow moved(&third);
    QCOMPARE(moved.geometry().size(), QSize(1275, 700));
    QVERIFY(room.contains(moved.geometry()));
}

void TestWindowFit::anOlderLayoutIsNotRestored() {
    // A dock arrangement saved before this layout (saveState() version 0, a 600 px right
    // column) would leave the plots 467 px again: it is not restored. One of today's is: a
    // closed z-plane stays closed.
    QTemporaryDir dir;
    const QString ini = dir.filePath("armtune.ini");
    {
        QSettings settings(ini, QSettings::IniFormat);
        MainWindow w;
        w.resize(1280, 720);
        w.resizeDocks({w.findChild<QDockWidget*>("gainsDock")}, {600}, Qt::Horizontal);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(2 * w.centralWidget()->width() < 1280);   // the premise
        settings.setValue("window/state", w.saveState()); // as the earlier version saved it
    }
    {
        QSettings settings(ini, QSettings::IniFormat);
        MainWindow w(&settings);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY2(2 * w.centralWidget()->width() >= 1280,
                 qPrintable(QString::number(w.centralWidget()->width())));
        w.findChild<QDockWidget*>("polesDock")->close();
        QVERIFY(w.close());
    }
    QSettings settings(ini, QSettings::IniFormat);
    MainWindow w(&settings);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(!w.findChild<QDockWidget*>("polesDock")->isVisible());
}

QTEST_MAIN(TestWindowFit)
void TestWindowFit::robustnessMapsAreReadable() {
    // At 1280 x 720 the tabbed docks above the z-plane get two thirds of the height: the
    // robustness maps were 73 px tall with the earlier split, a strip of colour; 105 px now
    // that the read-out below them keeps two lines (test_robustness_panel).
    MainWindow w;
    QVERIFY(showWithDock(w, "robustnessDock"));
    const QRect maps = w.robustness()->map()->plot()->axisRects().front()->rect();
    QVERIFY2(maps.height() >= 100, qPrintable(describe(maps)));
}

void TestWindowFit::paperNotesAreWhole() {
    // Issue 11.15: at 1280 x 720 the paper panel's notes were cut with "…"; each row is now as
    // tall as its wrapped note.
    MainWindow w;
    QVERIFY(showWithDock(w, "paperDock"));
    QTableWidget* table = w.paper()->table();
    QVERIFY(table->rowCount() >= 7);
    const int width =
        table->columnWidth(3) - 2 * table->style()->pixelMetric(QStyle::PM_FocusFrameHMargin) - 4;
    for (int r = 0; r < table->rowCount(); ++r) {
        const QString note = table->item(r, 3)->text();
        const int needed = table->fontMetrics()
                               .boundingRect(QRect(0, 0, width, 10000), Qt::TextWordWrap, note)
                               .height();
        QVERIFY2(table->rowHeight(r) >= needed,
                 qPrintable(QString("row %1: %2 px for %3 px of '%4'")
                                .arg(r)
                                .arg(table->rowHeight(r))
                                .arg(needed)
                                .arg(note)));
    }
}

#include "test_window_fit.moc"
