#pragma once
// Whole-file reading and crash-safe whole-file writing (POSIX).
//
// writeFileAtomically: the writer fills a temporary file in the destination's folder
// (same file system, so rename() is atomic); it is flushed, fsync'ed and renamed over
// the destination, then the folder is fsync'ed. Readers see the old file or the
// complete new one, never a mix. On any failure — including the writer throwing — the
// temporary file is removed and the old file is left untouched; I/O failures throw
// IoError(path, "...: reason") with strerror's reason, a writer's own exception is
// rethrown unchanged. A new file gets 0666 minus umask; a replaced file keeps its
// permission bits. If `path` is a symbolic link, the link itself is replaced.
//
// readFileToString: the whole file; IoError if it is missing, a directory or
// unreadable.
//
// Only regular files are replaced: a path naming a device, pipe or socket (e.g.
// /dev/full) is refused with IoError, never renamed over. A previous write of the same
// file that was killed leaves a hidden ".NAME.tmp-PID-..." file in the folder; it is never
// read as the project and is removed by the next write of that file once the process
// PID is gone.
//
// Preconditions: none; the writer must not keep the stream after returning.
#include <functional>
#include <ostream>
#include <string>

namespace zm {

void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& writer);

std::string readFileToString(const std::string& path);

/// Test-only fault injection (tests/io/test_atomic_file, tests/document/test_save_faults,
/// tests/document/test_kill_while_saving). Production code never sets it; the default
/// injects nothing. Not an environment variable on purpose: only a program that links
/// the library and calls this can inject faults.
///  - failAt, error: the step fails as if the system call had returned `error` (errno,
///    e.g. ENOSPC, EACCES, EIO); Write fails the first write() of the temporary file.
///  - exitAtStep k > 0: the process calls _exit(kExitedAtStep) at the k-th step of the
///    next writes (1 = temporary file created, then one step per write() call, then
///    fsync, close, rename, folder sync): a deterministic "kill at every point".
///  - stepsCounted: steps run by writes since the fault was set (to learn the range).
struct AtomicWriteFault {
    enum class Step { None, Open, Write, Fsync, Close, Rename };
    Step failAt = Step::None;
    int error = 0;
    long exitAtStep = 0;
};
inline constexpr int kExitedAtStep = 86;
void setAtomicWriteFaultForTesting(const AtomicWriteFault& fault);
long atomicWriteStepsCounted();

/// Throws IoError unless `path` names an existing, readable, non-directory file.
void requireReadableFile(const std::string& path);

}  // namespace zm
