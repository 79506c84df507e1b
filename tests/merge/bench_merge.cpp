// Merge time with and without the snap onto the inputs, in one process so that both see
// the same machine load: bench_merge PARTS_DIR [ROUNDS]
// PARTS_DIR is `zoomorph design --export-parts`'s folder. The VDR cut is applied; the
// automatic removals are not (they need the search's correspondence), so the vase's
// body stays, unlike in `zoomorph design`.
#include "merge/SurfaceFidelity.h"
#include "merge/VolumetricMerge.h"
#include "shape/ShapeIO.h"
#include "vdr/ZoneFunction.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>

int main(int argc, char** argv) {
    using namespace zm;
    if (argc < 2) {
        std::fprintf(stderr, "usage: bench_merge PARTS_DIR [ROUNDS]\n");
        return 2;
    }
    const std::filesystem::path dir = argv[1];
    const int rounds = argc > 2 ? std::stoi(argv[2]) : 3;
    const LoadedShape base = loadShape((dir / "deformed-base.ply").string());
    MergeInputs in;
    in.base = base.shape.mesh;
    in.baseFaceSegments = base.shape.faceSegments;
    in.baseFaceLabels = faceLabels(base.shape);
    in.animals.push_back(loadShape((dir / "deformed-animal.ply").string()).shape.mesh);
    std::vector<double> voxelOnly, snapped, snapOnly;
    MergeResult last;
    for (int r = 0; r < rounds; ++r)
        for (bool snap : {false, true}) {
            MergeOptions o;
            o.snapToInputs = snap;
            MergeResult m = mergeVolumetric(in, o);
            (snap ? snapped : voxelOnly).push_back(m.stats.seconds);
            if (snap) snapOnly.push_back(m.stats.snap.seconds), last = std::move(m);
        }
    auto median = [](std::vector<double> v) {
        std::sort(v.begin(), v.end());
        return v[v.size() / 2];
    };
    const FidelityReport f = surfaceFidelity(last.mesh, {in.base, in.animals[0]});
    std::printf("%s: merge %.2f s voxel only, %.2f s with the snap (snap %.2f s), median of %d; %d faces, "
                "%d of %d vertices snapped, %d on edges/corners; p90 %.2f deg\n",
                dir.filename().c_str(), median(voxelOnly), median(snapped), median(snapOnly), rounds,
                last.mesh.faceCount(), last.stats.snap.snapped, last.mesh.vertexCount(), last.stats.snap.onFeatures,
                f.angleP90);
    return 0;
}
