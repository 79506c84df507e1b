// The workstation's annotation and suggestion tools under Xvfb:
//  * the Library sorted by graph-kernel score against the base equals the engine's
//    ranking (graph/Ranking.h rankAgainst) for that shape, with filters still working;
//  * a salience brush stroke marks faces salient as one undo step, undo restores the
//    overrides exactly, save + reopen keeps them, and the design problem's salience
//    (Eq. 6 input) sees them;
//  * the gash curves of a design lie on the base surface (within rounding) and are drawn
//    red over the result, with the View toggle hiding them;
//  * the German catalogue loads and translates the window's strings.
#include "../support/StudioTestMain.h"
#include "gui/FaceFill.h"
#include "gui/GashCurves.h"
#include "gui/GashOverlay.h"
#include "gui/LabelsDock.h"
#include "gui/LanguageSettings.h"
#include "gui/LibraryDock.h"
#include "gui/LibraryRanking.h"
#include "gui/MainWindow.h"
#include "gui/PreferencesDialog.h"

#include "document/DesignSession.h"
#include "document/EnergyJob.h"
#include "document/ProjectDocument.h"
#include "document/ProjectFile.h"
#include "document/ShapeCatalog.h"
#include "energy/DesignProblem.h"
#include "energy/EnergyEvaluator.h"
#include "graph/Ranking.h"
#include "render/OpenGL.h"
#include "render/ShapeScene.h"
#include "render/Viewport.h"
#include "vdr/TriangleClosestPoint.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QSpinBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QLineEdit>
#include <QListView>
#include <QProcess>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include <memory>

using namespace zm;
using namespace zm::gui;

namespace {

/// Distance from p to triangle (a, b, c) (vdr/TriangleClosestPoint.h).
double pointTriangleDistance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
    return (p - closestPointOnTriangle(p, a, b, c).point).norm();
}

double distanceToMesh(const Vec3& p, const TriangleMesh& m) {
    double best = std::numeric_limits<double>::infinity();
    for (const Tri& t : m.faces)
        best = std::min(best, pointTriangleDistance(p, m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]));
    return best;
}

int countRed(const QImage& image) {
    int n = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const QColor c = image.pixelColor(x, y);
            if (c.red() > 170 && c.green() < 60 && c.blue() < 60) ++n;
        }
    return n;
}

/// The names of the Library view's rows, top to bottom.
QStringList viewOrder(LibraryDock* lib) {
    QStringList out;
    QAbstractItemModel* m = lib->view()->model();
    for (int r = 0; r < m->rowCount(); ++r) out << m->index(r, 0).data(LibraryModel::NameRole).toString();
    return out;
}

}  // namespace

class TestStudioAnnotate : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;
    std::unique_ptr<MainWindow> w_;

    doc::ProjectDocument* doc() const { return w_->document(); }

    /// What a click on the centroid of `face` of `shape` (shown in `slot`) picks.
    render::PickResult pickOnFace(int slot, const Shape& shape, int face) const {
        render::PickResult p;
        p.slot = slot;
        p.face = face;
        const Vec3 c = shape.mesh.faceCentroid(face);
        const auto off = w_->scene()->slotOffset(slot);
        const double s = w_->scene()->slotScale(slot);
        p.position = {s * c.x() + off[0], s * c.y() + off[1], s * c.z() + off[2]};
        return p;
    }

    void use(const char* name) {
        QVERIFY(w_->libraryDock()->select(doc::ShapeSource::library(QString::fromLatin1(name))));
        w_->libraryDock()->useSelected();
    }

