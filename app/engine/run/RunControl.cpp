#include "run/RunControl.h"

#include "core/Error.h"

namespace zm {

void RunControl::cancel() {
    {
        std::lock_guard l(mutex_);
        cancel_->store(true);
    }
    wake_.notify_all();
}

void RunControl::setPaused(bool on) {
    {
        std::lock_guard l(mutex_);
        pause_ = on;
    }
    wake_.notify_all();
}

bool RunControl::waiting() const {
    std::lock_guard l(mutex_);
    return waiting_;
}

long long RunControl::steps() const {
    std::lock_guard l(mutex_);
    return steps_;
}

void RunControl::checkpoint() {
    {
        std::unique_lock l(mutex_);
        ++steps_;
        if (pause_ && !cancel_->load()) {
            waiting_ = true;
            wake_.wait(l, [this] { return !pause_ || cancel_->load(); });
            waiting_ = false;
        }
    }
    if (cancel_->load()) throw CancelledError();
}

}  // namespace zm
