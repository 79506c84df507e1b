#include "annotate/AnimalSkeleton.h"

#include "annotate/CgalBackend.h"
#include "annotate/SkeletonEnds.h"
#include "core/Error.h"
#include "geometry/MeshTopology.h"
#include "graph/SurfaceMoments.h"

namespace zm {

std::optional<Skeleton> animalSkeleton(const TriangleMesh& mesh, const SkeletonFromCurveOptions& options, std::string* whyNot) {
    const TopologyReport topo = analyzeTopology(mesh);
    if (!topo.watertight() || topo.components != 1) {
        if (whyNot)
            *whyNot = "no skeleton: the mean curvature flow needs a closed, manifold, single-component mesh; this one has " +
                      std::to_string(topo.components) + " component(s), " + std::to_string(topo.boundaryEdges) +
                      " boundary edge(s), " + std::to_string(topo.nonManifoldEdges + topo.nonManifoldVertices) +
                      " non-manifold element(s) (close and join it first, e.g. with a remesher)";
        return std::nullopt;
    }
    try {
        const cgal::CurveSkeleton curve = cgal::meanCurvatureSkeleton(mesh);
        MomentAccumulator m;
        for (const Tri& t : mesh.faces) m.addTriangle(mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]);
        return skeletonFromCurve(curve, m.centroid(), mesh.bounds().diagonal().norm(), options);
    } catch (const Error& e) {
        if (whyNot) *whyNot = std::string("no skeleton: ") + e.what();
    } catch (const std::exception& e) {
        if (whyNot) *whyNot = std::string("no skeleton: the skeletonisation failed (") + e.what() + ")";
    }
    return std::nullopt;
}

std::vector<Vec3> skeletonEndsForUpright(const TriangleMesh& mesh) {
    const std::optional<Skeleton> sk = animalSkeleton(mesh);
    return sk ? skeletonEndPoints(*sk) : std::vector<Vec3>{};
}

}  // namespace zm
