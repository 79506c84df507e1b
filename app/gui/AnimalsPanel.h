#pragma once
// "Several animals" in the Design dock (paper Fig. 19a): the animals designed after the
// document's animal, each searched and refined against the base the earlier ones left
// (base scales frozen, base segments already taken excluded). Add from the project's
// shapes or the library's animals, remove, and — after a design — the per-animal report
// of the result. The list is part of the document (DesignSetup::moreAnimals): every
// change is one undoable step and the project file keeps it.
#include <QGroupBox>

class QLabel;
class QListWidget;
class QPushButton;
class QToolButton;

namespace zm::doc {
class ProjectDocument;
class ShapeCatalog;
struct ShapeSource;
}  // namespace zm::doc

namespace zm::gui {

class AnimalsPanel : public QGroupBox {
    Q_OBJECT
public:
    AnimalsPanel(doc::ProjectDocument* document, QWidget* parent = nullptr);
    /// Where library animals come from (not owned; may be null).
    void setCatalog(doc::ShapeCatalog* catalog) { catalog_ = catalog; }

    /// Adds a project shape (by id) as a further animal; false (with a log message) when
    /// it is no animal, is the document's animal or is in the list already.
    bool addAnimal(const QString& shapeId);
    /// Opens a library or file shape in the project when needed and adds it (one step).
    bool addAnimal(const doc::ShapeSource& source);
    bool removeAnimal(int index);
    QListWidget* list() const { return list_; }
    QLabel* report() const { return report_; }

private:
    void refresh();
    void showAddMenu();

    doc::ProjectDocument* doc_;
    doc::ShapeCatalog* catalog_ = nullptr;
    QListWidget* list_;
    QToolButton* add_;
    QPushButton* remove_;
    QLabel* report_;
};

}  // namespace zm::gui
