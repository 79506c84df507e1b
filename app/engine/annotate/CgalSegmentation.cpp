// CGAL's SDF segmentation and AABB-tree segment queries (see CgalBackend.h).
#include "annotate/CgalBackend.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/mesh_segmentation.h>

#include "core/Error.h"

#include <cmath>

namespace zm::cgal {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using VI = Mesh::Vertex_index;
using FI = Mesh::Face_index;

/// Surface_mesh of `mesh` (faces reversed when `flip`); faces it refuses (non-manifold)
/// get no CGAL face (-1 in map).
Mesh toSurfaceMesh(const TriangleMesh& mesh, std::vector<int>& cgalFaceOfFace, bool flip = false) {
    Mesh m;
    std::vector<VI> v;
    v.reserve(mesh.vertices.size());
    for (const Vec3& p : mesh.vertices) v.push_back(m.add_vertex(K::Point_3(p.x(), p.y(), p.z())));
    cgalFaceOfFace.assign(mesh.faces.size(), -1);
    for (int f = 0; f < mesh.faceCount(); ++f) {
        const Tri& t = mesh.faces[f];
        const FI fi = flip ? m.add_face(v[t[0]], v[t[2]], v[t[1]]) : m.add_face(v[t[0]], v[t[1]], v[t[2]]);
        if (fi != Mesh::null_face()) cgalFaceOfFace[f] = static_cast<int>(fi.idx());
    }
    return m;
}

}  // namespace

struct SdfSegmenter::Impl {
    const TriangleMesh* source = nullptr;
    Mesh mesh;
    std::vector<int> cgalFace;
    Mesh::Property_map<FI, double> sdf;
    bool flipped = false;
    double missFraction = 0;
};

SdfSegmenter::SdfSegmenter(const TriangleMesh& mesh, const SdfOptions& options) : impl_(std::make_unique<Impl>()) {
    impl_->source = &mesh;
    const double cone = options.coneAngleDegrees * CGAL_PI / 180.0;
    const auto rays = static_cast<std::size_t>(options.rays);
    // Raw SDF (no postprocessing): faces whose rays all miss get -1. Rays go against the
    // face normal, so a surface oriented inwards misses almost everywhere: try it flipped.
    for (const bool flip : {false, true}) {
        std::vector<int> cgalFace;
        Mesh m = toSurfaceMesh(mesh, cgalFace, flip);
        auto sdf = m.add_property_map<FI, double>("f:sdf", 0.0).first;
        CGAL::sdf_values(m, sdf, cone, rays, false);
        std::size_t misses = 0, n = 0;
        for (const FI f : faces(m)) misses += sdf[f] < 0, ++n;
        const double miss = n ? static_cast<double>(misses) / static_cast<double>(n) : 1.0;
        if (!flip || miss < impl_->missFraction) {
            impl_->mesh = std::move(m);
            impl_->cgalFace = std::move(cgalFace);
            impl_->sdf = impl_->mesh.property_map<FI, double>("f:sdf").first;
            impl_->flipped = flip;
            impl_->missFraction = miss;
        }
        if (impl_->missFraction <= 0.5) break;
    }
    if (impl_->missFraction >= 1.0)
        throw InputError("", "SDF segmentation: no ray cast inward from the surface meets it again, so the shape "
                             "diameter is undefined (an open sheet or a one-sided surface?); close the mesh or segment it by hand");
    // Faces without a hit get their neighbours' average, then bilateral smoothing and
    // normalisation to [0, 1] (what sdf_values(..., true) does).
    const auto range = CGAL::sdf_values_postprocessing(impl_->mesh, impl_->sdf);
    bool finite = std::isfinite(range.first) && std::isfinite(range.second) && range.second >= range.first;
    for (const FI f : faces(impl_->mesh)) finite = finite && std::isfinite(impl_->sdf[f]);
    if (!finite)
        throw InputError("", "SDF segmentation: the shape diameter could not be computed on most of the surface "
                             "(an open or one-sided mesh?); close the mesh or segment it by hand");
}

SdfSegmenter::~SdfSegmenter() = default;
bool SdfSegmenter::flipped() const { return impl_->flipped; }
double SdfSegmenter::missFraction() const { return impl_->missFraction; }

SdfResult SdfSegmenter::segment(int clusters, double smoothing) const {
    const TriangleMesh& mesh = *impl_->source;
    Mesh& m = impl_->mesh;
    auto [sid, created] = m.add_property_map<FI, std::size_t>("f:sid", 0);
    (void)created;
    const std::size_t count =
        CGAL::segmentation_from_sdf_values(m, impl_->sdf, sid, static_cast<std::size_t>(clusters), smoothing);
    const std::vector<int>& cgalFace = impl_->cgalFace;
    SdfResult r;
    r.segments = static_cast<int>(count);
    r.faceSegments.assign(mesh.faces.size(), -1);
    r.sdf.assign(mesh.faces.size(), 0.0);
    for (int f = 0; f < mesh.faceCount(); ++f) {
        if (cgalFace[f] < 0) continue;
        const FI fi(static_cast<Mesh::size_type>(cgalFace[f]));
        r.faceSegments[f] = static_cast<int>(sid[fi]);
        r.sdf[f] = impl_->sdf[fi];
    }
    // Faces CGAL refused: the segment of a face sharing a vertex, propagated until none is left.
    for (int f = 0; f < mesh.faceCount(); ++f) r.facesNotInCgalMesh += cgalFace[f] < 0;
    if (r.facesNotInCgalMesh > 0) {
        std::vector<int> vertexSegment(mesh.vertices.size(), -1);
        bool changed = true;
        while (changed) {
            changed = false;
            for (int f = 0; f < mesh.faceCount(); ++f)
                if (r.faceSegments[f] >= 0)
                    for (int c = 0; c < 3; ++c) vertexSegment[mesh.faces[f][c]] = r.faceSegments[f];
            for (int f = 0; f < mesh.faceCount(); ++f)
                if (r.faceSegments[f] < 0)
                    for (int c = 0; c < 3; ++c)
                        if (vertexSegment[mesh.faces[f][c]] >= 0) {
                            r.faceSegments[f] = vertexSegment[mesh.faces[f][c]];
                            changed = true;
                            break;
                        }
        }
        for (int& s : r.faceSegments)
            if (s < 0) s = 0;
    }
    return r;
}

SdfResult sdfSegmentation(const TriangleMesh& mesh, const SdfOptions& options) {
    return SdfSegmenter(mesh, options).segment(options.clusters, options.smoothing);
}

struct SegmentOcclusion::Impl {
    using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
    using Traits = CGAL::AABB_traits<K, Primitive>;
    using Tree = CGAL::AABB_tree<Traits>;
    Mesh mesh;
    Tree tree;
};

SegmentOcclusion::SegmentOcclusion(const TriangleMesh& mesh) : impl_(std::make_unique<Impl>()) {
    std::vector<int> unused;
    impl_->mesh = toSurfaceMesh(mesh, unused);
    impl_->tree.insert(faces(impl_->mesh).first, faces(impl_->mesh).second, impl_->mesh);
    impl_->tree.build();
}

SegmentOcclusion::~SegmentOcclusion() = default;

bool SegmentOcclusion::blocked(const Vec3& a, const Vec3& b) const {
    if ((a - b).squaredNorm() == 0) return false;
    return impl_->tree.do_intersect(K::Segment_3(K::Point_3(a.x(), a.y(), a.z()), K::Point_3(b.x(), b.y(), b.z())));
}

}  // namespace zm::cgal
