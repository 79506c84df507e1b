// The workstation end to end under Xvfb, driven through its widgets: the default library
// loads with thumbnails and filters; choosing a chair and a horse; a weight changed and
// undone/redone; a VDR label edited in the table and undone; faces painted with the brush
// and undone; the energy evaluated on a worker thread (and cancelled); the project saved,
// closed, reopened and compared; a corrupt project and a broken mesh give a message and
// change nothing; broken plugins are reported, not fatal; the view renders; the dock
// layout is restored; autosave recovery; and `zoomorph-studio --screenshot` writes a PNG
// of the requested size (also without OpenGL, and on the offscreen platform).
#include "../support/StudioTestMain.h"
#include "gui/BatchDock.h"
#include "gui/DesignDock.h"
#include "gui/DockTable.h"
#include "gui/StudioOptions.h"
#include "gui/TermParameterPanel.h"
#include "gui/LabelsDock.h"
#include "gui/LibraryDock.h"
#include "gui/LogDock.h"
#include "gui/MainWindow.h"
#include "gui/MonitorDock.h"
#include "gui/SceneController.h"
#include "gui/SegmentTableModel.h"

#include "document/Autosave.h"
#include "document/DesignJob.h"
#include "document/DesignSession.h"
#include "document/DesignTerms.h"
#include "document/ProjectDocument.h"
#include "document/ProjectFile.h"
#include "document/RecentFiles.h"
#include "document/ShapeCatalog.h"
#include "library/DefaultLibrary.h"
#include "render/OpenGL.h"
#include "render/ShapeScene.h"
#include "render/Viewport.h"
#include "render/VtkOpenGLWidget.h"
#include "io/MeshIO.h"
#include "shape/ShapeIO.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QMenu>
#include <QCheckBox>
#include <QElapsedTimer>
#include <QLineEdit>
#include <QListWidget>
#include <QListView>
#include <QMessageBox>
#include <QProcess>
#include <QPushButton>
#include <QSpinBox>
#include <QSettings>
#include <QSlider>
#include <QStandardPaths>
#include <QTableView>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QToolButton>
#include <QUndoStack>
#include <QtTest>

#include <cmath>
#include <memory>

using namespace zm;
using namespace zm::gui;

namespace {

int countNonBackground(const QImage& image, QColor bg, QRect r = {}) {
    if (r.isNull()) r = image.rect();
    int n = 0;
    for (int y = r.top(); y <= r.bottom(); ++y)
        for (int x = r.left(); x <= r.right(); ++x) {
            const QColor c = image.pixelColor(x, y);
            if (std::abs(c.red() - bg.red()) + std::abs(c.green() - bg.green()) + std::abs(c.blue() - bg.blue()) > 24) ++n;
        }
    return n;
}

int countReddish(const QImage& image) {
    int n = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const QColor c = image.pixelColor(x, y);
            if (c.red() > 120 && c.red() > c.green() + 50 && c.red() > c.blue() + 50) ++n;
        }
    return n;
}

QString studioExecutable() { return QCoreApplication::applicationDirPath() + QStringLiteral("/zoomorph-studio"); }

/// The error boxes the window opened (non-blocking, window-modal), newest last.
QList<QMessageBox*> errorBoxes(QWidget* w) {
    QList<QMessageBox*> out;
    for (QMessageBox* b : w->findChildren<QMessageBox*>(QStringLiteral("errorMessage")))
        if (b->isVisible()) out << b;
    return out;
}

void closeErrorBoxes(QWidget* w) {
    for (QMessageBox* b : errorBoxes(w)) b->close();
    QCoreApplication::processEvents();
}

}  // namespace

class TestStudio : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;
    std::unique_ptr<MainWindow> w_;

    MainWindow::Options options() const {
        MainWindow::Options o;
        o.restoreLayout = false;
        o.interactive = false;
        o.recoveryDir = tmp_.filePath(QStringLiteral("recovery"));
        return o;
    }

    doc::ProjectDocument* doc() const { return w_->document(); }

    /// Selects a library entry by name and presses "Use in design".
    void use(const char* name) {
        LibraryDock* lib = w_->libraryDock();
        QVERIFY(lib->select(doc::ShapeSource::library(QString::fromLatin1(name))));
        auto* button = lib->findChild<QPushButton*>(QStringLiteral("libraryUseButton"));
        QVERIFY(button && button->isEnabled());
        QTest::mouseClick(button, Qt::LeftButton);
    }

    /// Row of the biggest segment of the base whose zone is free (-1 if none).
    int freeRow() const {
        SegmentTableModel* m = w_->labelsDock()->model();
        int best = -1, faces = -1;
        for (int r = 0; r < m->rowCount(); ++r) {
            if (m->index(r, SegmentTableModel::ZoneColumn).data(Qt::EditRole).toString() != QLatin1String("free")) continue;
            const int n = m->index(r, SegmentTableModel::FacesColumn).data().toInt();
            if (n > faces) best = r, faces = n;
        }
        return best;
    }

