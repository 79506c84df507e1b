// CGAL's mean curvature flow skeleton (see CgalBackend.h).
#include "annotate/CgalBackend.h"

// Before any CGAL header: the flow's Polyhedron_3 allocates its vertices, halfedges and
// faces through CGAL_ALLOCATOR, and the order of their addresses decides the skeleton
// (AllocationArena.h). Only this file sees the definition.
#include "annotate/AllocationArena.h"
#define CGAL_ALLOCATOR(T) zm::cgal::ArenaAllocator<T>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/extract_mean_curvature_flow_skeleton.h>

#include <boost/graph/adjacency_list.hpp>

#include <exception>
#include <thread>

namespace zm::cgal {

namespace {

CurveSkeleton skeletonOnThisThread(const TriangleMesh& mesh) {
    using K = CGAL::Simple_cartesian<double>;
    using Mesh = CGAL::Surface_mesh<K::Point_3>;
    using Skeletonization = CGAL::Mean_curvature_flow_skeletonization<Mesh>;
    Mesh m;
    std::vector<Mesh::Vertex_index> v;
    for (const Vec3& p : mesh.vertices) v.push_back(m.add_vertex(K::Point_3(p.x(), p.y(), p.z())));
    for (const Tri& t : mesh.faces) m.add_face(v[t[0]], v[t[1]], v[t[2]]);
    Skeletonization::Skeleton skeleton;
    {
        AllocationArena::Scope arena;  // the flow's own objects are all gone at its end
        CGAL::extract_mean_curvature_flow_skeleton(m, skeleton);
    }

    CurveSkeleton out;
    for (auto sv : CGAL::make_range(vertices(skeleton))) {
        const auto& p = skeleton[sv].point;
        out.points.emplace_back(p.x(), p.y(), p.z());
        std::vector<int> ids;
        for (auto mv : skeleton[sv].vertices) ids.push_back(static_cast<int>(mv.idx()));
        out.meshVertices.push_back(std::move(ids));
    }
    for (auto e : CGAL::make_range(edges(skeleton)))
        out.edges.emplace_back(static_cast<int>(source(e, skeleton)), static_cast<int>(target(e, skeleton)));
    return out;
}

}  // namespace

// CGAL's mean curvature flow copies the mesh into a Polyhedron_3 and keeps the edges to
// collapse in a std::set of edge handles, which are pointers: the skeleton depends on the
// order of the addresses its allocations get. In a process whose other threads (TBB, Qt)
// have allocated and freed memory, that order changed from run to run — the same mesh gave
// a different skeleton (21 to 23 joints) on every `zoomorph annotate` (session 10). A
// thread of its own (a fresh malloc arena) made that rare but not impossible: about one
// run in ten or fifteen still differed (test_annotate_naming), so the Polyhedron_3's
// elements now come from an AllocationArena, whose addresses follow the allocations'
// order. The thread stays: the flow runs on a stack and an arena of its own, never the
// caller's (a Qt or TBB worker).
CurveSkeleton meanCurvatureSkeleton(const TriangleMesh& mesh) {
    CurveSkeleton out;
    std::exception_ptr failure;
    std::thread worker([&] {
        try {
            out = skeletonOnThisThread(mesh);
        } catch (...) {
            failure = std::current_exception();
        }
    });
    worker.join();
    if (failure) std::rethrow_exception(failure);
    return out;
}

}  // namespace zm::cgal
