#include "gui/DesignDock.h"

#include "gui/AnimalsPanel.h"
#include "gui/PosePanel.h"
#include "gui/TermParameterPanel.h"

#include "document/DesignTerms.h"
#include "document/Log.h"
#include "document/ProjectDocument.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSet>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>

#include "pluginhost/PluginHost.h"

#include <algorithm>
#include <chrono>
#include <mutex>
#include <thread>
#include <cmath>

namespace zm::gui {

namespace {
QString number(double v) {
    if (std::isinf(v)) return QStringLiteral("∞");
    if (std::isnan(v)) return QStringLiteral("—");
    return QString::number(v, 'g', 5);
}
}  // namespace

DesignDock::DesignDock(doc::ProjectDocument* document, std::shared_ptr<doc::PluginService> plugins, QWidget* parent)
    : QDockWidget(tr("Design"), parent),
      doc_(document),
      job_(new doc::EnergyJob(plugins, this)),
      designJob_(new doc::DesignJob(plugins, this)),
      plugins_(plugins),
      edits_(document->undoStack()) {
    setObjectName(QStringLiteral("designDock"));
    auto* scroll = new QScrollArea(this);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    auto* w = new QWidget(scroll);
    auto* v = new QVBoxLayout(w);

    // ---- weights: one row per energy term the plugins provide (their manifests' labels and
    // descriptions); the check box says whether a design uses the term (the default-on terms
    // start checked), so a third-party term such as the example "stability" can be chosen.
    auto* weights = new QGroupBox(tr("Energy weights w (Eq. 2)"), w);
    auto* grid = new QGridLayout(weights);
    int row = 0;
    const QList<doc::DesignTerm> terms = plugins ? doc::designTermsOf(plugins->host()) : doc::designTerms();
    for (const doc::DesignTerm& t : terms) {
        auto* use = new QCheckBox(weights);
        use->setObjectName(QStringLiteral("termEnabled_") + t.id);
        use->setToolTip(t.defaultOn ? tr("Use %1 in the design (on by default)").arg(t.label)
                                    : tr("Use %1 in the design (off by default)").arg(t.label));
        enabled_.insert(t.id, use);
        termOrder_ << t.id;
        if (t.baseRegulariser && baseRegulariser_.isEmpty()) baseRegulariser_ = t.id;
        auto* label = new QLabel(t.label, weights);
        label->setToolTip(t.description);
        auto* slider = new QSlider(Qt::Horizontal, weights);
        slider->setObjectName(QStringLiteral("weightSlider_") + t.id);
        slider->setRange(0, static_cast<int>(doc::kMaxWeight * kSliderSteps));
        slider->setPageStep(kSliderSteps / 2);
        slider->setToolTip(t.description);
        auto* spin = new QDoubleSpinBox(weights);
        spin->setObjectName(QStringLiteral("weightSpin_") + t.id);
        spin->setRange(0, doc::kMaxWeight);
        spin->setDecimals(2);
        spin->setSingleStep(0.1);
        spin->setKeyboardTracking(false);
        grid->addWidget(use, row, 0);
        grid->addWidget(label, row, 1);
        grid->addWidget(slider, row, 2);
        grid->addWidget(spin, row, 3);
        ++row;
        sliders_.insert(t.id, slider);
        spins_.insert(t.id, spin);
        const QString id = t.id;
        connect(slider, &QSlider::sliderPressed, this, [this, id] { dragging_[id] = false; });
        connect(slider, &QSlider::sliderReleased, this, [this, id] { dragging_.remove(id); });
        connect(slider, &QSlider::valueChanged, this, [this, id](int value) {
            // While dragging, every step after the first folds into one undo command.
            const bool merge = dragging_.contains(id) && dragging_.value(id);
            if (dragging_.contains(id)) dragging_[id] = true;
            doc_->setWeight(id, value / double(kSliderSteps), merge);
        });
        edits_.track(spin);
        connect(spin, &QDoubleSpinBox::valueChanged, this, [this, id, spin](double value) {
            const bool merge = edits_.continues(spin);  // arrows held, wheel: one undo step
            doc_->setWeight(id, value, merge);
            edits_.changed(spin);
        });
        // The check box shows the document's state; a click is an undoable document step.
        connect(use, &QCheckBox::toggled, this, [this, id](bool on) {
            if (!doc_->setTermEnabled(id, on)) onTermEnabledChanged(id, doc_->termEnabled(id));
        });
    }
    // Settings the project holds for terms no loaded plugin provides: kept and saved again,
    // not used; said here so that the designer knows why a term is missing.
    unavailable_ = new QLabel(weights);
    unavailable_->setObjectName(QStringLiteral("unavailableTerms"));
    unavailable_->setWordWrap(true);
    unavailable_->setVisible(false);
    grid->addWidget(unavailable_, row, 0, 1, 4);
    v->addWidget(weights);

    // ---- the terms' parameters, generated from the schemas they declare (hidden until asked for)
    termParameters_ = new TermParameterPanel(doc_, terms, w);
    if (!termParameters_->isEmpty()) {
        auto* box = new QGroupBox(tr("Term parameters"), w);
        box->setObjectName(QStringLiteral("termParametersBox"));
        box->setCheckable(true);
        box->setChecked(false);
        box->setToolTip(tr("The parameters each energy term declares; a changed value applies to the next evaluation or design"));
        auto* bl = new QVBoxLayout(box);
        bl->addWidget(termParameters_);
        termParameters_->setVisible(false);
        connect(box, &QGroupBox::toggled, termParameters_, &QWidget::setVisible);
        v->addWidget(box);
    }

    // ---- evaluation
    auto* eval = new QGroupBox(tr("Evaluate"), w);
    auto* ev = new QVBoxLayout(eval);
    auto* form = new QFormLayout;
    proxyFaces_ = new QSpinBox(eval);
    proxyFaces_->setObjectName(QStringLiteral("proxyFaces"));
    proxyFaces_->setRange(doc::RunSettings::kMinProxyFaces, doc::RunSettings::kMaxProxyFaces);
    proxyFaces_->setSingleStep(500);
    proxyFaces_->setKeyboardTracking(false);
    proxyFaces_->setToolTip(tr("Faces of the decimated proxies the energy is computed on (both shapes)"));
    form->addRow(tr("Proxy faces:"), proxyFaces_);
    ev->addLayout(form);
    auto* buttons = new QHBoxLayout;
    evaluate_ = new QPushButton(QIcon(QStringLiteral(":/icons/evaluate.svg")), tr("Evaluate energy"), eval);
    evaluate_->setObjectName(QStringLiteral("evaluateButton"));
    evaluate_->setToolTip(tr("Compute every energy term for the animal at rest on the base (Ctrl+E)"));
    cancel_ = new QPushButton(QIcon(QStringLiteral(":/icons/cancel.svg")), tr("Cancel"), eval);
    cancel_->setObjectName(QStringLiteral("cancelButton"));
    cancel_->setEnabled(false);
    buttons->addWidget(evaluate_);
    buttons->addWidget(cancel_);
    ev->addLayout(buttons);
    progress_ = new QProgressBar(eval);
    progress_->setObjectName(QStringLiteral("evaluateProgress"));
    progress_->setRange(0, 100);
    progress_->setValue(0);
    progress_->setTextVisible(true);
    ev->addWidget(progress_);
    status_ = new QLabel(eval);
    status_->setObjectName(QStringLiteral("designStatus"));
    status_->setWordWrap(true);
    ev->addWidget(status_);
    results_ = new QTableWidget(0, 4, eval);
    results_->setObjectName(QStringLiteral("resultsTable"));
    results_->setHorizontalHeaderLabels({tr("Term"), tr("E_t"), tr("w"), tr("w · E_t")});
    results_->verticalHeader()->hide();
    results_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    results_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    results_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    results_->setMinimumHeight(190);
    ev->addWidget(results_);
    v->addWidget(eval);

    // ---- the whole design
    auto* run = new QGroupBox(tr("Design (search, refine, merge)"), w);
    auto* rv = new QVBoxLayout(run);
    auto* runForm = new QFormLayout;
    generations_ = new QSpinBox(run);
    generations_->setObjectName(QStringLiteral("designGenerations"));
    generations_->setRange(0, doc::RunSettings::kMaxGenerations);
    generations_->setKeyboardTracking(false);
    generations_->setToolTip(tr("CMA-ES refinement generations at most (it also stops when the energy stalls)"));
    runForm->addRow(tr("Generations:"), generations_);
    seed_ = new QSpinBox(run);
    seed_->setObjectName(QStringLiteral("designSeed"));
    seed_->setRange(0, doc::RunSettings::kMaxSeed);
    seed_->setKeyboardTracking(false);
    seed_->setToolTip(tr("Random seed of the refinement: the same seed gives the same design"));
    runForm->addRow(tr("Seed:"), seed_);
    limbAlignment_ = new QComboBox(run);
    limbAlignment_->setObjectName(QStringLiteral("limbAlignment"));
    limbAlignment_->addItem(tr("Best of both"), QStringLiteral("best"));
    limbAlignment_->addItem(tr("Fitted to the parts"), QStringLiteral("on"));
    limbAlignment_->addItem(tr("Moved and scaled only"), QStringLiteral("off"));
    limbAlignment_->setToolTip(tr("How the search aligns an animal's limbs with the base's parts (Sec. 7.1, "
                                  "zoomorph --limb-alignment): fitted, a limb is laid along a long part (a tentacle "
                                  "down a chair leg) or wrapped round a stout one (round a mug's body); moved and "
                                  "scaled only, it keeps its shape. Best of both searches both ways and keeps the "
                                  "lower energy"));
    runForm->addRow(tr("Limbs:"), limbAlignment_);
    rv->addLayout(runForm);
    placementsCompete_ = new QCheckBox(tr("Let placements without a correspondence compete"), run);
    placementsCompete_->setObjectName(QStringLiteral("placementsCompete"));
    placementsCompete_->setToolTip(tr("Off: the search picks the best correspondence and uses the rest poses and rigid "
                                      "placements only when no correspondence is feasible (Sec. 7.1). On: they compete on "
                                      "energy alone, which often leaves the animal beside or inside the base"));
    rv->addWidget(placementsCompete_);
    auto* runButtons = new QHBoxLayout;
    runDesign_ = new QPushButton(QIcon(QStringLiteral(":/icons/design.svg")), tr("Run design"), run);
    runDesign_->setObjectName(QStringLiteral("runDesignButton"));
    runDesign_->setToolTip(tr("Search a placement, refine it and merge the animal into the base (Ctrl+R)"));
    cancelDesign_ = new QPushButton(QIcon(QStringLiteral(":/icons/cancel.svg")), tr("Cancel"), run);
    cancelDesign_->setObjectName(QStringLiteral("cancelDesignButton"));
    cancelDesign_->setEnabled(false);
    pauseDesign_ = new QPushButton(QIcon(QStringLiteral(":/icons/pause.svg")), tr("Pause"), run);
    pauseDesign_->setObjectName(QStringLiteral("pauseDesignButton"));
    pauseDesign_->setToolTip(tr("Pause the running design after the current batch, or resume it from there (F8)"));
    pauseDesign_->setEnabled(false);
    runButtons->addWidget(runDesign_);
    runButtons->addWidget(pauseDesign_);
    runButtons->addWidget(cancelDesign_);
    rv->addLayout(runButtons);
    designProgress_ = new QProgressBar(run);
    designProgress_->setObjectName(QStringLiteral("designProgress"));
    designProgress_->setRange(0, 100);
    designProgress_->setValue(0);
    rv->addWidget(designProgress_);
    designStatus_ = new QLabel(run);
    designStatus_->setObjectName(QStringLiteral("designRunStatus"));
    designStatus_->setWordWrap(true);
    rv->addWidget(designStatus_);
    v->insertWidget(1, run);  // right below the weights: the main action

    // ---- Section 8: re-selection from the cached search
    auto* reselect = new QGroupBox(tr("Re-selection from the cached search (Sec. 8)"), w);
    reselect->setObjectName(QStringLiteral("reselectGroup"));
    auto* rsv = new QVBoxLayout(reselect);
    reselect_ = new QLabel(reselect);
    reselect_->setObjectName(QStringLiteral("reselectLabel"));
    reselect_->setWordWrap(true);
    reselect_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    rsv->addWidget(reselect_);
    refineFrom_ = new QPushButton(QIcon(QStringLiteral(":/icons/design.svg")), tr("Refine from this"), reselect);
    refineFrom_->setObjectName(QStringLiteral("refineFromButton"));
    refineFrom_->setToolTip(tr("Refine the selected correspondence with the current weights and merge it (Ctrl+Shift+F)"));
    refineFrom_->setEnabled(false);
    rsv->addWidget(refineFrom_);
    v->insertWidget(2, reselect);

    // ---- Section 8: base-shape control
    auto* control = new QGroupBox(tr("Base-shape control (Sec. 8)"), w);
    control->setObjectName(QStringLiteral("baseControlGroup"));
    auto* cv = new QVBoxLayout(control);
    auto* crow = new QHBoxLayout;
    auto* clabel = new QLabel(tr("Base stiffness (w_df^b)"), control);
    const QString stiffnessTip = tr("After a design: how strongly the base keeps its proportions. Moving it re-fits only "
                                    "the base's part scales, the animal following, and shows the result live");
    clabel->setToolTip(stiffnessTip);
    baseStiffness_ = new QSlider(Qt::Horizontal, control);
    baseStiffness_->setObjectName(QStringLiteral("baseStiffnessSlider"));
    baseStiffness_->setRange(0, static_cast<int>(doc::kMaxWeight * kSliderSteps));
    baseStiffness_->setPageStep(kSliderSteps / 2);
    baseStiffness_->setToolTip(stiffnessTip);
    baseStiffness_->setEnabled(false);
    crow->addWidget(clabel);
    crow->addWidget(baseStiffness_, 1);
    cv->addLayout(crow);
    controlStatus_ = new QLabel(control);
    controlStatus_->setObjectName(QStringLiteral("controlStatus"));
    controlStatus_->setWordWrap(true);
    cv->addWidget(controlStatus_);
    mergeControl_ = new QPushButton(QIcon(QStringLiteral(":/icons/design.svg")), tr("Merge this shape"), control);
    mergeControl_->setObjectName(QStringLiteral("mergeControlButton"));
    mergeControl_->setToolTip(tr("Merge the animal into the controlled base shape as a new result (Ctrl+Shift+M)"));
    mergeControl_->setEnabled(false);
    cv->addWidget(mergeControl_);
    v->insertWidget(3, control);

    // ---- Section 7.3: removals for the next merge
    auto* removals = new QGroupBox(tr("Base segment removals (Sec. 7.3)"), w);
    removals->setObjectName(QStringLiteral("removalsGroup"));
    auto* rmv = new QVBoxLayout(removals);
    automaticRemovals_ = new QCheckBox(tr("Remove covered base segments automatically"), removals);
    automaticRemovals_->setObjectName(QStringLiteral("automaticRemovals"));
    automaticRemovals_->setToolTip(tr("Remove a base segment when the animal segment on it covers it, no gash is revealed and "
                                      "its neighbours are overlapped; every decision is written to the Log"));
    rmv->addWidget(automaticRemovals_);
    rmv->addWidget(new QLabel(tr("Always remove these base segments:"), removals));
    removeSegments_ = new QListWidget(removals);
    removeSegments_->setObjectName(QStringLiteral("removeSegmentsList"));
    removeSegments_->setMaximumHeight(120);
    removeSegments_->setToolTip(tr("Checked segments of the base are cut away by the next merge"));
    rmv->addWidget(removeSegments_);
    v->insertWidget(4, removals);

    // ---- window actions the dock's buttons share (MainWindow puts them in menu and toolbar)
    pauseAction_ = new QAction(QIcon(QStringLiteral(":/icons/pause.svg")), tr("&Pause Design"), this);
    pauseAction_->setObjectName(QStringLiteral("actionPauseDesign"));
    pauseAction_->setShortcut(QKeySequence(tr("F8")));
    pauseAction_->setStatusTip(tr("Pause the running search or refinement; press again to resume from the same state"));
    pauseAction_->setEnabled(false);
    poseAction_ = new QAction(QIcon(QStringLiteral(":/icons/skeleton.svg")), tr("Pose &Handles"), this);
    poseAction_->setObjectName(QStringLiteral("actionPoseMode"));
    poseAction_->setShortcut(QKeySequence(tr("Ctrl+Shift+H")));
    poseAction_->setCheckable(true);
    poseAction_->setStatusTip(tr("Show the animal's handles over the result; drag one to pin it in the view plane"));
    refinePoseAction_ = new QAction(QIcon(QStringLiteral(":/icons/design.svg")), tr("Refine from This &Pose"), this);
    refinePoseAction_->setObjectName(QStringLiteral("actionRefineFromPose"));
    refinePoseAction_->setShortcut(QKeySequence(tr("Ctrl+Shift+O")));
    refinePoseAction_->setStatusTip(tr("Refine the result with the pinned handles held where you dropped them, and merge"));
    refinePoseAction_->setEnabled(false);
    pose_ = new PosePanel(doc_, poseAction_, refinePoseAction_, w);
    v->insertWidget(3, pose_);
    animals_ = new AnimalsPanel(doc_, w);
    v->insertWidget(2, animals_);
    v->addStretch(1);
    scroll->setWidget(w);
    setWidget(scroll);

    connect(evaluate_, &QPushButton::clicked, this, &DesignDock::evaluate);
    connect(cancel_, &QPushButton::clicked, this, &DesignDock::cancel);
    connect(job_, &doc::EnergyJob::progress, this, [this](int percent, const QString& stage) {
        progress_->setValue(percent);
        if (!stage.isEmpty()) status_->setText(stage);
    });
    connect(job_, &doc::EnergyJob::finished, this, &DesignDock::onFinished);
    connect(runDesign_, &QPushButton::clicked, this, &DesignDock::runDesign);
    connect(cancelDesign_, &QPushButton::clicked, this, &DesignDock::cancelDesign);
    connect(pauseDesign_, &QPushButton::clicked, this, &DesignDock::togglePause);
    connect(pauseAction_, &QAction::triggered, this, &DesignDock::togglePause);
    connect(poseAction_, &QAction::toggled, this, &DesignDock::poseModeChanged);
    connect(refinePoseAction_, &QAction::triggered, this, &DesignDock::refineFromPose);
    connect(doc_, &doc::ProjectDocument::designSetupChanged, this, &DesignDock::updateRunActions);
    connect(doc_, &doc::ProjectDocument::resultChanged, this, &DesignDock::updateRunActions);
    connect(designJob_, &doc::DesignJob::pausedChanged, this, [this](bool paused) {
        pauseDesign_->setText(paused ? tr("Resume") : tr("Pause"));
        pauseAction_->setText(paused ? tr("&Resume Design") : tr("&Pause Design"));
        if (!designJob_->isRunning()) return;
        const QString text = paused ? tr("Paused — Resume (F8) continues from here; Cancel stops.") : tr("Resuming…");
        designStatus_->setText(text);
        doc::Log::info(paused ? tr("Design paused.") : tr("Design resumed."));
        emit designProgress(lastPercent_, paused ? tr("Paused") : text, designJob_->history());  // the plot stays
        if (paused) pauseWatch_->start();
    });
    // Progress reports are throttled: once the worker really waits, show its last state.
    pauseWatch_ = new QTimer(this);
    pauseWatch_->setInterval(100);
    connect(pauseWatch_, &QTimer::timeout, this, [this] {
        if (!designJob_->isPaused()) return pauseWatch_->stop();
        if (!designJob_->isWaiting()) return;
        pauseWatch_->stop();
        emit designProgress(lastPercent_, tr("Paused"), designJob_->history());
    });
    connect(designJob_, &doc::DesignJob::progress, this, [this](int percent, const QString& stage) {
        lastPercent_ = percent;
        const bool paused = designJob_->isPaused();  // the worker's last steps before it stops
        designProgress_->setValue(percent);
        if (!paused && !stage.isEmpty()) designStatus_->setText(stage);
        emit designProgress(percent, paused ? tr("Paused") : stage, designJob_->history());
    });
    connect(designJob_, &doc::DesignJob::finished, this, &DesignDock::onDesignFinished);
    connect(doc_, &doc::ProjectDocument::resultChanged, this, &DesignDock::showDesignResult);
    connect(doc_, &doc::ProjectDocument::resultChanged, this, [this] {
        resetControl();
        updateReselection();
    });
    connect(refineFrom_, &QPushButton::clicked, this, &DesignDock::refineFromSelection);
    connect(mergeControl_, &QPushButton::clicked, this, &DesignDock::mergeControlled);
    connect(baseStiffness_, &QSlider::valueChanged, this,
            [this](int value) { setBaseStiffness(value / double(kSliderSteps)); });
    connect(doc_, &doc::ProjectDocument::baseChanged, this, &DesignDock::updateRemovalList);
    connect(doc_, &doc::ProjectDocument::shapeEdited, this, [this](const QString& id) {
        if (id == doc_->baseId()) updateRemovalList();
    });
    connect(doc_, &doc::ProjectDocument::segmentationEdited, this, [this](const QString& id) {
        if (id == doc_->baseId()) updateRemovalList();
    });
    // The run settings: the controls edit the document and show what it holds (the
    // defaults are the engine's, as `zoomorph design`: RunSettings.h).
    connectRunSpin(proxyFaces_, doc::RunSetting::ProxyFaces, &doc::ProjectDocument::setProxyFaces);
    connectRunSpin(generations_, doc::RunSetting::Generations, &doc::ProjectDocument::setGenerations);
    connectRunSpin(seed_, doc::RunSetting::Seed, &doc::ProjectDocument::setSeed);
    connect(placementsCompete_, &QCheckBox::toggled, this, [this](bool on) {
        if (!doc_->setPlacementsCompete(on)) showRunSetting(doc::RunSetting::PlacementsCompete);
        edits_.changed(nullptr);
    });
    connect(limbAlignment_, &QComboBox::currentIndexChanged, this, [this](int index) {
        if (!doc_->setLimbAlignment(limbAlignment_->itemData(index).toString())) showRunSetting(doc::RunSetting::LimbAlignment);
        edits_.changed(nullptr);
    });
    connect(automaticRemovals_, &QCheckBox::toggled, this, [this](bool on) {
        if (!doc_->setAutomaticRemovals(on)) showRunSetting(doc::RunSetting::AutomaticRemovals);
        edits_.changed(nullptr);
    });
    connect(removeSegments_, &QListWidget::itemChanged, this, [this](QListWidgetItem* item) {
        const int id = item->data(Qt::UserRole).toInt();
        if (!doc_->setBaseSegmentRemoved(id, item->checkState() == Qt::Checked)) showRunSetting(doc::RunSetting::RemoveBaseSegments);
        edits_.changed(nullptr);
    });
    connect(doc_, &doc::ProjectDocument::runSettingChanged, this, &DesignDock::showRunSetting);
    connect(doc_, &doc::ProjectDocument::weightChanged, this, &DesignDock::onWeightChanged);
    connect(doc_, &doc::ProjectDocument::termEnabledChanged, this, &DesignDock::onTermEnabledChanged);
    connect(doc_, &doc::ProjectDocument::termParameterChanged, this, &DesignDock::updateUnavailableTerms);
    connect(doc_, &doc::ProjectDocument::baseChanged, this, &DesignDock::updateAvailability);
    connect(doc_, &doc::ProjectDocument::animalChanged, this, &DesignDock::updateAvailability);
    connect(doc_, &doc::ProjectDocument::contentsReset, this, [this] {
        last_.reset();
        results_->setRowCount(0);
        for (auto it = sliders_.cbegin(); it != sliders_.cend(); ++it) onWeightChanged(it.key(), doc_->weight(it.key()));
        for (const QString& id : termOrder_) onTermEnabledChanged(id, doc_->termEnabled(id));
        updateUnavailableTerms();
        updateRemovalList();
        resetControl();
        updateReselection();
    });
    for (auto it = sliders_.cbegin(); it != sliders_.cend(); ++it) onWeightChanged(it.key(), doc_->weight(it.key()));
    for (const QString& id : termOrder_) onTermEnabledChanged(id, doc_->termEnabled(id));
    updateUnavailableTerms();
    showRunSettings();
    updateAvailability();
    updateRemovalList();
    resetControl();
    updateReselection();
}

void DesignDock::connectRunSpin(QSpinBox* spin, doc::RunSetting setting, bool (doc::ProjectDocument::*set)(int, bool)) {
    edits_.track(spin);
    connect(spin, &QSpinBox::valueChanged, this, [this, spin, setting, set](int value) {
        const bool merge = edits_.continues(spin);
        if (!(doc_->*set)(value, merge)) showRunSetting(setting);
        edits_.changed(spin);
    });
}

void DesignDock::showRunSetting(doc::RunSetting setting) {
    const doc::RunSettings& r = doc_->runSettings();
    const auto show = [](auto* control, auto&& apply) {
        const QSignalBlocker b(control);
        apply(control);
    };
    switch (setting) {
        case doc::RunSetting::ProxyFaces: show(proxyFaces_, [&](QSpinBox* s) { s->setValue(r.proxyFaces); }); break;
        case doc::RunSetting::Generations: show(generations_, [&](QSpinBox* s) { s->setValue(r.generations); }); break;
        case doc::RunSetting::Seed: show(seed_, [&](QSpinBox* s) { s->setValue(r.seed); }); break;
        case doc::RunSetting::PlacementsCompete:
            show(placementsCompete_, [&](QCheckBox* c) { c->setChecked(r.placementsCompete); });
            break;
        case doc::RunSetting::LimbAlignment:
            show(limbAlignment_, [&](QComboBox* c) { c->setCurrentIndex(std::max(0, c->findData(r.limbAlignment))); });
            break;
        case doc::RunSetting::AutomaticRemovals:
            show(automaticRemovals_, [&](QCheckBox* c) { c->setChecked(r.automaticRemovals); });
            break;
        case doc::RunSetting::RemoveBaseSegments: {
            const QSignalBlocker b(removeSegments_);
            for (int i = 0; i < removeSegments_->count(); ++i) {
                QListWidgetItem* item = removeSegments_->item(i);
                item->setCheckState(r.removeBaseSegments.contains(item->data(Qt::UserRole).toInt()) ? Qt::Checked : Qt::Unchecked);
            }
            break;
        }
    }
}

void DesignDock::showRunSettings() {
    for (doc::RunSetting s : {doc::RunSetting::ProxyFaces, doc::RunSetting::Generations, doc::RunSetting::Seed,
                              doc::RunSetting::PlacementsCompete, doc::RunSetting::LimbAlignment,
                              doc::RunSetting::AutomaticRemovals, doc::RunSetting::RemoveBaseSegments})
        showRunSetting(s);
}

void DesignDock::onWeightChanged(const QString& term, double value) {
    if (QSlider* s = sliders_.value(term)) {
        const QSignalBlocker b(s);
        s->setValue(static_cast<int>(std::lround(value * kSliderSteps)));
    }
    if (QDoubleSpinBox* s = spins_.value(term)) {
        const QSignalBlocker b(s);
        s->setValue(value);
    }
    if (last_) showResult();  // re-weight the cached term values at once
    updateReselection();      // and re-select from the cached search
    if (!sliders_.contains(term)) updateUnavailableTerms();
}

void DesignDock::onTermEnabledChanged(const QString& term, bool enabled) {
    if (QCheckBox* c = enabled_.value(term)) {
        const QSignalBlocker b(c);
        c->setChecked(enabled);
    } else {
        updateUnavailableTerms();
    }
}

void DesignDock::updateUnavailableTerms() {
    QStringList missing;
    for (const QString& id : doc_->termIds())
        if (!termOrder_.contains(id)) missing << id;
    unavailable_->setVisible(!missing.isEmpty());
    unavailable_->setText(missing.isEmpty() ? QString()
                                            : tr("Not available: %1 — no loaded plugin provides it; its settings are "
                                                 "kept in the project but not used.")
                                                  .arg(missing.join(QStringLiteral(", "))));
}

doc::DesignSession* DesignDock::session() const {
    const doc::DesignResult* r = doc_->result();
    return r && r->session && r->session->problem && r->session->search ? r->session.get() : nullptr;
}

std::vector<std::string> DesignDock::selectedTerms() const {
    std::vector<std::string> ids;
    for (const QString& id : termOrder_)
        if (doc_->termEnabled(id)) ids.push_back(id.toStdString());
    return ids;
}

TermParameters DesignDock::selectedTermParameters() const { return doc_->runParameters(selectedTerms()); }

EnergyWeights DesignDock::currentWeights() const {
    EnergyWeights out;
    const QMap<QString, double> w = doc_->weights();
    for (auto it = w.cbegin(); it != w.cend(); ++it) out[it.key().toStdString()] = it.value();
    return out;
}

void DesignDock::updateReselection() {
    doc::DesignSession* s = session();
    selectedNode_ = -1;
    if (!s) {
        reselect_->setText(doc_->result()
                               ? tr("The cached search is not stored in project files: run the design again to re-select "
                                    "with new weights.")
                               : tr("After a design, moving a weight shows here which correspondence the new weights "
                                    "select, without searching again."));
        refineFrom_->setEnabled(false);
        return;
    }
    const EnergyWeights w = currentWeights();
    selectedNode_ = s->selectedNode(w);
    if (selectedNode_ < 0) {
        reselect_->setText(tr("No feasible node of the cached search under these weights."));
        refineFrom_->setEnabled(false);
        return;
    }
    const CorrespondenceNode& n = s->search->nodes[selectedNode_];
    QString text = tr("Node %1 of %2 — correspondence: %3, E = %4")
                       .arg(selectedNode_)
                       .arg(s->search->nodes.size())
                       .arg(s->correspondenceText(selectedNode_), number(n.total(w)));
    text += QLatin1Char(' ') + (selectedNode_ == s->startNode ? tr("(the node the current result was refined from)")
                                                             : tr("(differs from the current result's node %1)").arg(s->startNode));
    reselect_->setText(text);
    refineFrom_->setEnabled(!designJob_->isRunning());
}

void DesignDock::resetControl() {
    const bool had = control_.has_value();
    control_.reset();
    {
        const QSignalBlocker b(baseStiffness_);
        const double w = baseRegulariser_.isEmpty() ? doc::kDefaultWeight : doc_->weight(baseRegulariser_);
        baseStiffness_->setValue(static_cast<int>(std::lround(w * kSliderSteps)));
    }
    const bool available = session() != nullptr && !designJob_->isRunning();
    baseStiffness_->setEnabled(available);
    mergeControl_->setEnabled(false);
    controlStatus_->setText(available ? tr("Move the slider to re-fit the base's proportions live.")
                                      : tr("Available after a design (not after reopening a project)."));
    if (had) emit controlPreviewChanged(nullptr);
}

bool DesignDock::setBaseStiffness(double value) {
    doc::DesignSession* s = session();
    if (!s || designJob_->isRunning()) return false;
    {
        const QSignalBlocker b(baseStiffness_);
        baseStiffness_->setValue(static_cast<int>(std::lround(value * kSliderSteps)));
    }
    // Besides a design run (refused above), the plugins are held only briefly: the gash
    // curves of a new result, an energy evaluation. Wait for those (bounded) rather than
    // refuse a slider move made right after a design.
    std::unique_lock lock(plugins_->mutex(), std::try_to_lock);
    for (int waited = 0; !lock.owns_lock() && waited < 2000; waited += 5) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
        lock.try_lock();
    }
    if (!lock.owns_lock()) {
        controlStatus_->setText(tr("Busy: another computation uses the plugins; try again when it has finished."));
        return false;
    }
    try {
        control_ = s->control(plugins_->host(), value, currentWeights());
    } catch (const std::exception& e) {
        control_.reset();
        controlStatus_->setText(tr("Base-shape control failed: %1").arg(QString::fromUtf8(e.what())));
        doc::Log::error(controlStatus_->text());
        mergeControl_->setEnabled(false);
        return false;
    }
    double lo = 1, hi = 1;
    for (double x : control_->phi.baseScales) lo = std::min(lo, x), hi = std::max(hi, x);
    controlStatus_->setText(tr("w_df^b = %1: deformation energy %2 after %3 steps (%4 ms); base part scales %5 – %6.")
                                .arg(number(value), number(control_->energy.total))
                                .arg(control_->iterations)
                                .arg(control_->seconds * 1000, 0, 'f', 0)
                                .arg(lo, 0, 'f', 3)
                                .arg(hi, 0, 'f', 3));
    mergeControl_->setEnabled(true);
    emit controlPreviewChanged(&control_->preview);
    return true;
}

