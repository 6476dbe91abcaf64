// The window's files and session (issue 19.17 to 19.24), on a 1280 x 720 screen
// (tests/CMakeLists.txt): a saved geometry larger than the screen or absurd, Save As and the
// exports with the filter's extension and the last folder, Open Recent with a file that is
// gone, corrupt entries or a settings file of garbage, the z-plane's ticks after a resize, the
// arm's animation when its dock closes, θ0 when "Linearize at the setpoint" is unchecked, the
// plant and curves kept across restarts, the View menu's order and the status line.

#include "compare.h"

#include "arm_view.h"
#include "design_file.h"
#include "document.h"
#include "evaluator.h"
#include "exporter.h"
#include "gains_panel.h"
#include "main_window.h"
#include "parameter_control.h"
#include "parameter_panel.h"
#include "pole_plot.h"

#include <qcustomplot.h>

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDialog>
#include <QDockWidget>
#include <QFile>
#include <QImage>
#include <QMenu>
#include <QMenuBar>
#include <QScreen>
#include <QSettings>
#include <QSpinBox>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

using namespace armtune;
using namespace armtune::ui;

namespace {
/// A window whose dialogs are answered by the test; the chooser records what it was asked.
struct Harness {
    explicit Harness(QSettings* settings = nullptr) : window(settings) {
        window.setErrorSink([this](const QString& m) { errors << m; });
        window.setSaveQuestion([this] {
            ++questions;
            return answer;
        });
        window.setFileChooser([this](const MainWindow::FileRequest& r) {
            asked << r;
            return MainWindow::FileChoice{nextPath, nextFilter};
        });
    }
    MainWindow window;
    QStringList errors;
    int questions = 0;
    QMessageBox::StandardButton answer = QMessageBox::Cancel;
    QString nextPath;
    QString nextFilter;
    QList<MainWindow::FileRequest> asked;
};

QAction* menuAction(const MainWindow& w, const QString& menu, const QString& text) {
    for (QAction* top : w.menuBar()->actions()) {
        if (top->text().remove('&') == menu && top->menu()) {
            for (QAction* a : top->menu()->actions()) {
                if (a->text().remove('&') == text) {
                    return a;
                }
            }
        }
    }
    return nullptr;
}

/// The action of File > Export whose text starts with `start` ("Plot"), or nullptr.
QAction* exportAction(const MainWindow& w, const QString& start) {
    QAction* exportMenu = menuAction(w, "File", "Export");
    if (!exportMenu || !exportMenu->menu()) {
        return nullptr;
    }
    for (QAction* a : exportMenu->menu()->actions()) {
        if (a->text().remove('&').startsWith(start)) {
            return a;
        }
    }
    return nullptr;
}

QMenu* recentMenu(const MainWindow& w) {
    QAction* a = menuAction(w, "File", "Open Recent");
    return a ? a->menu() : nullptr;
}

/// The geometry a window saves when it was given `frame`.
QByteArray savedGeometry(const QRect& frame) {
    QWidget probe;
    probe.setGeometry(frame);
    return probe.saveGeometry();
}

QString describe(const QRect& r) {
    return QString("%1x%2 at %3,%4").arg(r.width()).arg(r.height()).arg(r.x()).arg(r.y());
}
} // namespace

class TestWindowSession : public QObject {
    Q_OBJECT
private slots:
    void absurdGeometryFitsTheScreen();
    void saveAsAddsTheFiltersExtension();
    void exportsFollowTheSelectedFilter();
    void goneRecentFileLeavesTheList();
    void corruptRecentEntriesAreDropped();
    void garbageSettingsAreSaid();
    void poleTicksFollowTheRange();
    void closingTheArmDockStopsTheAnimation();
    void uncheckingLinearizationStartsAtTheSetpoint();
    void plantAndCurvesSurviveARestart();
    void viewMenuInScreenOrder();
    void longStatusKeepsTheLayout();
    void failedExportClearsExported();
    void plotExportsTakeTheirFormatsSize();
};

