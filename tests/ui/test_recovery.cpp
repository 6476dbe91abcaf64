// Crash recovery (issue 17): a window killed with SIGKILL in the middle of a drag leaves its
// unsaved design behind, and the next start offers it back with its file name and modified
// mark; discarded, restored, saved, undone to the saved state or quit normally, nothing is
// left; a running window's file is never offered; a drag is written at most every few
// seconds; a failed write is said in the window and an unreadable file set aside; a restore
// whose copy cannot be written keeps the old file; a window deleted without a close event
// writes what is pending.
//
// The killed window is this same program started again as a child (ARMTUNE_RECOVERY_CHILD):
// it opens a real MainWindow with recovery on, edits, says when its file is written and waits
// for the kill.

#include "compare.h"
#include "full_disk.h"

#include "atomic_file.h"
#include "design_file.h"
#include "document.h"
#include "main_window.h"
#include "recovery.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QUndoStack>

#include <cstdio>
#include <memory>

using namespace armtune;
using namespace armtune::ui;

namespace {

/// The child's edits: the mass set, then a drag of the length that is still held when the
/// child is killed.
void editLikeAUser(Document* doc) {
    doc->setField("arm.mass", 1.7, false);
    for (double length : {0.9, 1.1, 1.3, 1.35}) {
        doc->setField("arm.length", length, true);
    }
}

/// The design a recovery file holds.
DesignInput keptDesign(const QString& path) {
    const QJsonObject o = QJsonDocument::fromJson(QByteArray::fromStdString(
                                                      readFileLimited(path.toStdString(), 1 << 20)))
                              .object();
    return designFromJson(o.value("design").toString().toStdString());
}

QStringList filesIn(const QString& folder) {
    return QDir(folder).entryList(QDir::Files | QDir::NoDotAndDotDot);
}

/// The child: ARMTUNE_RECOVERY_CHILD = "kill" (edit, report, wait to be killed) or "quit"
/// (edit, report, close the window normally); ARMTUNE_RECOVERY_DIR the folder;
/// ARMTUNE_RECOVERY_FILE the design file to open first (none: untitled).
int runChild(int argc, char** argv) {
    QApplication app(argc, argv);
    const QString mode = qEnvironmentVariable("ARMTUNE_RECOVERY_CHILD");
    MainWindow window;
    window.setErrorSink([](const QString& m) { std::fprintf(stderr, "%s\n", qPrintable(m)); });
    window.setSaveQuestion([] { return QMessageBox::Discard; });
    const QString file = qEnvironmentVariable("ARMTUNE_RECOVERY_FILE");
    if (!file.isEmpty() && !window.openFile(file)) {
        return 3;
    }
    window.enableRecovery(qEnvironmentVariable("ARMTUNE_RECOVERY_DIR"));
    window.recovery()->setDelays(100, 400);
    window.show();
    editLikeAUser(window.document());
    std::printf(
        "DESIGN %s\n",
        QByteArray::fromStdString(designToJson(window.document()->input())).toBase64().constData());
    std::fflush(stdout);
    QTimer poll;
    QObject::connect(&poll, &QTimer::timeout, [&] {
        if (window.recovery()->writeCount() == 0 || !QFile::exists(window.recovery()->path())) {
            return;
        }
        poll.stop();
        std::printf("WRITTEN %s\n", qPrintable(window.recovery()->path()));
        std::fflush(stdout);
        if (mode == QLatin1String("quit")) {
            window.close();
            app.quit();
        }
    });
    poll.start(20);
    return QApplication::exec();
}

/// A child started and run until it says its file is written; then its expected design.
struct Child {
    QProcess process;
    DesignInput expected;
    QString recoveryFile;

