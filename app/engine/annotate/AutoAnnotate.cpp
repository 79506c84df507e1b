#include "annotate/AutoAnnotate.h"

#include "annotate/AnimalSkeleton.h"
#include "annotate/MeshSaliency.h"
#include "annotate/SkeletonEnds.h"

#include "core/Error.h"
#include "deform/SegmentAdjacency.h"
#include "geometry/MeshTopology.h"
#include "graph/SurfaceMoments.h"
#include "proxy/AttributeTransfer.h"
#include "proxy/MeshDecimation.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <optional>

namespace zm {
namespace {

double since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

std::string shortNumber(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", x);
    return buf;
}

std::vector<int> renumberByFirstFace(const std::vector<int>& seg) {
    std::map<int, int> id;
    std::vector<int> out(seg.size());
    for (std::size_t f = 0; f < seg.size(); ++f) {
        auto [it, inserted] = id.emplace(seg[f], static_cast<int>(id.size()));
        out[f] = it->second;
    }
    return out;
}

}  // namespace

std::vector<int> mergeSmallSegments(const TriangleMesh& mesh, const std::vector<int>& faceSegments, double minArea) {
    std::vector<int> seg = densify(faceSegments).faceSegment;
    const double total = mesh.surfaceArea();
    while (true) {
        const DenseSegmentation d = densify(seg);
        const int k = d.count();
        if (k <= 1) break;
        std::vector<double> area(k, 0.0);
        for (int f = 0; f < mesh.faceCount(); ++f) area[d.faceSegment[f]] += mesh.faceArea(f);
        int smallest = -1;
        for (int s = 0; s < k; ++s)
            if (area[s] < minArea * total && (smallest < 0 || area[s] < area[smallest])) smallest = s;
        if (smallest < 0) break;
        int target = -1;
        double longest = -1;
        for (const SegmentContact& c : segmentContacts(mesh, d.faceSegment, k)) {
            if (c.a != smallest && c.b != smallest) continue;
            const int other = c.a == smallest ? c.b : c.a;
            if (c.length > longest) longest = c.length, target = other;
        }
        if (target < 0) {
            // An isolated sliver (its own component): merge into the largest segment.
            target = smallest == 0 ? 1 : 0;
            for (int s = 0; s < k; ++s)
                if (s != smallest && area[s] > area[target]) target = s;
        }
        for (int f = 0; f < mesh.faceCount(); ++f) seg[f] = d.faceSegment[f] == smallest ? target : d.faceSegment[f];
    }
    return renumberByFirstFace(seg);
}

AnnotateReport annotateShape(Shape& shape, const AnnotateOptions& options) {
    AnnotateReport r;
    const auto step = [&options](const char* name, double fraction) {
        if (options.cancel && options.cancel->load()) throw CancelledError();
        if (options.progress) options.progress(name, fraction);
    };
    const TriangleMesh& full = shape.mesh;
    if (full.empty() || !(full.surfaceArea() > 0)) throw InputError(shape.name, "annotate: the mesh has no faces or no area");
    // Very large meshes: annotate a proxy, carry the result back below.
    TriangleMesh proxy;
    const bool viaProxy = options.maxDirectFaces > 0 && full.faceCount() > options.maxDirectFaces;
    if (viaProxy) {
        const auto t = std::chrono::steady_clock::now();
        proxy = decimateMesh(full, std::max(1000, options.proxyFaces));
        r.proxyFaces = proxy.faceCount();
        r.proxySeconds = since(t);
        r.messages.push_back("the mesh has " + std::to_string(full.faceCount()) + " faces: segmented and rigged on a " +
                             std::to_string(proxy.faceCount()) + "-face proxy, the result carried back to every face");
    }
    const TriangleMesh& mesh = viaProxy ? proxy : full;
    ShapeAnnotations& a = shape.annotations;
    if (options.role) a.role = *options.role;
    if (a.name.empty()) a.name = shape.name;

    // 0. Skeleton for animals (the upright's legs cue and the rig below use it).
    std::optional<Skeleton> skeleton;
    if (a.role == ShapeRole::Animal && options.rig) {
        step("skeleton", 0.0);
        const auto t = std::chrono::steady_clock::now();
        skeleton = animalSkeleton(mesh, options.skeleton, &r.rigMessage);
        r.skeletonSeconds = since(t);
    }

    // 1. Upright.
    step("upright", 0.25);
    if (options.up) {
        r.up = *options.up;
    } else {
        UprightHints hints;
        if (skeleton) hints.skeletonEnds = skeletonEndPoints(*skeleton);
        r.upright = estimateUpright(mesh, hints);
        r.up = r.upright.up;
        r.upEstimated = true;
        if (r.upright.uncertain())
            r.messages.push_back("upright " + r.up.toString() + " is uncertain (confidence " + shortNumber(r.upright.confidence) +
                                 ", score margin " + shortNumber(r.upright.margin) + "); check it or pass --up");
    }
    a.up = r.up;

    // A kept segmentation without names (a .seg and no annotations, such as the
    // benchmark's human segmentations) is named and gets suggestions like a new one.
    const bool unnamed = std::none_of(a.segments.begin(), a.segments.end(),
                                      [](const auto& s) { return !s.second.name.empty(); });
    // 2. Segmentation (Shapira et al. SDF via CGAL), slivers merged.
    if (options.segment || !shape.segmented()) {
        step("segmentation", 0.3);
        const auto t0 = std::chrono::steady_clock::now();
        std::optional<cgal::SdfSegmenter> segmenter;
        try {
            segmenter.emplace(mesh, options.sdf);
        } catch (const InputError& e) {
            throw InputError(shape.name, e.problem().empty() ? e.what() : e.problem());
        }
        r.sdfFlipped = segmenter->flipped();
        if (r.sdfFlipped)
            r.messages.push_back("the faces seem to point inwards: the shape diameter was measured on the reversed surface");
        double smoothing = options.sdf.smoothing, used = smoothing;
        cgal::SdfResult sdf = segmenter->segment(options.sdf.clusters, smoothing);
        std::vector<int> merged = mergeSmallSegments(mesh, sdf.faceSegments, options.minSegmentArea);
        const auto count = [](const std::vector<int>& seg) { return densify(seg).count(); };
        for (int retry = 0; retry < options.smoothingRetries && count(merged) < options.minSegments && smoothing > 0; ++retry) {
            smoothing *= 0.5;
            cgal::SdfResult next = segmenter->segment(options.sdf.clusters, smoothing);
            std::vector<int> nextMerged = mergeSmallSegments(mesh, next.faceSegments, options.minSegmentArea);
            if (count(nextMerged) > count(merged)) sdf = std::move(next), merged = std::move(nextMerged), used = smoothing;
        }
        if (used != options.sdf.smoothing)
            r.messages.push_back("SDF smoothing " + shortNumber(options.sdf.smoothing) + " left fewer than " +
                                 std::to_string(options.minSegments) + " segments; used " + shortNumber(used));
        if (count(merged) < options.minSegments)
            r.messages.push_back("the SDF segmentation found only " + std::to_string(count(merged)) +
                                 " segment(s) even with smoothing " + shortNumber(smoothing) + "; segment it by hand");
        r.smoothing = used;
        r.sdfSegments = sdf.segments;
        if (sdf.facesNotInCgalMesh > 0)
            r.messages.push_back(std::to_string(sdf.facesNotInCgalMesh) +
                                 " non-manifold faces were segmented with a neighbouring face");
        if (viaProxy) {
            const auto t = std::chrono::steady_clock::now();
            merged = mergeSmallSegments(full, transferFaceValues(mesh, merged, full), options.minSegmentArea);
            r.proxySeconds += since(t);
        }
        shape.faceSegments = std::move(merged);
        r.segmentSeconds = since(t0);
        a.segments.clear();
        a.faceOverrides.clear();
        a.constraints = {};
    }
    const std::vector<int> ids = shape.segmentIds();
    r.segments = static_cast<int>(ids.size());
    step("names", 0.85);
    const bool fresh = options.segment || unnamed;
    if (options.name && fresh) {
        const std::vector<int> meshSegments = viaProxy ? transferFaceValues(full, shape.faceSegments, mesh) : shape.faceSegments;
        const SegmentNames names = nameSegments(mesh, meshSegments, a.role, r.up, skeleton ? &*skeleton : nullptr, a.category);
        for (const auto& [id, n] : names.names) a.segments[id].name = n;
        r.namingMethod = names.method;
        // Mesh saliency (Lee et al. 2005) per segment, shown beside the suggestion.
        if (options.suggest && options.saliency && a.role == ShapeRole::Animal)
            for (const auto& [id, m] : segmentMeans(mesh, meshSegments, meshSaliency(mesh))) r.segmentSaliency[id] = m;
        // Suggestions: the head is salient (Section 6.3); without a head, the segment of the
        // highest mean mesh saliency. Bases get transferred labels (below).
        if (options.suggest && a.role == ShapeRole::Animal) {
            int salient = names.headSegment;
            if (salient < 0 && !r.segmentSaliency.empty()) {
                salient = r.segmentSaliency.begin()->first;
                for (const auto& [id, m] : r.segmentSaliency)
                    if (m > r.segmentSaliency.at(salient)) salient = id;
                r.salientByMeshSaliency = true;
            }
            if (salient >= 0) {
                a.segments[salient].salient = true;
                r.salientSuggested.push_back(names.names.count(salient) ? names.names.at(salient) : "part-" + std::to_string(salient));
            }
        }
    }
    for (int id : ids)
        if (!a.segments.count(id)) a.segments[id].name = "part-" + std::to_string(id);
    if (options.suggest && a.role == ShapeRole::Base && fresh && !options.labelReferences.empty()) {
        r.labels = transferLabels(shape, options.labelReferences);
        if (!r.labels.unmatched.empty()) {
            std::string list;
            for (const std::string& u : r.labels.unmatched) list += (list.empty() ? "" : ", ") + u;
            r.messages.push_back("no labelled reference has segments named " + list + ": left at free/inf, label them by hand");
        }
    }

    // 3. Rig animals: MCF skeleton + bone heat.
    if (a.role == ShapeRole::Animal && options.rig) {
        if (skeleton) {
            step("weights", 0.9);
            try {
                const auto t1 = std::chrono::steady_clock::now();
                const cgal::SegmentOcclusion occlusion(mesh);
                LbsDeformerSpec lbs;
                lbs.skeleton = *skeleton;
                lbs.weights = boneHeatWeights(mesh, *skeleton, [&](const Vec3& p, const Vec3& q) { return occlusion.blocked(p, q); });
                if (viaProxy) lbs.weights = transferVertexRows(mesh, lbs.weights, full, true);
                r.weightsSeconds = since(t1);
                r.joints = skeleton->jointCount();
                r.bones = skeleton->boneCount();
                a.lbs = std::move(lbs);
                a.ffd.reset();
                r.rigged = true;
            } catch (const Error& e) {
                r.rigMessage = std::string("no skeleton weights: ") + e.what();
            } catch (const std::exception& e) {
                r.rigMessage = std::string("no skeleton weights: the bone-heat solve failed (") + e.what() + ")";
            }
        }
        if (!r.rigged && !a.lbs && !a.ffd) {
            a.ffd = FfdDeformerSpec{};
            r.messages.push_back("using a free-form deformation lattice as the animal's deformer instead");
        }
    }
    if (options.progress) options.progress("done", 1.0);
    return r;
}

}  // namespace zm
