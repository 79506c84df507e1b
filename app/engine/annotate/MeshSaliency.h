#pragma once
// Mesh saliency (Lee, Varshney and Jacobs, "Mesh Saliency", SIGGRAPH 2005) — the automatic
// salience the paper points to for Section 6.3 — as a per-vertex value in [0, 1].
//
//  1. C(v): the mean curvature at each vertex (cotangent formula over mixed Voronoi areas,
//     Meyer et al. 2003; signed by the area-weighted vertex normal: convex > 0).
//  2. G(C, v, σ): the Gaussian-weighted average of C over the vertices x within 2σ of v,
//     weights exp(−|x − v|² / 2σ²) (Euclidean distance, as in the paper).
//  3. S_i(v) = |G(C, v, σ_i) − G(C, v, 2σ_i)| for σ_i ∈ scales · ε, ε = epsilonFraction of the
//     bounding-box diagonal (the paper: 2ε … 6ε, ε = 0.3 %).
//  4. Each S_i is normalised to [0, 1] and multiplied by (1 − m̄_i)², m̄_i the mean of its
//     local maxima (a vertex not below its one-ring) other than the global one — the
//     paper's non-linear suppression, which favours maps with few strong peaks; the sum
//     over the scales is normalised to [0, 1].
// Cost: every vertex gathers the vertices within 4σ_max (a uniform grid), O(n · k) for k
// neighbours; a 16k-vertex horse takes well under a second.
// Input: a triangle mesh (any topology; isolated vertices get 0). Output: one value per
// vertex, all 0 for a mesh without area.
#include "geometry/TriangleMesh.h"

#include <vector>

namespace zm {

struct MeshSaliencyOptions {
    double epsilonFraction = 0.003;            ///< ε as a fraction of the bounding-box diagonal
    std::vector<double> scales = {2, 3, 4, 5, 6};  ///< σ_i / ε
};

std::vector<double> meshSaliency(const TriangleMesh& mesh, const MeshSaliencyOptions& options = {});

/// Signed mean curvature per vertex (step 1; exposed for tests).
std::vector<double> vertexMeanCurvature(const TriangleMesh& mesh);

/// Area-weighted mean of a per-vertex value over each segment's faces (a face: the mean of
/// its three vertices). Keys: the segment ids of `faceSegments`.
std::vector<std::pair<int, double>> segmentMeans(const TriangleMesh& mesh, const std::vector<int>& faceSegments,
                                                 const std::vector<double>& vertexValues);

}  // namespace zm
