#include "SelfIntersections.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <iterator>
#include <vector>

namespace zm::test {

long long selfIntersectingPairs(const TriangleMesh& mesh) {
    using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
    using Surface = CGAL::Surface_mesh<Kernel::Point_3>;
    Surface s;
    std::vector<Surface::Vertex_index> v;
    v.reserve(mesh.vertices.size());
    for (const Vec3& p : mesh.vertices) v.push_back(s.add_vertex(Kernel::Point_3(p.x(), p.y(), p.z())));
    for (const Tri& t : mesh.faces) s.add_face(v[t[0]], v[t[1]], v[t[2]]);
    std::vector<std::pair<Surface::Face_index, Surface::Face_index>> pairs;
    CGAL::Polygon_mesh_processing::self_intersections<CGAL::Parallel_if_available_tag>(s, std::back_inserter(pairs));
    return static_cast<long long>(pairs.size());
}

}  // namespace zm::test
