#include "batch/Subprocess.h"

#include <csignal>
#include <pthread.h>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <stdexcept>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace zm {

ChildProcess::ChildProcess(const std::vector<std::string>& argv, const std::string& logPath, double timeoutSeconds,
                           const std::string& stdoutPath, bool ownProcessGroup)
    : timeout_(timeoutSeconds) {
    if (argv.empty()) throw std::runtime_error("runProcess: no program");
    const int log = ::open(logPath.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (log < 0) throw std::runtime_error(logPath + ": cannot open for writing (" + std::strerror(errno) + ")");
    int out = log;
    if (!stdoutPath.empty()) {
        out = ::open(stdoutPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
        if (out < 0) {
            ::close(log);
            throw std::runtime_error(stdoutPath + ": cannot open for writing (" + std::strerror(errno) + ")");
        }
    }
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);

    start_ = std::chrono::steady_clock::now();
    const pid_t parent = ::getpid();
    // Signals stay blocked from fork until the child has reset its handlers: a Ctrl-C or an
    // interrupt() sent before exec must not run the parent's handlers in the child.
    sigset_t all, old;
    ::sigfillset(&all);
    ::pthread_sigmask(SIG_SETMASK, &all, &old);
    pid_ = ::fork();
    if (pid_ != 0) ::pthread_sigmask(SIG_SETMASK, &old, nullptr);
    if (pid_ < 0) {
        ::close(log);
        if (out != log) ::close(out);
        throw std::runtime_error("cannot start " + argv[0] + " (" + std::strerror(errno) + ")");
    }
    if (pid_ == 0) {
        for (int sig = 1; sig < NSIG; ++sig) ::signal(sig, SIG_DFL);
        ::sigprocmask(SIG_SETMASK, &old, nullptr);
        if (ownProcessGroup) {
            // Out of the terminal's Ctrl-C, so it dies with the parent instead (a killed
            // batch leaves no orphan design writing into its folder).
            ::setpgid(0, 0);
            ::prctl(PR_SET_PDEATHSIG, SIGKILL);
            if (::getppid() != parent) ::_exit(127);
        }
        ::dup2(out, STDOUT_FILENO);
        ::dup2(log, STDERR_FILENO);
        ::execvp(args[0], args.data());
        const std::string msg = "cannot run " + argv[0] + ": " + std::strerror(errno) + "\n";
        (void)!::write(STDERR_FILENO, msg.data(), msg.size());
        ::_exit(127);
    }
    ::close(log);
    if (out != log) ::close(out);
}

ChildProcess::ChildProcess(ChildProcess&& other) noexcept
    : pid_(other.pid_), timeout_(other.timeout_), start_(other.start_), timedOut_(other.timedOut_) {
    other.pid_ = -1;
}

ChildProcess::~ChildProcess() {
    if (pid_ <= 0) return;
    ::kill(pid_, SIGKILL);
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
}

std::optional<ProcessResult> ChildProcess::poll() {
    if (pid_ <= 0) throw std::logic_error("ChildProcess::poll after the result");
    int status = 0;
    const pid_t w = ::waitpid(pid_, &status, WNOHANG);
    if (w < 0 && errno != EINTR) throw std::runtime_error("waiting for process " + std::to_string(pid_) + " failed");
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (w != pid_) {
        if (!timedOut_ && elapsed > timeout_) {
            timedOut_ = true;
            ::kill(pid_, SIGKILL);
        }
        return std::nullopt;
    }
    pid_ = -1;
    ProcessResult r;
    r.timedOut = timedOut_;
    r.seconds = elapsed;
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return r;
}

void ChildProcess::interrupt() {
    if (pid_ > 0) ::kill(pid_, SIGINT);
}

ProcessResult runProcess(const std::vector<std::string>& argv, const std::string& logPath, double timeoutSeconds,
                         const std::string& stdoutPath) {
    ChildProcess child(argv, logPath, timeoutSeconds, stdoutPath);
    for (;;) {
        if (auto r = child.poll()) return *r;
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
}

std::string lastMessageLine(const std::string& path) {
    std::ifstream in(path);
    std::string line, last;
    while (std::getline(in, line)) {
        // Progress lines use carriage returns; keep the text after the last one.
        if (const auto cr = line.rfind('\r'); cr != std::string::npos) line = line.substr(cr + 1);
        while (!line.empty() && (line.back() == ' ' || line.back() == '\t')) line.pop_back();
        if (line.empty() || line.front() == '[') continue;
        last = line;
    }
    return last;
}

}  // namespace zm
