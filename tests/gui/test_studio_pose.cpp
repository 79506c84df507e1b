// The workstation's design controls beyond Section 8, under Xvfb through the real window:
//  * pose editing: the result's handles drawn in the view, one dragged with real mouse
//    events on the GL widget (the path a user's mouse takes) → pinned where it was
//    dropped, one undo step; undo/redo; "Refine from this pose" keeps the pinned handle
//    where it was put; pins and the pose result survive the project file;
//  * pause/resume: while paused the worker passes no safe point and evaluates nothing,
//    the window says "Paused" and the monitor keeps its plot; resumed, the run finishes
//    with exactly the design of an unpaused run with the same seed; cancel while paused;
//  * several animals (Fig. 19a): a further animal added (undoable), the design has both
//    and the report lists two animals; saved and reopened;
//  * a design session (with its base-control evaluator) destroyed on the GUI thread
//    while a job holds the plugins, and the base changed meanwhile: no crash, and the
//    evaluator dies under the plugin mutex after the job.
#include "gui/AnimalsPanel.h"
#include "gui/DesignDock.h"
#include "gui/MainWindow.h"
#include "gui/MonitorDock.h"
#include "gui/PosePanel.h"
#include "gui/SceneController.h"

#include "document/DesignJob.h"
#include "document/DesignSession.h"
#include "document/EnergyJob.h"
#include "document/ProjectDocument.h"
#include "document/ProjectFile.h"
#include "document/ShapeSource.h"
#include "energy/Configuration.h"
#include "library/DefaultLibrary.h"
#include "render/HandleDragger.h"
#include "render/HandleOverlay.h"
#include "render/OpenGL.h"
#include "render/ShapeScene.h"
#include "render/Viewport.h"
#include "render/VtkOpenGLWidget.h"

#include <QAction>
#include <QElapsedTimer>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include <memory>

using namespace zm;
using namespace zm::gui;

class TestStudioPose : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;
    std::unique_ptr<MainWindow> w_;
    std::shared_ptr<const doc::DesignResult> unpaused_;  // the reference run
    int pinned_ = -1;
    Vec3 pin_;

    doc::ProjectDocument* doc() const { return w_->document(); }
    DesignDock* design() const { return w_->designDock(); }

    /// Runs the design through the dock and waits for it; the result (or null).
    std::shared_ptr<const doc::DesignResult> runAndWait(const std::function<bool()>& start) {
        QSignalSpy finished(design(), &DesignDock::designFinished);
        if (!start()) return nullptr;
        if (!finished.wait(900000)) return nullptr;
        const auto out = finished.at(0).at(0).value<doc::DesignJobResult>();
        if (out.status != doc::DesignJobResult::Status::Ok) qWarning("design: %s", qPrintable(out.error));
        return out.result;
    }

    static Configuration configurationOf(const doc::DesignResult& r) {
        return parseConfigurationJson(r.configuration.toStdString(), "result");
    }

