// The only translation unit of the engine that includes CGAL's simplification headers
// (they are heavy to compile: keep it that way).
#include "proxy/MeshDecimation.h"

#include "core/Error.h"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_simplification/Edge_collapse_visitor_base.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Bounded_normal_change_placement.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Constrained_placement.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Count_stop_predicate.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/LindstromTurk_cost.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/LindstromTurk_placement.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>

#include <map>

namespace zm {
namespace {
using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
namespace SMS = CGAL::Surface_mesh_simplification;
}  // namespace

TriangleMesh decimateMesh(const TriangleMesh& input, int targetFaces, const std::vector<int>& faceClasses) {
    if (targetFaces < 4) throw UsageError("", "proxy size must be at least 4 faces");
    if (!faceClasses.empty() && faceClasses.size() != input.faces.size())
        throw UsageError("", "decimation needs one face class per face");
    if (input.faceCount() <= targetFaces) return input;
    Mesh m;
    std::vector<Mesh::Vertex_index> vs;
    std::vector<int> classOfFace;  // indexed by the Surface_mesh face index
    vs.reserve(input.vertices.size());
    for (const Vec3& v : input.vertices) vs.push_back(m.add_vertex(Point(v.x(), v.y(), v.z())));
    int rejected = 0;
    for (std::size_t f = 0; f < input.faces.size(); ++f) {
        const Tri& t = input.faces[f];
        const Mesh::Face_index added = m.add_face(vs[t[0]], vs[t[1]], vs[t[2]]);
        if (added == Mesh::null_face()) {
            ++rejected;
            continue;
        }
        if (!faceClasses.empty()) {
            if (classOfFace.size() <= static_cast<std::size_t>(added.idx())) classOfFace.resize(added.idx() + 1, 0);
            classOfFace[added.idx()] = faceClasses[f];
        }
    }
    if (rejected > 0 || !CGAL::is_triangle_mesh(m)) {
        // Non-manifold input cannot be represented as a halfedge mesh: keep full resolution.
        return input;
    }
    // Lindstrom–Turk placement, bounded so that no face normal flips (keeps the proxy
    // free of fold-overs, which would break inside tests and visibility).
    SMS::Count_stop_predicate<Mesh> stop(static_cast<std::size_t>(targetFaces) * 3 / 2);  // edges ≈ 1.5 × faces
    using Placement = SMS::Bounded_normal_change_placement<SMS::LindstromTurk_placement<Mesh>>;
    if (classOfFace.empty()) {
        SMS::edge_collapse(m, stop, CGAL::parameters::get_cost(SMS::LindstromTurk_cost<Mesh>()).get_placement(Placement()));
    } else {
        // Class borders are constrained edges: never collapsed, and an edge collapsing into
        // one keeps the border's vertex (Constrained_placement).
        auto constrained = m.add_property_map<Mesh::Edge_index, bool>("e:class-border", false).first;
        for (Mesh::Edge_index e : m.edges()) {
            const Mesh::Halfedge_index h = m.halfedge(e), o = m.opposite(h);
            if (m.is_border(h) || m.is_border(o)) continue;
            constrained[e] = classOfFace[m.face(h).idx()] != classOfFace[m.face(o).idx()];
        }
        SMS::Constrained_placement<Placement, decltype(constrained)> placement(constrained);
        SMS::edge_collapse(m, stop, CGAL::parameters::get_cost(SMS::LindstromTurk_cost<Mesh>())
                                        .get_placement(placement)
                                        .edge_is_constrained_map(constrained));
    }
    m.collect_garbage();

    TriangleMesh out;
    std::map<Mesh::Vertex_index, int> index;
    for (Mesh::Vertex_index v : m.vertices()) {
        index[v] = out.vertexCount();
        const Point& p = m.point(v);
        out.vertices.emplace_back(p.x(), p.y(), p.z());
    }
    for (Mesh::Face_index f : m.faces()) {
        Tri t;
        int k = 0;
        for (Mesh::Vertex_index v : CGAL::vertices_around_face(m.halfedge(f), m)) t[k++] = index[v];
        out.faces.push_back(t);
    }
    return out;
}

}  // namespace zm
