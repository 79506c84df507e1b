// Atomic writing and whole-file reading: success, replacement, every failure path
// leaving the old file intact and no temporary file behind.
#include "core/Error.h"
#include "io/AtomicFile.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <csignal>
#include <stdexcept>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

using namespace zm;

namespace {

std::string contentOf(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return "<unreadable>";
    return f.readAll().toStdString();
}

/// All entries, hidden ones included (the temporary files are hidden).
QStringList entries(const QString& dir) {
    return QDir(dir).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot, QDir::Name);
}

void writeText(const std::string& path, const std::string& text) {
    writeFileAtomically(path, [&](std::ostream& out) { out << text; });
}

}  // namespace

class TestAtomicFile : public QObject {
    Q_OBJECT

private slots:
    void writesNewFile();
    void overwriteReplacesContentAndKeepsPermissions();
    void largeContentSpansBuffers();
    void throwingWriterLeavesOldContent();
    void failingStreamLeavesOldContent();
    void missingFolderThrows();
    void parentIsAFileThrows();
    void targetIsADirectoryThrows();
    void readOnlyFolderThrows();
    void injectedFailureLeavesOldContent_data();
    void injectedFailureLeavesOldContent();
    void deviceIsNotReplaced();
    void fileSizeLimitIsARealWriteFailure();
    void staleTemporariesAreRemoved();
    void stepsAreCounted();
    void readFileToStringCases();
};

void TestAtomicFile::writesNewFile() {
    QTemporaryDir dir;
    const QString path = dir.filePath("new.txt");
    const mode_t old = ::umask(022);
    writeText(path.toStdString(), "hello\n");
    ::umask(old);
    QCOMPARE(contentOf(path), std::string("hello\n"));
    QCOMPARE(entries(dir.path()), QStringList{"new.txt"});
    struct stat info {};
    QCOMPARE(::stat(path.toLocal8Bit().constData(), &info), 0);
    QCOMPARE(int(info.st_mode & 0777), 0644);  // like fopen(): 0666 minus umask
}

void TestAtomicFile::overwriteReplacesContentAndKeepsPermissions() {
    QTemporaryDir dir;
    const QString path = dir.filePath("f.txt");
    writeText(path.toStdString(), "a much longer old content\n");
    QCOMPARE(::chmod(path.toLocal8Bit().constData(), 0640), 0);
    writeText(path.toStdString(), "new");
    QCOMPARE(contentOf(path), std::string("new"));
    struct stat info {};
    QCOMPARE(::stat(path.toLocal8Bit().constData(), &info), 0);
    QCOMPARE(int(info.st_mode & 0777), 0640);
    QCOMPARE(entries(dir.path()), QStringList{"f.txt"});
}

void TestAtomicFile::largeContentSpansBuffers() {
    QTemporaryDir dir;
    const QString path = dir.filePath("big.bin");
    std::string big;
    for (int i = 0; i < 300000; ++i) big += static_cast<char>(i * 7 % 256);
    writeFileAtomically(path.toStdString(), [&](std::ostream& out) {
        out.write(big.data(), 1000);  // mixed small and large writes
        for (std::size_t i = 1000; i < 2000; ++i) out.put(big[i]);
        out.write(big.data() + 2000, static_cast<std::streamsize>(big.size() - 2000));
    });
    QVERIFY(readFileToString(path.toStdString()) == big);
}

void TestAtomicFile::throwingWriterLeavesOldContent() {
    QTemporaryDir dir;
    const QString path = dir.filePath("keep.txt");
    writeText(path.toStdString(), "old");
    // The writer's own exception comes out unchanged, after part of the data was written.
    QVERIFY_THROWS_EXCEPTION(std::logic_error, writeFileAtomically(path.toStdString(), [](std::ostream& out) {
                                 out << std::string(100000, 'x');
                                 throw std::logic_error("writer gave up");
                             }));
    QCOMPARE(contentOf(path), std::string("old"));
    QCOMPARE(entries(dir.path()), QStringList{"keep.txt"});
}

void TestAtomicFile::failingStreamLeavesOldContent() {
    QTemporaryDir dir;
    const QString path = dir.filePath("keep.txt");
    writeText(path.toStdString(), "old");
    try {
        writeFileAtomically(path.toStdString(), [](std::ostream& out) {
            out << "partial";
            out.setstate(std::ios::badbit);  // as a failed formatting operation would
        });
        QFAIL("no exception");
    } catch (const IoError& e) {
        QCOMPARE(QString::fromStdString(e.file()), path);
    }
    QCOMPARE(contentOf(path), std::string("old"));
    QCOMPARE(entries(dir.path()), QStringList{"keep.txt"});
}

