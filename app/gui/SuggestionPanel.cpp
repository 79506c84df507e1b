#include "gui/SuggestionPanel.h"

#include "gui/SegmentTableModel.h"

#include "document/AnnotationJob.h"
#include "document/ProjectDocument.h"

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSet>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>

#include <map>

namespace zm::gui {

namespace {
enum Column { IdCol, NameCol, LabelCol, SalientCol, SaliencyCol, AreaCol, ColumnCount };
}

SuggestionPanel::SuggestionPanel(doc::ProjectDocument* document, QWidget* parent)
    : QWidget(parent), doc_(document), job_(new doc::AnnotationJob(this)) {
    setObjectName(QStringLiteral("suggestionPanel"));
    auto* v = new QVBoxLayout(this);
    v->setContentsMargins(0, 0, 0, 0);

    auto* row = new QHBoxLayout;
    role_ = new QComboBox(this);
    role_->setObjectName(QStringLiteral("suggestRole"));
    role_->addItem(tr("as base"), int(ShapeRole::Base));
    role_->addItem(tr("as animal"), int(ShapeRole::Animal));
    role_->setToolTip(tr("Annotate the shape as a base (VDR labels from labelled bases) or as an animal (skeleton, "
                         "skinning weights, salient head)"));
    category_ = new QComboBox(this);
    category_->setObjectName(QStringLiteral("suggestCategory"));
    category_->setEditable(true);
    category_->setToolTip(tr("Category (chair, table, ...): the VDR labels come from the labelled bases of this "
                             "category; empty: from every labelled base"));
    suggest_ = new QPushButton(tr("Suggest"), this);
    suggest_->setObjectName(QStringLiteral("suggestButton"));
    suggest_->setToolTip(tr("Run the automatic annotation (upright, segmentation, names, labels, salience, skeleton)"));
    row->addWidget(role_);
    row->addWidget(category_, 1);
    row->addWidget(suggest_);
    v->addLayout(row);
    keep_ = new QCheckBox(tr("Keep the segmentation"), this);
    keep_->setObjectName(QStringLiteral("suggestKeepSegmentation"));
    keep_->setToolTip(tr("Name and label the current segments instead of segmenting the shape anew"));
    v->addWidget(keep_);

    auto* progressRow = new QHBoxLayout;
    progress_ = new QProgressBar(this);
    progress_->setObjectName(QStringLiteral("suggestProgress"));
    progress_->setRange(0, 100);
    progress_->setTextVisible(true);
    cancel_ = new QPushButton(tr("Cancel"), this);
    cancel_->setObjectName(QStringLiteral("suggestCancel"));
    progressRow->addWidget(progress_, 1);
    progressRow->addWidget(cancel_);
    v->addLayout(progressRow);

    summary_ = new QLabel(this);
    summary_->setObjectName(QStringLiteral("suggestSummary"));
    summary_->setWordWrap(true);
    v->addWidget(summary_);
    table_ = new QTableWidget(0, ColumnCount, this);
    table_->setObjectName(QStringLiteral("suggestTable"));
    table_->setHorizontalHeaderLabels(
        {tr("Id"), tr("Suggested name"), tr("VDR label"), tr("Salient"), tr("Saliency"), tr("Area")});
    table_->horizontalHeaderItem(SaliencyCol)
        ->setToolTip(tr("Mean mesh saliency of the segment (Lee et al. 2005), 0 to 1: how much its curvature stands "
                        "out from its surroundings"));
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setSelectionMode(QAbstractItemView::NoSelection);
    table_->verticalHeader()->hide();
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setSectionResizeMode(NameCol, QHeaderView::Stretch);
    v->addWidget(table_, 1);
    auto* buttons = new QHBoxLayout;
    accept_ = new QPushButton(tr("Accept"), this);
    accept_->setObjectName(QStringLiteral("acceptSuggestion"));
    accept_->setToolTip(tr("Replace the shape's segments and labels with the suggestion (one undo step); edit them "
                           "in the segment table afterwards"));
    discard_ = new QPushButton(tr("Discard"), this);
    discard_->setObjectName(QStringLiteral("discardSuggestion"));
    buttons->addWidget(accept_);
    buttons->addWidget(discard_);
    buttons->addStretch(1);
    v->addLayout(buttons);

    connect(suggest_, &QPushButton::clicked, this, [this] { suggest(shapeId_, keep_->isChecked(), false); });
    connect(cancel_, &QPushButton::clicked, this, &SuggestionPanel::cancel);
    connect(accept_, &QPushButton::clicked, this, [this] { doc_->acceptSuggestion(shapeId_); });
    connect(discard_, &QPushButton::clicked, this, [this] { doc_->discardSuggestion(shapeId_); });
    connect(job_, &doc::AnnotationJob::progress, this, [this](int percent, const QString& step) {
        progress_->setValue(percent);
        progress_->setFormat(step.isEmpty() ? QStringLiteral("%p %") : step);
    });
    connect(job_, &doc::AnnotationJob::finished, this, &SuggestionPanel::finish);
    connect(doc_, &doc::ProjectDocument::suggestionChanged, this, [this](const QString& id) {
        if (id == shapeId_) refresh();
    });
    connect(doc_, &doc::ProjectDocument::shapesChanged, this, &SuggestionPanel::refresh);
    refresh();
}

SuggestionPanel::~SuggestionPanel() = default;

void SuggestionPanel::setShapeId(const QString& id) {
    if (id == shapeId_) return;
    shapeId_ = id;
    if (const zm::Shape* s = doc_->shape(id)) {
        role_->setCurrentIndex(std::max(0, role_->findData(int(s->annotations.role))));
        category_->setCurrentText(QString::fromStdString(s->annotations.category));
    }
    refresh();
}

bool SuggestionPanel::isRunning() const { return job_->isRunning() || !waiting_.empty(); }

void SuggestionPanel::cancel() { job_->cancel(); }

bool SuggestionPanel::suggest(const QString& id, bool keepSegmentation, bool useShapeDefaults) {
    const doc::ProjectShape* p = doc_->findShape(id);
    if (!p || isRunning()) return false;  // the button is disabled meanwhile
    doc::AnnotationRequest r;
    r.shapeId = id;
    r.file = p->source.isLibrary() ? p->source.name : p->source.path;
    r.shape = *p->shape;
    if (useShapeDefaults) {
        r.role = p->shape->annotations.role;
        r.category = p->shape->annotations.category;
    } else {
        r.role = static_cast<ShapeRole>(role_->currentData().toInt());
        r.category = category_->currentText().trimmed().toStdString();
    }
    r.keepSegmentation = keepSegmentation;
    return start(std::move(r));
}

bool SuggestionPanel::start(doc::AnnotationRequest r) {
    if (!doc_->findShape(r.shapeId)) return false;
    if (job_->isRunning()) {
        waiting_.push_back(std::make_shared<doc::AnnotationRequest>(std::move(r)));
        refresh();
        return true;
    }
    if (r.shapeId != shapeId_) setShapeId(r.shapeId);
    // The controls show what this run does (Import mesh decides them itself).
    role_->setCurrentIndex(std::max(0, role_->findData(int(r.role))));
    category_->setCurrentText(QString::fromStdString(r.category));
    keep_->setChecked(r.keepSegmentation && r.shape.segmented());
    progress_->setValue(0);
    progress_->setFormat(tr("Starting the automatic annotation…"));
    job_->start(std::move(r));
    refresh();
    return true;
}

void SuggestionPanel::finish(const doc::AnnotationResult& r) {
    if (r.status == doc::AnnotationResult::Status::Ok) {
        if (doc_->setSuggestion(r.shapeId, r.suggestion)) emit suggested(r.shapeId);
    } else if (r.status == doc::AnnotationResult::Status::Failed) {
        emit failed(r.error);
    }
    refresh();
    emit runFinished();
    // The next waiting import (a shape closed meanwhile is skipped), from the event loop:
    // starting a run replaces the job's watcher, which may be the one emitting right now.
    if (!waiting_.empty())
        QTimer::singleShot(0, this, [this] {
            while (!job_->isRunning() && !waiting_.empty()) {
                const std::shared_ptr<doc::AnnotationRequest> next = waiting_.front();
                waiting_.pop_front();
                start(std::move(*next));
            }
        });
}

void SuggestionPanel::refresh() {
    const zm::Shape* s = doc_->shape(shapeId_);
    const bool running = job_->isRunning() && job_->shapeId() == shapeId_;
    const doc::AnnotationSuggestion* g = doc_->suggestion(shapeId_);
    setEnabled(s != nullptr);
    suggest_->setEnabled(s && !isRunning());
    progress_->setVisible(running);
    cancel_->setVisible(running);
    accept_->setEnabled(g != nullptr);
    discard_->setEnabled(g != nullptr);
    table_->setRowCount(0);

    // Categories offered: the shape's and those of the other open shapes (any can be typed).
    QSet<QString> categories{QString()};
    for (const doc::ProjectShape& p : doc_->shapes()) categories.insert(QString::fromStdString(p.shape->annotations.category));
    const QString typed = category_->currentText();
    for (const QString& c : categories)
        if (category_->findText(c) < 0) category_->addItem(c);
    category_->setCurrentText(typed);

    if (!s) {
        summary_->setText(QString());
        return;
    }
    if (running) {
        summary_->setText(tr("Annotating %1…").arg(QString::fromStdString(s->name)));
        return;
    }
    if (!g) {
        summary_->setText(tr("No suggestion for %1: \"Suggest\" runs the automatic annotation.")
                              .arg(QString::fromStdString(s->name)));
        return;
    }
    // Summary: up, naming, labels, salience, skeleton, remarks.
    const auto& a = g->annotations;
    QStringList lines;
    const QString up = QString::fromStdString(a.up.toString());
    lines << (g->upEstimated ? tr("Up %1 (estimated, confidence %2)").arg(up).arg(g->upConfidence, 0, 'f', 2)
                             : tr("Up %1 (given)").arg(up));
    lines << tr("%1 segments as the %2, named from the %3")
                 .arg(a.segments.size())
                 .arg(a.role == ShapeRole::Animal ? tr("animal") : tr("base"))
                 .arg(g->namingMethod == QLatin1String("skeleton") ? tr("skeleton") : tr("position"));
    if (g->labelReferences > 0)
        lines << tr("VDR labels from %1 labelled base(s), %2 face overrides").arg(g->labelReferences).arg(a.faceOverrides.size());
    if (!g->salient.isEmpty())
        lines << (g->salientByMeshSaliency ? tr("Salient: %1 (highest mesh saliency; no head found)")
                                           : tr("Salient: %1")).arg(g->salient.join(QStringLiteral(", ")));
    if (a.lbs) lines << tr("Skeleton of %1 joints with bone-heat weights").arg(a.lbs->skeleton.jointCount());
    else if (a.ffd) lines << tr("Deformer: free-form lattice (no skeleton)");
    for (const QString& m : g->messages) lines << m;
    summary_->setText(lines.join(QLatin1Char('\n')));

    // One row per suggested segment, with its share of the surface.
    std::map<int, double> area;
    double total = 0;
    for (int f = 0; f < s->mesh.faceCount() && f < static_cast<int>(g->faceSegments.size()); ++f) {
        const double fa = s->mesh.faceArea(f);
        area[g->faceSegments[static_cast<std::size_t>(f)]] += fa;
        total += fa;
    }
    table_->setRowCount(static_cast<int>(a.segments.size()));
    int row = 0;
    for (const auto& [id, info] : a.segments) {
        const bool restricted = info.vdr.zone == VdrLabel::Zone::Restricted;
        const QString label = (restricted ? tr("restricted") : tr("free")) + QLatin1Char(' ') +
                              SegmentTableModel::distanceText(info.vdr.distance);
        const QStringList cells{QString::number(id), QString::fromStdString(info.name), label,
                                info.salient ? tr("salient") : QString(),
                                g->saliency.count(id) ? QString::number(g->saliency.at(id), 'f', 2) : QString(),
                                total > 0 ? tr("%1 %").arg(100.0 * area[id] / total, 0, 'f', 1) : QString()};
        for (int c = 0; c < ColumnCount; ++c) table_->setItem(row, c, new QTableWidgetItem(cells[c]));
        table_->item(row, LabelCol)->setForeground(restricted ? QColor(170, 30, 30) : QColor(30, 120, 40));
        ++row;
    }
}

}  // namespace zm::gui
