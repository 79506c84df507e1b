// A batch over a library whose animal is labelled by manifest.csv only (issue 17, docs/batch.md,
// "Shapes labelled by manifest.csv"): a default base exported by `zoomorph library export` plus
// the benchmark fourleg 381 (its 381_0.seg, no 381.shape.json). The batch annotates 381 itself
// into OUT/.annotations, designs the pair with that annotation (before, `zoomorph design` refused
// 381 as "annotated as a base shape"), records it in the manifest, never writes into the
// library; a second run redoes nothing; the annotation is reused until the mesh changes; a
// shape that cannot be annotated fails only its pair, with a message naming its file.
#include "BatchTestSupport.h"
#include "TestData.h"

#include "batch/AutoAnnotation.h"
#include "batch/BatchManifest.h"
#include "io/AtomicFile.h"

#include <QTemporaryDir>
#include <QtTest>

#include <chrono>
#include <filesystem>
#include <map>

namespace fs = std::filesystem;
using namespace zm;
using namespace zm::batchtest;

namespace {
/// Every file of a folder with its size and modification time.
std::map<std::string, std::pair<std::uintmax_t, fs::file_time_type>> listing(const fs::path& dir) {
    std::map<std::string, std::pair<std::uintmax_t, fs::file_time_type>> files;
    for (const auto& e : fs::recursive_directory_iterator(dir))
        if (e.is_regular_file()) files[fs::relative(e.path(), dir).string()] = {e.file_size(), e.last_write_time()};
    return files;
}

fs::file_time_type mtime(const fs::path& p) { return fs::last_write_time(p); }
}  // namespace

class TestBatchAutoAnnotate : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;
    fs::path lib_, out_;
    QStringList batchArgs_;
    static QString zoomorph() { return QStringLiteral(ZM_ZOOMORPH); }

    static QString q(const fs::path& p) { return QString::fromStdString(p.string()); }

