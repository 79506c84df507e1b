#pragma once
// Where the pairs of a batch run: the batch (batch/BatchRun.h) hands a pair's `zoomorph
// design` command to an executor as soon as it has room and collects the results in
// whatever order they end — a dynamic schedule, since design times vary several-fold.
// LocalExecutor runs N child processes on this machine; the MPI executor
// (batchmpi/MpiBatch.h) sends them to the ranks of an MPI job.
#include "batch/Subprocess.h"

#include <optional>
#include <string>
#include <vector>

namespace zm {

struct PairTask {
    int record = -1;                ///< the batch's record index, handed back in PairFinished
    std::vector<std::string> argv;  ///< the `zoomorph design` command
    std::string log;                ///< its stderr and stdout
    double timeoutSeconds = 0;
};

struct PairFinished {
    int record = -1;
    ProcessResult result;
    std::string worker;  ///< "local 1", "rank 2"
    /// The worker that had the task died (an MPI rank that went silent, batchmpi/MpiBatch.h):
    /// the design did not end, `result` means nothing, and the pair is to be run again.
    bool workerLost = false;
    std::string lostReason;  ///< "rank 2 sent nothing for 60 s"
};

class PairExecutor {
public:
    virtual ~PairExecutor() = default;
    /// How many more tasks can start now (0 for good when every worker is lost).
    virtual int idle() const = 0;
    /// Tasks started and not yet returned by wait().
    virtual int running() const = 0;
    /// Starts a task. Precondition: idle() > 0. Throws std::runtime_error when it cannot.
    virtual void start(const PairTask& task) = 0;
    /// A finished task, waiting at most `milliseconds` for one; nothing when none ended.
    virtual std::optional<PairFinished> wait(int milliseconds) = 0;
    /// Asks every running design to stop now (Ctrl-C twice); they end with exit 130.
    virtual void interrupt() = 0;
};

}  // namespace zm
