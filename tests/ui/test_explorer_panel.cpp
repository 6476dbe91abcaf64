// The trade-off explorer in the window (docs/method.md section 12.4), under the offscreen
// platform: the dots, the Pareto front and the ringed designs are core's explore() of the same
// grid; the current design is a star; hovering reads a design; a click adopts it as one undo
// step; a hidden panel computes nothing.

#include "document.h"
#include "explorer_panel.h"
#include "main_window.h"
#include "requirement.h"

#include <qcustomplot.h>

#include <QLineEdit>
#include <QSignalSpy>
#include <QTest>
#include <QUndoStack>

using namespace armtune;
using namespace armtune::ui;

class TestExplorerPanel : public QObject {
    Q_OBJECT
private slots:
    void drawsCoresGrid();
    void hoverAndClick();
    void hiddenComputesNothing();
    void adoptIsOneStep();
};

namespace {

DesignInput withRequirement() {
    DesignInput in;
    in.requirements = {parseRequirement("settling<=1.5")};
    return in;
}

void setGrid(ExplorerPanel& p, const char* r, const char* q1) {
    p.rGrid()->setText(QString::fromLatin1(r));
    p.q1Grid()->setText(QString::fromLatin1(q1));
}

} // namespace

void TestExplorerPanel::drawsCoresGrid() {
    ExplorerPanel p;
    setGrid(p, "0.01:100:7", "0.1:100:6");
    p.setInput(withRequirement());
    p.setShown(true);
    QTRY_VERIFY(!p.isBusy() && p.points().size() == 7 * 6 + 1);
    ExploreSpec spec;
    spec.r = {0.01, 100.0, 7};
    spec.q1 = {0.1, 100.0, 6};
    const std::vector<ExplorePoint> core = explore(withRequirement(), spec, 1);
    int front = 0, meets = 0, settle = 0;
    for (std::size_t i = 0; i < core.size(); ++i) {
        QCOMPARE(p.points()[i].peakTorque, core[i].peakTorque);
        QCOMPARE(p.points()[i].pareto, core[i].pareto);
        front += core[i].pareto;
        meets += core[i].meets;
        settle += core[i].settlingTime.has_value();
    }
    QVERIFY(front >= 3 && meets > 0);
    QCOMPARE(p.frontGraph()->dataCount(), front);
    QCOMPARE(p.meetsGraph()->dataCount(), meets);
    int dots = p.unstableGraph()->dataCount();
    for (int c = 0; c < ExplorerPanel::kClasses; ++c) {
        dots += p.classGraph(c)->dataCount();
    }
    QCOMPARE(dots, settle);
    // The front is drawn by settling time, each point no higher than the one before.
    for (int i = 1; i < p.frontGraph()->dataCount(); ++i) {
        QVERIFY(p.frontGraph()->data()->at(i)->key >= p.frontGraph()->data()->at(i - 1)->key);
        QVERIFY(p.frontGraph()->data()->at(i)->value <= p.frontGraph()->data()->at(i - 1)->value);
    }
    // The current design, R = 1 and q1 = 4, not on the grid: a star at its 1.8 s.
    QCOMPARE(p.currentGraph()->dataCount(), 1);
    QCOMPARE(p.currentGraph()->data()->at(0)->key, 1.8);
    QVERIFY(p.message().contains("42 designs"));
    // A bad grid names its field and the range.
    p.rGrid()->setText(QStringLiteral("0:1:3"));
    emit p.rGrid()->editingFinished();
    QVERIFY2(p.message().contains("--r: 0 is outside"), qPrintable(p.message()));
}

void TestExplorerPanel::hoverAndClick() {
    ExplorerPanel p;
    p.resize(500, 500);
    p.show();
    QVERIFY(QTest::qWaitForWindowExposed(&p));
    setGrid(p, "0.01:100:5", "0.1:100:5");
    p.setInput(withRequirement());
    p.setShown(true);
    QTRY_VERIFY(!p.isBusy() && p.points().size() == 26);
    p.plot()->replot();
    // The first point on the front, at its pixel.
    std::size_t target = 0;
    while (!p.points()[target].pareto) {
        ++target;
    }
    const ExplorePoint& t = p.points()[target];
    const QPointF at(p.plot()->xAxis->coordToPixel(*t.settlingTime),
                     p.plot()->yAxis->coordToPixel(t.peakTorque));
    const std::optional<std::size_t> found = p.pointAt(at);
    QVERIFY(found);
    QCOMPARE(p.points()[*found].peakTorque, t.peakTorque);
    QVERIFY(p.pointText(*found).contains("on the Pareto front"));
    QVERIFY(p.pointText(*found).startsWith("R = "));
    QVERIFY(!p.pointAt(QPointF(-100, -100)));
    QSignalSpy adopt(&p, &ExplorerPanel::adoptRequested);
    QTest::mouseClick(p.plot(), Qt::LeftButton, {}, at.toPoint());
    QCOMPARE(adopt.count(), 1);
    QCOMPARE(adopt[0][0].toDouble(), p.points()[*found].r);
    QCOMPARE(adopt[0][1].toDouble(), p.points()[*found].q1);
    QCOMPARE(adopt[0][2].toDouble(), 0.1);
}

void TestExplorerPanel::hiddenComputesNothing() {
    ExplorerPanel p;
    setGrid(p, "0.1:10:3", "1:10:3");
    p.setInput(withRequirement());
    QVERIFY(!p.isBusy());
    QVERIFY(p.points().empty());
    p.setShown(true);
    QTRY_VERIFY(!p.isBusy() && p.points().size() == 10);
}

void TestExplorerPanel::adoptIsOneStep() {
    MainWindow w;
    const int steps = w.document()->undoStack()->count();
    emit w.explorer()->adoptRequested(0.5, 2.0, 0.05);
    QCOMPARE(w.document()->input().r, 0.5);
    QCOMPARE(w.document()->input().q1, 2.0);
    QCOMPARE(w.document()->input().period, 0.05);
    QCOMPARE(w.document()->undoStack()->count(), steps + 1);
    w.document()->undoStack()->undo();
    QCOMPARE(w.document()->input().r, 1.0);
    QCOMPARE(w.document()->input().period, 0.1);
}

QTEST_MAIN(TestExplorerPanel)
#include "test_explorer_panel.moc"