    bool start(const QString& mode, const QString& folder, const QString& file) {
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert("ARMTUNE_RECOVERY_CHILD", mode);
        env.insert("ARMTUNE_RECOVERY_DIR", folder);
        env.insert("ARMTUNE_RECOVERY_FILE", file);
        env.insert("QT_QPA_PLATFORM", "offscreen");
        process.setProcessEnvironment(env);
        process.setProcessChannelMode(QProcess::ForwardedErrorChannel);
        process.start(QCoreApplication::applicationFilePath(), {});
        QElapsedTimer clock;
        clock.start();
        QByteArray out;
        while (clock.elapsed() < 60000 && !out.contains("WRITTEN ")) {
            if (!process.waitForReadyRead(1000) && process.state() == QProcess::NotRunning) {
                break;
            }
            out += process.readAllStandardOutput();
        }
        for (const QByteArray& line : out.split('\n')) {
            if (line.startsWith("DESIGN ")) {
                expected = designFromJson(QByteArray::fromBase64(line.mid(7)).toStdString());
            } else if (line.startsWith("WRITTEN ")) {
                recoveryFile = QString::fromLocal8Bit(line.mid(8)).trimmed();
            }
        }
        return !recoveryFile.isEmpty();
    }
    void killHard() {
        process.kill(); // SIGKILL: no destructor, no close event, no flush
        process.waitForFinished(10000);
    }
    /// A window that edited, wrote its file and was killed: what a crash leaves in `folder`.
    bool startAndKill(const QString& folder, const QString& file = QString()) {
        const bool started = start("kill", folder, file);
        killHard();
        return started;
    }
};

/// A window with recovery on in `folder`, answering the recovery question with `restore` and
/// keeping what it was asked.
struct Window {
    explicit Window(const QString& folder, bool restore) {
        window.setErrorSink([](const QString&) {});
        window.setSaveQuestion([] { return QMessageBox::Discard; });
        window.enableRecovery(folder);
        window.setRecoveryQuestion([this, restore](const RecoveredDesign& r) {
            asked.push_back(r);
            return restore;
        });
    }
    MainWindow window;
    std::vector<RecoveredDesign> asked;
};

} // namespace

class TestRecovery : public QObject {
    Q_OBJECT
private slots:
    void theFolderIsInTheDataLocation();
    void killedMidDragIsOffered_data();
    void killedMidDragIsOffered();
    void discardedIsGoneForGood();
    void aNormalQuitLeavesNothing();
    void aRunningWindowIsNotOffered();
    void savedOrUndoneLeavesNothing();
    void aDragIsWrittenAtMostEveryFewSeconds();
    void aFailedWriteIsSaid();
    void anUnreadableFileIsSetAside();
    void aRestoreThatCannotBeKeptKeepsTheOldFile();
    void deletedWithoutClosingWritesWhatIsPending();
};

void TestRecovery::theFolderIsInTheDataLocation() {
    QTemporaryDir home;
    qputenv("XDG_DATA_HOME", home.path().toLocal8Bit());
    const QString name = QCoreApplication::applicationName();
    const QString org = QCoreApplication::organizationName();
    QCoreApplication::setApplicationName("ArmTune");
    QCoreApplication::setOrganizationName("ArmTune");
    QCOMPARE(defaultRecoveryFolder(), home.path() + "/ArmTune/ArmTune/recovery");
    QCoreApplication::setApplicationName(name);
    QCoreApplication::setOrganizationName(org);
    qunsetenv("XDG_DATA_HOME");
}

void TestRecovery::killedMidDragIsOffered_data() {
    QTest::addColumn<bool>("withFile");
    QTest::newRow("a saved design") << true;
    QTest::newRow("untitled") << false;
}

