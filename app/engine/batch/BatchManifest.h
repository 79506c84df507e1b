#pragma once
// The manifest of a batch: OUT/batch.json and OUT/batch.csv (docs/batch.md, "manifest"),
// one record per pair with its status, kernel score, energy terms, the quality figures of
// its design report, times and, for a failed pair, the message. Both files are rewritten
// atomically (io/AtomicFile.h) after every finished pair, so a killed batch loses at most
// the pairs in flight; a re-run reads batch.json and skips the pairs that are done.
#include "batch/BatchPair.h"

#include "quality/DesignQuality.h"

#include <string>
#include <utility>
#include <vector>

namespace zm {

struct PairRecord {
    enum class Status { Pending, Done, Failed };
    BatchPair pair;
    Status status = Status::Pending;
    std::string error;         ///< why it failed (the design's last message, or the exit/timeout)
    std::string worker;        ///< who ran it: "local 2", "rank 1"
    double seconds = 0;        ///< wall time of the `zoomorph design` process
    std::string finishedAt;    ///< UTC, ISO 8601
    // From the design report (Done only):
    double energy = 0;         ///< total after refinement
    std::vector<std::pair<std::string, double>> terms;  ///< per-term values after refinement
    DesignQuality quality;
    int faces = 0;
    double searchSeconds = 0, refineSeconds = 0, mergeSeconds = 0;
    // Files, relative to the batch folder:
    std::string mesh, report, picture, log;
    /// Names of the pair's shapes designed with an annotation the batch made (shapes
    /// labelled by manifest.csv only, batch/AutoAnnotation.h).
    std::vector<std::string> autoAnnotated;
};

/// A shape the batch annotated itself before designing it (batch/AutoAnnotation.h).
struct AnnotatedShape {
    std::string shape;         ///< the index's name ("381")
    std::string mesh;          ///< the mesh file (in the library; never written to)
    std::string annotations;   ///< NAME.shape.json made by the batch, relative to the batch folder
    std::string segmentation;  ///< the NAME.seg passed with it, relative to the batch folder
    ShapeRole role = ShapeRole::Base;
    std::string category;
    std::string up;            ///< the up axis used ("+y")
    bool upSuggested = false;  ///< '?' in manifest.csv: the axis the annotation suggested
    bool segmentationKept = false;  ///< the mesh's own NAME.seg / NAME_0.seg (else an SDF segmentation)
    int segments = 0;
    bool rigged = false;       ///< animals: skeleton and bone-heat weights
    double seconds = 0;        ///< annotation time when it was made
    std::string madeAt;        ///< UTC
    std::string error;         ///< why it could not be annotated (its pairs failed with it)
};

std::string toString(PairRecord::Status s);

struct BatchManifest {
    static constexpr int kFormatVersion = 1;
    std::string source;                     ///< "--library DIR --top K" or "--pairs FILE"
    std::vector<std::string> designOptions; ///< passed to every `zoomorph design`
    std::vector<PairRecord> records;        ///< in pair order
    std::vector<AnnotatedShape> annotatedShapes;  ///< by first use; one per shape

    /// The shape named `shape` of annotatedShapes, or nullptr.
    AnnotatedShape* annotated(const std::string& shape);
    /// The record named `name` (BatchPair::name()), or nullptr.
    PairRecord* find(const std::string& name);
    int count(PairRecord::Status s) const;
};

/// OUT/batch.json
std::string batchManifestPath(const std::string& outDir);
/// Writes OUT/batch.json and OUT/batch.csv atomically. Throws IoError naming the file.
void writeBatchManifest(const std::string& outDir, const BatchManifest& m);
/// Reads OUT/batch.json; an empty manifest when there is none. Throws InputError naming the
/// file when it is not a batch manifest.
BatchManifest readBatchManifest(const std::string& outDir);

/// The manifest as JSON and as CSV (one header line, one line per record).
std::string manifestJsonText(const BatchManifest& m);
std::string manifestCsvText(const BatchManifest& m);

}  // namespace zm
