#pragma once
// The Design dock: the energy terms a design uses (check boxes), their weights of Eq. (2)
// as sliders (a drag is one undo step) and their parameters (TermParameterPanel) — all of
// them the project document's term settings, edited through undoable document commands and
// saved in the project file; settings of terms no loaded plugin provides are named as not
// available —, "Evaluate energy" for the current base and animal on a worker thread with
// progress and cancel, and the per-term result. When only the weights change after an
// evaluation, the weighted total is recomputed at once from the cached term values.
// The run settings — proxy faces, generations, seed, placements compete, the automatic
// removals and the base segments to remove — are the document's too (RunSettings.h): each
// change is an undoable command, the controls follow undo, redo and opening a project, and
// the evaluation and the design read them from the document. One edit of a spin box
// (arrows, wheel) is one undo step (EditMerge.h).
// "Run design" runs the whole pipeline (search, refinement, full deformation, merge) on a
// worker (doc::DesignJob) with progress and cancel; its result becomes one undoable
// "Design base + animal" step of the document.
//
// User control after a design (Section 8), from the result's DesignSession:
//  * moving a weight re-selects at once, from the cached search energies, the node the new
//    weights prefer ("correspondence: torso→back, E = …"); "Refine from this" runs the
//    refinement from that node and merges (a new undoable result);
//  * "Base stiffness (w_df^b)" runs base-shape control live (gradient descent on the base
//    scales, the animal following) and shows the deformed proxies in the view; "Merge
//    this shape" merges the controlled configuration into a new undoable result;
//  * removal toggles: base segments to remove and the automatic removals of Sec. 7.3 for
//    the next merge; the merge's decisions go to the Log;
//  * pose (Sec. 9, PosePanel): handles pinned by dragging them in the view, "Refine from
//    this pose" with the pins held;
//  * several animals (Fig. 19a, AnimalsPanel), designed one after the other;
//  * Pause / Resume (F8) of a running design: the worker waits at its next safe point
//    and continues from the same state; Cancel works while paused.
#include "document/DesignJob.h"
#include "document/EnergyJob.h"
#include "document/RunSettings.h"
#include "gui/EditMerge.h"

#include <QDockWidget>
#include <QMap>
#include <QStringList>

#include <memory>
#include <optional>

class QAction;
class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QListWidget;
class QLabel;
class QProgressBar;
class QPushButton;
class QSlider;
class QSpinBox;
class QTableWidget;
class QTimer;

namespace zm::doc {
class ProjectDocument;
class ShapeCatalog;
}

namespace zm::gui {

class AnimalsPanel;
class TermParameterPanel;
class PosePanel;

class DesignDock : public QDockWidget {
    Q_OBJECT
public:
    DesignDock(doc::ProjectDocument* document, std::shared_ptr<doc::PluginService> plugins, QWidget* parent = nullptr);

    QSlider* slider(const QString& term) const { return sliders_.value(term); }
    QDoubleSpinBox* spinBox(const QString& term) const { return spins_.value(term); }
    /// Whether a design uses the term (checked: it does; the default-on terms start checked).
    QCheckBox* termCheck(const QString& term) const { return enabled_.value(term); }
    /// The controls generated from the terms' parameter schemas.
    TermParameterPanel* termParameters() const { return termParameters_; }
    /// The enabled terms in term-list order, and the parameter values changed for them:
    /// what the next evaluation or design uses. Both are the document's (the check boxes
    /// and parameter controls only show and edit ProjectDocument's term settings).
    std::vector<std::string> selectedTerms() const;
    TermParameters selectedTermParameters() const;
    /// Term settings the project holds for terms no loaded plugin provides ("Not available: …").
    QLabel* unavailableTermsLabel() const { return unavailable_; }
    /// The request Run design starts: the document's base, animal, term settings (enabled
    /// terms, weights, parameters) and run settings (proxy faces, generations, seed,
    /// placements compete, removals of the base's segments); runDesign adds the pins and
    /// the further animals.
    doc::DesignJobRequest designRequest() const;
    /// The file a project shape was opened from (the messages of a run name it); empty for a
    /// default-library shape.
    QString sourceFileOf(const QString& shapeId) const;
    QPushButton* evaluateButton() const { return evaluate_; }
    QPushButton* cancelButton() const { return cancel_; }
    QTableWidget* resultsTable() const { return results_; }
    doc::EnergyJob* job() const { return job_; }
    doc::DesignJob* designJob() const { return designJob_; }
    QPushButton* runDesignButton() const { return runDesign_; }
    QPushButton* cancelDesignButton() const { return cancelDesign_; }
    QSpinBox* proxyFacesBox() const { return proxyFaces_; }
    QSpinBox* generationsBox() const { return generations_; }
    QSpinBox* seedBox() const { return seed_; }
    QCheckBox* placementsCompeteBox() const { return placementsCompete_; }
    QComboBox* limbAlignmentBox() const { return limbAlignment_; }
    QLabel* designStatus() const { return designStatus_; }
    QLabel* reselectLabel() const { return reselect_; }
    QPushButton* refineFromButton() const { return refineFrom_; }
    QSlider* baseStiffnessSlider() const { return baseStiffness_; }
    QLabel* controlStatus() const { return controlStatus_; }
    QPushButton* mergeControlButton() const { return mergeControl_; }
    QCheckBox* automaticRemovalsBox() const { return automaticRemovals_; }
    /// The current base's segments; a checked one is in the document's segments to remove.
    QListWidget* removeSegmentsList() const { return removeSegments_; }
    QPushButton* pauseDesignButton() const { return pauseDesign_; }
    /// The window's actions for pause/resume (F8), pose mode (Ctrl+Shift+H) and refine
    /// from the pose (Ctrl+Shift+O); MainWindow puts them in its menu and toolbar.
    QAction* pauseAction() const { return pauseAction_; }
    QAction* poseModeAction() const { return poseAction_; }
    QAction* refinePoseAction() const { return refinePoseAction_; }
    PosePanel* posePanel() const { return pose_; }
    AnimalsPanel* animalsPanel() const { return animals_; }
    void setCatalog(doc::ShapeCatalog* catalog);
    /// The search node the current weights select from the result's cached search (-1:
    /// no session or no feasible node).
    int selectedNode() const { return selectedNode_; }
    /// The last base-control outcome (null before the first update of this result).
    const doc::DesignSession::ControlOutcome* controlOutcome() const { return control_ ? &*control_ : nullptr; }
    /// Re-runs the refinement from the selected node and merges; false when impossible.
    bool refineFromSelection();
    /// Base-shape control for w_df^b = value (also moves the slider); false without a session.
    bool setBaseStiffness(double value);
    /// Merges the controlled configuration; false when there is none.
    bool mergeControlled();
    /// The last successful evaluation, if any.
    const std::optional<doc::EnergyResult>& lastResult() const { return last_; }

