#include "gui/PosePanel.h"

#include "document/ProjectDocument.h"

#include <QAction>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QToolButton>
#include <QVBoxLayout>

namespace zm::gui {

PosePanel::PosePanel(doc::ProjectDocument* document, QAction* poseMode, QAction* refine, QWidget* parent)
    : QGroupBox(tr("Pose: pinned handles (Sec. 9)"), parent), doc_(document) {
    setObjectName(QStringLiteral("poseGroup"));
    auto* v = new QVBoxLayout(this);
    auto* top = new QHBoxLayout;
    auto* mode = new QToolButton(this);
    mode->setObjectName(QStringLiteral("poseModeButton"));
    mode->setDefaultAction(poseMode);
    mode->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    top->addWidget(mode);
    top->addStretch(1);
    v->addLayout(top);
    list_ = new QListWidget(this);
    list_->setObjectName(QStringLiteral("pinList"));
    list_->setMaximumHeight(90);
    list_->setToolTip(tr("Handles held where you dropped them (base frame coordinates)"));
    v->addWidget(list_);
    auto* buttons = new QHBoxLayout;
    unpin_ = new QPushButton(tr("Unpin"), this);
    unpin_->setObjectName(QStringLiteral("unpinButton"));
    unpin_->setToolTip(tr("Release the selected handle: the refinement may move it again"));
    clear_ = new QPushButton(tr("Clear all"), this);
    clear_->setObjectName(QStringLiteral("clearPinsButton"));
    clear_->setToolTip(tr("Release every pinned handle"));
    auto* refineButton = new QToolButton(this);
    refineButton->setObjectName(QStringLiteral("refineFromPoseButton"));
    refineButton->setDefaultAction(refine);
    refineButton->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    buttons->addWidget(unpin_);
    buttons->addWidget(clear_);
    buttons->addStretch(1);
    buttons->addWidget(refineButton);
    v->addLayout(buttons);
    status_ = new QLabel(this);
    status_->setObjectName(QStringLiteral("poseStatus"));
    status_->setWordWrap(true);
    v->addWidget(status_);

    connect(unpin_, &QPushButton::clicked, this, [this] {
        if (QListWidgetItem* item = list_->currentItem()) unpin(item->data(Qt::UserRole).toInt());
    });
    connect(clear_, &QPushButton::clicked, this, &PosePanel::clearPins);
    connect(list_, &QListWidget::currentRowChanged, this, [this](int row) { unpin_->setEnabled(row >= 0); });
    connect(doc_, &doc::ProjectDocument::designSetupChanged, this, &PosePanel::refresh);
    connect(doc_, &doc::ProjectDocument::resultChanged, this, &PosePanel::refresh);
    refresh();
}

bool PosePanel::unpin(int handle) {
    doc::DesignSetup setup = doc_->designSetup();
    if (!setup.pins.erase(handle)) return false;
    return doc_->setDesignSetup(setup, tr("Unpin handle %1").arg(handle));
}

bool PosePanel::clearPins() {
    doc::DesignSetup setup = doc_->designSetup();
    if (setup.pins.empty()) return false;
    setup.pins.clear();
    return doc_->setDesignSetup(setup, tr("Clear the pinned handles"));
}

void PosePanel::refresh() {
    list_->clear();
    for (const auto& [h, p] : doc_->designSetup().pins) {
        auto* item = new QListWidgetItem(tr("Handle %1 at (%2, %3, %4)")
                                             .arg(h)
                                             .arg(p.x(), 0, 'g', 4)
                                             .arg(p.y(), 0, 'g', 4)
                                             .arg(p.z(), 0, 'g', 4),
                                         list_);
        item->setData(Qt::UserRole, h);
    }
    unpin_->setEnabled(false);
    clear_->setEnabled(list_->count() > 0);
    const bool result = doc_->result() != nullptr;
    status_->setText(!result ? tr("After a design: turn on Pose handles (Ctrl+Shift+H) and drag a handle in the view to pin it.")
                     : list_->count() == 0
                         ? tr("Drag a handle in the view to pin it there (Ctrl+Shift+H shows the handles).")
                         : tr("%n handle(s) pinned: Refine from this pose holds them there.", nullptr, list_->count()));
}

}  // namespace zm::gui
