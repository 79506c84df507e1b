#include "gui/LibraryDock.h"

#include "gui/LibraryRanking.h"

#include "document/ShapeCatalog.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListView>
#include <QPushButton>
#include <QSettings>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace zm::gui {

// ---- LibraryModel

LibraryModel::LibraryModel(doc::ShapeCatalog* catalog, QObject* parent) : QAbstractListModel(parent), catalog_(catalog) {
    connect(catalog, &doc::ShapeCatalog::entryAdded, this, [this](int i) {
        beginInsertRows({}, i, i);
        endInsertRows();
    });
    connect(catalog, &doc::ShapeCatalog::entryChanged, this, [this](int i) { emit dataChanged(index(i), index(i)); });
}

int LibraryModel::rowCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : catalog_->count(); }

QVariant LibraryModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= catalog_->count()) return {};
    const doc::CatalogEntry& e = catalog_->entry(index.row());
    const QString roleName = e.role == ShapeRole::Animal ? tr("animal") : tr("base");
    const bool scored = reference_ >= 0 && index.row() < static_cast<int>(scores_.size());
    const double score = scored ? scores_[static_cast<std::size_t>(index.row())] : std::nan("");
    const bool isReference = scored && index.row() == reference_;
    // The score line of the label and the tooltip (Section 5.1 kernel, 1 = identical graphs).
    QString scoreText;
    if (isReference) scoreText = tr("reference");
    else if (scored) scoreText = std::isnan(score) ? tr("no score") : tr("score %1").arg(score, 0, 'f', 3);
    switch (role) {
        case Qt::DisplayRole: return scored ? e.name + QLatin1Char('\n') + scoreText : e.name;
        case Qt::DecorationRole: return e.thumbnail.isNull() ? QVariant() : QVariant(e.thumbnail);
        case Qt::ToolTipRole: {
            QString tip = tr("<b>%1</b><br>%2 · %3<br>%4 faces, %5 segments<br>%6%7")
                              .arg(e.name.toHtmlEscaped(), roleName,
                                   e.category.isEmpty() ? tr("no category") : e.category.toHtmlEscaped())
                              .arg(e.faces)
                              .arg(e.segments)
                              .arg(e.source.display().toHtmlEscaped(),
                                   e.tags.isEmpty() ? QString() : tr("<br>tags: %1").arg(e.tags.join(QStringLiteral(", ")).toHtmlEscaped()));
            if (scored && !isReference)
                tip += tr("<br>graph-kernel score against %1: %2")
                           .arg(catalog_->entry(reference_).name.toHtmlEscaped(),
                                std::isnan(score) ? tr("not available") : QString::number(score, 'f', 4));
            return tip;
        }
        case ScoreRole: return scored && !std::isnan(score) ? QVariant(score) : QVariant();
        case ReferenceRole: return isReference;
        case NameRole: return e.name;
        case RoleRole: return e.role == ShapeRole::Animal ? QStringLiteral("animal") : QStringLiteral("base");
        case CategoryRole: return e.category;
        case TagsRole: return e.tags;
        case SourceRole: return QVariant::fromValue(e.source);
        case KeyRole: return e.source.key();
        default: return {};
    }
}

void LibraryModel::setScores(std::vector<double> scores, int reference) {
    scores_ = std::move(scores);
    reference_ = scores_.empty() ? -1 : reference;
    if (rowCount() > 0) emit dataChanged(index(0), index(rowCount() - 1));
}

// ---- LibraryFilter

void LibraryFilter::setText(const QString& text) {
    text_ = text.trimmed();
    invalidateFilter();
}
void LibraryFilter::setRole(const QString& role) {
    role_ = role;
    invalidateFilter();
}
void LibraryFilter::setCategory(const QString& category) {
    category_ = category;
    invalidateFilter();
}

void LibraryFilter::setSortByScore(bool on) {
    byScore_ = on;
    invalidate();
    sort(0);
}

bool LibraryFilter::lessThan(const QModelIndex& left, const QModelIndex& right) const {
    if (byScore_) {
        const bool rl = left.data(LibraryModel::ReferenceRole).toBool(), rr = right.data(LibraryModel::ReferenceRole).toBool();
        if (rl != rr) return rl;
        const QVariant sl = left.data(LibraryModel::ScoreRole), sr = right.data(LibraryModel::ScoreRole);
        if (sl.isValid() != sr.isValid()) return sl.isValid();
        if (sl.isValid() && sl.toDouble() != sr.toDouble()) return sl.toDouble() > sr.toDouble();
    }
    const QString nl = left.data(LibraryModel::NameRole).toString(), nr = right.data(LibraryModel::NameRole).toString();
    // Score ties break by name as the engine's rankings do (plain order), so the order is
    // that of `zoomorph rank`; the name sort is the reader's (locale, case-insensitive).
    if (byScore_) return nl < nr;
    const int c = QString::localeAwareCompare(nl.toLower(), nr.toLower());
    return c != 0 ? c < 0 : nl < nr;
}

