#include "recovery.h"

#include "atomic_file.h"
#include "design_file.h"
#include "document.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStandardPaths>

#include <algorithm>

namespace armtune::ui {

namespace {
constexpr const char* kRecoveryFormat = "armtune-recovery";
constexpr int kRecoveryVersion = 1;

/// Reads one recovery file; throws std::runtime_error with the reason.
RecoveredDesign readRecovery(const QString& path) {
    const std::string text = readFileLimited(
        path.toStdString(), static_cast<std::size_t>(RecoveryStore::kMaxRecoveryBytes));
    QJsonParseError error{};
    const QJsonDocument doc = QJsonDocument::fromJson(QByteArray::fromStdString(text), &error);
    if (error.error != QJsonParseError::NoError || !doc.isObject()) {
        throw std::runtime_error("not JSON: " + error.errorString().toStdString());
    }
    const QJsonObject o = doc.object();
    if (o.value("format").toString() != QLatin1String(kRecoveryFormat) ||
        o.value("version").toInt() != kRecoveryVersion) {
        throw std::runtime_error("not a version 1 armtune-recovery file");
    }
    RecoveredDesign r;
    r.recoveryPath = path;
    // The design is kept as the very text Save writes, so it comes back bit for bit and
    // passes the design file's own checks.
    r.input = designFromJson(o.value("design").toString().toStdString());
    r.filePath = o.value("file").toString();
    r.displayName = o.value("name").toString();
    r.written = QDateTime::fromString(o.value("written").toString(), Qt::ISODateWithMs);
    if (!r.written.isValid()) {
        r.written = QFileInfo(path).lastModified();
    }
    return r;
}
} // namespace

QString defaultRecoveryFolder() {
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) +
           QStringLiteral("/recovery");
}

RecoveryStore::RecoveryStore(Document* document, const QString& folder, QObject* parent)
    : QObject(parent), m_document(document), m_folder(folder) {
    // The process ID with the start time: a process after a reboot may get the ID of one that
    // crashed before it, and must not write over that one's file before it was offered.
    const QString base = QStringLiteral("%1/%2-%3")
                             .arg(folder)
                             .arg(QCoreApplication::applicationPid())
                             .arg(QDateTime::currentMSecsSinceEpoch());
    m_path = base + QStringLiteral(".json");
    m_lock = std::make_unique<QLockFile>(base + QStringLiteral(".lock"));
    m_idle.setSingleShot(true);
    m_max.setSingleShot(true);
    setDelays(kIdleDelayMs, kMaxDelayMs);
    connect(&m_idle, &QTimer::timeout, this, &RecoveryStore::flush);
    connect(&m_max, &QTimer::timeout, this, &RecoveryStore::flush);
    connect(document, &Document::inputChanged, this, &RecoveryStore::changed);
    connect(document, &Document::titleChanged, this, &RecoveryStore::changed);
}

RecoveryStore::~RecoveryStore() {
    // Destroyed without a normal quit (the window deleted while the application goes on):
    // what is pending is written, and the file stays for the next start to offer.
    if (!m_discarded) {
        flush();
    }
    if (m_lock->isLocked()) {
        m_lock->unlock();
    }
}

void RecoveryStore::setDelays(int idleMs, int maxMs) {
    m_idle.setInterval(idleMs);
    m_max.setInterval(std::max(idleMs, maxMs));
}

void RecoveryStore::changed() {
    if (m_discarded) {
        return;
    }
    if (!m_document->isModified()) {
        m_pending = false;
        m_idle.stop();
        m_max.stop();
        remove();
        return;
    }
    m_pending = true;
    m_idle.start(); // restarted by every change: written once the edits pause
    if (!m_max.isActive()) {
        m_max.start(); // not restarted: a drag that goes on is written every maxDelay
    }
}

bool RecoveryStore::flush() {
    if (m_pending) {
        m_pending = false;
        m_idle.stop();
        m_max.stop();
        write();
    }
    return !m_failed;
}

