#pragma once
// A batch across the ranks of an MPI job (`mpirun -n N zoomorph batch ... --mpi`,
// docs/batch.md): rank 0 runs the batch (batch/BatchRun.h) — the manifest, resume,
// progress and gallery are its alone — with an executor that hands each pair's `zoomorph
// design` command to the next idle rank (a dynamic schedule: design times vary several-
// fold) and to `localJobs` child processes of its own; ranks 1..N-1 run what they get as
// child processes, in the shared output folder, and send back how each ended. A design
// that crashes ends only its child; the worker reports the pair failed and takes the next.
//
// A worker *rank* that dies (killed, its node lost): under `mpirun --enable-recovery`
// OpenMPI 4.1 lets the other ranks run on, but tells them nothing — a message to the dead
// rank is accepted and never delivered (measured, docs/batch.md "A worker rank that dies").
// So a busy worker sends rank 0 a heartbeat every few seconds; a busy worker that sends
// nothing for `workerTimeoutSeconds` is taken for dead: its pair is handed back
// (PairFinished::workerLost) and run again elsewhere, and the rank gets no more tasks.
// Rank 0 never waits on a send (MPI_Isend: over TCP a blocking send to a dead rank never
// returns). After a lost worker no rank calls MPI_Finalize (endWithoutFinalize): over TCP
// it waits forever for an undelivered message to the dead rank, and a rank whose
// MPI_Finalize starts after rank 0 has ended waits forever too; mpirun --enable-recovery
// accepts ranks that end without it. Under --enable-recovery mpirun's exit status is 0
// whatever the ranks' (measured): the manifest and the log say how the batch went. Without
// --enable-recovery, mpirun still aborts every rank when one dies; the manifest holds the
// finished pairs and a re-run does the rest.
//
// This header has no MPI in it: MPI is included by MpiBatch.cpp only, and the module is
// built when CMake finds MPI (ZM_HAVE_MPI).
#include "batch/PairExecutor.h"

#include <memory>
#include <vector>

namespace zm {

class MpiSession {
public:
    /// MPI_Init (once per process), errors returned rather than fatal. Throws
    /// std::runtime_error when MPI fails to start.
    MpiSession();
    /// Rank 0 releases the workers (releaseWorkers), then MPI_Finalize — unless a worker
    /// was lost (then call endWithoutFinalize instead of returning).
    ~MpiSession();
    MpiSession(const MpiSession&) = delete;
    MpiSession& operator=(const MpiSession&) = delete;

    int rank() const { return rank_; }
    int size() const { return size_; }
    /// mpirun --enable-recovery (or the MCA parameter orte_enable_recovery) is in effect:
    /// a rank that dies does not end the job.
    static bool recoveryEnabled();
    /// Rank 0: tells every worker to end, and waits (a few seconds at most) until the
    /// messages to the live ones have gone. Idempotent.
    void releaseWorkers();

    /// Rank 0: a worker taken for dead. Nothing is sent to it any more but the release.
    void markLost(int rank);
    const std::vector<int>& lostWorkers() const { return lost_; }
    /// Rank 0 after a lost worker: releases the workers, flushes stdout and stderr and ends
    /// the process with `code` without MPI_Finalize (see above; mpirun --enable-recovery
    /// accepts it and the other ranks finalize).
    [[noreturn]] void endWithoutFinalize(int code);

    class Outbox;  ///< rank 0's sends in flight (MpiBatch.cpp)
    Outbox& outbox() { return *outbox_; }

private:
    int rank_ = 0, size_ = 1;
    bool released_ = false;
    std::vector<int> lost_;
    std::unique_ptr<Outbox> outbox_;
};

/// The cores this process may run on (its CPU affinity; the hardware's count where that is
/// unknown). mpirun binds each rank to one core by default when there are at most two ranks,
/// and the designs a rank starts inherit it: their threads then share that core.
int coresThisProcessMayUse();

/// Ranks 1..N-1: runs the tasks rank 0 sends, one at a time, until it releases them; while a
/// task runs, a heartbeat to rank 0 every task's "heartbeat" seconds. Released after a lost
/// worker, it ends the process (endWithoutFinalize(0)) instead of returning.
void runMpiWorker(MpiSession& session);

/// Rank 0: the executor over the workers and `localJobs` (>= 0) local children; a busy
/// worker silent for `workerTimeoutSeconds` is lost (above). Its destructor interrupts the
/// designs still running on the workers and waits for them. Throws UsageError when there is
/// nowhere to run (one rank and localJobs 0).
std::unique_ptr<PairExecutor> makeMpiExecutor(MpiSession& session, int localJobs, double workerTimeoutSeconds = 60);

}  // namespace zm
