#include "document/Autosave.h"

#include "document/ProjectDocument.h"
#include "document/ProjectFile.h"

#include "io/AtomicFile.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QLockFile>
#include <QStandardPaths>
#include <QTimer>
#include <QUndoStack>

#include <atomic>

namespace zm::doc {

namespace {
constexpr int kDefaultIntervalMs = 5 * 60 * 1000;
std::atomic<int> sessionCounter{0};

QString lockPathFor(const QString& recoveryFile) { return recoveryFile + QStringLiteral(".lock"); }
}  // namespace

QString Autosave::defaultDirectory() {
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/recovery");
}

Autosave::Autosave(ProjectDocument* document, const QString& directory, QObject* parent)
    : QObject(parent), doc_(document), dir_(directory), timer_(new QTimer(this)) {
    QDir().mkpath(dir_);
    file_ = QDir(dir_).filePath(QStringLiteral("session-%1-%2.%3")
                                    .arg(QCoreApplication::applicationPid())
                                    .arg(sessionCounter.fetch_add(1))
                                    .arg(QLatin1String(kProjectExtension)));
    lock_ = std::make_unique<QLockFile>(lockPathFor(file_));
    lock_->setStaleLockTime(0);  // only a dead owner makes the lock stale, not its age
    lock_->tryLock(0);
    timer_->setInterval(kDefaultIntervalMs);
    connect(timer_, &QTimer::timeout, this, [this] { saveNow(); });
    timer_->start();
    connect(doc_->undoStack(), &QUndoStack::indexChanged, this, &Autosave::documentChanged);
    connect(doc_, &ProjectDocument::contentsReset, this, &Autosave::documentChanged);
    // A suggested annotation is saved with the project: one that arrives is worth recovering.
    connect(doc_, &ProjectDocument::suggestionChanged, this, &Autosave::documentChanged);
}

Autosave::~Autosave() = default;

void Autosave::setIntervalMs(int ms) {
    if (ms <= 0) {
        timer_->stop();
        return;
    }
    timer_->setInterval(ms);
    timer_->start();
}

int Autosave::intervalMs() const { return timer_->isActive() ? timer_->interval() : 0; }

void Autosave::documentChanged() { dirty_ = true; }

bool Autosave::saveNow(bool force) {
    if (!force && !dirty_) return true;
    if (!force && !doc_->isModified()) {
        // Nothing unsaved: no recovery needed.
        discard();
        dirty_ = false;
        return true;
    }
    RecoveryInfo info{doc_->filePath(), QDateTime::currentDateTime()};
    const QByteArray bytes = serializeProject(doc_->contents(), doc_->filePath(), &info);
    try {
        writeFileAtomically(QFile::encodeName(file_).toStdString(),
                            [&](std::ostream& out) { out.write(bytes.constData(), bytes.size()); });
    } catch (const std::exception& e) {
        error_ = QString::fromUtf8(e.what());
        emit failed(error_);
        return false;
    }
    dirty_ = false;
    error_.clear();
    emit autosaved(file_);
    return true;
}

void Autosave::discard() { QFile::remove(file_); }

QStringList Autosave::orphanedRecoveryFiles(const QString& directory) {
    QStringList out;
    const QDir dir(directory);
    const QStringList files = dir.entryList({QStringLiteral("session-*.") + QLatin1String(kProjectExtension)}, QDir::Files,
                                            QDir::Time);
    for (const QString& name : files) {
        const QString path = dir.filePath(name);
        QLockFile lock(lockPathFor(path));
        lock.setStaleLockTime(0);
        // Acquirable = no live session owns it (a crashed owner's lock is stale and
        // QLockFile takes it over).
        if (lock.tryLock(0)) {
            lock.unlock();
            out << path;
        }
    }
    return out;
}

void Autosave::removeRecoveryFile(const QString& path) {
    QFile::remove(path);
    QFile::remove(lockPathFor(path));
}

}  // namespace zm::doc
