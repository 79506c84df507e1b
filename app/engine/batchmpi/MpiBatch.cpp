#include "batchmpi/MpiBatch.h"

#include "batch/LocalExecutor.h"
#include "core/Error.h"

// The C API only (OpenMPI's mpi.h would pull in the deprecated C++ bindings, which need libmpi_cxx).
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <thread>
#include <unistd.h>

#if defined(__linux__)
#include <sched.h>
#endif

namespace zm {

namespace {
enum Tag { kTask = 1, kResult = 2, kStop = 3, kInterrupt = 4, kHeartbeat = 5 };
constexpr const char* kStopText = "stop";
constexpr const char* kStopWithoutFinalizeText = "stop without MPI_Finalize";  // a worker was lost
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

/// Receives the message `status` announced (from MPI_Probe / MPI_Iprobe).
std::string receiveText(const MPI_Status& status) {
    int n = 0;
    MPI_Get_count(&status, MPI_CHAR, &n);
    std::string text(static_cast<std::size_t>(n), '\0');
    MPI_Recv(text.data(), n, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    return text;
}

/// A worker's send to rank 0 (alive for as long as the job is).
void sendToRoot(const std::string& text, int tag) {
    MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, 0, tag, MPI_COMM_WORLD);
}
}  // namespace

/// Rank 0's sends: MPI_Isend, each buffer kept until its request completes. Over TCP a
/// blocking MPI_Send to a rank that died never returns (OpenMPI 4.1.4, docs/batch.md).
class MpiSession::Outbox {
public:
    /// Throws std::runtime_error naming the rank when MPI refuses the send.
    void send(const std::string& text, int to, int tag) {
        auto p = std::make_unique<Pending>();
        p->text = text;
        p->to = to;
        const int rc = MPI_Isend(p->text.data(), static_cast<int>(p->text.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD,
                                 &p->request);
        if (rc != MPI_SUCCESS) throw std::runtime_error("MPI could not send to rank " + std::to_string(to) + " (error " +
                                                        std::to_string(rc) + ")");
        pending_.push_back(std::move(p));
    }

    /// Drops the sends that completed.
    void progress() {
        pending_.erase(std::remove_if(pending_.begin(), pending_.end(),
                                      [](std::unique_ptr<Pending>& p) {
                                          int done = 0;
                                          MPI_Test(&p->request, &done, MPI_STATUS_IGNORE);
                                          return done != 0;
                                      }),
                       pending_.end());
    }

    /// Waits up to `seconds` until no send to a rank outside `lost` is in flight.
    void flush(double seconds, const std::vector<int>& lost) {
        const auto t0 = Clock::now();
        for (;;) {
            progress();
            const bool live = std::any_of(pending_.begin(), pending_.end(), [&](const std::unique_ptr<Pending>& p) {
                return std::find(lost.begin(), lost.end(), p->to) == lost.end();
            });
            if (!live || secondsSince(t0) > seconds) return;
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
    }

private:
    struct Pending {
        std::string text;
        int to = -1;
        MPI_Request request = MPI_REQUEST_NULL;
    };
    std::vector<std::unique_ptr<Pending>> pending_;  ///< pointers: a request's buffer never moves
};

namespace {
/// A worker's task: the child process, interrupted when rank 0 says so, with a heartbeat to
/// rank 0 every `heartbeat` seconds while it runs.
ProcessResult runTask(const PairTask& task, double heartbeat) {
    try {
        ChildProcess child(task.argv, task.log, task.timeoutSeconds, std::string(), true);
        auto beat = Clock::now();
        for (;;) {
            if (auto r = child.poll()) return *r;
            int flag = 0;
            MPI_Status st;
            MPI_Iprobe(0, kInterrupt, MPI_COMM_WORLD, &flag, &st);
            if (flag) {
                receiveText(st);
                child.interrupt();
            }
            if (secondsSince(beat) >= heartbeat) {
                sendToRoot(std::to_string(task.record), kHeartbeat);
                beat = Clock::now();
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(25));
        }
    } catch (const std::exception& e) {
        std::ofstream(task.log, std::ios::app) << "zoomorph batch worker: " << e.what() << "\n";
        ProcessResult r;
        r.exitCode = 127;
        return r;
    }
}

class MpiExecutor : public PairExecutor {
public:
    MpiExecutor(MpiSession& s, int localJobs, double workerTimeout)
        : session_(s), workers_(static_cast<std::size_t>(s.size())), timeout_(workerTimeout),
          heartbeat_(std::clamp(workerTimeout / 6, 0.5, 5.0)) {
        if (localJobs > 0) local_ = std::make_unique<LocalExecutor>(localJobs, "rank 0 local");
        if (s.size() < 2 && !local_) throw UsageError("", "--mpi with one rank needs --jobs 1 or more on rank 0");
        if (!(workerTimeout > 0)) throw UsageError("", "--worker-timeout must be positive");
    }

    ~MpiExecutor() override {
        // Workers still busy (rank 0 stops early): interrupt them and collect their results
        // (or find them lost) so that none is left sending to a finished rank 0.
        interrupt();
        const auto t0 = Clock::now();
        while (remoteBusy() > 0 && secondsSince(t0) < 30) {
            if (!receiveResult() && !silentWorker()) std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
        session_.releaseWorkers();
    }

    int idle() const override {
        int n = local_ ? local_->idle() : 0;
        for (int r = 1; r < session_.size(); ++r) n += at(r).available();
        return n;
    }
    int running() const override { return remoteBusy() + (local_ ? local_->running() : 0); }

    void start(const PairTask& task) override {
        for (int r = 1; r < session_.size(); ++r)
            if (at(r).available()) {
                const nlohmann::json j = {{"record", task.record},
                                          {"argv", task.argv},
                                          {"log", task.log},
                                          {"timeout", task.timeoutSeconds},
                                          {"heartbeat", heartbeat_}};
                Worker& w = at(r);
                try {
                    session_.outbox().send(j.dump(), r, kTask);
                } catch (const std::exception&) {
                    w.lost = true;  // MPI refused: the rank is gone
                    session_.markLost(r);
                    throw;
                }
                w.busy = true;
                w.record = task.record;
                w.heard = Clock::now();
                return;
            }
        if (local_ && local_->idle() > 0) return local_->start(task);
        throw std::logic_error("MpiExecutor::start without an idle rank");
    }

    std::optional<PairFinished> wait(int milliseconds) override {
        const auto until = Clock::now() + std::chrono::milliseconds(milliseconds);
        for (;;) {
            if (local_)
                if (auto f = local_->poll()) return f;
            if (auto f = receiveResult()) return f;
            if (auto f = silentWorker()) return f;
            session_.outbox().progress();
            if (running() == 0 || Clock::now() >= until) return std::nullopt;
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
    }

    void interrupt() override {
        if (local_) local_->interrupt();
        for (int r = 1; r < session_.size(); ++r)
            if (at(r).busy) session_.outbox().send("interrupt", r, kInterrupt);
    }

private:
    struct Worker {
        bool busy = false;
        bool lost = false;
        int record = -1;
        Clock::time_point heard;  ///< the last message from it since its task was sent
        bool available() const { return !busy && !lost; }
    };
    Worker& at(int rank) { return workers_[static_cast<std::size_t>(rank)]; }
    const Worker& at(int rank) const { return workers_[static_cast<std::size_t>(rank)]; }

    int remoteBusy() const {
        int n = 0;
        for (int r = 1; r < session_.size(); ++r) n += at(r).busy;
        return n;
    }

    /// Every heartbeat that has arrived, then a worker's result if one has; heartbeats and
    /// results of lost ranks are dropped (their pair is run elsewhere).
    std::optional<PairFinished> receiveResult() {
        for (;;) {
            int flag = 0;
            MPI_Status st;
            MPI_Iprobe(MPI_ANY_SOURCE, kHeartbeat, MPI_COMM_WORLD, &flag, &st);
            if (!flag) break;
            receiveText(st);
            Worker& w = at(st.MPI_SOURCE);
            if (!w.lost) w.heard = Clock::now();
        }
        for (;;) {
            int flag = 0;
            MPI_Status st;
            MPI_Iprobe(MPI_ANY_SOURCE, kResult, MPI_COMM_WORLD, &flag, &st);
            if (!flag) return std::nullopt;
            const nlohmann::json j = nlohmann::json::parse(receiveText(st));
            Worker& w = at(st.MPI_SOURCE);
            if (w.lost) continue;
            w.busy = false;
            PairFinished f;
            f.record = j.at("record").get<int>();
            f.result.exitCode = j.at("exitCode").get<int>();
            f.result.timedOut = j.at("timedOut").get<bool>();
            f.result.seconds = j.at("seconds").get<double>();
            f.worker = "rank " + std::to_string(st.MPI_SOURCE);
            return f;
        }
    }

    /// A busy worker that has sent nothing for the timeout: lost, its pair handed back.
    std::optional<PairFinished> silentWorker() {
        for (int r = 1; r < session_.size(); ++r) {
            Worker& w = at(r);
            if (!w.busy || secondsSince(w.heard) <= timeout_) continue;
            w.busy = false;
            w.lost = true;
            session_.markLost(r);
            PairFinished f;
            f.record = w.record;
            f.worker = "rank " + std::to_string(r);
            f.workerLost = true;
            char secs[32];
            std::snprintf(secs, sizeof secs, "%g", timeout_);
            f.lostReason = "worker rank " + std::to_string(r) + " sent nothing for " + secs + " s (taken for dead)";
            return f;
        }
        return std::nullopt;
    }

    MpiSession& session_;
    std::vector<Worker> workers_;  ///< per rank (index 0 unused)
    double timeout_, heartbeat_;
    std::unique_ptr<LocalExecutor> local_;
};
}  // namespace

MpiSession::MpiSession() : outbox_(std::make_unique<Outbox>()) {
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (!initialised && MPI_Init(nullptr, nullptr) != MPI_SUCCESS) throw std::runtime_error("MPI_Init failed");
    // Errors are return codes, not the end of the job (with --enable-recovery a dead peer is
    // not fatal by itself).
    MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() {
    releaseWorkers();
    // After a lost worker MPI_Finalize may wait forever (see the header); the normal path
    // ends through endWithoutFinalize before this.
    if (lost_.empty()) MPI_Finalize();
}

bool MpiSession::recoveryEnabled() {
    const char* v = std::getenv("OMPI_MCA_orte_enable_recovery");
    if (!v) return false;
    const std::string s = v;
    return s == "1" || s == "true" || s == "t" || s == "yes" || s == "y" || s == "enabled";
}

void MpiSession::releaseWorkers() {
    if (rank_ != 0 || released_) return;
    released_ = true;
    // After a lost worker nobody calls MPI_Finalize: a rank whose MPI_Finalize starts after
    // rank 0 has ended waits forever (measured, docs/batch.md), so the workers end as rank 0 does.
    const std::string stop = lost_.empty() ? kStopText : kStopWithoutFinalizeText;
    // Lost ranks too: one that was only silent (stopped, cut off) ends when it hears this.
    for (int r = 1; r < size_; ++r) {
        try {
            outbox_->send(stop, r, kStop);
        } catch (const std::exception&) {
            markLost(r);
        }
    }
    outbox_->flush(10, lost_);
}

void MpiSession::markLost(int rank) {
    if (std::find(lost_.begin(), lost_.end(), rank) == lost_.end()) lost_.push_back(rank);
}

void MpiSession::endWithoutFinalize(int code) {
    releaseWorkers();
    std::cout << std::flush;
    std::cerr << std::flush;
    std::fflush(nullptr);
    // mpirun forwards a rank's output from a pipe; give it a moment to read the last lines
    // before the process (and its end of the pipe) is gone.
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    ::_exit(code);
}

int coresThisProcessMayUse() {
#if defined(__linux__)
    cpu_set_t set;
    CPU_ZERO(&set);
    if (sched_getaffinity(0, sizeof(set), &set) == 0) return std::max(1, CPU_COUNT(&set));
#endif
    return std::max(1u, std::thread::hardware_concurrency());
}

void runMpiWorker(MpiSession& session) {
    for (;;) {
        MPI_Status st;
        MPI_Probe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &st);
        const std::string text = receiveText(st);
        if (st.MPI_TAG == kStop) {
            if (text == kStopWithoutFinalizeText) session.endWithoutFinalize(0);
            return;
        }
        if (st.MPI_TAG != kTask) continue;  // an interrupt that came after its task ended
        const nlohmann::json j = nlohmann::json::parse(text);
        PairTask task;
        task.record = j.at("record").get<int>();
        task.argv = j.at("argv").get<std::vector<std::string>>();
        task.log = j.at("log").get<std::string>();
        task.timeoutSeconds = j.at("timeout").get<double>();
        const ProcessResult r = runTask(task, j.value("heartbeat", 5.0));
        const nlohmann::json out = {
            {"record", task.record}, {"exitCode", r.exitCode}, {"timedOut", r.timedOut}, {"seconds", r.seconds}};
        sendToRoot(out.dump(), kResult);
    }
}

std::unique_ptr<PairExecutor> makeMpiExecutor(MpiSession& session, int localJobs, double workerTimeoutSeconds) {
    return std::make_unique<MpiExecutor>(session, localJobs, workerTimeoutSeconds);
}

}  // namespace zm