void TestRecovery::killedMidDragIsOffered() {
    QFETCH(bool, withFile);
    QTemporaryDir dir;
    const QString folder = dir.filePath("recovery");
    QString file;
    std::string saved;
    if (withFile) {
        file = dir.filePath("my arm.json");
        writeDesignFile(file.toStdString(), presetInput(Preset::Paper));
        saved = readFileLimited(file.toStdString(), 1 << 20);
    }
    Child child;
    QVERIFY2(child.startAndKill(folder, file), "the child never wrote its recovery file");
    QCOMPARE(child.process.exitStatus(), QProcess::CrashExit);
    QVERIFY(QFile::exists(child.recoveryFile)); // what the kill left
    QCOMPARE(child.expected.arm.mass, 1.7);
    QCOMPARE(child.expected.arm.length, 1.35); // the drag's last value

    Window next(folder, true);
    QCOMPARE(next.window.offerRecovery(), 1);
    QCOMPARE(next.asked.size(), std::size_t(1));
    const RecoveredDesign& asked = next.asked.front();
    QCOMPARE(asked.filePath, withFile ? QFileInfo(file).absoluteFilePath() : QString());
    QCOMPARE(asked.displayName, withFile ? QString("my arm.json") : QString("Untitled"));
    QVERIFY(asked.written.isValid());
    QVERIFY(qAbs(asked.written.secsTo(QDateTime::currentDateTimeUtc())) < 120);
    // The design as it was at the kill, bit for bit, with its name and modified mark.
    const Document* doc = next.window.document();
    QVERIFY(doc->input() == child.expected);
    QCOMPARE(doc->filePath(), withFile ? QFileInfo(file).absoluteFilePath() : QString());
    QVERIFY(doc->isModified());
    QVERIFY(next.window.isWindowModified());
    QVERIFY(next.window.windowTitle().startsWith(asked.displayName + "[*]"));
    QVERIFY(next.window.statusText().contains("Restored the unsaved changes"));
    // The design file itself is as it was saved; the old recovery file is gone, and this
    // window's own holds the restored design.
    if (withFile) {
        QCOMPARE(readFileLimited(file.toStdString(), 1 << 20), saved);
    }
    QVERIFY(!QFile::exists(child.recoveryFile));
    QVERIFY(QFile::exists(next.window.recovery()->path()));
    QVERIFY(keptDesign(next.window.recovery()->path()) == child.expected);
    // Saving it ends the recovery.
    const QString target = dir.filePath("restored.json");
    QVERIFY(next.window.saveFileAs(target));
    QVERIFY(readDesignFile(target.toStdString()) == child.expected);
    QVERIFY(!QFile::exists(next.window.recovery()->path()));
}

void TestRecovery::discardedIsGoneForGood() {
    QTemporaryDir dir;
    const QString folder = dir.filePath("recovery");
    Child child;
    QVERIFY(child.startAndKill(folder));
    {
        Window next(folder, false);
        const DesignInput before = next.window.document()->input();
        QCOMPARE(next.window.offerRecovery(), 0);
        QCOMPARE(next.asked.size(), std::size_t(1));
        QVERIFY(next.window.document()->input() == before); // the design is not touched
        QVERIFY(!next.window.document()->isModified());
        QVERIFY(filesIn(folder).isEmpty()); // its file and its lock are gone
    }
    Window third(folder, true);
    QCOMPARE(third.window.offerRecovery(), 0);
    QVERIFY(third.asked.empty()); // not asked again
}

void TestRecovery::aNormalQuitLeavesNothing() {
    QTemporaryDir dir;
    const QString folder = dir.filePath("recovery");
    Child child;
    QVERIFY(child.start("quit", folder, QString()));
    QVERIFY(child.process.waitForFinished(30000));
    QCOMPARE(child.process.exitStatus(), QProcess::NormalExit);
    QCOMPARE(child.process.exitCode(), 0);
    QVERIFY2(filesIn(folder).isEmpty(), qPrintable(filesIn(folder).join(", ")));
    Window next(folder, true);
    QCOMPARE(next.window.offerRecovery(), 0);
    QVERIFY(next.asked.empty());
}

void TestRecovery::aRunningWindowIsNotOffered() {
    QTemporaryDir dir;
    const QString folder = dir.filePath("recovery");
    Child child;
    QVERIFY(child.start("kill", folder, QString()));
    {
        Window second(folder, true); // a second window while the first one runs
        QCOMPARE(second.window.offerRecovery(), 0);
        QVERIFY(second.asked.empty());
        QVERIFY(QFile::exists(child.recoveryFile)); // untouched
    }
    child.killHard();
    Window third(folder, true);
    QCOMPARE(third.window.offerRecovery(), 1);
    QVERIFY(third.window.document()->input() == child.expected);
}

