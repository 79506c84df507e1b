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

void checkCancel(const std::atomic<bool>* cancel) {
    if (cancel && cancel->load()) throw CancelledError();
}

/// One uniform Loop level of `mesh`.
TriangleMesh subdivideOnce(const TriangleMesh& mesh, const std::atomic<bool>* cancel) {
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
    checkCancel(cancel);
    refiner->RefineUniform(Far::TopologyRefiner::UniformOptions(1));
    checkCancel(cancel);

    std::vector<Point> points(refiner->GetNumVerticesTotal());
    for (int v = 0; v < mesh.vertexCount(); ++v) points[v] = {mesh.vertices[v].x(), mesh.vertices[v].y(), mesh.vertices[v].z()};
    Far::PrimvarRefiner primvar(*refiner);
    Point* refined = points.data() + mesh.vertexCount();
    primvar.Interpolate(1, points.data(), refined);
    checkCancel(cancel);

    const Far::TopologyLevel& last = refiner->GetLevel(1);
    TriangleMesh out;
    out.vertices.reserve(last.GetNumVertices());
    for (int v = 0; v < last.GetNumVertices(); ++v) out.vertices.emplace_back(refined[v].x, refined[v].y, refined[v].z);
    out.faces.reserve(last.GetNumFaces());
    for (int f = 0; f < last.GetNumFaces(); ++f) {
        if ((f & 0xffff) == 0) checkCancel(cancel);
        const Far::ConstIndexArray fv = last.GetFaceVertices(f);
        out.faces.push_back({fv[0], fv[1], fv[2]});
    }
    return out;
}

}  // namespace

TriangleMesh loopSubdivide(const TriangleMesh& mesh, int levels, const std::atomic<bool>* cancel) {
    if (levels < 1 || levels > 3) throw UsageError("", "Loop smoothing levels must be 1, 2 or 3");
    if (mesh.empty()) throw UsageError("", "Loop smoothing: the mesh is empty");
    TriangleMesh current = subdivideOnce(mesh, cancel);
    for (int level = 2; level <= levels; ++level) current = subdivideOnce(current, cancel);
    return current;
}

}  // namespace zm