void DesignDock::updateRemovalList() {
    const QSignalBlocker block(removeSegments_);  // building the list is no edit
    const QList<int>& checked = doc_->runSettings().removeBaseSegments;
    removeSegments_->clear();
    const zm::Shape* base = doc_->base();
    if (!base) return;
    for (int id : base->segmentIds()) {
        const auto it = base->annotations.segments.find(id);
        const QString name = it != base->annotations.segments.end() && !it->second.name.empty()
                                 ? QString::fromStdString(it->second.name)
                                 : tr("segment %1").arg(id);
        auto* item = new QListWidgetItem(name, removeSegments_);
        item->setData(Qt::UserRole, id);
        item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
        item->setCheckState(checked.contains(id) ? Qt::Checked : Qt::Unchecked);
    }
}

void DesignDock::applyRemovalOptions(doc::DesignJobRequest& request) const {
    // The document's removals, of the segments the run's base has.
    request.automaticRemovals = doc_->runSettings().automaticRemovals;
    request.removeBaseSegments = doc_->baseSegmentRemovals(request.baseId);
}

bool DesignDock::startSessionJob(doc::DesignJobRequest request, const QString& what) {
    const doc::DesignResult* r = doc_->result();
    if (!r || !session() || designJob_->isRunning() || selectedTerms().empty()) return false;
    request.session = r->session;
    request.baseId = r->baseId;
    request.animalId = r->animalId;
    request.weights = currentWeights();
    request.terms = selectedTerms();
    request.termParameters = selectedTermParameters();
    request.generations = doc_->runSettings().generations;
    request.seed = static_cast<std::uint64_t>(doc_->runSettings().seed);
    return startJob(std::move(request), what);
}

