// The only translation unit that includes OpenSubdiv.
#include "merge/LoopSmoothing.h"

#include "core/Error.h"

#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <memory>
#include <vector>

namespace zm {
namespace {

using namespace OpenSubdiv;

/// A vertex as OpenSubdiv's primvar interpolation wants it.
struct Point {
    double x = 0, y = 0, z = 0;
    void Clear(void* = nullptr) { x = y = z = 0; }
    void AddWithWeight(const Point& p, float w) {
        x += w * p.x;
        y += w * p.y;
        z += w * p.z;
    }
};

}  // namespace

TriangleMesh loopSubdivide(const TriangleMesh& mesh, int levels) {
    if (levels < 1 || levels > 3) throw UsageError("", "Loop smoothing levels must be 1, 2 or 3");
    if (mesh.empty()) throw UsageError("", "Loop smoothing: the mesh is empty");
    std::vector<int> vertsPerFace(mesh.faces.size(), 3);
    std::vector<int> indices;
    indices.reserve(3 * mesh.faces.size());
    for (const Tri& t : mesh.faces) indices.insert(indices.end(), {t[0], t[1], t[2]});
    Far::TopologyDescriptor desc;
    desc.numVertices = mesh.vertexCount();
    desc.numFaces = mesh.faceCount();
    desc.numVertsPerFace = vertsPerFace.data();
    desc.vertIndicesPerFace = indices.data();
    Sdc::Options sdc;
    sdc.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_ONLY);
    using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
    std::unique_ptr<Far::TopologyRefiner> refiner(
        Factory::Create(desc, Factory::Options(Sdc::SCHEME_LOOP, sdc)));
    if (!refiner) throw InputError("", "OpenSubdiv refused the mesh topology for Loop smoothing");
    refiner->RefineUniform(Far::TopologyRefiner::UniformOptions(levels));

    std::vector<Point> points(refiner->GetNumVerticesTotal());
    for (int v = 0; v < mesh.vertexCount(); ++v) points[v] = {mesh.vertices[v].x(), mesh.vertices[v].y(), mesh.vertices[v].z()};
    Far::PrimvarRefiner primvar(*refiner);
    Point* source = points.data();
    for (int level = 1; level <= levels; ++level) {
        Point* destination = source + refiner->GetLevel(level - 1).GetNumVertices();
        primvar.Interpolate(level, source, destination);
        source = destination;
    }
    const Far::TopologyLevel& last = refiner->GetLevel(levels);
    TriangleMesh out;
    out.vertices.reserve(last.GetNumVertices());
    for (int v = 0; v < last.GetNumVertices(); ++v) out.vertices.emplace_back(source[v].x, source[v].y, source[v].z);
    out.faces.reserve(last.GetNumFaces());
    for (int f = 0; f < last.GetNumFaces(); ++f) {
        const Far::ConstIndexArray fv = last.GetFaceVertices(f);
        out.faces.push_back({fv[0], fv[1], fv[2]});
    }
    return out;
}

}  // namespace zm