bool LibraryFilter::filterAcceptsRow(int row, const QModelIndex& parent) const {
    const QModelIndex i = sourceModel()->index(row, 0, parent);
    if (byScore_ && i.data(LibraryModel::ReferenceRole).toBool()) return true;  // keep the reference in sight
    if (!role_.isEmpty() && i.data(LibraryModel::RoleRole).toString() != role_) return false;
    if (!category_.isEmpty() && i.data(LibraryModel::CategoryRole).toString() != category_) return false;
    if (text_.isEmpty()) return true;
    const QStringList haystack = QStringList{i.data(Qt::DisplayRole).toString(), i.data(LibraryModel::CategoryRole).toString()} +
                                 i.data(LibraryModel::TagsRole).toStringList();
    for (const QString& word : text_.split(QLatin1Char(' '), Qt::SkipEmptyParts)) {
        bool found = false;
        for (const QString& h : haystack) found = found || h.contains(word, Qt::CaseInsensitive);
        if (!found) return false;
    }
    return true;
}

// ---- LibraryDock

LibraryDock::LibraryDock(doc::ShapeCatalog* catalog, QWidget* parent)
    : QDockWidget(tr("Library"), parent), catalog_(catalog) {
    setObjectName(QStringLiteral("libraryDock"));
    model_ = new LibraryModel(catalog, this);
    filter_ = new LibraryFilter(this);
    filter_->setSourceModel(model_);
    filter_->setDynamicSortFilter(true);
    filter_->sort(0);
    ranking_ = new LibraryRanking(catalog, this);

    auto* w = new QWidget(this);
    auto* v = new QVBoxLayout(w);
    search_ = new QLineEdit(w);
    search_->setObjectName(QStringLiteral("librarySearch"));
    search_->setPlaceholderText(tr("Search by name, category or tag…"));
    search_->setClearButtonEnabled(true);
    v->addWidget(search_);

    auto* filters = new QHBoxLayout;
    role_ = new QComboBox(w);
    role_->setObjectName(QStringLiteral("libraryRoleFilter"));
    role_->addItem(tr("All roles"), QString());
    role_->addItem(tr("Bases"), QStringLiteral("base"));
    role_->addItem(tr("Animals"), QStringLiteral("animal"));
    category_ = new QComboBox(w);
    category_->setObjectName(QStringLiteral("libraryCategoryFilter"));
    category_->addItem(tr("All categories"), QString());
    filters->addWidget(role_);
    filters->addWidget(category_, 1);
    v->addLayout(filters);
    sort_ = new QComboBox(w);
    sort_->setObjectName(QStringLiteral("librarySort"));
    sort_->addItem(tr("Sort by name"), int(SortMode::Name));
    sort_->addItem(tr("Most similar to the base"), int(SortMode::SimilarToBase));
    sort_->addItem(tr("Most similar to the animal"), int(SortMode::SimilarToAnimal));
    sort_->setToolTip(tr("Order the shapes by name, or by the graph-kernel similarity of their part structure to the "
                         "shape chosen as base or animal (Section 5.1: similar pairs make good designs)"));
    v->addWidget(sort_);

    view_ = new QListView(w);
    view_->setObjectName(QStringLiteral("libraryView"));
    view_->setModel(filter_);
    view_->setViewMode(QListView::IconMode);
    view_->setIconSize(QSize(128, 96));
    view_->setGridSize(QSize(144, 124));
    view_->setResizeMode(QListView::Adjust);
    view_->setMovement(QListView::Static);
    view_->setUniformItemSizes(true);
    view_->setWordWrap(true);
    view_->setSelectionMode(QAbstractItemView::SingleSelection);
    v->addWidget(view_, 1);

    auto* buttons = new QHBoxLayout;
    use_ = new QPushButton(tr("Use in design"), w);
    use_->setObjectName(QStringLiteral("libraryUseButton"));
    use_->setToolTip(tr("Make the selected shape the base or the animal (by its role). Double-click does the same."));
    use_->setEnabled(false);
    auto* import = new QPushButton(QIcon(QStringLiteral(":/icons/import.svg")), tr("Import mesh…"), w);
    import->setObjectName(QStringLiteral("libraryImportButton"));
    import->setToolTip(tr("Read a mesh file (OFF, OBJ, PLY, STL, glTF) with its sidecars into the library"));
    buttons->addWidget(use_);
    buttons->addWidget(import);
    v->addLayout(buttons);
    status_ = new QLabel(w);
    status_->setObjectName(QStringLiteral("libraryStatus"));
    status_->setWordWrap(true);
    v->addWidget(status_);
    setWidget(w);

    connect(search_, &QLineEdit::textChanged, filter_, &LibraryFilter::setText);
    connect(role_, &QComboBox::currentIndexChanged, this, [this] { filter_->setRole(role_->currentData().toString()); });
    connect(category_, &QComboBox::currentIndexChanged, this,
            [this] { filter_->setCategory(category_->currentData().toString()); });
    // Enter (activated) and double-click; using the same shape twice is harmless.
    connect(view_, &QListView::activated, this, [this] { useSelected(); });
    connect(view_, &QListView::doubleClicked, this, [this] { useSelected(); });
    connect(view_->selectionModel(), &QItemSelectionModel::currentChanged, this,
            [this](const QModelIndex& current) { use_->setEnabled(current.isValid()); });
    connect(use_, &QPushButton::clicked, this, &LibraryDock::useSelected);
    connect(import, &QPushButton::clicked, this, &LibraryDock::importRequested);
    connect(catalog, &doc::ShapeCatalog::entryAdded, this, [this] {
        updateCategories();
        updateStatus();
    });
    connect(catalog, &doc::ShapeCatalog::loadingFinished, this, &LibraryDock::updateStatus);
    // The sort is a setting: it survives restarts.
    setSortMode(static_cast<SortMode>(QSettings().value(QStringLiteral("library/sort"), int(SortMode::Name)).toInt()));
    connect(sort_, &QComboBox::currentIndexChanged, this, [this] {
        QSettings().setValue(QStringLiteral("library/sort"), int(sortMode()));
        updateScores();
    });
    connect(ranking_, &LibraryRanking::graphsChanged, this, &LibraryDock::updateScores);
    updateStatus();
}