void TestWindowSession::absurdGeometryFitsTheScreen() {
    // Issue 19.17: 5000 x 4000 came back as is (status bar and docks off the screen), and
    // 32767 x 23001 at x = -5000 never showed while the memory grew by 3 GB.
    const QRect room = QGuiApplication::primaryScreen()->availableGeometry();
    QCOMPARE(room.size(), QSize(1280, 720)); // the premise: tests/ui/screens/1280x720.json
    QTemporaryDir dir;
    const QString ini = dir.filePath("armtune.ini");
    for (const QRect& saved :
         {QRect(0, 0, 5000, 4000), QRect(-5000, 0, 32767, 23001), QRect(-3000, -2000, 1400, 700)}) {
        {
            QSettings settings(ini, QSettings::IniFormat);
            settings.setValue("window/geometry", savedGeometry(saved));
        }
        QSettings settings(ini, QSettings::IniFormat);
        MainWindow w(&settings);
        QVERIFY2(room.contains(w.geometry()),
                 qPrintable(describe(saved) + " restored as " + describe(w.geometry())));
        const QSize fitted = w.size();
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QCOMPARE(w.size(), fitted);
        const QRect bar(w.statusBar()->mapTo(&w, QPoint(0, 0)), w.statusBar()->size());
        QVERIFY2(w.rect().contains(bar), qPrintable(describe(bar)));
        w.close();
    }
}

void TestWindowSession::saveAsAddsTheFiltersExtension() {
    // Issue 19.18: Save As "d1" wrote "d1", which Open's "*.json" then hid. The name gets the
    // filter's extension when it has none; one with an extension is kept as typed. Each
    // dialog starts in the folder last used.
    QTemporaryDir dir;
    Harness h;
    h.nextPath = dir.filePath("d1");
    h.nextFilter = designFilter();
    h.window.findChild<QAction*>("saveAs")->trigger();
    QVERIFY2(QFileInfo::exists(dir.filePath("d1.json")), qPrintable(h.errors.join('\n')));
    QVERIFY(!QFileInfo::exists(dir.filePath("d1")));
    QCOMPARE(h.window.document()->filePath(), dir.filePath("d1.json"));
    QCOMPARE(h.window.lastFolder(), QFileInfo(dir.path()).absoluteFilePath());
    h.nextPath = dir.filePath("d2.design");
    h.window.findChild<QAction*>("saveAs")->trigger();
    QVERIFY(QFileInfo::exists(dir.filePath("d2.design")));
    QCOMPARE(h.asked.size(), 2);
    QCOMPARE(h.asked[0].folder, QString()); // a first start: the dialog's own choice
    QCOMPARE(h.asked[1].folder, QFileInfo(dir.path()).absoluteFilePath());
    QVERIFY(h.asked[1].save);
    // Open lists every file too, for a design saved under another name.
    QVERIFY(designFilter(true).contains("*.json") && designFilter(true).contains("(*)"));
    QCOMPARE(withFilterExtension("/a/b.c/d1", "CSV (*.csv)"), QStringLiteral("/a/b.c/d1.csv"));
    QCOMPARE(withFilterExtension("/a/d1.", "CSV (*.csv)"), QStringLiteral("/a/d1.csv"));
    QCOMPARE(withFilterExtension("/a/d1.md", "CSV (*.csv)"), QStringLiteral("/a/d1.md"));
    QCOMPARE(withFilterExtension("/a/d1", "All files (*)"), QStringLiteral("/a/d1"));
    QCOMPARE(filterExtension("LaTeX, longtable (*.tex)"), QStringLiteral("tex"));
    QCOMPARE(filterExtension("C/C++ header (*.h)"), QStringLiteral("h"));
    // The folder is kept across a restart.
    const QString ini = dir.filePath("armtune.ini");
    {
        QSettings settings(ini, QSettings::IniFormat);
        Harness first(&settings);
        first.nextPath = dir.filePath("kept");
        first.nextFilter = designFilter();
        first.window.findChild<QAction*>("saveAs")->trigger();
        QVERIFY(first.window.close());
    }
    QSettings settings(ini, QSettings::IniFormat);
    Harness second(&settings);
    QCOMPARE(second.window.lastFolder(), QFileInfo(dir.path()).absoluteFilePath());
}