bool DesignDock::startJob(doc::DesignJobRequest request, const QString& what) {
    applyRemovalOptions(request);
    const doc::DesignSetup& setup = doc_->designSetup();
    // The pins are positions in the frame of the current result: they hold for the same
    // base and animal only.
    const doc::DesignResult* r = doc_->result();
    if (!setup.pins.empty()) {
        if (r && r->baseId == request.baseId && r->animalId == request.animalId) request.pinnedHandles = setup.pins;
        else doc::Log::warning(tr("The pinned handles belong to another base or animal: this run ignores them."));
    }
    for (const QString& id : setup.moreAnimals) {
        const zm::Shape* s = doc_->shape(id);
        if (!s) {
            doc::Log::warning(tr("Further animal %1 is no longer in the project: skipped.").arg(id));
            continue;
        }
        if (id == request.animalId) continue;
        request.moreAnimals.push_back({*s, id, sourceFileOf(id)});
    }
    if (!designJob_->start(std::move(request))) return false;
    runDesign_->setEnabled(false);
    refineFrom_->setEnabled(false);
    mergeControl_->setEnabled(false);
    baseStiffness_->setEnabled(false);
    cancelDesign_->setEnabled(true);
    lastPercent_ = 0;
    designProgress_->setValue(0);
    designStatus_->setText(what);
    doc::Log::info(what);
    updateRunActions();
    emit designStarted();
    return true;
}

