#include "batch/BatchManifest.h"

#include "core/Error.h"
#include "io/AtomicFile.h"
#include "run/DesignReportJson.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

namespace zm {

namespace {
constexpr const char* kFormat = "zoomorph-batch";

json numberOrNull(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
double numberFrom(const json& j) { return j.is_number() ? j.get<double>() : std::nan(""); }

PairRecord::Status statusFrom(const std::string& s, const std::string& file) {
    if (s == "pending") return PairRecord::Status::Pending;
    if (s == "done") return PairRecord::Status::Done;
    if (s == "failed") return PairRecord::Status::Failed;
    throw InputError(file, "unknown pair status '" + s + "'");
}

json recordJson(const PairRecord& r) {
    json j;
    j["name"] = r.pair.name();
    j["base"] = r.pair.base;
    j["animal"] = r.pair.animal;
    j["baseName"] = r.pair.baseName;
    j["animalName"] = r.pair.animalName;
    j["up"] = r.pair.up;
    j["kernelScore"] = numberOrNull(r.pair.kernelScore);
    j["status"] = toString(r.status);
    j["error"] = r.error;
    j["worker"] = r.worker;
    j["seconds"] = r.seconds;
    j["finishedAt"] = r.finishedAt;
    if (r.status == PairRecord::Status::Done) {
        j["energy"] = numberOrNull(r.energy);
        json terms = json::object();
        for (const auto& [id, v] : r.terms) terms[id] = numberOrNull(v);
        j["terms"] = terms;
        j["quality"] = qualityJson(r.quality);
        j["faces"] = r.faces;
        j["timings"] = {{"searchSeconds", r.searchSeconds}, {"refineSeconds", r.refineSeconds}, {"mergeSeconds", r.mergeSeconds}};
    }
    j["files"] = {{"mesh", r.mesh}, {"report", r.report}, {"picture", r.picture}, {"log", r.log}};
    j["autoAnnotated"] = r.autoAnnotated;
    return j;
}

json annotatedJson(const AnnotatedShape& a) {
    return {{"shape", a.shape},           {"mesh", a.mesh},
            {"annotations", a.annotations}, {"segmentation", a.segmentation},
            {"role", toString(a.role)},   {"category", a.category},
            {"up", a.up},                 {"upSuggested", a.upSuggested},
            {"segmentationKept", a.segmentationKept}, {"segments", a.segments},
            {"rigged", a.rigged},         {"seconds", a.seconds},
            {"madeAt", a.madeAt},         {"error", a.error}};
}

AnnotatedShape annotatedFrom(const json& j) {
    AnnotatedShape a;
    a.shape = j.at("shape").get<std::string>();
    a.mesh = j.value("mesh", std::string());
    a.annotations = j.value("annotations", std::string());
    a.segmentation = j.value("segmentation", std::string());
    a.role = parseRole(j.value("role", std::string("base")));
    a.category = j.value("category", std::string());
    a.up = j.value("up", std::string());
    a.upSuggested = j.value("upSuggested", false);
    a.segmentationKept = j.value("segmentationKept", false);
    a.segments = j.value("segments", 0);
    a.rigged = j.value("rigged", false);
    a.seconds = j.value("seconds", 0.0);
    a.madeAt = j.value("madeAt", std::string());
    a.error = j.value("error", std::string());
    return a;
}

PairRecord recordFrom(const json& j, const std::string& file) {
    PairRecord r;
    r.pair.base = j.at("base").get<std::string>();
    r.pair.animal = j.at("animal").get<std::string>();
    r.pair.baseName = j.at("baseName").get<std::string>();
    r.pair.animalName = j.at("animalName").get<std::string>();
    r.pair.up = j.value("up", std::string("+y"));
    r.pair.kernelScore = numberFrom(j.at("kernelScore"));
    r.status = statusFrom(j.at("status").get<std::string>(), file);
    r.error = j.value("error", std::string());
    r.worker = j.value("worker", std::string());
    r.seconds = j.value("seconds", 0.0);
    r.finishedAt = j.value("finishedAt", std::string());
    if (r.status == PairRecord::Status::Done) {
        r.energy = numberFrom(j.at("energy"));
        for (const auto& [id, v] : j.at("terms").items()) r.terms.emplace_back(id, numberFrom(v));
        r.quality = qualityFromJson(j.at("quality"));
        r.faces = j.at("faces").get<int>();
        const json& t = j.at("timings");
        r.searchSeconds = t.at("searchSeconds").get<double>();
        r.refineSeconds = t.at("refineSeconds").get<double>();
        r.mergeSeconds = t.at("mergeSeconds").get<double>();
    }
    const json& f = j.at("files");
    r.mesh = f.at("mesh").get<std::string>();
    r.report = f.at("report").get<std::string>();
    r.picture = f.at("picture").get<std::string>();
    r.log = f.at("log").get<std::string>();
    r.autoAnnotated = j.value("autoAnnotated", std::vector<std::string>{});
    return r;
}

/// A CSV field: quoted when it holds a comma, a quote or a line break.
std::string csvField(const std::string& s) {
    if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

std::string csvNumber(double v) {
    if (!std::isfinite(v)) return "";
    std::ostringstream o;
    o.precision(8);
    o << v;
    return o.str();
}
}  // namespace

std::string toString(PairRecord::Status s) {
    switch (s) {
        case PairRecord::Status::Pending: return "pending";
        case PairRecord::Status::Done: return "done";
        case PairRecord::Status::Failed: return "failed";
    }
    return "pending";
}

PairRecord* BatchManifest::find(const std::string& name) {
    for (PairRecord& r : records)
        if (r.pair.name() == name) return &r;
    return nullptr;
}

AnnotatedShape* BatchManifest::annotated(const std::string& shape) {
    for (AnnotatedShape& a : annotatedShapes)
        if (a.shape == shape) return &a;
    return nullptr;
}

int BatchManifest::count(PairRecord::Status s) const {
    int n = 0;
    for (const PairRecord& r : records) n += r.status == s;
    return n;
}

std::string batchManifestPath(const std::string& outDir) { return (fs::path(outDir) / "batch.json").string(); }

std::string manifestJsonText(const BatchManifest& m) {
    json j;
    j["format"] = kFormat;
    j["version"] = BatchManifest::kFormatVersion;
    j["source"] = m.source;
    j["designOptions"] = m.designOptions;
    j["summary"] = {{"pairs", m.records.size()},
                    {"done", m.count(PairRecord::Status::Done)},
                    {"failed", m.count(PairRecord::Status::Failed)},
                    {"pending", m.count(PairRecord::Status::Pending)}};
    j["pairs"] = json::array();
    for (const PairRecord& r : m.records) j["pairs"].push_back(recordJson(r));
    j["annotatedShapes"] = json::array();
    for (const AnnotatedShape& a : m.annotatedShapes) j["annotatedShapes"].push_back(annotatedJson(a));
    return j.dump(2) + "\n";
}

std::string manifestCsvText(const BatchManifest& m) {
    // The term columns: every term id any done pair has, in first-seen order.
    std::vector<std::string> termIds;
    for (const PairRecord& r : m.records)
        for (const auto& [id, v] : r.terms)
            if (std::find(termIds.begin(), termIds.end(), id) == termIds.end()) termIds.push_back(id);
    std::ostringstream o;
    o << "name,base,animal,status,kernelScore,energy";
    for (const std::string& id : termIds) o << ",E_" << csvField(id);
    o << ",animalKept,salientKept,coincidence,intrusion,stands,standMarginRelative,pieces,closed,manifold,"
         "normalDeviationP90Degrees,faces,seconds,worker,mesh,report,picture,error,autoAnnotated\n";
    for (const PairRecord& r : m.records) {
        const bool done = r.status == PairRecord::Status::Done;
        o << csvField(r.pair.name()) << ',' << csvField(r.pair.base) << ',' << csvField(r.pair.animal) << ','
          << toString(r.status) << ',' << csvNumber(r.pair.kernelScore) << ',' << (done ? csvNumber(r.energy) : "");
        for (const std::string& id : termIds) {
            std::string v;
            for (const auto& [tid, value] : r.terms)
                if (tid == id) v = csvNumber(value);
            o << ',' << v;
        }
        const DesignQuality& q = r.quality;
        if (done)
            o << ',' << csvNumber(q.animalKept) << ',' << csvNumber(q.salientKept) << ',' << csvNumber(q.coincidence) << ','
              << csvNumber(q.intrusion) << ',' << (q.stands ? 1 : 0) << ',' << csvNumber(q.standMarginRelative) << ','
              << q.pieces << ',' << (q.closed ? 1 : 0) << ',' << (q.manifold ? 1 : 0) << ','
              << csvNumber(q.normalDeviationP90Degrees) << ',' << r.faces;
        else
            o << ",,,,,,,,,,,";
        o << ',' << csvNumber(r.seconds) << ',' << csvField(r.worker) << ',' << csvField(r.mesh) << ',' << csvField(r.report)
          << ',' << csvField(r.picture) << ',' << csvField(r.error) << ',';
        std::string names;
        for (const std::string& n : r.autoAnnotated) names += (names.empty() ? "" : ";") + n;
        o << csvField(names) << '\n';
    }
    return o.str();
}

void writeBatchManifest(const std::string& outDir, const BatchManifest& m) {
    const std::string csv = manifestCsvText(m), text = manifestJsonText(m);
    writeFileAtomically((fs::path(outDir) / "batch.csv").string(), [&](std::ostream& out) { out << csv; });
    writeFileAtomically(batchManifestPath(outDir), [&](std::ostream& out) { out << text; });
}

BatchManifest readBatchManifest(const std::string& outDir) {
    const std::string path = batchManifestPath(outDir);
    BatchManifest m;
    if (!fs::exists(path)) return m;
    try {
        const json j = json::parse(readFileToString(path));
        if (j.value("format", std::string()) != kFormat) throw InputError(path, "is not a zoomorph batch manifest");
        if (j.at("version").get<int>() > BatchManifest::kFormatVersion)
            throw InputError(path, "was written by a newer zoomorph (manifest version " + j.at("version").dump() + ")");
        m.source = j.value("source", std::string());
        m.designOptions = j.value("designOptions", std::vector<std::string>{});
        for (const json& p : j.at("pairs")) m.records.push_back(recordFrom(p, path));
        for (const json& a : j.value("annotatedShapes", json::array())) m.annotatedShapes.push_back(annotatedFrom(a));
    } catch (const Error&) {
        throw;
    } catch (const std::exception& e) {
        throw InputError(path, std::string("is not a valid batch manifest: ") + e.what());
    }
    return m;
}

}  // namespace zm
