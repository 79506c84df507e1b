#include "batch/LocalExecutor.h"

#include "core/Error.h"

#include <chrono>
#include <thread>

namespace zm {

LocalExecutor::LocalExecutor(int jobs, std::string workerPrefix) : prefix_(std::move(workerPrefix)) {
    if (jobs < 1) throw UsageError("", "--jobs must be at least 1");
    slots_.resize(static_cast<std::size_t>(jobs));
}

LocalExecutor::~LocalExecutor() = default;  // ~ChildProcess kills and reaps what still runs

int LocalExecutor::idle() const {
    int n = 0;
    for (const Slot& s : slots_) n += !s.child;
    return n;
}

int LocalExecutor::running() const { return static_cast<int>(slots_.size()) - idle(); }

void LocalExecutor::start(const PairTask& task) {
    for (Slot& s : slots_)
        if (!s.child) {
            s.child = std::make_unique<ChildProcess>(task.argv, task.log, task.timeoutSeconds, std::string(), true);
            s.record = task.record;
            return;
        }
    throw std::logic_error("LocalExecutor::start without an idle slot");
}

std::optional<PairFinished> LocalExecutor::poll() {
    for (std::size_t i = 0; i < slots_.size(); ++i) {
        Slot& s = slots_[i];
        if (!s.child) continue;
        if (auto r = s.child->poll()) {
            PairFinished f{s.record, *r, prefix_ + " " + std::to_string(i + 1)};
            s.child.reset();
            s.record = -1;
            return f;
        }
    }
    return std::nullopt;
}

std::optional<PairFinished> LocalExecutor::wait(int milliseconds) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(milliseconds);
    for (;;) {
        if (auto f = poll()) return f;
        if (running() == 0 || std::chrono::steady_clock::now() >= until) return std::nullopt;
        std::this_thread::sleep_for(std::chrono::milliseconds(25));
    }
}

void LocalExecutor::interrupt() {
    for (Slot& s : slots_)
        if (s.child) s.child->interrupt();
}

}  // namespace zm
