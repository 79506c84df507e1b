#pragma once
// The Library dock: thumbnails of the default library and imported meshes, a search box,
// filters by role and category; "Use in design" (or double-click / Enter) makes the
// shape the base or the animal according to its role; "Import mesh…" asks the window to
// import a file.
//
// Sorting: by name, or by graph-kernel score (Section 5.1) against the shape selected as
// the base or as the animal of the design — the paper's suggestion of similar candidates.
// The scores show under each name and in the tooltip; the reference shape stays first
// and visible whatever the filters say. Graphs are built off the GUI thread
// (LibraryRanking.h); entries without a graph yet sort last by name.
#include <QAbstractListModel>
#include <QDockWidget>
#include <QSortFilterProxyModel>

#include <vector>

class QComboBox;
class QLabel;
class QLineEdit;
class QListView;
class QPushButton;

namespace zm::doc {
class ShapeCatalog;
struct ShapeSource;
}  // namespace zm::doc

namespace zm::gui {

class LibraryModel : public QAbstractListModel {
    Q_OBJECT
public:
    enum Roles { RoleRole = Qt::UserRole + 1, CategoryRole, TagsRole, SourceRole, KeyRole, ScoreRole, ReferenceRole, NameRole };
    explicit LibraryModel(doc::ShapeCatalog* catalog, QObject* parent = nullptr);
    int rowCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;

    /// Kernel scores per catalogue entry against entry `reference` (NaN: none); empty
    /// scores (or reference -1) switch the score display off.
    void setScores(std::vector<double> scores, int reference);
    int reference() const { return reference_; }

private:
    doc::ShapeCatalog* catalog_;
    std::vector<double> scores_;
    int reference_ = -1;
};

class LibraryFilter : public QSortFilterProxyModel {
    Q_OBJECT
public:
    using QSortFilterProxyModel::QSortFilterProxyModel;
    void setText(const QString& text);
    void setRole(const QString& role);          ///< "" = all, "base", "animal"
    void setCategory(const QString& category);  ///< "" = all
    /// By score (ReferenceRole first, then ScoreRole decreasing, missing scores last,
    /// ties by name) or by name.
    void setSortByScore(bool on);
    bool sortByScore() const { return byScore_; }

protected:
    bool filterAcceptsRow(int row, const QModelIndex& parent) const override;
    bool lessThan(const QModelIndex& left, const QModelIndex& right) const override;

private:
    QString text_, role_, category_;
    bool byScore_ = false;
};

class LibraryRanking;

class LibraryDock : public QDockWidget {
    Q_OBJECT
public:
    enum class SortMode { Name, SimilarToBase, SimilarToAnimal };
    LibraryDock(doc::ShapeCatalog* catalog, QWidget* parent = nullptr);

    void setSortMode(SortMode mode);
    SortMode sortMode() const;
    QComboBox* sortBox() const { return sort_; }
    LibraryRanking* ranking() const { return ranking_; }
    /// The shapes chosen as base and animal (references of the similarity sorts; an
    /// empty source: none).
    void setDesignShapes(const doc::ShapeSource& base, const doc::ShapeSource& animal);

    QListView* view() const { return view_; }
    LibraryFilter* filter() const { return filter_; }
    /// Selects the entry of a source (clearing filters that hide it); false if absent.
    bool select(const doc::ShapeSource& source);
    /// Activates (uses in the design) the selected entry.
    void useSelected();

signals:
    void shapeActivated(const zm::doc::ShapeSource& source);
    void importRequested();

private:
    void updateCategories();
    void updateStatus();
    void updateScores();

    doc::ShapeCatalog* catalog_;
    LibraryModel* model_;
    LibraryFilter* filter_;
    QLineEdit* search_;
    QComboBox* role_;
    QComboBox* category_;
    QComboBox* sort_;
    LibraryRanking* ranking_;
    QString baseKey_, animalKey_;  ///< ShapeSource::key() of the design's shapes
    QListView* view_;
    QPushButton* use_;
    QLabel* status_;
};

}  // namespace zm::gui
