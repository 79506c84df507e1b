#include "shape/ShapeIO.h"

#include "core/Error.h"
#include "shape/AnnotationsJson.h"
#include "shape/SidecarFiles.h"

#include <filesystem>
#include <set>

namespace zm {
namespace fs = std::filesystem;

namespace {

std::string existing(const fs::path& p) { return fs::exists(p) ? p.string() : std::string(); }

/// Carries per-face and per-vertex data through a repair that dropped faces/vertices.
void remapAfterRepair(Shape& shape, const MeshRepairResult& r) {
    if (!r.keptFaces.empty() && shape.segmented() &&
        r.keptFaces.size() != shape.faceSegments.size()) {
        std::vector<int> segs;
        segs.reserve(r.keptFaces.size());
        for (int old : r.keptFaces) segs.push_back(shape.faceSegments[old]);
        shape.faceSegments = std::move(segs);
    }
    auto& overrides = shape.annotations.faceOverrides;
    if (!overrides.empty() && r.keptFaces.size() != 0) {
        std::map<int, FaceOverride> remapped;
        for (int f = 0; f < static_cast<int>(r.keptFaces.size()); ++f)
            if (auto it = overrides.find(r.keptFaces[f]); it != overrides.end()) remapped[f] = it->second;
        overrides = std::move(remapped);
    }
    if (shape.annotations.lbs && shape.annotations.lbs->weights.size() &&
        r.removedUnreferencedVertices > 0) {
        const Eigen::MatrixXd& W = shape.annotations.lbs->weights;
        Eigen::MatrixXd kept(static_cast<long>(r.keptVertices.size()), W.cols());
        for (long i = 0; i < kept.rows(); ++i) kept.row(i) = W.row(r.keptVertices[i]);
        shape.annotations.lbs->weights = std::move(kept);
    }
}

}  // namespace

std::vector<std::string> checkShapeConsistency(const Shape& shape, const std::string& file) {
    std::vector<std::string> warnings;
    const auto& a = shape.annotations;
    const std::vector<int> ids = shape.segmentIds();
    const std::set<int> present(ids.begin(), ids.end());
    if (shape.segmented()) {
        for (int id : ids)
            if (!a.segments.empty() && !a.segments.count(id))
                warnings.push_back("segment " + std::to_string(id) + " has no annotation entry (defaults apply)");
        for (const auto& [id, info] : a.segments)
            if (!present.count(id))
                warnings.push_back("annotated segment " + std::to_string(id) + " (" + info.name +
                                   ") has no faces in the segmentation");
    } else if (!a.segments.empty()) {
        warnings.push_back("annotations describe segments but the shape has no segmentation");
    }
    for (const auto& [face, fo] : a.faceOverrides)
        if (face >= shape.mesh.faceCount())
            throw InputError(file, "faceOverrides: face " + std::to_string(face) +
                                       " does not exist (mesh has " +
                                       std::to_string(shape.mesh.faceCount()) + " faces)");
    auto checkSegmentList = [&](const std::vector<int>& segs, const std::string& what) {
        for (int s : segs)
            if (shape.segmented() && !present.count(s))
                throw InputError(file, what + " refers to segment " + std::to_string(s) +
                                           ", which has no faces");
    };
    for (const auto& g : a.constraints.sharedTransformGroups) checkSegmentList(g, "constraints.sharedTransform");
    for (const auto& e : a.constraints.equalScales) checkSegmentList(e.segments, "constraints.equalScale");
    if (a.lbs) {
        const auto& W = a.lbs->weights;
        if (W.size() && W.rows() != shape.mesh.vertexCount())
            throw InputError(file, "skinning weights have " + std::to_string(W.rows()) +
                                       " rows but the mesh has " +
                                       std::to_string(shape.mesh.vertexCount()) + " vertices");
        if (W.size() && W.cols() != a.lbs->skeleton.boneCount())
            throw InputError(file, "skinning weights have " + std::to_string(W.cols()) +
                                       " columns but the skeleton has " +
                                       std::to_string(a.lbs->skeleton.boneCount()) + " bones");
        if (!W.size()) warnings.push_back("LBS deformer has a skeleton but no skinning weights");
    }
    if (a.role == ShapeRole::Animal && !a.hasDeformer())
        warnings.push_back("animal shape has no deformer (add \"deformer\": lbs, ffd or a plugin deformer's type)");
    return warnings;
}

LoadedShape loadShape(const std::string& meshPath, const ShapeLoadOptions& options) {
    LoadedShape out;
    out.meshPath = meshPath;
    const fs::path p(meshPath);
    Shape& shape = out.shape;
    shape.name = p.stem().string();
    shape.mesh = readMesh(meshPath, &out.import);

    out.validation = validateMesh(shape.mesh);
    for (const MeshIssue& issue : out.validation.issues)
        if (issue.severity == MeshIssue::Severity::Error) throw InputError(meshPath, issue.message);

    out.segPath = options.segPath;
    out.annotationsPath = options.annotationsPath;
    if (options.discoverSidecars) {
        const fs::path stem = p.parent_path() / p.stem();
        if (out.segPath.empty()) out.segPath = existing(stem.string() + ".seg");
        if (out.segPath.empty()) out.segPath = existing(stem.string() + "_0.seg");
        if (out.annotationsPath.empty()) out.annotationsPath = existing(stem.string() + ".shape.json");
    }
    if (!out.segPath.empty()) {
        shape.faceSegments = readSegmentation(out.segPath);
        if (static_cast<int>(shape.faceSegments.size()) != shape.mesh.faceCount())
            throw InputError(out.segPath, "has " + std::to_string(shape.faceSegments.size()) +
                                              " segment ids but the mesh " + p.filename().string() +
                                              " has " + std::to_string(shape.mesh.faceCount()) +
                                              " faces (one line per face expected)");
    }
    if (!out.annotationsPath.empty()) {
        shape.annotations = readAnnotationsJson(out.annotationsPath);
        if (!shape.annotations.name.empty()) shape.name = shape.annotations.name;
    }
    if (shape.annotations.name.empty()) shape.annotations.name = shape.name;
    const std::string annFile = out.annotationsPath.empty() ? meshPath : out.annotationsPath;
    // Check against the mesh as read (indices in the JSON refer to it), then repair.
    out.warnings = checkShapeConsistency(shape, annFile);
    if (options.repair) {
        out.repair = repairMesh(shape.mesh);
        if (out.repair.changed()) remapAfterRepair(shape, out.repair);
    }
    return out;
}

std::string saveShape(const Shape& shape, const std::string& dir, const std::string& stem,
                      const std::string& meshExtension) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw IoError(dir, "cannot create folder (" + ec.message() + ")");
    const fs::path base = fs::path(dir) / stem;
    const std::string meshPath = base.string() + "." + meshExtension;
    writeMesh(meshPath, shape.mesh);
    if (shape.segmented()) writeSegmentation(base.string() + ".seg", shape.faceSegments);
    ShapeAnnotations a = shape.annotations;
    if (a.lbs) {
        writeTgf(base.string() + ".tgf", a.lbs->skeleton);
        a.lbs->skeletonFile = stem + ".tgf";
        if (a.lbs->weights.size()) {
            writeDmat(base.string() + "-weights.dmat", a.lbs->weights);
            a.lbs->weightsFile = stem + "-weights.dmat";
        }
    }
    writeAnnotationsJson(base.string() + ".shape.json", a);
    return meshPath;
}

}  // namespace zm
