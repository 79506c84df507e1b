#pragma once
// Runs a program as a child process (fork + execvp), its output into files, with a
// timeout: how the quality suite calls the real `zoomorph` CLI, so that it judges exactly
// what users get. A failing or hanging child never stops the suite.
#include <string>
#include <vector>

namespace zm::suite {

struct ProcessResult {
    int exitCode = -1;      ///< exit status; 128 + N when killed by signal N
    bool timedOut = false;  ///< killed after the timeout
    double seconds = 0;     ///< wall time
};

/// argv[0] is the program (searched on PATH when it has no slash). stderr (and stdout,
/// unless stdoutPath is given) are appended to logPath. Throws std::runtime_error when
/// the log cannot be opened or the process cannot be started.
ProcessResult runProcess(const std::vector<std::string>& argv, const std::string& logPath, double timeoutSeconds,
                         const std::string& stdoutPath = {});

/// The last non-empty line of a text file that is not a progress line ("[...] ..."):
/// the error message of a failed run. Empty when there is none.
std::string lastMessageLine(const std::string& path);

}  // namespace zm::suite
