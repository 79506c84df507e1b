#include "batch/BatchLock.h"

#include "core/Error.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <sys/file.h>
#include <unistd.h>

namespace zm {

BatchLock::BatchLock(const std::string& outDir) {
    const std::string path = (std::filesystem::path(outDir) / ".batch.lock").string();
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw IoError(path, std::string("cannot create the batch lock: ") + std::strerror(errno));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
        const int e = errno;
        ::close(fd_);
        fd_ = -1;
        if (e == EWOULDBLOCK) throw IoError(path, "another zoomorph batch is running in this folder");
        throw IoError(path, std::string("cannot lock: ") + std::strerror(e));
    }
}

BatchLock::~BatchLock() {
    if (fd_ >= 0) ::close(fd_);  // releases the lock
}

}  // namespace zm
