#pragma once
// What one design run (run/DesignRun.h) is asked to do: the base, one or more animals with
// their pose constraints, the options of every stage, and where the first animal's
// configuration comes from. The defaults are the design use case's one set, the same for
// `zoomorph design` and the studio's Run design (DesignDefaults below).
#include "energy/Configuration.h"
#include "merge/VolumetricMerge.h"
#include "optimize/DesignOptimizer.h"
#include "shape/Shape.h"

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace zm {

class DesignProblem;

/// The defaults of a design, in one place.
struct DesignDefaults {
    /// Faces of both proxies the energy is evaluated on (ProblemOptions' own default, 4000,
    /// is for other uses of a problem).
    static constexpr int kProxyFaces = 3000;
    /// Section 7.3's automatic removal of base segments an animal segment replaces.
    static constexpr bool kAutomaticRemovals = true;
    /// Loose fragments under this fraction of the main piece's faces are dropped and reported.
    static constexpr double kLooseFragmentFraction = 0.005;
    /// Air pockets sealed inside the result are filled (Printability.h, fillEnclosedVoids).
    static constexpr bool kFillEnclosedVoids = true;
};

/// One animal of a design (several animals: Fig. 19a).
struct DesignAnimal {
    Shape shape;
    std::string id;  ///< the caller's name for it (a path, a project id), copied into the report
    /// Pose constraints of this animal (Section 9): handle index → position in the base's
    /// frame, held in its search and refinement. Never applied to another animal.
    std::map<int, Vec3> pins;
    /// Where the shape was read from (its mesh or annotations file), for messages about it;
    /// empty for a shape that has no file (a default-library shape): then name and id.
    std::string source;
};

/// Where the first animal's configuration comes from. Later animals are always searched.
enum class DesignStart {
    Search,  ///< correspondence search, then refinement (the default)
    Refine,  ///< refine `startConfiguration` (no search)
    Merge,   ///< merge `startConfiguration` as it is (no search, no refinement)
};

struct DesignRequest {
    Shape base;
    std::string baseId;               ///< copied into the report
    std::vector<DesignAnimal> animals; ///< at least one; each later one designed against the base the earlier ones left

    int proxyFaces = DesignDefaults::kProxyFaces;
    /// Seed, threads, generations, weights, terms, search budget. Its pinnedHandles,
    /// freezeBaseScales and excludedBaseSegments are set per animal by the run.
    OptimizerOptions optimizer;
    std::vector<int> removeBaseSegments;  ///< the user's removals (base segment ids)
    bool automaticRemovals = DesignDefaults::kAutomaticRemovals;
    MergeOptions merge;
    double looseFragmentFraction = DesignDefaults::kLooseFragmentFraction;
    bool fillEnclosedVoids = DesignDefaults::kFillEnclosedVoids;
    int smoothLevels = 0;                 ///< Loop subdivision levels of the result (0..3)

    /// Continue from an earlier run: its prepared problem of the first animal (then
    /// `base` and `animals[0].shape` are not used again) and its cached search (D_m).
    std::shared_ptr<const DesignProblem> problem;
    std::shared_ptr<const CorrespondenceSearchResult> search;
    DesignStart start = DesignStart::Search;
    Configuration startConfiguration;     ///< Refine and Merge: the first animal's φ
    /// Merge: the configuration `startConfiguration` was derived from (base-shape control),
    /// whose energy the report gives as the energy before; empty: startConfiguration's.
    std::optional<Configuration> before;
    int startNode = -1;                   ///< search node of startConfiguration, for the report
    std::string startFrom;                ///< Refine/Merge: what the start is ("refined from PHI.json"), for the report
    std::string origin;                   ///< how the caller names this run ("refine", "pose", ...), for the report
};

}  // namespace zm
