#pragma once
// Shape graphs of the Library's entries and their graph-kernel scores (Section 5.1,
// engine graph/ShapeKernel.h) against one entry, for "sort by similarity" in the Library
// dock. Graphs are built on a single background thread as entries arrive (≈0.1 s per
// default-library shape); scoring one reference against all entries is cheap (tens of µs
// per pair) and runs on the GUI thread when asked.
#include "graph/ShapeGraph.h"

#include <QObject>

#include <atomic>
#include <memory>
#include <vector>

class QThreadPool;

namespace zm::doc {
class ShapeCatalog;
}

namespace zm::gui {

class LibraryRanking : public QObject {
    Q_OBJECT
public:
    explicit LibraryRanking(doc::ShapeCatalog* catalog, QObject* parent = nullptr);
    ~LibraryRanking() override;

    /// The graph of catalogue entry `index`: null while pending or when the shape has no
    /// usable graph (failed() then tells).
    const ShapeGraph* graph(int index) const;
    bool failed(int index) const;
    /// Entries whose graph is still being built.
    int pending() const { return pending_; }

    /// The normalised kernel score of every catalogue entry against entry `reference`
    /// (1 for itself; NaN where a graph is missing). Empty when the reference has none.
    std::vector<double> scoresAgainst(int reference) const;

signals:
    /// A graph was built (or failed): scores may change.
    void graphsChanged();

private:
    struct Slot {
        std::shared_ptr<const ShapeGraph> graph;
        const void* shape = nullptr;  ///< the catalogue shape it was built from
        bool failed = false;
    };
    void schedule(int index);

    doc::ShapeCatalog* catalog_;
    std::vector<Slot> slots_;
    QThreadPool* pool_;
    std::shared_ptr<std::atomic<bool>> cancel_ = std::make_shared<std::atomic<bool>>(false);
    int pending_ = 0;
};

}  // namespace zm::gui
