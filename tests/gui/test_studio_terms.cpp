// The Design dock's energy-term settings (session 11) under Xvfb, driven through its widgets:
// a term's check box, a weight slider drag and the generated parameter controls are document
// edits that Ctrl+Z / Ctrl+Shift+Z undo and redo with the widgets following; the design
// request is built from the document; saving and opening restores the dock exactly; a term
// no loaded plugin provides is named in the dock and kept when saving again; damaged term
// settings give one message naming the file while the rest of the project opens.
// The outsiders' example term "stability" (off by default, a Real and a Choice parameter) is
// loaded by plugin path beside the built-in terms.
#include "../support/StudioTestMain.h"
#include "gui/DesignDock.h"
#include "gui/MainWindow.h"
#include "../support/ProjectFileIo.h"
#include "gui/TermParameterPanel.h"

#include "document/DesignJob.h"
#include "document/ProjectDocument.h"
#include "render/OpenGL.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QSlider>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include <algorithm>
#include <memory>

using namespace zm;
using namespace zm::gui;

namespace {

const QString kStability = QStringLiteral("stability");
const QString kTolerance = QStringLiteral("contact-tolerance");
const QString kAxis = QStringLiteral("up-axis");

bool contains(const std::vector<std::string>& ids, const char* id) { return std::find(ids.begin(), ids.end(), id) != ids.end(); }

using zmtest::readDesign;
using zmtest::writeFile;

}  // namespace

class TestStudioTerms : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;
    std::unique_ptr<MainWindow> w_;

    doc::ProjectDocument* doc() const { return w_->document(); }
    DesignDock* dock() const { return w_->designDock(); }
    QUndoStack* stack() const { return doc()->undoStack(); }
    QDoubleSpinBox* tolerance() const {
        return qobject_cast<QDoubleSpinBox*>(dock()->termParameters()->editor(kStability, kTolerance));
    }
    QComboBox* axis() const { return qobject_cast<QComboBox*>(dock()->termParameters()->editor(kStability, kAxis)); }
    // Ctrl+Z / Ctrl+Shift+Z through the window's shortcuts.
    void undo() { QTest::keyClick(w_.get(), Qt::Key_Z, Qt::ControlModifier); }
    void redo() { QTest::keyClick(w_.get(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier); }

private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        QVERIFY(tmp_.isValid());
#ifndef ZM_EXAMPLE_PLUGIN_DIR
        QSKIP("the example plugin is not part of this build");
#else
        MainWindow::Options o;
        o.restoreLayout = false;
        o.interactive = false;
        o.loadLibrary = false;
        o.recoveryDir = tmp_.filePath(QStringLiteral("recovery"));
        o.pluginPaths = {QStringLiteral(ZM_EXAMPLE_PLUGIN_DIR)};
        w_ = std::make_unique<MainWindow>(o);
        w_->show();
        QVERIFY(QTest::qWaitForWindowExposed(w_.get()));
        w_->activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(w_.get()));
        if (!dock()->termCheck(QStringLiteral("gash"))) QSKIP("the energy-term plugins are not built");
        QVERIFY2(dock()->termCheck(kStability), "the example plugin was not loaded");
        QVERIFY(tolerance() && axis());
