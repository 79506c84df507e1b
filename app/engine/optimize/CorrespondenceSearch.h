#pragma once
// The correspondence search of Section 7.1: a combinatorial tree search over partial
// correspondences c = {(a_i, b_i)} between animal and base segments.
//
//  * Roots: the animal at its placed rest pose (DesignProblem), turned about the base's up
//    axis by each quarter turn that is allowed (with bilateral symmetry on both shapes,
//    only the turns that map the animal's mirror plane onto the base's). The turn is the
//    configuration's animalTurn, applied outside the deformer (AnimalPlacement.h), so a
//    turned rest pose deforms nothing. Extra rigid placements (DesignOptimizer's
//    standing/lifted/scaled poses) may be given as further roots; they are scored but not
//    expanded.
//  * A child adds one *pair group* to its parent's correspondence: (a, b) for an animal
//    segment and a base segment that both lie on their mirror planes; {(a, b), (a', b')}
//    for mirrored segments on the same side (a horse's front legs on a chair's front
//    legs); or {(a, b), (a', b)} for a mirrored pair onto one base segment on the plane
//    (many-to-one: two tentacles around a mug's body, a pair of legs along a central post).
//    So every correspondence is bilaterally symmetric. Each animal segment is paired at
//    most once; a base segment may take several. Without symmetry on either shape every
//    (a, b) is a group and all four turns are roots.
//  * φ(c): each paired animal segment has a local transform onto its base segment
//    (SegmentAlignment.h, computed once per (turn, a, b)). The animal gets one uniform
//    scale σ from the correspondence (scaleFor: the alignments' scales and the spread of
//    the paired segments against their targets). The paired segments' vertices are given
//    the targets of their local transforms, and the deformer's fitHandles() poses the
//    whole animal: for LBS an ARAP fit in the skinning subspace (Jacobson et al. 2012)
//    with a soft pull of the targets and a pull of every bone towards its rest length, so
//    bones stretch only as far as the targets demand (and C of Eq. 3 allows). When the
//    fit is invalid, the targets are blended towards the rigid start by λ ∈ {¾, ½, ¼}; a
//    correspondence still invalid at ¼ has infinite energy. The base stays at rest.
//  * Every node is evaluated with the full energy; a node with infinite energy (invalid
//    deformation) is pruned: its subtree is never expanded. Expansion is best-first by
//    energy, within a node budget and a time budget; each batch of children is fitted and
//    evaluated in parallel on the EvaluatorPool (deterministic: child i on evaluator i mod N).
//  * Level 1 (every group under every turn) is evaluated in full; the budget holds for the
//    levels below it, which get at least minDeepNodes nodes.
//  * D_m of Eq. (3) is the median of the raw animal deformation energies met during the
//    search: by default, the median of the first level orders the expansion and at the end
//    every node is rescaled to the median over every node that deforms (not the roots, not
//    the rigid placements). With deformationSampleDescents, it is estimated instead from
//    the deepest feasible nodes of seeded random descents through the tree (the paper's
//    search visits the whole pruned tree), fixed before the best-first expansion.
//  * Every node keeps its per-term energies, so new weights re-select φ̂ at once
//    (selectBestNode; Section 8, "Correspondence Search").
//  * φ̂ is the lowest-energy node *with a correspondence* (Section 7.1: "we select the
//    configuration φ̂ with the lowest energy and the associated correspondence ĉ"; the
//    search rests on the implicit correspondence of zoomorphic shapes). The roots and the
//    rigid placements deform nothing, so under D_m of Eq. (3) — the median deformation,
//    which every correspondence pays about once — they undercut correspondences by ~1 and
//    won 17 of 70 suite pairs with the animal beside, under or inside the base (issue 14,
//    session 7). They are the fallback when no correspondence is feasible, or compete on
//    energy alone with placementsCompete.
#include "energy/Configuration.h"
#include "energy/EnergyEvaluator.h"
#include "optimize/AlignmentClearance.h"
#include "optimize/BaseFit.h"
#include "optimize/ParallelEvaluation.h"
#include "optimize/SegmentAlignment.h"
#include "optimize/SegmentSymmetry.h"

#include <atomic>
#include <functional>
#include <map>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace zm {