void TestWindowSession::exportsFollowTheSelectedFilter() {
    // Issue 19.18: "gs2" with "CSV" selected was refused ("must end in .csv"); it is written
    // as gs2.csv, and "gs3" with "JSON" as gs3.json.
    QTemporaryDir dir;
    Harness h;
    QAction* gainSchedule = exportAction(h.window, "Gain schedule");
    QAction* gainTable = exportAction(h.window, "Gain table");
    QVERIFY(gainSchedule && gainTable);
    h.nextPath = dir.filePath("gs2");
    h.nextFilter = "CSV (*.csv)";
    gainSchedule->trigger();
    QVERIFY2(h.errors.isEmpty(), qPrintable(h.errors.join('\n')));
    QVERIFY(QFile(dir.filePath("gs2.csv")).size() > 100);
    h.nextPath = dir.filePath("gs3");
    h.nextFilter = "JSON (*.json)";
    gainSchedule->trigger();
    QVERIFY(QFile(dir.filePath("gs3.json")).size() > 100);
    h.nextPath = dir.filePath("table");
    h.nextFilter = "LaTeX, longtable (*.tex)";
    gainTable->trigger();
    QVERIFY(QFile(dir.filePath("table.tex")).size() > 100);
    QVERIFY2(h.errors.isEmpty(), qPrintable(h.errors.join('\n')));
    QVERIFY2(h.window.statusText().contains("table.tex"), qPrintable(h.window.statusText()));
    QCOMPARE(h.asked.last().folder, QFileInfo(dir.path()).absoluteFilePath());
}

void TestWindowSession::plotExportsTakeTheirFormatsSize() {
    // Issue 19.14: the size dialog offered 1200 x 900 for every format, so a PDF from the window
    // was 1200 x 900 pt; left as offered, each file takes its format's default (504 x 378 pt for
    // PDF, 1200 x 900 px for PNG), and a size the user typed is kept.
    QTemporaryDir dir;
    Harness h;
    QAction* plot = exportAction(h.window, "Plot");
    QVERIFY(plot);
    auto answerDialog = [](int width) {
        QTimer::singleShot(0, [width] {
            auto* dialog = qobject_cast<QDialog*>(QApplication::activeModalWidget());
            QVERIFY(dialog);
            if (width > 0) {
                dialog->findChild<QSpinBox*>("imageWidth")->setValue(width);
            }
            dialog->accept();
        });
    };
    h.nextPath = dir.filePath("fig.pdf");
    answerDialog(0);
    plot->trigger();
    QVERIFY2(h.errors.isEmpty(), qPrintable(h.errors.join('\n')));
    QFile pdf(dir.filePath("fig.pdf"));
    QVERIFY(pdf.open(QIODevice::ReadOnly));
    QVERIFY2(pdf.readAll().contains("/MediaBox [0 0 504.000000 378.000000]"), "not 504 x 378 pt");
    h.nextPath = dir.filePath("fig.png");
    answerDialog(0);
    plot->trigger();
    QCOMPARE(QImage(dir.filePath("fig.png")).size(), QSize(1200, 900));
    h.nextPath = dir.filePath("wide.png");
    answerDialog(800);
    plot->trigger();
    QCOMPARE(QImage(dir.filePath("wide.png")).width(), 800);
}

