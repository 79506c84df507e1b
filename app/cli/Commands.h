#pragma once
// The subcommands of `zoomorph`. Each returns the process exit code and throws
// zm::Error subclasses for the failures main() turns into one-line messages.
#include <string>
#include <vector>

namespace zm::cli {

/// Exit codes (documented in docs/cli.md and `zoomorph --help`).
enum ExitCode {
    kExitOk = 0,
    kExitInputError = 1,   ///< a file is malformed or inconsistent
    kExitUsageError = 2,   ///< bad command line or impossible parameter
    kExitIoError = 3,      ///< a file could not be read or written
    kExitInternal = 4,     ///< a bug: please report it
    kExitInterrupted = 130 ///< stopped by Ctrl-C; nothing half written
};

using Args = std::vector<std::string>;

int runInfo(const Args& args);
int runConvert(const Args& args);
int runReorient(const Args& args);
int runLibrary(const Args& args);
int runRender(const Args& args);
int runPlugins(const Args& args);
int runEnergy(const Args& args);
int runZone(const Args& args);
int runDesign(const Args& args);
int runLibraryIndex(const Args& args);  // args after "library index"
int runRank(const Args& args);
int runSearch(const Args& args);
int runRefine(const Args& args);
int runAnnotate(const Args& args);
int runBatch(const Args& args);

}  // namespace zm::cli