struct CorrespondenceNode {
    std::vector<std::pair<int, int>> pairs;  ///< (animal segment id, base segment id), sorted
    int turn = 0;           ///< quarter turns of the animal about the base's up axis
    int parent = -1;        ///< index of the parent node, -1 for roots
    int depth = 0;          ///< number of pair groups
    bool placement = false; ///< an extra rigid placement root (not expanded)
    bool expanded = false;
    Configuration phi;
    /// RMS distance (base diagonals) between the paired points as posed and as aimed by
    /// their local transforms: how far φ(c) is from realising c.
    double fitResidual = 0;
    std::vector<TermValue> terms;  ///< unweighted per-term energies (value) of φ(c)

    /// Σ w_t E_t over the enabled terms (weight 1 for terms without an entry);
    /// +∞ when any term is infinite (an invalid configuration stays invalid at weight 0).
    double total(const EnergyWeights& weights) const;
    bool feasible() const;
};

struct CorrespondenceSearchResult;

struct CorrespondenceSearchOptions {
    int nodeBudget = 240;            ///< nodes evaluated (roots included)
    /// Level 1 is always evaluated in full (every pair group under every turn: a group
    /// without its own node can never be used), and the levels below it get at least this
    /// many nodes, so the budget grows when level 1 alone would fill it. Real benchmark
    /// pairs (a chair of 8 segments, a horse of 9) have ~290 groups under four turns: with
    /// a plain budget of 240, level 1 filled it turn by turn, the last turns were never
    /// visited and no correspondence of two pair groups was evaluated (issue 14, session 13).
    int minDeepNodes = 80;
    /// D_m of Eq. (3) is the median of the energies met by the paper's search, which visits
    /// the whole pruned tree: nearly all of its nodes are deep, multi-pair ones. A budgeted
    /// best-first search visits mostly level 1 and the cheapest deep nodes, so the median of
    /// what it visits is far lower (0.001–0.01 on real chairs and horses, where a two-group
    /// node deforms ~20 times more) and every real pose change looks expensive. This many
    /// random descents from the roots (a group drawn uniformly among the feasible ones that
    /// do not clash, down to maxDepth or the first pruned node, seeded: deterministic) sample
    /// the tree instead; D_m is the median raw deformation of their deepest feasible nodes.
    /// 0 (the default): the median over every node the search visits. Not the default because,
    /// measured on the design-quality suite (session 13, 16 descents), the larger D_m made
    /// bending cheap enough that the real chairs' animals stood on the seat as the chair's
    /// back (body -> back, legs -> back posts): median coincidence 0.18 -> 0.20, but results
    /// that stand, in one piece, 69 -> 67 of 70, and the one real animal chair was lost.
    int deformationSampleDescents = 0;
    double timeBudgetSeconds = 60;   ///< stop expanding after this long
    int maxDepth = 4;                ///< pair groups in one correspondence
    /// Let the roots and rigid placements (no correspondence) win on energy alone; by
    /// default they are chosen only when no correspondence is feasible (header comment).
    bool placementsCompete = false;
    /// Children per expansion: a node is extended by at most `branching` of the groups it
    /// does not clash with, half of them those whose own level-1 nodes scored best, the
    /// rest those that agree best with the parent's pairs on one similarity
    /// (similarityResidual: the pairs of a good correspondence place the animal
    /// consistently — torso -> seat with legs -> legs — where an inconsistent one must
    /// bend it). 0 extends it by every group. With a full fan-out (~60 groups per turn for
    /// a chair and a cow) the budget was spent on the second level and three-group
    /// correspondences (torso -> seat + legs -> legs) were never reached.
    int branching = 8;
    int pointsPerSegment = 40;       ///< vertices of each paired segment given to fitHandles
    /// Non-rigid step of the alignment: the fraction of the way each aligned point is
    /// pulled onto the nearest point of its base segment (0: the local transform only).
    double surfacePull = 0.6;
    double minGlobalScale = 0.8;     ///< limits of the animal's scale σ in φ(c)
    double maxGlobalScale = 1.25;
    /// Fit the base's scales φ_b in φ(c) too (BaseFit.h): the paired base segments take
    /// the place and size of their animal segments, as far as the regularisation allows.
    bool fitBase = true;
    /// Move each local transform off the base's restricted zones (AlignmentClearance.h).
    bool clearRestrictedZones = true;
    ClearanceOptions clearance;
    /// The fractions λ of the way to the targets tried in turn until the fit is valid.
    std::vector<double> targetBlends{1.0, 0.75, 0.5, 0.25};
    BaseFitOptions baseFit;
    /// The base fit stays inside the base regularisers' domain (Section 6.2: the parts stay
    /// attached, as far as the base-deformation term's adjacency-tolerance allows): the
    /// fitted scales are blended towards the rest until EnergyEvaluator::baseFeasible.
    bool keepBaseAttached = true;
    /// Correspondences a designer asks for (Section 8: directing the design), evaluated
    /// under every root turn as extra nodes and expanded like any other node.
    std::vector<std::vector<std::pair<int, int>>> seedCorrespondences;
    EnergyWeights weights;
    std::vector<int> excludedBaseSegments;  ///< never paired (taken by another animal)
    /// Pose constraints (Section 9): handles held at these positions in every φ(c).
    std::map<int, Vec3> pinnedHandles;
    /// Nearly similarity maps. With rotateLimbs (`--limb-alignment on`), limbs are fitted to
    /// base segments that are mostly free (at least half their area; not a mug's inside or a
    /// wheel): laid along elongated ones (SegmentAlignment.h), wrapped round stout ones, a
    /// mug's or a vase's body (LimbWrap.h).
    /// A finished run of this search on the same problem without laid-along limbs (the
    /// other half of OptimizerOptions::LimbAlignment::Best). A node whose local transforms
    /// are the same here — none of its pairs has a limb laid along or wrapped round — has the same φ(c), so it
    /// takes φ(c), fit residual and energies from that run's node instead of being fitted and
    /// evaluated again. Ignored when null or when that run laid limbs along.
    const CorrespondenceSearchResult* reuse = nullptr;
    AlignmentOptions alignment{.iterations = 12, .maxPoints = 200, .maxAnisotropy = 1.0, .minScale = 0.5, .maxScale = 2.0,
                               .rotateLimbs = false};
};

