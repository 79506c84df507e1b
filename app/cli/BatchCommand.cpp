// `zoomorph batch (--library DIR [--top K] | --pairs FILE [--library DIR]) -o OUT [--jobs N]
//                 [--threads T] [--timeout S] [--no-retry] [--mpi] [-- DESIGN OPTIONS...]`
// Designs many pairs (docs/batch.md): the K best of an indexed library by kernel score, or
// the pairs of a file, each through `zoomorph design` (the engine's runDesign) in a child
// process, N at a time here or across the ranks of `mpirun ... --mpi`; OUT/<base>+<animal>/
// per pair, the manifest OUT/batch.json + batch.csv, the gallery OUT/index.html and
// OUT/contact-sheet.png. Re-running skips the pairs that are done. Ctrl-C: no new pairs,
// the ones in flight finish; Ctrl-C again interrupts them too.
#include "ArgParser.h"
#include "Commands.h"

#include "batch/BatchPair.h"
#include "batch/BatchRun.h"
#include "batch/BatchSheet.h"
#include "batch/Gallery.h"
#include "batch/LocalExecutor.h"
#include "core/Error.h"
#ifdef ZM_HAVE_MPI
#include "batchmpi/MpiBatch.h"
#endif

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>
#include <unistd.h>

namespace fs = std::filesystem;