private slots:
    void initTestCase() {
        QVERIFY(tmp_.isValid());
        lib_ = fs::path(tmp_.path().toStdString()) / "lib";
        out_ = fs::path(tmp_.path().toStdString()) / "out";
        batchArgs_ = QStringList{"batch", "--library", q(lib_), "--top", "1", "-o", q(out_), "--jobs", "1",
                                 "--", "--search-nodes", "60", "--generations", "8"};
    }

    void manifestLabelledAnimalIsAnnotatedAndDesigned() {
        ZM_REQUIRE_SHARED_DATA();
        const fs::path bench = zmtest::sharedPath("benchmark");
        if (!fs::exists(bench / "381.off")) QSKIP("benchmark/381.off is not in the shared data, skipping");
        Run r = run(zoomorph(), {"library", "export", q(lib_), "--only", "stool"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        fs::copy_file(bench / "381.off", lib_ / "381.off");
        fs::copy_file(bench / "381_0.seg", lib_ / "381_0.seg");
        writeText(lib_ / "manifest.csv", "id,category,role,up\n381,fourleg,animal,y\n");
        r = run(zoomorph(), {"library", "index", q(lib_)});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY(!fs::exists(lib_ / "381.shape.json"));
        const auto libraryBefore = listing(lib_);

        r = run(zoomorph(), batchArgs_);
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY2(r.err.contains("[batch] 381 (animal, fourleg, from manifest.csv): auto-annotated in"), qPrintable(r.err));
        QCOMPARE(r.err.count("auto-annotated in"), 1);

        const BatchManifest m = readBatchManifest(out_.string());
        QCOMPARE(m.records.size(), std::size_t(1));
        const PairRecord& rec = m.records[0];
        QCOMPARE(rec.pair.name(), std::string("stool+381"));
        checkDonePair(out_.string(), rec);
        QCOMPARE(rec.autoAnnotated, std::vector<std::string>{"381"});
        QCOMPARE(m.annotatedShapes.size(), std::size_t(1));
        const AnnotatedShape& a = m.annotatedShapes[0];
        QCOMPARE(a.shape, std::string("381"));
        QVERIFY2(a.error.empty(), a.error.c_str());
        QVERIFY(a.role == ShapeRole::Animal);
        QCOMPARE(a.category, std::string("fourleg"));
        QCOMPARE(a.up, std::string("+y"));
        QVERIFY(a.rigged);
        QVERIFY(a.segmentationKept);  // 381_0.seg, the segmentation the index scored
        QVERIFY(a.segments >= 2);
        QCOMPARE(a.annotations, std::string(".annotations/381.shape.json"));
        QVERIFY(fs::exists(out_ / ".annotations" / "381.shape.json"));
        QVERIFY(fs::exists(out_ / ".annotations" / "381.stamp.json"));
        // The CSV's last column names the auto-annotated shapes.
        const std::string csv = readFileToString((out_ / "batch.csv").string());
        QVERIFY2(csv.find(",381\n") != std::string::npos, csv.c_str());
        // Nothing was written into the library.
        QVERIFY(listing(lib_) == libraryBefore);
    }

    void secondRunRedoesNothing() {
        if (!fs::exists(out_ / "batch.json")) QSKIP("needs the first batch (shared data)");
        const fs::path annotation = out_ / ".annotations" / "381.shape.json";
        const auto annotationTime = mtime(annotation);
        const auto meshTime = mtime(out_ / "stool+381" / "result.ply");
        const Run r = run(zoomorph(), batchArgs_);
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY2(r.err.contains("1 pairs: 1 already done, 0 designed, 0 failed"), qPrintable(r.err));
        QVERIFY2(!r.err.contains("auto-annotated"), qPrintable(r.err));
        QVERIFY(mtime(annotation) == annotationTime);
        QVERIFY(mtime(out_ / "stool+381" / "result.ply") == meshTime);
        const BatchManifest m = readBatchManifest(out_.string());
        QCOMPARE(m.records.at(0).autoAnnotated, std::vector<std::string>{"381"});
        QCOMPARE(m.annotatedShapes.size(), std::size_t(1));
    }

    void annotationReusedUntilTheMeshChanges() {
        if (!fs::exists(out_ / "batch.json")) QSKIP("needs the first batch (shared data)");
        ManifestLabels labels;
        labels.shape = "381";
        labels.role = ShapeRole::Animal;
        labels.category = "fourleg";
        labels.up = "+y";
        const fs::path annotation = out_ / ".annotations" / "381.shape.json";
        const auto before = mtime(annotation);
        AutoAnnotationResult r = autoAnnotate(out_.string(), (lib_ / "381.off").string(), labels);
        QVERIFY2(r.ok(), r.shape.error.c_str());
        QVERIFY(r.reused);
        QVERIFY(mtime(annotation) == before);
        // Another category is another annotation.
        labels.category = "animal";
        r = autoAnnotate(out_.string(), (lib_ / "381.off").string(), labels);
        QVERIFY2(r.ok(), r.shape.error.c_str());
        QVERIFY(!r.reused);
        labels.category = "fourleg";
        // A new stamp of the mesh (its modification time): made again, then reused again.
        fs::last_write_time(lib_ / "381.off", fs::last_write_time(lib_ / "381.off") + std::chrono::seconds(5));
        r = autoAnnotate(out_.string(), (lib_ / "381.off").string(), labels);
        QVERIFY2(r.ok(), r.shape.error.c_str());
        QVERIFY(!r.reused);
        QVERIFY(mtime(annotation) != before);
        QVERIFY(r.shape.rigged);
        r = autoAnnotate(out_.string(), (lib_ / "381.off").string(), labels);
        QVERIFY(r.reused);
    }

    void shapeThatCannotBeAnnotatedFailsOnlyItsPair() {
        if (!fs::exists(out_ / "batch.json")) QSKIP("needs the first batch (shared data)");
        // A box labelled an animal by the manifest, indexed with its box.seg; then box.seg is
        // replaced by one that does not fit the mesh (the index is stale: it still lists the
        // box), so the annotation cannot load the shape.
        writeText(lib_ / "box.off",
                  "OFF\n8 12 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
                  "3 0 2 1\n3 0 3 2\n3 4 5 6\n3 4 6 7\n3 0 1 5\n3 0 5 4\n3 1 2 6\n3 1 6 5\n3 2 3 7\n3 2 7 6\n"
                  "3 3 0 4\n3 3 4 7\n");
        writeText(lib_ / "box.seg", "0\n0\n1\n1\n2\n2\n2\n2\n2\n2\n2\n2\n");
        writeText(lib_ / "manifest.csv", "id,category,role,up\n381,fourleg,animal,y\nbox,box,animal,z\n");
        Run r = run(zoomorph(), {"library", "index", q(lib_)});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        writeText(lib_ / "box.seg", "0\n1\n2\n");
        QStringList args = batchArgs_;
        args[args.indexOf("--top") + 1] = "2";
        r = run(zoomorph(), args);
        QVERIFY2(r.code == 0, qPrintable(r.err));  // a failed pair does not fail the batch
        BatchManifest m = readBatchManifest(out_.string());
        const PairRecord* box = nullptr;
        for (const PairRecord& rec : m.records)
            if (rec.pair.animalName == "box") box = &rec;
        QVERIFY(box);
        QVERIFY(box->status == PairRecord::Status::Failed);
        QVERIFY2(box->error.rfind("auto-annotation failed: ", 0) == 0, box->error.c_str());
        QVERIFY2(box->error.find("box.seg: has 3 segment ids but the mesh box.off has 12 faces") != std::string::npos,
                 box->error.c_str());
        QVERIFY2(r.err.contains("[batch] box (animal, box, from manifest.csv): auto-annotation failed:"), qPrintable(r.err));
        QCOMPARE(m.annotated("box") ? m.annotated("box")->error : std::string(), box->error);
        QVERIFY(m.find("stool+381") && m.find("stool+381")->status == PairRecord::Status::Done);  // not redone
        QVERIFY(!fs::exists(lib_ / "box.shape.json"));
        QVERIFY(!fs::exists(out_ / ".annotations" / "box.stamp.json"));
    }
};

QTEST_GUILESS_MAIN(TestBatchAutoAnnotate)
#include "test_batch_autoannotate.moc"
