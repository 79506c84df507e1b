// Measures a design result against the deformed inputs it was merged from (issue 14,
// point 8): merge_fidelity RESULT.ply PARTS_DIR [VOXEL]
// PARTS_DIR is `zoomorph design --export-parts`'s folder (deformed-base.ply,
// deformed-animal*.ply). Prints the normal deviation away from the seam
// (merge/SurfaceFidelity.h), the topology, and the self-intersecting face pairs.
#include "SelfIntersections.h"
#include "geometry/MeshTopology.h"
#include "io/MeshIO.h"
#include "merge/SurfaceFidelity.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <cstdio>
#include <filesystem>
#include <string>

namespace {
/// Angle between the normals of faces sharing an edge (how faceted the input itself is).
double dihedralPercentile(const zm::TriangleMesh& m, double q) {
    std::map<std::pair<int, int>, int> firstFace;
    std::vector<double> angles;
    for (int f = 0; f < m.faceCount(); ++f)
        for (int k = 0; k < 3; ++k) {
            int a = m.faces[f][k], b = m.faces[f][(k + 1) % 3];
            if (a > b) std::swap(a, b);
            const auto [it, fresh] = firstFace.emplace(std::make_pair(a, b), f);
            if (!fresh)
                angles.push_back(std::acos(std::clamp(m.faceNormal(f).dot(m.faceNormal(it->second)), -1.0, 1.0)) * 180 / M_PI);
        }
    if (angles.empty()) return 0;
    std::sort(angles.begin(), angles.end());
    return angles[static_cast<std::size_t>(q * (angles.size() - 1))];
}
}  // namespace

int main(int argc, char** argv) {
    using namespace zm;
    if (argc < 3) {
        std::fprintf(stderr, "usage: merge_fidelity RESULT.ply PARTS_DIR [VOXEL]\n");
        return 2;
    }
    const TriangleMesh result = readMesh(argv[1]);
    std::vector<TriangleMesh> inputs{readMesh((std::filesystem::path(argv[2]) / "deformed-base.ply").string())};
    for (int k = 1;; ++k) {
        const auto name = std::filesystem::path(argv[2]) /
                          (k == 1 ? std::string("deformed-animal.ply") : "deformed-animal-" + std::to_string(k) + ".ply");
        if (!std::filesystem::exists(name)) break;
        inputs.push_back(readMesh(name.string()));
    }
    FidelityOptions o;
    if (argc > 3) o.voxelSize = std::stod(argv[3]);
    const FidelityReport f = surfaceFidelity(result, inputs, o);
    for (std::size_t k = 0; k < inputs.size(); ++k)
        std::printf("input %zu (%d faces, mean edge %.2f voxels, dihedral p50 %.2f p90 %.2f deg): %d result faces "
                    "measured, angle p90 %.3f deg\n",
                    k, inputs[k].faceCount(), std::sqrt(2 * inputs[k].surfaceArea() / inputs[k].faceCount()) / f.voxelSize,
                    dihedralPercentile(inputs[k], 0.5), dihedralPercentile(inputs[k], 0.9), f.measuredByInput[k],
                    f.angleP90ByInput[k]);
    const TopologyReport t = analyzeTopology(result);
    std::printf("faces %d measured %d seam %d cut %d voxel %.6g\n", f.faces, f.measured, f.seam, f.cut, f.voxelSize);
    std::printf("angle p50 %.3f p90 %.3f p99 %.3f max %.2f deg; distance p90 %.3g max %.3g voxels\n", f.angleP50,
                f.angleP90, f.angleP99, f.angleMax, f.distanceP90 / f.voxelSize, f.distanceMax / f.voxelSize);
    std::printf("closed %d manifold %d oriented %d components %d self-intersecting pairs %lld\n", t.closed(),
                t.manifold(), t.oriented(), t.components, test::selfIntersectingPairs(result));
    return 0;
}
