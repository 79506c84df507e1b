#include "gui/LabelsDock.h"

#include "gui/SegmentTableModel.h"
#include "gui/SuggestionPanel.h"

#include "document/ProjectDocument.h"

#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <QScrollArea>
#include <QSpinBox>
#include <QStackedWidget>
#include <QTableView>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>

namespace zm::gui {

namespace {
const char* kAxes[] = {"+x", "-x", "+y", "-y", "+z", "-z"};
}

LabelsDock::LabelsDock(doc::ProjectDocument* document, QWidget* parent)
    : QDockWidget(tr("Labels"), parent), doc_(document) {
    setObjectName(QStringLiteral("labelsDock"));
    auto* w = new QWidget(this);
    auto* v = new QVBoxLayout(w);

    auto* form = new QFormLayout;
    target_ = new QComboBox(w);
    target_->setObjectName(QStringLiteral("labelsTarget"));
    target_->addItem(tr("Base"), int(render::BaseSlot));
    target_->addItem(tr("Animal"), int(render::AnimalSlot));
    form->addRow(tr("Edit:"), target_);
    up_ = new QComboBox(w);
    up_->setObjectName(QStringLiteral("upAxisCombo"));
    for (const char* a : kAxes) up_->addItem(QString::fromLatin1(a), QString::fromLatin1(a));
    up_->setToolTip(tr("Which axis of the mesh points up (views, grounding and salience cameras use it)"));
    // The suggestion toggle shares the up axis row: a page switch that costs no height
    // (the window must fit 800 × 600).
    suggestionToggle_ = new QToolButton(w);
    suggestionToggle_->setObjectName(QStringLiteral("suggestionToggle"));
    suggestionToggle_->setCheckable(true);
    suggestionToggle_->setText(tr("Suggestion"));
    suggestionToggle_->setToolTip(tr("Show the suggested annotation of the shape (automatic upright, segments, names, "
                                     "labels, salience) to accept or discard; again: back to the segments"));
    auto* upRow = new QHBoxLayout;
    upRow->addWidget(up_, 1);
    upRow->addWidget(suggestionToggle_);
    form->addRow(tr("Up axis:"), upRow);
    v->addLayout(form);
    info_ = new QLabel(w);
    info_->setObjectName(QStringLiteral("labelsInfo"));
    info_->setWordWrap(true);
    v->addWidget(info_);
    // Two pages, so that the dock stays as short as before (the window fits 800 × 600):
    // the shape's own segments and tools, and the suggested annotation.
    QVBoxLayout* outer = v;
    pages_ = new QStackedWidget(w);
    pages_->setObjectName(QStringLiteral("labelsPages"));
    auto* segmentsPage = new QWidget(pages_);
    v = new QVBoxLayout(segmentsPage);
    v->setContentsMargins(2, 2, 2, 2);

    model_ = new SegmentTableModel(doc_, this);
    table_ = new QTableView(w);
    table_->setObjectName(QStringLiteral("segmentTable"));
    table_->setModel(model_);
    table_->setItemDelegate(new SegmentDelegate(table_));
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed |
                            QAbstractItemView::SelectedClicked);
    table_->verticalHeader()->hide();
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setSectionResizeMode(SegmentTableModel::NameColumn, QHeaderView::Stretch);
    v->addWidget(table_, 1);

