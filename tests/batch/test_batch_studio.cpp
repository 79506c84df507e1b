// The studio's File ▸ Open Batch (gui/BatchDock.h): a batch folder's manifest shows as a
// gallery dock — a picture per designed pair, failed pairs with their message, sortable —
// and double-clicking a pair opens it as a project with its result (read from the pair's
// mesh and report; nothing is designed). The batch here is written by the engine's own
// manifest writer around a finished design's files (a closed cube standing in for the
// mesh, a design report).
#include "gui/BatchDock.h"
#include "gui/MainWindow.h"

#include "batch/BatchManifest.h"
#include "document/DesignResult.h"
#include "document/ProjectDocument.h"
#include "io/MeshIO.h"
#include "raster/Image.h"
#include "render/OpenGL.h"
#include "run/DesignReportJson.h"

#include <QListWidget>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using namespace zm;
using namespace zm::gui;

namespace {

TriangleMesh cube() {
    TriangleMesh m;
    for (int i = 0; i < 8; ++i) m.vertices.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
    const int f[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                          {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
    for (const auto& t : f) m.faces.emplace_back(t[0], t[1], t[2]);
    return m;
}

PairRecord donePair(const fs::path& out, const std::string& base, const std::string& animal, double energy) {
    PairRecord r;
    r.pair.base = r.pair.baseName = base;
    r.pair.animal = r.pair.animalName = animal;
    r.status = PairRecord::Status::Done;
    r.energy = energy;
    r.quality.animalKept = 0.5;
    const std::string dir = r.pair.name();
    fs::create_directories(out / dir);
    r.mesh = dir + "/result.ply";
    r.report = dir + "/report.json";
    r.picture = dir + "/render.png";
    writeMesh((out / r.mesh).string(), cube());
    DesignReport report;
    report.baseName = base;
    report.seed = 7;
    AnimalDesignReport a;
    a.name = animal;
    a.refined.animalHandles = {Vec3(0, 0, 0)};
    a.refinedEnergy.total = a.searchedEnergy.total = energy;
    report.animals.push_back(a);
    std::ofstream(out / r.report) << designReportJson(report).dump(2);
    Image(160, 120, Rgba{90, 140, 200, 255}).writePng((out / r.picture).string());
    return r;
}

}  // namespace

class TestBatchStudio : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;
    std::unique_ptr<MainWindow> w_;
    fs::path out_;

private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        QSettings().clear();
        QVERIFY2(render::probeOpenGL().ok, qPrintable(render::probeOpenGL().error));
        out_ = fs::path(tmp_.path().toStdString()) / "batch";
        BatchManifest m;
        m.records = {donePair(out_, "stool", "dog", 2.5), donePair(out_, "mug", "octopus", 1.5)};
        PairRecord failed;
        failed.pair.base = failed.pair.baseName = "chair";
        failed.pair.animal = failed.pair.animalName = "cat";
        failed.status = PairRecord::Status::Failed;
        failed.error = "exit 1: chair.ply: not a mesh";
        m.records.push_back(failed);
        writeBatchManifest(out_.string(), m);

        MainWindow::Options o;
        o.restoreLayout = false;
        o.interactive = false;
        o.loadLibrary = false;
        o.recoveryDir = tmp_.filePath(QStringLiteral("recovery"));
        w_ = std::make_unique<MainWindow>(o);
        w_->show();
        QVERIFY(QTest::qWaitForWindowExposed(w_.get()));
    }

    void cleanupTestCase() { w_.reset(); }

    void openBatchShowsTheGallery() {
        QVERIFY(w_->action(QStringLiteral("actionOpenBatch")));
        QVERIFY(!w_->batchDock()->isVisible());
        QVERIFY(!w_->openBatch(tmp_.filePath(QStringLiteral("nothing-here"))));  // a message, no crash
        QVERIFY2(w_->lastError().contains("batch.json"), qPrintable(w_->lastError()));
        QVERIFY(w_->openBatch(QString::fromStdString(out_.string())));
        QVERIFY(w_->batchDock()->isVisible());
        QListWidget* v = w_->batchDock()->view();
        QCOMPARE(v->count(), 3);
        w_->batchDock()->sortBy(QStringLiteral("energy"));
        QVERIFY(v->item(0)->text().startsWith("mug + octopus"));
        QVERIFY(!v->item(0)->icon().isNull());
        QVERIFY(v->item(2)->text().startsWith("chair + cat"));  // no energy: last
        QCOMPARE(v->item(2)->toolTip(), QStringLiteral("exit 1: chair.ply: not a mesh"));
    }

    void doubleClickOpensThePairWithItsResult() {
        QListWidget* v = w_->batchDock()->view();
        w_->batchDock()->sortBy(QStringLiteral("name"));
        QVERIFY(v->item(2)->text().startsWith("stool + dog"));
        w_->batchDock()->activate(2);
        doc::ProjectDocument* d = w_->document();
        QVERIFY(d->base() && d->animal());
        QCOMPARE(QString::fromStdString(d->base()->name), QStringLiteral("stool"));
        QCOMPARE(QString::fromStdString(d->animal()->name), QStringLiteral("dog"));
        QVERIFY(d->result());
        QCOMPARE(d->result()->mesh.faceCount(), 12);
        QCOMPARE(d->result()->refinedEnergy, 2.5);
        QCOMPARE(d->result()->baseId, d->baseId());
        QVERIFY(!d->result()->reportJson.empty());
        // A failed pair opens nothing.
        w_->batchDock()->activate(0);  // chair + cat
        QCOMPARE(QString::fromStdString(d->base()->name), QStringLiteral("stool"));
    }
};

QTEST_MAIN(TestBatchStudio)
#include "test_batch_studio.moc"