void TestRecovery::savedOrUndoneLeavesNothing() {
    QTemporaryDir dir;
    const QString folder = dir.filePath("recovery");
    Window w(folder, true);
    w.window.recovery()->setDelays(50, 200);
    const QString path = w.window.recovery()->path();
    Document* doc = w.window.document();
    QVERIFY(!QFile::exists(path)); // nothing to keep yet
    doc->setField("arm.mass", 2.5, false);
    QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(path), 5000);
    doc->undoStack()->undo(); // back to the saved state: nothing to recover
    QVERIFY(!QFile::exists(path));
    doc->undoStack()->redo();
    QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(path), 5000);
    QVERIFY(w.window.saveFileAs(dir.filePath("saved.json")));
    QVERIFY(!QFile::exists(path));
    doc->setField("arm.mass", 3.0, false);
    QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(path), 5000);
    // Another design opened (after Discard) drops the changes and their file.
    QVERIFY(w.window.openFile(dir.filePath("saved.json")));
    QVERIFY(!QFile::exists(path));
    // Closed normally: the lock goes too.
    doc->setField("arm.mass", 3.5, false);
    QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(path), 5000);
    QVERIFY(w.window.close());
    QVERIFY2(filesIn(folder).isEmpty(), qPrintable(filesIn(folder).join(", ")));
}

void TestRecovery::aDragIsWrittenAtMostEveryFewSeconds() {
    QTemporaryDir dir;
    Window w(dir.filePath("recovery"), true);
    RecoveryStore* store = w.window.recovery();
    QCOMPARE(RecoveryStore::kIdleDelayMs, 2000); // the defaults README states
    QCOMPARE(RecoveryStore::kMaxDelayMs, 5000);
    store->setDelays(150, 500);
    Document* doc = w.window.document();
    QElapsedTimer clock;
    clock.start();
    double length = 1.0;
    // A drag that does not pause for 2 s. It ends on a move, with no event processed after
    // it, so the last value is still to be written (a write by the 500 ms timer in a wait
    // after the last move left nothing pending, and the count never rose).
    while (clock.elapsed() < 2000) {
        QTest::qWait(10);
        length += 0.001;
        doc->setField("arm.length", length, true);
    }
    const qint64 dragged = clock.elapsed();
    const int duringDrag = store->writeCount();
    // Written while the drag went on (it never paused for the idle delay), but not at every
    // move: about every 500 ms.
    QVERIFY2(duringDrag >= 1 && duringDrag <= dragged / 500 + 1,
             qPrintable(QString("%1 writes in %2 ms").arg(duringDrag).arg(dragged)));
    QTRY_COMPARE_WITH_TIMEOUT(store->writeCount(), duringDrag + 1, 5000); // once it pauses
    QTest::qWait(400);
    QCOMPARE(store->writeCount(), duringDrag + 1);          // and then no more
    QCOMPARE(keptDesign(store->path()).arm.length, length); // the drag's last value
}

void TestRecovery::aFailedWriteIsSaid() {
    QTemporaryDir dir;
    QFile blocker(dir.filePath("not-a-folder"));
    QVERIFY(blocker.open(QIODevice::WriteOnly));
    blocker.close();
    // A folder that cannot be made (a file is in the way): what a read-only or full disk does
    // to the write, even for root, who may write into a read-only folder.
    Window w(dir.filePath("not-a-folder/recovery"), true);
    w.window.recovery()->setDelays(50, 200);
    w.window.document()->setField("arm.mass", 2.5, false);
    QTRY_VERIFY_WITH_TIMEOUT(w.window.statusText().contains("Crash recovery is not keeping"), 5000);
    QVERIFY2(w.window.statusText().contains("not-a-folder"), qPrintable(w.window.statusText()));
    QCOMPARE(w.window.recovery()->writeCount(), 0);
    // The design goes on: edits, evaluation and Save work.
    QCOMPARE(w.window.document()->input().arm.mass, 2.5);
    QVERIFY(w.window.saveFileAs(dir.filePath("saved.json")));
    QCOMPARE(readDesignFile(dir.filePath("saved.json").toStdString()).arm.mass, 2.5);
}

