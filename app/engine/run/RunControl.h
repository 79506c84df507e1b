#pragma once
// Cancel and pause of a long engine run (DesignRun), shared by the thread that runs it and
// the thread that controls it (the studio's GUI thread, the CLI's Ctrl-C handler).
//
// The run calls checkpoint() at every safe point — after a batch of search nodes, a CMA-ES
// generation, between stages and merge steps. checkpoint() counts the point, waits there
// (evaluating nothing) while paused, and throws CancelledError once cancelled. cancel()
// also wakes a paused run. The flag handed to engine calls (flag()) is polled inside them.
#include <atomic>
#include <condition_variable>
#include <mutex>

namespace zm {

class RunControl {
public:
    RunControl() : cancel_(&own_) {}
    /// Uses an external flag, e.g. one a signal handler sets (the CLI's Ctrl-C).
    explicit RunControl(std::atomic<bool>& external) : cancel_(&external) {}
    RunControl(const RunControl&) = delete;
    RunControl& operator=(const RunControl&) = delete;

    void cancel();
    bool cancelled() const { return cancel_->load(); }
    /// The flag engine calls poll (DesignOptimizer, mergeVolumetric).
    const std::atomic<bool>* flag() const { return cancel_; }

    /// Asks the run to wait at its next safe point (on) or to go on (off).
    void setPaused(bool on);
    /// True while the run actually waits at a safe point.
    bool waiting() const;
    /// Safe points passed so far (does not change while the run waits).
    long long steps() const;

    /// At a safe point: counts it, waits while paused; throws CancelledError when cancelled.
    void checkpoint();

private:
    std::atomic<bool> own_{false};
    std::atomic<bool>* cancel_;
    mutable std::mutex mutex_;
    std::condition_variable wake_;
    bool pause_ = false, waiting_ = false;
    long long steps_ = 0;
};

}  // namespace zm
