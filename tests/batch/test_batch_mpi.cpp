// `mpirun -n 3 zoomorph batch --pairs FILE -o OUT --mpi` (the real executable, three small
// default pairs at small budgets and one that cannot be designed): rank 0 hands the pairs
// out and writes the manifest; the three pairs are done, their meshes watertight, one on
// each rank; the fourth failed with its message and did not stop the batch; a re-run under
// MPI skips the done pairs. A rank bound to one core warns.
#include "BatchTestSupport.h"

#include "batch/BatchManifest.h"

#include <QTemporaryDir>
#include <QtTest>

#include <filesystem>
#include <set>
#include <thread>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace zm;
using namespace zm::batchtest;

class TestBatchMpi : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;
    std::string at(const std::string& name) const { return (fs::path(tmp_.path().toStdString()) / name).string(); }

    static QStringList mpirun(int ranks) {
        // --oversubscribe: more ranks than the machine's cores; as root OpenMPI also
        // refuses to start without --allow-run-as-root.
        QStringList a{"--oversubscribe", "-n", QString::number(ranks)};
        if (::geteuid() == 0) a.prepend("--allow-run-as-root");
        return a;
    }

private slots:
    void initTestCase() {
        if (!fs::exists(ZM_MPIRUN)) QSKIP("mpirun not found (apt-get install openmpi-bin)");
    }

    void threeRanksDesignThreePairs() {
        writeText(at("pairs.txt"), "stool,dog\nmug,octopus\ntable,cow\nno-such-shape,dog\n");
        const QString out = QString::fromStdString(at("out"));
        const QStringList args = mpirun(3) + QStringList{QStringLiteral(ZM_ZOOMORPH), "batch", "--pairs",
                                                         QString::fromStdString(at("pairs.txt")), "-o", out, "--mpi"} +
                                 smallBudget();
        Run r = run(QStringLiteral(ZM_MPIRUN), args);
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY2(r.err.contains("MPI: 3 rank(s), 2 worker(s) + 1 design(s) on rank 0"), qPrintable(r.err));

        const BatchManifest m = readBatchManifest(out.toStdString());
        QCOMPARE(m.records.size(), std::size_t(4));
        std::set<std::string> workers;
        for (const PairRecord& rec : m.records) {
            workers.insert(rec.worker);
            if (rec.pair.baseName == "no-such-shape") continue;
            checkDonePair(out.toStdString(), rec);
        }
        // The pair that cannot be designed failed with its message, on whichever rank; the
        // batch went on.
        const PairRecord& failed = m.records[3];
        QVERIFY(failed.status == PairRecord::Status::Failed);
        QVERIFY2(failed.error.find("no-such-shape") != std::string::npos, failed.error.c_str());
        // Handed out dynamically: the three first pairs started at once on the three places.
        QVERIFY2(workers.count("rank 1") && workers.count("rank 2") && workers.count("rank 0 local 1"),
                 (*workers.begin() + " ...").c_str());
        QVERIFY(fs::exists(out.toStdString() + "/index.html"));
        QVERIFY(fs::exists(out.toStdString() + "/contact-sheet.png"));

        r = run(QStringLiteral(ZM_MPIRUN), args);
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY2(r.err.contains("3 already done, 0 designed, 1 failed"), qPrintable(r.err));  // the failed pair is tried again
    }

    // mpirun binds a rank to one core unless told otherwise; the batch says so (measured: the
    // designs of such a rank share that core, docs/benchmarks.md) and goes on. With
    // --bind-to none it says nothing.
    void aRankBoundToOneCoreWarns() {
        if (std::thread::hardware_concurrency() < 2) QSKIP("one core: there is no binding to warn about");
        writeText(at("one.txt"), "no-such-shape,dog\n");
        auto batch = [&](const QString& binding, const QString& out) {
            QStringList args = mpirun(1);
            args << "--bind-to" << binding
                 << QStringList{QStringLiteral(ZM_ZOOMORPH), "batch", "--pairs", QString::fromStdString(at("one.txt")),
                                "-o", QString::fromStdString(at(out.toStdString())), "--mpi"};
            return run(QStringLiteral(ZM_MPIRUN), args);
        };
        const QString warning = "may run on 1 core only (mpirun's default binding)";
        const Run bound = batch("core", "bound");
        QVERIFY2(bound.err.contains(warning), qPrintable(bound.err));
        QVERIFY2(bound.err.contains("no-such-shape"), qPrintable(bound.err));  // the batch went on to its pair
        const Run unbound = batch("none", "unbound");
        QVERIFY2(!unbound.err.contains(warning), qPrintable(unbound.err));
        QVERIFY2(unbound.err.contains("no-such-shape"), qPrintable(unbound.err));
    }
};

QTEST_GUILESS_MAIN(TestBatchMpi)
#include "test_batch_mpi.moc"