void RecoveryStore::write() {
    if (m_discarded || !m_document->isModified()) {
        return;
    }
    QString problem;
    if (!QDir().mkpath(m_folder)) {
        problem = tr("the folder %1 cannot be made").arg(QDir::toNativeSeparators(m_folder));
    } else if (!m_lock->isLocked() && !m_lock->tryLock(0)) {
        problem = tr("its lock %1 cannot be taken (error %2)")
                      .arg(QDir::toNativeSeparators(m_path.chopped(5) + QStringLiteral(".lock")))
                      .arg(int(m_lock->error()));
    } else {
        QJsonObject o;
        o.insert("format", QLatin1String(kRecoveryFormat));
        o.insert("version", kRecoveryVersion);
        o.insert("pid", QCoreApplication::applicationPid());
        const QString file = m_document->filePath();
        o.insert("file", file.isEmpty() ? QString() : QFileInfo(file).absoluteFilePath());
        o.insert("name", m_document->displayName());
        o.insert("written", QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs));
        o.insert("design", QString::fromStdString(designToJson(m_document->input())));
        try {
            writeFileAtomically(m_path.toStdString(),
                                QJsonDocument(o).toJson(QJsonDocument::Indented).toStdString());
        } catch (const std::exception& e) {
            problem = QString::fromUtf8(e.what());
        }
    }
    if (!problem.isEmpty()) {
        m_failed = true;
        emit writeFailed(tr("the recovery file %1 was not written: %2")
                             .arg(QDir::toNativeSeparators(m_path), problem));
        return;
    }
    ++m_writes;
    if (m_failed) {
        m_failed = false;
        emit writeRecovered();
    }
}

void RecoveryStore::remove() {
    if (QFileInfo::exists(m_path)) {
        QFile::remove(m_path);
    }
}

void RecoveryStore::discard() {
    m_discarded = true;
    m_pending = false;
    m_idle.stop();
    m_max.stop();
    remove();
    if (m_lock->isLocked()) {
        m_lock->unlock();
    }
}

std::vector<RecoveredDesign> RecoveryStore::findOrphans(QStringList* problems) {
    std::vector<RecoveredDesign> found;
    const QDir dir(m_folder);
    const QString own = QFileInfo(m_path).fileName();
    for (const QString& name : dir.entryList({QStringLiteral("*.json")}, QDir::Files)) {
        if (name == own) {
            continue;
        }
        const QString base = dir.filePath(name.chopped(5));
        auto lock = std::make_unique<QLockFile>(base + QStringLiteral(".lock"));
        lock->setStaleLockTime(0); // stale only when its process is gone, never by age
        if (!lock->tryLock(0)) {
            continue; // its process runs (or another window is offering it right now)
        }
        try {
            found.push_back(readRecovery(dir.filePath(name)));
            m_orphanLocks.emplace_back(found.back().recoveryPath, std::move(lock));
        } catch (const std::exception& e) {
            // Set aside, so that it is said once and stays for whoever wants to look at it.
            const QString aside = base + QStringLiteral(".unreadable");
            QFile::remove(aside);
            QFile::rename(dir.filePath(name), aside);
            if (problems) {
                *problems << tr("A recovery file could not be read (%1); it was kept as %2.")
                                 .arg(QString::fromUtf8(e.what()), QDir::toNativeSeparators(aside));
            }
        }
    }
    // A lock without a file: a process that was killed before it had anything to keep.
    for (const QString& name : dir.entryList({QStringLiteral("*.lock")}, QDir::Files)) {
        const QString base = dir.filePath(name.chopped(5));
        if (QFileInfo::exists(base + QStringLiteral(".json")) ||
            base + QStringLiteral(".json") == m_path) {
            continue;
        }
        QLockFile lock(dir.filePath(name));
        lock.setStaleLockTime(0);
        if (lock.tryLock(0)) {
            lock.unlock(); // removes it
        }
    }
    std::sort(found.begin(), found.end(), [](const RecoveredDesign& a, const RecoveredDesign& b) {
        return a.written > b.written;
    });
    return found;
}

void RecoveryStore::release(const RecoveredDesign& orphan, bool keepFile) {
    if (!keepFile) {
        QFile::remove(orphan.recoveryPath);
    }
    for (auto it = m_orphanLocks.begin(); it != m_orphanLocks.end(); ++it) {
        if (it->first == orphan.recoveryPath) {
            it->second->unlock();
            m_orphanLocks.erase(it);
            return;
        }
    }
}

} // namespace armtune::ui