void TestAtomicFile::missingFolderThrows() {
    QTemporaryDir dir;
    const std::string path = dir.filePath("no/such/folder/f.txt").toStdString();
    try {
        writeText(path, "x");
        QFAIL("no exception");
    } catch (const IoError& e) {
        const std::string what = e.what();
        QVERIFY2(what.rfind(path + ": ", 0) == 0, e.what());
        QVERIFY2(what.find("no such file or directory") != std::string::npos, e.what());
    }
    QVERIFY(entries(dir.path()).isEmpty());
}

void TestAtomicFile::parentIsAFileThrows() {
    QTemporaryDir dir;
    writeText(dir.filePath("plain").toStdString(), "x");
    const std::string path = dir.filePath("plain/child.txt").toStdString();
    try {
        writeText(path, "y");
        QFAIL("no exception");
    } catch (const IoError& e) {
        QVERIFY2(std::string(e.what()).find("not a directory") != std::string::npos, e.what());
    }
    QCOMPARE(entries(dir.path()), QStringList{"plain"});
}

void TestAtomicFile::targetIsADirectoryThrows() {
    QTemporaryDir dir;
    QVERIFY(QDir(dir.path()).mkdir("sub"));
    QVERIFY_THROWS_EXCEPTION(IoError, writeText(dir.filePath("sub").toStdString(), "x"));
    QCOMPARE(entries(dir.path()), QStringList{"sub"});
    QVERIFY(QFileInfo(dir.filePath("sub")).isDir());
}

void TestAtomicFile::readOnlyFolderThrows() {
    if (::geteuid() == 0) QSKIP("running as root: permission bits are not enforced, skipping");
    QTemporaryDir dir;
    const QString sub = dir.filePath("ro");
    QVERIFY(QDir(dir.path()).mkdir("ro"));
    writeText((sub + "/f.txt").toStdString(), "old");
    QCOMPARE(::chmod(sub.toLocal8Bit().constData(), 0555), 0);
    bool threw = false;
    try {
        writeText((sub + "/f.txt").toStdString(), "new");
    } catch (const IoError& e) {
        threw = std::string(e.what()).find("permission denied") != std::string::npos;
    }
    ::chmod(sub.toLocal8Bit().constData(), 0755);
    QVERIFY(threw);
    QCOMPARE(contentOf(sub + "/f.txt"), std::string("old"));
    QCOMPARE(entries(sub), QStringList{"f.txt"});
}

// The fault-injection seam simulates what a read-only folder, a full disk or a failing
// device does at each system call, so these paths run even as root (CI).
void TestAtomicFile::injectedFailureLeavesOldContent_data() {
    QTest::addColumn<int>("step");
    QTest::addColumn<int>("error");
    QTest::addColumn<QString>("expected");
    using S = AtomicWriteFault::Step;
    QTest::newRow("open EACCES") << int(S::Open) << EACCES << "cannot create a temporary file in its folder: permission denied";
    QTest::newRow("open ENOSPC") << int(S::Open) << ENOSPC << "cannot create a temporary file in its folder: no space left on device";
    QTest::newRow("write ENOSPC") << int(S::Write) << ENOSPC << "cannot write: no space left on device";
    QTest::newRow("write EIO") << int(S::Write) << EIO << "cannot write: input/output error";
    QTest::newRow("fsync EIO") << int(S::Fsync) << EIO << "cannot write: input/output error";
    QTest::newRow("fsync ENOSPC") << int(S::Fsync) << ENOSPC << "cannot write: no space left on device";
    QTest::newRow("close EDQUOT") << int(S::Close) << EDQUOT << "cannot write: disk quota exceeded";
    QTest::newRow("rename EACCES") << int(S::Rename) << EACCES << "cannot replace the file: permission denied";
    QTest::newRow("rename EXDEV") << int(S::Rename) << EXDEV << "cannot replace the file: invalid cross-device link";
}

void TestAtomicFile::injectedFailureLeavesOldContent() {
    QFETCH(int, step);
    QFETCH(int, error);
    QFETCH(QString, expected);
    QTemporaryDir dir;
    const QString path = dir.filePath("keep.txt");
    writeText(path.toStdString(), "old");
    AtomicWriteFault fault;
    fault.failAt = static_cast<AtomicWriteFault::Step>(step);
    fault.error = error;
    setAtomicWriteFaultForTesting(fault);
    QString message;
    try {
        writeText(path.toStdString(), std::string(300000, 'n'));
    } catch (const IoError& e) {
        message = QString::fromUtf8(e.what());
    }
    setAtomicWriteFaultForTesting({});
    QCOMPARE(message, path + ": " + expected);
    QCOMPARE(contentOf(path), std::string("old"));
    QCOMPARE(entries(dir.path()), QStringList{"keep.txt"});
    writeText(path.toStdString(), "new");  // the seam is off again
    QCOMPARE(contentOf(path), std::string("new"));
}

