#pragma once
// Puts the remeshed union back onto its inputs away from the seam (issue 14, point 8).
//
// Paper Section 7.3 smooths the union only "at the locations where the base shape and
// animal shape intersect"; elsewhere the result should be the deformed inputs, not their
// voxel copy (terraced, crisp edges rounded by a voxel). Each vertex the caller assigns
// to an input surface is moved onto it:
//   - planar and curved regions: onto the closest point of that surface;
//   - crisp edges and corners: the closest point of a vertex next to a convex edge lies
//     on one of the two faces, never on the edge, so projection alone leaves a one-voxel
//     chamfer. Where the closest-face normals of a vertex's neighbours differ by more than
//     `featureAngle`, the vertex goes to the point of its voxel cell that best fits their
//     tangent planes (the quadric of dual contouring, Ju et al. 2002), provided that
//     point is on the surface: a chain of vertices along the edge.
//   - quads of the dual mesher are split only after the vertices moved, along the
//     diagonal whose midpoint lies closer to the surface (on a crisp edge: the diagonal
//     along the edge, not across it).
// Safety: a vertex farther than `maxMoveVoxels` from its surface, whose closest face
// faces away from its own normal (another sheet of a thin part), or whose target is
// buried in the union (the hidden part of an input's overlapping pieces: a chair post
// inside its seat, a tail against a flank), stays. After moving, a
// face whose normal turned by 90° or more from the unsnapped surface's normal there, or
// which became degenerate, is a fold: its vertices go back, until no face folds. The
// connectivity is never changed, so the result stays closed, manifold and oriented.
#include "geometry/TriangleMesh.h"

#include <functional>
#include <vector>

namespace zm {

class MeshQuery;

/// The dual mesher's output, outward (counter-clockwise seen from outside), quads not
/// yet split.
struct QuadMesh {
    std::vector<Vec3> vertices;
    std::vector<Tri> triangles;
    std::vector<Eigen::Vector4i> quads;
};

struct SnapOptions {
    double voxelSize = 0;        ///< required: the grid's voxel (cells have corners at integer multiples)
    double maxMoveVoxels = 1;    ///< farther from its surface: a cut or a fillet, the vertex stays
    /// Degrees between neighbouring closest normals that make a crisp edge. Low, because
    /// the inputs are faceted at the voxel scale (a chair post is a prism): 10° halves the
    /// base's deviation of 20° on the default chair, 3° gains nothing more.
    double featureAngle = 10;
    /// Signed distance of the union at a point (negative inside), thread-safe; when set, a
    /// target deeper inside than `maxBuriedVoxels` is refused.
    std::function<double(const Vec3&)> unionDistance;
    double maxBuriedVoxels = 0.5;
};

struct SnapStats {
    int candidates = 0;     ///< vertices assigned to a surface
    int snapped = 0;        ///< moved onto (or towards) their surface
    int onFeatures = 0;     ///< of these, placed on a crisp edge or corner
    int tooFar = 0;         ///< refused: farther than maxMoveVoxels
    int otherSheet = 0;     ///< refused: the closest face faces away
    int buried = 0;         ///< refused: the closest point is inside the union
    int folds = 0;          ///< refused: moving would fold a face
    double seconds = 0;
};

/// surface[v] indexes `surfaces` (-1: v stays where it is); weight[v] in [0, 1] is how
/// much of the way to the surface v goes (the caller fades it out towards the seam).
/// Throws UsageError for inconsistent sizes or a non-positive voxel size.
TriangleMesh snapToSurfaces(const QuadMesh& mesh, const std::vector<const MeshQuery*>& surfaces,
                            const std::vector<int>& surface, const std::vector<double>& weight,
                            const SnapOptions& options, SnapStats* stats = nullptr);

/// The mesh as meshed: every quad split along its shorter diagonal.
TriangleMesh triangulate(const QuadMesh& mesh);

}  // namespace zm
