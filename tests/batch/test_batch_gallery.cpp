// The batch gallery (OUT/index.html) in a real headless browser, Debian's chromium: the page
// loads, every picture of a done pair shows (no broken image), a failed pair shows its
// message, and sorting by kernel score, energy and the quality figures orders the cards —
// from the address (#sort=KEY&dir=asc|desc), as a user's choice in the page does. Skips with
// the reason when chromium is not installed (apt-get install chromium).
#include "batch/BatchManifest.h"
#include "batch/Gallery.h"
#include "io/AtomicFile.h"
#include "raster/Image.h"

#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include <filesystem>

namespace fs = std::filesystem;
using namespace zm;

namespace {

PairRecord record(const std::string& base, const std::string& animal, double score, double energy, double kept,
                  double intrusion) {
    PairRecord r;
    r.pair.base = r.pair.baseName = base;
    r.pair.animal = r.pair.animalName = animal;
    r.pair.kernelScore = score;
    r.status = PairRecord::Status::Done;
    r.energy = energy;
    r.quality.animalKept = kept;
    r.quality.coincidence = 0.1;
    r.quality.intrusion = intrusion;
    r.quality.pieces = 1;
    r.quality.closed = r.quality.manifold = r.quality.stands = true;
    const std::string dir = r.pair.name();
    r.mesh = dir + "/result.ply";
    r.report = dir + "/report.json";
    r.picture = dir + "/render.png";
    r.log = dir + "/design.log";
    return r;
}

}  // namespace

class TestBatchGallery : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;
    QString chromium_;
    std::string out_;

    /// The page's DOM after load, scripts run and pictures loaded.
    QString dumpDom(const QString& fragment) {
        QProcess p;
        const QString url = QUrl::fromLocalFile(QString::fromStdString(out_ + "/index.html")).toString() + fragment;
        p.start(chromium_, {"--headless", "--no-sandbox", "--disable-gpu", "--virtual-time-budget=10000", "--dump-dom", url});
        if (!p.waitForFinished(120000)) {
            p.kill();
            p.waitForFinished();
        }
        return QString::fromUtf8(p.readAllStandardOutput());
    }

    static QStringList cardOrder(const QString& dom) {
        QStringList names;
        static const QRegularExpression card(QStringLiteral("<div class=\"card [a-z]+\" data-name=\"([^\"]+)\""));
        for (auto it = card.globalMatch(dom); it.hasNext();) names << it.next().captured(1);
        return names;
    }

private slots:
    void initTestCase() {
        for (const char* name : {"chromium", "chromium-browser"})
            if (chromium_.isEmpty()) chromium_ = QStandardPaths::findExecutable(name);
        if (chromium_.isEmpty()) QSKIP("chromium not found (apt-get install chromium): the gallery needs a real browser");
        out_ = tmp_.path().toStdString() + "/batch";
        BatchManifest m;
        m.source = "test";
        m.records = {record("stool", "dog", 0.70, 2.5, 0.60, 0.0),   //
                     record("mug", "octopus", 0.90, 1.5, 0.40, 0.002),  //
                     record("table", "cow", 0.80, 3.5, 0.80, 0.001)};
        PairRecord failed;
        failed.pair.base = failed.pair.baseName = "chair";
        failed.pair.animal = failed.pair.animalName = "cat";
        failed.pair.kernelScore = 0.95;
        failed.status = PairRecord::Status::Failed;
        failed.error = "exit 1: chair.ply: <not> a mesh";
        m.records.push_back(failed);
        for (const PairRecord& r : m.records) {
            fs::create_directories(fs::path(out_) / r.pair.name());
            if (r.status == PairRecord::Status::Done)
                Image(64, 48, Rgba{static_cast<std::uint8_t>(r.energy * 50), 120, 200, 255})
                    .writePng((fs::path(out_) / r.picture).string());
        }
        writeBatchManifest(out_, m);
        writeGallery(out_, m, "Gallery test");
    }

    void loadsAndShowsEveryPicture() {
        const QString dom = dumpDom("");
        QVERIFY2(dom.contains("<h1>Gallery test</h1>"), qPrintable(dom.left(2000)));
        QVERIFY2(dom.contains("data-images-loaded=\"3\""), qPrintable(dom.left(2000)));
        QVERIFY(dom.contains("data-images-failed=\"0\""));
        QCOMPARE(dom.count("<img "), 3);
        // The failed pair: a card with its message (escaped), no picture.
        QVERIFY(dom.contains("failed: exit 1: chair.ply: &lt;not&gt; a mesh"));
        // Each done card links its mesh and report.
        QVERIFY(dom.contains("href=\"mug+octopus/result.ply\""));
        QVERIFY(dom.contains("href=\"mug+octopus/report.json\""));
        // Default: kernel score, best first.
        QCOMPARE(cardOrder(dom), (QStringList{"chair+cat", "mug+octopus", "table+cow", "stool+dog"}));
    }

    void sortsByEnergyAndQualityFigures() {
        QString dom = dumpDom("#sort=energy&dir=asc");
        QVERIFY(dom.contains("data-sorted=\"energy\""));
        // Lowest energy first; the failed pair (no energy) last.
        QCOMPARE(cardOrder(dom), (QStringList{"mug+octopus", "stool+dog", "table+cow", "chair+cat"}));
        dom = dumpDom("#sort=energy&dir=desc");
        QCOMPARE(cardOrder(dom), (QStringList{"table+cow", "stool+dog", "mug+octopus", "chair+cat"}));
        dom = dumpDom("#sort=animalKept");  // its better end (high) first
        QVERIFY(dom.contains("data-direction=\"desc\""));
        QCOMPARE(cardOrder(dom), (QStringList{"table+cow", "stool+dog", "mug+octopus", "chair+cat"}));
        dom = dumpDom("#sort=intrusion");  // low first
        QCOMPARE(cardOrder(dom), (QStringList{"stool+dog", "table+cow", "mug+octopus", "chair+cat"}));
        dom = dumpDom("#sort=name&dir=asc");
        QCOMPARE(cardOrder(dom), (QStringList{"chair+cat", "mug+octopus", "stool+dog", "table+cow"}));
        // Every key of the page is offered in its sort menu.
        for (const GalleryKey& k : galleryKeys()) QVERIFY2(dom.contains("<option value=\"" + QString::fromStdString(k.id) + "\""), k.id.c_str());
    }

    void screenshotIsNotBlank() {
        const QString png = tmp_.filePath("gallery.png");
        QProcess p;
        p.start(chromium_, {"--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars", "--window-size=1000,700",
                            "--virtual-time-budget=10000", "--screenshot=" + png,
                            QUrl::fromLocalFile(QString::fromStdString(out_ + "/index.html")).toString()});
        QVERIFY(p.waitForFinished(120000));
        QVERIFY2(QFileInfo(png).size() > 5000, qPrintable(QString::fromUtf8(p.readAllStandardError())));
    }
};

QTEST_GUILESS_MAIN(TestBatchGallery)
#include "test_batch_gallery.moc"