void TestAtomicFile::deviceIsNotReplaced() {
    // As root, renaming a temporary over /dev/full would replace the device: refused.
    struct stat before {};
    if (::stat("/dev/full", &before) != 0 || !S_ISCHR(before.st_mode)) QSKIP("no /dev/full character device here");
    try {
        writeText("/dev/full", "x");
        QFAIL("no exception");
    } catch (const IoError& e) {
        QCOMPARE(QString::fromUtf8(e.what()),
                 QStringLiteral("/dev/full: cannot write: it is not a regular file (a device, pipe or socket)"));
    }
    struct stat after {};
    QCOMPARE(::stat("/dev/full", &after), 0);
    QVERIFY(S_ISCHR(after.st_mode));
    QVERIFY(after.st_rdev == before.st_rdev);
}

void TestAtomicFile::fileSizeLimitIsARealWriteFailure() {
    // RLIMIT_FSIZE makes write() fail with EFBIG for every user, root included: a real
    // failure in the middle of the data, not a simulated one.
    QTemporaryDir dir;
    const QString path = dir.filePath("big.txt");
    writeText(path.toStdString(), "old");
    struct rlimit saved {};
    QCOMPARE(::getrlimit(RLIMIT_FSIZE, &saved), 0);
    void (*previous)(int) = std::signal(SIGXFSZ, SIG_IGN);
    struct rlimit small = saved;
    small.rlim_cur = 100000;
    QCOMPARE(::setrlimit(RLIMIT_FSIZE, &small), 0);
    QString message;
    try {
        writeText(path.toStdString(), std::string(1 << 20, 'n'));
    } catch (const IoError& e) {
        message = QString::fromUtf8(e.what());
    }
    ::setrlimit(RLIMIT_FSIZE, &saved);
    std::signal(SIGXFSZ, previous);
    QCOMPARE(message, path + ": cannot write: file too large");
    QCOMPARE(contentOf(path), std::string("old"));
    QCOMPARE(entries(dir.path()), QStringList{"big.txt"});
}

void TestAtomicFile::staleTemporariesAreRemoved() {
    QTemporaryDir dir;
    const QString path = dir.filePath("p.zoomorph");
    // What a killed save leaves: PID 2^22+1 exceeds Linux's pid_max limit, so it is dead.
    const QString stale = dir.filePath(".p.zoomorph.tmp-4194305-0-0");
    const QString live = dir.filePath(QStringLiteral(".p.zoomorph.tmp-%1-0-0").arg(::getppid()));
    const QString other = dir.filePath(".q.zoomorph.tmp-4194305-0-0");
    for (const QString& f : {stale, live, other}) writeText(f.toStdString(), "partial");
    writeText(path.toStdString(), "new");
    QCOMPARE(contentOf(path), std::string("new"));
    QCOMPARE(entries(dir.path()), (QStringList{".p.zoomorph.tmp-" + QString::number(::getppid()) + "-0-0",
                                                ".q.zoomorph.tmp-4194305-0-0", "p.zoomorph"}));
}

void TestAtomicFile::stepsAreCounted() {
    QTemporaryDir dir;
    setAtomicWriteFaultForTesting({});
    writeText(dir.filePath("s").toStdString(), std::string(3 * 65536 + 10, 's'));
    // create, 4 write() calls, fsync, close, rename, folder sync
    QCOMPARE(atomicWriteStepsCounted(), 9L);
}

void TestAtomicFile::readFileToStringCases() {
    QTemporaryDir dir;
    const std::string binary("a\0b\r\n\xff", 6);
    writeText(dir.filePath("bin").toStdString(), binary);
    QVERIFY(readFileToString(dir.filePath("bin").toStdString()) == binary);
    writeText(dir.filePath("empty").toStdString(), "");
    QVERIFY(readFileToString(dir.filePath("empty").toStdString()).empty());

    const std::string missing = dir.filePath("missing.txt").toStdString();
    try {
        readFileToString(missing);
        QFAIL("no exception");
    } catch (const IoError& e) {
        QCOMPARE(QString::fromUtf8(e.what()), QString::fromStdString(missing + ": file does not exist"));
    }
    try {
        readFileToString(dir.path().toStdString());
        QFAIL("no exception");
    } catch (const IoError& e) {
        QVERIFY2(std::string(e.what()).find("is a directory") != std::string::npos, e.what());
    }
}

QTEST_GUILESS_MAIN(TestAtomicFile)
#include "test_atomic_file.moc"
