#pragma once
// The Batch dock (File ▸ Open Batch): the manifest of a `zoomorph batch` folder
// (docs/batch.md) as a gallery — each pair's picture with its energy and animal kept,
// sortable by the gallery's figures (batch/Gallery.h); a failed pair shows its message.
// Double-clicking a designed pair asks the window to open it as a project with its result.
#include "batch/BatchManifest.h"

#include <QDockWidget>

class QComboBox;
class QLabel;
class QListWidget;

namespace zm::gui {

class BatchDock : public QDockWidget {
    Q_OBJECT
public:
    explicit BatchDock(QWidget* parent = nullptr);

    /// Reads FOLDER/batch.json (or the batch.json given). False, with the reason in
    /// `error` (naming the file), when it cannot; the dock keeps what it showed.
    bool openBatch(const QString& path, QString* error);
    QString folder() const { return folder_; }
    const zm::BatchManifest& manifest() const { return manifest_; }
    QListWidget* view() const { return list_; }
    /// Sorts by a gallery key ("energy", "kernelScore", ...), its better end first.
    void sortBy(const QString& key);
    /// What a double-click on the item of `row` does.
    void activate(int row);

signals:
    /// A designed pair to open: the --base and --animal it was designed from, its files.
    void pairActivated(const QString& base, const QString& animal, const QString& meshPath, const QString& reportPath);

private:
    void fill();

    QLabel* summary_;
    QComboBox* sort_;
    QListWidget* list_;
    QString folder_;
    zm::BatchManifest manifest_;
};

}  // namespace zm::gui