void DesignDock::updateRunActions() {
    const bool running = designJob_->isRunning();
    pauseDesign_->setEnabled(running);
    pauseAction_->setEnabled(running);
    if (!running) {
        pauseDesign_->setText(tr("Pause"));
        pauseAction_->setText(tr("&Pause Design"));
    }
    refinePoseAction_->setEnabled(!running && session() && !doc_->designSetup().pins.empty());
}

void DesignDock::setCatalog(doc::ShapeCatalog* catalog) { animals_->setCatalog(catalog); }

bool DesignDock::pauseDesign() { return designJob_->pause(); }

bool DesignDock::resumeDesign() { return designJob_->resume(); }

bool DesignDock::togglePause() { return designJob_->isPaused() ? resumeDesign() : pauseDesign(); }

bool DesignDock::refineFromPose() {
    const doc::DesignResult* r = doc_->result();
    if (!session() || doc_->designSetup().pins.empty()) return false;
    doc::DesignJobRequest request;
    request.fromPose = true;
    return startSessionJob(std::move(request), tr("Refining %1 + %2 from the pose (%n pinned handle(s))…", nullptr,
                                                  static_cast<int>(doc_->designSetup().pins.size()))
                                                   .arg(r->baseName, r->animalName));
}

bool DesignDock::refineFromSelection() {
    if (!session() || selectedNode_ < 0) return false;
    doc::DesignJobRequest request;
    request.startNode = selectedNode_;
    return startSessionJob(std::move(request), tr("Refining %1 + %2 from search node %3 (%4)…")
                                                   .arg(doc_->result()->baseName, doc_->result()->animalName)
                                                   .arg(selectedNode_)
                                                   .arg(session()->correspondenceText(selectedNode_)));
}

