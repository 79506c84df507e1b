#pragma once
// A batch across the ranks of an MPI job (`mpirun -n N zoomorph batch ... --mpi`,
// docs/batch.md): rank 0 runs the batch (batch/BatchRun.h) — the manifest, resume,
// progress and gallery are its alone — with an executor that hands each pair's `zoomorph
// design` command to the next idle rank (a dynamic schedule: design times vary several-
// fold) and to `localJobs` child processes of its own; ranks 1..N-1 run what they get as
// child processes, in the shared output folder, and send back how each ended. A design
// that crashes ends only its child; the worker reports the pair failed and takes the next.
// A worker process that dies ends the MPI job (OpenMPI aborts it): the manifest holds every
// pair finished until then and a re-run does the rest.
//
// This header has no MPI in it: MPI is included by MpiBatch.cpp only, and the module is
// built when CMake finds MPI (ZM_HAVE_MPI).
#include "batch/PairExecutor.h"

#include <memory>

namespace zm {

class MpiSession {
public:
    /// MPI_Init (once per process). Throws std::runtime_error when MPI fails to start.
    MpiSession();
    /// Rank 0 releases the workers (releaseWorkers), then MPI_Finalize.
    ~MpiSession();
    MpiSession(const MpiSession&) = delete;
    MpiSession& operator=(const MpiSession&) = delete;

    int rank() const { return rank_; }
    int size() const { return size_; }
    /// Rank 0: tells every worker to end. Idempotent.
    void releaseWorkers();

private:
    int rank_ = 0, size_ = 1;
    bool released_ = false;
};

/// The cores this process may run on (its CPU affinity; the hardware's count where that is
/// unknown). mpirun binds each rank to one core by default when there are at most two ranks,
/// and the designs a rank starts inherit it: their threads then share that core.
int coresThisProcessMayUse();

/// Ranks 1..N-1: runs the tasks rank 0 sends, one at a time, until it releases them.
void runMpiWorker(MpiSession& session);

/// Rank 0: the executor over the workers and `localJobs` (>= 0) local children. Its
/// destructor interrupts the designs still running on the workers and waits for them.
/// Throws UsageError when there is nowhere to run (one rank and localJobs 0).
std::unique_ptr<PairExecutor> makeMpiExecutor(MpiSession& session, int localJobs);

}  // namespace zm
