// Failed writes of the new outputs (issue 17): the controller code's folder and the check
// scripts, from the window and from the command line, on a full disk and where a folder
// cannot be made. Each is written atomically: a failure says what and why (a message in the
// window, exit 2 and the reason on the command line), leaves the files already there byte
// for byte as they were, and leaves no temporary file behind. (The recovery file is
// test_recovery's, the package check_package.sh's.)
//
// A full disk is a file size limit (RLIMIT_FSIZE, with SIGXFSZ ignored): a write past it fails
// with EFBIG as one on a full disk fails with ENOSPC, at the same point of the writer, and it
// works for root, who may write into a read-only folder. The window's writes are limited in
// this process for the length of one export; armtune-cli's through `ulimit -f` in bash.

#include "cli_run.h"
#include "full_disk.h"

#include "code_export.h"
#include "codegen.h"
#include "design.h"
#include "document.h"
#include "exporter.h"
#include "main_window.h"
#include "parameter_panel.h"
#include "report.h"

#include <QAction>
#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

using namespace armtune;
using namespace armtune::ui;
using armtune::test::FullDisk;
using armtune::test::Run;
using armtune::test::runCli;

namespace {

QByteArray readAll(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray("<missing>");
}

void writeText(const QString& path, const QByteArray& bytes) {
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(bytes);
}

/// Every file of `folder` with its bytes, hidden ones (the writers' temporaries) included.
QMap<QString, QByteArray> contents(const QString& folder) {
    QMap<QString, QByteArray> all;
    for (const QString& name :
         QDir(folder).entryList(QDir::Files | QDir::Hidden | QDir::NoDotAndDotDot)) {
        all[name] = readAll(QDir(folder).filePath(name));
    }
    return all;
}

/// armtune-cli with at most `kilobytes` per file written.
Run runCliOnFullDisk(const QStringList& args, int kilobytes) {
    QStringList all{"-c", "trap '' XFSZ; ulimit -f \"$1\"; shift; exec \"$@\"", "bash",
                    QString::number(kilobytes), QStringLiteral(ARMTUNE_CLI_PATH)};
    return armtune::test::runProgram("/bin/bash", all + args);
}

struct Harness {
    Harness() {
        window.setErrorSink([this](const QString& m) { errors << m; });
        window.setSaveQuestion([] { return QMessageBox::Discard; });
        window.setFileChooser([this](const QString&, const QString&, bool) { return next; });
    }
    MainWindow window;
    QStringList errors;
    QString next;
};

} // namespace

class TestFailedWrites : public QObject {
    Q_OBJECT
private slots:
    void checkScriptsFromTheWindow();
    void controllerCodeFromTheWindow();
    void controllerCodeOnTheCommandLine();
    void checkScriptsOnTheCommandLine();
};

void TestFailedWrites::checkScriptsFromTheWindow() {
    QTemporaryDir dir;
    Harness h;
    h.window.parameters()->control("period")->setValue(0.05);
    QAction* action = h.window.findChild<QAction*>("exportCheckScript");
    QVERIFY(action);
    const Evaluation e = evaluate(h.window.document()->input());
    // Written: the very scripts of design --format octave / python.
    for (const char* name : {"check.m", "check.py"}) {
        h.next = dir.filePath(name);
        action->trigger();
        QVERIFY2(h.errors.isEmpty(), qPrintable(h.errors.join('\n')));
        QVERIFY(h.window.statusText().startsWith("Exported"));
        QCOMPARE(readAll(h.next), QByteArray::fromStdString(designReport(
                                      e, QString(name).endsWith(".m") ? ReportFormat::Octave
                                                                      : ReportFormat::Python)));
    }
    // On a full disk: said, and the script already there kept.
    writeText(dir.filePath("kept.py"), "the script before\n");
    h.next = dir.filePath("kept.py");
    {
        FullDisk full(4096); // the script is about 10 kB
        action->trigger();
    }
    QCOMPARE(h.errors.size(), 1);
    QVERIFY2(h.errors.front().contains("kept.py") && h.errors.front().contains("File too large"),
             qPrintable(h.errors.front()));
    QVERIFY(h.window.statusText().startsWith("Nothing was exported"));
    QCOMPARE(readAll(dir.filePath("kept.py")), QByteArray("the script before\n"));
    // Into a folder that cannot be made.
    writeText(dir.filePath("a-file"), "x");
    h.next = dir.filePath("a-file/check.m");
    action->trigger();
    QCOMPARE(h.errors.size(), 2);
    QVERIFY2(h.errors.back().contains("a-file"), qPrintable(h.errors.back()));
    // A wrong extension is refused with the valid ones.
    h.next = dir.filePath("check.txt");
    action->trigger();
    QVERIFY2(h.errors.back().contains(".m or .py"), qPrintable(h.errors.back()));
    QVERIFY(!QFile::exists(dir.filePath("check.txt")));
    // Nothing else was left in the folder: no temporary file.
    QCOMPARE(QStringList(contents(dir.path()).keys()),
             QStringList({"a-file", "check.m", "check.py", "kept.py"}));
}

