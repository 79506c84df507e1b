#include "gui/AnimalsPanel.h"

#include "document/Log.h"
#include "document/ProjectDocument.h"
#include "document/ShapeCatalog.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QMenu>
#include <QPushButton>
#include <QToolButton>
#include <QUndoStack>
#include <QVBoxLayout>

#include <cmath>

namespace zm::gui {

namespace {
QString energyText(double v) { return std::isfinite(v) ? QString::number(v, 'g', 5) : QStringLiteral("∞"); }

bool isAnimal(const zm::Shape& s) {
    return s.annotations.role == ShapeRole::Animal || s.annotations.hasDeformer();
}
}  // namespace

AnimalsPanel::AnimalsPanel(doc::ProjectDocument* document, QWidget* parent)
    : QGroupBox(tr("Several animals (Fig. 19a)"), parent), doc_(document) {
    setObjectName(QStringLiteral("animalsGroup"));
    auto* v = new QVBoxLayout(this);
    auto* hint = new QLabel(tr("Further animals are designed after the animal, one after the other, each against the "
                               "base as the earlier ones left it."),
                            this);
    hint->setWordWrap(true);
    v->addWidget(hint);
    list_ = new QListWidget(this);
    list_->setObjectName(QStringLiteral("moreAnimalsList"));
    list_->setMaximumHeight(90);
    list_->setToolTip(tr("The animals designed after the document's animal, in this order"));
    v->addWidget(list_);
    auto* buttons = new QHBoxLayout;
    add_ = new QToolButton(this);
    add_->setObjectName(QStringLiteral("addAnimalButton"));
    add_->setText(tr("Add animal…"));
    add_->setToolTip(tr("Add a further animal from the project or the default library"));
    remove_ = new QPushButton(tr("Remove"), this);
    remove_->setObjectName(QStringLiteral("removeAnimalButton"));
    remove_->setToolTip(tr("Remove the selected further animal from the design"));
    buttons->addWidget(add_);
    buttons->addWidget(remove_);
    buttons->addStretch(1);
    v->addLayout(buttons);
    report_ = new QLabel(this);
    report_->setObjectName(QStringLiteral("animalsReport"));
    report_->setWordWrap(true);
    report_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    v->addWidget(report_);

    connect(add_, &QToolButton::clicked, this, &AnimalsPanel::showAddMenu);
    connect(remove_, &QPushButton::clicked, this, [this] { removeAnimal(list_->currentRow()); });
    connect(list_, &QListWidget::currentRowChanged, this, [this](int row) { remove_->setEnabled(row >= 0); });
    for (auto signal : {&doc::ProjectDocument::designSetupChanged, &doc::ProjectDocument::resultChanged,
                        &doc::ProjectDocument::shapesChanged})
        connect(doc_, signal, this, &AnimalsPanel::refresh);
    connect(doc_, &doc::ProjectDocument::animalChanged, this, &AnimalsPanel::refresh);
    refresh();
}

bool AnimalsPanel::addAnimal(const QString& id) {
    const zm::Shape* s = doc_->shape(id);
    doc::DesignSetup setup = doc_->designSetup();
    QString why;
    if (!s) why = tr("no such shape in the project");
    else if (!isAnimal(*s)) why = tr("%1 has no deformer (it is not an animal)").arg(QString::fromStdString(s->name));
    else if (id == doc_->animalId()) why = tr("%1 is the design's animal already").arg(QString::fromStdString(s->name));
    else if (setup.moreAnimals.contains(id)) why = tr("%1 is in the list already").arg(QString::fromStdString(s->name));
    if (!why.isEmpty()) {
        doc::Log::warning(tr("Add animal: %1.").arg(why));
        return false;
    }
    setup.moreAnimals << id;
    return doc_->setDesignSetup(setup, tr("Add animal %1").arg(QString::fromStdString(s->name)));
}

bool AnimalsPanel::addAnimal(const doc::ShapeSource& source) {
    const QString open = doc_->idForSource(source);
    if (!open.isEmpty()) return addAnimal(open);
    std::shared_ptr<const zm::Shape> shape;
    try {
        shape = catalog_ ? catalog_->shapeFor(source) : nullptr;
    } catch (const std::exception& e) {
        doc::Log::error(tr("Add animal: %1").arg(QString::fromUtf8(e.what())));
        return false;
    }
    if (!shape || !isAnimal(*shape)) {
        doc::Log::warning(tr("Add animal: %1 is not an animal.").arg(source.name));
        return false;
    }
    // Opening the shape and adding it are one undo step.
    doc_->undoStack()->beginMacro(tr("Add animal %1").arg(QString::fromStdString(shape->name)));
    const QString id = doc_->addShape(source, *shape);
    const bool ok = addAnimal(id);
    doc_->undoStack()->endMacro();
    return ok;
}

bool AnimalsPanel::removeAnimal(int index) {
    doc::DesignSetup setup = doc_->designSetup();
    if (index < 0 || index >= setup.moreAnimals.size()) return false;
    const zm::Shape* s = doc_->shape(setup.moreAnimals.at(index));
    const QString name = s ? QString::fromStdString(s->name) : setup.moreAnimals.at(index);
    setup.moreAnimals.removeAt(index);
    return doc_->setDesignSetup(setup, tr("Remove animal %1").arg(name));
}

void AnimalsPanel::showAddMenu() {
    QMenu menu(this);
    const doc::DesignSetup& setup = doc_->designSetup();
    for (const doc::ProjectShape& p : doc_->shapes()) {
        if (!isAnimal(*p.shape) || p.id == doc_->animalId() || setup.moreAnimals.contains(p.id)) continue;
        const QString id = p.id;
        menu.addAction(tr("%1 (in the project)").arg(QString::fromStdString(p.shape->name)), this, [this, id] { addAnimal(id); });
    }
    if (catalog_) {
        QMenu* library = menu.addMenu(tr("From the library"));
        for (int i = 0; i < catalog_->count(); ++i) {
            const doc::CatalogEntry& e = catalog_->entry(i);
            if (e.role != ShapeRole::Animal || !doc_->idForSource(e.source).isEmpty()) continue;
            const doc::ShapeSource source = e.source;
            library->addAction(e.name, this, [this, source] { addAnimal(source); });
        }
        library->setEnabled(!library->isEmpty());
    }
    if (menu.isEmpty()) menu.addAction(tr("No other animal available"))->setEnabled(false);
    menu.exec(add_->mapToGlobal(QPoint(0, add_->height())));
}

void AnimalsPanel::refresh() {
    const int row = list_->currentRow();
    list_->clear();
    for (const QString& id : doc_->designSetup().moreAnimals) {
        const zm::Shape* s = doc_->shape(id);
        auto* item = new QListWidgetItem(s ? QString::fromStdString(s->name) : tr("%1 (closed: skipped)").arg(id), list_);
        item->setData(Qt::UserRole, id);
    }
    list_->setCurrentRow(std::min(row, list_->count() - 1));
    remove_->setEnabled(list_->currentRow() >= 0);
    const doc::DesignResult* r = doc_->result();
    if (!r || r->animals.empty()) {
        report_->setText(r ? tr("The result has one animal (%1).").arg(r->animalName) : QString());
        return;
    }
    QStringList lines;
    for (std::size_t k = 0; k < r->animals.size(); ++k) {
        const doc::AnimalReport& a = r->animals[k];
        lines << tr("%1. %2: E %3 → %4 after %5 generations; %6")
                     .arg(k + 1)
                     .arg(a.name, energyText(a.searchedEnergy), energyText(a.refinedEnergy))
                     .arg(a.generations)
                     .arg(a.correspondence);
    }
    report_->setText(tr("The result has %n animal(s):", nullptr, static_cast<int>(r->animals.size())) + QLatin1Char('\n') +
                     lines.join(QLatin1Char('\n')));
}

}  // namespace zm::gui
