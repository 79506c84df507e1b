#include "merge/Printability.h"

#include "geometry/MeshAdjacency.h"
#include "vdr/MeshQuery.h"

#include <algorithm>
#include <cstdint>
#include <map>
#include <unordered_set>

namespace zm {

std::vector<std::string> PrintabilityReport::problems() const {
    std::vector<std::string> p;
    if (!topology.closed()) p.push_back("not closed: " + std::to_string(topology.boundaryEdges) + " boundary edges");
    if (!topology.manifold())
        p.push_back("not manifold: " + std::to_string(topology.nonManifoldEdges) + " edges, " +
                    std::to_string(topology.nonManifoldVertices) + " vertices");
    if (!topology.oriented()) p.push_back("inconsistently oriented");
    if (topology.components > 1) {
        std::string s = std::to_string(topology.components) + " separate pieces (faces:";
        for (std::size_t i = 0; i < componentFaces.size() && i < 6; ++i) s += " " + std::to_string(componentFaces[i]);
        p.push_back(s + (componentFaces.size() > 6 ? " ...)" : ")"));
    }
    if (volume <= 0) p.push_back("non-positive volume (inside out?)");
    return p;
}

PrintabilityReport printabilityReport(const TriangleMesh& mesh) {
    PrintabilityReport r;
    r.topology = analyzeTopology(mesh);
    int count = 0;
    const std::vector<int> comp = faceComponents(mesh, &count);
    std::map<int, int> sizes;
    for (int c : comp) ++sizes[c];
    for (const auto& [c, n] : sizes) r.componentFaces.push_back(n);
    std::sort(r.componentFaces.rbegin(), r.componentFaces.rend());
    r.volume = mesh.signedVolume();
    r.surfaceArea = mesh.surfaceArea();
    r.bounds = mesh.bounds();
    if (mesh.empty()) return r;

    std::vector<Vec3> normals;
    vertexNormals(mesh.vertices, mesh.faces, normals);
    const double eps = 1e-6 * r.bounds.diagonal().norm();
    std::vector<Vec3> origins, dirs;
    for (int v = 0; v < mesh.vertexCount(); ++v) {
        if (normals[v].squaredNorm() == 0) continue;
        origins.push_back(mesh.vertices[v] - eps * normals[v]);
        dirs.push_back(-normals[v]);
    }
    MeshQuery query(mesh);
    std::vector<std::optional<RayHit>> hits;
    query.firstHits(origins, dirs, hits);
    std::vector<double> lengths;
    for (const auto& h : hits)
        if (h) lengths.push_back(h->t + eps);
    if (!lengths.empty()) {
        const std::size_t k = lengths.size() / 100;
        std::nth_element(lengths.begin(), lengths.begin() + k, lengths.end());
        r.thinnest = lengths[k];
    }
    return r;
}

}  // namespace zm

namespace zm {

namespace {

/// Keeps the faces of the components with keep[c], dropping the vertices no face uses.
void keepComponents(TriangleMesh& mesh, const std::vector<int>& faceComponent, const std::vector<char>& keep) {
    std::vector<Tri> kept;
    for (int f = 0; f < mesh.faceCount(); ++f)
        if (keep[faceComponent[f]]) kept.push_back(mesh.faces[f]);
    mesh.faces = std::move(kept);
    std::vector<int> remap(mesh.vertices.size(), -1);
    std::vector<Vec3> vertices;
    for (Tri& t : mesh.faces)
        for (int k = 0; k < 3; ++k) {
            if (remap[t[k]] < 0) {
                remap[t[k]] = static_cast<int>(vertices.size());
                vertices.push_back(mesh.vertices[t[k]]);
            }
            t[k] = remap[t[k]];
        }
    mesh.vertices = std::move(vertices);
}

}  // namespace

std::vector<int> removeSmallComponents(TriangleMesh& mesh, double fraction) {
    int count = 0;
    const std::vector<int> comp = faceComponents(mesh, &count);
    if (count <= 1) return {};
    std::vector<int> sizes(count, 0);
    for (int c : comp) ++sizes[c];
    const int largest = *std::max_element(sizes.begin(), sizes.end());
    std::vector<int> removed;
    std::vector<char> keep(count, 1);
    for (int c = 0; c < count; ++c)
        if (sizes[c] < fraction * largest) {
            removed.push_back(sizes[c]);
            keep[c] = 0;
        }
    if (!removed.empty()) keepComponents(mesh, comp, keep);
    return removed;
}

std::vector<int> fillEnclosedVoids(TriangleMesh& mesh) {
    int count = 0;
    const std::vector<int> comp = faceComponents(mesh, &count);
    if (count <= 1) return {};
    // A component is closed when each of its directed edges has its opposite.
    std::unordered_set<std::uint64_t> directed;
    auto key = [](int a, int b) { return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b); };
    for (const Tri& t : mesh.faces)
        for (int k = 0; k < 3; ++k) directed.insert(key(t[k], t[(k + 1) % 3]));
    std::vector<char> closed(count, 1);
    std::vector<double> volume(count, 0.0);
    std::vector<int> sizes(count, 0);
    for (int f = 0; f < mesh.faceCount(); ++f) {
        const Tri& t = mesh.faces[f];
        const int c = comp[f];
        ++sizes[c];
        for (int k = 0; k < 3; ++k)
            if (!directed.count(key(t[(k + 1) % 3], t[k]))) closed[c] = 0;
        volume[c] += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]])) / 6.0;
    }
    std::vector<int> removed;
    std::vector<char> keep(count, 1);
    for (int c = 0; c < count; ++c)
        if (closed[c] && volume[c] < 0) {
            removed.push_back(sizes[c]);
            keep[c] = 0;
        }
    // Nothing but cavities (an inside-out mesh) is not a solid with air pockets: leave it.
    if (removed.empty() || static_cast<int>(removed.size()) == count) return {};
    keepComponents(mesh, comp, keep);
    return removed;
}

}  // namespace zm
