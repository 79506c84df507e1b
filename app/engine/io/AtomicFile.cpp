#include "io/AtomicFile.h"

#include "core/Error.h"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fcntl.h>
#include <mutex>
#include <streambuf>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace zm {
namespace {

/// strerror with a lower-case first letter, to fit "...: reason" messages.
std::string reason(int err) {
    std::string text = std::strerror(err);
    if (!text.empty() && text[0] >= 'A' && text[0] <= 'Z') text[0] = static_cast<char>(text[0] - 'A' + 'a');
    return text;
}

// ---- test-only fault injection (see setAtomicWriteFaultForTesting)
std::mutex faultMutex;
AtomicWriteFault injected;               // guarded by faultMutex
std::atomic<long> stepsCounted{0};
std::atomic<long> exitAtStep{0};

AtomicWriteFault currentFault() {
    std::lock_guard<std::mutex> lock(faultMutex);
    return injected;
}

/// One step of a write: counted, and the end of the process when the test asked for it.
void step() {
    const long n = stepsCounted.fetch_add(1) + 1;
    if (n == exitAtStep.load()) ::_exit(kExitedAtStep);
}

/// Output stream buffer on a POSIX file descriptor that remembers the first errno.
class FdStreamBuf : public std::streambuf {
public:
    FdStreamBuf(int fd, int injectedWriteError) : fd_(fd), injectedError_(injectedWriteError), buffer_(1 << 16) {
        resetBuffer();
    }
    int error() const { return error_; }

protected:
    int_type overflow(int_type c) override {
        if (!drain()) return traits_type::eof();
        if (!traits_type::eq_int_type(c, traits_type::eof())) {
            *pptr() = traits_type::to_char_type(c);
            pbump(1);
        }
        return traits_type::not_eof(c);
    }
    int sync() override { return drain() ? 0 : -1; }

private:
    bool drain() {
        const char* p = pbase();
        while (p < pptr()) {
            if (injectedError_) errno = injectedError_;
            const ssize_t n = injectedError_ ? -1 : ::write(fd_, p, static_cast<std::size_t>(pptr() - p));
            step();
            if (n < 0) {
                if (errno == EINTR) continue;
                if (!error_) error_ = errno;
                return false;
            }
            p += n;
        }
        resetBuffer();
        return true;
    }
    void resetBuffer() { setp(buffer_.data(), buffer_.data() + buffer_.size()); }

    int fd_;
    int injectedError_;
    int error_ = 0;
    std::vector<char> buffer_;  // on the heap: callers may run on small thread stacks
};

/// "<dir>/.<name>.tmp-<pid>-<n>": hidden, unique per process and call.
std::string temporaryName(const std::filesystem::path& target, unsigned attempt) {
    static std::atomic<unsigned> counter{0};
    const std::string leaf = "." + target.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                             std::to_string(counter.fetch_add(1)) + "-" + std::to_string(attempt);
    return (target.parent_path() / leaf).string();
}

/// Opens a new temporary file next to `path` (O_EXCL: never reuses an existing file).
int createTemporary(const std::string& path, std::string& tempPath, int injectedError) {
    const std::filesystem::path target(path);
    for (unsigned attempt = 0;; ++attempt) {
        tempPath = temporaryName(target, attempt);
        if (injectedError) errno = injectedError;
        const int fd = injectedError ? -1 : ::open(tempPath.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd >= 0) {
            step();
            return fd;
        }
        if (errno != EEXIST || attempt >= 100) {
            const int err = errno;
            throw IoError(path, "cannot create a temporary file in its folder: " + reason(err));
        }
    }
}

void syncFolderOf(const std::string& path) {
    // Makes the rename itself durable. Best effort: some file systems refuse it.
    std::filesystem::path folder = std::filesystem::path(path).parent_path();
    if (folder.empty()) folder = ".";
    const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return;
    ::fsync(fd);
    ::close(fd);
}

/// Removes the temporaries ".NAME.tmp-PID-..." that writes of `path` by processes that no
/// longer exist left behind (killed mid-save). Best effort; a live PID's file is kept.
void removeStaleTemporaries(const std::string& path) {
    const std::filesystem::path target(path);
    const std::string prefix = "." + target.filename().string() + ".tmp-";
    std::filesystem::path folder = target.parent_path();
    if (folder.empty()) folder = ".";
    std::error_code ec;
    for (std::filesystem::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string leaf = it->path().filename().string();
        if (leaf.compare(0, prefix.size(), prefix) != 0) continue;
        const std::string rest = leaf.substr(prefix.size());
        const std::size_t dash = rest.find('-');
        if (dash == 0 || dash == std::string::npos || rest.find_first_not_of("0123456789") != dash) continue;
        const long pid = std::strtol(rest.substr(0, dash).c_str(), nullptr, 10);
        if (pid <= 0 || pid == ::getpid()) continue;
        if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;  // alive, or not ours to judge
        std::error_code ignored;
        std::filesystem::remove(it->path(), ignored);
    }
}

}  // namespace