bool DesignDock::mergeControlled() {
    if (!session() || !control_) return false;
    doc::DesignJobRequest request;
    request.mergeOnly = control_->phi;
    return startSessionJob(std::move(request), tr("Merging %1 + %2 with the controlled base shape (w_df^b = %3)…")
                                                   .arg(doc_->result()->baseName, doc_->result()->animalName)
                                                   .arg(number(baseStiffness_->value() / double(kSliderSteps))));
}

void DesignDock::updateAvailability() {
    const bool ready = doc_->base() && doc_->animal();
    if (!designJob_->isRunning()) {
        runDesign_->setEnabled(ready);
        showDesignResult();
    }
    if (!job_->isRunning()) {
        evaluate_->setEnabled(ready);
        if (!ready) status_->setText(tr("Choose a base and an animal in the Library to evaluate the energy."));
        else if (!last_) status_->setText(tr("Ready: %1 and %2.")
                                               .arg(QString::fromStdString(doc_->base()->name),
                                                    QString::fromStdString(doc_->animal()->name)));
    }
}

bool DesignDock::evaluate() {
    if (job_->isRunning()) return false;
    if (!doc_->base() || !doc_->animal()) {
        status_->setText(tr("Choose a base and an animal first."));
        doc::Log::warning(tr("Evaluate energy: choose a base and an animal first."));
        return false;
    }
    if (selectedTerms().empty()) {  // an empty list would mean "the defaults" to the engine
        status_->setText(tr("Check at least one energy term."));
        return false;
    }
    doc::EnergyRequest request;
    request.base = *doc_->base();
    request.animal = *doc_->animal();
    const QMap<QString, double> w = doc_->weights();
    for (auto it = w.cbegin(); it != w.cend(); ++it) request.weights[it.key().toStdString()] = it.value();
    request.terms = selectedTerms();
    request.termParameters = selectedTermParameters();
    request.proxyFaces = doc_->runSettings().proxyFaces;
    evaluatedPair_ = tr("%1 + %2").arg(QString::fromStdString(doc_->base()->name), QString::fromStdString(doc_->animal()->name));
    if (!job_->start(std::move(request))) return false;
    evaluate_->setEnabled(false);
    cancel_->setEnabled(true);
    progress_->setValue(0);
    status_->setText(tr("Evaluating %1 + %2…")
                         .arg(QString::fromStdString(doc_->base()->name), QString::fromStdString(doc_->animal()->name)));
    doc::Log::info(status_->text());
    emit evaluationStarted();
    return true;
}

