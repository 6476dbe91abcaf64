#pragma once

#include "design_input.h"

#include <QDateTime>
#include <QElapsedTimer>
#include <QLockFile>
#include <QObject>
#include <QString>
#include <QTimer>

#include <memory>
#include <vector>

/// @file
/// Crash recovery (README "Crash recovery"): while a design has unsaved changes, a copy of it
/// is kept in a recovery file, so that a crash, a kill or a power cut loses a few seconds of
/// tuning at most; the next start offers it back.

namespace armtune::ui {

class Document;

/// What a recovery file holds: the design as it was, the file it belongs to (empty when
/// untitled), the name the window showed, and when it was written.
struct RecoveredDesign {
    QString recoveryPath; ///< the recovery file itself
    DesignInput input;
    QString filePath;
    QString displayName;
    QDateTime written;
};

/// The folder of the recovery files: "recovery" in the application's data location
/// (QStandardPaths::AppDataLocation, e.g. ~/.local/share/ArmTune/ArmTune/recovery).
QString defaultRecoveryFolder();

/// Keeps the recovery file of one window's Document. Each process has its own file,
/// `<pid>.json`, beside a lock `<pid>.lock` it holds while it runs (QLockFile): a file whose
/// lock can be taken belongs to a process that is gone, and only those are offered. The file
/// is written atomically a short while after the last change (idle delay) and, during a drag
/// that goes on, at most every `maxDelay`; it is removed as soon as the document has no
/// unsaved changes (saved, undone to the saved state, discarded, another design opened) and
/// on a normal quit (discard()).
class RecoveryStore : public QObject {
    Q_OBJECT
public:
    /// The defaults: written 2 s after the last change, and at least every 5 s while changes
    /// go on.
    static constexpr int kIdleDelayMs = 2000;
    static constexpr int kMaxDelayMs = 5000;
    /// The largest recovery file read back (a design file is at most 1 MiB).
    static constexpr qint64 kMaxRecoveryBytes = 2 << 20;

    RecoveryStore(Document* document, const QString& folder, QObject* parent = nullptr);
    ~RecoveryStore() override;

    /// This process's recovery file (it exists only while there is something to recover).
    QString path() const { return m_path; }
    /// The delays (tests shorten them).
    void setDelays(int idleMs, int maxMs);
    /// Writes now if a write is pending (also what the timers call). False when the last write
    /// failed: this window's file does not hold its unsaved changes.
    bool flush();
    /// A normal quit: removes this process's file and stops writing.
    void discard();
    /// How many times the file was written, for tests and the soak.
    int writeCount() const { return m_writes; }

    /// The recovery files of processes that are gone, newest first; a file that cannot be read
    /// is reported in `problems` (one sentence each) and set aside as `<name>.unreadable`. Each one
    /// found is locked for this process until release() is called for it, so that two
    /// windows started together do not both offer it.
    std::vector<RecoveredDesign> findOrphans(QStringList* problems = nullptr);
    /// Removes an orphan's file (after it was restored or discarded), or keeps it when
    /// `keepFile` (restored, but this window's own copy could not be written), and its lock.
    void release(const RecoveredDesign& orphan, bool keepFile = false);

signals:
    /// A write of the recovery file failed: the message names the file and the system's
    /// reason. Sent at every failed write.
    void writeFailed(const QString& message);
    /// A write succeeded after a failure.
    void writeRecovered();

private:
    void changed();
    void write();
    void remove();

    Document* m_document;
    QString m_folder;
    QString m_path;
    std::unique_ptr<QLockFile> m_lock;
    /// The orphans' locks this process holds until they are released.
    std::vector<std::pair<QString, std::unique_ptr<QLockFile>>> m_orphanLocks;
    QTimer m_idle;
    QTimer m_max;
    bool m_pending = false;
    bool m_failed = false;
    bool m_discarded = false;
    int m_writes = 0;
};

} // namespace armtune::ui
