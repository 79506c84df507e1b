// `zoomorph info SHAPE [--seg FILE] [--annotations FILE] [--json]`
// Mesh and annotation summary plus validation. Exit 0 when the shape is usable (it may
// still have warnings), non-zero when it is not.
#include "ArgParser.h"
#include "Commands.h"
#include "ShapeArgument.h"

#include "core/Error.h"

#include <nlohmann/json.hpp>

#include <iomanip>
#include <iostream>
#include <map>

namespace zm::cli {
namespace {

std::string labelText(const VdrLabel& l) {
    std::string s = l.zone == VdrLabel::Zone::Free ? "free" : "restricted";
    return s + (l.infinite() ? " inf" : " " + std::to_string(l.distance).substr(0, 6));
}

nlohmann::ordered_json summary(const LoadedShape& loaded) {
    const Shape& s = loaded.shape;
    const TriangleMesh& m = s.mesh;
    nlohmann::ordered_json j;
    j["file"] = loaded.meshPath;
    j["name"] = s.name;
    j["role"] = toString(s.annotations.role);
    j["category"] = s.annotations.category;
    j["up"] = s.annotations.up.toString();
    j["vertices"] = m.vertexCount();
    j["faces"] = m.faceCount();
    const auto box = m.bounds();
    j["bounds"] = {{"min", {box.min().x(), box.min().y(), box.min().z()}},
                   {"max", {box.max().x(), box.max().y(), box.max().z()}}};
    j["surfaceArea"] = m.surfaceArea();
    j["volume"] = m.signedVolume();
    const TopologyReport& t = loaded.validation.topology;
    j["topology"] = {{"closed", t.closed()},       {"manifold", t.manifold()},
                     {"oriented", t.oriented()},   {"components", t.components},
                     {"boundaryEdges", t.boundaryEdges}, {"nonManifoldEdges", t.nonManifoldEdges},
                     {"nonManifoldVertices", t.nonManifoldVertices}};
    auto& issues = j["issues"] = nlohmann::ordered_json::array();
    for (const MeshIssue& i : loaded.validation.issues)
        issues.push_back({{"severity", i.severity == MeshIssue::Severity::Error ? "error" : "warning"},
                          {"code", i.code}, {"message", i.message}});
    j["warnings"] = loaded.warnings;
    const MeshRepairResult& r = loaded.repair;
    j["repairs"] = {{"removedDegenerateFaces", r.removedDegenerateFaces},
                    {"removedDuplicateFaces", r.removedDuplicateFaces},
                    {"removedUnreferencedVertices", r.removedUnreferencedVertices},
                    {"flippedOrientation", r.flippedOrientation},
                    {"polygonsTriangulated", loaded.import.polygonsTriangulated},
                    {"verticesWelded", loaded.import.verticesWelded}};
    j["segmentation"] = loaded.segPath;
    j["annotations"] = loaded.annotationsPath;
    std::map<int, int> faceCount;
    for (int id : s.faceSegments) ++faceCount[id];
    auto& segs = j["segments"] = nlohmann::ordered_json::array();
    for (const auto& [id, count] : faceCount) {
        nlohmann::ordered_json seg{{"id", id}, {"faces", count}};
        if (auto it = s.annotations.segments.find(id); it != s.annotations.segments.end()) {
            seg["name"] = it->second.name;
            seg["vdr"] = labelText(it->second.vdr);
            seg["salient"] = it->second.salient;
        }
        segs.push_back(seg);
    }
    if (s.annotations.lbs) {
        const auto& lbs = *s.annotations.lbs;
        j["deformer"] = {{"type", "lbs"}, {"joints", lbs.skeleton.jointCount()},
                         {"bones", lbs.skeleton.boneCount()},
                         {"weights", {lbs.weights.rows(), lbs.weights.cols()}}};
    } else if (s.annotations.ffd) {
        j["deformer"] = {{"type", "ffd"}, {"lattice", {s.annotations.ffd->nx, s.annotations.ffd->ny, s.annotations.ffd->nz}}};
    } else if (s.annotations.pluginDeformer) {
        // A plugin's block (SDK 1.3), as the file has it: only the plugin knows its keys.
        j["deformer"] = nlohmann::ordered_json::parse(s.annotations.pluginDeformer->json);
    }
    return j;
}

void printText(const nlohmann::ordered_json& j) {
    std::cout << j["name"].get<std::string>() << "  (" << j["file"].get<std::string>() << ")\n"
              << "  role " << j["role"].get<std::string>() << ", up " << j["up"].get<std::string>()
              << (j["category"].get<std::string>().empty() ? "" : ", category " + j["category"].get<std::string>()) << "\n"
              << "  " << j["vertices"] << " vertices, " << j["faces"] << " faces, area "
              << j["surfaceArea"].get<double>() << ", volume " << j["volume"].get<double>() << "\n";
    const auto& t = j["topology"];
    std::cout << "  topology: " << (t["closed"].get<bool>() ? "closed" : "open") << ", "
              << (t["manifold"].get<bool>() ? "manifold" : "non-manifold") << ", "
              << (t["oriented"].get<bool>() ? "consistently oriented" : "inconsistently oriented") << ", "
              << t["components"] << (t["components"].get<int>() == 1 ? " component\n" : " components\n");
    for (const auto& i : j["issues"])
        std::cout << "  " << i["severity"].get<std::string>() << ": " << i["message"].get<std::string>() << "\n";
    for (const auto& w : j["warnings"]) std::cout << "  warning: " << w.get<std::string>() << "\n";
    if (!j["segmentation"].get<std::string>().empty())
        std::cout << "  segmentation: " << j["segmentation"].get<std::string>() << "\n";
    if (!j["annotations"].get<std::string>().empty())
        std::cout << "  annotations: " << j["annotations"].get<std::string>() << "\n";
    if (!j["segments"].empty()) {
        std::cout << "  segments:\n";
        for (const auto& s : j["segments"]) {
            std::cout << "    " << std::setw(3) << s["id"].get<int>() << "  " << std::setw(6)
                      << s["faces"].get<int>() << " faces";
            if (s.contains("name"))
                std::cout << "  " << std::left << std::setw(14) << s["name"].get<std::string>()
                          << std::right << " vdr " << s["vdr"].get<std::string>()
                          << (s["salient"].get<bool>() ? "  salient" : "");
            std::cout << "\n";
        }
    }
    if (j.contains("deformer")) std::cout << "  deformer: " << j["deformer"].dump() << "\n";
}

}  // namespace

int runInfo(const Args& args) {
    ArgParser p;
    p.option("seg").option("annotations").flag("json").flag("no-repair");
    p.parse(args);
    if (p.positionals().size() != 1) throw UsageError("", "usage: zoomorph info SHAPE [--seg FILE] [--annotations FILE] [--json]");
    const LoadedShape loaded = resolveShapeArgument(
        p.positionals()[0], {p.value("seg"), p.value("annotations"), !p.has("no-repair")});
    const auto j = summary(loaded);
    if (p.has("json")) std::cout << j.dump(2) << "\n";
    else printText(j);
    return kExitOk;
}

}  // namespace zm::cli