private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        QSettings().clear();
        QVERIFY(tmp_.isValid());
        if (!render::probeOpenGL().ok) QSKIP(qPrintable("no OpenGL under this display: " + render::probeOpenGL().error));
        MainWindow::Options o;
        o.restoreLayout = false;
        o.interactive = false;
        o.recoveryDir = tmp_.filePath(QStringLiteral("recovery"));
        w_ = std::make_unique<MainWindow>(o);
        w_->resize(1400, 900);
        w_->show();
        QVERIFY(QTest::qWaitForWindowExposed(w_.get()));
        // The chair and the horse of the default library; a quick design set-up.
        doc()->openShape(doc::ShapeSource::library(QStringLiteral("chair")), makeDefaultShape("chair"),
                         doc::ProjectDocument::OpenAs::Base);
        doc()->openShape(doc::ShapeSource::library(QStringLiteral("horse")), makeDefaultShape("horse"),
                         doc::ProjectDocument::OpenAs::Animal);
        QVERIFY(doc()->base() && doc()->animal());
        design()->findChild<QSpinBox*>(QStringLiteral("proxyFaces"))->setValue(1200);
        design()->generationsBox()->setValue(12);
        design()->seedBox()->setValue(3);
    }

    void cleanupTestCase() { w_.reset(); }

    void unpausedReferenceRun() {
        unpaused_ = runAndWait([this] { return design()->runDesign(); });
        QVERIFY(unpaused_);
        QVERIFY(unpaused_->mesh.faceCount() > 1000);
        QCOMPARE(unpaused_->animals.size(), std::size_t(1));
        QVERIFY(unpaused_->generations > 0);
    }

    void pauseStopsEvaluationsAndResumeGivesTheSameDesign() {
        QAction* pause = w_->action(QStringLiteral("actionPauseDesign"));
        QVERIFY(pause && !pause->isEnabled());
        QSignalSpy finished(design(), &DesignDock::designFinished);
        doc::DesignJob* job = design()->designJob();
        QVERIFY(design()->runDesign());
        QVERIFY(pause->isEnabled());
        // Pause once the refinement runs (a few generations in), through the action (F8).
        QTRY_VERIFY_WITH_TIMEOUT(job->history().size() >= 2 || !job->isRunning(), 600000);
        QVERIFY2(job->isRunning(), "the run ended before it could be paused");
        QElapsedTimer latency;
        latency.start();
        pause->trigger();
        QVERIFY(job->isPaused());
        QTRY_VERIFY_WITH_TIMEOUT(job->isWaiting(), 60000);
        qInfo("pause took effect after %lld ms (generation %zu)", latency.elapsed(), job->history().size());
        const long long steps = job->steps();
        const std::size_t generations = job->history().size();
        QTest::qWait(800);  // paused: no safe point passed, so no batch evaluated
        QCOMPARE(job->steps(), steps);
        QCOMPARE(job->history().size(), generations);
        QVERIFY(job->isWaiting());
        QCOMPARE(finished.count(), 0);
        QVERIFY(design()->designStatus()->text().contains(QStringLiteral("Paused")));
        QCOMPARE(design()->pauseDesignButton()->text(), QStringLiteral("Resume"));
        QCOMPARE(w_->monitorDock()->history().size(), generations);  // the plot stays
        // Resume continues (the same state, not a restart) and ends like the unpaused run.
        pause->trigger();
        QVERIFY(!job->isPaused());
        QVERIFY(finished.wait(900000));
        const auto out = finished.at(0).at(0).value<doc::DesignJobResult>();
        QVERIFY2(out.status == doc::DesignJobResult::Status::Ok, qPrintable(out.error));
        QVERIFY(job->steps() > steps);
        const doc::DesignResult& r = *out.result;
        QCOMPARE(r.configuration, unpaused_->configuration);
        QCOMPARE(r.refinedEnergy, unpaused_->refinedEnergy);
        QCOMPARE(r.generations, unpaused_->generations);
        QCOMPARE(r.mesh.faceCount(), unpaused_->mesh.faceCount());
        QVERIFY(r.mesh.vertices == unpaused_->mesh.vertices);
        QVERIFY(!pause->isEnabled());
    }

    void cancelWorksWhilePaused() {
        doc::DesignJob* job = design()->designJob();
        const int steps = doc()->undoStack()->index();
        QSignalSpy finished(design(), &DesignDock::designFinished);
        QVERIFY(design()->runDesign());
        QVERIFY(design()->pauseDesign());
        QTRY_VERIFY_WITH_TIMEOUT(job->isWaiting(), 60000);
        QTest::mouseClick(design()->cancelDesignButton(), Qt::LeftButton);
        QCOMPARE(finished.count(), 1);
        QVERIFY(finished.at(0).at(0).value<doc::DesignJobResult>().status == doc::DesignJobResult::Status::Cancelled);
        QVERIFY(!job->isRunning() && !job->isPaused());
        QCOMPARE(doc()->undoStack()->index(), steps);
        QVERIFY(design()->runDesignButton()->isEnabled());
    }

    void dragAHandleInTheViewPinsIt() {
        QVERIFY(doc()->result() && doc()->result()->session);
        SceneController* scene = w_->sceneController();
        render::HandleDragger* dragger = scene->handleDragger();
        QVERIFY(dragger);
        render::HandleOverlay* overlay = scene->handleOverlay();
        QCOMPARE(overlay->count(), 0);  // pose mode is off
        w_->action(QStringLiteral("actionPoseMode"))->trigger();
        QVERIFY(scene->poseMode());
        const Configuration phi = configurationOf(*doc()->result());
        QCOMPARE(overlay->count(), static_cast<int>(phi.animalHandles.size()));
        QVERIFY(overlay->count() > 3);
        QWidget* gl = w_->viewport()->glWidget();
        QTest::qWait(200);
        // The handle farthest (on screen) from its nearest neighbour, inside the view.
        int best = -1;
        double bestGap = 0;
        for (int h = 0; h < overlay->count(); ++h) {
            const QPointF p = dragger->screenPosition(h);
            if (!QRectF(gl->rect()).adjusted(60, 60, -60, -60).contains(p)) continue;
            double gap = 1e9;
            for (int k = 0; k < overlay->count(); ++k)
                if (k != h) gap = std::min(gap, QLineF(p, dragger->screenPosition(k)).length());
            if (gap > bestGap) best = h, bestGap = gap;
        }
        QVERIFY2(best >= 0 && bestGap > 12, "no handle far enough from the others to grab");
        const QPoint from = dragger->screenPosition(best).toPoint();
        QCOMPARE(dragger->handleAt(from), best);
        const QPoint to = from + QPoint(40, -30);
        const Vec3 start = phi.animalHandles[static_cast<std::size_t>(best)];
        const int steps = doc()->undoStack()->index();
        // A press away from the handles orbits: no pin.
        QTest::mousePress(gl, Qt::LeftButton, {}, QPoint(8, 8));
        QTest::mouseMove(gl, QPoint(12, 10));
        QTest::mouseRelease(gl, Qt::LeftButton, {}, QPoint(12, 10));
        QCOMPARE(doc()->undoStack()->index(), steps);
        w_->scene()->resetCamera();
        QTest::qWait(100);
        // The drag, with real mouse events on the view.
        QTest::mousePress(gl, Qt::LeftButton, {}, from);
        QVERIFY(dragger->dragging());
        QTest::mouseMove(gl, from + QPoint(20, -15));
        QTest::mouseMove(gl, to);
        QTest::mouseRelease(gl, Qt::LeftButton, {}, to);
        QVERIFY(!dragger->dragging());
        QCOMPARE(doc()->undoStack()->index(), steps + 1);  // one step for the whole drag
        QVERIFY(doc()->undoStack()->undoText().startsWith(QStringLiteral("Pin handle %1").arg(best)));
        const auto& pins = doc()->designSetup().pins;
        QCOMPARE(pins.size(), std::size_t(1));
        QVERIFY(pins.count(best));
        pin_ = pins.at(best);
        pinned_ = best;
        // Where it was dropped: under the mouse, in the view plane through its start.
        const QPointF back = dragger->screenPosition(best);
        QVERIFY2(QLineF(back, QPointF(to)).length() < 1.5, qPrintable(QStringLiteral("at %1,%2").arg(back.x()).arg(back.y())));
        const auto expected = dragger->pointOnViewPlane(QPointF(to), {start.x(), start.y(), start.z()});
        QVERIFY((pin_ - Vec3(expected[0], expected[1], expected[2])).norm() < 1e-9 * (1 + start.norm()));
        QVERIFY((pin_ - start).norm() > 1e-3 * doc()->result()->mesh.bounds().diagonal().norm());
        QVERIFY(overlay->pinned(best));
        QCOMPARE(design()->posePanel()->list()->count(), 1);
        QVERIFY(w_->action(QStringLiteral("actionRefineFromPose"))->isEnabled());
        // Undo removes the pin and puts the handle back; redo pins it again.
        w_->action(QStringLiteral("actionUndo"))->trigger();
        QVERIFY(doc()->designSetup().pins.empty());
        QVERIFY(!overlay->pinned(best));
        const auto restored = overlay->position(best);
        QVERIFY((Vec3(restored[0], restored[1], restored[2]) - start).norm() < 1e-12);
        QCOMPARE(design()->posePanel()->list()->count(), 0);
        QVERIFY(!w_->action(QStringLiteral("actionRefineFromPose"))->isEnabled());
        w_->action(QStringLiteral("actionRedo"))->trigger();
        QVERIFY(doc()->designSetup().pins.count(best));
        QVERIFY(overlay->pinned(best));
    }

    void refineFromThePoseKeepsThePin() {
        QVERIFY(pinned_ >= 0);
        const int steps = doc()->undoStack()->index();
        const auto r = runAndWait([this] {
            w_->action(QStringLiteral("actionRefineFromPose"))->trigger();
            return design()->designJob()->isRunning();
        });
        QVERIFY(r);
        QCOMPARE(r->origin, QStringLiteral("pose"));
        QCOMPARE(doc()->undoStack()->index(), steps + 1);
        QVERIFY(doc()->undoStack()->undoText().contains(QStringLiteral("from the pose")));
        const Configuration phi = configurationOf(*r);
        const double tolerance = 1e-6 * r->mesh.bounds().diagonal().norm();
        QVERIFY((phi.animalHandles[static_cast<std::size_t>(pinned_)] - pin_).norm() < tolerance);
        QVERIFY(std::find(phi.pinnedHandles.begin(), phi.pinnedHandles.end(), pinned_) != phi.pinnedHandles.end());
        QCOMPARE(r->pins.size(), std::size_t(1));
        // The overlay follows the new result: the pinned handle is still where it was put.
        const auto shown = w_->sceneController()->handleOverlay()->position(pinned_);
        QVERIFY((Vec3(shown[0], shown[1], shown[2]) - pin_).norm() < tolerance);
        // The pins and the pose result survive the project file.
        const QString path = tmp_.filePath(QStringLiteral("pose.zoomorph"));
        doc::saveProject(doc()->contents(), path);
        const doc::ProjectContents back = doc::loadProject(path);
        QVERIFY(back.setup.pins == doc()->designSetup().pins);
        QVERIFY(back.result && back.result->pins.size() == 1 && back.result->pins[0].second == pin_);
        QCOMPARE(back.result->origin, QStringLiteral("pose"));
        // Unpin and clear are undoable steps of the Pose panel.
        PosePanel* pose = design()->posePanel();
        QVERIFY(pose->unpin(pinned_));
        QVERIFY(doc()->designSetup().pins.empty());
        w_->action(QStringLiteral("actionUndo"))->trigger();
        QVERIFY(pose->clearPins());
        QVERIFY(doc()->designSetup().pins.empty());
        QVERIFY(!pose->clearPins());
        w_->action(QStringLiteral("actionPoseMode"))->trigger();
        QCOMPARE(w_->sceneController()->handleOverlay()->count(), 0);
    }

    void twoAnimalsDesignedTogether() {
        AnimalsPanel* animals = design()->animalsPanel();
        const int steps = doc()->undoStack()->index();
        QVERIFY(!animals->addAnimal(doc()->animalId()));  // the animal itself
        QVERIFY(!animals->addAnimal(doc()->baseId()));    // no deformer
        QVERIFY(animals->addAnimal(doc::ShapeSource::library(QStringLiteral("dog"))));
        QCOMPARE(doc()->undoStack()->index(), steps + 1);  // opening and adding: one step
        QCOMPARE(animals->list()->count(), 1);
        w_->action(QStringLiteral("actionUndo"))->trigger();
        QCOMPARE(animals->list()->count(), 0);
        QVERIFY(doc()->designSetup().moreAnimals.isEmpty());
        w_->action(QStringLiteral("actionRedo"))->trigger();
        QCOMPARE(doc()->designSetup().moreAnimals.size(), 1);
        const auto r = runAndWait([this] { return design()->runDesign(); });
        QVERIFY(r);
        QCOMPARE(r->animals.size(), std::size_t(2));
        QCOMPARE(r->animals[0].name, QStringLiteral("horse"));
        QCOMPARE(r->animals[1].name, QStringLiteral("dog"));
        QVERIFY(r->mesh.faceCount() > 1000);
        QVERIFY(animals->report()->text().contains(QStringLiteral("has 2 animal")));
        QVERIFY(animals->report()->text().contains(QStringLiteral("dog")));
        // Saved and reopened: the list and the per-animal report come back.
        const QString path = tmp_.filePath(QStringLiteral("two.zoomorph"));
        doc::saveProject(doc()->contents(), path);
        const doc::ProjectContents back = doc::loadProject(path);
        QCOMPARE(back.setup.moreAnimals, doc()->designSetup().moreAnimals);
        QVERIFY(back.result);
        QCOMPARE(back.result->animals.size(), std::size_t(2));
        QCOMPARE(back.result->animals[1].correspondence, r->animals[1].correspondence);
        QCOMPARE(back.result->origin, r->origin);
        QVERIFY(animals->removeAnimal(0));
        QVERIFY(doc()->designSetup().moreAnimals.isEmpty());
    }

    void destroyingASessionDuringAJobIsSafe() {
        const doc::DesignResult* current = doc()->result();
        QVERIFY(current && current->session && current->session->plugins);
        std::shared_ptr<doc::PluginService> plugins = current->session->plugins;
        // A session with its own base-control evaluator (as the Base stiffness slider makes).
        auto session = std::make_shared<doc::DesignSession>();
        session->problem = current->session->problem;
        session->search = current->session->search;
        session->configuration = current->session->configuration;
        session->plugins = plugins;
        {
            std::lock_guard lock(plugins->mutex());
            session->control(plugins->host(), 0.5, {});
        }
        QVERIFY(design()->setBaseStiffness(2.0));  // the result's own session gets one too
        QSignalSpy finished(design(), &DesignDock::designFinished);
        doc::DesignJob* job = design()->designJob();
        QVERIFY(design()->runDesign());
        QVERIFY(design()->pauseDesign());
        QTRY_VERIFY_WITH_TIMEOUT(job->isWaiting(), 60000);  // the worker holds the plugins now
        session.reset();  // destroyed on the GUI thread while the job runs
        QCOMPARE(plugins->retiredCount(), 1);
        // The user changes the base meanwhile, and undoes everything down to no result:
        // the document's sessions go too.
        const QString chair = doc()->baseId();
        doc()->openShape(doc::ShapeSource::library(QStringLiteral("table")), makeDefaultShape("table"),
                         doc::ProjectDocument::OpenAs::Base);
        QVERIFY(doc()->baseId() != chair);
        doc()->undoStack()->clear();
        doc()->setResult(nullptr);
        doc()->undoStack()->clear();
        QVERIFY(plugins->retiredCount() >= 1);
        QVERIFY(design()->resumeDesign());
        design()->cancelDesign();
        QCOMPARE(finished.count(), 1);
        // The worker runs out, then destroys the evaluators under the plugin mutex.
        QTRY_COMPARE_WITH_TIMEOUT(plugins->retiredCount(), 0, 120000);
        // The window still works: a run on the new base starts and can be cancelled.
        finished.clear();
        QVERIFY(design()->runDesign());
        design()->cancelDesign();
        QCOMPARE(finished.count(), 1);
    }
};

QTEST_MAIN(TestStudioPose)
#include "test_studio_pose.moc"