void DesignDock::cancel() {
    job_->cancel();
    designJob_->cancel();
}

bool DesignDock::runDesign() {
    if (designJob_->isRunning()) return false;
    if (!doc_->base() || !doc_->animal()) {
        designStatus_->setText(tr("Choose a base and an animal first."));
        doc::Log::warning(tr("Run design: choose a base and an animal first."));
        return false;
    }
    if (selectedTerms().empty()) {
        designStatus_->setText(tr("Check at least one energy term."));
        return false;
    }
    doc::DesignJobRequest request = designRequest();
    const int more = static_cast<int>(doc_->designSetup().moreAnimals.size());
    QString what = tr("Designing %1 + %2…").arg(QString::fromStdString(doc_->base()->name), QString::fromStdString(doc_->animal()->name));
    if (more > 0) what += QLatin1Char(' ') + tr("(and %n further animal(s))", nullptr, more);
    return startJob(std::move(request), what);
}

QString DesignDock::sourceFileOf(const QString& shapeId) const {
    const doc::ProjectShape* s = doc_->findShape(shapeId);
    return s && !s->source.isLibrary() ? s->source.path : QString();
}

doc::DesignJobRequest DesignDock::designRequest() const {
    doc::DesignJobRequest request;
    if (doc_->base()) request.base = *doc_->base();
    if (doc_->animal()) request.animal = *doc_->animal();
    request.baseId = doc_->baseId();
    request.animalId = doc_->animalId();
    request.animalSource = sourceFileOf(request.animalId);
    // The energy-term settings are the document's (what the project file stores).
    request.weights = currentWeights();
    request.terms = selectedTerms();
    request.termParameters = selectedTermParameters();
    // So are the run settings (RunSettings.h); runDesign adds the removals (applyRemovalOptions).
    const doc::RunSettings& run = doc_->runSettings();
    request.proxyFaces = run.proxyFaces;
    request.generations = run.generations;
    request.seed = static_cast<std::uint64_t>(run.seed);
    request.placementsCompete = run.placementsCompete;
    request.limbAlignment = run.limbAlignment == QLatin1String("on")    ? OptimizerOptions::LimbAlignment::On
                            : run.limbAlignment == QLatin1String("off") ? OptimizerOptions::LimbAlignment::Off
                                                                        : OptimizerOptions::LimbAlignment::Best;
    request.automaticRemovals = run.automaticRemovals;
    request.removeBaseSegments = doc_->baseSegmentRemovals(request.baseId);
    return request;
}

