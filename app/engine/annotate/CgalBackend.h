#pragma once
// The CGAL algorithms automatic annotation uses, behind a CGAL-free interface (CGAL is
// slow to compile: it is included only in CgalSegmentation.cpp and CgalSkeleton.cpp).
//
//  - sdfSegmentation: the Shape Diameter Function segmentation of Shapira et al. 2008
//    (CGAL::sdf_values + CGAL::segmentation_from_sdf_values): SDF per face from a cone of
//    rays, soft clustering into `clusters` SDF levels, graph-cut smoothing with
//    `smoothing`, then one segment per connected patch of a cluster. SdfSegmenter computes
//    the SDF once and segments it at several smoothings (AutoAnnotate lowers the smoothing
//    when the graph cut collapses a coarse mesh into one segment). When most inward rays
//    miss (faces oriented inwards) the SDF is recomputed on the flipped surface; when no
//    ray meets the surface at all (an open sheet) it throws InputError.
//  - SegmentOcclusion: does a segment cross the surface? (AABB tree), for the visibility
//    test of bone heat.
//  - meanCurvatureSkeleton: the mean curvature flow curve skeleton of Tagliasacchi et
//    al. 2012 (CGAL::Mean_curvature_flow_skeletonization). Precondition (checked by
//    the caller): a closed, manifold, single-component triangle mesh.
#include "geometry/TriangleMesh.h"

#include <memory>
#include <utility>
#include <vector>

namespace zm::cgal {

struct SdfOptions {
    int clusters = 5;             ///< SDF levels (CGAL default 5)
    double smoothing = 0.26;      ///< graph-cut smoothing λ in [0, 1] (CGAL default 0.26)
    double coneAngleDegrees = 120;
    int rays = 25;
};

struct SdfResult {
    std::vector<int> faceSegments;  ///< one id per face, 0..segments-1
    std::vector<double> sdf;        ///< normalised SDF per face in [0, 1]
    int segments = 0;
    int facesNotInCgalMesh = 0;     ///< non-manifold faces CGAL refused; given a neighbour's segment
};

/// The SDF of a mesh, computed once (rays, postprocessing), segmented on demand.
class SdfSegmenter {
public:
    /// Throws InputError when no ray cast inward from any face meets the surface again.
    SdfSegmenter(const TriangleMesh& mesh, const SdfOptions& options = {});
    ~SdfSegmenter();
    SdfSegmenter(const SdfSegmenter&) = delete;
    SdfSegmenter& operator=(const SdfSegmenter&) = delete;
    /// Soft clustering into `clusters` SDF levels + graph cut with `smoothing`.
    SdfResult segment(int clusters, double smoothing) const;
    bool flipped() const;          ///< the SDF was computed on the surface with faces reversed
    double missFraction() const;   ///< fraction of faces none of whose rays met the surface

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// SdfSegmenter(mesh, options).segment(options.clusters, options.smoothing).
SdfResult sdfSegmentation(const TriangleMesh& mesh, const SdfOptions& options = {});

class SegmentOcclusion {
public:
    explicit SegmentOcclusion(const TriangleMesh& mesh);
    ~SegmentOcclusion();
    SegmentOcclusion(const SegmentOcclusion&) = delete;
    SegmentOcclusion& operator=(const SegmentOcclusion&) = delete;
    /// True when the open segment a–b crosses a face of the mesh.
    bool blocked(const Vec3& a, const Vec3& b) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

struct CurveSkeleton {
    std::vector<Vec3> points;                ///< skeleton vertices
    std::vector<std::pair<int, int>> edges;  ///< undirected
    std::vector<std::vector<int>> meshVertices;  ///< surface vertices that collapsed into each
};
CurveSkeleton meanCurvatureSkeleton(const TriangleMesh& mesh);

}  // namespace zm::cgal
