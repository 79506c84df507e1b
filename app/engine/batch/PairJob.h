#pragma once
// One pair of a batch as a `zoomorph design` child process: its command line, its output
// folder OUT/<name>/ (result.ply, report.json, render.png, design.log), and the record
// made from how it ended. Running each pair in its own process is what makes a batch
// robust: a crash, a plugin fault or a hang (the timeout) ends only that pair.
#include "batch/BatchManifest.h"
#include "batch/Subprocess.h"

#include <string>
#include <vector>

namespace zm {

struct PairFiles {
    std::string folder;  ///< OUT/<name>
    std::string mesh, report, picture, log;  ///< absolute (or as OUT was given)
};
PairFiles pairFiles(const std::string& outDir, const BatchPair& pair);

/// `zoomorph design --base B --animal A -o result.ply --report report.json --render
/// render.png [--base-seg S --base-annotations J] [--animal-seg S --animal-annotations J]
/// [--threads T] DESIGN OPTIONS...`; the annotation files when the batch made them for a
/// side (BatchPair), --threads T when T > 0 and the options do not give --threads already.
std::vector<std::string> designCommand(const std::string& zoomorph, const BatchPair& pair, const PairFiles& files,
                                       const std::vector<std::string>& designOptions, int threads);

/// Empties the pair's folder (no report of an earlier attempt can be mistaken for this
/// one's) and creates it. Throws IoError naming the folder.
void preparePairFolder(const PairFiles& files);

/// The record of a finished `zoomorph design`: Done with the report's energy, terms and
/// quality when it exited 0 and its mesh and report read back and the mesh has no errors
/// (geometry/MeshValidation.h); Failed with the reason otherwise; Pending again when it was
/// interrupted (exit 130), so that a re-run does it. Never throws for a bad pair.
void completeRecord(PairRecord& record, const ProcessResult& result, const std::string& outDir);

/// Now in UTC, ISO 8601 ("2026-12-23T22:41:07Z").
std::string utcNow();

}  // namespace zm
