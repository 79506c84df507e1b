#include "optimize/CorrespondenceSearch.h"

#include "core/Error.h"
#include "energy/AnimalPlacement.h"
#include "energy/DesignProblem.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <set>

namespace zm {
namespace {

using Pairs = std::vector<std::pair<int, int>>;
constexpr double kInf = std::numeric_limits<double>::infinity();

double secondsSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// The index (into `points`) of the point among `ids` nearest to p.
int nearestOf(const Vec3& p, const std::vector<int>& ids, const std::vector<Vec3>& points) {
    int best = ids.front();
    double bestD = std::numeric_limits<double>::infinity();
    for (int i : ids)
        if (const double d = (points[i] - p).squaredNorm(); d < bestD) bestD = d, best = i;
    return best;
}

const SegmentPoints* findSegment(const std::vector<SegmentPoints>& segments, int id) {
    for (const SegmentPoints& s : segments)
        if (s.id == id) return &s;
    return nullptr;
}

}  // namespace

double CorrespondenceNode::total(const EnergyWeights& weights) const {
    if (terms.empty()) return kInf;
    double sum = 0;
    for (const TermValue& t : terms) {
        if (t.disabled) continue;
        auto it = weights.find(t.id);
        const double w = it == weights.end() ? 1.0 : it->second;
        if (!std::isfinite(t.value)) return kInf;  // invalid (e.g. C(φ_a) = ∞) whatever its weight
        if (w == 0) continue;
        sum += w * t.value;
    }
    return sum;
}

bool CorrespondenceNode::feasible() const { return std::isfinite(total({})); }

int selectBestNode(const CorrespondenceSearchResult& result, const EnergyWeights& weights) {
    int best = -1;
    double bestTotal = kInf;
    for (int i = 0; i < static_cast<int>(result.nodes.size()); ++i) {
        const double t = result.nodes[i].total(weights);
        if (t < bestTotal) bestTotal = t, best = i;
    }
    return best;
}

CorrespondenceSearch::CorrespondenceSearch(const DesignProblem& problem, EvaluatorPool& pool,
                                           const CorrespondenceSearchOptions& options)
    : problem_(problem), pool_(pool), options_(options) {
    const Shape& animal = problem.animalProxy();
    const Shape& base = problem.baseProxy();
    if (!animal.segmented())
        throw InputError(problem.animal().name, "the correspondence search needs a segmented animal (NAME.seg or --animal-seg)");
    animalSegments_ = segmentPoints(animal.mesh, animal.faceSegments, problem.animal().name);
    baseSegments_ = segmentPoints(base.mesh, base.faceSegments, problem.base().name);
    rest_ = pool_[0].restConfiguration();
    const auto box = problem.base().mesh.bounds();
    centre_ = box.center();
    const int upAxis = problem.base().annotations.up.axis;
    up_ = Vec3::Zero();
    up_[upAxis] = problem.base().annotations.up.sign;
    const double diagonal = box.diagonal().norm();
    animalSymmetry_ = detectBilateralSymmetry(animalSegments_, upAxis, diagonal);
    baseSymmetry_ = detectBilateralSymmetry(baseSegments_, upAxis, diagonal);
    const bool symmetric = animalSymmetry_.symmetric() && baseSymmetry_.symmetric();

    for (int turn = 0; turn < 4; ++turn) {
        if (symmetric) {
            Vec3 n = Vec3::Zero();
            n[animalSymmetry_.normalAxis] = 1;
            if (std::abs(turned(centre_ + n, turn)[baseSymmetry_.normalAxis] - centre_[baseSymmetry_.normalAxis]) < 0.5)
                continue;  // this turn does not map the animal's mirror plane onto the base's
        }
        turns_.push_back(turn);
    }

    // Pair groups per turn (see the header).
    for (int turn : turns_) {
        std::vector<Pairs>& groups = groups_[turn];
        // The side of the base's plane an animal segment lands on after the turn: its side
        // of its own plane, times ±1 for whether the turn maps the animal's plane normal
        // onto the base's normal or its opposite.
        auto animalSide = [&](const SegmentPoints& a) {
            const int m = animalSymmetry_.mirrorOf(a.id);
            if (m < 0 || m == a.id) return 0;
            Vec3 n = Vec3::Zero();
            n[animalSymmetry_.normalAxis] = 1;
            const double flip = turned(centre_ + n, turn)[baseSymmetry_.normalAxis] - centre_[baseSymmetry_.normalAxis];
            const int own = a.centroid[animalSymmetry_.normalAxis] > animalSymmetry_.planeOffset ? 1 : -1;
            return flip > 0 ? own : -own;
        };
        auto baseSide = [&](const SegmentPoints& b) {
            const int m = baseSymmetry_.mirrorOf(b.id);
            if (m < 0 || m == b.id) return 0;
            return b.centroid[baseSymmetry_.normalAxis] > baseSymmetry_.planeOffset ? 1 : -1;
        };
        auto excluded = [&](int b) {
            return std::find(options_.excludedBaseSegments.begin(), options_.excludedBaseSegments.end(), b) !=
                   options_.excludedBaseSegments.end();
        };
        for (const SegmentPoints& a : animalSegments_)
            for (const SegmentPoints& b : baseSegments_) {
                if (excluded(b.id) || (baseSymmetry_.mirrorOf(b.id) >= 0 && excluded(baseSymmetry_.mirrorOf(b.id)))) continue;
                if (!symmetric) {
                    groups.push_back({{a.id, b.id}});
                    continue;
                }
                const int sa = animalSide(a), sb = baseSide(b);
                if (sa == 0 && sb == 0) {
                    groups.push_back({{a.id, b.id}});
                } else if (sa > 0 && sb > 0) {
                    Pairs g{{a.id, b.id}, {animalSymmetry_.mirrorOf(a.id), baseSymmetry_.mirrorOf(b.id)}};
                    std::sort(g.begin(), g.end());
                    groups.push_back(g);
                } else if (sa > 0 && sb == 0) {
                    // Many-to-one (issue 14, point 4): a mirrored pair of animal segments onto
                    // one base segment on the plane (two tentacles around a mug's body, a
                    // pair of legs along a central post).
                    Pairs g{{a.id, b.id}, {animalSymmetry_.mirrorOf(a.id), b.id}};
                    std::sort(g.begin(), g.end());
                    groups.push_back(g);
                }
            }
        for (const Pairs& g : groups)
            for (const auto& [a, b] : g) {
                const auto key = std::make_tuple(turn, a, b);
                if (alignments_.count(key)) continue;
                const SegmentPoints* sa = findSegment(animalSegments_, a);
                const SegmentPoints* sb = findSegment(baseSegments_, b);
                // An off-plane animal segment on an on-plane base segment (many-to-one) aligns
                // with the half of it on its own side, so that a mirrored pair lands on the two
                // halves (a tentacle on each side of the mug) rather than on one spot.
                std::vector<int> onB = sb->vertices;
                const int side = animalSide(*sa);
                if (symmetric && side != 0 && baseSide(*sb) == 0) {
                    std::vector<int> half;
                    for (int v : onB)
                        if (side * (base.mesh.vertices[v][baseSymmetry_.normalAxis] - baseSymmetry_.planeOffset) > 0) half.push_back(v);
                    if (!half.empty()) onB = std::move(half);
                }
                std::vector<Vec3> source, target;
                for (int v : sa->vertices) source.push_back(turned(animal.mesh.vertices[v], turn));
                for (int v : onB) target.push_back(base.mesh.vertices[v]);
                alignments_[key] = alignSegment(source, target, options_.alignment);
                alignmentTargets_[key] = std::move(onB);
            }
    }
}

Vec3 CorrespondenceSearch::turned(const Vec3& p, int turn) const {
    const Eigen::Matrix3d R = Eigen::AngleAxisd(turn * std::numbers::pi / 2, up_).toRotationMatrix();
    return centre_ + R * (p - centre_);
}

const SegmentAlignment& CorrespondenceSearch::alignment(int turn, int animalSegment, int baseSegment) const {
    auto it = alignments_.find({turn, animalSegment, baseSegment});
    if (it == alignments_.end())
        throw UsageError("", "no alignment for animal segment " + std::to_string(animalSegment) + " and base segment " +
                                 std::to_string(baseSegment) + " at turn " + std::to_string(turn));
    return it->second;
}

bool CorrespondenceSearch::configurationFor(const Pairs& pairs, int turn, EnergyEvaluator& evaluator,
                                            Configuration& out) const {
    out = rest_;
    out.animalTurn = turn * std::numbers::pi / 2;
    for (Vec3& h : out.animalHandles) h = turned(h, turn);  // the turn is outside the deformer (AnimalPlacement.h)
    out.correspondence = pairs;
    for (const auto& [h, position] : options_.pinnedHandles) {
        if (h < 0 || h >= static_cast<int>(out.animalHandles.size())) continue;
        out.animalHandles[h] = position;
        out.pinnedHandles.push_back(h);
    }
    if (pairs.empty()) return true;
    const std::vector<Vec3>& rest = problem_.animalProxy().mesh.vertices;
    const double sigma = scaleFor(pairs, turn);
    out.animalScale = sigma;

    // The fit works in the deformer's frame u (unturned, unscaled: AnimalPlacement.h). Each
    // paired segment's vertices get the target its local transform gives them (Section 7.1:
    // "local transformations that align each animal shape segment a_i to b_i"), brought
    // into that frame; the deformer's fit (ARAP over the whole animal, Sorkine & Alexa
    // 2007, in the skinning subspace for LBS) then poses the rest of the animal.
    const Vec3& c = problem_.animalCentre();
    const Eigen::Matrix3d R = animalTurnRotation(out, problem_.up());
    auto toDeformerFrame = [&](const Vec3& p) { return Vec3(c + R.transpose() * (p - c) / sigma); };
    auto fromDeformerFrame = [&](const Vec3& u) { return Vec3(c + sigma * (R * (u - c))); };
    std::vector<int> ids;
    std::vector<Vec3> sources, targets;
    const std::vector<Vec3>& baseVertices = problem_.baseProxy().mesh.vertices;
    for (const auto& [a, b] : pairs) {
        const AxisAffineMap& map = alignment(turn, a, b).map;
        const std::vector<int>& onB = alignmentTargets_.at({turn, a, b});
        for (int v : evenSubset(findSegment(animalSegments_, a)->vertices, options_.pointsPerSegment)) {
            ids.push_back(v);
            sources.push_back(rest[v]);
            // The non-rigid step of the alignment (the paper's non-rigid ICP): each point of
            // the aligned segment is pulled a fraction of the way onto the nearest point of
            // the base segment, so that the fit wraps a leg around a chair leg or a tentacle
            // around a mug's body instead of leaving it beside it.
            const Vec3 aligned = map.apply(turned(rest[v], turn));
            const Vec3 nearest = baseVertices[nearestOf(aligned, onB, baseVertices)];
            targets.push_back(toDeformerFrame(aligned + options_.surfacePull * (nearest - aligned)));
        }
    }
    // The rigid start: the rest animal translated by the mean motion of the paired points.
    Vec3 shift = Vec3::Zero();
    for (std::size_t k = 0; k < sources.size(); ++k) shift += targets[k] - sources[k];
    shift /= static_cast<double>(sources.size());
    const std::vector<Vec3> restHandles = evaluator.deformer().restHandles();
    std::vector<Vec3> initial = restHandles;
    std::vector<bool> pinned(initial.size(), false);
    for (Vec3& u : initial) u += shift;
    for (const auto& [h, position] : options_.pinnedHandles)
        if (h >= 0 && h < static_cast<int>(initial.size())) initial[h] = toDeformerFrame(position), pinned[h] = true;

    // Targets that cannot be reached without breaking the skeleton (C(φ_a) = ∞: a chair's
    // legs spread wider than a horse's can bend them) are blended towards the rigid start:
    // the largest λ in {1, ¾, ½, ¼} whose fit is valid is kept; a correspondence invalid
    // even at ¼ keeps that pose and has infinite energy (pruned).
    std::vector<Vec3> blended(targets.size()), handles = initial;
    bool fitted = false;
    for (double lambda : {1.0, 0.75, 0.5, 0.25}) {
        for (std::size_t k = 0; k < targets.size(); ++k) {
            const Vec3 start = sources[k] + shift;
            blended[k] = start + lambda * (targets[k] - start);
        }
        std::vector<Vec3> trial;
        if (!evaluator.deformer().fitHandles(ids, blended, initial, pinned, trial)) break;
        fitted = true;
        handles = trial;
        if (evaluator.deformer().valid({handles.data(), handles.size()})) break;
    }
    if (!fitted) handles = initial;  // a deformer without fitting: the rigid start
    for (std::size_t h = 0; h < handles.size(); ++h) out.animalHandles[h] = fromDeformerFrame(handles[h]);
    for (const auto& [h, position] : options_.pinnedHandles)
        if (h >= 0 && h < static_cast<int>(out.animalHandles.size())) out.animalHandles[h] = position;
    return true;
}

double CorrespondenceSearch::scaleFor(const Pairs& pairs, int turn) const {
    // One scale σ for the whole animal, from the correspondence (issue 14, point 3): the
    // least-squares scale of the similarity (scale and translation; the turn is the node's)
    // that takes the paired segments' points onto where their local transforms put them.
    // With one pair that is the pair's own scale; with several it weighs each segment's size
    // against its target's and the segments' spread against the targets' spread (a horse's
    // legs as far apart as the chair's). Per-pair scales would ask a skeleton to grow one
    // leg and shrink another, which no valid pose can do; what is left the fit absorbs.
    const std::vector<Vec3>& rest = problem_.animalProxy().mesh.vertices;
    std::vector<Vec3> from, to;
    for (const auto& [a, b] : pairs) {
        const AxisAffineMap& map = alignment(turn, a, b).map;
        for (int v : evenSubset(findSegment(animalSegments_, a)->vertices, options_.pointsPerSegment)) {
            from.push_back(turned(rest[v], turn));
            to.push_back(map.apply(from.back()));
        }
    }
    Vec3 mf = Vec3::Zero(), mt = Vec3::Zero();
    for (std::size_t k = 0; k < from.size(); ++k) mf += from[k], mt += to[k];
    mf /= static_cast<double>(from.size()), mt /= static_cast<double>(from.size());
    double sxy = 0, sxx = 0;
    for (std::size_t k = 0; k < from.size(); ++k) sxy += (from[k] - mf).dot(to[k] - mt), sxx += (from[k] - mf).squaredNorm();
    const double sigma = sxx > 0 && sxy > 0 ? sxy / sxx : 1.0;
    return std::clamp(sigma, options_.minGlobalScale, options_.maxGlobalScale);
}

CorrespondenceSearchResult CorrespondenceSearch::run(const std::vector<Configuration>& extraRoots,
                                                     const std::function<void(const SearchProgress&)>& progress,
                                                     const std::atomic<bool>* cancel) {
    const auto t0 = std::chrono::steady_clock::now();
    CorrespondenceSearchResult r;
    r.animalSymmetry = animalSymmetry_;
    r.baseSymmetry = baseSymmetry_;
    r.turns = turns_;
    std::set<std::pair<int, Pairs>> seen;
    auto checkCancel = [&] {
        if (cancel && cancel->load()) throw CancelledError();
    };

    // Fits (when needed) and evaluates nodes [from, end) in parallel.
    auto evaluateNodes = [&](std::size_t from) {
        checkCancel();
        const std::size_t count = r.nodes.size() - from;
        pool_.parallelFor(count, [&](EnergyEvaluator& e, std::size_t k) {
            CorrespondenceNode& n = r.nodes[from + k];
            if (n.placement)
                for (const auto& [h, position] : options_.pinnedHandles)
                    if (h >= 0 && h < static_cast<int>(n.phi.animalHandles.size())) {
                        n.phi.animalHandles[h] = position;
                        n.phi.pinnedHandles.push_back(h);
                    }
            if (!n.placement && !configurationFor(n.pairs, n.turn, e, n.phi)) {
                n.terms.clear();  // the deformer cannot fit: infeasible
                return;
            }
            n.terms = e.evaluate(n.phi, options_.weights).terms;
        });
        for (std::size_t i = from; i < r.nodes.size(); ++i) r.pruned += !r.nodes[i].feasible();
        if (progress) {
            const int best = selectBestNode(r, options_.weights);
            progress({static_cast<int>(r.nodes.size()), options_.nodeBudget, best >= 0 ? r.nodes[best].total(options_.weights) : kInf});
        }
    };

    // Level 0 and 1: the roots and all their children, evaluated with D_m = 1.
    for (int turn : turns_) {
        CorrespondenceNode root;
        root.turn = turn;
        root.expanded = true;
        r.nodes.push_back(root);
        seen.insert({turn, {}});
    }
    for (const Configuration& c : extraRoots) {
        CorrespondenceNode n;
        n.placement = true;
        n.turn = -1;
        n.phi = c;
        r.nodes.push_back(n);
    }
    const std::size_t rootCount = r.nodes.size();
    for (std::size_t i = 0; i < rootCount; ++i) {
        if (r.nodes[i].placement) continue;
        for (const Pairs& g : groups_.at(r.nodes[i].turn)) {
            if (static_cast<int>(r.nodes.size()) >= options_.nodeBudget) break;  // the budget holds from level 1 on
            CorrespondenceNode child;
            child.turn = r.nodes[i].turn;
            child.parent = static_cast<int>(i);
            child.depth = 1;
            child.pairs = g;
            seen.insert({child.turn, g});
            r.nodes.push_back(child);
        }
    }
    pool_.setDeformationNormalizer(1.0);
    evaluateNodes(0);

    // D_m (Eq. 3): the median raw animal deformation energy of this first level.
    std::vector<double> raw;
    for (const CorrespondenceNode& n : r.nodes) {
        if (n.placement || n.depth == 0) continue;
        for (const TermValue& t : n.terms)
            if (t.id == "animal-deformation" && !t.disabled && std::isfinite(t.value) && t.value > 0) raw.push_back(t.value);
    }
    if (!raw.empty()) {
        std::nth_element(raw.begin(), raw.begin() + raw.size() / 2, raw.end());
        r.deformationNormalizer = raw[raw.size() / 2];
    }
    for (CorrespondenceNode& n : r.nodes)
        for (TermValue& t : n.terms)
            if (t.id == "animal-deformation") t.value /= r.deformationNormalizer;
    pool_.setDeformationNormalizer(r.deformationNormalizer);
    r.expanded = static_cast<int>(turns_.size());

    // Best-first expansion within the budgets.
    while (true) {
        if (static_cast<int>(r.nodes.size()) >= options_.nodeBudget || secondsSince(t0) > options_.timeBudgetSeconds) {
            r.budgetExhausted = true;
            break;
        }
        int pick = -1;
        double pickTotal = kInf;
        for (int i = 0; i < static_cast<int>(r.nodes.size()); ++i) {
            const CorrespondenceNode& n = r.nodes[i];
            if (n.expanded || n.placement || n.depth >= options_.maxDepth) continue;
            const double t = n.total(options_.weights);
            if (t < pickTotal) pickTotal = t, pick = i;  // infinite energy: pruned, never picked
        }
        if (pick < 0) break;  // the whole (pruned) tree has been visited
        r.nodes[pick].expanded = true;
        ++r.expanded;
        const CorrespondenceNode parent = r.nodes[pick];
        // Each animal segment is paired at most once; a base segment may take several
        // animal segments (many-to-one groups, and e.g. four tentacle pairs on one body).
        std::set<int> usedA;
        for (const auto& [a, b] : parent.pairs) usedA.insert(a);
        const std::size_t from = r.nodes.size();
        for (const Pairs& g : groups_.at(parent.turn)) {
            if (static_cast<int>(r.nodes.size()) >= options_.nodeBudget) break;
            bool clash = false;
            for (const auto& [a, b] : g) clash |= usedA.count(a) > 0;
            if (clash) continue;
            Pairs merged = parent.pairs;
            merged.insert(merged.end(), g.begin(), g.end());
            std::sort(merged.begin(), merged.end());
            if (!seen.insert({parent.turn, merged}).second) continue;
            CorrespondenceNode child;
            child.turn = parent.turn;
            child.parent = pick;
            child.depth = parent.depth + 1;
            child.pairs = std::move(merged);
            r.nodes.push_back(std::move(child));
        }
        if (r.nodes.size() > from) evaluateNodes(from);
    }
    // D_m (Eq. 3) is "the median of the energies encountered during the correspondence
    // search": the level-1 median above only orders the expansion; the final D_m is the
    // median raw deformation over every deforming node of the search (roots and rigid
    // placements deform nothing and are left out), and every node is rescaled to it.
    const double provisional = r.deformationNormalizer;
    raw.clear();
    for (const CorrespondenceNode& n : r.nodes) {
        if (n.placement || n.depth == 0) continue;
        for (const TermValue& t : n.terms)
            if (t.id == "animal-deformation" && !t.disabled && std::isfinite(t.value) && t.value > 0)
                raw.push_back(t.value * provisional);
    }
    if (!raw.empty()) {
        std::nth_element(raw.begin(), raw.begin() + raw.size() / 2, raw.end());
        r.deformationNormalizer = raw[raw.size() / 2];
        for (CorrespondenceNode& n : r.nodes)
            for (TermValue& t : n.terms)
                if (t.id == "animal-deformation") t.value *= provisional / r.deformationNormalizer;
        pool_.setDeformationNormalizer(r.deformationNormalizer);
    }
    for (CorrespondenceNode& n : r.nodes) n.phi.deformationNormalizer = r.deformationNormalizer;
    r.best = selectBestNode(r, options_.weights);
    r.seconds = secondsSince(t0);
    return r;
}

}  // namespace zm
