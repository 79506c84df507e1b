// Issue 16 in the studio: Import mesh runs the automatic annotation and opens the label
// editor on it, under Xvfb:
//  * a raw mesh (the default chair's triangles, no sidecar; a manifest.csv says "chair") is
//    imported as it is (one segment), the Labels dock comes up and, seconds later, shows the
//    suggestion — names (seat ...), VDR labels transferred from the labelled chairs, the up
//    axis; Accept
//    replaces the shape's segments and labels as one undo step, Undo brings back the shape
//    as imported and the suggestion, Redo accepts again;
//  * Cancel stops a running annotation: no suggestion, no message, the shape unchanged;
//  * two meshes imported in a row both get their suggestion (the second one waits);
//  * a mesh the annotation cannot handle (an open sheet: its shape diameter is undefined)
//    gives a message naming the file, and the shape stays as imported;
//  * a raw benchmark horse (shared data; role from the folder's manifest.csv) gets a
//    skeleton, leg names and a salient head, and accepting it makes it the animal; a saved
//    and reopened project keeps its skeleton and weights.
#include "../support/StudioTestMain.h"
#include "gui/LabelsDock.h"
#include "gui/MainWindow.h"
#include "gui/SegmentTableModel.h"
#include "gui/SuggestionPanel.h"

#include "document/ProjectDocument.h"
#include "document/ProjectFile.h"
#include "document/ShapeCatalog.h"
#include "io/MeshIO.h"
#include "library/DefaultLibrary.h"
#include "render/OpenGL.h"

#include "TestData.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QFile>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include <memory>
#include <set>

using namespace zm;
using namespace zm::gui;

namespace {
QList<QMessageBox*> errorBoxes(QWidget* w) {
    QList<QMessageBox*> out;
    for (QMessageBox* b : w->findChildren<QMessageBox*>(QStringLiteral("errorMessage")))
        if (b->isVisible()) out << b;
    return out;
}

/// The suggested names shown in the panel's table.
QStringList suggestedNames(const SuggestionPanel* p) {
    QStringList out;
    for (int r = 0; r < p->table()->rowCount(); ++r) out << p->table()->item(r, 1)->text();
    return out;
}

std::set<std::string> segmentNames(const Shape& s) {
    std::set<std::string> out;
    for (const auto& [id, info] : s.annotations.segments) out.insert(info.name);
    return out;
}
}  // namespace

