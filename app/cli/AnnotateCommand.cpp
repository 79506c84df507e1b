// `zoomorph annotate MESH [-o DIR] [--role base|animal] [--category C] [--up AXIS] [--clusters K]
//                   [--smoothing L] [--keep-segmentation] [--no-rig] [--force] [--json]`
// Automatic annotation of an imported mesh (annotate/AutoAnnotate.h): a suggested upright
// axis, the SDF segmentation, and for animals a mean-curvature-flow skeleton with
// bone-heat weights. Writes NAME.seg and NAME.shape.json (+ NAME.tgf, NAME-weights.dmat)
// beside the mesh, or into DIR together with a copy of the (repaired) mesh. Existing
// NAME.seg / NAME.shape.json are only replaced with --force.
#include "ArgParser.h"
#include "Commands.h"

#include "annotate/AutoAnnotate.h"
#include "annotate/DefaultLabelReferences.h"
#include "core/Error.h"
#include "io/MeshIO.h"
#include "shape/AnnotationsJson.h"
#include "shape/ShapeIO.h"
#include "shape/SidecarFiles.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <iostream>

namespace zm::cli {
namespace {
namespace fs = std::filesystem;

/// The sidecars of saveShape without rewriting the mesh (the mesh stays byte-identical).
void writeSidecars(const Shape& shape, const fs::path& dir, const std::string& stem) {
    const fs::path base = dir / stem;
    writeSegmentation(base.string() + ".seg", shape.faceSegments);
    ShapeAnnotations a = shape.annotations;
    if (a.lbs) {
        writeTgf(base.string() + ".tgf", a.lbs->skeleton);
        a.lbs->skeletonFile = stem + ".tgf";
        writeDmat(base.string() + "-weights.dmat", a.lbs->weights);
        a.lbs->weightsFile = stem + "-weights.dmat";
    }
    writeAnnotationsJson(base.string() + ".shape.json", a);
}

}  // namespace

int runAnnotate(const Args& args) {
    ArgParser p;
    p.option("output").option("role").option("category").option("up").option("clusters").option("smoothing")
        .flag("keep-segmentation").flag("no-rig").flag("force").flag("json");
    p.parse(args);
    if (p.positionals().size() != 1)
        throw UsageError("", "usage: zoomorph annotate MESH [-o DIR] [--role base|animal] [--category C] [--up AXIS] [--clusters K] "
                             "[--smoothing L] [--keep-segmentation] [--no-rig] [--force] [--json]");
    const fs::path mesh = p.positionals()[0];
    if (!fs::exists(mesh)) throw IoError(mesh.string(), "no such file");
    const fs::path meshDir = mesh.parent_path().empty() ? fs::path(".") : mesh.parent_path();
    const fs::path outDir = p.has("output") ? fs::path(p.value("output")) : meshDir;
    std::error_code ec;
    const bool inPlace = fs::exists(outDir, ec) && fs::equivalent(outDir, meshDir, ec);
    const std::string stem = mesh.stem().string();

    AnnotateOptions o;
    if (p.has("role")) {
        try {
            o.role = parseRole(p.value("role"));
        } catch (const Error& e) {
            throw UsageError("", std::string("option --role: ") + e.what());
        }
    }
    if (p.has("up")) {
        try {
            o.up = UpAxis::parse(p.value("up"));
        } catch (const Error& e) {
            throw UsageError("", std::string("option --up: ") + e.what());
        }
    }
    o.sdf.clusters = static_cast<int>(p.number("clusters", o.sdf.clusters, 2, 20));
    o.sdf.smoothing = p.number("smoothing", o.sdf.smoothing, 0, 1);
    o.segment = !p.has("keep-segmentation");
    o.rig = !p.has("no-rig");

    for (const std::string ext : {".seg", ".shape.json"}) {
        const fs::path target = outDir / (stem + ext);
        if (fs::exists(target) && !p.has("force") && !(ext == std::string(".seg") && !o.segment))
            throw UsageError("", target.string() + " exists; pass --force to replace it");
    }

    // In place the mesh file is left untouched, so the sidecars must match it as stored:
    // no repair. Into another folder the repaired mesh is written with the sidecars.
    ShapeLoadOptions lo;
    lo.repair = !inPlace;
    LoadedShape loaded = loadShape(mesh.string(), lo);
    if (o.segment) loaded.shape.faceSegments.clear();
    if (p.has("category")) loaded.shape.annotations.category = p.value("category");
    // Label transfer references: the default library's bases of the shape's category, or
    // all of them when the category is unknown or has none (DefaultLabelReferences.h).
    const std::vector<Shape> references = defaultLabelReferences(loaded.shape.annotations.category);
    o.labelReferences = shapePointers(references);
    const AnnotateReport r = annotateShape(loaded.shape, o);

    std::string meshOut = mesh.string();
    if (inPlace) {
        writeSidecars(loaded.shape, outDir, stem);
    } else {
        std::string ext = mesh.extension().string();
        if (!ext.empty()) ext = ext.substr(1);
        for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        const auto exportable = supportedExportExtensions();
        if (std::find(exportable.begin(), exportable.end(), ext) == exportable.end()) ext = "ply";
        meshOut = saveShape(loaded.shape, outDir.string(), stem, ext);
    }

    const auto& s = loaded.shape;
    nlohmann::ordered_json segmentNames = nlohmann::ordered_json::object();
    for (const auto& [id, info] : s.annotations.segments) segmentNames[std::to_string(id)] = info.name;
    nlohmann::ordered_json saliencyJson = nlohmann::ordered_json::object();
    for (const auto& [id, m] : r.segmentSaliency) saliencyJson[std::to_string(id)] = m;
    if (p.has("json")) {
        nlohmann::ordered_json j = {
            {"mesh", meshOut},
            {"folder", outDir.string()},
            {"role", toString(s.annotations.role)},
            {"up", r.up.toString()},
            {"upEstimated", r.upEstimated},
            {"upMargin", r.upright.margin},
            {"upConfidence", r.upEstimated ? r.upright.confidence : 1.0},
            {"sdfSegments", r.sdfSegments},
            {"smoothing", r.smoothing},
            {"segments", r.segments},
            {"rigged", r.rigged},
            {"joints", r.joints},
            {"bones", r.bones},
            {"rigMessage", r.rigMessage},
            {"naming", r.namingMethod},
            {"segmentNames", segmentNames},
            {"suggested", {{"salient", r.salientSuggested},
                           {"salientByMeshSaliency", r.salientByMeshSaliency},
                           {"segmentSaliency", saliencyJson},
                           {"labelsFrom", r.labels.references},
                           {"labelledRoles", r.labels.matched},
                           {"unlabelledRoles", r.labels.unmatched},
                           {"faceOverrides", r.labels.faceOverrides}}},
            {"seconds", {{"segmentation", r.segmentSeconds}, {"skeleton", r.skeletonSeconds}, {"weights", r.weightsSeconds}}},
            {"messages", r.messages}};
        std::cout << j.dump(2) << "\n";
    } else {
        std::cout << "annotated " << meshOut << ": " << toString(s.annotations.role) << ", up " << r.up.toString()
                  << (r.upEstimated ? " (suggested, confidence " + std::to_string(r.upright.confidence).substr(0, 4) + ")" : "")
                  << ", " << r.segments << " segments";
        std::string names;
        for (const auto& [id, info] : s.annotations.segments) names += (names.empty() ? "" : ", ") + info.name;
        if (!names.empty()) std::cout << " (" << names << ")";
        if (!r.salientSuggested.empty()) std::cout << ", salient suggested: " << r.salientSuggested.front();
        if (r.labels.references > 0)
            std::cout << ", VDR labels suggested from " << r.labels.references << " labelled shape(s)";
        if (r.rigged) std::cout << ", skeleton of " << r.joints << " joints / " << r.bones << " bones with bone-heat weights";
        std::cout << "\n";
    }
    if (!r.rigMessage.empty()) std::cerr << "zoomorph annotate: " << mesh.string() << ": " << r.rigMessage << "\n";
    for (const std::string& m : r.messages) std::cerr << "zoomorph annotate: " << mesh.string() << ": " << m << "\n";
    return kExitOk;
}

}  // namespace zm::cli
