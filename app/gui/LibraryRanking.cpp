#include "gui/LibraryRanking.h"

#include "document/Log.h"
#include "document/ShapeCatalog.h"

#include "graph/ShapeKernel.h"

#include <QMetaObject>
#include <QPointer>
#include <QThreadPool>

#include <cmath>
#include <limits>

namespace zm::gui {

LibraryRanking::LibraryRanking(doc::ShapeCatalog* catalog, QObject* parent)
    : QObject(parent), catalog_(catalog), pool_(new QThreadPool(this)) {
    pool_->setMaxThreadCount(1);  // one core for graphs; the other stays with the GUI and jobs
    connect(catalog, &doc::ShapeCatalog::entryAdded, this, &LibraryRanking::schedule);
    connect(catalog, &doc::ShapeCatalog::entryChanged, this, &LibraryRanking::schedule);
    for (int i = 0; i < catalog->count(); ++i) schedule(i);
}

LibraryRanking::~LibraryRanking() {
    cancel_->store(true);
    pool_->clear();
    pool_->waitForDone();
}

void LibraryRanking::schedule(int index) {
    if (index < 0 || index >= catalog_->count()) return;
    if (static_cast<int>(slots_.size()) <= index) slots_.resize(static_cast<std::size_t>(index) + 1);
    const std::shared_ptr<const zm::Shape> shape = catalog_->entry(index).shape;
    Slot& slot = slots_[static_cast<std::size_t>(index)];
    if (!shape || slot.shape == shape.get()) return;  // a thumbnail update: same shape, same graph
    slot = Slot{};
    slot.shape = shape.get();
    ++pending_;
    auto cancel = cancel_;
    QPointer<LibraryRanking> self(this);
    pool_->start([self, cancel, shape, index] {
        if (cancel->load()) return;
        std::shared_ptr<const ShapeGraph> graph;
        QString error;
        try {
            graph = std::make_shared<const ShapeGraph>(buildShapeGraph(*shape));
        } catch (const std::exception& e) {
            error = QString::fromUtf8(e.what());
        }
        if (cancel->load()) return;
        QMetaObject::invokeMethod(
            self.data(),
            [self, shape, index, graph, error] {
                if (!self) return;
                --self->pending_;
                if (index >= static_cast<int>(self->slots_.size())) return;
                Slot& s = self->slots_[static_cast<std::size_t>(index)];
                if (s.shape != shape.get()) return;  // replaced meanwhile; its own job follows
                s.graph = graph;
                s.failed = !graph;
                if (!graph)
                    doc::Log::warning(tr("No shape graph for %1 (it is left out of similarity sorting): %2")
                                          .arg(QString::fromStdString(shape->name), error));
                emit self->graphsChanged();
            },
            Qt::QueuedConnection);
    });
}

const ShapeGraph* LibraryRanking::graph(int index) const {
    if (index < 0 || index >= static_cast<int>(slots_.size())) return nullptr;
    return slots_[static_cast<std::size_t>(index)].graph.get();
}

bool LibraryRanking::failed(int index) const {
    return index >= 0 && index < static_cast<int>(slots_.size()) && slots_[static_cast<std::size_t>(index)].failed;
}

std::vector<double> LibraryRanking::scoresAgainst(int reference) const {
    const ShapeGraph* ref = graph(reference);
    if (!ref) return {};
    // Prepare each graph once (as the engine's scoreTable does); k̂(G, H) of Section 5.1.
    const ShapeKernelParameters params;
    const WalkKernelSpec spec = params.spec();
    const PreparedGraph r = prepareGraph(kernelGraph(*ref), spec);
    std::vector<double> out(static_cast<std::size_t>(catalog_->count()), std::numeric_limits<double>::quiet_NaN());
    for (int i = 0; i < catalog_->count(); ++i) {
        if (i == reference) {
            out[static_cast<std::size_t>(i)] = 1.0;
            continue;
        }
        if (const ShapeGraph* g = graph(i))
            out[static_cast<std::size_t>(i)] = normalizedWalkKernel(r, prepareGraph(kernelGraph(*g), spec), spec);
    }
    return out;
}

}  // namespace zm::gui