struct CorrespondenceSearchResult {
    std::vector<CorrespondenceNode> nodes;
    int best = -1;                     ///< lowest total under the search weights
    double deformationNormalizer = 1;  ///< D_m (Eq. 3)
    /// The nodes D_m is the median of when it was sampled (the deepest feasible node of
    /// each random descent, CorrespondenceSearchOptions::deformationSampleDescents); empty
    /// when D_m is the median over every visited node.
    std::vector<int> normalizerSample;
    int pruned = 0;                    ///< nodes with infinite energy (subtrees cut)
    int reused = 0;                    ///< nodes taken from CorrespondenceSearchOptions::reuse, not evaluated
    int budget = 0;                    ///< the node budget held: nodeBudget, or level 1 + minDeepNodes when larger
    int expanded = 0;
    bool budgetExhausted = false;      ///< stopped by the node or time budget
    double seconds = 0;
    BilateralSymmetry animalSymmetry, baseSymmetry;
    std::vector<int> turns;            ///< the root turns
    bool placementsCompete = false;    ///< the selection rule the search ran with (selectBestNode)
    bool limbsAligned = false;         ///< the local transforms laid limbs along base parts (AlignmentOptions::rotateLimbs)
    const CorrespondenceNode& bestNode() const { return nodes.at(best); }
};

/// Re-selection for new weights from the cached per-term energies (no evaluation): the
/// feasible node with a correspondence with the lowest total; when there is none (or with
/// result.placementsCompete) the feasible node with the lowest total; -1 when no node is feasible.
int selectBestNode(const CorrespondenceSearchResult& result, const EnergyWeights& weights);

struct SearchProgress {
    int nodes = 0, budget = 0;
    double bestEnergy = 0;
};

class CorrespondenceSearch {
public:
    /// Precomputes segment points, symmetry and the local transforms of every pair.
    /// Throws InputError when the animal proxy has no segmentation.
    CorrespondenceSearch(const DesignProblem& problem, EvaluatorPool& pool, const CorrespondenceSearchOptions& options);