namespace zm::cli {

namespace {
const char* kUsage =
    "usage: zoomorph batch (--library DIR [--top K] | --pairs FILE [--library DIR]) -o OUT [--jobs N] [--threads T]\n"
    "                      [--timeout SECONDS] [--no-retry] [--index FILE] [--mpi [--worker-timeout SECONDS]]\n"
    "                      [-- DESIGN OPTIONS...]";

std::atomic<int> gStop{0};

void onInterrupt(int) {
    const int level = gStop.fetch_add(1) + 1;
    const char* msg = level == 1 ? "\n[batch] Ctrl-C: no new pairs; waiting for the pairs in flight (Ctrl-C again interrupts them)\n"
                                 : "\n[batch] Ctrl-C again: interrupting the pairs in flight; they stay pending for a re-run\n";
    (void)!::write(STDERR_FILENO, msg, std::char_traits<char>::length(msg));
}

struct Invocation {
    ArgParser p;
    std::vector<std::string> designOptions;  ///< after "--"
};

Invocation parse(const Args& args) {
    Invocation in;
    const auto dash = std::find(args.begin(), args.end(), "--");
    in.designOptions.assign(dash == args.end() ? dash : dash + 1, args.end());
    in.p.option("library").option("top").option("pairs").option("output").option("jobs").option("threads")
        .option("timeout").option("index").option("worker-timeout").flag("no-retry").flag("mpi");
    in.p.parse(Args(args.begin(), dash));
    const ArgParser& p = in.p;
    if (!p.has("output") || !p.positionals().empty() || (!p.has("library") && !p.has("pairs"))) throw UsageError("", kUsage);
    if (p.has("top") && p.has("pairs")) throw UsageError("", "give --top (pairs from the ranking) or --pairs FILE, not both");
    if (p.has("worker-timeout") && !p.has("mpi")) throw UsageError("", "--worker-timeout applies to --mpi (MPI worker ranks)");
    for (const std::string& o : in.designOptions)
        for (const char* own : {"--base", "--animal", "--output", "-o", "--report", "--render", "--base-seg", "--animal-seg",
                                "--base-annotations", "--animal-annotations"})
            if (o == own || o.rfind(std::string(own) + "=", 0) == 0)
                throw UsageError("", "the design option " + o + " is the batch's own (it sets it for every pair)");
    return in;
}

std::vector<BatchPair> pairsFor(const ArgParser& p, std::string& source) {
    std::unique_ptr<LibraryIndex> index;
    if (p.has("library")) index = std::make_unique<LibraryIndex>(p.value("library"), LibraryIndex::Mode::ReadOnly, p.value("index"));
    if (p.has("pairs")) {
        std::vector<BatchPair> pairs = readPairsFile(p.value("pairs"));
        if (index) scorePairs(pairs, *index);
        source = "--pairs " + p.value("pairs");
        return pairs;
    }
    const int top = static_cast<int>(p.number("top", 10, 1, 1e9));
    source = "--library " + p.value("library") + " --top " + std::to_string(top);
    return rankedPairs(*index, top);
}

/// The program each pair runs: this very zoomorph.
std::string selfPath() {
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    if (ec) throw IoError("/proc/self/exe", "cannot find the zoomorph program to run each pair with: " + ec.message());
    return self.string();
}

/// Cores per design: the machine's cores over the designs that run on it at once.
int threadsPerDesign(const ArgParser& p, int designsOnThisMachine) {
    if (p.has("threads")) return static_cast<int>(p.number("threads", 1, 1, 64));
    const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    return std::max(1, cores / std::max(1, designsOnThisMachine));
}

void printProgress(const BatchProgress& x) {
    static const bool terminal = ::isatty(STDERR_FILENO);
    if (x.last) {
        const PairRecord& r = *x.last;
        if (terminal) std::cerr << "\r\033[K";
        std::cerr << "[batch] " << r.pair.name() << ": " << toString(r.status) << " in " << static_cast<int>(r.seconds) << " s"
                  << (r.worker.empty() ? "" : " (" + r.worker + ")") << (r.error.empty() ? "" : " — " + r.error) << "\n";
    }
    static bool first = true;
    if (terminal) std::cerr << "\r\033[K" << progressText(x) << std::flush;
    else if (x.last || first) std::cerr << progressText(x) << "\n";  // a log: a line per finished pair
    first = false;
}

int finish(const BatchSummary& s, const std::string& out) {
    if (::isatty(STDERR_FILENO)) std::cerr << "\n";
    writeGallery(out, s.manifest);
    const std::string sheet = writeContactSheet(out, s.manifest);
    std::cerr << "[batch] " << s.asked << " pairs: " << s.skipped << " already done, " << s.done << " designed, " << s.failed
              << " failed, " << s.pending << " pending; " << static_cast<int>(s.seconds) << " s\n"
              << "wrote " << (fs::path(out) / "batch.json").string() << ", batch.csv, index.html, " << sheet << "\n";
    if (s.failed) std::cerr << "note: failed pairs and their messages are in batch.csv; a re-run tries them again\n";
    if (s.stopped) {
        std::cerr << "zoomorph batch: stopped; run the same command again to do the " << s.pending << " pending pair(s)\n";
        return kExitInterrupted;
    }
    if (s.noWorkerLeft) {
        std::cerr << "zoomorph batch: every worker was lost; run the same command again to do the " << s.pending
                  << " pending pair(s)\n";
        return kExitIoError;
    }
    return kExitOk;
}

BatchOptions optionsFor(const Invocation& in, const std::string& source, int designsHere) {
    BatchOptions o;
    o.outDir = in.p.value("output");
    o.zoomorph = selfPath();
    o.source = source;
    o.designOptions = in.designOptions;
    o.threadsPerDesign = threadsPerDesign(in.p, designsHere);
    o.timeoutSeconds = in.p.number("timeout", 3600, 1, 1e7);
    o.retryFailed = !in.p.has("no-retry");
    o.stop = &gStop;
    o.progress = printProgress;
    o.annotated = [](const AutoAnnotationResult& r) { std::cerr << "[batch] " << autoAnnotationLine(r) << "\n"; };
    return o;
}

#ifdef ZM_HAVE_MPI
int runMpiBatch(const Invocation& in) {
    MpiSession session;
    // mpirun's default binding (to one core per rank for -n 1 and 2) pins each rank's designs to
    // one core: measured, 6 pairs took 45.0 s with -n 2 and 32.0 s with --bind-to none
    // (docs/benchmarks.md). Say so; the run goes on.
    if (const int cores = coresThisProcessMayUse();
        cores == 1 && std::thread::hardware_concurrency() > 1)
        std::cerr << ("[batch] warning: MPI rank " + std::to_string(session.rank()) +  // one write: ranks interleave
                      " may run on 1 core only (mpirun's default binding), so each design's threads share it; "
                      "run mpirun with --bind-to none\n")
                  << std::flush;
    if (session.rank() != 0) {
        runMpiWorker(session);
        return kExitOk;
    }
    std::string source;
    const std::vector<BatchPair> pairs = pairsFor(in.p, source);
    const int localJobs = static_cast<int>(in.p.number("jobs", 1, 0, 256));
    // Ranks on this node (OpenMPI says how many), each running one design at a time.
    const char* localSize = std::getenv("OMPI_COMM_WORLD_LOCAL_SIZE");
    const int designsHere = std::max(1, (localSize ? std::atoi(localSize) - 1 : session.size() - 1) + localJobs);
    const BatchOptions o = optionsFor(in, source, designsHere);
    const double workerTimeout = in.p.number("worker-timeout", 60, 1, 1e6);
    std::cerr << "[batch] MPI: " << session.size() << " rank(s), " << session.size() - 1 << " worker(s) + " << localJobs
              << " design(s) on rank 0; " << pairs.size() << " pairs into " << o.outDir << "\n";
    if (session.size() > 1)
        std::cerr << (MpiSession::recoveryEnabled()
                          ? "[batch] MPI: recovery on: a worker rank silent for " + std::to_string(static_cast<int>(workerTimeout)) +
                                " s is taken for dead and its pair run again elsewhere\n"
                          : std::string("[batch] MPI: a worker rank that dies ends the whole job (run mpirun with "
                                        "--enable-recovery to lose only its pair; a re-run resumes either way)\n"));
    int code = kExitOk;
    try {
        BatchSummary s;
        {
            const std::unique_ptr<PairExecutor> executor = makeMpiExecutor(session, localJobs, workerTimeout);
            s = zm::runBatch(pairs, *executor, o);
        }
        code = finish(s, o.outDir);
    } catch (const std::exception& e) {
        if (session.lostWorkers().empty()) throw;
        std::cerr << std::string("zoomorph batch: ") + e.what() + "\n";
        code = dynamic_cast<const IoError*>(&e) ? kExitIoError : kExitInputError;
    }
    if (!session.lostWorkers().empty()) {
        std::string ranks;
        for (int r : session.lostWorkers()) ranks += (ranks.empty() ? "" : ", ") + std::to_string(r);
        std::cerr << "[batch] MPI: lost worker rank(s) " + ranks + "; their pairs were handed to other workers\n";
        session.endWithoutFinalize(code);  // MPI_Finalize can wait forever after a lost rank (MpiBatch.h)
    }
    return code;
}
#endif
}  // namespace

int runBatch(const Args& args) {
    const Invocation in = parse(args);
    std::signal(SIGINT, onInterrupt);
    if (in.p.has("mpi")) {
#ifdef ZM_HAVE_MPI
        return runMpiBatch(in);
#else
        throw UsageError("", "this zoomorph was built without MPI (install libopenmpi-dev and rebuild)");
#endif
    }
    std::string source;
    const std::vector<BatchPair> pairs = pairsFor(in.p, source);
    // Default: one design per core, one thread each — 1.25x the pairs per minute of one design
    // on both cores (docs/benchmarks.md, "Batch design").
    const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    const int jobs = static_cast<int>(in.p.number("jobs", cores, 1, 256));
    const BatchOptions o = optionsFor(in, source, jobs);
    std::cerr << "[batch] " << pairs.size() << " pairs into " << o.outDir << ", " << jobs << " at a time, " << o.threadsPerDesign
              << " thread(s) each\n";
    LocalExecutor executor(jobs);
    return finish(zm::runBatch(pairs, executor, o), o.outDir);
}

}  // namespace zm::cli
