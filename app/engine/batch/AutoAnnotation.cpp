#include "batch/AutoAnnotation.h"

#include "annotate/AutoAnnotate.h"
#include "annotate/DefaultLabelReferences.h"
#include "batch/PairJob.h"
#include "catalog/LibraryScan.h"
#include "core/Error.h"
#include "io/AtomicFile.h"
#include "shape/AnnotationsJson.h"
#include "shape/ShapeIO.h"
#include "shape/SidecarFiles.h"

#include <nlohmann/json.hpp>

#include <cctype>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

namespace zm {

namespace {
constexpr const char* kStampFormat = "zoomorph-auto-annotation";

/// The files' stem in OUT/.annotations: the shape's name with unsafe characters as '_',
/// and, when any was replaced, a hash of the name (so that "a/b" and "a_b" differ).
std::string cacheKey(const std::string& shape) {
    std::string key;
    bool replaced = false;
    for (char c : shape) {
        const bool safe = std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_';
        key += safe ? c : '_';
        replaced |= !safe;
    }
    if (key.empty()) key = "_", replaced = true;
    if (replaced) {
        std::uint32_t h = 2166136261u;  // FNV-1a
        for (unsigned char c : shape) h = (h ^ c) * 16777619u;
        char b[16];
        std::snprintf(b, sizeof b, "-%08x", h);
        key += b;
    }
    return key;
}

/// What the annotation depends on: the mesh, its segmentation sidecars (present or not),
/// the labels and the algorithm version.
json inputsJson(const std::string& meshPath, const ManifestLabels& l) {
    const fs::path mesh(meshPath);
    const std::string dir = mesh.parent_path().string(), stem = mesh.stem().string();
    const std::vector<FileStamp> stamps = {stampFile(dir, mesh.filename().string()), stampFile(dir, stem + ".seg"),
                                           stampFile(dir, stem + "_0.seg")};
    return {{"version", kAutoAnnotationVersion},
            {"mesh", fs::absolute(mesh).lexically_normal().string()},
            {"stamps", stampsToJson(stamps)},
            {"role", toString(l.role)},
            {"category", l.category},
            {"up", l.upKnown ? l.up : std::string("?")}};
}

struct CacheFiles {
    fs::path dir, seg, annotations, skeleton, weights, stamp;
    std::string key;
};

CacheFiles cacheFiles(const std::string& outDir, const std::string& shape) {
    CacheFiles f;
    f.key = cacheKey(shape);
    f.dir = fs::absolute(autoAnnotationDir(outDir));
    f.seg = f.dir / (f.key + ".seg");
    f.annotations = f.dir / (f.key + ".shape.json");
    f.skeleton = f.dir / (f.key + ".tgf");
    f.weights = f.dir / (f.key + "-weights.dmat");
    f.stamp = f.dir / (f.key + ".stamp.json");
    return f;
}

/// The earlier run's summary when its stamp matches `inputs` and its files are there.
bool reuse(const CacheFiles& f, const json& inputs, AnnotatedShape& a) {
    std::error_code ec;
    if (!fs::exists(f.stamp, ec) || !fs::exists(f.annotations, ec) || !fs::exists(f.seg, ec)) return false;
    try {
        const json j = json::parse(readFileToString(f.stamp.string()));
        if (j.value("format", std::string()) != kStampFormat || j.at("inputs") != inputs) return false;
        const json& s = j.at("summary");
        if (s.at("rigged").get<bool>() && (!fs::exists(f.skeleton, ec) || !fs::exists(f.weights, ec))) return false;
        a.up = s.at("up").get<std::string>();
        a.upSuggested = s.at("upSuggested").get<bool>();
        a.segmentationKept = s.at("segmentationKept").get<bool>();
        a.segments = s.at("segments").get<int>();
        a.rigged = s.at("rigged").get<bool>();
        a.seconds = s.at("seconds").get<double>();
        a.madeAt = s.at("madeAt").get<std::string>();
        return true;
    } catch (const std::exception&) {
        return false;  // an unreadable stamp: annotate again
    }
}

/// Annotates and writes the files; throws Error naming the file on failure.
void annotateInto(const CacheFiles& f, const std::string& meshPath, const ManifestLabels& l, AnnotatedShape& a) {
    const auto t0 = std::chrono::steady_clock::now();
    // As `zoomorph annotate` in place: the mesh as stored (the files describe its faces and
    // vertices; the design loads it the same way and repairs afterwards).
    ShapeLoadOptions lo;
    lo.repair = false;
    LoadedShape loaded = loadShape(meshPath, lo);
    Shape& shape = loaded.shape;
    shape.annotations.role = l.role;
    shape.annotations.category = l.category;
    AnnotateOptions o;
    o.role = l.role;
    if (l.upKnown) o.up = UpAxis::parse(l.up);
    o.segment = !shape.segmented();
    std::vector<Shape> references;
    if (l.role == ShapeRole::Base) {
        references = defaultLabelReferences(l.category);
        o.labelReferences = shapePointers(references);
    }
    const AnnotateReport r = annotateShape(shape, o);
    if (l.role == ShapeRole::Animal && !shape.annotations.hasDeformer())
        throw InputError(meshPath, "cannot be annotated as an animal: no deformer (" +
                                       (r.rigMessage.empty() ? std::string("rigging gave no skeleton") : r.rigMessage) + ")");

    std::error_code ec;
    fs::create_directories(f.dir, ec);
    if (ec) throw IoError(f.dir.string(), "cannot create the annotation folder: " + ec.message());
    fs::remove(f.stamp, ec);  // the stamp is written last: without it, nothing here is reused
    writeSegmentation(f.seg.string(), shape.faceSegments);
    ShapeAnnotations ann = shape.annotations;
    if (ann.lbs) {
        writeTgf(f.skeleton.string(), ann.lbs->skeleton);
        ann.lbs->skeletonFile = f.skeleton.filename().string();
        writeDmat(f.weights.string(), ann.lbs->weights);
        ann.lbs->weightsFile = f.weights.filename().string();
    }
    writeAnnotationsJson(f.annotations.string(), ann);

    a.up = r.up.toString();
    a.upSuggested = r.upEstimated;
    a.segmentationKept = !o.segment;
    a.segments = r.segments;
    a.rigged = r.rigged;
    a.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    a.madeAt = utcNow();
}

void writeStamp(const CacheFiles& f, const json& inputs, const AnnotatedShape& a) {
    const json j = {{"format", kStampFormat},
                    {"inputs", inputs},
                    {"summary",
                     {{"up", a.up},
                      {"upSuggested", a.upSuggested},
                      {"segmentationKept", a.segmentationKept},
                      {"segments", a.segments},
                      {"rigged", a.rigged},
                      {"seconds", a.seconds},
                      {"madeAt", a.madeAt}}}};
    const std::string text = j.dump(2) + "\n";
    writeFileAtomically(f.stamp.string(), [&](std::ostream& out) { out << text; });
}

std::string relativeTo(const fs::path& p, const std::string& outDir) {
    return p.lexically_relative(fs::absolute(outDir).lexically_normal()).generic_string();
}
}  // namespace

std::string autoAnnotationDir(const std::string& outDir) { return (fs::path(outDir) / ".annotations").string(); }

bool needsAutoAnnotation(const std::string& meshPath) {
    const fs::path p(meshPath);
    std::error_code ec;
    if (!fs::is_regular_file(p, ec)) return false;
    return !fs::exists(p.parent_path() / (p.stem().string() + ".shape.json"), ec);
}

AutoAnnotationResult autoAnnotate(const std::string& outDir, const std::string& meshPath, const ManifestLabels& labels) {
    AutoAnnotationResult r;
    AnnotatedShape& a = r.shape;
    a.shape = labels.shape;
    a.mesh = meshPath;
    a.role = labels.role;
    a.category = labels.category;
    const CacheFiles f = cacheFiles(outDir, labels.shape);
    a.annotations = relativeTo(f.annotations, outDir);
    a.segmentation = relativeTo(f.seg, outDir);
    r.annotationsPath = f.annotations.string();
    r.segmentationPath = f.seg.string();
    try {
        const json inputs = inputsJson(meshPath, labels);
        if (reuse(f, inputs, a)) {
            r.reused = true;
            return r;
        }
        annotateInto(f, meshPath, labels, a);
        writeStamp(f, inputs, a);
    } catch (const std::exception& e) {
        // Error messages name their file already ("381.off: ..."); others get the mesh's name.
        const std::string what = e.what();
        a.error = "auto-annotation failed: " +
                  (what.find(fs::path(meshPath).filename().string()) == std::string::npos ? meshPath + ": " + what : what);
    }
    return r;
}

std::string autoAnnotationLine(const AutoAnnotationResult& r) {
    const AnnotatedShape& a = r.shape;
    std::string s = a.shape + " (" + toString(a.role) + (a.category.empty() ? "" : ", " + a.category) + ", from manifest.csv)";
    if (!r.ok()) return s + ": " + a.error;
    char secs[32];
    std::snprintf(secs, sizeof secs, "%.1f", a.seconds);
    s += r.reused ? std::string(": annotation of an earlier run reused") : std::string(": auto-annotated in ") + secs + " s";
    s += ", up " + a.up + (a.upSuggested ? " (suggested)" : "") + ", " + std::to_string(a.segments) + " segments" +
         (a.segmentationKept ? " (its own segmentation)" : " (SDF)") + (a.rigged ? ", rigged" : "") + " -> " + a.annotations;
    return s;
}

}  // namespace zm