#endif
    }

    void termToggleUndoRedo() {
        QCheckBox* box = dock()->termCheck(kStability);
        QVERIFY(!box->isChecked());  // off by default
        QVERIFY(!doc()->termEnabled(kStability));
        const int index = stack()->index();
        box->click();
        QVERIFY(box->isChecked());
        QVERIFY(doc()->termEnabled(kStability));
        QCOMPARE(stack()->index(), index + 1);
        QCOMPARE(stack()->undoText(), QStringLiteral("Use Stability in the design"));
        QVERIFY(contains(dock()->selectedTerms(), "stability"));
        undo();
        QVERIFY(!doc()->termEnabled(kStability));
        QVERIFY(!box->isChecked());
        QVERIFY(!contains(dock()->selectedTerms(), "stability"));
        redo();
        QVERIFY(doc()->termEnabled(kStability));
        QVERIFY(box->isChecked());
        // A default-on term switched off, and back by undo.
        QCheckBox* gash = dock()->termCheck(QStringLiteral("gash"));
        QVERIFY(gash->isChecked());
        gash->click();
        QVERIFY(!doc()->termEnabled(QStringLiteral("gash")));
        QVERIFY(!contains(dock()->selectedTerms(), "gash"));
        undo();
        QVERIFY(gash->isChecked());
        QVERIFY(doc()->termEnabled(QStringLiteral("gash")));
        redo();
        QVERIFY(!gash->isChecked());
        // The document changes it (as a script would): the check box follows.
        QVERIFY(doc()->setTermEnabled(QStringLiteral("gash"), true));
        QVERIFY(gash->isChecked());
        undo();
        QVERIFY(!gash->isChecked());
    }

    void weightDragIsOneUndoStep() {
        QSlider* slider = dock()->slider(kStability);
        QDoubleSpinBox* spin = dock()->spinBox(kStability);
        QVERIFY(slider && spin);
        QCOMPARE(slider->value(), 100);
        const int index = stack()->index();
        slider->setSliderDown(true);
        for (int v : {120, 150, 190, 230}) slider->setValue(v);
        slider->setSliderDown(false);
        QCOMPARE(doc()->weight(kStability), 2.3);
        QCOMPARE(spin->value(), 2.3);
        QCOMPARE(stack()->index(), index + 1);  // one step for the whole drag
        QCOMPARE(stack()->undoText(), QStringLiteral("Set weight of Stability to 2.3"));
        undo();
        QCOMPARE(doc()->weight(kStability), 1.0);
        QCOMPARE(slider->value(), 100);
        QCOMPARE(spin->value(), 1.0);
        QCOMPARE(stack()->index(), index);
        redo();
        QCOMPARE(doc()->weight(kStability), 2.3);
        QCOMPARE(slider->value(), 230);
        // A second drag of the same slider is its own step.
        slider->setSliderDown(true);
        for (int v : {240, 260}) slider->setValue(v);
        slider->setSliderDown(false);
        QCOMPARE(stack()->index(), index + 2);
        undo();
        QCOMPARE(doc()->weight(kStability), 2.3);
    }

    void parameterUndoRedo() {
        QDoubleSpinBox* tol = tolerance();
        QComboBox* up = axis();
        QCOMPARE(tol->value(), 0.01);  // the declared defaults
        QCOMPARE(up->currentText(), QStringLiteral("y"));
        const int index = stack()->index();
        tol->setValue(0.025);
        QCOMPARE(doc()->termParameter(kStability, kTolerance), 0.025);
        QCOMPARE(stack()->index(), index + 1);
        QCOMPARE(stack()->undoText(), QStringLiteral("Set Contact tolerance of Stability to 0.025"));
        up->setCurrentIndex(2);  // "z"
        QCOMPARE(doc()->termParameter(kStability, kAxis), 2.0);
        QCOMPARE(stack()->index(), index + 2);
        undo();
        QCOMPARE(doc()->termParameter(kStability, kAxis), 1.0);
        QCOMPARE(up->currentIndex(), 1);
        undo();
        QCOMPARE(doc()->termParameter(kStability, kTolerance), 0.01);
        QCOMPARE(tol->value(), 0.01);
        QVERIFY(!doc()->termParameterValues().contains(kStability));  // the defaults themselves again
        QVERIFY(dock()->selectedTermParameters().empty());
        redo();
        redo();
        QCOMPARE(tol->value(), 0.025);
        QCOMPARE(up->currentIndex(), 2);
        QCOMPARE(doc()->termParameter(kStability, kAxis), 2.0);
        // A value the declaration refuses is not taken: the editor shows the document's again.
        QVERIFY(!doc()->setTermParameter(kStability, kTolerance, 0.5));
        QCOMPARE(tol->value(), 0.025);
    }

    void designRequestUsesTheDocument() {
        // State from the slots above: stability on (weight 2.3, tolerance 0.025, axis z), gash off.
        doc::DesignJobRequest r = dock()->designRequest();
        QVERIFY(contains(r.terms, "stability"));
        QVERIFY(!contains(r.terms, "gash"));
        QCOMPARE(r.terms, doc()->enabledTermIds());
        QCOMPARE(r.weights.at("stability"), 2.3);
        QCOMPARE(r.termParameters.at("stability").at("contact-tolerance"), 0.025);
        QCOMPARE(r.termParameters.at("stability").at("up-axis"), 2.0);
        // Changed in the document (not through the widgets): the next request follows.
        QVERIFY(doc()->setTermEnabled(kStability, false));
        r = dock()->designRequest();
        QVERIFY(!contains(r.terms, "stability"));
        QVERIFY(r.termParameters.empty());  // only the run's terms
        undo();
        QVERIFY(contains(dock()->designRequest().terms, "stability"));
    }

    void saveAndOpenRestoresTheDock() {
        dock()->spinBox(QStringLiteral("registration"))->setValue(0.37);
        const QString path = tmp_.filePath(QStringLiteral("terms.zoomorph"));
        QVERIFY(w_->saveProjectAs(path));
        QVERIFY(w_->newProject());
        // A new project: the defaults.
        QVERIFY(!dock()->termCheck(kStability)->isChecked());
        QVERIFY(dock()->termCheck(QStringLiteral("gash"))->isChecked());
        QCOMPARE(dock()->slider(kStability)->value(), 100);
        QCOMPARE(dock()->spinBox(QStringLiteral("registration"))->value(), 1.0);
        QCOMPARE(tolerance()->value(), 0.01);
        QCOMPARE(axis()->currentIndex(), 1);
        const QString errorBefore = w_->lastError();
        QVERIFY(w_->openProject(path));
        QCOMPARE(w_->lastError(), errorBefore);  // no complaint
        QCOMPARE(stack()->count(), 0);
        QVERIFY(dock()->termCheck(kStability)->isChecked());
        QVERIFY(!dock()->termCheck(QStringLiteral("gash"))->isChecked());
        QVERIFY(dock()->termCheck(QStringLiteral("registration"))->isChecked());
        QCOMPARE(dock()->slider(kStability)->value(), 230);
        QCOMPARE(dock()->spinBox(kStability)->value(), 2.3);
        QCOMPARE(dock()->spinBox(QStringLiteral("registration"))->value(), 0.37);
        QCOMPARE(doc()->weight(QStringLiteral("registration")), 0.37);
        QCOMPARE(tolerance()->value(), 0.025);
        QCOMPARE(axis()->currentIndex(), 2);
        QVERIFY(!dock()->unavailableTermsLabel()->isVisibleTo(dock()));
        // Undo after opening has nothing to undo.
        undo();
        QCOMPARE(tolerance()->value(), 0.025);
    }

    void unknownTermIsNamedAndKept() {
        const QString path = tmp_.filePath(QStringLiteral("unicorn.zoomorph"));
        writeFile(path, R"({"format": "zoomorph-project", "version": 1, "shapes": [],
            "design": {"weights": {"unicorn": 3.5},
                       "terms": {"unicorn": {"enabled": true, "parameters": {"horn-length": 0.5}},
                                 "stability": {"enabled": true}}}})");
        QVERIFY(w_->openProject(path));
        const QString error = w_->lastError();
        QVERIFY2(error.contains(QFileInfo(path).absoluteFilePath() + QStringLiteral(": design.terms.unicorn: no loaded plugin "
                                                                                      "provides the energy term \"unicorn\"")),
                 qPrintable(error));
        QLabel* label = dock()->unavailableTermsLabel();
        QVERIFY(label->isVisibleTo(dock()));
        QVERIFY2(label->text().contains(QStringLiteral("unicorn")), qPrintable(label->text()));
        QVERIFY(!contains(dock()->designRequest().terms, "unicorn"));
        QVERIFY(dock()->termCheck(kStability)->isChecked());
        // Saved again (after an edit): the unicorn's settings are still in the file.
        dock()->termCheck(QStringLiteral("gash"))->click();
        const QString again = tmp_.filePath(QStringLiteral("unicorn-again.zoomorph"));
        QVERIFY(w_->saveProjectAs(again));
        const QJsonObject design = readDesign(again);
        const QJsonObject unicorn = design.value(QStringLiteral("terms")).toObject().value(QStringLiteral("unicorn")).toObject();
        QCOMPARE(unicorn.value(QStringLiteral("enabled")), QJsonValue(true));
        QCOMPARE(unicorn.value(QStringLiteral("parameters")).toObject().value(QStringLiteral("horn-length")).toDouble(), 0.5);
        QCOMPARE(design.value(QStringLiteral("weights")).toObject().value(QStringLiteral("unicorn")).toDouble(), 3.5);
        QCOMPARE(design.value(QStringLiteral("terms")).toObject().value(QStringLiteral("gash")).toObject().value(QStringLiteral("enabled")),
                 QJsonValue(false));
        // A project without it: the note goes away.
        QVERIFY(w_->newProject());
        QVERIFY(!label->isVisibleTo(dock()));
    }

    void damagedTermSettingsAreReportedTheRestOpens() {
        const QString path = tmp_.filePath(QStringLiteral("damaged.zoomorph"));
        writeFile(path, R"({"format": "zoomorph-project", "version": 1,
            "shapes": [{"id": "s1", "source": {"library": "mug"}, "name": "my mug", "role": "base", "up": "+y"}],
            "base": "s1",
            "design": {"weights": {"gash": -2, "registration": 2.5},
                       "terms": {"stability": {"enabled": "yes", "parameters": {"contact-tolerance": 5, "up-axis": 0}},
                                 "attachment": {"enabled": false}}}})");
        QVERIFY(w_->openProject(path));
        const QString error = w_->lastError();
        const QString file = QFileInfo(path).absoluteFilePath();
        for (const QString& e : {QStringLiteral(": design.weights.gash: a weight must lie between 0 and 10, not -2"),
                                 QStringLiteral(": design.terms.stability.enabled: expected true or false"),
                                 QStringLiteral(": design.terms.stability.parameters.contact-tolerance: 5 is out of range")})
            QVERIFY2(error.contains(file + e), qPrintable(error));
        // The rest of the project, and the good settings beside the bad ones.
        QVERIFY(doc()->base());
        QCOMPARE(doc()->base()->name, std::string("my mug"));
        QCOMPARE(dock()->spinBox(QStringLiteral("registration"))->value(), 2.5);
        QVERIFY(!dock()->termCheck(QStringLiteral("attachment"))->isChecked());
        QCOMPARE(axis()->currentIndex(), 0);
        // The damaged ones at their defaults.
        QCOMPARE(dock()->spinBox(QStringLiteral("gash"))->value(), 1.0);
        QVERIFY(!dock()->termCheck(kStability)->isChecked());
        QCOMPARE(tolerance()->value(), 0.01);
        QCOMPARE(doc()->termParameter(kStability, kTolerance), 0.01);
    }

    void cleanupTestCase() {
        if (w_) stack()->setClean();
        w_.reset();
    }
};

ZM_STUDIO_TEST_MAIN(TestStudioTerms, "test_studio_terms")

#include "test_studio_terms.moc"
