// The Design dock's run settings as document state (session 12) under Xvfb, driven through
// its widgets: proxy faces, generations, seed, "placements compete", the automatic removals
// and the base segments to remove are document edits that Ctrl+Z / Ctrl+Shift+Z undo and
// redo with the widgets following; one edit of a spin box (several ticks) is one undo step,
// and a change of another control starts a new one; the design request is built from the
// document; saving and opening restores the dock; a damaged value in the project file gives
// one message naming the file and the key while the other settings open.
#include "../support/StudioTestMain.h"
#include "gui/DesignDock.h"
#include "gui/MainWindow.h"
#include "../support/ProjectFileIo.h"
#include "gui/TermParameterPanel.h"

#include "document/DesignJob.h"
#include "document/ProjectDocument.h"
#include "library/DefaultLibrary.h"
#include "render/OpenGL.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QListWidget>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include <memory>

using namespace zm;
using namespace zm::gui;

namespace {

using zmtest::readDesign;
using zmtest::writeFile;

}  // namespace

class TestStudioRunSettings : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;
    std::unique_ptr<MainWindow> w_;

    doc::ProjectDocument* doc() const { return w_->document(); }
    DesignDock* dock() const { return w_->designDock(); }
    QUndoStack* stack() const { return doc()->undoStack(); }
    // Ctrl+Z / Ctrl+Shift+Z through the window's shortcuts.
    void undo() { QTest::keyClick(w_.get(), Qt::Key_Z, Qt::ControlModifier); }
    void redo() { QTest::keyClick(w_.get(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier); }
    /// The widgets show `r`.
    void verifyShown(const doc::RunSettings& r) {
        QCOMPARE(dock()->proxyFacesBox()->value(), r.proxyFaces);
        QCOMPARE(dock()->generationsBox()->value(), r.generations);
        QCOMPARE(dock()->seedBox()->value(), r.seed);
        QCOMPARE(dock()->placementsCompeteBox()->isChecked(), r.placementsCompete);
        QCOMPARE(dock()->limbAlignmentBox()->currentData().toString(), r.limbAlignment);
        QCOMPARE(dock()->automaticRemovalsBox()->isChecked(), r.automaticRemovals);
        QListWidget* list = dock()->removeSegmentsList();
        for (int i = 0; i < list->count(); ++i)
            QCOMPARE(list->item(i)->checkState() == Qt::Checked, r.removeBaseSegments.contains(list->item(i)->data(Qt::UserRole).toInt()));
    }

private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        QVERIFY(tmp_.isValid());
        MainWindow::Options o;
        o.restoreLayout = false;
        o.interactive = false;
        o.loadLibrary = false;
        o.recoveryDir = tmp_.filePath(QStringLiteral("recovery"));
        w_ = std::make_unique<MainWindow>(o);
        w_->show();
        QVERIFY(QTest::qWaitForWindowExposed(w_.get()));
        w_->activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(w_.get()));
        doc()->openShape(doc::ShapeSource::library(QStringLiteral("chair")), makeDefaultShape("chair"));
        QVERIFY(doc()->base());
        QVERIFY(dock()->removeSegmentsList()->count() >= 3);
        stack()->clear();
    }

    void defaultsAreTheEngines() {
        const doc::RunSettings defaults;
        QCOMPARE(doc()->runSettings(), defaults);
        verifyShown(defaults);
        QCOMPARE(dock()->proxyFacesBox()->value(), zm::DesignDefaults::kProxyFaces);
        QVERIFY(dock()->automaticRemovalsBox()->isChecked());
        QVERIFY(!dock()->placementsCompeteBox()->isChecked());
    }

    void eachSettingUndoRedo() {
        QListWidget* list = dock()->removeSegmentsList();
        const int segment = list->item(1)->data(Qt::UserRole).toInt();
        struct Step {
            std::function<void()> edit;
            QString text;
        };
        const std::vector<Step> steps{
            {[&] { dock()->proxyFacesBox()->setValue(1500); }, QStringLiteral("Set proxy faces to 1500")},
            {[&] { dock()->generationsBox()->setValue(40); }, QStringLiteral("Set generations to 40")},
            {[&] { dock()->seedBox()->setValue(777); }, QStringLiteral("Set seed to 777")},
            {[&] { dock()->placementsCompeteBox()->click(); }, QStringLiteral("Let placements compete")},
            {[&] { dock()->limbAlignmentBox()->setCurrentIndex(dock()->limbAlignmentBox()->findData(QStringLiteral("on"))); },
             QStringLiteral("Set limb alignment to on")},
            {[&] { dock()->automaticRemovalsBox()->click(); }, QStringLiteral("Keep covered base segments")},
            {[&] { list->item(1)->setCheckState(Qt::Checked); }, QStringLiteral("Remove base segment %1").arg(segment)},
        };
        for (const Step& s : steps) {
            const doc::RunSettings before = doc()->runSettings();
            const int index = stack()->index();
            s.edit();
            QCOMPARE(stack()->index(), index + 1);
            QCOMPARE(stack()->undoText(), s.text);
            const doc::RunSettings after = doc()->runSettings();
            QVERIFY(after != before);
            verifyShown(after);
            undo();
            QCOMPARE(doc()->runSettings(), before);
            verifyShown(before);
            redo();
            QCOMPARE(doc()->runSettings(), after);
            verifyShown(after);
        }
        const doc::RunSettings r = doc()->runSettings();
        QCOMPARE(r.proxyFaces, 1500);
        QCOMPARE(r.generations, 40);
        QCOMPARE(r.seed, 777);
        QVERIFY(r.placementsCompete);
        QCOMPARE(r.limbAlignment, QStringLiteral("on"));
        QVERIFY(!r.automaticRemovals);
        QCOMPARE(r.removeBaseSegments, QList<int>{segment});
        // The document changes (as a script would): the widgets follow.
        QVERIFY(doc()->setSeed(778));
        QCOMPARE(dock()->seedBox()->value(), 778);
        undo();
        QCOMPARE(dock()->seedBox()->value(), 777);
    }

    void designRequestReadsTheDocument() {
        // State from the slot above.
        doc::DesignJobRequest q = dock()->designRequest();
        const doc::RunSettings& r = doc()->runSettings();
        QCOMPARE(q.proxyFaces, r.proxyFaces);
        QCOMPARE(q.generations, 40);
        QCOMPARE(q.seed, std::uint64_t(777));
        QVERIFY(q.placementsCompete);
        QVERIFY(q.limbAlignment == zm::OptimizerOptions::LimbAlignment::On);
        QVERIFY(!q.automaticRemovals);
        QCOMPARE(q.removeBaseSegments, std::vector<int>{r.removeBaseSegments.first()});
        QVERIFY(doc()->setGenerations(9));
        QVERIFY(doc()->setAutomaticRemovals(true));
        q = dock()->designRequest();
        QCOMPARE(q.generations, 9);
        QVERIFY(q.automaticRemovals);
        undo();
        undo();
        QCOMPARE(dock()->designRequest().generations, 40);
    }

    void spinEditIsOneUndoStep() {
        QSpinBox* seed = dock()->seedBox();
        QSpinBox* generations = dock()->generationsBox();
        const int index = stack()->index();
        // Three ticks of one spin box: one step.
        for (int v : {800, 801, 802}) seed->setValue(v);
        QCOMPARE(doc()->runSettings().seed, 802);
        QCOMPARE(stack()->index(), index + 1);
        QCOMPARE(stack()->undoText(), QStringLiteral("Set seed to 802"));
        // Another control: a new step; back to the first one: a new step again.
        generations->setValue(41);
        generations->setValue(42);
        QCOMPARE(stack()->index(), index + 2);
        seed->setValue(803);
        QCOMPARE(stack()->index(), index + 3);
        undo();
        QCOMPARE(seed->value(), 802);
        undo();
        QCOMPARE(generations->value(), 40);
        undo();
        QCOMPARE(seed->value(), 777);
        QCOMPARE(stack()->index(), index);
        // After an undo the edit does not fold into an older step.
        seed->setValue(900);
        undo();
        seed->setValue(901);
        QCOMPARE(stack()->index(), index + 1);
        undo();
        QCOMPARE(seed->value(), 777);
        // editingFinished (Enter, focus out) ends the edit: the next change is a new step.
        seed->setValue(910);
        seed->setValue(911);
        emit seed->editingFinished();
        seed->setValue(912);
        QCOMPARE(stack()->index(), index + 2);
        undo();
        undo();
        QCOMPARE(seed->value(), 777);
        // A term parameter's spin box and a weight's spin box edit the same way.
        auto* reach = qobject_cast<QDoubleSpinBox*>(dock()->termParameters()->editor(QStringLiteral("coincidence"),
                                                                                      QStringLiteral("reach")));
        QDoubleSpinBox* weight = dock()->spinBox(QStringLiteral("coincidence"));
        if (!reach || !weight) QSKIP("the energy-term plugins are not built");
        const double declared = reach->value();
        for (double v : {0.05, 0.06, 0.07}) reach->setValue(v);
        QCOMPARE(stack()->index(), index + 1);
        QCOMPARE(doc()->termParameter(QStringLiteral("coincidence"), QStringLiteral("reach")), 0.07);
        for (double v : {1.5, 1.6, 1.7}) weight->setValue(v);
        QCOMPARE(stack()->index(), index + 2);
        QCOMPARE(doc()->weight(QStringLiteral("coincidence")), 1.7);
        undo();
        QCOMPARE(weight->value(), 1.0);
        undo();
        QCOMPARE(reach->value(), declared);
        QVERIFY(doc()->termParameterValues().isEmpty());
    }

    void saveAndOpenRestoresTheDock() {
        const doc::RunSettings saved = doc()->runSettings();
        QCOMPARE(saved.seed, 777);
        const QString path = tmp_.filePath(QStringLiteral("run.zoomorph"));
        QVERIFY(w_->saveProjectAs(path));
        const QJsonObject design = readDesign(path);
        QCOMPARE(design.value(QStringLiteral("seed")).toInt(), 777);
        QCOMPARE(design.value(QStringLiteral("proxyFaces")).toInt(), 1500);
        QVERIFY(w_->newProject());
        verifyShown(doc::RunSettings{});
        const QString errorBefore = w_->lastError();
        QVERIFY(w_->openProject(path));
        QCOMPARE(w_->lastError(), errorBefore);  // no complaint
        QCOMPARE(stack()->count(), 0);
        QCOMPARE(doc()->runSettings(), saved);
        QVERIFY(doc()->base());
        QVERIFY(dock()->removeSegmentsList()->count() >= 3);
        verifyShown(saved);
    }

    void damagedValueIsReportedTheRestOpens() {
        const QString path = tmp_.filePath(QStringLiteral("damaged-run.zoomorph"));
        writeFile(path, R"({"format": "zoomorph-project", "version": 1,
            "shapes": [{"id": "s1", "source": {"library": "mug"}, "name": "my mug", "role": "base", "up": "+y"}],
            "base": "s1",
            "design": {"weights": {"registration": 2.5}, "seed": "lucky", "generations": 77, "proxyFaces": 2200,
                       "placementsCompete": true, "automaticRemovals": "no"}})");
        QVERIFY(w_->openProject(path));
        const QString error = w_->lastError();
        const QString file = QFileInfo(path).absoluteFilePath();
        for (const QString& e : {QStringLiteral(": design.seed: expected a number"),
                                 QStringLiteral(": design.automaticRemovals: expected true or false")})
            QVERIFY2(error.contains(file + e), qPrintable(error));
        QVERIFY2(!error.contains(QStringLiteral("design.generations")), qPrintable(error));
        // The other settings and the rest of the project.
        QCOMPARE(doc()->base()->name, std::string("my mug"));
        QCOMPARE(doc()->weight(QStringLiteral("registration")), 2.5);
        doc::RunSettings expected;
        expected.generations = 77;
        expected.proxyFaces = 2200;
        expected.placementsCompete = true;
        QCOMPARE(doc()->runSettings(), expected);
        verifyShown(expected);
    }

    void cleanupTestCase() {
        if (w_) stack()->setClean();
        w_.reset();
    }
};

ZM_STUDIO_TEST_MAIN(TestStudioRunSettings, "test_studio_run_settings")

#include "test_studio_run_settings.moc"
