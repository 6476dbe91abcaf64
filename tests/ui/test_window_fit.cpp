// The window on a 1280 x 720 screen (issue 11.12, 11.13). The test runs on the offscreen
// platform with a configured 1280 x 720 screen (tests/ui/screens/1280x720.json, set by
// tests/CMakeLists.txt): the first start opens within the screen, a geometry saved on a larger
// screen or off its edge is brought back onto it, and every dock's content lies inside the
// window.

#include "main_window.h"
#include "paper_panel.h"
#include "robustness_map.h"
#include "robustness_panel.h"

#include <qcustomplot.h>

#include <QDockWidget>
#include <QLayout>
#include <QScreen>
#include <QSettings>
#include <QStyle>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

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

} // namespace

class TestWindowFit : public QObject {
    Q_OBJECT
private slots:
    void screenIsSmall();
    void firstStartFitsTheScreen();
    void restoredGeometryIsBroughtOntoTheScreen();
    void paperNotesAreWhole();
    void robustnessMapsAreReadable();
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
    // The plots keep a usable share of the width.
    QVERIFY2(w.centralWidget()->width() >= 450,
             qPrintable(QString::number(w.centralWidget()->width())));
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

QTEST_MAIN(TestWindowFit)
void TestWindowFit::robustnessMapsAreReadable() {
    // At 1280 x 720 the tabbed docks above the z-plane get two thirds of the height: the
    // robustness maps were 73 px tall with the earlier split, a strip of colour; 105 px now
    // that the read-out below them keeps two lines (test_robustness_panel).
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.findChild<QDockWidget*>("robustnessDock")->raise();
    QTRY_VERIFY(w.robustness()->isVisible());
    const QRect maps = w.robustness()->map()->plot()->axisRects().front()->rect();
    QVERIFY2(maps.height() >= 100, qPrintable(describe(maps)));
}

void TestWindowFit::paperNotesAreWhole() {
    // Issue 11.15: at 1280 x 720 the paper panel's notes were cut with "…"; each row is now as
    // tall as its wrapped note.
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.findChild<QDockWidget*>("paperDock")->raise();
    QTableWidget* table = w.paper()->table();
    QTRY_VERIFY(table->isVisible());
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