    auto* paintRow = new QHBoxLayout;
    paint_ = new QToolButton(w);
    paint_->setObjectName(QStringLiteral("paintButton"));
    paint_->setCheckable(true);
    paint_->setIcon(QIcon(QStringLiteral(":/icons/paint.svg")));
    paint_->setText(tr("Paint faces"));
    paint_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    paint_->setToolTip(tr("Drag over the shape in the view to move the faces under the brush into the chosen "
                          "segment (right button still orbits)"));
    brush_ = new QComboBox(w);
    brush_->setObjectName(QStringLiteral("brushTarget"));
    brush_->addItem(tr("Segment"), int(BrushTarget::Segment));
    brush_->addItem(tr("Salient"), int(BrushTarget::Salient));
    brush_->addItem(tr("Not salient"), int(BrushTarget::NotSalient));
    brush_->setToolTip(tr("What the brush paints: faces into a segment, or visual salience (Section 6.3) — salient "
                          "faces should stay visible in the design"));
    segment_ = new QSpinBox(w);
    segment_->setObjectName(QStringLiteral("paintSegment"));
    segment_->setRange(0, 9999);
    segment_->setPrefix(tr("into segment "));
    segment_->setToolTip(tr("Segment to paint into; a new number creates a new segment"));
    radius_ = new QSlider(Qt::Horizontal, w);
    radius_->setObjectName(QStringLiteral("brushRadius"));
    radius_->setRange(1, 30);
    radius_->setValue(4);
    radius_->setToolTip(tr("Brush radius, in percent of the shape's size"));
    radiusLabel_ = new QLabel(w);
    tool_ = new QComboBox(w);
    tool_->setObjectName(QStringLiteral("paintTool"));
    tool_->addItem(tr("Brush"), false);
    tool_->addItem(tr("Fill"), true);
    tool_->setToolTip(tr("Brush: the faces within the brush size. Fill: one click paints the connected region of the "
                         "clicked face's segment"));
    connect(tool_, &QComboBox::currentIndexChanged, this, [this] { radius_->setEnabled(!fillTool()); });
    paintRow->addWidget(paint_);
    paintRow->addWidget(segment_, 1);
    v->addLayout(paintRow);
    auto* toolRow = new QHBoxLayout;  // its own row: the dock must stay narrow
    toolRow->addWidget(tool_);
    toolRow->addWidget(brush_, 1);
    v->addLayout(toolRow);
    auto* radiusRow = new QHBoxLayout;
    radiusRow->addWidget(new QLabel(tr("size:"), w));
    radiusRow->addWidget(radius_, 1);
    radiusRow->addWidget(radiusLabel_);
    v->addLayout(radiusRow);
    auto* hint = new QLabel(tr("Click a face in the view to select its segment. Double-click a cell to edit it."), w);
    hint->setWordWrap(true);
    hint->setEnabled(false);
    v->addWidget(hint);
    suggestion_ = new SuggestionPanel(doc_);
    // Scrolled: its minimum height must not make the dock (and the window) taller.
    suggestionPage_ = new QScrollArea(pages_);
    suggestionPage_->setObjectName(QStringLiteral("suggestionPage"));
    suggestionPage_->setWidgetResizable(true);
    suggestionPage_->setFrameShape(QFrame::NoFrame);
    suggestionPage_->setWidget(suggestion_);
    pages_->addWidget(segmentsPage);
    pages_->addWidget(suggestionPage_);
    outer->addWidget(pages_, 1);
    connect(suggestionToggle_, &QToolButton::toggled, this, [this](bool on) {
        pages_->setCurrentWidget(on ? static_cast<QWidget*>(suggestionPage_) : pages_->widget(0));
    });
    setWidget(w);
    // The tab says when a suggestion waits (or is being made) for the edited shape.
    auto updateTab = [this] {
        const QString id = targetShapeId();
        const bool pending = doc_->suggestion(id) != nullptr || (suggestion_->isRunning() && suggestion_->shapeId() == id);
        suggestionToggle_->setText(pending ? tr("Suggestion •") : tr("Suggestion"));
    };
    connect(doc_, &doc::ProjectDocument::suggestionChanged, this, updateTab);
    connect(suggestion_, &SuggestionPanel::runFinished, this, updateTab);
    connect(target_, &QComboBox::currentIndexChanged, this, updateTab);

    auto updateRadius = [this] { radiusLabel_->setText(tr("%1 %").arg(radius_->value())); };
    updateRadius();
    connect(radius_, &QSlider::valueChanged, this, updateRadius);

    connect(target_, &QComboBox::currentIndexChanged, this, [this] {
        model_->setShapeId(targetShapeId());
        suggestion_->setShapeId(targetShapeId());
        updateShapeInfo();
        emit highlightChanged(targetSlot(), -1);
    });
    connect(up_, &QComboBox::activated, this, [this] {
        const QString id = targetShapeId();
        if (id.isEmpty()) return;
        try {
            doc_->setUpAxis(id, UpAxis::parse(up_->currentData().toString().toStdString()));
        } catch (const std::exception&) {
        }
    });
    connect(table_->selectionModel(), &QItemSelectionModel::currentRowChanged, this, [this](const QModelIndex& current) {
        const int seg = model_->segmentAt(current.row());
        if (seg >= 0) segment_->setValue(seg);
        emit highlightChanged(targetSlot(), seg);
    });
    connect(model_, &QAbstractItemModel::modelReset, this, [this] { emit highlightChanged(targetSlot(), -1); });
    connect(paint_, &QToolButton::toggled, this, &LabelsDock::paintModeChanged);
    auto salienceBrush = [this] {
        const bool salience = brushTarget() != BrushTarget::Segment;
        segment_->setEnabled(!salience);
        emit salienceBrushChanged(salience && paint_->isChecked());
    };
    connect(brush_, &QComboBox::currentIndexChanged, this, salienceBrush);
    connect(paint_, &QToolButton::toggled, this, salienceBrush);

