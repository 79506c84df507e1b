#pragma once
// Runs a program as a child process (fork + execvp), its output into files, with a
// timeout: how `zoomorph batch` (and the design-quality suite, tests/quality) call the real
// `zoomorph design` CLI, so that a crash or a hang of one design ends only that design.
//
// ChildProcess is the non-blocking form (several children at once, polled); runProcess
// starts one and waits for it. A child started with ownProcessGroup does not receive the
// terminal's Ctrl-C: the parent decides whether it finishes (batch: "stop after the pairs
// in flight") or is interrupted (interrupt()); it is killed when the parent dies.
#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace zm {

struct ProcessResult {
    int exitCode = -1;      ///< exit status; 128 + N when killed by signal N
    bool timedOut = false;  ///< killed after the timeout
    double seconds = 0;     ///< wall time
};

class ChildProcess {
public:
    /// Starts argv (argv[0] searched on PATH when it has no slash). stderr (and stdout,
    /// unless stdoutPath is given) are appended to logPath. Throws std::runtime_error naming
    /// the file when the log cannot be opened, or the program when it cannot be started.
    ChildProcess(const std::vector<std::string>& argv, const std::string& logPath, double timeoutSeconds,
                 const std::string& stdoutPath = {}, bool ownProcessGroup = false);
    ChildProcess(ChildProcess&& other) noexcept;
    ChildProcess& operator=(ChildProcess&&) = delete;
    ChildProcess(const ChildProcess&) = delete;
    /// A child still running is killed (SIGKILL) and reaped.
    ~ChildProcess();

    /// The result once the child has ended (reaped), else nothing; kills it past the timeout.
    std::optional<ProcessResult> poll();
    /// Sends SIGINT (the design cancels and exits 130).
    void interrupt();
    pid_t pid() const { return pid_; }

private:
    pid_t pid_ = -1;
    double timeout_ = 0;
    std::chrono::steady_clock::time_point start_;
    bool timedOut_ = false;
};

/// Starts argv as a ChildProcess and waits for it.
ProcessResult runProcess(const std::vector<std::string>& argv, const std::string& logPath, double timeoutSeconds,
                         const std::string& stdoutPath = {});

/// The last non-empty line of a text file that is not a progress line ("[...] ..."):
/// the error message of a failed run. Empty when there is none.
std::string lastMessageLine(const std::string& path);

}  // namespace zm
