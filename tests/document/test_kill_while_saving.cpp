// Crash-safe saving, tested by killing a saving process (issue 8): zm_save_helper saves a
// real project file of a few MB (ProjectFile + the atomic writer) and is ended
//  - deterministically at every step of the write (the writer's test-only exit-at-step
//    seam: after the temporary is created, after each write() call, fsync, close, rename,
//    folder sync), and
//  - by SIGKILL at 50 delays spread over 0–0.4 s while it saves in a loop.
// After each end the project file must be exactly the old or exactly the new project
// (byte for byte, and it loads), the only other entries are hidden temporaries that are
// never taken for the project, and the next save removes them.
#include "ProjectFixture.h"

#include "document/ProjectFile.h"
#include "io/AtomicFile.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QProcess>
#include <QRandomGenerator>
#include <QTemporaryDir>
#include <QThread>
#include <QtTest>

using namespace zm;

namespace {

QByteArray fileBytes(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

QStringList entries(const QString& dir) {
    return QDir(dir).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot, QDir::Name);
}

}  // namespace

class TestKillWhileSaving : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void exitAtEveryStep();
    void sigkillAtSpreadDelays();

private:
    /// Which of the two variants `path` holds (0/1); fails the test for anything else.
    int checkOldOrNew(const QString& path);
    void checkLitter(const QString& dir, const QString& name);

    QString helper_;
    QByteArray expected_[2];
};

void TestKillWhileSaving::initTestCase() {
    helper_ = QCoreApplication::applicationDirPath() + QStringLiteral("/zm_save_helper");
    QVERIFY2(QFileInfo(helper_).isExecutable(), qPrintable(helper_ + " is missing"));
    // serializeProject ignores the path for library shapes, so one expectation fits all folders.
    for (int v = 0; v < 2; ++v) {
        expected_[v] = doc::serializeProject(testfixture::project(v, testfixture::kSaveGridSide), QString());
        QVERIFY(expected_[v].size() > 2'000'000);  // spans ~40 write() calls of 64 KiB
    }
    QVERIFY(expected_[0] != expected_[1]);
}

int TestKillWhileSaving::checkOldOrNew(const QString& path) {
    const QByteArray bytes = fileBytes(path);
    const int which = bytes == expected_[0] ? 0 : bytes == expected_[1] ? 1 : -1;
    if (which < 0) {
        QTest::qFail(qPrintable(QStringLiteral("%1 is neither project (%2 bytes)").arg(path).arg(bytes.size())), __FILE__, __LINE__);
        return -1;
    }
    // It also loads as that project (loadProject, as File > Open does).
    const doc::ProjectContents c = doc::loadProject(path, testfixture::cubeResolver());
    if (!c.result || c.result->seed != static_cast<std::uint64_t>(which + 1) || c.shapes.size() != 2) {
        QTest::qFail("the project loads with other contents", __FILE__, __LINE__);
        return -1;
    }
    return which;
}

void TestKillWhileSaving::checkLitter(const QString& dir, const QString& name) {
    for (const QString& e : entries(dir)) {
        if (e == name) continue;
        // A killed save's temporary: hidden, named after the project, never "*.zoomorph".
        QVERIFY2(e.startsWith(QLatin1Char('.') + name + QStringLiteral(".tmp-")), qPrintable(e));
        QVERIFY(!e.endsWith(QStringLiteral(".zoomorph")));
    }
    // What File > Open and the recovery scan list ("*.zoomorph", "session-*.zoomorph"),
    // hidden files included: only the project.
    QCOMPARE(QDir(dir).entryList({QStringLiteral("*.zoomorph")}, QDir::Files | QDir::Hidden), QStringList{name});
}

void TestKillWhileSaving::exitAtEveryStep() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("p.zoomorph"));
    // The number of steps of one save of this project.
    QProcess count;
    count.start(helper_, {dir.filePath(QStringLiteral("count.zoomorph")), QStringLiteral("1")});
    QVERIFY(count.waitForFinished(60000));
    QCOMPARE(count.exitCode(), 0);
    const QByteArray out = count.readAllStandardOutput().trimmed();
    QVERIFY2(out.startsWith("steps "), out.constData());
    const long steps = out.mid(6).toLong();
    QVERIFY2(steps > 30, out.constData());  // create, the write() calls, fsync, close, rename, sync
    QFile::remove(dir.filePath(QStringLiteral("count.zoomorph")));

    int olds = 0, news = 0, litter = 0;
    for (long k = 1; k <= steps; ++k) {
        doc::saveProject(testfixture::project(0, testfixture::kSaveGridSide), path);  // the old project
        QProcess p;
        p.start(helper_, {path, QStringLiteral("1"), QStringLiteral("--exit-at-step"), QString::number(k)});
        QVERIFY(p.waitForFinished(60000));
        QCOMPARE(p.exitCode(), kExitedAtStep);
        const int which = checkOldOrNew(path);
        // The rename (step steps-1) is the one moment the new project appears.
        QCOMPARE(which, k >= steps - 1 ? 1 : 0);
        (which ? news : olds)++;
        checkLitter(dir.path(), QStringLiteral("p.zoomorph"));
        if (entries(dir.path()).size() > 1) ++litter;
    }
    qInfo("%ld exits: %d left the old project, %d the new one, %d left a temporary", steps, olds, news, litter);
    QVERIFY(litter >= steps - 2);  // every exit before the rename leaves its temporary
    doc::saveProject(testfixture::project(0, testfixture::kSaveGridSide), path);
    QCOMPARE(entries(dir.path()), QStringList{QStringLiteral("p.zoomorph")});  // the next save cleans up
}

void TestKillWhileSaving::sigkillAtSpreadDelays() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("p.zoomorph"));
    doc::saveProject(testfixture::project(0, testfixture::kSaveGridSide), path);
    QRandomGenerator random(8);  // fixed: a failure can be replayed
    int olds = 0, news = 0, litter = 0;
    const int kills = 50;
    for (int i = 0; i < kills; ++i) {
        QProcess p;
        p.start(helper_, {path, QStringLiteral("--loop")});
        QVERIFY(p.waitForReadyRead(60000));  // "ready": the projects are built, saving starts
        // Spread over the first few saves (one save takes tens of milliseconds here).
        QThread::usleep(random.bounded(400000));
        p.kill();  // SIGKILL
        QVERIFY(p.waitForFinished(60000));
        QVERIFY(p.exitStatus() == QProcess::CrashExit);
        const int which = checkOldOrNew(path);
        QVERIFY(which >= 0);
        (which ? news : olds)++;
        checkLitter(dir.path(), QStringLiteral("p.zoomorph"));
        if (entries(dir.path()).size() > 1) ++litter;
    }
    qInfo("%d SIGKILLs: %d left variant 0, %d variant 1, %d found a temporary beside it", kills, olds, news, litter);
}

QTEST_GUILESS_MAIN(TestKillWhileSaving)
#include "test_kill_while_saving.moc"