    connect(doc_, &doc::ProjectDocument::baseChanged, this, &LabelsDock::updateTargets);
    connect(doc_, &doc::ProjectDocument::animalChanged, this, &LabelsDock::updateTargets);
    connect(doc_, &doc::ProjectDocument::shapeEdited, this, [this](const QString& id) {
        if (id == targetShapeId()) updateShapeInfo();
    });
    updateTargets();
}

void LabelsDock::showSuggestion() { suggestionToggle_->setChecked(true); }
void LabelsDock::showSegments() { suggestionToggle_->setChecked(false); }
bool LabelsDock::suggestionShown() const { return pages_->currentWidget() == suggestionPage_; }

int LabelsDock::targetSlot() const { return target_->currentData().toInt(); }

void LabelsDock::setTargetSlot(int slot) { target_->setCurrentIndex(std::max(0, target_->findData(slot))); }

QString LabelsDock::targetShapeId() const {
    return targetSlot() == render::AnimalSlot ? doc_->animalId() : doc_->baseId();
}

LabelsDock::BrushTarget LabelsDock::brushTarget() const { return static_cast<BrushTarget>(brush_->currentData().toInt()); }
void LabelsDock::setBrushTarget(BrushTarget target) { brush_->setCurrentIndex(std::max(0, brush_->findData(int(target)))); }

bool LabelsDock::fillTool() const { return tool_->currentData().toBool(); }
void LabelsDock::setFillTool(bool on) { tool_->setCurrentIndex(on ? 1 : 0); }
bool LabelsDock::paintMode() const { return paint_->isChecked(); }
void LabelsDock::setPaintMode(bool on) { paint_->setChecked(on); }
int LabelsDock::paintSegment() const { return segment_->value(); }
double LabelsDock::brushRadius() const { return radius_->value() / 100.0; }

void LabelsDock::updateTargets() {
    auto label = [this](const zm::Shape* s, const QString& role) {
        return s ? tr("%1: %2").arg(role, QString::fromStdString(s->name)) : tr("%1: (none)").arg(role);
    };
    target_->setItemText(0, label(doc_->base(), tr("Base")));
    target_->setItemText(1, label(doc_->animal(), tr("Animal")));
    // Follow the selection: if only the other slot has a shape, edit that one.
    if (targetShapeId().isEmpty()) {
        if (!doc_->baseId().isEmpty()) setTargetSlot(render::BaseSlot);
        else if (!doc_->animalId().isEmpty()) setTargetSlot(render::AnimalSlot);
    }
    model_->setShapeId(targetShapeId());
    suggestion_->setShapeId(targetShapeId());
    updateShapeInfo();
}

void LabelsDock::updateShapeInfo() {
    const zm::Shape* s = doc_->shape(targetShapeId());
    up_->setEnabled(s != nullptr);
    paint_->setEnabled(s != nullptr);
    if (!s) {
        info_->setText(tr("Choose a base and an animal in the Library."));
        if (paint_->isChecked()) paint_->setChecked(false);
        return;
    }
    QString text = tr("%1 — %2 faces, %3 segments, role %4")
                       .arg(QString::fromStdString(s->name))
                       .arg(s->mesh.faceCount())
                       .arg(model_->rowCount())
                       .arg(s->annotations.role == ShapeRole::Animal ? tr("animal") : tr("base"));
    // Painted salience lives in per-face overrides, which the segment table does not show.
    int salient = 0, plain = 0;
    for (const auto& [face, o] : s->annotations.faceOverrides)
        if (o.salient) ++(*o.salient ? salient : plain);
    if (salient + plain > 0)
        text += QLatin1Char('\n') + tr("Painted salience: %1 faces salient, %2 not salient").arg(salient).arg(plain);
    info_->setText(text);
    const QSignalBlocker block(up_);
    up_->setCurrentIndex(up_->findData(QString::fromStdString(s->annotations.up.toString())));
}

void LabelsDock::selectFace(int slot, int face) {
    if (slot != targetSlot()) setTargetSlot(slot);
    const zm::Shape* s = doc_->shape(targetShapeId());
    if (!s || !s->segmented() || face < 0 || face >= static_cast<int>(s->faceSegments.size())) return;
    const int row = model_->rowOf(s->faceSegments[static_cast<std::size_t>(face)]);
    if (row < 0) return;
    table_->selectRow(row);
    table_->scrollTo(model_->index(row, 0));
}

}  // namespace zm::gui