void TestFailedWrites::controllerCodeFromTheWindow() {
    QTemporaryDir dir;
    Harness h;
    const QString board = dir.filePath("board");
    h.window.setCodeExportQuestion([&](CodeExportChoice& choice) {
        choice = {Controller::Lqr, CodePrecision::Double, board};
        return true;
    });
    QAction* action = h.window.findChild<QAction*>("exportControllerCode");
    QVERIFY(action);
    action->trigger();
    QVERIFY2(h.errors.isEmpty(), qPrintable(h.errors.join('\n')));
    const QMap<QString, QByteArray> before = contents(board);
    QCOMPARE(before.size(), 3); // the header, the source, the test vectors
    // Another design on a full disk: nothing of it is written, all three stay the old ones.
    h.window.parameters()->control("period")->setValue(0.05);
    {
        FullDisk full(2048);
        action->trigger();
    }
    QCOMPARE(h.errors.size(), 1);
    QVERIFY2(h.errors.front().contains("File too large"), qPrintable(h.errors.front()));
    QVERIFY(h.window.statusText().startsWith("Nothing was exported"));
    QCOMPARE(contents(board), before);
    // And once the disk has room, it is written.
    action->trigger();
    QCOMPARE(h.errors.size(), 1);
    QVERIFY(contents(board) != before);
    QCOMPARE(contents(board).size(), 3);
}

void TestFailedWrites::controllerCodeOnTheCommandLine() {
    QTemporaryDir dir;
    const QString board = dir.filePath("board");
    QCOMPARE(runCli({"codegen", "--controller", "lqi", "--output", board}).exitCode, 0);
    const QMap<QString, QByteArray> before = contents(board);
    QCOMPARE(before.size(), 3);
    // A full disk: exit 2, the reason, the old files kept, no temporary.
    const Run full = runCliOnFullDisk(
        {"codegen", "--controller", "lqi", "--period", "0.05", "--output", board}, 2);
    QCOMPARE(full.exitCode, 2);
    QVERIFY2(full.err.contains("--output") && full.err.contains("File too large"),
             full.err.constData());
    QCOMPARE(contents(board), before);
    // A folder that cannot be made (a file is in its way).
    writeText(dir.filePath("a-file"), "x");
    const Run blocked =
        runCli({"codegen", "--controller", "lqr", "--output", dir.filePath("a-file/board")});
    QCOMPARE(blocked.exitCode, 2);
    QVERIFY2(blocked.err.contains("a-file"), blocked.err.constData());
    QCOMPARE(readAll(dir.filePath("a-file")), QByteArray("x"));
}

void TestFailedWrites::checkScriptsOnTheCommandLine() {
    QTemporaryDir dir;
    for (const char* format : {"octave", "python"}) {
        const QString path = dir.filePath(QString("kept.") + (format[0] == 'o' ? "m" : "py"));
        writeText(path, "the script before\n");
        const Run full = runCliOnFullDisk({"design", "--format", format, "--output", path}, 4);
        QCOMPARE(full.exitCode, 2);
        QVERIFY2(full.err.contains("File too large"), full.err.constData());
        QCOMPARE(readAll(path), QByteArray("the script before\n"));
        const Run devFull = runCli({"design", "--format", format, "--output", "/dev/full"});
        QCOMPARE(devFull.exitCode, 2);
        QVERIFY2(devFull.err.contains("No space left on device"), devFull.err.constData());
    }
    QCOMPARE(contents(dir.path()).size(), 2); // no temporary left
}

QTEST_MAIN(TestFailedWrites)
#include "test_failed_writes.moc"
