// Automatic annotation measured on the Chen et al. benchmark (not a test: run by hand).
//
//   build/bin/bench_annotate [--benchmark DIR] [--upright] [--segmentation]
//                            [--clusters K] [--smoothing L] [--min-area F] [--only ID,ID...]
//
// --upright       the upright suggestion (annotate/UprightEstimate.h) against the
//                 manifest's up axis, for the models whose up is known: accuracy overall
//                 and per category, and the misses; then the same for the "?" models whose
//                 up the project read by eye (--truth FILE, default
//                 tests/data/upright-by-eye.csv). --skeleton adds the skeleton legs cue
//                 (animals; the MCF skeleton of AutoAnnotate, a few seconds a model);
//                 --upright-features FILE writes every candidate's features (CSV), for
//                 fitting the weights.
// --segmentation  CGAL's SDF segmentation (+ sliver merging, annotate/AutoAnnotate.h)
//                 against every human segmentation N_k.seg of each model, by the Rand
//                 Index error of Chen et al. 2009 (annotate/RandIndex.h), averaged over the
//                 annotators of a model, then over the models of each category. For
//                 reference, the same error between the human annotators (each k ≥ 1
//                 against k = 0) and for the trivial one-segment answer.
#include "annotate/AutoAnnotate.h"
#include "annotate/AnimalSkeleton.h"
#include "annotate/RandIndex.h"
#include "annotate/UprightEstimate.h"
#include "catalog/Manifest.h"
#include "shape/ShapeIO.h"
#include "shape/SidecarFiles.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace zm;

namespace {

double since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

struct Mean {
    double sum = 0;
    int n = 0;
    void add(double x) { sum += x, ++n; }
    double value() const { return n ? sum / n : 0.0; }
};

}  // namespace