private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        QSettings().clear();
        QVERIFY(tmp_.isValid());
        QVERIFY2(render::probeOpenGL().ok, qPrintable(render::probeOpenGL().error));
        MainWindow::Options o;
        o.restoreLayout = false;
        o.interactive = false;
        o.recoveryDir = tmp_.filePath(QStringLiteral("recovery"));
        w_ = std::make_unique<MainWindow>(o);
        w_->resize(1400, 900);
        w_->show();
        QVERIFY(QTest::qWaitForWindowExposed(w_.get()));
        QTRY_VERIFY_WITH_TIMEOUT(w_->catalog()->isLoaded(), 180000);
        QTRY_VERIFY_WITH_TIMEOUT(w_->libraryDock()->ranking()->pending() == 0, 180000);
    }

    void cleanupTestCase() { w_.reset(); }

    void librarySortedByKernelScoreAgainstTheBase() {
        LibraryDock* lib = w_->libraryDock();
        doc::ShapeCatalog* cat = w_->catalog();
        use("chair");
        QVERIFY(doc()->base());
        // The engine's table over the same shapes (graph/Ranking.h).
        std::vector<std::string> names;
        std::vector<ShapeRole> roles;
        std::vector<ShapeGraph> graphs;
        QElapsedTimer graphClock;
        graphClock.start();
        for (int i = 0; i < cat->count(); ++i) {
            QVERIFY(lib->ranking()->graph(i));
            names.push_back(cat->entry(i).name.toStdString());
            roles.push_back(cat->entry(i).role);
            graphs.push_back(buildShapeGraph(*cat->entry(i).shape));
            QVERIFY(*lib->ranking()->graph(i) == graphs.back());
        }
        qInfo("shape graphs of %d library shapes: %.2f s", cat->count(), graphClock.nsecsElapsed() / 1e9);
        const ScoreTable table = scoreTable(names, roles, graphs);
        const int chair = table.find("chair");
        QVERIFY(chair >= 0);
        QElapsedTimer clock;
        clock.start();
        const std::vector<double> scores = lib->ranking()->scoresAgainst(cat->indexOf(doc::ShapeSource::library("chair")));
        qInfo("scores of %zu shapes against chair on the GUI thread: %.2f ms", scores.size(), clock.nsecsElapsed() / 1e6);

        QVERIFY(lib->sortMode() == LibraryDock::SortMode::Name);
        const QStringList byName = viewOrder(lib);
        QStringList sorted = byName;
        std::sort(sorted.begin(), sorted.end(), [](const QString& a, const QString& b) {
            return QString::localeAwareCompare(a.toLower(), b.toLower()) < 0;
        });
        QCOMPARE(byName, sorted);

        lib->setSortMode(LibraryDock::SortMode::SimilarToBase);
        auto* role = lib->findChild<QComboBox*>(QStringLiteral("libraryRoleFilter"));
        for (const ShapeRole r : {ShapeRole::Animal, ShapeRole::Base}) {
            role->setCurrentIndex(role->findData(r == ShapeRole::Animal ? QStringLiteral("animal") : QStringLiteral("base")));
            QStringList expected{QStringLiteral("chair")};  // the reference stays first, whatever the filter
            for (const RankEntry& e : rankAgainst(table, chair, r)) expected << QString::fromStdString(e.name);
            QCOMPARE(viewOrder(lib), expected);
        }
        role->setCurrentIndex(0);
        // Scores in the label and the tooltip.
        const QModelIndex second = lib->view()->model()->index(1, 0);
        const double s = second.data(LibraryModel::ScoreRole).toDouble();
        QCOMPARE(s, table.scores(chair, table.find(second.data(LibraryModel::NameRole).toString().toStdString())));
        QVERIFY(second.data(Qt::DisplayRole).toString().contains(QString::number(s, 'f', 3)));
        QVERIFY(second.data(Qt::ToolTipRole).toString().contains(QStringLiteral("graph-kernel score against chair")));
        QVERIFY(lib->view()->model()->index(0, 0).data(LibraryModel::ReferenceRole).toBool());
        // The search still filters (the reference stays).
        auto* search = lib->findChild<QLineEdit*>(QStringLiteral("librarySearch"));
        search->setText(QStringLiteral("horse"));
        QCOMPARE(viewOrder(lib), (QStringList{QStringLiteral("chair"), QStringLiteral("horse")}));
        search->clear();
        // Another reference: the animal.
        use("horse");
        QVERIFY(doc()->animal());
        lib->setSortMode(LibraryDock::SortMode::SimilarToAnimal);
        QCOMPARE(viewOrder(lib).first(), QStringLiteral("horse"));
        lib->setSortMode(LibraryDock::SortMode::Name);
        QCOMPARE(viewOrder(lib), byName);
    }

    void salienceStrokeUndoSaveReopen() {
        LabelsDock* labels = w_->labelsDock();
        QVERIFY(doc()->animal());
        const QString id = doc()->animalId();
        const Shape before = *doc()->animal();
        labels->setTargetSlot(render::AnimalSlot);
        labels->setBrushTarget(LabelsDock::BrushTarget::Salient);
        labels->setPaintMode(true);
        QVERIFY(w_->scene()->colorMode() == render::SceneColorMode::Salience);  // the view shows what is painted
        // Two dabs on faces that are not salient yet.
        std::vector<int> targets;
        for (int f = 0; f < before.mesh.faceCount() && targets.size() < 2; f += 97)
            if (!before.faceSalient(f)) targets.push_back(f);
        QCOMPARE(targets.size(), std::size_t(2));
        auto pickAt = [&](int f) { return pickOnFace(render::AnimalSlot, before, f); };
        const int steps = doc()->undoStack()->index();
        emit w_->viewport()->brushPressed(pickAt(targets[0]));
        emit w_->viewport()->brushMoved(pickAt(targets[1]));
        emit w_->viewport()->brushReleased();
        QCOMPARE(doc()->undoStack()->index(), steps + 1);  // one stroke, one undo step
        const Shape painted = *doc()->animal();
        for (int f : targets) QVERIFY(painted.faceSalient(f));
        int newlySalient = 0;
        for (int f = 0; f < painted.mesh.faceCount(); ++f) {
            QVERIFY(painted.faceSalient(f) || !before.faceSalient(f));  // the brush only adds
            if (painted.faceSalient(f) && !before.faceSalient(f)) ++newlySalient;
        }
        QVERIFY(newlySalient >= 2);
        QVERIFY(painted.faceSegments == before.faceSegments);  // salience, not segmentation
        // Undo restores the overrides exactly; redo repeats them.
        doc()->undoStack()->undo();
        QVERIFY(doc()->animal()->annotations.faceOverrides == before.annotations.faceOverrides);
        doc()->undoStack()->redo();
        QVERIFY(doc()->animal()->annotations.faceOverrides == painted.annotations.faceOverrides);
        // "Not salient" takes them back off (another single step).
        labels->setBrushTarget(LabelsDock::BrushTarget::NotSalient);
        emit w_->viewport()->brushPressed(pickAt(targets[0]));
        emit w_->viewport()->brushReleased();
        QCOMPARE(doc()->undoStack()->index(), steps + 2);
        QVERIFY(!doc()->animal()->faceSalient(targets[0]));
        doc()->undoStack()->undo();
        labels->setPaintMode(false);
        labels->setBrushTarget(LabelsDock::BrushTarget::Segment);

        // Save, reopen: the overrides come back.
        const QString path = tmp_.filePath(QStringLiteral("salience.zoomorph"));
        QVERIFY(w_->saveProjectAs(path));
        const doc::ProjectContents reopened = doc::loadProject(path, w_->catalog()->resolver());
        const doc::ProjectShape* shape = nullptr;
        for (const doc::ProjectShape& s : reopened.shapes)
            if (s.id == id) shape = &s;
        QVERIFY(shape);
        QVERIFY(shape->shape->annotations.faceOverrides == painted.annotations.faceOverrides);
        for (int f : targets) QVERIFY(shape->shape->faceSalient(f));

        // The next design sees them: the problem's salient faces (E_s, Eq. 6) grow.
        ProblemOptions po;
        po.animalProxyFaces = 2000;
        po.baseProxyFaces = 500;
        const DesignProblem was(*doc()->base(), before, po);
        const DesignProblem now(*doc()->base(), *doc()->animal(), po);
        auto salientArea = [](const DesignProblem& p) {
            double a = 0;
            for (int f = 0; f < p.animalProxy().mesh.faceCount(); ++f)
                if (p.animalFaceSalient()[f]) a += p.animalProxy().mesh.faceArea(f);
            return a;
        };
        qInfo("salient proxy area: %.5f before, %.5f after the stroke", salientArea(was), salientArea(now));
        QVERIFY(salientArea(now) > salientArea(was));
    }

    // The fill tool's region (gui/FaceFill.h) on a hand-made strip of four triangles:
    // 0-1 share an edge, 1-2 share one, 2-3 share one; segments 0 0 1 0.
    void fillRegionStaysInsideTheClickedSegment() {
        TriangleMesh m;
        m.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 0), Vec3(2, 0, 0), Vec3(2, 1, 0)};
        m.faces = {Tri(0, 1, 2), Tri(1, 3, 2), Tri(1, 4, 3), Tri(4, 5, 3)};
        const std::vector<int> segments{0, 0, 1, 0};
        QCOMPARE(fillRegion(m, segments, 0), (QVector<int>{0, 1}));  // face 3 is segment 0 but not connected within it
        QCOMPARE(fillRegion(m, segments, 2), (QVector<int>{2}));
        QCOMPARE(fillRegion(m, {}, 3), (QVector<int>{0, 1, 2, 3}));  // unsegmented: the connected component
        QVERIFY(fillRegion(m, segments, 4).isEmpty());
    }

    // One click with the fill tool moves a whole segment of the chair into a new segment.
    void fillToolPaintsOneSegmentInOneStep() {
        LabelsDock* labels = w_->labelsDock();
        QVERIFY(doc()->base());
        const Shape before = *doc()->base();
        QVERIFY(before.segmented());
        labels->setTargetSlot(render::BaseSlot);
        labels->setBrushTarget(LabelsDock::BrushTarget::Segment);
        labels->setFillTool(true);
        labels->setPaintMode(true);
        const int seed = before.mesh.faceCount() / 3;
        const int from = before.faceSegments[static_cast<std::size_t>(seed)];
        const int into = *std::max_element(before.faceSegments.begin(), before.faceSegments.end()) + 1;
        labels->segmentBox()->setValue(into);
        const render::PickResult pick = pickOnFace(render::BaseSlot, before, seed);
        const int steps = doc()->undoStack()->index();
        emit w_->viewport()->brushPressed(pick);
        emit w_->viewport()->brushMoved(pick);  // moving does nothing with the fill tool
        emit w_->viewport()->brushReleased();
        QCOMPARE(doc()->undoStack()->index(), steps + 1);
        const Shape filled = *doc()->base();
        const QVector<int> region = fillRegion(before.mesh, before.faceSegments, seed);
        int moved = 0;
        for (int f = 0; f < filled.mesh.faceCount(); ++f) {
            const bool inRegion = std::binary_search(region.begin(), region.end(), f);
            QCOMPARE(filled.faceSegments[static_cast<std::size_t>(f)], inRegion ? into : before.faceSegments[static_cast<std::size_t>(f)]);
            if (inRegion) ++moved;
        }
        const auto total = std::count(before.faceSegments.begin(), before.faceSegments.end(), from);
        qInfo("fill: %d of the %d faces of segment %d moved into segment %d", moved, int(total), from, into);
        QVERIFY(moved > 1 && moved <= total);
        doc()->undoStack()->undo();
        QVERIFY(doc()->base()->faceSegments == before.faceSegments);
        labels->setPaintMode(false);
        labels->setFillTool(false);
    }

    void gashCurvesLieOnTheBaseSurface() {
        QVERIFY(doc()->base() && doc()->animal());
        // A design session at the rest configuration of chair + horse: the animal placed
        // into the chair (the search's starting point), without running a whole design.
        doc::PluginService plugins;
        auto session = std::make_shared<doc::DesignSession>();
        ProblemOptions po;
        po.animalProxyFaces = 2000;
        po.baseProxyFaces = 2000;
        session->problem = std::make_shared<const DesignProblem>(*doc()->base(), *doc()->animal(), po);
        {
            EnergyEvaluator ev(*session->problem, plugins.host());
            session->configuration = ev.restConfiguration();
        }
        auto result = std::make_shared<doc::DesignResult>();
        result->baseId = doc()->baseId();
        result->animalId = doc()->animalId();
        result->mesh = session->problem->baseProxy().mesh;
        result->mesh.append(session->problem->animalProxy().mesh);
        result->session = session;
        QVERIFY(w_->action(QStringLiteral("actionShowGash"))->isChecked());
        QVERIFY(doc()->setResult(result));
        QTRY_VERIFY_WITH_TIMEOUT(!w_->gashOverlay()->isRunning(), 60000);
        const GashCurves* curves = w_->gashOverlay()->curves();
        QVERIFY(curves);
        QVERIFY(curves->segments.size() > 20);
        const double diag = session->problem->baseProxy().mesh.bounds().diagonal().norm();
        qInfo("gash curves: %zu segments, length %.3f (base diagonal %.3f)", curves->segments.size(), curves->length(), diag);
        QVERIFY(curves->length() > 0.05 * diag);
        // On the base surface (and on the animal's: they are where the two cross).
        double worstBase = 0, worstAnimal = 0;
        for (std::size_t i = 0; i < curves->segments.size(); i += 7)
            for (const Vec3& p : {curves->segments[i].a, curves->segments[i].b}) {
                worstBase = std::max(worstBase, distanceToMesh(p, curves->deformedBase));
                worstAnimal = std::max(worstAnimal, distanceToMesh(p, curves->deformedAnimal));
            }
        qInfo("worst distance to the base %.2e, to the animal %.2e", worstBase, worstAnimal);
        QVERIFY(worstBase < 1e-9 * diag);
        QVERIFY(worstAnimal < 1e-9 * diag);
        // At rest the base is not deformed: the curves are on the base proxy itself.
        for (std::size_t v = 0; v < curves->deformedBase.vertices.size(); v += 50)
            QVERIFY((curves->deformedBase.vertices[v] - session->problem->baseProxy().mesh.vertices[v]).norm() < 1e-9 * diag);

        // Drawn in red over the result; the View toggle hides them.
        render::ShapeScene* scene = w_->scene();
        QVERIFY(scene->hasResult() && scene->resultVisible());
        QCOMPARE(scene->gashSegmentCount(), static_cast<int>(curves->segments.size()));
        QVERIFY(scene->gashCurvesShown());
        scene->setBackground(Qt::white);
        const int redOn = countRed(w_->viewport()->grabImage());
        w_->action(QStringLiteral("actionShowGash"))->setChecked(false);
        QVERIFY(!scene->gashCurvesShown());
        const int redOff = countRed(w_->viewport()->grabImage());
        qInfo("red pixels: %d with the curves, %d without", redOn, redOff);
        QVERIFY(redOn > redOff + 100);
        w_->action(QStringLiteral("actionShowGash"))->setChecked(true);
        QTRY_VERIFY_WITH_TIMEOUT(!w_->gashOverlay()->isRunning(), 60000);
        QVERIFY(scene->gashCurvesShown());
        // Undo removes the result and its curves.
        doc()->undoStack()->undo();
        QVERIFY(!doc()->result());
        QVERIFY(!scene->hasGashCurves());
    }

    void languageSwitchLoadsGerman() {
        QVERIFY2(QFileInfo::exists(QDir(translationsDirectory()).filePath(QStringLiteral("zoomorph_de.qm"))),
                 qPrintable(translationsDirectory()));
        QCOMPARE(normalizeLanguage(QStringLiteral("de-DE")), QStringLiteral("de"));
        QCOMPARE(normalizeLanguage(QStringLiteral("zh")), QStringLiteral("zh_CN"));
        QVERIFY(normalizeLanguage(QStringLiteral("system")).isEmpty() && !normalizeLanguage(QStringLiteral("system")).isNull());
        QVERIFY(normalizeLanguage(QStringLiteral("klingon")).isNull());
        bool german = false;
        for (const LanguageChoice& l : availableLanguages()) german = german || l.code == QLatin1String("de");
        QVERIFY(german);

        QString error;
        QVERIFY2(installLanguage(QStringLiteral("de"), &error), qPrintable(error));
        QCOMPARE(installedLanguage(), QStringLiteral("de"));
        // tr() of a class in namespace zm::gui asks for its qualified context.
        QCOMPARE(LabelsDock::tr("Labels"), QStringLiteral("Beschriftungen"));
        QCOMPARE(QCoreApplication::translate("zm::gui::StudioOptions",
                                             "Zoomorph Studio: computational zoomorphic design (after Duncan et al. 2015)."),
                 QStringLiteral("Zoomorph Studio: computergestütztes zoomorphes Design (nach Duncan et al. 2015)."));
        {
            LabelsDock dock(doc());
            QCOMPARE(dock.windowTitle(), QStringLiteral("Beschriftungen"));
        }
        // The files' own tr() helpers ask for "zm::doc::DesignJob", "zm::doc::ProjectFile",
        // "zm::render::ShapeScene"; lupdate filed those strings under the scope of each call
        // ("zm::doc", "zm::doc::Reader", "ShapeScene::Impl"). zoomorph_contexts.txt finds them.
        QCOMPARE(QCoreApplication::translate("zm::doc::DesignJob",
                                             "Preparing the design problem (placement, proxies, deformation model)…"),
                 QStringLiteral("Entwurfsproblem wird vorbereitet (Platzierung, Stellvertreter, Verformungsmodell) …"));
        QCOMPARE(QCoreApplication::translate("zm::doc::ProjectFile", "expected an object"), QStringLiteral("Objekt erwartet"));
        QCOMPARE(QCoreApplication::translate("zm::render::ShapeScene", "Colours: segments"), QStringLiteral("Farben: Segmente"));
        QVERIFY(!installLanguage(QStringLiteral("xx"), &error));
        QVERIFY(error.contains(QStringLiteral("zoomorph_xx.qm")));
        QCOMPARE(installedLanguage(), QStringLiteral("en"));
        QCOMPARE(LabelsDock::tr("Labels"), QStringLiteral("Labels"));

        // Preferences save the choice (applied at the next start).
        PreferencesDialog prefs;
        QComboBox* box = prefs.languageBox();
        box->setCurrentIndex(box->findData(QStringLiteral("de")));
        QVERIFY(prefs.apply());
        QCOMPARE(savedLanguage(), QStringLiteral("de"));
        QVERIFY(!prefs.findChild<QLabel*>(QStringLiteral("languageNote"))->text().isEmpty());
        saveLanguage(QString());

        // The executable: --language de translates its help.
        QProcess p;
        p.start(QCoreApplication::applicationDirPath() + QStringLiteral("/zoomorph-studio"),
                {QStringLiteral("--language"), QStringLiteral("de"), QStringLiteral("--help")});
        QVERIFY(p.waitForFinished(60000));
        QCOMPARE(p.exitCode(), 0);
        QVERIFY(QString::fromUtf8(p.readAllStandardOutput()).contains(QStringLiteral("computergestütztes zoomorphes Design")));
        p.start(QCoreApplication::applicationDirPath() + QStringLiteral("/zoomorph-studio"),
                {QStringLiteral("--language"), QStringLiteral("klingon"), QStringLiteral("--help")});
        QVERIFY(p.waitForFinished(60000));
        QCOMPARE(p.exitCode(), 2);
        QVERIFY(QString::fromUtf8(p.readAllStandardError()).contains(QStringLiteral("unknown language")));
    }
};

ZM_STUDIO_TEST_MAIN(TestStudioAnnotate, "test_studio_annotate")

#include "test_studio_annotate.moc"
