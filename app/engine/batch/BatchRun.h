#pragma once
// A batch of designs (`zoomorph batch`, docs/batch.md): every pair designed by the real
// `zoomorph design` — the engine's runDesign (run/DesignRun.h) — in a child process run
// by a PairExecutor, into OUT/<base>+<animal>/, the manifest OUT/batch.json + batch.csv
// rewritten atomically after every finished pair.
//
// Resume: the records of an existing OUT/batch.json are kept; a pair whose record is done
// (and whose mesh is still there) is skipped, a failed one is run again unless
// retryFailed is off, a pending one (never finished, or interrupted) is run. Pairs of the
// old manifest that are not asked for this time stay in it (and in the gallery).
//
// Stop: *stop >= 1 starts no further pair and waits for the ones in flight (they are
// recorded); *stop >= 2 also interrupts them (they stay pending). A pair that fails — a
// crash, a bad mesh, a plugin fault, a timeout — is recorded with its message; it never
// ends the batch. What ends it early is a manifest that cannot be written (IoError).
//
// Shapes labelled by the library's manifest.csv only (no NAME.shape.json): before the
// first design, each such shape of the pairs to run is annotated once (or an earlier run's
// annotation reused) into OUT/.annotations (batch/AutoAnnotation.h) and its designs get
// that annotation; the manifest lists them (annotatedShapes, and per pair autoAnnotated).
// A shape that cannot be annotated fails its pairs with the message, nothing else.
//
// A worker that dies with a pair (PairFinished::workerLost, an MPI rank gone silent) hands
// the pair back: it is run again, first of the remaining ones, by another worker; a pair
// whose worker died twice is recorded failed (it may be what kills them). When no worker
// is left, the remaining pairs stay pending (noWorkerLeft) for a re-run.
#include "batch/AutoAnnotation.h"
#include "batch/BatchManifest.h"
#include "batch/PairExecutor.h"

#include <atomic>
#include <functional>
#include <string>
#include <vector>

namespace zm {

struct BatchProgress {
    int finished = 0;   ///< pairs finished in this run (done or failed)
    int failed = 0;     ///< of them, failed
    int total = 0;      ///< pairs to run in this run (skipped ones not counted)
    int inFlight = 0;
    double elapsedSeconds = 0;
    double pairsPerMinute = 0;   ///< finished / elapsed (0 before the first)
    double secondsLeft = -1;     ///< estimate from the rate; -1 before the first pair ends
    const PairRecord* last = nullptr;  ///< the pair that just finished (null for the start line)
};
/// "[batch] 3/10 pairs (1 failed), 2 running, 1.5 pairs/min, 4m40s left".
std::string progressText(const BatchProgress& p);

struct BatchOptions {
    std::string outDir;
    std::string zoomorph;                    ///< the program run for each pair
    std::string source;                      ///< recorded in the manifest
    std::vector<std::string> designOptions;  ///< appended to every `zoomorph design`
    int threadsPerDesign = 0;                ///< --threads of each design (0: its default)
    double timeoutSeconds = 3600;            ///< per pair
    bool retryFailed = true;
    const std::atomic<int>* stop = nullptr;
    std::function<void(const BatchProgress&)> progress;
    std::function<void(const AutoAnnotationResult&)> annotated;  ///< once per auto-annotated shape
};

struct BatchSummary {
    int asked = 0;     ///< pairs in the list
    int skipped = 0;   ///< already done
    int ran = 0, done = 0, failed = 0;  ///< of this run
    int pending = 0;   ///< left for a re-run (stopped, interrupted)
    bool stopped = false;
    bool noWorkerLeft = false;  ///< every worker was lost with pairs to do (they stay pending)
    int workersLost = 0;        ///< tasks handed back by an executor whose worker died
    double seconds = 0;
    BatchManifest manifest;  ///< as written last
};

/// Runs the pairs (above), holding OUT/.batch.lock (batch/BatchLock.h). Throws IoError when
/// another batch runs in OUT, when OUT or the manifest cannot be written,
/// InputError when an existing OUT/batch.json is not a batch manifest.
BatchSummary runBatch(const std::vector<BatchPair>& pairs, PairExecutor& executor, const BatchOptions& options);

}  // namespace zm
