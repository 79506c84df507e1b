#include "batch/PairJob.h"

#include "core/Error.h"
#include "geometry/MeshValidation.h"
#include "io/AtomicFile.h"
#include "io/MeshIO.h"
#include "run/DesignReportJson.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <ctime>
#include <filesystem>

namespace fs = std::filesystem;

namespace zm {

namespace {
constexpr int kExitInterrupted = 130;

std::string relativeTo(const std::string& path, const std::string& outDir) {
    return fs::path(path).lexically_relative(fs::path(outDir)).generic_string();
}

/// Done from the files of a design that exited 0; throws with the reason otherwise.
void readOutputs(PairRecord& r, const PairFiles& f) {
    nlohmann::ordered_json j;
    try {
        j = nlohmann::ordered_json::parse(readFileToString(f.report));
    } catch (const nlohmann::json::parse_error& e) {
        throw InputError(f.report, std::string("the design report is not JSON: ") + e.what());
    }
    const DesignReport report = designReportFromJson(j, f.report);
    const TriangleMesh mesh = readMesh(f.mesh);
    const MeshValidation v = validateMesh(mesh);
    for (const MeshIssue& issue : v.issues)
        if (issue.severity == MeshIssue::Severity::Error) throw InputError(f.mesh, "bad result mesh: " + issue.message);
    if (!fs::exists(f.picture)) throw IoError(f.picture, "the design wrote no picture");
    const AnimalDesignReport& a = report.animals.at(0);
    r.energy = a.refinedEnergy.total;
    r.terms.clear();
    for (const TermValue& t : a.refinedEnergy.terms) r.terms.emplace_back(t.id, t.value);
    r.quality = report.quality;
    r.faces = static_cast<int>(mesh.faceCount());
    r.searchSeconds = a.searchSeconds;
    r.refineSeconds = a.refineSeconds;
    r.mergeSeconds = report.mergeSeconds;
}
}  // namespace

PairFiles pairFiles(const std::string& outDir, const BatchPair& pair) {
    const fs::path dir = fs::path(outDir) / pair.name();
    return {dir.string(), (dir / "result.ply").string(), (dir / "report.json").string(), (dir / "render.png").string(),
            (dir / "design.log").string()};
}

std::vector<std::string> designCommand(const std::string& zoomorph, const BatchPair& pair, const PairFiles& f,
                                       const std::vector<std::string>& designOptions, int threads) {
    std::vector<std::string> argv = {zoomorph, "design", "--base", pair.base, "--animal", pair.animal, "-o", f.mesh,
                                     "--report", f.report, "--render", f.picture};
    // The annotation the batch made for a side labelled by manifest.csv only (batch/AutoAnnotation.h).
    if (!pair.baseAnnotations.empty())
        argv.insert(argv.end(), {"--base-seg", pair.baseSegmentation, "--base-annotations", pair.baseAnnotations});
    if (!pair.animalAnnotations.empty())
        argv.insert(argv.end(), {"--animal-seg", pair.animalSegmentation, "--animal-annotations", pair.animalAnnotations});
    const bool threadsGiven = std::any_of(designOptions.begin(), designOptions.end(), [](const std::string& o) {
        return o == "--threads" || o.rfind("--threads=", 0) == 0;
    });
    if (threads > 0 && !threadsGiven) argv.insert(argv.end(), {"--threads", std::to_string(threads)});
    argv.insert(argv.end(), designOptions.begin(), designOptions.end());
    return argv;
}

void preparePairFolder(const PairFiles& f) {
    std::error_code ec;
    fs::remove_all(f.folder, ec);
    if (ec) throw IoError(f.folder, "cannot clear the pair's folder: " + ec.message());
    fs::create_directories(f.folder, ec);
    if (ec) throw IoError(f.folder, "cannot create the pair's folder: " + ec.message());
}

void completeRecord(PairRecord& r, const ProcessResult& result, const std::string& outDir) {
    const PairFiles f = pairFiles(outDir, r.pair);
    r.seconds = result.seconds;
    r.finishedAt = utcNow();
    r.mesh = relativeTo(f.mesh, outDir);
    r.report = relativeTo(f.report, outDir);
    r.picture = relativeTo(f.picture, outDir);
    r.log = relativeTo(f.log, outDir);
    r.error.clear();
    r.status = PairRecord::Status::Failed;
    if (result.timedOut) {
        r.error = "timed out after " + std::to_string(static_cast<int>(result.seconds)) + " s";
        return;
    }
    if (result.exitCode == kExitInterrupted) {
        r.status = PairRecord::Status::Pending;
        r.error = "interrupted";
        return;
    }
    if (result.exitCode != 0) {
        const std::string last = lastMessageLine(f.log);
        r.error = (result.exitCode > 128 ? "killed by signal " + std::to_string(result.exitCode - 128)
                                         : "exit " + std::to_string(result.exitCode)) +
                  (last.empty() ? std::string() : ": " + last);
        return;
    }
    try {
        readOutputs(r, f);
        r.status = PairRecord::Status::Done;
    } catch (const std::exception& e) {
        r.error = e.what();
    }
}

std::string utcNow() {
    const std::time_t t = std::time(nullptr);
    std::tm tm{};
    ::gmtime_r(&t, &tm);
    char b[32];
    std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return b;
}

}  // namespace zm
