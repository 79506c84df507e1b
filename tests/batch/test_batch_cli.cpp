// `zoomorph batch` as a user runs it (the real executable, small default-library pairs at
// small budgets): a pairs file with two local jobs and a pair that cannot be designed; an
// indexed library's top pairs, killed after the first pair and re-run, which finishes the
// rest without redoing a pair; Ctrl-C, which lets the pair in flight finish; usage errors.
#include "BatchTestSupport.h"

#include "batch/BatchManifest.h"
#include "io/AtomicFile.h"

#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <map>

namespace fs = std::filesystem;
using namespace zm;
using namespace zm::batchtest;

class TestBatchCli : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;
    std::string at(const std::string& name) const { return (fs::path(tmp_.path().toStdString()) / name).string(); }
    static QString zoomorph() { return QStringLiteral(ZM_ZOOMORPH); }

private slots:
    void pairsFileWithTwoJobsAndAFailingPair() {
        writeText(at("pairs.txt"), "# two default pairs and one that cannot be designed\nstool,dog\nmug,octopus\nno-such-shape,dog\n");
        const QString out = QString::fromStdString(at("out1"));
        const Run r = run(zoomorph(), QStringList{"batch", "--pairs", QString::fromStdString(at("pairs.txt")), "-o", out, "--jobs", "2"} +
                                          smallBudget());
        QVERIFY2(r.code == 0, qPrintable(r.err));  // a failed pair does not fail the batch
        QVERIFY2(r.err.contains("2 at a time, 1 thread(s) each"), qPrintable(r.err));
        QVERIFY2(r.err.contains("pairs/min"), qPrintable(r.err));

        const BatchManifest m = readBatchManifest(out.toStdString());
        QCOMPARE(m.records.size(), std::size_t(3));
        QCOMPARE(m.count(PairRecord::Status::Done), 2);
        QCOMPARE(m.designOptions, (std::vector<std::string>{"--search-nodes", "24", "--generations", "3", "--proxy-faces", "600"}));
        for (const PairRecord& rec : m.records)
            if (rec.pair.baseName != "no-such-shape") checkDonePair(out.toStdString(), rec);
        const PairRecord& failed = m.records[2];
        QVERIFY((failed.status) == PairRecord::Status::Failed);
        QVERIFY2(failed.error.find("no-such-shape") != std::string::npos, failed.error.c_str());
        QVERIFY(failed.error.rfind("exit ", 0) == 0);

        const std::string csv = readFileToString(out.toStdString() + "/batch.csv");
        QCOMPARE(std::count(csv.begin(), csv.end(), '\n'), 4L);
        const std::string html = readFileToString(out.toStdString() + "/index.html");
        QVERIFY(html.find("stool+dog/render.png") != std::string::npos);
        QVERIFY(html.find("mug+octopus/result.ply") != std::string::npos);
        QVERIFY(fs::file_size(out.toStdString() + "/contact-sheet.png") > 5000);
    }

    void libraryTopPairsKilledAndResumed() {
        const QString lib = QString::fromStdString(at("lib"));
        Run r = run(zoomorph(), {"library", "export", lib, "--only", "stool,mug,dog,octopus"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        r = run(zoomorph(), {"library", "index", lib});
        QVERIFY2(r.code == 0, qPrintable(r.err));

        const QString out = QString::fromStdString(at("out2"));
        const QStringList args = QStringList{"batch", "--library", lib, "--top", "3", "-o", out, "--jobs", "1"} + smallBudget();
        // Start, and kill -9 the batch once the first pair is in the manifest as done.
        QProcess batch;
        batch.start(zoomorph(), args);
        QVERIFY(batch.waitForStarted());
        std::string firstDone;
        for (int waited = 0; waited < 600000 && firstDone.empty(); waited += 200) {
            QTest::qWait(200);
            QVERIFY2(batch.state() == QProcess::Running, qPrintable(QString::fromUtf8(batch.readAllStandardError())));
            try {
                for (const PairRecord& rec : readBatchManifest(out.toStdString()).records)
                    if (rec.status == PairRecord::Status::Done) firstDone = rec.pair.name();
            } catch (const std::exception&) {
                QFAIL("the manifest was unreadable while the batch ran (it must be written atomically)");
            }
        }
        QVERIFY(!firstDone.empty());
        ::kill(static_cast<pid_t>(batch.processId()), SIGKILL);
        batch.waitForFinished();
        const BatchManifest killed = readBatchManifest(out.toStdString());
        QCOMPARE(killed.records.size(), std::size_t(3));
        QVERIFY(killed.count(PairRecord::Status::Done) >= 1);
        QVERIFY(killed.count(PairRecord::Status::Done) < 3);
        std::map<std::string, std::string> finishedAt;
        for (const PairRecord& rec : killed.records)
            if (rec.status == PairRecord::Status::Done) finishedAt[rec.pair.name()] = rec.finishedAt;
        // Ranked by kernel score, best first.
        for (std::size_t i = 0; i < killed.records.size(); ++i) {
            QVERIFY(std::isfinite(killed.records[i].pair.kernelScore));
            if (i) QVERIFY(killed.records[i - 1].pair.kernelScore >= killed.records[i].pair.kernelScore);
        }

        r = run(zoomorph(), args);
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY2(r.err.contains(QString("%1 already done").arg(finishedAt.size())), qPrintable(r.err));
        const BatchManifest m = readBatchManifest(out.toStdString());
        QCOMPARE(m.count(PairRecord::Status::Done), 3);
        for (const PairRecord& rec : m.records) {
            checkDonePair(out.toStdString(), rec);
            if (finishedAt.count(rec.pair.name())) QCOMPARE(rec.finishedAt, finishedAt[rec.pair.name()]);  // not redone
        }
        QVERIFY(fs::exists(out.toStdString() + "/index.html"));
    }

    void ctrlCFinishesThePairInFlightAndStops() {
        writeText(at("pairs-int.txt"), "stool,dog\nmug,octopus\n");
        const QString out = QString::fromStdString(at("out3"));
        const QStringList args =
            QStringList{"batch", "--pairs", QString::fromStdString(at("pairs-int.txt")), "-o", out, "--jobs", "1"} + smallBudget();
        QProcess batch;
        batch.start(zoomorph(), args);
        QVERIFY(batch.waitForStarted());
        // Ctrl-C once the first pair's design runs.
        const std::string log = out.toStdString() + "/stool+dog/design.log";
        for (int waited = 0; waited < 60000 && !fs::exists(log); waited += 50) QTest::qWait(50);
        QVERIFY(fs::exists(log));
        ::kill(static_cast<pid_t>(batch.processId()), SIGINT);
        QVERIFY(batch.waitForFinished(600000));
        const QString err = QString::fromUtf8(batch.readAllStandardError());
        QCOMPARE(batch.exitCode(), 130);
        QVERIFY2(err.contains("no new pairs; waiting for the pairs in flight"), qPrintable(err));
        BatchManifest m = readBatchManifest(out.toStdString());
        QVERIFY2(m.records[0].status == PairRecord::Status::Done, qPrintable(err));  // the pair in flight finished
        QVERIFY(m.records[1].status == PairRecord::Status::Pending);                  // the next never started
        QVERIFY(!fs::exists(out.toStdString() + "/mug+octopus"));
        QVERIFY(fs::exists(out.toStdString() + "/index.html"));
        const std::string finished = m.records[0].finishedAt;

        const Run r = run(zoomorph(), args);
        QVERIFY2(r.code == 0, qPrintable(r.err));
        m = readBatchManifest(out.toStdString());
        QCOMPARE(m.count(PairRecord::Status::Done), 2);
        QCOMPARE(m.records[0].finishedAt, finished);
    }

    void usageErrors() {
        Run r = run(zoomorph(), {"batch", "-o", QString::fromStdString(at("x"))});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("usage: zoomorph batch"), qPrintable(r.err));
        r = run(zoomorph(), {"batch", "--pairs", QString::fromStdString(at("none.txt")), "-o", QString::fromStdString(at("x"))});
        QCOMPARE(r.code, 3);
        QVERIFY2(r.err.contains("none.txt"), qPrintable(r.err));
        writeText(at("p.txt"), "stool,dog\n");
        r = run(zoomorph(), {"batch", "--pairs", QString::fromStdString(at("p.txt")), "-o", QString::fromStdString(at("x")), "--",
                             "--base", "mug"});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("--base is the batch's own"), qPrintable(r.err));
        r = run(zoomorph(), {"batch", "--library", QString::fromStdString(at("not-indexed")), "-o", QString::fromStdString(at("x"))});
        QVERIFY(r.code != 0);
        QVERIFY2(r.err.contains("not-indexed"), qPrintable(r.err));
    }
};

QTEST_GUILESS_MAIN(TestBatchCli)
#include "test_batch_cli.moc"
