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
#include <fstream>
#include <stdexcept>
#include <thread>

#if defined(__linux__)
#include <sched.h>
#endif

namespace zm {

namespace {
enum Tag { kTask = 1, kResult = 2, kStop = 3, kInterrupt = 4 };

void sendText(const std::string& text, int to, int tag) {
    MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD);
}

/// Receives the message `status` announced (from MPI_Probe / MPI_Iprobe).
std::string receiveText(const MPI_Status& status) {
    int n = 0;
    MPI_Get_count(&status, MPI_CHAR, &n);
    std::string text(static_cast<std::size_t>(n), '\0');
    MPI_Recv(text.data(), n, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    return text;
}

/// A worker's task: the child process, interrupted when rank 0 says so.
ProcessResult runTask(const PairTask& task) {
    try {
        ChildProcess child(task.argv, task.log, task.timeoutSeconds, std::string(), true);
        for (;;) {
            if (auto r = child.poll()) return *r;
            int flag = 0;
            MPI_Status st;
            MPI_Iprobe(0, kInterrupt, MPI_COMM_WORLD, &flag, &st);
            if (flag) {
                receiveText(st);
                child.interrupt();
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
    MpiExecutor(MpiSession& s, int localJobs) : session_(s), busy_(static_cast<std::size_t>(s.size()), false) {
        if (localJobs > 0) local_ = std::make_unique<LocalExecutor>(localJobs, "rank 0 local");
        if (s.size() < 2 && !local_) throw UsageError("", "--mpi with one rank needs --jobs 1 or more on rank 0");
    }

    ~MpiExecutor() override {
        // Workers still busy (rank 0 stops early): interrupt them and collect their results
        // so that none is left sending to a finished rank 0.
        interrupt();
        const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(30);
        while (remoteBusy() > 0 && std::chrono::steady_clock::now() < until) receiveResult(100);
        session_.releaseWorkers();
    }

    int idle() const override {
        int n = local_ ? local_->idle() : 0;
        for (int r = 1; r < session_.size(); ++r) n += !busy_[static_cast<std::size_t>(r)];
        return n;
    }
    int running() const override { return remoteBusy() + (local_ ? local_->running() : 0); }

    void start(const PairTask& task) override {
        for (int r = 1; r < session_.size(); ++r)
            if (!busy_[static_cast<std::size_t>(r)]) {
                const nlohmann::json j = {
                    {"record", task.record}, {"argv", task.argv}, {"log", task.log}, {"timeout", task.timeoutSeconds}};
                sendText(j.dump(), r, kTask);
                busy_[static_cast<std::size_t>(r)] = true;
                return;
            }
        if (local_ && local_->idle() > 0) return local_->start(task);
        throw std::logic_error("MpiExecutor::start without an idle rank");
    }

    std::optional<PairFinished> wait(int milliseconds) override {
        const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(milliseconds);
        for (;;) {
            if (local_)
                if (auto f = local_->poll()) return f;
            if (auto f = receiveResult(0)) return f;
            if (running() == 0 || std::chrono::steady_clock::now() >= until) return std::nullopt;
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
    }

    void interrupt() override {
        if (local_) local_->interrupt();
        for (int r = 1; r < session_.size(); ++r)
            if (busy_[static_cast<std::size_t>(r)]) sendText("interrupt", r, kInterrupt);
    }

private:
    int remoteBusy() const {
        int n = 0;
        for (int r = 1; r < session_.size(); ++r) n += busy_[static_cast<std::size_t>(r)];
        return n;
    }

    /// A worker's result, polling for up to `milliseconds`.
    std::optional<PairFinished> receiveResult(int milliseconds) {
        const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(milliseconds);
        for (;;) {
            int flag = 0;
            MPI_Status st;
            MPI_Iprobe(MPI_ANY_SOURCE, kResult, MPI_COMM_WORLD, &flag, &st);
            if (flag) {
                const nlohmann::json j = nlohmann::json::parse(receiveText(st));
                busy_[static_cast<std::size_t>(st.MPI_SOURCE)] = false;
                PairFinished f;
                f.record = j.at("record").get<int>();
                f.result.exitCode = j.at("exitCode").get<int>();
                f.result.timedOut = j.at("timedOut").get<bool>();
                f.result.seconds = j.at("seconds").get<double>();
                f.worker = "rank " + std::to_string(st.MPI_SOURCE);
                return f;
            }
            if (std::chrono::steady_clock::now() >= until) return std::nullopt;
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
    }

    MpiSession& session_;
    std::vector<bool> busy_;  ///< per rank (index 0 unused)
    std::unique_ptr<LocalExecutor> local_;
};
}  // namespace

MpiSession::MpiSession() {
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (!initialised && MPI_Init(nullptr, nullptr) != MPI_SUCCESS) throw std::runtime_error("MPI_Init failed");
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() {
    releaseWorkers();
    MPI_Finalize();
}

void MpiSession::releaseWorkers() {
    if (rank_ != 0 || released_) return;
    released_ = true;
    for (int r = 1; r < size_; ++r) sendText("stop", r, kStop);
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
    (void)session;  // the session must exist: MPI is running
    for (;;) {
        MPI_Status st;
        MPI_Probe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &st);
        const std::string text = receiveText(st);
        if (st.MPI_TAG == kStop) return;
        if (st.MPI_TAG != kTask) continue;  // an interrupt that came after its task ended
        const nlohmann::json j = nlohmann::json::parse(text);
        PairTask task;
        task.record = j.at("record").get<int>();
        task.argv = j.at("argv").get<std::vector<std::string>>();
        task.log = j.at("log").get<std::string>();
        task.timeoutSeconds = j.at("timeout").get<double>();
        const ProcessResult r = runTask(task);
        const nlohmann::json out = {
            {"record", task.record}, {"exitCode", r.exitCode}, {"timedOut", r.timedOut}, {"seconds", r.seconds}};
        sendText(out.dump(), 0, kResult);
    }
}

std::unique_ptr<PairExecutor> makeMpiExecutor(MpiSession& session, int localJobs) {
    return std::make_unique<MpiExecutor>(session, localJobs);
}

}  // namespace zm