private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        QSettings().clear();
        QVERIFY(tmp_.isValid());
        QVERIFY2(render::probeOpenGL().ok, qPrintable(render::probeOpenGL().error));
        w_ = std::make_unique<MainWindow>(options());
        w_->resize(1400, 900);
        w_->show();
        QVERIFY(QTest::qWaitForWindowExposed(w_.get()));
    }

    void cleanupTestCase() { w_.reset(); }

    void defaultLibraryLoadsWithThumbnails() {
        doc::ShapeCatalog* cat = w_->catalog();
        QTRY_VERIFY_WITH_TIMEOUT(cat->isLoaded(), 180000);
        const int all = static_cast<int>(defaultLibraryNames().size());
        LibraryDock* lib = w_->libraryDock();
        QCOMPARE(lib->view()->model()->rowCount(), all);
        for (int i = 0; i < cat->count(); ++i) QVERIFY(!cat->entry(i).thumbnail.isNull());
        // Role filter: the animals only.
        auto* role = lib->findChild<QComboBox*>(QStringLiteral("libraryRoleFilter"));
        role->setCurrentIndex(role->findData(QStringLiteral("animal")));
        QCOMPARE(lib->view()->model()->rowCount(), 6);
        role->setCurrentIndex(0);
        // Search by text.
        auto* search = lib->findChild<QLineEdit*>(QStringLiteral("librarySearch"));
        QTest::keyClicks(search, QStringLiteral("chair"));
        const int chairs = lib->view()->model()->rowCount();
        QVERIFY(chairs >= 2 && chairs < all);
        search->clear();
        QCOMPARE(lib->view()->model()->rowCount(), all);
        // Category filter: every category narrows the list.
        auto* cats = lib->findChild<QComboBox*>(QStringLiteral("libraryCategoryFilter"));
        QVERIFY(cats->count() > 2);
        cats->setCurrentIndex(1);
        QVERIFY(lib->view()->model()->rowCount() < all);
        cats->setCurrentIndex(0);
    }

    void chooseChairAndHorse() {
        use("chair");
        QVERIFY(doc()->base());
        QCOMPARE(doc()->base()->name, std::string("chair"));
        // The horse by double-click, as a user would.
        LibraryDock* lib = w_->libraryDock();
        QVERIFY(lib->select(doc::ShapeSource::library(QStringLiteral("horse"))));
        const QRect r = lib->view()->visualRect(lib->view()->currentIndex());
        QTest::mouseClick(lib->view()->viewport(), Qt::LeftButton, {}, r.center());
        QTest::mouseDClick(lib->view()->viewport(), Qt::LeftButton, {}, r.center());
        QTRY_VERIFY(doc()->animal());
        QCOMPARE(doc()->animal()->name, std::string("horse"));
        QVERIFY(w_->scene()->hasShape(render::BaseSlot));
        QVERIFY(w_->scene()->hasShape(render::AnimalSlot));
        QCOMPARE(doc()->undoStack()->index(), 2);
        QVERIFY(w_->isWindowModified());
    }

    void viewportRendersTheShapes() {
        w_->scene()->setBackground(Qt::white);
        const QImage img = w_->viewport()->grabImage();
        const int n = countNonBackground(img, Qt::white);
        qInfo("viewport %dx%d, %d shape pixels", img.width(), img.height(), n);
        QVERIFY(n > img.width() * img.height() / 30);
        // The window capture includes the GL content at the viewport's place.
        const QImage all = w_->capture();
        QCOMPARE(all.size(), w_->size());
        const QRect vr(w_->viewport()->mapTo(w_.get(), QPoint(0, 0)), w_->viewport()->size());
        QVERIFY(countNonBackground(all, Qt::white, vr) > n / 2);
        w_->scene()->setBackground(QColor(238, 240, 245), QColor(184, 194, 209));
    }

    void changeWeightUndoRedo() {
        const QString term = QStringLiteral("registration");
        DesignDock* design = w_->designDock();
        QDoubleSpinBox* spin = design->spinBox(term);
        QSlider* slider = design->slider(term);
        QVERIFY(spin && slider);
        const int before = doc()->undoStack()->index();
        spin->setValue(2.5);
        QCOMPARE(doc()->weight(term), 2.5);
        QCOMPARE(slider->value(), 250);
        QCOMPARE(doc()->undoStack()->index(), before + 1);
        QCOMPARE(doc()->undoStack()->undoText(), QStringLiteral("Set weight of Registration to 2.5"));
        // Ctrl+Z / Ctrl+Shift+Z through the window's shortcuts.
        w_->activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(w_.get()));
        QTest::keyClick(w_.get(), Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(doc()->weight(term), 1.0);
        QCOMPARE(spin->value(), 1.0);
        QCOMPARE(slider->value(), 100);
        QTest::keyClick(w_.get(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
        QCOMPARE(doc()->weight(term), 2.5);
        QCOMPARE(spin->value(), 2.5);
        // A slider drag is a single undo step.
        const int count = doc()->undoStack()->index();
        slider->setSliderDown(true);
        for (int v : {260, 280, 300, 320}) slider->setValue(v);
        slider->setSliderDown(false);
        QCOMPARE(doc()->weight(term), 3.2);
        QCOMPARE(doc()->undoStack()->index(), count + 1);
        w_->action(QStringLiteral("actionUndo"))->trigger();
        QCOMPARE(doc()->weight(term), 2.5);
    }

    void editVdrLabelInTheTableAndUndo() {
        LabelsDock* labels = w_->labelsDock();
        w_->raiseDock(QStringLiteral("labels"));
        labels->setTargetSlot(render::BaseSlot);
        QTableView* table = labels->table();
        SegmentTableModel* model = labels->model();
        QVERIFY(model->rowCount() > 0);
        const int row = freeRow();
        QVERIFY(row >= 0);
        const int seg = model->segmentAt(row);
        const QString id = doc()->baseId();
        const VdrLabel before = doc()->base()->annotations.segments.at(seg).vdr;

        w_->setColorMode(render::SceneColorMode::VdrLabels);
        const int redBefore = countReddish(w_->viewport()->grabImage());

        // Zone: through the combo-box editor of the delegate.
        const QModelIndex zone = model->index(row, SegmentTableModel::ZoneColumn);
        table->setCurrentIndex(zone);
        table->edit(zone);
        auto* editor = table->findChild<QComboBox*>();
        QVERIFY(editor);
        editor->setCurrentIndex(editor->findData(QStringLiteral("restricted")));
        QTest::keyClick(editor, Qt::Key_Return);
        QTRY_COMPARE(doc()->base()->annotations.segments.at(seg).vdr.zone, VdrLabel::Zone::Restricted);
        QCOMPARE(zone.data(Qt::DisplayRole).toString(), QStringLiteral("restricted"));
        QVERIFY(doc()->undoStack()->undoText().contains(QStringLiteral("restricted")));
        // The view follows: more red.
        const int redAfter = countReddish(w_->viewport()->grabImage());
        qInfo("red pixels: %d before, %d after", redBefore, redAfter);
        QVERIFY(redAfter > redBefore);

        // Distance: typed into the line edit.
        const QModelIndex dist = model->index(row, SegmentTableModel::DistanceColumn);
        table->setCurrentIndex(dist);
        table->edit(dist);
        auto* line = table->findChild<QLineEdit*>();
        QVERIFY(line);
        line->selectAll();
        QTest::keyClicks(line, QStringLiteral("0.05"));
        QTest::keyClick(line, Qt::Key_Return);
        QTRY_COMPARE(doc()->base()->annotations.segments.at(seg).vdr.distance, 0.05);

        // Undo both (Ctrl+Z twice): back to the original label, table and view too.
        w_->activateWindow();
        w_->action(QStringLiteral("actionUndo"))->trigger();
        w_->action(QStringLiteral("actionUndo"))->trigger();
        QCOMPARE(doc()->base()->annotations.segments.at(seg).vdr, before);
        QCOMPARE(model->index(row, SegmentTableModel::ZoneColumn).data(Qt::DisplayRole).toString(), QStringLiteral("free"));
        QCOMPARE(countReddish(w_->viewport()->grabImage()), redBefore);
        // Salience through the check box role.
        const bool salient = doc()->base()->annotations.segments.at(seg).salient;
        QVERIFY(model->setData(model->index(row, SegmentTableModel::SalientColumn), salient ? Qt::Unchecked : Qt::Checked,
                               Qt::CheckStateRole));
        QCOMPARE(doc()->base()->annotations.segments.at(seg).salient, !salient);
        w_->action(QStringLiteral("actionUndo"))->trigger();
        QCOMPARE(doc()->base()->annotations.segments.at(seg).salient, salient);
        Q_UNUSED(id);
        w_->setColorMode(render::SceneColorMode::Segments);
    }

    void paintFacesWithTheBrushAndUndo() {
        LabelsDock* labels = w_->labelsDock();
        labels->setTargetSlot(render::BaseSlot);
        render::VtkOpenGLWidget* gl = w_->viewport()->glWidget();
        QVERIFY(gl);
        // A point of the view on the base.
        QPoint at;
        for (int y = gl->height() / 4; y < gl->height() && at.isNull(); y += 8)
            for (int x = 0; x < gl->width() && at.isNull(); x += 8) {
                const render::PickResult p = gl->pickAt(QPoint(x, y));
                if (p.hit() && p.slot == render::BaseSlot) at = QPoint(x, y);
            }
        QVERIFY(!at.isNull());
        const std::vector<int> before = doc()->base()->faceSegments;
        const int segment = doc()->base()->annotations.segments.rbegin()->first + 1;
        labels->setPaintMode(true);
        auto* spin = labels->findChild<QSpinBox*>(QStringLiteral("paintSegment"));
        spin->setValue(segment);
        const int count = doc()->undoStack()->index();
        QTest::mousePress(gl, Qt::LeftButton, {}, at);
        for (int i = 1; i <= 5; ++i) QTest::mouseMove(gl, at + QPoint(3 * i, 0));
        QTest::mouseRelease(gl, Qt::LeftButton, {}, at + QPoint(15, 0));
        labels->setPaintMode(false);
        int painted = 0;
        for (int s : doc()->base()->faceSegments) painted += s == segment;
        qInfo("%d faces painted into segment %d", painted, segment);
        QVERIFY(painted > 0);
        QCOMPARE(doc()->undoStack()->index(), count + 1);  // one stroke, one step
        QVERIFY(labels->model()->rowOf(segment) >= 0);     // the new segment has a row
        w_->action(QStringLiteral("actionUndo"))->trigger();
        QCOMPARE(doc()->base()->faceSegments, before);
        QCOMPARE(labels->model()->rowOf(segment), -1);
    }

    void evaluateEnergyOnAWorker() {
        DesignDock* design = w_->designDock();
        w_->raiseDock(QStringLiteral("design"));
        QSignalSpy finished(design, &DesignDock::evaluationFinished);
        QVERIFY(design->evaluateButton()->isEnabled());
        QTest::mouseClick(design->evaluateButton(), Qt::LeftButton);
        QVERIFY(design->cancelButton()->isEnabled());
        // The window stays responsive meanwhile: an undoable edit goes through.
        doc()->setWeight(QStringLiteral("gash"), 1.5);
        QVERIFY(finished.wait(600000));
        const auto result = finished.at(0).at(0).value<doc::EnergyResult>();
        if (result.status == doc::EnergyResult::Status::Failed &&
            result.error.contains(QStringLiteral("no energy term"), Qt::CaseInsensitive))
            QSKIP("the energy-term plugins are not built");
        QVERIFY2(result.status == doc::EnergyResult::Status::Ok, qPrintable(result.error));
        QTableWidget* table = design->resultsTable();
        // One row per energy-term plugin loaded (the paper's five at least) + the total.
        const int terms = static_cast<int>(result.breakdown.terms.size());
        QVERIFY(terms >= 5);
        QCOMPARE(table->rowCount(), terms + 1);
        int gashRow = -1;
        for (int r = 0; r < terms; ++r)
            if (result.breakdown.terms[static_cast<std::size_t>(r)].id == "gash") gashRow = r;
        QVERIFY(gashRow >= 0);
        // The view shows the evaluated placement; editing a base label makes it stale.
        QVERIFY(w_->scene()->hasPlacement());
        QVERIFY(w_->action(QStringLiteral("actionShowPlacement"))->isEnabled());
        QVERIFY(!result.animalZones.empty());
        const QString total = table->item(terms, 3)->text();
        qInfo("total %s after %.2f s", qPrintable(total), result.seconds);
        // Changing a weight re-weights the cached values at once.
        design->spinBox(QStringLiteral("gash"))->setValue(5.0);
        QCOMPARE(table->item(gashRow, 2)->text(), QStringLiteral("5"));
        w_->action(QStringLiteral("actionUndo"))->trigger();  // back to 1.5
        w_->action(QStringLiteral("actionUndo"))->trigger();  // back to 1
        QCOMPARE(doc()->weight(QStringLiteral("gash")), 1.0);
        // Cancel: immediate, and the window can evaluate again.
        finished.clear();
        QTest::mouseClick(design->evaluateButton(), Qt::LeftButton);
        QTest::mouseClick(design->cancelButton(), Qt::LeftButton);
        QCOMPARE(finished.count(), 1);
        QCOMPARE(finished.at(0).at(0).value<doc::EnergyResult>().status, doc::EnergyResult::Status::Cancelled);
        QVERIFY(design->evaluateButton()->isEnabled());
        // The placement was kept through weight changes; a label edit clears it.
        QVERIFY(w_->scene()->hasPlacement());
        QVERIFY(doc()->setUpAxis(doc()->baseId(), UpAxis{2, 1}));
        QVERIFY(!w_->scene()->hasPlacement());
        QVERIFY(!w_->action(QStringLiteral("actionShowPlacement"))->isEnabled());
        w_->action(QStringLiteral("actionUndo"))->trigger();
    }

    void runDesignSeeTheResultUndoRedo() {
        DesignDock* design = w_->designDock();
        QVERIFY(design->runDesignButton()->isEnabled());
        QVERIFY(!doc()->result());
        QVERIFY(!w_->action(QStringLiteral("actionShowResult"))->isEnabled());
        QVERIFY(!w_->scene()->hasPlacement());  // the evaluation's placement was cleared by a label edit
        // The dock starts from the design's one set of defaults, as `zoomorph design` (issue 15:
        // automatic removals were off and the proxies 2000 faces here).
        QVERIFY(design->automaticRemovalsBox()->isChecked());
        QCOMPARE(design->findChild<QSpinBox*>(QStringLiteral("proxyFaces"))->value(), zm::DesignDefaults::kProxyFaces);
        const QImage before = w_->viewport()->grabImage();
        // Cancel first: nothing changes, and the button is back.
        QSignalSpy finished(design, &DesignDock::designFinished);
        design->generationsBox()->setValue(5);  // a short run (few generations); a document step
        const int steps = doc()->undoStack()->index();
        QTest::mouseClick(design->runDesignButton(), Qt::LeftButton);
        QVERIFY(design->designJob()->isRunning());
        QVERIFY(design->cancelDesignButton()->isEnabled());
        QTest::mouseClick(design->cancelDesignButton(), Qt::LeftButton);
        QCOMPARE(finished.count(), 1);
        QCOMPARE(finished.at(0).at(0).value<doc::DesignJobResult>().status, doc::DesignJobResult::Status::Cancelled);
        QCOMPARE(doc()->undoStack()->index(), steps);
        QVERIFY(!doc()->result());
        QVERIFY(design->runDesignButton()->isEnabled());
        // A short run (few generations) through the menu shortcut.
        finished.clear();
        QSignalSpy progress(design, &DesignDock::designProgress);
        w_->activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(w_.get()));
        QTest::keyClick(w_.get(), Qt::Key_R, Qt::ControlModifier);
        QVERIFY(design->designJob()->isRunning());
        QVERIFY(finished.wait(600000));
        const auto out = finished.at(0).at(0).value<doc::DesignJobResult>();
        QVERIFY2(out.status == doc::DesignJobResult::Status::Ok, qPrintable(out.error));
        QVERIFY(progress.count() >= 3);
        // The result is in the document as one step, in the view, in the monitor.
        QVERIFY(doc()->result());
        QCOMPARE(doc()->undoStack()->index(), steps + 1);
        QCOMPARE(doc()->undoStack()->undoText(), QStringLiteral("Design chair + horse"));
        QVERIFY(doc()->result()->mesh.faceCount() > 1000);
        QVERIFY(w_->scene()->hasResult() && w_->scene()->resultVisible());
        QVERIFY(w_->action(QStringLiteral("actionShowResult"))->isEnabled());
        QCOMPARE(w_->monitorDock()->history().size(), doc()->result()->history.size());
        QVERIFY(!w_->monitorDock()->history().empty());
        QVERIFY(design->designStatus()->text().contains(QStringLiteral("Result: chair + horse")));
        QVERIFY(w_->logDock()->plainText().contains(QStringLiteral("Designed chair + horse")));
        const QImage merged = w_->viewport()->grabImage();
        auto clay = [](const QImage& img) {
            int n = 0;
            for (int y = 0; y < img.height(); y += 2)
                for (int x = 0; x < img.width(); x += 2) {
                    const QColor c = img.pixelColor(x, y);
                    n += std::abs(c.red() - 214) + std::abs(c.green() - 168) + std::abs(c.blue() - 112) < 90 &&
                         c.red() > c.blue() + 50;
                }
            return n;
        };
        qInfo("clay pixels: %d before, %d with the result", clay(before), clay(merged));
        QVERIFY(clay(merged) > 10 * std::max(1, clay(before)));
        // Undo removes it from the document and the view; redo brings it back.
        w_->action(QStringLiteral("actionUndo"))->trigger();
        QVERIFY(!doc()->result());
        QVERIFY(!w_->scene()->hasResult());
        QVERIFY(w_->monitorDock()->history().empty());
        QVERIFY(!w_->action(QStringLiteral("actionShowResult"))->isEnabled());
        QVERIFY(w_->scene()->hasShape(render::BaseSlot));
        w_->action(QStringLiteral("actionRedo"))->trigger();
        QVERIFY(doc()->result());
        QVERIFY(w_->scene()->hasResult());
        // Export the merged object for printing; a format that cannot be written is refused.
        const QString ply = tmp_.filePath(QStringLiteral("horse-chair.ply"));
        QVERIFY(w_->action(QStringLiteral("actionExportResult"))->isEnabled());
        QVERIFY(w_->exportResult(ply));
        const TriangleMesh exported = readMesh(ply.toStdString());
        QCOMPARE(exported.faceCount(), doc()->result()->mesh.faceCount());
        QVERIFY(!w_->exportResult(tmp_.filePath(QStringLiteral("horse-chair.glb"))));
        QCOMPARE(errorBoxes(w_.get()).size(), 1);
        closeErrorBoxes(w_.get());
        // Ctrl+Shift+R shows the base and the animal again, and back.
        w_->action(QStringLiteral("actionShowResult"))->trigger();
        QVERIFY(!w_->scene()->resultVisible());
        w_->action(QStringLiteral("actionShowResult"))->trigger();
        QVERIFY(w_->scene()->resultVisible());
    }

    /// Section 8 on the result of the previous test: re-selection from the cached search,
    /// base-shape control live, merging the controlled shape, refining from the selected
    /// node with removal toggles; each result one undo step.
    void reselectControlAndRefineAfterDesign() {
        DesignDock* design = w_->designDock();
        const doc::DesignResult* first = doc()->result();
        QVERIFY(first && first->session && first->session->search);
        const doc::DesignSession& session = *first->session;
        const CorrespondenceSearchResult& search = *session.search;
        QVERIFY(!search.nodes.empty());
        auto weights = [this] {
            EnergyWeights w;
            const QMap<QString, double> m = doc()->weights();
            for (auto it = m.cbegin(); it != m.cend(); ++it) w[it.key().toStdString()] = it.value();
            return w;
        };
        // The test's own argmin over the cached per-term energies.
        // Brute force of the search's rule (Section 7.1): the lowest total over the nodes
        // with a correspondence; over every node only when none of them is feasible.
        auto argminOver = [&search](const EnergyWeights& w, bool needsCorrespondence) {
            int best = -1;
            double e = std::numeric_limits<double>::infinity();
            for (int i = 0; i < static_cast<int>(search.nodes.size()); ++i) {
                if (needsCorrespondence && search.nodes[i].pairs.empty()) continue;
                double t = 0;
                for (const TermValue& v : search.nodes[i].terms) {
                    if (v.disabled) continue;
                    const auto it = w.find(v.id);
                    const double wt = it == w.end() ? 1.0 : it->second;
                    if (wt != 0) t += wt * v.value;
                }
                if (std::isfinite(t) && t < e) e = t, best = i;
            }
            return best;
        };
        auto argmin = [&](const EnergyWeights& w) {
            const int withCorrespondence = argminOver(w, true);
            return withCorrespondence >= 0 ? withCorrespondence : argminOver(w, false);
        };
        // The design's weights select the node the result was refined from.
        QVERIFY(design->slider(QStringLiteral("attachment")));   // the extension terms have sliders
        QVERIFY(design->slider(QStringLiteral("coincidence")));
        QVERIFY(design->slider(QStringLiteral("standing")));
        QVERIFY(design->placementsCompeteBox() && !design->placementsCompeteBox()->isChecked());  // the CLI's default
        QVERIFY(!search.placementsCompete);
        QCOMPARE(design->selectedNode(), session.startNode);
        QCOMPARE(design->selectedNode(), argmin(weights()));
        QVERIFY(design->reselectLabel()->text().contains(QStringLiteral("correspondence:")));
        QVERIFY(design->reselectLabel()->text().contains(QStringLiteral("E = ")));
        QVERIFY(design->refineFromButton()->isEnabled());
        // Moving a weight slider re-selects at once (no job), for every weight setting tried.
        const int steps = doc()->undoStack()->index();
        QSet<int> seen;
        for (const doc::DesignTerm& t : doc::designTerms()) {
            for (int value : {0, 1000}) {
                QElapsedTimer timer;
                timer.start();
                design->slider(t.id)->setValue(value);
                QVERIFY(timer.elapsed() < 500);
                QVERIFY(!design->designJob()->isRunning());
                QCOMPARE(design->selectedNode(), argmin(weights()));
                seen.insert(design->selectedNode());
                w_->action(QStringLiteral("actionUndo"))->trigger();
            }
        }
        qInfo("re-selection: %d distinct nodes over %d weight settings, %zu nodes cached", int(seen.size()),
              int(2 * doc::designTerms().size()), search.nodes.size());
        QCOMPARE(doc()->undoStack()->index(), steps);
        QCOMPARE(design->selectedNode(), session.startNode);

        // Base-shape control on the design itself: the slider updates live and shows the
        // deformed proxies (this short design keeps the base at rest, so little moves).
        QVERIFY(design->baseStiffnessSlider()->isEnabled());
        QVERIFY(!design->mergeControlButton()->isEnabled());
        design->baseStiffnessSlider()->setValue(0);
        QVERIFY(design->controlOutcome());
        QVERIFY(std::isfinite(design->controlOutcome()->energy.total));
        QVERIFY(design->controlOutcome()->preview.faceCount() ==
                session.problem->baseProxy().mesh.faceCount() + session.problem->animalProxy().mesh.faceCount());
        QVERIFY(w_->sceneController()->previewShown());
        QVERIFY(w_->scene()->hasResult() && w_->scene()->resultVisible());
        // The non-uniformity of the base scales (what E_df^b, Eq. 4, penalises): the range
        // of their logarithms. A uniform scale of the whole base costs nothing.
        auto spread = [](const Configuration& c) {
            double lo = 0, hi = 0;
            for (double x : c.baseScales) lo = std::min(lo, std::log(x)), hi = std::max(hi, std::log(x));
            return c.baseScales.empty() ? 0.0 : hi - lo;
        };
        qInfo("design: base scale spread %.4f (%zu scales, %zu pairs), E_df %g", spread(session.configuration),
              session.configuration.baseScales.size(), session.configuration.correspondence.size(),
              design->controlOutcome()->energy.total);
        // A result whose base was stretched (same problem and search): a stiff base pulls
        // its scales back, live, and the view follows.
        auto stretched = std::make_shared<doc::DesignResult>(*first);
        auto ss = std::make_shared<doc::DesignSession>();
        ss->problem = session.problem;
        ss->search = session.search;
        ss->startNode = session.startNode;
        ss->weights = session.weights;
        ss->configuration = session.configuration;
        // From the rest base (the search's φ(c) may already have moved it: BaseFit.h).
        for (std::size_t i = 0; i < ss->configuration.baseScales.size(); ++i) ss->configuration.baseScales[i] = i % 2 ? 0.8 : 1.3;
        stretched->session = ss;
        QVERIFY(doc()->setResult(stretched));
        QVERIFY(!design->controlOutcome());  // a new result starts without control
        QVERIFY(!w_->sceneController()->previewShown());
        design->baseStiffnessSlider()->setValue(0);
        const doc::DesignSession::ControlOutcome soft = *design->controlOutcome();
        qInfo("base control w=0: %d steps in %.1f ms, E_df %g", soft.iterations, soft.seconds * 1000, soft.energy.total);
        QVERIFY(soft.seconds < 2.0);
        const QImage softImage = w_->viewport()->grabImage();
        design->baseStiffnessSlider()->setValue(1000);
        const doc::DesignSession::ControlOutcome stiff = *design->controlOutcome();
        qInfo("base control w=10: %d steps in %.1f ms, E_df %g", stiff.iterations, stiff.seconds * 1000, stiff.energy.total);
        const double softBase = soft.energy.term("base-deformation"), stiffBase = stiff.energy.term("base-deformation");
        qInfo("base scale spread: %.4f stretched, %.4f soft, %.4f stiff; E_df^b %.4f soft, %.4f stiff", spread(ss->configuration),
              spread(soft.phi), spread(stiff.phi), softBase, stiffBase);
        // The control continues from where the last slider value left the scales: the soft
        // base (w = 0) adapts further to the animal, the stiff one (w = 10) pulls it back
        // towards its design (Fig. 15): less base deformation E_df^b (Eq. 4). (The spread of
        // the log-scales is printed but not asserted: Eq. 4 weighs segments by their size,
        // and with the chair + horse of the branching search the stiff base's range grew
        // while its E_df^b fell.)
        QVERIFY2(stiffBase < softBase - 1e-4, qPrintable(QString("E_df^b %1 stiff vs %2 soft").arg(stiffBase).arg(softBase)));
        QVERIFY(stiff.preview.vertices != soft.preview.vertices);
        QVERIFY(w_->viewport()->grabImage() != softImage);
        QVERIFY(design->mergeControlButton()->isEnabled());
        QCOMPARE(doc()->undoStack()->index(), steps + 1);  // a preview changes nothing yet
        // Merging the controlled configuration: a new result, one step.
        QSignalSpy finished(design, &DesignDock::designFinished);
        QVERIFY(w_->action(QStringLiteral("actionMergeControlled"))->isEnabled());
        w_->action(QStringLiteral("actionMergeControlled"))->trigger();
        QVERIFY(design->designJob()->isRunning());
        QVERIFY(finished.wait(600000));
        auto out = finished.at(0).at(0).value<doc::DesignJobResult>();
        QVERIFY2(out.status == doc::DesignJobResult::Status::Ok, qPrintable(out.error));
        QCOMPARE(doc()->undoStack()->index(), steps + 2);
        QCOMPARE(doc()->undoStack()->undoText(), QStringLiteral("Merge the controlled base shape of chair + horse"));
        QVERIFY(doc()->result() != stretched.get());
        QCOMPARE(doc()->result()->origin, QStringLiteral("control"));
        QVERIFY(doc()->result()->session->configuration.baseScales == stiff.phi.baseScales);
        QVERIFY(doc()->result()->mesh.faceCount() > 1000);
        QVERIFY(!w_->sceneController()->previewShown());
        QVERIFY(w_->scene()->hasResult());

        // Refine from the node a changed weight selects, with one base segment removed by the
        // user and the automatic removals on: decisions in the Log.
        QVERIFY(design->removeSegmentsList()->count() >= 2);
        QListWidgetItem* removed = design->removeSegmentsList()->item(design->removeSegmentsList()->count() - 1);
        removed->setCheckState(Qt::Checked);
        design->automaticRemovalsBox()->setChecked(true);
        design->slider(QStringLiteral("registration"))->setValue(400);
        const int node = design->selectedNode();
        QCOMPARE(node, argmin(weights()));
        finished.clear();
        QVERIFY(design->refineFromButton()->isEnabled());
        QTest::mouseClick(design->refineFromButton(), Qt::LeftButton);
        QVERIFY(design->designJob()->isRunning());
        QVERIFY(finished.wait(600000));
        out = finished.at(0).at(0).value<doc::DesignJobResult>();
        QVERIFY2(out.status == doc::DesignJobResult::Status::Ok, qPrintable(out.error));
        QCOMPARE(doc()->undoStack()->index(), steps + 5);  // the removal is a document step too
        QCOMPARE(doc()->undoStack()->undoText(), QStringLiteral("Refine chair + horse from a search node"));
        const doc::DesignResult* refined = doc()->result();
        QCOMPARE(refined->origin, QStringLiteral("refine"));
        QCOMPARE(refined->session->startNode, node);
        QVERIFY(refined->session->search == session.search);  // the cached search is kept, not re-run
        QVERIFY(refined->mesh.faceCount() > 1000);
        QVERIFY(!refined->removals.isEmpty());
        QVERIFY(refined->removals.first().contains(QStringLiteral("removed by the user")));
        QVERIFY(w_->logDock()->plainText().contains(QStringLiteral("Merge: base segment ") + removed->text()));
        for (const QString& line : refined->removals) qInfo("removal: %s", qPrintable(line));
        removed->setCheckState(Qt::Unchecked);
        design->automaticRemovalsBox()->setChecked(false);
        // Undo back to the first design.
        QCOMPARE(doc()->undoStack()->index(), steps + 7);  // and so are the two toggles above
        for (int i = 0; i < 7; ++i) w_->action(QStringLiteral("actionUndo"))->trigger();
        QCOMPARE(doc()->undoStack()->index(), steps);
        QCOMPARE(doc()->result(), first);
        QCOMPARE(design->selectedNode(), session.startNode);
    }

    void saveCloseReopenAndCompare() {
        doc()->setWeight(QStringLiteral("visual-salience"), 0.75);
        const int row = freeRow();
        w_->labelsDock()->model()->setData(w_->labelsDock()->model()->index(row, SegmentTableModel::ZoneColumn),
                                           QStringLiteral("restricted"), Qt::EditRole);
        const QString path = tmp_.filePath(QStringLiteral("horse-chair.zoomorph"));
        QVERIFY(w_->saveProjectAs(path));
        QVERIFY(QFileInfo::exists(path));
        QVERIFY(!w_->isWindowModified());
        QVERIFY(w_->windowTitle().startsWith(QStringLiteral("horse-chair.zoomorph")));
        QVERIFY(w_->recentFiles()->files().contains(QFileInfo(path).absoluteFilePath()));
        const QByteArray saved = doc::serializeProject(doc()->contents(), path);
        QVERIFY(doc()->result());
        const TriangleMesh savedMesh = doc()->result()->mesh;
        const std::vector<double> savedHistory = doc()->result()->history;

        w_->close();
        w_ = std::make_unique<MainWindow>(options());
        w_->show();
        QVERIFY(QTest::qWaitForWindowExposed(w_.get()));
        // The new window's catalog loads the default library in the background; later
        // tests count its entries.
        QTRY_VERIFY_WITH_TIMEOUT(w_->catalog()->isLoaded(), 180000);
        QVERIFY(!doc()->base());
        QVERIFY(w_->openPath(path));
        QVERIFY(doc()->base() && doc()->animal());
        QCOMPARE(doc::serializeProject(doc()->contents(), path), saved);
        QCOMPARE(doc()->weight(QStringLiteral("visual-salience")), 0.75);
        QCOMPARE(doc()->base()->name, std::string("chair"));
        QCOMPARE(doc()->animal()->name, std::string("horse"));
        QVERIFY(w_->scene()->hasShape(render::BaseSlot) && w_->scene()->hasShape(render::AnimalSlot));
        // The design result came back exactly, and is shown.
        QVERIFY(doc()->result());
        QVERIFY(doc()->result()->mesh.vertices == savedMesh.vertices);
        QVERIFY(doc()->result()->mesh.faces == savedMesh.faces);
        QCOMPARE(doc()->result()->history, savedHistory);
        QVERIFY(w_->scene()->hasResult());
        QVERIFY(w_->action(QStringLiteral("actionShowResult"))->isEnabled());
        QVERIFY(w_->monitorDock()->history() == savedHistory);
        QVERIFY(!w_->isWindowModified());
        QCOMPARE(doc()->undoStack()->count(), 0);
        QCOMPARE(w_->designDock()->spinBox(QStringLiteral("visual-salience"))->value(), 0.75);
        // The cached search is not in the file: no re-selection or base control after reopening.
        QVERIFY(!doc()->result()->session);
        QVERIFY(!w_->designDock()->refineFromButton()->isEnabled());
        QVERIFY(!w_->designDock()->baseStiffnessSlider()->isEnabled());
        QVERIFY(w_->designDock()->reselectLabel()->text().contains(QStringLiteral("not stored in project files")));
    }

    void corruptProjectGivesAMessage() {
        const QByteArray before = doc::serializeProject(doc()->contents(), {});
        const QString path = tmp_.filePath(QStringLiteral("corrupt.zoomorph"));
        {
            QFile f(path);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("{\"format\": \"zoomorph-project\", \"version\": 1, \"shapes\": [{\"id\": ");
        }
        QSignalSpy shown(w_.get(), &MainWindow::errorShown);
        QVERIFY(!w_->openPath(path));
        QCOMPARE(shown.count(), 1);
        const QList<QMessageBox*> boxes = errorBoxes(w_.get());
        QCOMPARE(boxes.size(), 1);
        QVERIFY2(boxes.first()->text().contains(QStringLiteral("invalid JSON")), qPrintable(boxes.first()->text()));
        QVERIFY(boxes.first()->text().contains(QStringLiteral("nothing was changed")));
        QVERIFY(w_->logDock()->plainText().contains(QStringLiteral("corrupt.zoomorph")));
        QCOMPARE(doc::serializeProject(doc()->contents(), {}), before);
        closeErrorBoxes(w_.get());
        // A newer format version: refused with its own message.
        {
            QFile f(path);
            QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
            f.write(R"({"format": "zoomorph-project", "version": 99, "shapes": []})");
        }
        QVERIFY(!w_->openPath(path));
        QVERIFY(w_->lastError().contains(QStringLiteral("newer Zoomorph")));
        QCOMPARE(doc::serializeProject(doc()->contents(), {}), before);
        closeErrorBoxes(w_.get());
    }

    void importMeshesGoodAndBad() {
        // A good mesh (with sidecars) imports on a worker and becomes the base.
        const std::string mesh = saveShape(makeDefaultShape("stool"), tmp_.filePath(QStringLiteral("meshes")).toStdString(), "stool", "off");
        QSignalSpy done(w_.get(), &MainWindow::importFinished);
        QTRY_VERIFY_WITH_TIMEOUT(w_->catalog()->isLoaded(), 180000);
        const int entries = w_->catalog()->count();
        QVERIFY(w_->importMesh(QString::fromStdString(mesh)));
        QVERIFY(done.wait(60000));
        QCOMPARE(done.at(0).at(0).toBool(), true);
        QCOMPARE(w_->catalog()->count(), entries + 1);
        QCOMPARE(doc()->base()->name, std::string("stool"));
        w_->action(QStringLiteral("actionUndo"))->trigger();
        QCOMPARE(doc()->base()->name, std::string("chair"));
        // A broken one: a message, nothing changed.
        const QByteArray before = doc::serializeProject(doc()->contents(), {});
        const QString bad = tmp_.filePath(QStringLiteral("broken.off"));
        {
            QFile f(bad);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("OFF\n3 1 0\n0 0 0\n1 0 0\n");  // truncated
        }
        done.clear();
        QVERIFY(w_->importMesh(bad));
        QVERIFY(done.wait(60000));
        QCOMPARE(done.at(0).at(0).toBool(), false);
        QCOMPARE(errorBoxes(w_.get()).size(), 1);
        QVERIFY(w_->lastError().contains(QStringLiteral("broken.off")));
        QCOMPARE(doc::serializeProject(doc()->contents(), {}), before);
        QCOMPARE(w_->catalog()->count(), entries + 1);
        closeErrorBoxes(w_.get());
    }

    void dockLayoutIsRestored() {
        w_->logDock()->setFloating(true);
        w_->undoDock()->hide();
        doc()->undoStack()->setClean();
        w_->close();
        MainWindow::Options o = options();
        o.restoreLayout = true;
        w_ = std::make_unique<MainWindow>(o);
        w_->show();
        QVERIFY(QTest::qWaitForWindowExposed(w_.get()));
        QVERIFY(w_->logDock()->isFloating());
        QVERIFY(!w_->undoDock()->isVisible());
        w_->resetLayout();
        QVERIFY(!w_->logDock()->isFloating());
        QVERIFY(w_->undoDock()->isVisibleTo(w_.get()));
    }

    void everyDockOfTheTableIsPlacedListedAndRaised() {
        // One table (DockTable.h) feeds the docks, the Docks menu, raiseDock and --dock.
        QMenu* docksMenu = nullptr;
        for (QMenu* m : w_->findChildren<QMenu*>())
            if (m->title() == MainWindow::tr("&Docks")) docksMenu = m;
        QVERIFY(docksMenu);
        QCOMPARE(docksMenu->actions().size(), static_cast<qsizetype>(studioDocks().size()));
        for (const DockSpec& spec : studioDocks()) {
            auto* d = w_->findChild<QDockWidget*>(spec.id + QStringLiteral("Dock"));
            QVERIFY2(d, qPrintable(spec.id));
            QCOMPARE(w_->dockWidgetArea(d), spec.area);
            QVERIFY2(docksMenu->actions().contains(d->toggleViewAction()), qPrintable(spec.id));
            d->hide();
            w_->raiseDock(spec.id);
            QVERIFY2(d->isVisibleTo(w_.get()), qPrintable(spec.id));
            int exitCode = -1;
            QVERIFY2(parseStudioOptions({QStringLiteral("zoomorph-studio"), QStringLiteral("--dock"), spec.id}, &exitCode),
                     qPrintable(spec.id));
        }
        int exitCode = -1;
        QVERIFY(!parseStudioOptions({QStringLiteral("zoomorph-studio"), QStringLiteral("--dock"), QStringLiteral("nowhere")}, &exitCode));
        QVERIFY(exitCode != 0);
        w_->resetLayout();
        QVERIFY(!w_->batchDock()->isVisibleTo(w_.get()));  // starts hidden: Reset Layout hides it again
        QVERIFY(w_->designDock()->isVisibleTo(w_.get()));
    }

    void autosaveIsRecoveredAfterACrash() {
        const QString dir = tmp_.filePath(QStringLiteral("recovery-crash"));
        {
            // A session that "crashes": its autosave stays behind, its lock goes stale.
            doc::ProjectDocument crashed;
            doc::Autosave autosave(&crashed, dir);
            crashed.openShape(doc::ShapeSource::library(QStringLiteral("mug")), makeDefaultShape("mug"));
            crashed.setWeight(QStringLiteral("gash"), 3.0);
            QVERIFY(autosave.saveNow());
        }
        MainWindow::Options o = options();
        o.recoveryDir = dir;
        MainWindow w(o);
        QVERIFY(w.offerRecovery());
        QCOMPARE(w.document()->base()->name, std::string("mug"));
        QCOMPARE(w.document()->weight(QStringLiteral("gash")), 3.0);
        QVERIFY(w.document()->isModified());
        QVERIFY(doc::Autosave::orphanedRecoveryFiles(dir).isEmpty());
        w.document()->undoStack()->setClean();
    }

    void brokenPluginsAreReportedNotFatal() {
#ifdef ZM_TEST_PLUGIN_DIR
        MainWindow::Options o = options();
        o.pluginPaths = {QStringLiteral(ZM_TEST_PLUGIN_DIR)};
        o.loadLibrary = false;
        MainWindow w(o);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        const QString log = w.logDock()->plainText();
        QVERIFY2(log.contains(QStringLiteral("Plugin:")), qPrintable(log));
        QVERIFY(log.contains(QStringLiteral("broken.zmplugin.json")));
        QVERIFY(log.contains(QStringLiteral("future.zmplugin.json")));
#else
        QSKIP("the plugin-host test plugins are not part of this build");
#endif
    }

    void screenshotOptionWritesAPng() {
        const QString png = tmp_.filePath(QStringLiteral("shot.png"));
        QProcess p;
        p.setProcessChannelMode(QProcess::ForwardedErrorChannel);
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("XDG_CONFIG_HOME"), tmp_.filePath(QStringLiteral("config")));
        env.insert(QStringLiteral("XDG_DATA_HOME"), tmp_.filePath(QStringLiteral("data")));
        p.setProcessEnvironment(env);
        p.start(studioExecutable(), {QStringLiteral("--base"), QStringLiteral("chair"), QStringLiteral("--animal"),
                                     QStringLiteral("horse"), QStringLiteral("--color-mode"), QStringLiteral("vdr"),
                                     QStringLiteral("--size"), QStringLiteral("1200x800"), QStringLiteral("--screenshot"), png});
        QVERIFY(p.waitForFinished(300000));
        QCOMPARE(p.exitStatus(), QProcess::NormalExit);
        QCOMPARE(p.exitCode(), 0);
        const QImage img(png);
        QCOMPARE(img.size(), QSize(1200, 800));
        // Not blank: the red seat of the chair in VDR colours is somewhere in the view.
        QVERIFY(countReddish(img) > 500);
    }

    void screenshotWithoutOpenGLShowsTheMessage() {
        for (const auto& [var, value] : {std::pair{"ZOOMORPH_DISABLE_OPENGL", "1"}, std::pair{"QT_QPA_PLATFORM", "offscreen"}}) {
            const QString png = tmp_.filePath(QStringLiteral("nogl-%1.png").arg(QLatin1String(var)));
            QProcess p;
            QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
            env.insert(QString::fromLatin1(var), QString::fromLatin1(value));
            env.insert(QStringLiteral("ZOOMORPH_LOG_STDERR"), QStringLiteral("1"));
            env.insert(QStringLiteral("XDG_CONFIG_HOME"), tmp_.filePath(QStringLiteral("config")));
            env.insert(QStringLiteral("XDG_DATA_HOME"), tmp_.filePath(QStringLiteral("data")));
            p.setProcessEnvironment(env);
            p.start(studioExecutable(), {QStringLiteral("--base"), QStringLiteral("chair"), QStringLiteral("--size"),
                                         QStringLiteral("800x600"), QStringLiteral("--screenshot"), png});
            QVERIFY(p.waitForFinished(300000));
            const QByteArray err = p.readAllStandardError();
            QVERIFY2(p.exitStatus() == QProcess::NormalExit, err.constData());
            QVERIFY2(p.exitCode() == 0, err.constData());
            QVERIFY2(err.contains("3D view unavailable"), err.constData());
            QCOMPARE(QImage(png).size(), QSize(800, 600));
        }
    }

    // Issue 15: the Design dock's term controls come from the loaded plugins. A third-party
    // term (the example "stability", off by default) gets its check box, weight slider and
    // parameter controls from its manifest and schema, and a checked one takes part in the
    // evaluation. (Last: its window makes the example the application's term catalogue.)
    void thirdPartyTermCanBeChosen() {
#ifdef ZM_EXAMPLE_PLUGIN_DIR
        MainWindow::Options o = options();
        o.pluginPaths = {QStringLiteral(ZM_EXAMPLE_PLUGIN_DIR)};
        MainWindow w(o);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        DesignDock* design = w.designDock();
        if (!design->termCheck(QStringLiteral("standing"))) QSKIP("the energy-term plugins are not built");
        QVERIFY2(design->termCheck(QStringLiteral("stability")), "the example plugin was not loaded");
        QVERIFY(!design->termCheck(QStringLiteral("stability"))->isChecked());  // not default-on
        QVERIFY(design->termCheck(QStringLiteral("standing"))->isChecked());
        QVERIFY(design->slider(QStringLiteral("stability")));
        const std::vector<std::string> defaults{"animal-deformation", "base-deformation", "registration", "visual-salience",
                                                "gash",               "attachment",       "coincidence",  "standing"};
        QCOMPARE(design->selectedTerms(), defaults);  // the design's defaults, as before issue 15
        // Generated from the schema: a spin box with the declared range, a combo box of choices.
        auto* tolerance = qobject_cast<QDoubleSpinBox*>(design->termParameters()->editor(QStringLiteral("stability"), QStringLiteral("contact-tolerance")));
        QVERIFY(tolerance);
        QCOMPARE(tolerance->minimum(), 0.0);
        QCOMPARE(tolerance->maximum(), 0.2);
        QCOMPARE(tolerance->value(), 0.01);
        auto* axis = qobject_cast<QComboBox*>(design->termParameters()->editor(QStringLiteral("stability"), QStringLiteral("up-axis")));
        QVERIFY(axis);
        QCOMPARE(axis->count(), 3);
        QCOMPARE(axis->currentText(), QStringLiteral("y"));
        QVERIFY(design->selectedTermParameters().empty());  // nothing changed: every term at its defaults
        design->termCheck(QStringLiteral("stability"))->setChecked(true);
        tolerance->setValue(0.02);
        std::vector<std::string> chosen = defaults;
        chosen.push_back("stability");
        QCOMPARE(design->selectedTerms(), chosen);
        QCOMPARE(design->selectedTermParameters().at("stability").at("contact-tolerance"), 0.02);

        // Evaluate chair + horse with it.
        LibraryDock* lib = w.libraryDock();
        QTRY_VERIFY_WITH_TIMEOUT(lib->select(doc::ShapeSource::library(QStringLiteral("chair"))), 300000);
        auto* button = lib->findChild<QPushButton*>(QStringLiteral("libraryUseButton"));
        QVERIFY(button && button->isEnabled());
        QTest::mouseClick(button, Qt::LeftButton);  // the base, as chooseChairAndHorse does
        QTRY_VERIFY(w.document()->base());
        QTRY_VERIFY_WITH_TIMEOUT(lib->select(doc::ShapeSource::library(QStringLiteral("horse"))), 300000);  // generated in turn
        const QRect r = lib->view()->visualRect(lib->view()->currentIndex());
        QTest::mouseClick(lib->view()->viewport(), Qt::LeftButton, {}, r.center());
        QTest::mouseDClick(lib->view()->viewport(), Qt::LeftButton, {}, r.center());  // the animal
        QTRY_VERIFY(w.document()->base() && w.document()->animal());
        QSignalSpy finished(design, &DesignDock::evaluationFinished);
        QVERIFY(design->evaluate());
        QVERIFY(finished.wait(600000));
        const auto result = finished.at(0).at(0).value<doc::EnergyResult>();
        QVERIFY2(result.status == doc::EnergyResult::Status::Ok, qPrintable(result.error));
        QCOMPARE(result.breakdown.terms.size(), chosen.size());
        QCOMPARE(result.breakdown.terms.back().id, std::string("stability"));
        QVERIFY(std::isfinite(result.breakdown.term("stability")));
        QCOMPARE(design->resultsTable()->rowCount(), int(chosen.size()) + 1);
        QCOMPARE(design->resultsTable()->item(int(chosen.size()) - 1, 0)->text(), QStringLiteral("Stability"));
#else
        QSKIP("the example plugin is not part of this build");
#endif
    }
};

ZM_STUDIO_TEST_MAIN(TestStudio, "test_studio")

#include "test_studio.moc"
