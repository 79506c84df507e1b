#include "gui/DesignDock.h"

#include "document/DesignTerms.h"
#include "document/Log.h"
#include "document/ProjectDocument.h"

#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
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
      designJob_(new doc::DesignJob(plugins, this)) {
    setObjectName(QStringLiteral("designDock"));
    auto* scroll = new QScrollArea(this);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    auto* w = new QWidget(scroll);
    auto* v = new QVBoxLayout(w);

    // ---- weights
    auto* weights = new QGroupBox(tr("Energy weights w (Eq. 2)"), w);
    auto* grid = new QGridLayout(weights);
    int row = 0;
    for (const doc::DesignTerm& t : doc::designTerms()) {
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
        grid->addWidget(label, row, 0);
        grid->addWidget(slider, row, 1);
        grid->addWidget(spin, row, 2);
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
        connect(spin, &QDoubleSpinBox::valueChanged, this, [this, id](double value) { doc_->setWeight(id, value); });
    }
    v->addWidget(weights);

    // ---- evaluation
    auto* eval = new QGroupBox(tr("Evaluate"), w);
    auto* ev = new QVBoxLayout(eval);
    auto* form = new QFormLayout;
    proxyFaces_ = new QSpinBox(eval);
    proxyFaces_->setObjectName(QStringLiteral("proxyFaces"));
    proxyFaces_->setRange(200, 50000);
    proxyFaces_->setSingleStep(500);
    proxyFaces_->setValue(2000);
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
    generations_->setRange(0, 5000);
    generations_->setValue(150);
    generations_->setToolTip(tr("CMA-ES refinement generations at most (it also stops when the energy stalls)"));
    runForm->addRow(tr("Generations:"), generations_);
    seed_ = new QSpinBox(run);
    seed_->setObjectName(QStringLiteral("designSeed"));
    seed_->setRange(0, 1000000);
    seed_->setValue(1);
    seed_->setToolTip(tr("Random seed of the refinement: the same seed gives the same design"));
    runForm->addRow(tr("Seed:"), seed_);
    rv->addLayout(runForm);
    auto* runButtons = new QHBoxLayout;
    runDesign_ = new QPushButton(QIcon(QStringLiteral(":/icons/design.svg")), tr("Run design"), run);
    runDesign_->setObjectName(QStringLiteral("runDesignButton"));
    runDesign_->setToolTip(tr("Search a placement, refine it and merge the animal into the base (Ctrl+R)"));
    cancelDesign_ = new QPushButton(QIcon(QStringLiteral(":/icons/cancel.svg")), tr("Cancel"), run);
    cancelDesign_->setObjectName(QStringLiteral("cancelDesignButton"));
    cancelDesign_->setEnabled(false);
    runButtons->addWidget(runDesign_);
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
    connect(designJob_, &doc::DesignJob::progress, this, [this](int percent, const QString& stage) {
        designProgress_->setValue(percent);
        if (!stage.isEmpty()) designStatus_->setText(stage);
        emit designProgress(percent, stage, designJob_->history());
    });
    connect(designJob_, &doc::DesignJob::finished, this, &DesignDock::onDesignFinished);
    connect(doc_, &doc::ProjectDocument::resultChanged, this, &DesignDock::showDesignResult);
    connect(doc_, &doc::ProjectDocument::weightChanged, this, &DesignDock::onWeightChanged);
    connect(doc_, &doc::ProjectDocument::baseChanged, this, &DesignDock::updateAvailability);
    connect(doc_, &doc::ProjectDocument::animalChanged, this, &DesignDock::updateAvailability);
    connect(doc_, &doc::ProjectDocument::contentsReset, this, [this] {
        last_.reset();
        results_->setRowCount(0);
        for (auto it = sliders_.cbegin(); it != sliders_.cend(); ++it) onWeightChanged(it.key(), doc_->weight(it.key()));
    });
    for (auto it = sliders_.cbegin(); it != sliders_.cend(); ++it) onWeightChanged(it.key(), doc_->weight(it.key()));
    updateAvailability();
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
    doc::EnergyRequest request;
    request.base = *doc_->base();
    request.animal = *doc_->animal();
    const QMap<QString, double> w = doc_->weights();
    for (auto it = w.cbegin(); it != w.cend(); ++it) request.weights[it.key().toStdString()] = it.value();
    request.proxyFaces = proxyFaces_->value();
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
    doc::DesignRequest request;
    request.base = *doc_->base();
    request.animal = *doc_->animal();
    request.baseId = doc_->baseId();
    request.animalId = doc_->animalId();
    const QMap<QString, double> w = doc_->weights();
    for (auto it = w.cbegin(); it != w.cend(); ++it) request.weights[it.key().toStdString()] = it.value();
    request.proxyFaces = proxyFaces_->value();
    request.generations = generations_->value();
    request.seed = static_cast<std::uint64_t>(seed_->value());
    if (!designJob_->start(std::move(request))) return false;
    runDesign_->setEnabled(false);
    cancelDesign_->setEnabled(true);
    designProgress_->setValue(0);
    designStatus_->setText(tr("Designing %1 + %2…")
                               .arg(QString::fromStdString(doc_->base()->name), QString::fromStdString(doc_->animal()->name)));
    doc::Log::info(designStatus_->text());
    emit designStarted();
    return true;
}

void DesignDock::cancelDesign() { designJob_->cancel(); }

void DesignDock::onDesignFinished(const doc::DesignJobResult& result) {
    cancelDesign_->setEnabled(false);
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
            doc_->setResult(result.result);  // one undoable step; shows it
            break;
        }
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
