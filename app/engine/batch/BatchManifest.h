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
};

std::string toString(PairRecord::Status s);

struct BatchManifest {
    static constexpr int kFormatVersion = 1;
    std::string source;                     ///< "--library DIR --top K" or "--pairs FILE"
    std::vector<std::string> designOptions; ///< passed to every `zoomorph design`
    std::vector<PairRecord> records;        ///< in pair order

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
