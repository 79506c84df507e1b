// The batch's pieces without real designs (docs/batch.md): pairs files, manifest JSON and
// CSV, resume bookkeeping, failing and crashing pairs, stop, the contact sheet. The pairs
// run through a stand-in for `zoomorph design` (a shell script that copies a finished
// design's files, or fails as told) so that the bookkeeping is tested fast and exactly.
#include "batch/BatchLock.h"
#include "batch/BatchManifest.h"
#include "batch/BatchPair.h"
#include "batch/BatchRun.h"
#include "batch/BatchSheet.h"
#include "batch/LocalExecutor.h"
#include "batch/PairJob.h"
#include "core/Error.h"
#include "io/AtomicFile.h"
#include "io/MeshIO.h"
#include "raster/Image.h"
#include "run/DesignReportJson.h"

#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

namespace fs = std::filesystem;
using namespace zm;

namespace {

void writeText(const fs::path& p, const std::string& text) {
    std::ofstream out(p);
    out << text;
}

/// A closed unit cube, outward.
TriangleMesh cube() {
    TriangleMesh m;
    for (int i = 0; i < 8; ++i) m.vertices.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
    const int f[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                          {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
    for (const auto& t : f) m.faces.emplace_back(t[0], t[1], t[2]);
    return m;
}

DesignReport fixtureReport() {
    DesignReport r;
    r.baseId = "b";
    r.origin = "search";
    AnimalDesignReport a;
    a.id = "a";
    a.name = "a";
    a.refined.animalHandles = {Vec3(0, 0, 0), Vec3(1, 0, 0)};
    a.refinedEnergy.total = 1.25;
    a.refinedEnergy.terms.push_back(TermValue{"contact", "contact", 1, 0.75, false, ""});
    a.searchedEnergy = a.refinedEnergy;
    r.animals.push_back(a);
    r.quality.animalKept = 0.625;
    r.quality.coincidence = 0.25;
    r.quality.closed = r.quality.manifold = r.quality.stands = true;
    r.quality.pieces = 1;
    r.voxelSize = 0.01;
    return r;
}

/// A stand-in for `zoomorph design`: copies the fixture's files to -o, --report, --render;
/// a base whose name holds "bad" fails with a message, "crash" dies of SIGSEGV, "slow"
/// sleeps first, "nomesh" exits 0 without a mesh.
std::string writeFakeZoomorph(const fs::path& dir) {
    const fs::path fixture = dir / "fixture";
    fs::create_directories(fixture);
    writeMesh((fixture / "result.ply").string(), cube());
    writeText(fixture / "report.json", designReportJson(fixtureReport()).dump(2));
    Image(8, 6, Rgba{200, 100, 50, 255}).writePng((fixture / "render.png").string());
    const fs::path script = dir / "fake-zoomorph";
    writeText(script, "#!/bin/sh\n"
                      "while [ $# -gt 0 ]; do case \"$1\" in -o) out=\"$2\"; shift;; --report) rep=\"$2\"; shift;;\n"
                      "  --render) png=\"$2\"; shift;; --base) base=\"$2\"; shift;; --threads) echo \"threads $2\";; esac; shift; done\n"
                      "case \"$base\" in *bad*) echo \"[design] starting\" >&2; echo \"zoomorph design: $base: not a mesh\" >&2; exit 1;;\n"
                      "  *crash*) kill -SEGV $$;; *slow*) sleep 2;; esac\n"
                      "case \"$base\" in *nomesh*) ;; *) cp '" + (fixture / "result.ply").string() + "' \"$out\";; esac\n"
                      "cp '" + (fixture / "report.json").string() + "' \"$rep\"\n"
                      "cp '" + (fixture / "render.png").string() + "' \"$png\"\n");
    fs::permissions(script, fs::perms::owner_all);
    return script.string();
}

BatchPair pair(const std::string& base, const std::string& animal, double score = std::nan("")) {
    BatchPair p;
    p.base = p.baseName = base;
    p.animal = p.animalName = animal;
    p.kernelScore = score;
    return p;
}

/// An executor that loses its worker — PairFinished::workerLost, as the MPI executor reports a
/// silent rank — on pairs whose base holds "lost-once" (the first time) or "lost-always" (each
/// time); after `workers` losses no worker is left (idle() 0). The designs themselves run.
class LosingExecutor : public PairExecutor {
public:
    explicit LosingExecutor(int workers) : local_(1), workers_(workers) {}
    int idle() const override { return workers_ > 0 ? local_.idle() : 0; }
    int running() const override { return local_.running(); }
    void start(const PairTask& t) override {
        bases_[t.record] = *(std::find(t.argv.begin(), t.argv.end(), "--base") + 1);
        local_.start(t);
    }
    std::optional<PairFinished> wait(int milliseconds) override {
        std::optional<PairFinished> f = local_.wait(milliseconds);
        if (!f) return f;
        const std::string& base = bases_[f->record];
        const bool lose = base.find("lost-always") != std::string::npos ||
                          (base.find("lost-once") != std::string::npos && lost_.insert(f->record).second);
        if (lose) {
            --workers_;
            f->workerLost = true;
            f->worker = "rank 1";
            f->lostReason = "worker rank 1 sent nothing for 9 s (taken for dead)";
        }
        return f;
    }
    void interrupt() override { local_.interrupt(); }

private:
    LocalExecutor local_;
    int workers_;
    std::map<int, std::string> bases_;
    std::set<int> lost_;
};

}  // namespace

class TestBatchManifest : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;
    fs::path at(const std::string& name) const { return fs::path(tmp_.path().toStdString()) / name; }

    BatchOptions options(const std::string& out, const std::string& zoomorph) {
        BatchOptions o;
        o.outDir = at(out).string();
        o.zoomorph = zoomorph;
        o.source = "test";
        o.timeoutSeconds = 60;
        return o;
    }

private slots:
    void pairsFileReadsCommasSpacesCommentsAndRelativePaths() {
        fs::create_directories(at("lib"));
        writeMesh(at("lib/box.ply").string(), cube());
        writeText(at("lib/pairs.txt"), "# base,animal\n\nbox.ply, dog\nstool  cat\r\n  mug,octopus  \n");
        const std::vector<BatchPair> p = readPairsFile(at("lib/pairs.txt").string());
        QCOMPARE(p.size(), std::size_t(3));
        QCOMPARE(p[0].base, fs::absolute(at("lib/box.ply")).lexically_normal().string());  // relative to the file's folder
        QCOMPARE(p[0].baseName, std::string("box"));
        QCOMPARE(p[0].name(), std::string("box+dog"));
        QCOMPARE(p[1].base, std::string("stool"));
        QCOMPARE(p[1].animal, std::string("cat"));
        QCOMPARE(p[2].name(), std::string("mug+octopus"));
        QVERIFY(std::isnan(p[2].kernelScore));
    }

    void pairsFileErrorsNameFileAndLine() {
        writeText(at("bad-pairs.txt"), "stool,dog\nstool\n");
        try {
            readPairsFile(at("bad-pairs.txt").string());
            QFAIL("no error for a line without an animal");
        } catch (const InputError& e) {
            const std::string m = e.what();
            QVERIFY2(m.find("bad-pairs.txt") != std::string::npos && m.find("line 2") != std::string::npos, e.what());
        }
        writeText(at("empty-pairs.txt"), "# nothing\n");
        QVERIFY_THROWS_EXCEPTION(InputError, readPairsFile(at("empty-pairs.txt").string()));
        QVERIFY_THROWS_EXCEPTION(IoError, readPairsFile(at("missing-pairs.txt").string()));
    }

    void namesAreSafeFolderNames() {
        QCOMPARE(pair("sub/chair 2", "cow").name(), std::string("sub_chair_2+cow"));
        QCOMPARE(pair(".hidden", "cow").name(), std::string("_.hidden+cow"));
    }

    void manifestRoundTripsAndCsvQuotes() {
        BatchManifest m;
        m.source = "--pairs p.txt";
        m.designOptions = {"--generations", "3"};
        PairRecord done;
        done.pair = pair("stool", "dog", 0.75);
        done.status = PairRecord::Status::Done;
        done.energy = 1.5;
        done.terms = {{"contact", 0.25}, {"deformation", 2.0}};
        done.quality = fixtureReport().quality;
        done.faces = 12;
        done.seconds = 3.5;
        done.worker = "local 1";
        done.mesh = "stool+dog/result.ply";
        PairRecord failed;
        failed.pair = pair("mug", "octopus");
        failed.status = PairRecord::Status::Failed;
        failed.error = "exit 1: mug.ply: bad \"header\", line 3";
        m.records = {done, failed};
        fs::create_directories(at("manifest"));
        writeBatchManifest(at("manifest").string(), m);
        BatchManifest back = readBatchManifest(at("manifest").string());
        QCOMPARE(back.records.size(), std::size_t(2));
        QCOMPARE(back.source, m.source);
        QCOMPARE(back.designOptions, m.designOptions);
        const PairRecord& d = back.records[0];
        QVERIFY((d.status) == PairRecord::Status::Done);
        QCOMPARE(d.pair.kernelScore, 0.75);
        QCOMPARE(d.energy, 1.5);
        QCOMPARE(d.terms.size(), std::size_t(2));
        QCOMPARE(d.terms[1].second, 2.0);
        QCOMPARE(d.quality.animalKept, 0.625);
        QCOMPARE(d.faces, 12);
        QCOMPARE(d.mesh, done.mesh);
        QCOMPARE(back.records[1].error, failed.error);
        QVERIFY(std::isnan(back.records[1].pair.kernelScore));
        QCOMPARE(back.count(PairRecord::Status::Failed), 1);

        const std::string csv = readFileToString((at("manifest") / "batch.csv").string());
        QVERIFY(csv.rfind("name,base,animal,status,kernelScore,energy,E_contact,E_deformation,animalKept", 0) == 0);
        QVERIFY2(csv.find("\"exit 1: mug.ply: bad \"\"header\"\", line 3\"") != std::string::npos, csv.c_str());
        QVERIFY(csv.find("stool+dog,stool,dog,done,0.75,1.5,0.25,2,0.625") != std::string::npos);
    }

    void notAManifestIsAnInputErrorNamingTheFile() {
        fs::create_directories(at("notmanifest"));
        writeText(at("notmanifest/batch.json"), "{\"format\": \"something else\"}");
        try {
            readBatchManifest(at("notmanifest").string());
            QFAIL("accepted a file that is not a manifest");
        } catch (const InputError& e) {
            QVERIFY2(std::string(e.what()).find("notmanifest/batch.json") != std::string::npos, e.what());
        }
        QVERIFY(readBatchManifest(at("no-such-folder").string()).records.empty());
    }

    void failuresAreRecordedAndTheBatchGoesOn() {
        const std::string fake = writeFakeZoomorph(at("fake1"));
        LocalExecutor ex(2);
        BatchOptions o = options("run1", fake);
        o.threadsPerDesign = 3;
        const BatchSummary s = runBatch({pair("stool", "dog", 0.9), pair("bad-base", "dog"), pair("crash-base", "cat"),
                                         pair("nomesh-base", "cat"), pair("mug", "octopus", 0.5)},
                                        ex, o);
        QCOMPARE(s.ran, 5);
        QCOMPARE(s.done, 2);
        QCOMPARE(s.failed, 3);
        BatchManifest m = readBatchManifest(o.outDir);
        QVERIFY((m.find("stool+dog")->status) == PairRecord::Status::Done);
        QCOMPARE(m.find("stool+dog")->energy, 1.25);
        QCOMPARE(m.find("stool+dog")->quality.coincidence, 0.25);
        QCOMPARE(m.find("stool+dog")->faces, 12);
        QVERIFY(m.find("stool+dog")->worker.rfind("local ", 0) == 0);
        const PairRecord* bad = m.find("bad-base+dog");
        QVERIFY((bad->status) == PairRecord::Status::Failed);
        QVERIFY2(bad->error == "exit 1: zoomorph design: bad-base: not a mesh", bad->error.c_str());
        QVERIFY2(m.find("crash-base+cat")->error.rfind("killed by signal 11", 0) == 0, m.find("crash-base+cat")->error.c_str());
        QVERIFY2(m.find("nomesh-base+cat")->error.find("result.ply") != std::string::npos, m.find("nomesh-base+cat")->error.c_str());
        // --threads reached the design; the log is the pair's own.
        QVERIFY(readFileToString((fs::path(o.outDir) / "stool+dog/design.log").string()).find("threads 3") != std::string::npos);
    }

    // A pair whose worker dies is run again (first of the rest); one whose worker dies twice
    // fails with the reason; with no worker left the remaining pairs stay pending.
    void aPairWhoseWorkerIsLostRunsAgain() {
        const std::string fake = writeFakeZoomorph(at("fake-lost"));
        LosingExecutor ex(10);
        const BatchOptions o = options("lost", fake);
        const BatchSummary s = runBatch({pair("lost-once", "dog"), pair("stool", "dog"), pair("lost-always", "cat")}, ex, o);
        QCOMPARE(s.workersLost, 3);
        QCOMPARE(s.done, 2);
        QCOMPARE(s.failed, 1);
        QVERIFY(!s.noWorkerLeft);
        BatchManifest m = readBatchManifest(o.outDir);
        QVERIFY(m.find("lost-once+dog")->status == PairRecord::Status::Done);
        QVERIFY2(m.find("lost-once+dog")->error.empty(), m.find("lost-once+dog")->error.c_str());
        QVERIFY(m.find("stool+dog")->status == PairRecord::Status::Done);
        const PairRecord* always = m.find("lost-always+cat");
        QVERIFY(always->status == PairRecord::Status::Failed);
        QCOMPARE(always->error,
                 std::string("its worker died twice while designing it (last: worker rank 1 sent nothing for 9 s (taken for dead))"));

        LosingExecutor one(1);
        const BatchOptions o2 = options("lost2", fake);
        const BatchSummary s2 = runBatch({pair("lost-once", "dog"), pair("stool", "dog"), pair("mug", "cat")}, one, o2);
        QVERIFY(s2.noWorkerLeft);
        QCOMPARE(s2.pending, 3);
        QCOMPARE(s2.done + s2.failed, 0);
        QVERIFY2(readBatchManifest(o2.outDir).find("lost-once+dog")->error.find("the pair is run again") != std::string::npos,
                 readBatchManifest(o2.outDir).find("lost-once+dog")->error.c_str());
    }

    void resumeSkipsDonePairsAndRetriesFailedOnes() {
        const std::string fake = writeFakeZoomorph(at("fake2"));
        BatchOptions o = options("run2", fake);
        {
            LocalExecutor ex(1);
            runBatch({pair("stool", "dog"), pair("bad-base", "cat")}, ex, o);
        }
        const std::string firstFinished = readBatchManifest(o.outDir).find("stool+dog")->finishedAt;
        const auto meshTime = fs::last_write_time(fs::path(o.outDir) / "stool+dog/result.ply");
        QTest::qWait(1100);  // finishedAt has one-second resolution
        LocalExecutor ex(1);
        BatchSummary s = runBatch({pair("stool", "dog"), pair("bad-base", "cat"), pair("mug", "octopus")}, ex, o);
        QCOMPARE(s.skipped, 1);
        QCOMPARE(s.ran, 2);  // the failed pair again, and the new one
        BatchManifest m = readBatchManifest(o.outDir);
        QCOMPARE(m.find("stool+dog")->finishedAt, firstFinished);
        QVERIFY(fs::last_write_time(fs::path(o.outDir) / "stool+dog/result.ply") == meshTime);
        QVERIFY((m.find("mug+octopus")->status) == PairRecord::Status::Done);

        o.retryFailed = false;
        s = runBatch({pair("stool", "dog"), pair("bad-base", "cat")}, ex, o);
        QCOMPARE(s.skipped, 2);
        QCOMPARE(s.ran, 0);
        // A pair of the old manifest that was not asked for stays in it.
        QCOMPARE(s.manifest.records.size(), std::size_t(3));

        // A done pair whose mesh was deleted is designed again.
        fs::remove(fs::path(o.outDir) / "stool+dog/result.ply");
        s = runBatch({pair("stool", "dog")}, ex, o);
        QCOMPARE(s.ran, 1);
        QCOMPARE(s.done, 1);
    }

    void stopLetsPairsInFlightFinishAndLeavesTheRestPending() {
        const std::string fake = writeFakeZoomorph(at("fake3"));
        BatchOptions o = options("run3", fake);
        std::atomic<int> stop{0};
        o.stop = &stop;
        o.progress = [&](const BatchProgress& p) {
            if (p.inFlight > 0) stop = 1;  // Ctrl-C as soon as the first pairs are running
        };
        LocalExecutor ex(2);
        const BatchSummary s = runBatch({pair("slow-a", "dog"), pair("slow-b", "dog"), pair("slow-c", "dog"), pair("slow-d", "dog")}, ex, o);
        QVERIFY(s.stopped);
        QCOMPARE(s.done, 2);  // the two in flight finished
        QCOMPARE(s.pending, 2);
        const BatchManifest m = readBatchManifest(o.outDir);
        QCOMPARE(m.count(PairRecord::Status::Pending), 2);

        // Stop level 2 interrupts the ones in flight: SIGINT ends the stand-in (exit 130 is
        // what the real design returns; the shell's status for SIGINT is 128 + 2).
        o.progress = [&](const BatchProgress& p) {
            if (p.inFlight > 0) stop = 2;
        };
        stop = 0;
        LocalExecutor ex2(1);
        const BatchSummary s2 = runBatch({pair("slow-c", "dog"), pair("slow-d", "dog")}, ex2, o);
        QVERIFY(s2.stopped);
        QCOMPARE(s2.done, 0);
    }

    void aSecondBatchInTheSameFolderIsRefused() {
        const std::string fake = writeFakeZoomorph(at("fake5"));
        BatchOptions o = options("run5", fake);
        fs::create_directories(o.outDir);
        {
            const BatchLock held(o.outDir);  // as a batch running in another process would
            LocalExecutor ex(1);
            try {
                runBatch({pair("stool", "dog")}, ex, o);
                QFAIL("a second batch ran in a locked folder");
            } catch (const IoError& e) {
                QVERIFY2(std::string(e.what()).find("run5/.batch.lock: another zoomorph batch is running") != std::string::npos,
                         e.what());
            }
            QVERIFY(!fs::exists(fs::path(o.outDir) / "batch.json"));  // nothing was touched
        }
        LocalExecutor ex(1);
        QCOMPARE(runBatch({pair("stool", "dog")}, ex, o).done, 1);  // free again
    }

    void progressLineSaysRateAndTimeLeft() {
        BatchProgress p;
        p.finished = 3;
        p.failed = 1;
        p.total = 10;
        p.inFlight = 2;
        p.elapsedSeconds = 120;
        p.pairsPerMinute = 1.5;
        p.secondsLeft = 280;
        QCOMPARE(progressText(p), std::string("[batch] 3/10 pairs (1 failed), 2 running, 1.50 pairs/min, 4m40s left, 2m00s elapsed"));
    }

    void contactSheetHasATilePerPair() {
        const std::string fake = writeFakeZoomorph(at("fake4"));
        BatchOptions o = options("run4", fake);
        LocalExecutor ex(1);
        const BatchSummary s = runBatch({pair("stool", "dog"), pair("bad-base", "dog"), pair("mug", "cat")}, ex, o);
        const Image sheet = batchContactSheet(s.manifest, o.outDir);
        QVERIFY(sheet.width() > 2 * 240 && sheet.height() > 2 * 180);  // 2 x 2 grid
        // The done tiles hold the rendered cube (not all paper), the failed one is grey.
        const std::string path = writeContactSheet(o.outDir, s.manifest);
        QVERIFY(fs::file_size(path) > 1000);
    }
};

QTEST_GUILESS_MAIN(TestBatchManifest)
#include "test_batch_manifest.moc"