void TestWindowSession::goneRecentFileLeavesTheList() {
    // Issue 19.19: a recent file deleted since is said before any question about unsaved
    // changes, and leaves the list (it stayed, and Save/Discard/Cancel came first).
    QTemporaryDir dir;
    const QString ini = dir.filePath("armtune.ini");
    const QString kept = dir.filePath("kept.json");
    const QString gone = dir.filePath("gone.json");
    QSettings settings(ini, QSettings::IniFormat);
    Harness h(&settings);
    QVERIFY(h.window.saveFileAs(gone));
    QVERIFY(h.window.saveFileAs(kept));
    QVERIFY(QFile::remove(gone));
    h.window.parameters()->control("q1")->setValue(5.0); // unsaved changes
    QMenu* recent = recentMenu(h.window);
    QVERIFY(recent);
    QCOMPARE(recent->actions().size(), 2);
    QAction* goneAction = recent->actions().at(1);
    QCOMPARE(goneAction->text(), QStringLiteral("gone.json"));
    goneAction->trigger();
    QCOMPARE(h.questions, 0);
    QCOMPARE(h.errors.size(), 1);
    QVERIFY2(h.errors.last().contains(gone) && h.errors.last().contains("no longer there"),
             qPrintable(h.errors.last()));
    QCOMPARE(h.window.recentFiles(), QStringList{QFileInfo(kept).absoluteFilePath()});
    QCOMPARE(recent->actions().size(), 1);
    QCOMPARE(settings.value("files/recent").toStringList(),
             QStringList{QFileInfo(kept).absoluteFilePath()});
    ARMTUNE_COMPARE_ABS(h.window.document()->input().q1, 5.0, 0.0); // the design is untouched
    // A file that is there still asks first.
    recent->actions().at(0)->trigger();
    QCOMPARE(h.questions, 1);
}

void TestWindowSession::corruptRecentEntriesAreDropped() {
    // Issue 19.19: a corrupt entry was listed as a blank item ("cannot open ''").
    QTemporaryDir dir;
    const QString ini = dir.filePath("armtune.ini");
    const QString kept = QFileInfo(dir.filePath("kept.json")).absoluteFilePath();
    {
        QSettings settings(ini, QSettings::IniFormat);
        settings.setValue("files/recent", QStringList{"", kept, "   ", kept});
    }
    QSettings settings(ini, QSettings::IniFormat);
    Harness h(&settings);
    QCOMPARE(h.window.recentFiles(), QStringList{kept});
    QMenu* recent = recentMenu(h.window);
    QCOMPARE(recent->actions().size(), 1);
    QCOMPARE(recent->actions().at(0)->text(), QStringLiteral("kept.json"));
    QVERIFY2(h.window.statusText().contains("recent files could not be read"),
             qPrintable(h.window.statusText()));
}

void TestWindowSession::garbageSettingsAreSaid() {
    // Issue 19.19: a settings file of binary garbage lost the recent list with no message.
    QTemporaryDir dir;
    const QString ini = dir.filePath("armtune.ini");
    {
        QFile f(ini);
        QVERIFY(f.open(QIODevice::WriteOnly));
        QByteArray garbage;
        for (int i = 0; i < 4096; ++i) {
            garbage.append(static_cast<char>((i * 7919 + 13) % 256));
        }
        f.write(garbage);
    }
    QSettings settings(ini, QSettings::IniFormat);
    Harness h(&settings);
    QVERIFY(h.window.recentFiles().isEmpty());
    QVERIFY2(h.window.statusText().contains("could not be read") &&
                 h.window.statusText().contains("recent files"),
             qPrintable(h.window.statusText()));
    // The message stays when the first evaluation arrives, until the user edits.
    QTRY_VERIFY(!h.window.evaluator()->isBusy());
    QVERIFY(h.window.statusText().contains("could not be read"));
    h.window.parameters()->control("q1")->setValue(5.0);
    QTRY_VERIFY2(h.window.statusText().startsWith(QString::fromUtf8("θ0 = ")),
                 qPrintable(h.window.statusText()));
}

