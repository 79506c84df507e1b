#pragma once
// One batch at a time per output folder: OUT/.batch.lock, held with flock() while a batch
// runs, so that a second `zoomorph batch -o OUT` (another terminal, a second sbatch of the
// same job) is refused instead of designing the same pairs and racing on the manifest. The
// lock goes with the process: a killed batch leaves no stale lock.
#include <string>

namespace zm {

class BatchLock {
public:
    /// Throws IoError naming OUT/.batch.lock when another process holds it or it cannot be
    /// created.
    explicit BatchLock(const std::string& outDir);
    ~BatchLock();
    BatchLock(const BatchLock&) = delete;
    BatchLock& operator=(const BatchLock&) = delete;

private:
    int fd_ = -1;
};

}  // namespace zm
