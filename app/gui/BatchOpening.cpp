// MainWindow's File ▸ Open Batch and the opening of one of its pairs (gui/BatchDock.h,
// docs/batch.md): kept out of MainWindow.cpp, which is long enough.
#include "gui/BatchDock.h"
#include "gui/MainWindow.h"

#include "document/BatchPairResult.h"
#include "document/Log.h"
#include "document/ProjectDocument.h"

#include <QFileDialog>

namespace zm::gui {

bool MainWindow::openBatch(const QString& path) {
    QString where = path;
    if (where.isEmpty())
        where = QFileDialog::getExistingDirectory(this, tr("Open a batch folder (zoomorph batch -o FOLDER)"));
    if (where.isEmpty()) return false;
    QString error;
    if (!batch_->openBatch(where, &error)) {
        showError(tr("Open batch"), error);
        return false;
    }
    raiseDock(QStringLiteral("batch"));
    doc::Log::info(tr("Opened the batch %1 (%2 pairs).").arg(batch_->folder()).arg(batch_->manifest().records.size()));
    return true;
}

bool MainWindow::openBatchPair(const QString& base, const QString& animal, const QString& meshPath, const QString& reportPath) {
    if (!newProject()) return false;
    if (!useShape(base, false) || !useShape(animal, true)) return false;
    try {
        doc_->setResult(doc::designResultFromFiles(meshPath.toStdString(), reportPath.toStdString(), doc_->baseId(),
                                                   doc_->animalId()));
    } catch (const std::exception& e) {
        showError(tr("Open batch pair"), QString::fromUtf8(e.what()));
        return false;
    }
    doc::Log::info(tr("Opened %1 + %2 with its batch result %3.").arg(base, animal, meshPath));
    return true;
}

}  // namespace zm::gui
