// A stand-in for `zoomorph` with only this area's commands, for the CLI tests before the
// lead registers them in app/cli/main.cpp:
//   catalog_cli library index DIR ...   catalog_cli rank ...   catalog_cli annotate ...
// Errors become one-line messages and exit codes exactly as in main.cpp.
#include "Commands.h"

#include "core/Error.h"

#include <iostream>

namespace zm::cli {
int runLibraryIndex(const Args& args);
int runRank(const Args& args);
int runAnnotate(const Args& args);
}  // namespace zm::cli

int main(int argc, char** argv) {
    using namespace zm::cli;
    if (argc < 2) return kExitUsageError;
    const std::string command = argv[1];
    Args rest(argv + 2, argv + argc);
    try {
        if (command == "library" && !rest.empty() && rest[0] == "index")
            return runLibraryIndex(Args(rest.begin() + 1, rest.end()));
        if (command == "rank") return runRank(rest);
        if (command == "annotate") return runAnnotate(rest);
        throw zm::UsageError("", "unknown command '" + command + "'");
    } catch (const zm::UsageError& e) {
        std::cerr << "zoomorph " << command << ": " << e.what() << "\n";
        return kExitUsageError;
    } catch (const zm::IoError& e) {
        std::cerr << "zoomorph " << command << ": " << e.what() << "\n";
        return kExitIoError;
    } catch (const zm::Error& e) {
        std::cerr << "zoomorph " << command << ": " << e.what() << "\n";
        return kExitInputError;
    } catch (const std::exception& e) {
        std::cerr << "zoomorph " << command << ": internal error: " << e.what() << "\n";
        return kExitInternal;
    }
}
