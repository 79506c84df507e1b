#pragma once
// Runs up to `jobs` pair designs at once on this machine, each a child process in its own
// process group (the terminal's Ctrl-C reaches the batch, which lets them finish).
#include "batch/PairExecutor.h"

#include <memory>
#include <vector>

namespace zm {

class LocalExecutor : public PairExecutor {
public:
    /// Throws UsageError for jobs < 1.
    explicit LocalExecutor(int jobs, std::string workerPrefix = "local");
    ~LocalExecutor() override;

    int idle() const override;
    int running() const override;
    void start(const PairTask& task) override;
    std::optional<PairFinished> wait(int milliseconds) override;
    void interrupt() override;

    /// A finished task without waiting (for an executor that polls several sources).
    std::optional<PairFinished> poll();

private:
    struct Slot {
        int record = -1;
        std::unique_ptr<ChildProcess> child;  ///< null when the slot is free
    };
    std::vector<Slot> slots_;
    std::string prefix_;
};

}  // namespace zm
