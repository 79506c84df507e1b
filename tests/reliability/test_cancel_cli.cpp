// Long operations honour cancel (issue 8): each long operation of the CLI is started on
// default-library shapes (for indexing: the exported library), interrupted with SIGINT (what Ctrl-C sends; the workstation's
// Cancel button sets the same engine flag) while it is in the stage under test, and must
// stop with "cancelled" / "interrupted" and exit status 130 without writing its output.
// The latency from the signal to the exit is printed (not asserted: the machine may be
// loaded); the figures measured are in docs/reliability.md and docs/benchmarks.md.
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QProcess>
#include <QTemporaryDir>
#include <QThread>
#include <QtTest>

#include <csignal>

namespace {

struct Run {
    QString output;  ///< stdout and stderr
    int exitCode = -1;
    double latencySeconds = -1;  ///< from SIGINT to the exit
    bool reachedStage = false;
};

/// Starts the CLI, waits until `stage` appears in its output, waits `delayMs` more (to land
/// inside the stage), sends SIGINT and waits for the exit.
Run interrupt(const QStringList& args, const QString& stage, int delayMs) {
    Run r;
    QProcess p;
    p.setProcessChannelMode(QProcess::MergedChannels);
    p.start(QStringLiteral(ZM_CLI), args);
    if (!p.waitForStarted(30000)) return r;
    QElapsedTimer waited;
    waited.start();
    while (!r.output.contains(stage) && p.state() == QProcess::Running && waited.elapsed() < 240000) {
        p.waitForReadyRead(100);
        r.output += QString::fromUtf8(p.readAll());
    }
    r.reachedStage = r.output.contains(stage) && p.state() == QProcess::Running;
    if (!r.reachedStage) {
        p.kill();
        p.waitForFinished(30000);
        r.output += QString::fromUtf8(p.readAll());
        return r;
    }
    QThread::msleep(static_cast<unsigned long>(delayMs));
    QElapsedTimer latency;
    latency.start();
    ::kill(static_cast<pid_t>(p.processId()), SIGINT);
    p.waitForFinished(120000);
    r.latencySeconds = latency.nsecsElapsed() / 1e9;
    r.output += QString::fromUtf8(p.readAll());
    r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    return r;
}

}  // namespace

class TestCancelCli : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void designStages_data();
    void designStages();
    void libraryIndex();

private:
    QTemporaryDir dir_;
};

void TestCancelCli::initTestCase() {
    QVERIFY(QFileInfo(QStringLiteral(ZM_CLI)).isExecutable());
    QVERIFY(dir_.isValid());
}

void TestCancelCli::designStages_data() {
    QTest::addColumn<QStringList>("extra");
    QTest::addColumn<QString>("stage");
    QTest::addColumn<int>("delayMs");
    // A search that would run for minutes; a refinement of 1000 generations; a merge and
    // a smoothing after a minimal search and refinement.
    // Does not poll the flag (proxies, deformation model): ended by the one-second alarm.
    QTest::newRow("problem preparation") << QStringList{} << "[prepare]" << 0;
    QTest::newRow("correspondence search") << QStringList{"--search-nodes", "100000", "--search-seconds", "1000"}
                                           << "[search]" << 500;
    QTest::newRow("CMA-ES refinement") << QStringList{"--search-nodes", "2", "--generations", "1000"}
                                       << "[refine] generation" << 500;
    QTest::newRow("volumetric merge (volumes)") << QStringList{"--search-nodes", "2", "--generations", "1"} << "[merge]" << 0;
    QTest::newRow("volumetric merge (seam smoothing)") << QStringList{"--search-nodes", "2", "--generations", "1"}
                                                       << "[merge] seam smoothing" << 0;
    QTest::newRow("smoothing (Loop, 3 levels)")
        << QStringList{"--search-nodes", "2", "--generations", "1", "--smooth-levels", "3"} << "[smooth]" << 100;
    // Later: inside the third level (0.15 M → 2.4 M → 9.7 M faces).
    QTest::newRow("smoothing, third level")
        << QStringList{"--search-nodes", "2", "--generations", "1", "--smooth-levels", "3"} << "[smooth]" << 4000;
}

void TestCancelCli::designStages() {
    QFETCH(QStringList, extra);
    QFETCH(QString, stage);
    QFETCH(int, delayMs);
    const QString out = dir_.filePath(QStringLiteral("result.ply"));
    QStringList args{"design", "--base", "chair", "--animal", "dog", "-o", out, "--seed", "3"};
    args += extra;
    const Run r = interrupt(args, stage, delayMs);
    QVERIFY2(r.reachedStage, qPrintable("never reached " + stage + ":\n" + r.output.right(2000)));
    qInfo("%s: stopped %.3f s after SIGINT", qPrintable(stage), r.latencySeconds);
    QVERIFY2(r.exitCode == 130, qPrintable(QStringLiteral("exit %1:\n%2").arg(r.exitCode).arg(r.output.right(2000))));
    QVERIFY2(r.output.contains(QStringLiteral("zoomorph design: cancelled; nothing was written")), qPrintable(r.output.right(2000)));
    QVERIFY(!QFileInfo::exists(out));
}

void TestCancelCli::libraryIndex() {
    const QString lib = dir_.filePath(QStringLiteral("library"));
    QProcess exporter;
    exporter.start(QStringLiteral(ZM_CLI), {"library", "export", lib});  // all 15 shapes: indexing takes seconds
    QVERIFY(exporter.waitForFinished(240000));
    QCOMPARE(exporter.exitCode(), 0);
    // Interrupt while the second shape is indexed.
    const Run r = interrupt({"library", "index", lib}, QStringLiteral("[2/"), 100);
    QVERIFY2(r.reachedStage, qPrintable(r.output.right(2000)));
    qInfo("library index: stopped %.3f s after SIGINT", r.latencySeconds);
    QVERIFY2(r.exitCode == 130, qPrintable(QStringLiteral("exit %1:\n%2").arg(r.exitCode).arg(r.output.right(2000))));
    QVERIFY2(r.output.contains(QStringLiteral("interrupted: ")), qPrintable(r.output.right(2000)));
}

QTEST_GUILESS_MAIN(TestCancelCli)
#include "test_cancel_cli.moc"
