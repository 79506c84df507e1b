// A failed save keeps the user's data (issue 8): injected failures (the atomic writer's
// test-only seam: ENOSPC, EACCES, EIO at open, write, fsync, close and rename — so the
// paths run even as root, where a read-only folder does not fail) and real ones (a
// folder that is a file, /dev/full, a file size limit). Each time: the error names the
// file and the cause, the file on disk is the last saved project, and the document keeps
// its edits in memory and stays modified (what File > Save does: MainWindow::saveProjectAs
// marks the document saved only after saveProject returned).
#include "ProjectFixture.h"

#include "document/ProjectDocument.h"
#include "document/ProjectFile.h"
#include "core/Error.h"
#include "io/AtomicFile.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include <csignal>
#include <sys/resource.h>

using namespace zm;

namespace {

QStringList entries(const QString& dir) {
    return QDir(dir).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot, QDir::Name);
}

/// The save of File > Save: true and marked saved, or false with the message.
bool save(doc::ProjectDocument& d, const QString& path, QString* message) {
    try {
        doc::saveProject(d.contents(), path);
    } catch (const std::exception& e) {
        *message = QString::fromUtf8(e.what());
        return false;
    }
    d.markSaved(path);
    return true;
}

}  // namespace

class TestSaveFaults : public QObject {
    Q_OBJECT

private slots:
    void injectedFailureKeepsTheDocument_data();
    void injectedFailureKeepsTheDocument();
    void realFailuresKeepTheDocument();

private:
    /// A saved document with one more edit (weight 7) not saved yet.
    void prepare(doc::ProjectDocument& d, const QString& path);
    void checkKept(doc::ProjectDocument& d, const QString& path);
};

void TestSaveFaults::prepare(doc::ProjectDocument& d, const QString& path) {
    const doc::ProjectContents c = testfixture::project(0, 60);
    d.setContents(c, QString());
    QString message;
    QVERIFY2(save(d, path, &message), qPrintable(message));
    QVERIFY(!d.isModified());
    QVERIFY(d.setWeight(QStringLiteral("registration"), 7.0));
    QVERIFY(d.isModified());
}

void TestSaveFaults::checkKept(doc::ProjectDocument& d, const QString& path) {
    QVERIFY(d.isModified());
    QCOMPARE(d.weight(QStringLiteral("registration")), 7.0);  // the edit is still in memory
    QVERIFY(d.result() && d.result()->mesh.faceCount() == 2 * 59 * 59);
    QCOMPARE(d.undoStack()->count(), 1);                       // and still undoable
    const doc::ProjectContents onDisk = doc::loadProject(path, testfixture::cubeResolver());
    QCOMPARE(onDisk.weights.value(QStringLiteral("registration")), 1.0);  // the last saved project
    QVERIFY(onDisk.result && onDisk.result->mesh.faceCount() == 2 * 59 * 59);
}

void TestSaveFaults::injectedFailureKeepsTheDocument_data() {
    QTest::addColumn<int>("step");
    QTest::addColumn<int>("error");
    QTest::addColumn<QString>("cause");
    using S = AtomicWriteFault::Step;
    QTest::newRow("read-only folder (open EACCES)") << int(S::Open) << EACCES << "permission denied";
    QTest::newRow("disk full at open") << int(S::Open) << ENOSPC << "no space left on device";
    QTest::newRow("disk full while writing") << int(S::Write) << ENOSPC << "no space left on device";
    QTest::newRow("device error at fsync") << int(S::Fsync) << EIO << "input/output error";
    QTest::newRow("disk full at fsync") << int(S::Fsync) << ENOSPC << "no space left on device";
    QTest::newRow("quota at close") << int(S::Close) << EDQUOT << "disk quota exceeded";
    QTest::newRow("rename refused") << int(S::Rename) << EACCES << "permission denied";
}

void TestSaveFaults::injectedFailureKeepsTheDocument() {
    QFETCH(int, step);
    QFETCH(int, error);
    QFETCH(QString, cause);
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("work.zoomorph"));
    doc::ProjectDocument d;
    prepare(d, path);
    AtomicWriteFault fault;
    fault.failAt = static_cast<AtomicWriteFault::Step>(step);
    fault.error = error;
    setAtomicWriteFaultForTesting(fault);
    QString message;
    const bool saved = save(d, path, &message);
    setAtomicWriteFaultForTesting({});
    QVERIFY(!saved);
    QVERIFY2(message.startsWith(path + QStringLiteral(": ")), qPrintable(message));
    QVERIFY2(message.endsWith(cause), qPrintable(message));
    checkKept(d, path);
    QCOMPARE(entries(dir.path()), QStringList{QStringLiteral("work.zoomorph")});
    // Once the disk is fine again, the same document saves.
    QVERIFY2(save(d, path, &message), qPrintable(message));
    QVERIFY(!d.isModified());
    QCOMPARE(doc::loadProject(path, testfixture::cubeResolver()).weights.value(QStringLiteral("registration")), 7.0);
}

void TestSaveFaults::realFailuresKeepTheDocument() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("work.zoomorph"));
    doc::ProjectDocument d;
    prepare(d, path);
    QString message;

    // Save As into a "folder" that is a file.
    const QString underFile = path + QStringLiteral("/inside.zoomorph");
    QVERIFY(!save(d, underFile, &message));
    QVERIFY2(message.startsWith(underFile + QStringLiteral(": ")) && message.endsWith(QStringLiteral("not a directory")),
             qPrintable(message));
    checkKept(d, path);

    // Save As onto a device: refused, the device stays (as root a rename would replace it).
    if (QFileInfo(QStringLiteral("/dev/full")).exists()) {
        QVERIFY(!save(d, QStringLiteral("/dev/full"), &message));
        QCOMPARE(message, QStringLiteral("/dev/full: cannot write: it is not a regular file (a device, pipe or socket)"));
        checkKept(d, path);
    }

    // A real write failure in the middle of the data: a file size limit (EFBIG, root too).
    struct rlimit saved {};
    QCOMPARE(::getrlimit(RLIMIT_FSIZE, &saved), 0);
    void (*previous)(int) = std::signal(SIGXFSZ, SIG_IGN);
    struct rlimit small = saved;
    small.rlim_cur = 100000;  // the project is ~230 KB
    QCOMPARE(::setrlimit(RLIMIT_FSIZE, &small), 0);
    const bool wrote = save(d, path, &message);
    ::setrlimit(RLIMIT_FSIZE, &saved);
    std::signal(SIGXFSZ, previous);
    QVERIFY(!wrote);
    QCOMPARE(message, path + QStringLiteral(": cannot write: file too large"));
    checkKept(d, path);
    QCOMPARE(entries(dir.path()), QStringList{QStringLiteral("work.zoomorph")});
}

QTEST_GUILESS_MAIN(TestSaveFaults)
#include "test_save_faults.moc"
