// Timing harness for the optimisation (issue 5 figures in docs/benchmarks.md):
//   build/bin/bench_optimize [BASE ANIMAL ...]     (default: chair horse  mug octopus  tricycle dolphin)
// For each pair, with the CLI's settings (3000-face proxies, 2 threads, seed 1): the
// correspondence search time and nodes, the refinement time and generations, the energy
// after search and after refinement, and the mean time of a base-shape control update.
#include "library/DefaultLibrary.h"
#include "optimize/BaseShapeControl.h"
#include "optimize/DesignOptimizer.h"
#include "shape/ShapeIO.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

using namespace zm;

namespace {
Shape load(const std::string& s) {
    return isDefaultLibraryName(s) ? makeDefaultShape(s) : loadShape(s).shape;
}
}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string> names(argv + 1, argv + argc);
    if (names.empty()) names = {"chair", "horse", "mug", "octopus", "tricycle", "dolphin"};
    if (names.size() % 2) {
        std::fprintf(stderr, "usage: bench_optimize [BASE ANIMAL]...\n");
        return 2;
    }
    PluginHost host;
    host.loadFrom({(std::filesystem::path(argv[0]).parent_path() / "plugins").string()});
    std::printf("| pair | search (s) | nodes / pruned | E after search | refinement (s) | generations | E after refinement | base-control update (ms) |\n");
    std::printf("|---|---|---|---|---|---|---|---|\n");
    for (std::size_t i = 0; i < names.size(); i += 2) {
        ProblemOptions po;
        po.baseProxyFaces = po.animalProxyFaces = 3000;
        po.deformerParameters["warm-start"] = 0;
        DesignProblem problem(load(names[i]), load(names[i + 1]), po);
        OptimizerOptions o;
        DesignOptimizer optimizer(problem, host, o);
        const OptimizerResult r = optimizer.run();
        // Base-shape control: ten slider positions, each update from the previous one.
        BaseShapeControl control(problem, optimizer.pool()[0], r.searched);
        double total = 0;
        int updates = 0;
        for (double w : {0.1, 0.3, 1.0, 3.0, 10.0, 3.0, 1.0, 0.3, 0.1, 1.0}) {
            const auto t0 = std::chrono::steady_clock::now();
            control.update(w);
            total += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            ++updates;
        }
        std::printf("| %s + %s | %.2f | %zu / %d | %.4f | %.2f | %d | %.4f | %.1f |\n", names[i].c_str(), names[i + 1].c_str(),
                    r.searchSeconds, r.search.nodes.size(), r.search.pruned, r.searchedEnergy.total, r.refineSeconds,
                    r.generations, r.refinedEnergy.total, 1000 * total / updates);
        std::fflush(stdout);
    }
    return 0;
}