void DesignDock::cancelDesign() { designJob_->cancel(); }

void DesignDock::onDesignFinished(const doc::DesignJobResult& result) {
    cancelDesign_->setEnabled(false);
    updateRunActions();
    plugins_->retire(nullptr);  // sessions that died during the run, if the worker missed them
    runDesign_->setEnabled(doc_->base() && doc_->animal());
    for (const QString& p : result.pluginProblems) doc::Log::warning(tr("Plugin: %1").arg(p));
    switch (result.status) {
        case doc::DesignJobResult::Status::Cancelled:
            designProgress_->setValue(0);
            designStatus_->setText(tr("Design cancelled; nothing was changed."));
            doc::Log::info(tr("Design cancelled."));
            break;
        case doc::DesignJobResult::Status::Failed:
            designProgress_->setValue(0);
            designStatus_->setText(tr("Failed: %1").arg(result.error));
            doc::Log::error(tr("Design failed: %1").arg(result.error));
            emit problem(tr("Run design"), tr("The design could not be made:\n%1").arg(result.error));
            break;
        case doc::DesignJobResult::Status::Ok: {
            designProgress_->setValue(100);
            const doc::DesignResult& r = *result.result;
            doc::Log::info(tr("Designed %1 + %2 in %3 s: E %4 → %5 after %6 generations; %7 faces.")
                               .arg(r.baseName, r.animalName)
                               .arg(r.seconds, 0, 'f', 1)
                               .arg(number(r.searchedEnergy), number(r.refinedEnergy))
                               .arg(r.generations)
                               .arg(r.mesh.faceCount()));
            for (const QString& p : r.problems) doc::Log::warning(tr("Result: %1").arg(p));
            for (const QString& line : r.removals) doc::Log::info(tr("Merge: %1").arg(line));
            if (!r.quality.isEmpty()) doc::Log::info(tr("Quality: %1").arg(r.quality));
            if (r.animals.size() > 1)
                for (const doc::AnimalReport& a : r.animals)
                    doc::Log::info(tr("Animal %1: E %2 → %3 (%4)").arg(a.name, number(a.searchedEnergy), number(a.refinedEnergy), a.correspondence));
            doc_->setResult(result.result);  // one undoable step; shows it
            break;
        }
    }
    if (result.status != doc::DesignJobResult::Status::Ok) {
        // Nothing changed: the controls of the current result are available again.
        baseStiffness_->setEnabled(session() != nullptr);
        mergeControl_->setEnabled(control_.has_value());
        updateReselection();
    }
    emit designFinished(result);
}