void TestWindowSession::poleTicksFollowTheRange() {
    // Issue 19.21: after a resize the Im axis spanned +-3 while its ticks still said -1..1:
    // they were made before the range was widened for equal scales.
    PolePlot poles;
    poles.resize(600, 200);
    poles.show();
    QVERIFY(QTest::qWaitForWindowExposed(&poles));
    for (const QSize size : {QSize(200, 600), QSize(600, 200), QSize(300, 300)}) {
        poles.resize(size); // replots at once (QCustomPlot::resizeEvent), nothing after
        QTest::qWait(50);
        for (QCPAxis* axis : {poles.plot()->xAxis, poles.plot()->yAxis}) {
            QVERIFY2(!axis->tickVector().isEmpty() &&
                         axis->tickVector().last() > axis->range().upper * 0.6 &&
                         axis->tickVector().first() < axis->range().lower * 0.6,
                     qPrintable(QString("%1 x %2: ticks %3..%4 on %5..%6")
                                    .arg(size.width())
                                    .arg(size.height())
                                    .arg(axis->tickVector().value(0))
                                    .arg(axis->tickVector().value(axis->tickVector().size() - 1))
                                    .arg(axis->range().lower)
                                    .arg(axis->range().upper)));
        }
    }
    // A wide plot spans more than +-1.3 along Re z: the premise of the ticks' check.
    poles.resize(600, 200);
    QTest::qWait(50);
    QVERIFY(poles.plot()->xAxis->range().upper > 2.5);
}

void TestWindowSession::closingTheArmDockStopsTheAnimation() {
    // Issue 19.22: closing the Arm dock while it played left the animation (and the plots'
    // cursor) running, with no control left to stop it.
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QDockWidget* dock = w.findChild<QDockWidget*>("armDock");
    dock->raise();
    QTRY_VERIFY(w.arm()->isVisible());
    w.arm()->setPlaying(true);
    QVERIFY(w.arm()->isPlaying());
    dock->close();
    QVERIFY(!w.arm()->isPlaying());
    const double t = w.arm()->time();
    QTest::qWait(150);
    ARMTUNE_COMPARE_ABS(w.arm()->time(), t, 0.0);
    // Shown again, it is paused where it was and plays on request.
    dock->show();
    dock->raise();
    QTRY_VERIFY(w.arm()->isVisible());
    QVERIFY(!w.arm()->isPlaying());
    w.arm()->setPlaying(true);
    QVERIFY(w.arm()->isPlaying());
}

void TestWindowSession::uncheckingLinearizationStartsAtTheSetpoint() {
    // Issue 19.24: unchecking "Linearize at the setpoint" jumped θ0 to 0; it starts at θr, so
    // nothing changes until θ0 is moved, and the warning comes only then.
    MainWindow w;
    w.parameters()->control("setpoint")->setValue(0.8);
    ParameterControl* theta0 = w.parameters()->control("theta0");
    ARMTUNE_COMPARE_ABS(theta0->value(), 0.8, 0.0); // shown while not in use: the setpoint
    w.parameters()->linearizeAtSetpoint()->click();
    QCOMPARE(w.document()->input().linearization, Linearization::AtTheta0);
    ARMTUNE_COMPARE_ABS(w.document()->input().theta0, 0.8, 0.0);
    ARMTUNE_COMPARE_ABS(theta0->value(), 0.8, 0.0);
    QTRY_VERIFY(!w.evaluator()->isBusy());
    ARMTUNE_COMPARE_ABS(w.evaluator()->evaluation().design.operatingPoint, 0.8, 0.0);
    QVERIFY2(w.gains()->warnings().join(' ').indexOf("off target") < 0,
             qPrintable(w.gains()->warnings().join(' ')));
    // θ0 = 0 with the linear model's holding torque: the real arm settles off target.
    theta0->setValue(0.0);
    w.parameters()->control("setpoint")->setValue(0.5);
    QTRY_VERIFY(!w.evaluator()->isBusy());
    const QString shown = w.gains()->warnings().join(' ');
    QVERIFY2(shown.contains("the nonlinear arm settles off target") &&
                 shown.contains("LQR at 0.583 rad"),
             qPrintable(shown));
}