void TestRecovery::anUnreadableFileIsSetAside() {
    QTemporaryDir dir;
    const QString folder = dir.filePath("recovery");
    QVERIFY(QDir().mkpath(folder));
    QFile bad(folder + "/123-456.json");
    QVERIFY(bad.open(QIODevice::WriteOnly));
    bad.write("{\"format\": \"armtune-recovery\", \"version\": 1, \"design\": \"{\\\"arm\\\"");
    bad.close();
    Window w(folder, true);
    QCOMPARE(w.window.offerRecovery(), 0);
    QVERIFY(w.asked.empty());
    QVERIFY2(w.window.statusText().contains("could not be read"),
             qPrintable(w.window.statusText()));
    QVERIFY(!QFile::exists(folder + "/123-456.json"));
    QVERIFY(QFile::exists(folder + "/123-456.unreadable"));
    Window again(folder, true);
    QCOMPARE(again.window.offerRecovery(), 0);
    QVERIFY(!again.window.statusText().contains("could not be read")); // said once
}

// Restored on a full disk: this window's copy cannot be written, so the crashed session's file
// stays, unchanged, the only copy on disk until the design is saved, and is offered again.
void TestRecovery::aRestoreThatCannotBeKeptKeepsTheOldFile() {
    QTemporaryDir dir;
    const QString folder = dir.filePath("recovery");
    Child child;
    QVERIFY(child.startAndKill(folder));
    const std::string old = readFileLimited(child.recoveryFile.toStdString(), 1 << 20);
    QVERIFY(old.size() > 1024);
    {
        Window next(folder, true);
        {
            // The locks (under 200 bytes) can be written, the copy (over 1 kB) cannot.
            test::FullDisk full(512);
            QCOMPARE(next.window.offerRecovery(), 1);
        }
        QVERIFY(next.window.document()->input() == child.expected);
        QVERIFY(next.window.document()->isModified());
        QVERIFY(!QFile::exists(next.window.recovery()->path()));
        QCOMPARE(readFileLimited(child.recoveryFile.toStdString(), 1 << 20), old);
        QVERIFY2(next.window.statusText().contains("Crash recovery cannot write its copy, so") &&
                     next.window.statusText().contains(QFileInfo(child.recoveryFile).fileName()),
                 qPrintable(next.window.statusText()));
    }
    Window third(folder, false);
    QCOMPARE(third.window.offerRecovery(), 0);
    QCOMPARE(third.asked.size(), std::size_t(1));
    QVERIFY(third.asked.front().input == child.expected);
}

// A window deleted without a close event (the application goes on) writes what is pending,
// for the next start to offer: its store goes before the document it reads (the other way
// round, AddressSanitizer reports a use after free).
void TestRecovery::deletedWithoutClosingWritesWhatIsPending() {
    QTemporaryDir dir;
    const QString folder = dir.filePath("recovery");
    QString path;
    {
        auto w = std::make_unique<Window>(folder, true);
        w->window.recovery()->setDelays(600000, 600000); // nothing written before the delete
        path = w->window.recovery()->path();
        w->window.document()->setField("arm.mass", 2.5, false);
        QTest::qWait(50);
        QVERIFY(!QFile::exists(path));
    }
    QVERIFY(QFile::exists(path));
    QCOMPARE(keptDesign(path).arm.mass, 2.5);
    Window next(folder, true);
    QCOMPARE(next.window.offerRecovery(), 1);
    QCOMPARE(next.window.document()->input().arm.mass, 2.5);
}

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsSet("ARMTUNE_RECOVERY_CHILD")) {
        return runChild(argc, argv);
    }
    QApplication app(argc, argv);
    TestRecovery test;
    return QTest::qExec(&test, argc, argv);
}

#include "test_recovery.moc"