    /// Starts "Evaluate energy"; false (with a message in the dock and the log) when the
    /// base or animal is missing or a job runs.
    bool evaluate();
    /// Cancels whatever runs (evaluation and design).
    void cancel();
    /// Starts "Run design"; false (with a message) when the base or animal is missing or
    /// a design runs.
    bool runDesign();
    void cancelDesign();
    /// Pauses a running design at its next safe point / resumes it; false when impossible.
    bool pauseDesign();
    bool resumeDesign();
    bool togglePause();
    /// Refines the result's configuration with the pinned handles held and merges; false
    /// without a session or without pins.
    bool refineFromPose();
    bool isBusy() const { return job_->isRunning() || designJob_->isRunning(); }

    static constexpr int kSliderSteps = 100;  ///< slider units per weight unit

signals:
    void evaluationStarted();
    void evaluationFinished(const zm::doc::EnergyResult& result);
    void designStarted();
    /// Progress of the running design (percent, stage) and its energy history so far.
    void designProgress(int percent, const QString& stage, const std::vector<double>& history);
    void designFinished(const zm::doc::DesignJobResult& result);
    /// The base-control preview to show in the view (null: show the document's result again).
    void controlPreviewChanged(const zm::TriangleMesh* mesh);
    /// Pose mode switched (the window shows or hides the draggable handles).
    void poseModeChanged(bool on);
    /// Something the window should show the user (failure): title, text.
    void problem(const QString& title, const QString& text);

private:
    void onWeightChanged(const QString& term, double value);
    void onTermEnabledChanged(const QString& term, bool enabled);
    void updateUnavailableTerms();
    void onFinished(const doc::EnergyResult& result);
    void onDesignFinished(const doc::DesignJobResult& result);
    void showDesignResult();
    void showResult();
    void updateAvailability();
    void updateReselection();
    void resetControl();
    void updateRemovalList();
    /// Shows the document's run setting in its control (without echoing it back).
    void showRunSetting(doc::RunSetting setting);
    void showRunSettings();
    /// A spin box of a run setting: changes go to the document through `set` (one undo step per edit).
    void connectRunSpin(QSpinBox* spin, doc::RunSetting setting, bool (doc::ProjectDocument::*set)(int, bool));
    void applyRemovalOptions(doc::DesignJobRequest& request) const;
    bool startSessionJob(doc::DesignJobRequest request, const QString& what);
    /// Adds the document's pins and further animals, then starts the job and shows it.
    bool startJob(doc::DesignJobRequest request, const QString& what);
    void updateRunActions();
    doc::DesignSession* session() const;
    EnergyWeights currentWeights() const;

    doc::ProjectDocument* doc_;
    doc::EnergyJob* job_;
    QMap<QString, QCheckBox*> enabled_;
    QStringList termOrder_;     ///< term ids in term-list order
    QString baseRegulariser_;   ///< the term base-shape control weighs (EnergyTerm::isBaseRegulariser)
    TermParameterPanel* termParameters_ = nullptr;
    QLabel* unavailable_ = nullptr;
    QMap<QString, QSlider*> sliders_;
    QMap<QString, QDoubleSpinBox*> spins_;
    QMap<QString, bool> dragging_;
    QPushButton* evaluate_;
    QPushButton* cancel_;
    QProgressBar* progress_;
    QLabel* status_;
    QTableWidget* results_;
    QSpinBox* proxyFaces_;
    doc::DesignJob* designJob_;
    QPushButton* runDesign_;
    QPushButton* cancelDesign_;
    QProgressBar* designProgress_;
    QLabel* designStatus_;
    QSpinBox* generations_;
    QSpinBox* seed_;
    QCheckBox* placementsCompete_;
    QComboBox* limbAlignment_;
    std::optional<doc::EnergyResult> last_;
    std::shared_ptr<doc::PluginService> plugins_;
    QLabel* reselect_;
    QPushButton* refineFrom_;
    int selectedNode_ = -1;
    QSlider* baseStiffness_;
    QLabel* controlStatus_;
    QPushButton* mergeControl_;
    std::optional<doc::DesignSession::ControlOutcome> control_;
    QCheckBox* automaticRemovals_;
    QListWidget* removeSegments_;
    QString evaluatedPair_;
    QPushButton* pauseDesign_;
    QAction* pauseAction_;
    QAction* poseAction_;
    QAction* refinePoseAction_;
    PosePanel* pose_;
    AnimalsPanel* animals_;
    int lastPercent_ = 0;
    QTimer* pauseWatch_ = nullptr;
    EditMerge edits_;  ///< spin-box edits as one undo step (weights, run settings)
};

}  // namespace zm::gui