void DesignDock::showDesignResult() {
    if (designJob_->isRunning()) return;
    const doc::DesignResult* r = doc_->result();
    if (!r) {
        designStatus_->setText(doc_->base() && doc_->animal() ? tr("No design yet: press Run design.")
                                                              : tr("Choose a base and an animal in the Library."));
        return;
    }
    QString text = tr("Result: %1 + %2, %3 faces; E(φ, w) %4 after the search, %5 after %6 generations (seed %7).")
                       .arg(r->baseName, r->animalName)
                       .arg(r->mesh.faceCount())
                       .arg(number(r->searchedEnergy), number(r->refinedEnergy))
                       .arg(r->generations)
                       .arg(r->seed);
    text += QLatin1Char(' ') + (r->problems.isEmpty() ? tr("Printable (closed, manifold, one piece).")
                                                      : tr("Printability: %1.").arg(r->problems.join(QStringLiteral("; "))));
    if (!r->quality.isEmpty()) text += QLatin1Char(' ') + tr("Quality: %1.").arg(r->quality);
    designStatus_->setText(text);
}

void DesignDock::onFinished(const doc::EnergyResult& result) {
    cancel_->setEnabled(false);
    evaluate_->setEnabled(doc_->base() && doc_->animal());
    for (const QString& p : result.pluginProblems) doc::Log::warning(tr("Plugin: %1").arg(p));
    switch (result.status) {
        case doc::EnergyResult::Status::Cancelled:
            progress_->setValue(0);
            status_->setText(tr("Cancelled."));
            doc::Log::info(tr("Energy evaluation cancelled."));
            break;
        case doc::EnergyResult::Status::Failed:
            progress_->setValue(0);
            status_->setText(tr("Failed: %1").arg(result.error));
            doc::Log::error(tr("Energy evaluation failed: %1").arg(result.error));
            emit problem(tr("Evaluate energy"), tr("The energy could not be evaluated:\n%1").arg(result.error));
            break;
        case doc::EnergyResult::Status::Ok: {
            last_ = result;
            progress_->setValue(100);
            showResult();
            QStringList disabled;
            for (const TermValue& t : result.breakdown.terms)
                if (t.disabled)
                    disabled << QStringLiteral("%1 (%2)").arg(QString::fromStdString(t.label), QString::fromStdString(t.message));
            doc::Log::info(tr("Energy evaluated in %1 s: total %2").arg(result.seconds, 0, 'f', 2).arg(number(result.breakdown.total)));
            if (!disabled.isEmpty()) {
                const QString text = tr("Some energy terms were disabled because their plugin failed: %1")
                                         .arg(disabled.join(QStringLiteral("; ")));
                doc::Log::warning(text);
                emit problem(tr("Evaluate energy"), text);
            }
            break;
        }
    }
    emit evaluationFinished(result);
}

void DesignDock::showResult() {
    if (!last_) return;
    const EnergyBreakdown& b = last_->breakdown;
    results_->setRowCount(static_cast<int>(b.terms.size()) + 1);
    double total = 0;
    bool finite = true;
    int row = 0;
    auto cell = [this](int r, int c, const QString& text) {
        auto* item = new QTableWidgetItem(text);
        if (c > 0) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        results_->setItem(r, c, item);
    };
    for (const TermValue& t : b.terms) {
        const QString id = QString::fromStdString(t.id);
        const double w = doc_->weight(id);
        cell(row, 0, doc::termLabel(id));
        if (t.disabled) {
            cell(row, 1, tr("disabled"));
            results_->item(row, 1)->setToolTip(QString::fromStdString(t.message));
            cell(row, 2, number(w));
            cell(row, 3, QStringLiteral("—"));
        } else {
            cell(row, 1, number(t.value));
            cell(row, 2, number(w));
            cell(row, 3, number(w * t.value));
            if (std::isfinite(t.value)) total += w * t.value;
            else if (w != 0) finite = false;
        }
        ++row;
    }
    cell(row, 0, tr("Total E(φ, w)"));
    cell(row, 3, finite ? number(total) : QStringLiteral("∞"));
    QFont bold = results_->font();
    bold.setBold(true);
    for (int c = 0; c < 4; ++c)
        if (results_->item(row, c)) results_->item(row, c)->setFont(bold);
    QString text = tr("%1, animal at rest: E(φ, w) = %2 (evaluated in %3 s).")
                       .arg(evaluatedPair_, finite ? number(total) : QStringLiteral("∞"))
                       .arg(last_->seconds, 0, 'f', 2);
    if (!last_->animalZones.empty()) {
        const auto restricted = std::count_if(last_->animalZones.begin(), last_->animalZones.end(),
                                              [](std::int8_t z) { return z < 0; });
        text += QLatin1Char(' ') + tr("%1 of %2 animal proxy vertices lie in restricted zones (magenta in the view).")
                                       .arg(restricted)
                                       .arg(last_->animalZones.size());
    }
    status_->setText(text);
}

}  // namespace zm::gui