class TestStudioImport : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;
    std::unique_ptr<MainWindow> w_;

    doc::ProjectDocument* doc() const { return w_->document(); }
    SuggestionPanel* panel() const { return w_->labelsDock()->suggestionPanel(); }

    /// Writes only the triangles of a default shape (no sidecar: a raw mesh).
    QString rawMesh(const char* name, const QString& file) {
        const QString path = tmp_.filePath(file);
        writeMesh(path.toStdString(), makeDefaultShape(name).mesh);
        return path;
    }

    /// Imports `path` and waits for the import itself (the annotation runs on).
    QString import(const QString& path) {
        QSignalSpy done(w_.get(), &MainWindow::importFinished);
        if (!w_->importMesh(path)) return {};
        if (!done.wait(60000) || !done.at(0).at(0).toBool()) return {};
        return doc()->idForSource(doc::ShapeSource::file(QFileInfo(path).absoluteFilePath()));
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
    }

    void cleanupTestCase() { w_.reset(); }

    void importSuggestsAcceptAndUndo() {
        // A manifest.csv beside the mesh gives its role and category (as in the benchmark
        // folder); the up axis is left to the estimate ("?").
        {
            QFile m(tmp_.filePath(QStringLiteral("manifest.csv")));
            QVERIFY(m.open(QIODevice::WriteOnly));
            m.write("id,category,role,up\nraw-chair,chair,base,?\n");
        }
        const QString id = import(rawMesh("chair", QStringLiteral("raw-chair.off")));
        QVERIFY(!id.isEmpty());
        const Shape* s = doc()->shape(id);
        QVERIFY(s);
        QCOMPARE(doc()->baseId(), id);
        // Imported as it is: one segment until the suggestion is accepted.
        QCOMPARE(s->segmentIds().size(), std::size_t(1));
        // The label editor is open on it while the annotation runs.
        QVERIFY(w_->labelsDock()->isVisible() && !w_->labelsDock()->visibleRegion().isEmpty());
        QCOMPARE(w_->labelsDock()->targetShapeId(), id);
        QCOMPARE(panel()->shapeId(), id);
        QVERIFY(w_->labelsDock()->suggestionShown());
        QTRY_VERIFY_WITH_TIMEOUT(!panel()->isRunning(), 120000);
        QVERIFY2(errorBoxes(w_.get()).isEmpty(), qPrintable(w_->lastError()));
        const doc::AnnotationSuggestion* g = doc()->suggestion(id);
        QVERIFY(g);
        QCOMPARE(s->segmentIds().size(), std::size_t(1));  // still: a suggestion is not an edit

        // The dock shows the suggestion: names, labels from the labelled chairs, the up axis.
        const QStringList names = suggestedNames(panel());
        qInfo("suggested for the raw chair: %s\n%s", qPrintable(names.join(QStringLiteral(", "))),
              qPrintable(panel()->summaryLabel()->text()));
        QCOMPARE(panel()->table()->rowCount(), static_cast<int>(g->annotations.segments.size()));
        QVERIFY(names.size() >= 3);
        // (The SDF keeps this one-piece chair's legs in one "body" segment: its names are
        // seat, back, body and parts; leg naming is test_annotate_naming's.)
        QVERIFY(names.contains(QStringLiteral("seat")));
        QCOMPARE(panel()->categoryBox()->currentText(), QStringLiteral("chair"));  // from manifest.csv
        QVERIFY(g->labelReferences >= 1);
        int restricted = 0;
        for (int r = 0; r < panel()->table()->rowCount(); ++r)
            restricted += panel()->table()->item(r, 2)->text().startsWith(QStringLiteral("restricted"));
        QVERIFY2(restricted >= 1, "no transferred restricted label shown");
        QVERIFY(panel()->summaryLabel()->text().contains(QStringLiteral("Up +y")));
        QVERIFY(panel()->summaryLabel()->text().contains(QStringLiteral("VDR labels from")));
        QVERIFY(panel()->acceptButton()->isEnabled());

        // Accept: one undo step that replaces segments and labels.
        const std::size_t suggestedSegments = g->annotations.segments.size();
        const int steps = doc()->undoStack()->count();
        QTest::mouseClick(panel()->acceptButton(), Qt::LeftButton);
        QCOMPARE(doc()->undoStack()->count(), steps + 1);
        s = doc()->shape(id);
        QCOMPARE(s->segmentIds().size(), suggestedSegments);
        QVERIFY(segmentNames(*s).count("seat"));
        QCOMPARE(w_->labelsDock()->model()->rowCount(), static_cast<int>(s->annotations.segments.size()));
        QVERIFY(!doc()->suggestion(id));
        QVERIFY(!panel()->acceptButton()->isEnabled());
        QVERIFY(!w_->labelsDock()->suggestionShown());  // back to the segment table, to edit
        const std::vector<int> accepted = s->faceSegments;

        // Undo: the shape as imported and the suggestion back; redo accepts again.
        w_->action(QStringLiteral("actionUndo"))->trigger();
        s = doc()->shape(id);
        QCOMPARE(s->segmentIds().size(), std::size_t(1));
        QCOMPARE(segmentNames(*s), std::set<std::string>{"whole"});
        QVERIFY(doc()->suggestion(id));
        QCOMPARE(suggestedNames(panel()), names);
        QVERIFY(panel()->acceptButton()->isEnabled());
        w_->action(QStringLiteral("actionRedo"))->trigger();
        QVERIFY(doc()->shape(id)->faceSegments == accepted);
        QVERIFY(!doc()->suggestion(id));
    }

    void cancelStopsTheAnnotation() {
        const QString id = import(rawMesh("table", QStringLiteral("raw-table.off")));
        QVERIFY(!id.isEmpty());
        QVERIFY(panel()->isRunning());
        QSignalSpy ended(panel(), &SuggestionPanel::runFinished);
        panel()->cancel();
        QCOMPARE(ended.count(), 1);
        QVERIFY(!panel()->isRunning());
        QTest::qWait(3000);  // a late result of the worker must be dropped
        QVERIFY(!doc()->suggestion(id));
        QVERIFY(errorBoxes(w_.get()).isEmpty());
        QCOMPARE(doc()->shape(id)->segmentIds().size(), std::size_t(1));
        QVERIFY(panel()->suggestButton()->isEnabled());
    }

    void twoImportsInARowBothGetASuggestion() {
        // The second import's annotation waits for the first one's (one worker).
        const QString a = import(rawMesh("stool", QStringLiteral("raw-stool.off")));
        const QString b = import(rawMesh("vase", QStringLiteral("raw-vase.off")));
        QVERIFY(!a.isEmpty() && !b.isEmpty() && a != b);
        QVERIFY(panel()->isRunning());
        QTRY_VERIFY_WITH_TIMEOUT(!panel()->isRunning(), 120000);
        QVERIFY2(errorBoxes(w_.get()).isEmpty(), qPrintable(w_->lastError()));
        QVERIFY(doc()->suggestion(a));
        QVERIFY(doc()->suggestion(b));
    }

    void aMeshTheAnnotationCannotHandleGivesAMessage() {
        // An open sheet (a 12 × 12 grid of squares, no volume): every SDF ray misses.
        TriangleMesh sheet;
        const int n = 12;
        for (int j = 0; j <= n; ++j)
            for (int i = 0; i <= n; ++i) sheet.vertices.push_back(Vec3(i, 0.1 * std::sin(i + j), j) / n);
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
                sheet.faces.push_back({a, c, b});
                sheet.faces.push_back({b, c, d});
            }
        const QString path = tmp_.filePath(QStringLiteral("open-sheet.off"));
        writeMesh(path.toStdString(), sheet);
        QSignalSpy shown(w_.get(), &MainWindow::errorShown);
        const QString id = import(path);
        QVERIFY(!id.isEmpty());
        QTRY_VERIFY_WITH_TIMEOUT(!panel()->isRunning(), 60000);
        QCOMPARE(shown.count(), 1);
        qInfo("message: %s", qPrintable(w_->lastError()));
        QVERIFY(w_->lastError().contains(QStringLiteral("open-sheet.off")));
        QVERIFY(w_->lastError().contains(QStringLiteral("shape diameter")));
        QVERIFY(!doc()->suggestion(id));
        QCOMPARE(doc()->shape(id)->segmentIds().size(), std::size_t(1));
        for (QMessageBox* b : errorBoxes(w_.get())) b->close();
    }

    void rawBenchmarkHorseBecomesTheAnimal() {
        ZM_REQUIRE_SHARED_DATA();
        // The benchmark folder's manifest.csv says animal (fourleg); its human segmentation
        // 382_0.seg is kept and named from the skeleton.
        const QString id = import(QString::fromStdString(zmtest::sharedPath(QStringLiteral("benchmark/382.off"))));
        QVERIFY(!id.isEmpty());
        QCOMPARE(doc()->animalId(), id);
        QCOMPARE(w_->labelsDock()->targetShapeId(), id);
        QTRY_VERIFY_WITH_TIMEOUT(!panel()->isRunning(), 180000);
        QVERIFY2(errorBoxes(w_.get()).isEmpty(), qPrintable(w_->lastError()));
        const doc::AnnotationSuggestion* g = doc()->suggestion(id);
        QVERIFY(g);
        const QStringList names = suggestedNames(panel());
        qInfo("suggested for 382: %s\n%s", qPrintable(names.join(QStringLiteral(", "))),
              qPrintable(panel()->summaryLabel()->text()));
        QVERIFY(g->rigged && g->annotations.lbs);
        QCOMPARE(g->namingMethod, QStringLiteral("skeleton"));
        QVERIFY(std::any_of(names.begin(), names.end(), [](const QString& n) { return n.startsWith(QStringLiteral("leg-")); }));
        QVERIFY(!g->salient.isEmpty());
        QVERIFY(panel()->summaryLabel()->text().contains(QStringLiteral("Salient:")));
        QVERIFY(panel()->summaryLabel()->text().contains(QStringLiteral("Skeleton of")));
        // Mesh saliency per segment in its column; the head stands out more than the torso.
        double head = -1, torso = -1;
        for (int r = 0; r < panel()->table()->rowCount(); ++r) {
            const QString n = panel()->table()->item(r, 1)->text(), v = panel()->table()->item(r, 4)->text();
            QVERIFY2(!v.isEmpty(), qPrintable(n));
            if (n == QLatin1String("head")) head = v.toDouble();
            if (n == QLatin1String("torso")) torso = v.toDouble();
        }
        QVERIFY2(head > torso && torso >= 0, qPrintable(QStringLiteral("head %1, torso %2").arg(head).arg(torso)));
        QVERIFY(doc()->acceptSuggestion(id));
        const Shape* s = doc()->shape(id);
        QVERIFY(s->annotations.lbs);
        int salient = 0;
        for (const auto& [sid, info] : s->annotations.segments) salient += info.salient;
        QVERIFY(salient >= 1);
        QCOMPARE(doc()->animalId(), id);
        // Saved and reopened: the accepted skeleton and weights come back (the mesh file
        // has no .tgf / .dmat sidecars), so the animal can be designed from the project.
        const QString project = tmp_.filePath(QStringLiteral("horse.zoomorph"));
        doc::saveProject(doc()->contents(), project);
        const doc::ProjectContents back = doc::loadProject(project);
        const doc::ProjectShape* reopened = nullptr;
        for (const doc::ProjectShape& p : back.shapes)
            if (p.id == id) reopened = &p;
        QVERIFY(reopened && reopened->deformerEdited);
        const auto& lbs = reopened->shape->annotations.lbs;
        QVERIFY(lbs);
        QCOMPARE(lbs->skeleton.jointCount(), s->annotations.lbs->skeleton.jointCount());
        QVERIFY(lbs->skeleton.joints == s->annotations.lbs->skeleton.joints);
        QVERIFY(lbs->weights == s->annotations.lbs->weights);
        QVERIFY(reopened->shape->faceSegments == s->faceSegments);
        // Undo restores the shape as imported, without a stored deformer.
        doc()->undoStack()->undo();
        QVERIFY(!doc()->findShape(id)->deformerEdited);
    }
};

ZM_STUDIO_TEST_MAIN(TestStudioImport, "test_studio_import")
#include "test_studio_import.moc"
