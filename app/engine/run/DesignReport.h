#pragma once
// The structured report of one design run (run/DesignRun.h): what every stage found, for
// every animal. `zoomorph design --report` and the studio's project file both serialise it
// with run/DesignReportJson.h (docs/cli.md, "design report").
#include "energy/Configuration.h"
#include "energy/EnergyEvaluator.h"
#include "merge/Printability.h"
#include "merge/VolumetricMerge.h"
#include "quality/DesignQuality.h"
#include "run/TermSettings.h"

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace zm {

/// An (animal segment, base segment) pair with the shapes' segment names.
struct SegmentPair {
    int animal = -1, base = -1;
    std::string animalName, baseName;
};

/// One node of the search's best list.
struct SearchNodeReport {
    int node = -1;
    std::string kind;  ///< "placement", "root" or "correspondence"
    int turn = 0;
    int depth = 0;    ///< pair groups (CorrespondenceNode::depth)
    int parent = -1;  ///< the node it was expanded from, -1 for roots and placements
    double animalScale = 1;
    double fitResidual = 0;  ///< CorrespondenceNode::fitResidual
    double total = 0;
    std::vector<std::pair<std::string, double>> terms;  ///< per-term values, in term order
    std::vector<SegmentPair> correspondence;
};

struct SymmetryReport {
    bool symmetric = false;
    int normalAxis = -1;
    double coverage = 0;
    /// The segments mirrored onto another one, by name, each pair once (lower id first):
    /// the pairs the search keeps together (optimize/SegmentSymmetry.h).
    std::vector<std::pair<std::string, std::string>> mirrors;
};

/// Summary of the correspondence search (Section 7.1).
struct SearchReport {
    std::string method;
    std::size_t nodes = 0;
    int expanded = 0, pruned = 0;
    int budget = 0;  ///< the node budget held (the requested one, or level 1 + the deep nodes when larger)
    bool budgetExhausted = false;
    double seconds = 0, deformationNormalizer = 0;
    /// Random descents whose deepest feasible nodes D_m is the median of (0: the median
    /// over every visited node; CorrespondenceSearchOptions::deformationSampleDescents).
    int deformationNormalizerSample = 0;
    std::vector<int> turns;
    /// The search whose φ̂ was kept laid limbs along the base's parts (OptimizerOptions::limbAlignment).
    bool limbsAligned = false;
    /// With both alignments (LimbAlignment::Best): the nodes of the laid-along run taken from
    /// the other run, not fitted and evaluated again (CorrespondenceSearchOptions::reuse).
    int reused = 0;
    SymmetryReport animalSymmetry, baseSymmetry;
    std::vector<SearchNodeReport> best;  ///< the lowest-energy nodes, best first
};

/// One animal of the design, in design order.
struct AnimalDesignReport {
    std::string id, name;
    Configuration refined;                      ///< the configuration merged
    EnergyBreakdown searchedEnergy, refinedEnergy;  ///< before and after the refinement
    std::vector<SegmentPair> correspondence;
    std::map<int, Vec3> pins;                   ///< pose constraints held for this animal
    int generations = 0, evaluations = 0;
    int infeasibleEvaluations = 0;              ///< of those, candidates with C(φ_a) = ∞
    int restarts = 0;                           ///< CMA-ES restarts at a smaller step (OptimizerOptions::refineRestarts)
    std::vector<double> history;                ///< best energy per refinement generation
    double searchSeconds = 0, refineSeconds = 0;
};

/// A base removal decision of the merge (Section 7.3) with segment names.
struct RemovalReport {
    RemovalDecision decision;
    std::string baseName, animalName;
    std::vector<std::string> adjacentNotOverlappedNames;
};

struct DesignReport {
    std::string baseId, baseName;
    std::uint64_t seed = 1;
    /// The energy the run minimised: its terms in order, weights and parameter values.
    std::vector<TermSetting> terms;
    std::string origin;      ///< "search" (a full run), "start", "refine", "pose", "control", ...
    std::string startFrom;   ///< Refine/Merge: what the start was (e.g. the file it was read from)
    int startNode = -1;      ///< the search node the first animal's refinement started from
    std::vector<AnimalDesignReport> animals;
    std::optional<SearchReport> search;  ///< the first animal's search, when there was one
    std::vector<int> requestedRemovals;
    std::vector<std::string> requestedRemovalNames;  ///< their segment names
    std::vector<RemovalReport> automaticRemovals;
    std::vector<int> removedBaseSegments;
    long long restrictedAnimalVoxels = 0;
    std::vector<int> looseFragmentsRemoved;  ///< faces of each loose fragment dropped
    std::vector<int> enclosedVoidsFilled;    ///< faces of the wall of each sealed air pocket filled
    PrintabilityReport printability;
    DesignQuality quality;
    double searchSeconds = 0, refineSeconds = 0, mergeSeconds = 0, totalSeconds = 0;
    double voxelSize = 0;
    int smoothLevels = 0;
    int faceCount = 0, vertexCount = 0;  ///< of the result mesh
};

}  // namespace zm
