#include "gui/LibraryDock.h"

#include "document/ShapeCatalog.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListView>
#include <QPushButton>
#include <QVBoxLayout>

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
    switch (role) {
        case Qt::DisplayRole: return e.name;
        case Qt::DecorationRole: return e.thumbnail.isNull() ? QVariant() : QVariant(e.thumbnail);
        case Qt::ToolTipRole:
            return tr("<b>%1</b><br>%2 · %3<br>%4 faces, %5 segments<br>%6%7")
                .arg(e.name.toHtmlEscaped(), roleName, e.category.isEmpty() ? tr("no category") : e.category.toHtmlEscaped())
                .arg(e.faces)
                .arg(e.segments)
                .arg(e.source.display().toHtmlEscaped(),
                     e.tags.isEmpty() ? QString() : tr("<br>tags: %1").arg(e.tags.join(QStringLiteral(", ")).toHtmlEscaped()));
        case RoleRole: return e.role == ShapeRole::Animal ? QStringLiteral("animal") : QStringLiteral("base");
        case CategoryRole: return e.category;
        case TagsRole: return e.tags;
        case SourceRole: return QVariant::fromValue(e.source);
        case KeyRole: return e.source.key();
        default: return {};
    }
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

bool LibraryFilter::filterAcceptsRow(int row, const QModelIndex& parent) const {
    const QModelIndex i = sourceModel()->index(row, 0, parent);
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
    if (catalog_->isLoading())
        status_->setText(tr("Generating the default library… %1 shapes so far").arg(catalog_->count()));
    else
        status_->setText(tr("%n shape(s)", nullptr, catalog_->count()));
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
