#pragma once
// The printability report of a result mesh (issue "merge"): closed, manifold, oriented,
// number of components (and how big each is, so the user sees what got disconnected),
// volume, bounding box, and an estimate of the thinnest region.
//
// Thinnest region: at every vertex a ray is cast inward along the negated vertex normal
// to the opposite surface (the "shape diameter" of Shapira et al.); the estimate is the
// 1st percentile of these lengths (the minimum alone is dominated by creases).
#include "geometry/MeshTopology.h"
#include "geometry/TriangleMesh.h"

#include <string>
#include <vector>

namespace zm {

struct PrintabilityReport {
    TopologyReport topology;
    std::vector<int> componentFaces;  ///< faces per component, largest first
    double volume = 0;
    double surfaceArea = 0;
    Eigen::AlignedBox3d bounds;
    double thinnest = 0;  ///< estimated thinnest wall/limb, in model units
    bool printable() const { return topology.watertight() && topology.components == 1 && volume > 0; }
    /// One line per problem, empty when printable.
    std::vector<std::string> problems() const;
};

PrintabilityReport printabilityReport(const TriangleMesh& mesh);

}  // namespace zm

namespace zm {
/// Removes connected components with fewer than `fraction` of the largest component's
/// faces (debris left by carving at voxel scale). Returns the face counts removed.
std::vector<int> removeSmallComponents(TriangleMesh& mesh, double fraction);

/// Fills the cavities sealed inside the solid: removes every closed component whose signed
/// volume is negative (an inward-facing surface, the wall of an air pocket the merge enclosed
/// between the animal and the base: table + cow left two, under the top between the cow's
/// back and the apron). The result is the same solid without the pocket, which a print
/// could not empty, and its pieces are the physical pieces. Returns the face counts removed.
std::vector<int> fillEnclosedVoids(TriangleMesh& mesh);
}  // namespace zm
