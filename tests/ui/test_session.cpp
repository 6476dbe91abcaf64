// The window's session and keys: what a restart brings back after Save or Discard, the
// shortcuts of the menus (from any control), and presets that change nothing.

#include "compare.h"

#include "design_file.h"
#include "document.h"
#include "main_window.h"
#include "parameter_panel.h"

#include <QAbstractSpinBox>
#include <QAction>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

using namespace armtune;
using namespace armtune::ui;

namespace {
/// A window whose unsaved-changes question is answered by the test.
struct Harness {
    explicit Harness(QSettings* settings = nullptr) : window(settings) {
        window.setErrorSink([](const QString&) {});
        window.setSaveQuestion([this] { return answer; });
    }
    MainWindow window;
    QMessageBox::StandardButton answer = QMessageBox::Cancel;
};
} // namespace

class TestSession : public QObject {
    Q_OBJECT
private slots:
    void discardedUntitledDesignIsGone();
    void saveAsKeyAndUnchangedPreset();
    void shortcutsWorkFromASpinBox();
};

void TestSession::discardedUntitledDesignIsGone() {
    // Issue 11.1, untitled: a discarded design is not brought back; an unmodified untitled
    // one (an example) is, under its name.
    QTemporaryDir dir;
    const QString ini = dir.filePath("armtune.ini");
    {
        QSettings settings(ini, QSettings::IniFormat);
        Harness h(&settings);
        h.window.parameters()->control("arm.mass")->setValue(0.2);
        h.answer = QMessageBox::Discard;
        QVERIFY(h.window.close());
    }
    {
        QSettings settings(ini, QSettings::IniFormat);
        Harness h(&settings);
        QCOMPARE(h.window.document()->input(), presetInput(Preset::Paper));
        QVERIFY(!h.window.isWindowModified());
        QVERIFY(h.window.document()
                    ->openText(QByteArray::fromStdString(
                                   designToJson(presetInput(Preset::PaperTheta0Zero))),
                               "An example")
                    .isEmpty());
        QVERIFY(h.window.close());
    }
    QSettings settings(ini, QSettings::IniFormat);
    Harness h(&settings);
    QCOMPARE(h.window.document()->input(), presetInput(Preset::PaperTheta0Zero));
    QVERIFY(h.window.windowTitle().startsWith("An example"));
    QVERIFY(!h.window.isWindowModified());
}

void TestSession::saveAsKeyAndUnchangedPreset() {
    Harness h;
    // Issue 11.10: Save As has Ctrl+Shift+S (QKeySequence::SaveAs is empty here).
    const QAction* saveAs = h.window.findChild<QAction*>("saveAs");
    QVERIFY(saveAs);
    QCOMPARE(saveAs->shortcut(), QKeySequence(QStringLiteral("Ctrl+Shift+S")));
    // Issue 11.22: loading the paper's example onto the paper's example changes nothing.
    h.window.findChild<QAction*>("paperExample")->trigger();
    QVERIFY(!h.window.isWindowModified());
    QCOMPARE(h.window.document()->undoStack()->count(), 0);
    h.window.parameters()->control("q1")->setValue(5.0);
    h.window.findChild<QAction*>("paperExample")->trigger();
    QCOMPARE(h.window.document()->input(), presetInput(Preset::Paper));
    QCOMPARE(h.window.document()->undoStack()->count(), 2);
}

void TestSession::shortcutsWorkFromASpinBox() {
    // Issue 11.9: after typing a value the spin box keeps focus; Ctrl+Z must still undo.
    Harness h;
    h.window.show();
    QVERIFY(QTest::qWaitForWindowActive(&h.window));
    QAbstractSpinBox* spin = h.window.parameters()->control("q1")->spinBox();
    spin->setFocus();
    QTRY_VERIFY(spin->hasFocus());
    spin->selectAll();
    QTest::keyClicks(spin, "7");
    QTest::keyClick(spin, Qt::Key_Return);
    ARMTUNE_COMPARE_ABS(h.window.document()->input().q1, 7.0, 0.0);
    QVERIFY(spin->hasFocus());
    QTest::keyClick(spin, Qt::Key_Z, Qt::ControlModifier);
    ARMTUNE_COMPARE_ABS(h.window.document()->input().q1, 4.0, 0.0);
    QTest::keyClick(spin, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    ARMTUNE_COMPARE_ABS(h.window.document()->input().q1, 7.0, 0.0);
    // A value typed but not yet committed is committed by the shortcut, then undone.
    spin->selectAll();
    QTest::keyClicks(spin, "9");
    QTest::keyClick(spin, Qt::Key_Z, Qt::ControlModifier);
    ARMTUNE_COMPARE_ABS(h.window.document()->input().q1, 7.0, 0.0);
}

QTEST_MAIN(TestSession)
#include "test_session.moc"
