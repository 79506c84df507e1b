#pragma once
// The indexed shape library: a folder of shapes (catalog/LibraryScan.h) with an SQLite
// index DIR/.zoomorph-index.sqlite holding, per shape, its files' stamps, role,
// category, tags, up axis, face/vertex/segment counts, its shape graph (Section 5.1,
// graph/ShapeGraphJson.h), a PNG thumbnail rendered headless, and the normalised kernel
// score of every pair of shapes (graph/ShapeKernel.h) for ranking (Section 5).
//
// Updating (update()):
//  1. Scan the folder. Rows of shapes whose mesh is gone are deleted (with their scores).
//  2. For each mesh in path order: if its stamps equal the stored ones, nothing is read.
//     Otherwise the shape is loaded (loadShape with sidecars), its role/category/up
//     taken from NAME.shape.json or else from manifest.csv (a shape with neither is
//     skipped with a message), its graph built and its thumbnail rendered, and the row
//     written with its old scores deleted. A file that fails to load is recorded with the
//     reason (a warning naming the file) and indexing goes on; the failure is not retried
//     until one of its files changes.
//  3. Scores: each not-yet-scored shape, in turn, against every scored shape.
// Each shape of step 2 and each shape's scores in step 3 is one transaction, so the index
// is consistent after any interruption (Ctrl-C through `cancel`, checked between shapes;
// a crash; a full disk) and the next update resumes where it stopped. Invariant at every
// commit: every pair of rows with scored = 1 has a score computed from their current
// graphs. A change of kernel parameters re-scores everything; a change of the graph
// definition (ShapeGraph::kFormatVersion or kGraphAlgorithmVersion) rebuilds every graph.
//
// Shapes whose up axis is unknown ("?" in the manifest) get the axis suggested by
// annotate/UprightEstimate.h (or +y with estimateUnknownUp = false), with a warning.
#include "catalog/LibraryScan.h"
#include "catalog/Thumbnail.h"
#include "graph/Ranking.h"
#include "graph/ShapeGraph.h"
#include "graph/ShapeKernel.h"

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace zm {

namespace sql {
class Database;
}

/// Bumped when buildShapeGraph's attributes change meaning: stored graphs are rebuilt.
inline constexpr int kGraphAlgorithmVersion = 2;  // 2: unknown up axes estimated

struct IndexedShape {
    std::int64_t id = 0;
    std::string name;       ///< relative path without extension
    std::string meshPath;   ///< relative to the library folder
    ShapeRole role = ShapeRole::Base;
    std::string category;
    std::vector<std::string> tags;
    std::string up;         ///< "+y", ...
    std::string labelSource;  ///< "annotations" or "manifest"
    bool upKnown = true;    ///< false when the up axis was suggested or assumed
    int faces = 0, vertices = 0, segments = 0;
    ShapeGraph graph;
    std::vector<std::string> warnings;  ///< from loading (annotation consistency, repairs)
    bool scored = false;
};

struct IndexProgress {
    enum class Stage { Shapes, Scores };
    Stage stage = Stage::Shapes;
    int index = 0;  ///< 1-based
    int total = 0;
    std::string name;
};

struct IndexMessage {
    enum class Kind { Skipped, Failed, Warning };
    Kind kind = Kind::Warning;
    std::string file;     ///< relative path of the file concerned
    std::string message;
};

struct IndexOptions {
    ShapeKernelParameters kernel;
    ThumbnailOptions thumbnail;
    std::function<void(const IndexProgress&)> progress;  ///< called before each shape / score row
    const std::atomic<bool>* cancel = nullptr;           ///< set → stop at the next shape
    bool estimateUnknownUp = true;                       ///< '?' in the manifest: suggest an axis
};

struct IndexReport {
    int meshes = 0;      ///< mesh files found
    int added = 0, updated = 0, unchanged = 0, removed = 0, skipped = 0, failed = 0;
    int scoredShapes = 0;      ///< shapes whose scores were computed in this run
    long long pairsScored = 0;
    int indexed = 0;     ///< rows in the index afterwards
    bool interrupted = false;
    double seconds = 0;
    double shapeSeconds = 0, scoreSeconds = 0;
    std::vector<std::string> addedNames, updatedNames, removedNames;
    std::vector<IndexMessage> messages;
};

class LibraryIndex {
public:
    /// DIR/.zoomorph-index.sqlite
    static std::string indexPath(const std::string& dir);
    static bool exists(const std::string& dir);

    enum class Mode { Update, ReadOnly };
    /// Update: creates the index if missing. ReadOnly: throws IoError (saying to run
    /// `zoomorph library index DIR`) when there is none. Throws IoError when `dir` is
    /// not a folder or the index is unreadable or from a newer version. `indexFile`
    /// overrides DIR/.zoomorph-index.sqlite (for read-only library folders).
    explicit LibraryIndex(const std::string& dir, Mode mode = Mode::Update, const std::string& indexFile = "");
    ~LibraryIndex();
    LibraryIndex(const LibraryIndex&) = delete;
    LibraryIndex& operator=(const LibraryIndex&) = delete;

    const std::string& folder() const { return dir_; }
    const std::string& file() const { return file_; }

    /// Brings the index up to date with the folder (see above). Precondition: Mode::Update.
    IndexReport update(const IndexOptions& options = {});

    /// Every indexed shape by name (graphs included, thumbnails not).
    std::vector<IndexedShape> shapes() const;
    std::optional<IndexedShape> shape(const std::string& name) const;
    /// PNG bytes of the thumbnail (empty when none).
    std::vector<std::uint8_t> thumbnail(const std::string& name) const;
    /// Kernel parameters the scores were computed with (defaults for a new index).
    ShapeKernelParameters kernelParameters() const;
    /// The stored scores of every indexed shape (NaN for pairs not yet scored).
    ScoreTable scoreTable() const;
    /// Names of shapes whose files changed (or appeared/disappeared) since indexing.
    std::vector<std::string> staleShapes() const;
    /// Checks the index: SQLite integrity and foreign keys, every stored graph parses,
    /// every score in [0, 1], and the scoring invariant (every pair of scored shapes has
    /// exactly one score). Returns the problems found (empty = consistent).
    std::vector<std::string> verify() const;

private:
    std::string dir_;
    std::string file_;
    std::unique_ptr<sql::Database> db_;
};

std::string toString(IndexMessage::Kind kind);

}  // namespace zm