void setAtomicWriteFaultForTesting(const AtomicWriteFault& fault) {
    std::lock_guard<std::mutex> lock(faultMutex);
    injected = fault;
    stepsCounted.store(0);
    exitAtStep.store(fault.exitAtStep);
}

long atomicWriteStepsCounted() { return stepsCounted.load(); }

void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& writer) {
    if (path.empty()) throw IoError(path, "cannot write a file with an empty path");
    struct stat existing {};
    const bool exists = ::stat(path.c_str(), &existing) == 0;
    if (exists && S_ISDIR(existing.st_mode)) throw IoError(path, "cannot write: it is a directory");
    // Renaming over a device such as /dev/full (possible as root) would replace the device.
    if (exists && !S_ISREG(existing.st_mode))
        throw IoError(path, "cannot write: it is not a regular file (a device, pipe or socket)");

    const AtomicWriteFault fault = currentFault();
    auto injectedAt = [&](AtomicWriteFault::Step s) { return fault.failAt == s ? (fault.error ? fault.error : EIO) : 0; };
    auto failsAt = [&](AtomicWriteFault::Step s) {
        if (!injectedAt(s)) return false;
        errno = injectedAt(s);
        return true;
    };
    std::string tempPath;
    int fd = createTemporary(path, tempPath, injectedAt(AtomicWriteFault::Step::Open));
    auto discard = [&] {
        if (fd >= 0) ::close(fd);
        fd = -1;
        ::unlink(tempPath.c_str());
    };
    try {
        if (exists) ::fchmod(fd, existing.st_mode & 07777);  // keep the old permissions
        FdStreamBuf buffer(fd, injectedAt(AtomicWriteFault::Step::Write));
        {
            std::ostream out(&buffer);
            writer(out);
            out.flush();
            if (!out || buffer.error())
                throw IoError(path, "cannot write: " + reason(buffer.error() ? buffer.error() : EIO));
        }
        if (failsAt(AtomicWriteFault::Step::Fsync) || ::fsync(fd) != 0)
            throw IoError(path, "cannot write: " + reason(errno));
        step();
        const int closed = ::close(fd);
        fd = -1;
        if (failsAt(AtomicWriteFault::Step::Close) || closed != 0) throw IoError(path, "cannot write: " + reason(errno));
        step();
        if (failsAt(AtomicWriteFault::Step::Rename) || ::rename(tempPath.c_str(), path.c_str()) != 0)
            throw IoError(path, "cannot replace the file: " + reason(errno));
        step();
    } catch (...) {
        discard();
        throw;
    }
    syncFolderOf(path);
    step();
    removeStaleTemporaries(path);
}

void requireReadableFile(const std::string& path) {
    struct stat info {};
    if (path.empty()) throw IoError(path, "empty file name");
    if (::stat(path.c_str(), &info) != 0) {
        const int err = errno;
        throw IoError(path, err == ENOENT ? std::string("file does not exist") : "cannot access the file: " + reason(err));
    }
    if (S_ISDIR(info.st_mode)) throw IoError(path, "is a directory, not a file");
    if (::access(path.c_str(), R_OK) != 0) throw IoError(path, "cannot read the file: " + reason(errno));
}

std::string readFileToString(const std::string& path) {
    requireReadableFile(path);
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw IoError(path, "cannot open the file: " + reason(errno));
    std::string content;
    struct stat info {};
    if (::fstat(fd, &info) == 0 && S_ISREG(info.st_mode) && info.st_size > 0) {
        try {
            content.reserve(static_cast<std::size_t>(info.st_size));
        } catch (const std::exception&) {
            ::close(fd);
            throw IoError(path, "file is too large to load (" + std::to_string(info.st_size) + " bytes)");
        }
    }
    std::vector<char> chunk(1 << 16);
    for (;;) {
        const ssize_t n = ::read(fd, chunk.data(), chunk.size());
        if (n == 0) break;
        if (n < 0) {
            if (errno == EINTR) continue;
            const int err = errno;
            ::close(fd);
            throw IoError(path, "cannot read the file: " + reason(err));
        }
        content.append(chunk.data(), static_cast<std::size_t>(n));
    }
    ::close(fd);
    return content;
}

}  // namespace zm
