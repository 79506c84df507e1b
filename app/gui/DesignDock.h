#pragma once
// The Design dock: the energy weights of Eq. (2) as sliders (undoable, a drag is one
// step), "Evaluate energy" for the current base and animal on a worker thread with
// progress and cancel, and the per-term result. When only the weights change after an
// evaluation, the weighted total is recomputed at once from the cached term values.
// "Run design" runs the whole pipeline (search, refinement, full deformation, merge) on a
// worker (doc::DesignJob) with progress and cancel; its result becomes one undoable
// "Design base + animal" step of the document.
#include "document/DesignJob.h"
#include "document/EnergyJob.h"

#include <QDockWidget>
#include <QMap>

#include <memory>
#include <optional>

class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSlider;
class QSpinBox;
class QTableWidget;

namespace zm::doc {
class ProjectDocument;
}

namespace zm::gui {

class DesignDock : public QDockWidget {
    Q_OBJECT
public:
    DesignDock(doc::ProjectDocument* document, std::shared_ptr<doc::PluginService> plugins, QWidget* parent = nullptr);

    QSlider* slider(const QString& term) const { return sliders_.value(term); }
    QDoubleSpinBox* spinBox(const QString& term) const { return spins_.value(term); }
    QPushButton* evaluateButton() const { return evaluate_; }
    QPushButton* cancelButton() const { return cancel_; }
    QTableWidget* resultsTable() const { return results_; }
    doc::EnergyJob* job() const { return job_; }
    doc::DesignJob* designJob() const { return designJob_; }
    QPushButton* runDesignButton() const { return runDesign_; }
    QPushButton* cancelDesignButton() const { return cancelDesign_; }
    QSpinBox* generationsBox() const { return generations_; }
    QSpinBox* seedBox() const { return seed_; }
    QLabel* designStatus() const { return designStatus_; }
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
    bool isBusy() const { return job_->isRunning() || designJob_->isRunning(); }

    static constexpr int kSliderSteps = 100;  ///< slider units per weight unit

signals:
    void evaluationStarted();
    void evaluationFinished(const zm::doc::EnergyResult& result);
    void designStarted();
    /// Progress of the running design (percent, stage) and its energy history so far.
    void designProgress(int percent, const QString& stage, const std::vector<double>& history);
    void designFinished(const zm::doc::DesignJobResult& result);
    /// Something the window should show the user (failure): title, text.
    void problem(const QString& title, const QString& text);

private:
    void onWeightChanged(const QString& term, double value);
    void onFinished(const doc::EnergyResult& result);
    void onDesignFinished(const doc::DesignJobResult& result);
    void showDesignResult();
    void showResult();
    void updateAvailability();

    doc::ProjectDocument* doc_;
    doc::EnergyJob* job_;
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
    std::optional<doc::EnergyResult> last_;
    QString evaluatedPair_;
};

}  // namespace zm::gui
