#include "BatchDock.h"

#include "batch/Gallery.h"

#include <QComboBox>
#include <QDir>
#include <QFileInfo>
#include <QLabel>
#include <QListWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace zm::gui {

namespace {
constexpr int kRecordRole = Qt::UserRole + 1;

QString figureText(double v) { return std::isfinite(v) ? QString::number(v, 'g', 3) : QStringLiteral("–"); }
}  // namespace

BatchDock::BatchDock(QWidget* parent) : QDockWidget(tr("Batch"), parent) {
    setObjectName(QStringLiteral("batchDock"));
    auto* body = new QWidget(this);
    auto* layout = new QVBoxLayout(body);
    summary_ = new QLabel(tr("No batch open (File ▸ Open Batch…)"), body);
    summary_->setObjectName(QStringLiteral("batchSummary"));
    summary_->setWordWrap(true);
    sort_ = new QComboBox(body);
    sort_->setObjectName(QStringLiteral("batchSort"));
    for (const GalleryKey& k : galleryKeys())
        sort_->addItem(tr("Sort by %1").arg(QString::fromStdString(k.label)), QString::fromStdString(k.id));
    list_ = new QListWidget(body);
    list_->setObjectName(QStringLiteral("batchView"));
    list_->setViewMode(QListView::IconMode);
    list_->setIconSize(QSize(160, 120));
    list_->setGridSize(QSize(190, 190));
    list_->setResizeMode(QListView::Adjust);
    list_->setMovement(QListView::Static);
    list_->setWordWrap(true);
    layout->addWidget(summary_);
    layout->addWidget(sort_);
    layout->addWidget(list_, 1);
    setWidget(body);
    connect(sort_, &QComboBox::currentIndexChanged, this, [this] { fill(); });
    connect(list_, &QListWidget::itemDoubleClicked, this, [this](QListWidgetItem* item) { activate(list_->row(item)); });
}

bool BatchDock::openBatch(const QString& path, QString* error) {
    const QFileInfo info(path);
    const QString dir = info.isDir() ? info.absoluteFilePath() : info.absolutePath();
    try {
        zm::BatchManifest m = zm::readBatchManifest(dir.toStdString());
        if (m.records.empty()) {
            if (error) *error = tr("%1: no batch manifest (batch.json) there").arg(QDir(dir).filePath(QStringLiteral("batch.json")));
            return false;
        }
        manifest_ = std::move(m);
    } catch (const std::exception& e) {
        if (error) *error = QString::fromUtf8(e.what());
        return false;
    }
    folder_ = dir;
    summary_->setText(tr("%1: %2 pairs, %3 done, %4 failed, %5 pending")
                          .arg(QDir::toNativeSeparators(dir))
                          .arg(manifest_.records.size())
                          .arg(manifest_.count(PairRecord::Status::Done))
                          .arg(manifest_.count(PairRecord::Status::Failed))
                          .arg(manifest_.count(PairRecord::Status::Pending)));
    fill();
    return true;
}

void BatchDock::sortBy(const QString& key) {
    const int i = sort_->findData(key);
    if (i >= 0) sort_->setCurrentIndex(i);
}

void BatchDock::fill() {
    list_->clear();
    const std::string key = sort_->currentData().toString().toStdString();
    bool ascending = true;
    for (const GalleryKey& k : galleryKeys())
        if (k.id == key) ascending = k.ascending;
    std::vector<int> order(manifest_.records.size());
    std::iota(order.begin(), order.end(), 0);
    auto name = [&](int i) { return manifest_.records[static_cast<std::size_t>(i)].pair.name(); };
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        if (key == "name") return name(a) < name(b);
        const double x = galleryFigure(manifest_.records[static_cast<std::size_t>(a)], key);
        const double y = galleryFigure(manifest_.records[static_cast<std::size_t>(b)], key);
        if (std::isnan(x) != std::isnan(y)) return std::isnan(y);  // pairs without the figure last
        if (!std::isnan(x) && x != y) return ascending ? x < y : x > y;
        return name(a) < name(b);
    });
    for (int i : order) {
        const PairRecord& r = manifest_.records[static_cast<std::size_t>(i)];
        auto* item = new QListWidgetItem(list_);
        const QString title = QString::fromStdString(r.pair.baseName + " + " + r.pair.animalName);
        item->setData(kRecordRole, i);
        if (r.status == PairRecord::Status::Done) {
            item->setText(tr("%1\nE %2 · kept %3").arg(title, figureText(r.energy), figureText(r.quality.animalKept)));
            item->setIcon(QIcon(QDir(folder_).filePath(QString::fromStdString(r.picture))));
            item->setToolTip(tr("%1\nkernel score %2, coincidence %3, intrusion %4\nDouble-click to open it as a project")
                                 .arg(title, figureText(r.pair.kernelScore), figureText(r.quality.coincidence),
                                      figureText(r.quality.intrusion)));
        } else {
            item->setText(tr("%1\n%2").arg(title, QString::fromStdString(toString(r.status))));
            item->setToolTip(QString::fromStdString(r.error));
            item->setForeground(QColor(205, 55, 45));
        }
    }
}

void BatchDock::activate(int row) {
    QListWidgetItem* item = list_->item(row);
    if (!item) return;
    const PairRecord& r = manifest_.records.at(static_cast<std::size_t>(item->data(kRecordRole).toInt()));
    if (r.status != PairRecord::Status::Done) return;
    const QDir dir(folder_);
    emit pairActivated(QString::fromStdString(r.pair.base), QString::fromStdString(r.pair.animal),
                       dir.filePath(QString::fromStdString(r.mesh)), dir.filePath(QString::fromStdString(r.report)));
}

}  // namespace zm::gui
