// A worker rank that dies loses only its own pair (issue 17, docs/batch.md "A worker rank that
// dies"): `mpirun --enable-recovery -n 3 zoomorph batch ... --mpi --jobs 0 --worker-timeout 10`
// over four small default pairs; as soon as a worker's first `zoomorph design` runs, the test
// kills that worker rank (the design's parent process) with SIGKILL. Rank 0 hears nothing from
// it for 10 s, takes it for dead and hands its pair to the other worker: mpirun exits 0, all
// four pairs are done with watertight meshes, the killed rank's pair by the other rank, the
// manifest is complete, and the killed rank's design died with it.
#include "BatchTestSupport.h"

#include "batch/BatchManifest.h"
#include "io/AtomicFile.h"

#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace zm;
using namespace zm::batchtest;

namespace {
std::vector<std::string> commandLine(const std::string& pid) {
    std::ifstream in("/proc/" + pid + "/cmdline", std::ios::binary);
    std::vector<std::string> argv;
    for (std::string a; std::getline(in, a, '\0');) argv.push_back(a);
    return argv;
}

pid_t parentOf(const std::string& pid) {
    std::ifstream in("/proc/" + pid + "/status");
    for (std::string line; std::getline(in, line);)
        if (line.rfind("PPid:", 0) == 0) return static_cast<pid_t>(std::stol(line.substr(5)));
    return -1;
}

struct RunningDesign {
    pid_t design = -1, worker = -1;
    std::string pair;  ///< its output folder's name
};

/// A `zoomorph design` writing into `out`, and the MPI rank that started it.
std::optional<RunningDesign> findDesign(const std::string& out) {
    for (const auto& e : fs::directory_iterator("/proc")) {
        const std::string pid = e.path().filename().string();
        if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
        const std::vector<std::string> argv = commandLine(pid);
        if (argv.size() < 2 || argv[1] != "design") continue;
        const auto o = std::find(argv.begin(), argv.end(), "-o");
        if (o == argv.end() || o + 1 == argv.end() || o[1].rfind(out, 0) != 0) continue;
        RunningDesign d;
        d.design = static_cast<pid_t>(std::stol(pid));
        d.worker = parentOf(pid);
        d.pair = fs::path(o[1]).parent_path().filename().string();
        const std::vector<std::string> parent = commandLine(std::to_string(d.worker));
        if (std::find(parent.begin(), parent.end(), "--mpi") == parent.end()) continue;  // not a rank's child
        return d;
    }
    return std::nullopt;
}
}  // namespace

class TestBatchMpiRecovery : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;
    std::string at(const std::string& name) const { return (fs::path(tmp_.path().toStdString()) / name).string(); }

private slots:
    void initTestCase() {
        if (!fs::exists(ZM_MPIRUN)) QSKIP("mpirun not found (apt-get install openmpi-bin)");
    }

    void aKilledWorkerRankLosesOnlyItsPair() {
        writeText(at("pairs.txt"), "stool,dog\nmug,octopus\ntable,cow\nstool,cow\n");
        const std::string out = at("out");
        QStringList args{"--oversubscribe", "--enable-recovery", "-n", "3"};
        if (::geteuid() == 0) args.prepend("--allow-run-as-root");
        args << QStringList{QStringLiteral(ZM_ZOOMORPH), "batch", "--pairs", QString::fromStdString(at("pairs.txt")), "-o",
                            QString::fromStdString(out), "--mpi", "--jobs", "0", "--worker-timeout", "10"}
             << smallBudget();
        QProcess mpirun;
        mpirun.start(QStringLiteral(ZM_MPIRUN), args);
        QVERIFY(mpirun.waitForStarted());

        // The first design of a worker rank: kill the rank (not the design) with SIGKILL.
        std::optional<RunningDesign> victim;
        QString err;
        for (int waited = 0; waited < 300000 && !victim; waited += 100) {
            QTest::qWait(100);
            err += QString::fromUtf8(mpirun.readAllStandardError());
            QVERIFY2(mpirun.state() == QProcess::Running, qPrintable(err));
            victim = findDesign(out);
        }
        QVERIFY2(victim, "no design of a worker rank appeared");
        QCOMPARE(::kill(victim->worker, SIGKILL), 0);

        QVERIFY2(mpirun.waitForFinished(900000), "mpirun did not end after a worker rank was killed");
        err += QString::fromUtf8(mpirun.readAllStandardError());
        // (Under --enable-recovery mpirun exits 0 whatever the ranks' status: the log and the
        // manifest below say how the batch went.)
        QVERIFY2(mpirun.exitStatus() == QProcess::NormalExit && mpirun.exitCode() == 0, qPrintable(err));
        QVERIFY2(err.contains("[batch] 4 pairs: 0 already done, 4 designed, 0 failed, 0 pending"), qPrintable(err));
        QVERIFY2(err.contains("recovery on: a worker rank silent for 10 s"), qPrintable(err));
        QVERIFY2(err.contains("sent nothing for 10 s (taken for dead); the pair is run again"), qPrintable(err));
        QVERIFY2(err.contains("lost worker rank(s) "), qPrintable(err));
        // The killed rank's design died with it (PR_SET_PDEATHSIG), it did not go on writing.
        QVERIFY(!fs::exists("/proc/" + std::to_string(victim->design)));

        const BatchManifest m = readBatchManifest(out);
        QCOMPARE(m.records.size(), std::size_t(4));
        QCOMPARE(m.count(PairRecord::Status::Done), 4);
        for (const PairRecord& rec : m.records) {
            checkDonePair(out, rec);
            QVERIFY2(rec.error.empty(), rec.error.c_str());
        }
        const std::string json = readFileToString(out + "/batch.json");
        QVERIFY(json.find("\"pending\": 0") != std::string::npos);
        QVERIFY(json.find("\"failed\": 0") != std::string::npos);
        // The pair of the killed rank was handed back and designed again, by another rank.
        const QRegularExpression lost("\\[batch\\] " + QRegularExpression::escape(QString::fromStdString(victim->pair)) +
                                      ": pending in \\d+ s \\((rank \\d+)\\)");
        const QRegularExpressionMatch match = lost.match(err);
        QVERIFY2(match.hasMatch(), qPrintable(err));
        BatchManifest copy = m;
        const PairRecord* again = copy.find(victim->pair);
        QVERIFY2(again, victim->pair.c_str());
        QVERIFY(again->status == PairRecord::Status::Done);
        QVERIFY2(again->worker != match.captured(1).toStdString(), again->worker.c_str());
        QVERIFY(fs::exists(out + "/index.html"));
    }
};

QTEST_GUILESS_MAIN(TestBatchMpiRecovery)
#include "test_batch_mpi_recovery.moc"