void LibraryDock::setSortMode(SortMode mode) { sort_->setCurrentIndex(std::max(0, sort_->findData(int(mode)))); }

LibraryDock::SortMode LibraryDock::sortMode() const { return static_cast<SortMode>(sort_->currentData().toInt()); }

void LibraryDock::setDesignShapes(const doc::ShapeSource& base, const doc::ShapeSource& animal) {
    auto keyOf = [](const doc::ShapeSource& s) { return (s.isLibrary() ? s.name : s.path).isEmpty() ? QString() : s.key(); };
    const QString b = keyOf(base), a = keyOf(animal);
    if (b == baseKey_ && a == animalKey_) return;
    baseKey_ = b;
    animalKey_ = a;
    updateScores();
}

void LibraryDock::updateScores() {
    const SortMode mode = sortMode();
    const QString key = mode == SortMode::SimilarToBase ? baseKey_ : mode == SortMode::SimilarToAnimal ? animalKey_ : QString();
    int reference = -1;
    for (int i = 0; !key.isEmpty() && i < catalog_->count(); ++i)
        if (catalog_->entry(i).source.key() == key) reference = i;
    std::vector<double> scores = reference >= 0 ? ranking_->scoresAgainst(reference) : std::vector<double>{};
    const bool byScore = !scores.empty();
    // Room for the score line under the name.
    view_->setGridSize(QSize(144, byScore ? 144 : 124));
    model_->setScores(std::move(scores), reference);
    if (byScore != filter_->sortByScore()) filter_->setSortByScore(byScore);
    else filter_->invalidate();
    updateStatus();
}

void LibraryDock::updateCategories() {
    QStringList cats;
    for (int i = 0; i < catalog_->count(); ++i) {
        const QString c = catalog_->entry(i).category;
        if (!c.isEmpty() && !cats.contains(c)) cats << c;
    }
    cats.sort();
    for (const QString& c : cats)
        if (category_->findData(c) < 0) category_->addItem(c, c);
}

void LibraryDock::updateStatus() {
    QString text = catalog_->isLoading() ? tr("Generating the default library… %1 shapes so far").arg(catalog_->count())
                                         : tr("%n shape(s)", nullptr, catalog_->count());
    const SortMode mode = sortMode();
    if (mode != SortMode::Name) {
        const int ref = model_->reference();
        if (ref >= 0)
            text += QLatin1Char('\n') + tr("Sorted by graph-kernel score against %1.").arg(catalog_->entry(ref).name);
        else if ((mode == SortMode::SimilarToBase ? baseKey_ : animalKey_).isEmpty())
            text += QLatin1Char('\n') + (mode == SortMode::SimilarToBase ? tr("Choose a base to sort by similarity to it.")
                                                                          : tr("Choose an animal to sort by similarity to it."));
        else if (ranking_->pending() > 0)
            text += QLatin1Char('\n') + tr("Computing shape graphs… (%n left)", nullptr, ranking_->pending());
        else
            text += QLatin1Char('\n') + tr("The chosen shape has no graph in the library: sorted by name.");
    }
    status_->setText(text);
}

bool LibraryDock::select(const doc::ShapeSource& source) {
    const int row = catalog_->indexOf(source);
    if (row < 0) return false;
    QModelIndex proxy = filter_->mapFromSource(model_->index(row));
    if (!proxy.isValid()) {
        search_->clear();
        role_->setCurrentIndex(0);
        category_->setCurrentIndex(0);
        proxy = filter_->mapFromSource(model_->index(row));
    }
    view_->setCurrentIndex(proxy);
    view_->scrollTo(proxy);
    return proxy.isValid();
}

void LibraryDock::useSelected() {
    const QModelIndex i = view_->currentIndex();
    if (!i.isValid()) return;
    emit shapeActivated(i.data(LibraryModel::SourceRole).value<doc::ShapeSource>());
}

}  // namespace zm::gui