void TestWindowSession::plantAndCurvesSurviveARestart() {
    // Issue 19.24: the plant choice and the curves' check boxes are kept across restarts.
    QTemporaryDir dir;
    const QString ini = dir.filePath("armtune.ini");
    {
        QSettings settings(ini, QSettings::IniFormat);
        Harness h(&settings);
        h.window.plantChoice()->setCurrentIndex(2);
        h.window.controllerToggle(Controller::None)->setChecked(false);
        h.window.controllerToggle(Controller::LqrFinite)->setChecked(true);
        QVERIFY(h.window.close());
    }
    QSettings settings(ini, QSettings::IniFormat);
    Harness h(&settings);
    QCOMPARE(h.window.plantChoice()->currentIndex(), 2);
    QVERIFY(!h.window.controllerToggle(Controller::None)->isChecked());
    QVERIFY(h.window.controllerToggle(Controller::Deadbeat)->isChecked());
    QVERIFY(h.window.controllerToggle(Controller::Lqr)->isChecked());
    QVERIFY(h.window.controllerToggle(Controller::LqrFinite)->isChecked());
}

void TestWindowSession::viewMenuInScreenOrder() {
    // Issue 19.24: the View menu lists the docks as they are on the screen: the left
    // column's tabs, the right column's tabs from left to right, then the z-plane and the arm.
    MainWindow w;
    QAction* view = nullptr;
    for (QAction* top : w.menuBar()->actions()) {
        if (top->text().remove('&') == "View") {
            view = top;
        }
    }
    QVERIFY(view && view->menu());
    QStringList docks;
    for (const QAction* a : view->menu()->actions()) {
        if (!a->isSeparator()) {
            docks << a->text();
        }
    }
    QCOMPARE(docks, (QStringList{"Parameters", "Disturbances", "Requirements and the tuner",
                                 "Gains and metrics", "The paper's values", "Gain schedule",
                                 "Minimum time under the torque limit", "Loop", "Robustness",
                                 "Trade-off explorer", "Closed-loop poles (z-plane)", "Arm"}));
}

void TestWindowSession::longStatusKeepsTheLayout() {
    // Issue 19.24: a long status message wrapped to two lines and pushed the docks up.
    Harness h;
    h.window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&h.window));
    const int barHeight = h.window.statusBar()->height();
    const QRect plots = h.window.centralWidget()->geometry();
    QTemporaryDir dir;
    h.nextPath = dir.filePath("missing/" + QString(120, 'a') + "/" + QString(120, 'b') + ".csv");
    h.nextFilter = "CSV (*.csv)";
    menuAction(h.window, "File", "Export")->menu()->actions().at(0)->trigger(); // it fails
    QTest::qWait(50);
    QVERIFY2(h.window.statusText().size() > 300, qPrintable(h.window.statusText()));
    QCOMPARE(h.window.statusBar()->height(), barHeight);
    QCOMPARE(h.window.centralWidget()->geometry(), plots);
    const auto* line = h.window.statusBar()->findChild<QLabel*>("statusMessage");
    QVERIFY(line);
    QCOMPARE(line->toolTip(), h.window.statusText()); // the whole of it
    QVERIFY(line->text().size() < h.window.statusText().size());
}

void TestWindowSession::failedExportClearsExported() {
    // Issue 19.24: after a failed export or save the status still said "Exported …".
    QTemporaryDir dir;
    Harness h;
    h.nextPath = dir.filePath("g.csv");
    h.nextFilter = "CSV (*.csv)";
    menuAction(h.window, "File", "Export")->menu()->actions().at(0)->trigger();
    QVERIFY(h.window.statusText().startsWith("Exported"));
    h.nextPath = dir.filePath("missing/g.csv");
    menuAction(h.window, "File", "Export")->menu()->actions().at(0)->trigger();
    QCOMPARE(h.errors.size(), 1);
    QVERIFY2(h.window.statusText().startsWith("Nothing was exported") &&
                 !h.window.statusText().contains("Exported"),
             qPrintable(h.window.statusText()));
    h.nextPath = dir.filePath("g2.csv");
    menuAction(h.window, "File", "Export")->menu()->actions().at(0)->trigger();
    QVERIFY(h.window.statusText().startsWith("Exported"));
    QVERIFY(!h.window.saveFileAs(dir.filePath("missing/d.json")));
    QVERIFY2(h.window.statusText().startsWith("Not saved") &&
                 !h.window.statusText().contains("Exported"),
             qPrintable(h.window.statusText()));
}

QTEST_MAIN(TestWindowSession)
#include "test_window_session.moc"
