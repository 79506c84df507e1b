// A third-party deformer in the workstation (SDK 1.3), under Xvfb through the real window:
//  * without its plugin, an animal whose `.shape.json` asks for the "bend" deformer is refused
//    when the design starts, with a message naming the file (its path), the type and the loaded
//    deformers; the window and the open shapes stay;
//  * with the example plugin (plugins/example-bend) on the plugin path, the same animal
//    designs, and the pose view draws the deformer's handles and the lines it supplies.
#include "gui/DesignDock.h"
#include "gui/MainWindow.h"
#include "gui/SceneController.h"

#include "document/DesignJob.h"
#include "document/ProjectDocument.h"
#include "document/ShapeSource.h"
#include "energy/Configuration.h"
#include "library/DefaultLibrary.h"
#include "render/HandleOverlay.h"
#include "render/OpenGL.h"
#include "shape/ShapeIO.h"

#include <QAction>
#include <QSettings>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include <memory>

using namespace zm;
using namespace zm::gui;

namespace {
const QString kAnimal = QStringLiteral(ZM_SOURCE_ROOT "/plugins/example-bend/shapes/dolphin-bend.ply");
}

class TestStudioBend : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;

    std::unique_ptr<MainWindow> window(const QStringList& pluginPaths) {
        MainWindow::Options o;
        o.restoreLayout = false;
        o.interactive = false;
        o.loadLibrary = false;
        o.recoveryDir = tmp_.filePath(QStringLiteral("recovery"));
        o.pluginPaths = pluginPaths;
        auto w = std::make_unique<MainWindow>(o);
        w->resize(1400, 900);
        w->show();
        if (!QTest::qWaitForWindowExposed(w.get())) return nullptr;
        doc::ProjectDocument* doc = w->document();
        doc->openShape(doc::ShapeSource::library(QStringLiteral("mug")), makeDefaultShape("mug"), doc::ProjectDocument::OpenAs::Base);
        doc->openShape(doc::ShapeSource::file(kAnimal), loadShape(kAnimal.toStdString()).shape, doc::ProjectDocument::OpenAs::Animal);
        DesignDock* design = w->designDock();
        design->findChild<QSpinBox*>(QStringLiteral("proxyFaces"))->setValue(800);
        design->generationsBox()->setValue(5);
        design->seedBox()->setValue(2);
        return w;
    }

    static doc::DesignJobResult runAndWait(MainWindow& w) {
        QSignalSpy finished(w.designDock(), &DesignDock::designFinished);
        if (!w.designDock()->runDesign()) return {};
        if (!finished.wait(900000)) return {};
        return finished.at(0).at(0).value<doc::DesignJobResult>();
    }

private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        QSettings().clear();
        QVERIFY(tmp_.isValid());
        if (!render::probeOpenGL().ok) QSKIP(qPrintable("no OpenGL under this display: " + render::probeOpenGL().error));
    }

    void unknownDeformerIsReportedAndTheWorkKept() {
        auto w = window({});
        QVERIFY(w);
        QVERIFY(w->document()->base() && w->document()->animal());
        const doc::DesignJobResult out = runAndWait(*w);
        QVERIFY(out.status != doc::DesignJobResult::Status::Ok);
        QVERIFY(!out.result);
        // The message names the file the animal was opened from, not only its name.
        QVERIFY2(out.error.contains(kAnimal) && out.error.contains(QStringLiteral("\"bend\"")) &&
                     out.error.contains(QStringLiteral("lbs")),
                 qPrintable(out.error));
        QVERIFY(w->document()->base() && w->document()->animal());  // the open shapes stay
        QVERIFY(w->isVisible());
    }

    void exampleDeformerDesignsAndShowsItsHandles() {
        auto w = window({QStringLiteral(ZM_EXAMPLE_BEND_DIR)});
        QVERIFY(w);
        const doc::DesignJobResult out = runAndWait(*w);
        QVERIFY2(out.status == doc::DesignJobResult::Status::Ok, qPrintable(out.error));
        QVERIFY(out.result);
        QVERIFY(out.result->mesh.faceCount() > 1000);
        const Configuration phi = parseConfigurationJson(out.result->configuration.toStdString(), "result");
        QCOMPARE(phi.deformer, std::string("bend"));
        QCOMPARE(phi.animalHandles.size(), std::size_t(5));  // "handles": 5 in the block
        QCOMPARE(out.result->handleEdges.size(), std::size_t(4));

        SceneController* scene = w->sceneController();
        render::HandleOverlay* overlay = scene->handleOverlay();
        w->action(QStringLiteral("actionPoseMode"))->trigger();
        QVERIFY(scene->poseMode());
        QCOMPARE(overlay->count(), 5);
        const std::vector<std::pair<int, int>> spine{{0, 1}, {1, 2}, {2, 3}, {3, 4}};
        QCOMPARE(overlay->lines(), spine);  // the deformer's lines, not a skeleton's
        w->action(QStringLiteral("actionPoseMode"))->trigger();
        QCOMPARE(overlay->count(), 0);
    }
};

QTEST_MAIN(TestStudioBend)
#include "test_studio_bend.moc"