    /// extraRoots: further rigid placements to score (not expanded). Throws CancelledError.
    CorrespondenceSearchResult run(const std::vector<Configuration>& extraRoots = {},
                                   const std::function<void(const SearchProgress&)>& progress = {},
                                   const std::atomic<bool>* cancel = nullptr);

    /// φ(c) for a correspondence under a turn, fitted on the given evaluator's deformer.
    /// Returns false when the deformer cannot fit.
    bool configurationFor(const std::vector<std::pair<int, int>>& pairs, int turn, EnergyEvaluator& evaluator,
                          Configuration& out) const;
    /// The same, with the fit's residual (CorrespondenceNode::fitResidual).
    bool configurationFor(const std::vector<std::pair<int, int>>& pairs, int turn, EnergyEvaluator& evaluator,
                          Configuration& out, double& fitResidual) const;
    /// The animal's scale σ for a correspondence (see the .cpp), within the allowed range.
    double scaleFor(const std::vector<std::pair<int, int>>& pairs, int turn) const;
    /// The similarity x ↦ to + σ (x − from) of the turned animal that takes the paired
    /// segments onto their local transforms' targets, on the base deformed by `baseParts`
    /// (the rest base when null).
    struct Similarity {
        double sigma = 1;
        Vec3 from = Vec3::Zero(), to = Vec3::Zero();
        Vec3 apply(const Vec3& p) const { return to + sigma * (p - from); }
    };
    Similarity similarityFor(const std::vector<std::pair<int, int>>& pairs, int turn,
                             const std::vector<PartTransform>* baseParts) const;
    /// How far the pairs are from one similarity: the RMS distance (base diagonals) between
    /// the paired points under similarityFor(pairs, turn, nullptr) and their local
    /// transforms' targets. What the deformer would have to bend; no fit is run.
    double similarityResidual(const std::vector<std::pair<int, int>>& pairs, int turn) const;
    /// The local transform of (animal segment a, base segment b) under a turn.
    const SegmentAlignment& alignment(int turn, int animalSegment, int baseSegment) const;
    /// The pair groups allowed under a turn (see the header comment).
    const std::vector<std::vector<std::pair<int, int>>>& pairGroups(int turn) const { return groups_.at(turn); }
    const std::vector<int>& turns() const { return turns_; }
    /// The animal proxy's rest vertex positions turned by `turn` quarter turns.
    Vec3 turned(const Vec3& p, int turn) const;

private:
    const DesignProblem& problem_;
    EvaluatorPool& pool_;
    CorrespondenceSearchOptions options_;
    std::vector<SegmentPoints> animalSegments_, baseSegments_;
    BilateralSymmetry animalSymmetry_, baseSymmetry_;
    std::vector<int> turns_;
    std::map<int, std::vector<std::vector<std::pair<int, int>>>> groups_;
    std::map<std::tuple<int, int, int>, SegmentAlignment> alignments_;
    std::map<std::tuple<int, int, int>, std::vector<int>> alignmentTargets_;  ///< base proxy vertices each alignment aims at
    Configuration rest_;
    double baseDiagonal_ = 1;  ///< the rest base's bounding-box diagonal (the unit of residuals)
    Vec3 centre_ = Vec3::Zero(), up_ = Vec3::UnitY();

    /// Where a local transform sends an animal point, on the (possibly deformed) base.
    Vec3 alignedTarget(int turn, int a, int b, const Vec3& restPoint, const std::vector<PartTransform>* baseParts) const;
    int denseBaseSegment(int b) const;
    /// The deformer's handles that best take the points `ids` (rest positions `sources`) to
    /// `targets`, all in the deformer's frame, with `pins` held; see the .cpp for the blend.
    std::vector<Vec3> fitPose(const std::vector<int>& ids, const std::vector<Vec3>& sources, const std::vector<Vec3>& targets,
                              const std::map<int, Vec3>& pins, EnergyEvaluator& evaluator) const;
    /// φ_b for a correspondence (BaseFit.h); also returns the similarity on that base.
    std::vector<double> fitBase(const std::vector<std::pair<int, int>>& pairs, int turn, Similarity& similarity,
                                EnergyEvaluator& evaluator) const;
    std::vector<double> keepBaseAttached(const std::vector<double>& fitted, EnergyEvaluator& evaluator) const;
};

}  // namespace zm