int main(int argc, char** argv) {
    std::string dir = std::string(ZM_SOURCE_ROOT) + "/../shared/data/benchmark";
    bool upright = false, segmentation = false;
    std::string featuresCsv;  // --upright-features FILE: every candidate's features, for analysis
    std::string truthCsv = std::string(ZM_SOURCE_ROOT) + "/tests/data/upright-by-eye.csv";
    bool skeleton = false;
    AnnotateOptions options;
    options.rig = false;
    std::set<std::string> only;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto next = [&]() -> std::string {
            if (i + 1 >= argc) { std::cerr << a << " needs a value\n"; std::exit(2); }
            return argv[++i];
        };
        if (a == "--benchmark") dir = next();
        else if (a == "--upright") upright = true;
        else if (a == "--segmentation") segmentation = true;
        else if (a == "--upright-features") featuresCsv = next(), upright = true;
        else if (a == "--truth") truthCsv = next();
        else if (a == "--skeleton") skeleton = true;
        else if (a == "--clusters") options.sdf.clusters = std::stoi(next());
        else if (a == "--smoothing") options.sdf.smoothing = std::stod(next());
        else if (a == "--min-area") options.minSegmentArea = std::stod(next());
        else if (a == "--only") {
            std::stringstream ss(next());
            for (std::string id; std::getline(ss, id, ',');) only.insert(id);
        } else { std::cerr << "unknown argument " << a << "\n"; return 2; }
    }
    if (!upright && !segmentation) upright = segmentation = true;
    const Manifest manifest = readManifest((fs::path(dir) / "manifest.csv").string());

    if (upright) {
        FILE* csv = featuresCsv.empty() ? nullptr : std::fopen(featuresCsv.c_str(), "w");
        if (csv)
            std::fprintf(csv, "id,category,set,truth,candidate,stability,rockStability,flatSupport,centroidHeight,footprint,"
                              "mirrorNormal,thinness,legs,score,asymmetry\n");
        Manifest byEye;
        if (!truthCsv.empty() && fs::exists(truthCsv)) byEye = readManifest(truthCsv);
        const auto t0 = std::chrono::steady_clock::now();
        for (const auto& [set, truth] : {std::pair<std::string, const Manifest*>{"manifest", &manifest}, {"by-eye", &byEye}}) {
            std::map<std::string, std::pair<int, int>> perCategory;  // (right, total)
            int right = 0, total = 0, uncertain = 0, uncertainWrong = 0;
            std::vector<std::string> misses;
            for (const auto& [id, e] : *truth) {
                if (!e.up || (!only.empty() && !only.count(id))) continue;
                ShapeLoadOptions o;
                o.discoverSidecars = false;
                const LoadedShape s = loadShape((fs::path(dir) / (id + ".off")).string(), o);
                UprightHints hints;
                if (skeleton && e.role == ShapeRole::Animal) hints.skeletonEnds = skeletonEndsForUpright(s.shape.mesh);
                const UprightEstimate est = estimateUpright(s.shape.mesh, hints);
                if (csv)
                    for (const UprightCandidate& c : est.candidates)
                        std::fprintf(csv, "%s,%s,%s,%s,%s,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f\n", id.c_str(),
                                     e.category.c_str(), set.c_str(), e.up->toString().c_str(), c.up.toString().c_str(),
                                     c.stability, c.rockStability, c.flatSupport, c.centroidHeight, c.footprint,
                                     c.mirrorNormal, c.thinness, c.legs, c.score, est.asymmetry[c.up.axis]);
                const bool ok = est.up == *e.up;
                right += ok, ++total;
                uncertain += est.uncertain(), uncertainWrong += est.uncertain() && !ok;
                auto& c = perCategory[e.category];
                c.first += ok, ++c.second;
                if (!ok)
                    misses.push_back(id + " (" + e.category + "): " + est.up.toString() + " for " + e.up->toString() +
                                     " (confidence " + std::to_string(est.confidence).substr(0, 4) + ")");
            }
            if (!total) continue;
            std::printf("upright suggestion, %s: %d of %d right (%.1f %%); %d flagged uncertain, %d of them wrong\n",
                        set.c_str(), right, total, 100.0 * right / std::max(1, total), uncertain, uncertainWrong);
            for (const auto& [c, v] : perCategory) std::printf("    %-10s %d/%d\n", c.c_str(), v.first, v.second);
            for (const std::string& m : misses) std::printf("    miss %s\n", m.c_str());
        }
        std::printf("(%.1f s%s)\n", since(t0), skeleton ? ", with the skeleton legs cue for animals" : "");
        if (csv) std::fclose(csv);
    }

    if (segmentation) {
        std::map<std::string, Mean> sdfByCategory, humanByCategory, trivialByCategory;
        std::map<std::string, Mean> segmentsByCategory, humanSegmentsByCategory;
        Mean sdfAll, humanAll, trivialAll;
        double seconds = 0;
        for (const auto& [id, e] : manifest) {
            if (!only.empty() && !only.count(id)) continue;
            LoadedShape s = loadShape((fs::path(dir) / (id + ".off")).string());
            std::vector<std::vector<int>> humans;
            for (int k = 0; k < 10; ++k) {
                const fs::path seg = fs::path(dir) / (id + "_" + std::to_string(k) + ".seg");
                if (!fs::exists(seg)) continue;
                ShapeLoadOptions o;
                o.segPath = seg.string();
                humans.push_back(loadShape((fs::path(dir) / (id + ".off")).string(), o).shape.faceSegments);
            }
            if (humans.empty()) continue;
            const auto t0 = std::chrono::steady_clock::now();
            Shape shape = s.shape;
            shape.faceSegments.clear();
            AnnotateOptions o = options;
            o.up = e.up ? *e.up : UpAxis{};
            const AnnotateReport r = annotateShape(shape, o);
            const double t = since(t0);
            seconds += t;
            Mean sdf, trivial;
            const std::vector<int> one(shape.faceSegments.size(), 0);
            for (const auto& h : humans) sdf.add(randIndexError(shape.faceSegments, h)), trivial.add(randIndexError(one, h));
            Mean human;
            for (std::size_t k = 1; k < humans.size(); ++k) human.add(randIndexError(humans[k], humans[0]));
            sdfByCategory[e.category].add(sdf.value());
            trivialByCategory[e.category].add(trivial.value());
            if (human.n) humanByCategory[e.category].add(human.value()), humanAll.add(human.value());
            segmentsByCategory[e.category].add(r.segments);
            humanSegmentsByCategory[e.category].add(static_cast<double>(std::set<int>(humans[0].begin(), humans[0].end()).size()));
            sdfAll.add(sdf.value());
            trivialAll.add(trivial.value());
            std::fprintf(stderr, "%s %-9s %6zu faces  %2d segments (SDF %3d)  RI error %.3f  (%d annotators, %.1f s)\n",
                         id.c_str(), e.category.c_str(), shape.faceSegments.size(), r.segments, r.sdfSegments,
                         sdf.value(), static_cast<int>(humans.size()), t);
        }
        std::printf("SDF segmentation (clusters %d, smoothing %.2f, slivers < %.1f %% merged): %d models in %.0f s\n",
                    options.sdf.clusters, options.sdf.smoothing, 100 * options.minSegmentArea, sdfAll.n, seconds);
        std::printf("    %-10s %8s %8s %8s %10s\n", "category", "SDF", "human", "1-seg", "segments");
        for (const auto& [c, m] : sdfByCategory)
            std::printf("    %-10s %8.3f %8.3f %8.3f %5.1f/%4.1f\n", c.c_str(), m.value(), humanByCategory[c].value(),
                        trivialByCategory[c].value(), segmentsByCategory[c].value(), humanSegmentsByCategory[c].value());
        std::printf("    %-10s %8.3f %8.3f %8.3f\n", "all", sdfAll.value(), humanAll.value(), trivialAll.value());
        std::printf("    (Rand Index error, lower is better; human = annotators k >= 1 against k = 0;\n"
                    "     segments = mean automatic / human annotator 0)\n");
    }
    return 0;
}
