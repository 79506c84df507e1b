#include "optimize/CorrespondenceSearch.h"

#include "core/Error.h"
#include "energy/AnimalPlacement.h"
#include "energy/DesignProblem.h"
#include "optimize/AlignmentClearance.h"
#include "optimize/SearchNormalizer.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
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

std::string describePairs(const Pairs& pairs) {
    std::string text;
    for (const auto& [a, b] : pairs) text += (text.empty() ? "" : ",") + std::to_string(a) + "=" + std::to_string(b);
    return text;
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
    auto lowest = [&](bool needsCorrespondence) {
        int best = -1;
        double bestTotal = kInf;
        for (int i = 0; i < static_cast<int>(result.nodes.size()); ++i) {
            if (needsCorrespondence && result.nodes[i].pairs.empty()) continue;
            const double t = result.nodes[i].total(weights);
            if (t < bestTotal) bestTotal = t, best = i;
        }
        return best;
    };
    const int withCorrespondence = result.placementsCompete ? -1 : lowest(true);
    return withCorrespondence >= 0 ? withCorrespondence : lowest(false);
}

// Longer than most: the pair-group rules and the alignments of each group's pairs share the
// per-turn side tests (animalSide, baseSide), so they stay in one place.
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
    baseDiagonal_ = diagonal;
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

    const ZoneField restZones(base.mesh, problem.baseProxyLabels());
    // A limb is laid along a base segment (SegmentAlignment.h) only where it can take the
    // segment's place: one mostly free. Along a mug's inside (Infinite Restricted) or a
    // tricycle's wheel (Finite Restricted) it would be carved away or buried, and the
    // unrotated alignment, which the clearance moves to the free side, is the better start.
    std::map<int, double> freeAreaFraction;
    {
        const std::vector<VdrLabel>& labels = problem.baseProxyLabels();
        std::map<int, double> freeArea, area;
        for (int f = 0; f < base.mesh.faceCount(); ++f) {
            const double a = base.mesh.faceArea(f);
            area[base.faceSegments[f]] += a;
            if (f < static_cast<int>(labels.size()) && labels[f].zone == VdrLabel::Zone::Free) freeArea[base.faceSegments[f]] += a;
        }
        for (const auto& [id, total] : area) freeAreaFraction[id] = total > 0 ? freeArea[id] / total : 0.0;
    }
    AlignmentOptions fixedAlignment = options_.alignment;
    fixedAlignment.rotateLimbs = false;
    // Pair groups per turn (see the header).
    for (int turn : turns_) {
        std::vector<Pairs>& groups = groups_[turn];
        // The side of the base's plane an animal segment lands on after the turn: its side
        // of its own plane, times ±1 for whether the turn maps the animal's plane normal
        // onto the base's normal or its opposite.
        auto animalSide = [&](const SegmentPoints& a) {
            const int own = sideOfMirrorPair(animalSymmetry_, animalSegments_, a);
            if (own == 0) return 0;
            Vec3 n = Vec3::Zero();
            n[animalSymmetry_.normalAxis] = 1;
            const double flip = turned(centre_ + n, turn)[baseSymmetry_.normalAxis] - centre_[baseSymmetry_.normalAxis];
            return flip > 0 ? own : -own;
        };
        auto baseSide = [&](const SegmentPoints& b) { return sideOfMirrorPair(baseSymmetry_, baseSegments_, b); };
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
                // Where a and b attach to their shapes, for laying a limb along b (SegmentAlignment.h).
                const Vec3 sourceJunction = turned(sa->junction, turn);
                const AlignmentAnchors anchors{sa->hasJunction ? &sourceJunction : nullptr, sb->hasJunction ? &sb->junction : nullptr};
                const bool alongFreePart = freeAreaFraction[b] >= 0.5;
                SegmentAlignment aligned = alignSegment(source, target, alongFreePart ? options_.alignment : fixedAlignment, anchors);
                if (alongFreePart && options_.alignment.rotateLimbs && !aligned.map.rotated && sa->hasJunction) {
                    // Not laid along: a limb onto a stout part is wrapped round it (LimbWrap.h).
                    // The body stays beside the part, on the side away from where the limb (a
                    // mirrored pair: both limbs) attaches to it, and a mirrored limb turns round
                    // its own side: two tentacles hug a mug's body from the octopus's side.
                    std::vector<Vec3> wholePart;
                    for (int v : sb->vertices) wholePart.push_back(base.mesh.vertices[v]);
                    WrapSide wrapSide;
                    Vec3 roots = sourceJunction;
                    if (symmetric && side != 0) {
                        wrapSide.mirrorNormal[baseSymmetry_.normalAxis] = side;
                        if (const SegmentPoints* m = findSegment(animalSegments_, animalSymmetry_.mirrorOf(a)))
                            roots = 0.5 * (sourceJunction + turned(m->junction, turn));
                    }
                    wrapSide.bodyDirection = centre_ - roots;
                    if (auto wrap = wrapLimb(source, sourceJunction, wholePart, up_, wrapSide)) {
                        aligned.map = AxisAffineMap{};
                        aligned.map.wrap = std::make_shared<const LimbWrap>(std::move(*wrap));
                    }
                }
                if (options_.clearRestrictedZones) {
                    // Meet b on its free side (AlignmentClearance.h).
                    std::vector<Vec3> moved;
                    const std::size_t stride = std::max<std::size_t>(1, source.size() / 150);
                    for (std::size_t k = 0; k < source.size(); k += stride) moved.push_back(aligned.map.apply(source[k]));
                    aligned.map.shift += clearanceShift(moved, restZones, options_.clearance);
                }
                alignments_[key] = aligned;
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
    double unused = 0;
    return configurationFor(pairs, turn, evaluator, out, unused);
}

bool CorrespondenceSearch::configurationFor(const Pairs& pairs, int turn, EnergyEvaluator& evaluator, Configuration& out,
                                            double& fitResidual) const {
    fitResidual = 0;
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
    // The base meets the animal half way (BaseFit.h): its scales are fitted to the
    // similarity-placed animal segments, and the local transforms then aim at the
    // deformed base segments.
    Similarity similarity = similarityFor(pairs, turn, nullptr);
    std::vector<PartTransform> baseParts;
    std::vector<Vec3> baseVertices = problem_.baseProxy().mesh.vertices;
    if (options_.fitBase && problem_.baseModel().parameterCount() > 0) {
        out.baseScales = fitBase(pairs, turn, similarity, evaluator);
        baseParts = problem_.baseModel().partTransforms(out.baseScales);
        problem_.baseModel().deform(out.baseScales, baseVertices);
    }
    const std::vector<PartTransform>* parts = baseParts.empty() ? nullptr : &baseParts;
    const double sigma = std::clamp(similarity.sigma, options_.minGlobalScale, options_.maxGlobalScale);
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
    std::vector<Vec3> sources, targets, aims;
    for (const auto& [a, b] : pairs) {
        const std::vector<int>& onB = alignmentTargets_.at({turn, a, b});
        const double pull = alignment(turn, a, b).map.wrap ? 0.0 : options_.surfacePull;
        for (int v : evenSubset(findSegment(animalSegments_, a)->vertices, options_.pointsPerSegment)) {
            ids.push_back(v);
            sources.push_back(rest[v]);
            // The non-rigid step of the alignment (the paper's non-rigid ICP): each point of
            // the aligned segment is pulled a fraction of the way onto the nearest point of
            // the base segment, so that the fit wraps a leg around a chair leg or a tentacle
            // around a mug's body instead of leaving it beside it.
            // A wrapped limb (LimbWrap.h) already lies on its part: the wrap is its non-rigid step.
            const Vec3 aligned = alignedTarget(turn, a, b, rest[v], parts);
            aims.push_back(toDeformerFrame(aligned));
            const Vec3 nearest = baseVertices[nearestOf(aligned, onB, baseVertices)];
            targets.push_back(toDeformerFrame(aligned + pull * (nearest - aligned)));
        }
    }
    std::map<int, Vec3> pins;  // in the deformer's frame
    for (const auto& [h, position] : options_.pinnedHandles) pins[h] = toDeformerFrame(position);
    const std::vector<Vec3> handles = fitPose(ids, sources, targets, pins, evaluator);
    // How far the pose is from realising c: the RMS distance (over the paired points, in
    // units of the base diagonal) between where the fitted animal puts them and where the
    // local transforms aim them (before the surface pull).
    std::vector<Vec3> posed;
    evaluator.deformer().deform({handles.data(), handles.size()}, posed);
    double sq = 0;
    for (std::size_t k = 0; k < ids.size(); ++k) sq += (fromDeformerFrame(posed[ids[k]]) - fromDeformerFrame(aims[k])).squaredNorm();
    fitResidual = ids.empty() ? 0 : std::sqrt(sq / static_cast<double>(ids.size())) / baseDiagonal_;
    for (std::size_t h = 0; h < handles.size(); ++h) out.animalHandles[h] = fromDeformerFrame(handles[h]);
    for (const auto& [h, position] : options_.pinnedHandles)
        if (h >= 0 && h < static_cast<int>(out.animalHandles.size())) out.animalHandles[h] = position;
    return true;
}

std::vector<Vec3> CorrespondenceSearch::fitPose(const std::vector<int>& ids, const std::vector<Vec3>& sources,
                                                const std::vector<Vec3>& targets, const std::map<int, Vec3>& pins,
                                                EnergyEvaluator& evaluator) const {
    // The rigid start: the rest animal translated by the mean motion of the paired points.
    Vec3 shift = Vec3::Zero();
    for (std::size_t k = 0; k < sources.size(); ++k) shift += targets[k] - sources[k];
    shift /= static_cast<double>(std::max<std::size_t>(sources.size(), 1));
    std::vector<Vec3> initial = evaluator.deformer().restHandles();
    std::vector<bool> pinned(initial.size(), false);
    for (Vec3& u : initial) u += shift;
    for (const auto& [h, position] : pins)
        if (h >= 0 && h < static_cast<int>(initial.size())) initial[h] = position, pinned[h] = true;

    // Targets that cannot be reached without breaking the skeleton (C(φ_a) = ∞: a chair's
    // legs spread wider than a horse's can bend them) are blended towards the rigid start:
    // the largest λ in {1, ¾, ½, ¼} whose fit is valid is kept; a correspondence invalid
    // even at ¼ keeps that pose and has infinite energy (pruned).
    std::vector<Vec3> blended(targets.size()), handles = initial;
    for (double lambda : options_.targetBlends) {
        for (std::size_t k = 0; k < targets.size(); ++k) {
            const Vec3 start = sources[k] + shift;
            blended[k] = start + lambda * (targets[k] - start);
        }
        std::vector<Vec3> trial;
        if (!evaluator.deformer().fitHandles(ids, blended, initial, pinned, trial)) break;  // no fitting: the rigid start
        handles = trial;
        if (evaluator.deformer().valid({handles.data(), handles.size()})) break;
    }
    return handles;
}

double CorrespondenceSearch::scaleFor(const Pairs& pairs, int turn) const {
    return std::clamp(similarityFor(pairs, turn, nullptr).sigma, options_.minGlobalScale, options_.maxGlobalScale);
}

CorrespondenceSearch::Similarity CorrespondenceSearch::similarityFor(const Pairs& pairs, int turn,
                                                                      const std::vector<PartTransform>* baseParts) const {
    // One scale σ for the whole animal, from the correspondence (issue 14, point 3): the
    // least-squares scale of the similarity (scale and translation; the turn is the node's)
    // that takes the paired segments' points onto where their local transforms put them.
    // With one pair that is the pair's own scale; with several it weighs each segment's size
    // against its target's and the segments' spread against the targets' spread (a horse's
    // legs as far apart as the chair's). Per-pair scales would ask a skeleton to grow one
    // leg and shrink another, which no valid pose can do; what is left the fit absorbs.
    const std::vector<Vec3>& rest = problem_.animalProxy().mesh.vertices;
    std::vector<Vec3> from, to;
    for (const auto& [a, b] : pairs)
        for (int v : evenSubset(findSegment(animalSegments_, a)->vertices, options_.pointsPerSegment)) {
            from.push_back(turned(rest[v], turn));
            to.push_back(alignedTarget(turn, a, b, rest[v], baseParts));
        }
    Similarity s;
    if (from.empty()) return s;
    for (std::size_t k = 0; k < from.size(); ++k) s.from += from[k], s.to += to[k];
    s.from /= static_cast<double>(from.size()), s.to /= static_cast<double>(from.size());
    double sxy = 0, sxx = 0;
    for (std::size_t k = 0; k < from.size(); ++k)
        sxy += (from[k] - s.from).dot(to[k] - s.to), sxx += (from[k] - s.from).squaredNorm();
    s.sigma = sxx > 0 && sxy > 0 ? sxy / sxx : 1.0;
    return s;
}

double CorrespondenceSearch::similarityResidual(const Pairs& pairs, int turn) const {
    const Similarity s = similarityFor(pairs, turn, nullptr);
    const std::vector<Vec3>& rest = problem_.animalProxy().mesh.vertices;
    double sq = 0;
    std::size_t count = 0;
    for (const auto& [a, b] : pairs)
        for (int v : evenSubset(findSegment(animalSegments_, a)->vertices, options_.pointsPerSegment)) {
            sq += (s.apply(turned(rest[v], turn)) - alignedTarget(turn, a, b, rest[v], nullptr)).squaredNorm();
            ++count;
        }
    return count == 0 ? 0.0 : std::sqrt(sq / static_cast<double>(count)) / baseDiagonal_;
}

Vec3 CorrespondenceSearch::alignedTarget(int turn, int a, int b, const Vec3& restPoint,
                                         const std::vector<PartTransform>* baseParts) const {
    const Vec3 onRestBase = alignment(turn, a, b).map.apply(turned(restPoint, turn));
    if (!baseParts) return onRestBase;
    return BaseDeformationModel::segmentTransform(*baseParts, problem_.baseModel(), denseBaseSegment(b)).apply(onRestBase);
}

int CorrespondenceSearch::denseBaseSegment(int b) const {
    const std::vector<int>& ids = problem_.baseModel().segmentation().ids;
    const auto it = std::find(ids.begin(), ids.end(), b);
    if (it == ids.end()) throw UsageError("", "base segment " + std::to_string(b) + " is not in the base model");
    return static_cast<int>(it - ids.begin());
}

std::vector<double> CorrespondenceSearch::fitBase(const Pairs& pairs, int turn, Similarity& similarity,
                                                  EnergyEvaluator& evaluator) const {
    // Two rounds of (fit φ_b to the animal placed by the similarity; re-fit the similarity
    // onto the deformed base): the first round moves the base most, the second settles σ.
    const std::vector<Vec3>& rest = problem_.animalProxy().mesh.vertices;
    const std::vector<Vec3>& baseRest = problem_.baseProxy().mesh.vertices;
    const double diagonal = baseDiagonal_;
    std::vector<double> params;
    for (int round = 0; round < 2; ++round) {
        std::vector<BaseFitPair> fit;
        for (const auto& [a, b] : pairs) {
            BaseFitPair q;
            q.denseSegment = denseBaseSegment(b);
            std::vector<Vec3> onB, placed;
            for (int v : alignmentTargets_.at({turn, a, b})) onB.push_back(baseRest[v]);
            Similarity clamped = similarity;  // the animal's scale stays within its range
            clamped.sigma = std::clamp(similarity.sigma, options_.minGlobalScale, options_.maxGlobalScale);
            for (int v : evenSubset(findSegment(animalSegments_, a)->vertices, options_.pointsPerSegment))
                placed.push_back(clamped.apply(turned(rest[v], turn)));
            q.base = pointBox(onB);
            q.animal = pointBox(placed);
            fit.push_back(q);
        }
        params = fitBaseToCorrespondence(problem_.baseModel(), fit, diagonal, options_.baseFit, params);
        params = keepBaseAttached(params, evaluator);
        const std::vector<PartTransform> parts = problem_.baseModel().partTransforms(params);
        similarity = similarityFor(pairs, turn, &parts);
    }
    return params;
}

std::vector<double> CorrespondenceSearch::keepBaseAttached(const std::vector<double>& fitted,
                                                           EnergyEvaluator& evaluator) const {
    // The largest λ in {1, ¾, ½, ¼} whose blend 1 + λ(s − 1) of the fitted scales s the base
    // regularisers accept (the parts attached; as fitPose blends the animal's targets); the
    // rest base otherwise.
    if (!options_.keepBaseAttached) return fitted;
    Configuration probe = rest_;
    for (double lambda : {1.0, 0.75, 0.5, 0.25}) {
        probe.baseScales.resize(fitted.size());
        for (std::size_t k = 0; k < fitted.size(); ++k) probe.baseScales[k] = 1 + lambda * (fitted[k] - 1);
        if (evaluator.baseFeasible(probe)) return probe.baseScales;
    }
    return problem_.baseModel().restParameters();
}

CorrespondenceSearchResult CorrespondenceSearch::run(const std::vector<Configuration>& extraRoots,
                                                     const std::function<void(const SearchProgress&)>& progress,
                                                     const std::atomic<bool>* cancel) {
    const auto t0 = std::chrono::steady_clock::now();
    CorrespondenceSearchResult r;
    r.animalSymmetry = animalSymmetry_;
    r.baseSymmetry = baseSymmetry_;
    r.turns = turns_;
    r.placementsCompete = options_.placementsCompete;
    r.limbsAligned = options_.alignment.rotateLimbs;
    std::set<std::pair<int, Pairs>> seen;
    int budget = options_.nodeBudget;  // grows past level 1 by minDeepNodes (header)
    auto checkCancel = [&] {
        if (cancel && cancel->load()) throw CancelledError();
    };

    // The other run's nodes by correspondence (options_.reuse), and the D_m the pool
    // evaluates with at present (1 on level 1, then the provisional D_m).
    std::map<std::pair<int, Pairs>, const CorrespondenceNode*> reusable;
    if (options_.reuse && !options_.reuse->limbsAligned)
        for (const CorrespondenceNode& n : options_.reuse->nodes)
            if (!n.placement && n.depth > 0) reusable.emplace(std::make_pair(n.turn, n.pairs), &n);
    double evaluatingNormalizer = 1.0;
    auto reuseNode = [&](CorrespondenceNode& n) {
        if (n.placement || reusable.empty()) return false;
        for (const auto& [a, b] : n.pairs)
            if (alignment(n.turn, a, b).map.fittedToPart()) return false;
        const auto it = reusable.find({n.turn, n.pairs});
        if (it == reusable.end()) return false;
        const CorrespondenceNode& m = *it->second;
        n.phi = m.phi;
        n.fitResidual = m.fitResidual;
        n.terms = m.terms;
        for (TermValue& t : n.terms)
            if (t.normalisedBySearchDm) t.value *= options_.reuse->deformationNormalizer / evaluatingNormalizer;
        ++r.reused;
        return true;
    };
    // Fits (when needed) and evaluates nodes [from, end) in parallel.
    auto evaluateNodes = [&](std::size_t from) {
        checkCancel();
        std::vector<std::size_t> todo;
        for (std::size_t i = from; i < r.nodes.size(); ++i)
            if (!reuseNode(r.nodes[i])) todo.push_back(i);
        pool_.parallelFor(todo.size(), [&](EnergyEvaluator& e, std::size_t k) {
            CorrespondenceNode& n = r.nodes[todo[k]];
            if (n.placement)
                for (const auto& [h, position] : options_.pinnedHandles)
                    if (h >= 0 && h < static_cast<int>(n.phi.animalHandles.size())) {
                        n.phi.animalHandles[h] = position;
                        n.phi.pinnedHandles.push_back(h);
                    }
            if (!n.placement && !configurationFor(n.pairs, n.turn, e, n.phi, n.fitResidual)) {
                n.terms.clear();  // the deformer cannot fit: infeasible
                return;
            }
            n.terms = e.evaluate(n.phi, options_.weights).terms;
        });
        for (std::size_t i = from; i < r.nodes.size(); ++i) r.pruned += !r.nodes[i].feasible();
        if (progress) {
            const int best = selectBestNode(r, options_.weights);
            progress({static_cast<int>(r.nodes.size()), budget, best >= 0 ? r.nodes[best].total(options_.weights) : kInf});
        }
    };

    // Level 0 and 1: the roots and all their children (every group under every turn),
    // evaluated with D_m = 1.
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
            CorrespondenceNode child;
            child.turn = r.nodes[i].turn;
            child.parent = static_cast<int>(i);
            child.depth = 1;
            child.pairs = g;
            seen.insert({child.turn, g});
            r.nodes.push_back(child);
        }
    }
    // A designer's correspondences (Section 8), under every root turn, as further level-1
    // nodes (expanded like the others).
    for (Pairs seed : options_.seedCorrespondences) {
        if (seed.empty()) continue;
        std::sort(seed.begin(), seed.end());
        std::set<int> baseSegments;
        for (const auto& [a, b] : seed) baseSegments.insert(b);
        // Under a turn that puts an animal segment on the other side of the base's mirror
        // plane than its paired base segment (a left leg on the right chair leg once the
        // horse faces the other way) the pair has no alignment: that turn is skipped.
        auto admitted = [&](int turn) {
            return std::all_of(seed.begin(), seed.end(),
                               [&](const std::pair<int, int>& p) { return alignments_.count({turn, p.first, p.second}) > 0; });
        };
        bool anyTurn = false;
        for (std::size_t i = 0; i < rootCount; ++i) {
            if (r.nodes[i].placement || !admitted(r.nodes[i].turn)) continue;
            anyTurn = true;
            if (!seen.insert({r.nodes[i].turn, seed}).second) continue;
            CorrespondenceNode n;
            n.turn = r.nodes[i].turn;
            n.parent = static_cast<int>(i);
            n.depth = std::min(static_cast<int>(baseSegments.size()), options_.maxDepth);
            n.pairs = seed;
            r.nodes.push_back(n);
        }
        if (!anyTurn)
            throw UsageError("", "the correspondence " + describePairs(seed) +
                                     " pairs segments across the mirror plane under every turn (or names an excluded base segment)");
    }
    budget = std::max(options_.nodeBudget, static_cast<int>(r.nodes.size()) + options_.minDeepNodes);
    r.budget = budget;
    pool_.setDeformationNormalizer(1.0);
    evaluateNodes(0);

    // The raw animal deformation energy of a node (D of Eq. 3 before D_m) is rawDeformation
    // (SearchNormalizer.h); its second argument undoes the D_m the node was divided by. D_m
    // is their upperMedian.
    // The provisional D_m: the median over this first level.
    std::vector<double> raw;
    for (const CorrespondenceNode& n : r.nodes)
        if (!n.placement && n.depth > 0)
            if (const double d = rawDeformation(n, 1.0); d > 0) raw.push_back(d);
    if (!raw.empty()) r.deformationNormalizer = upperMedian(raw);
    // The groups that are feasible on their own (a group whose own node is pruned prunes
    // every correspondence that contains it).
    std::set<std::pair<int, Pairs>> feasibleGroups;
    for (const CorrespondenceNode& n : r.nodes)
        if (n.depth == 1 && n.parent >= 0 && !n.placement && n.feasible()) feasibleGroups.insert({n.turn, n.pairs});

    // D_m over the tree: random descents (header, deformationSampleDescents). Each step adds
    // one group, drawn uniformly among those that are feasible on their own and do not
    // clash; the nodes are real nodes of the tree (kept, and expandable like any other).
    bool sampledNormalizer = false;
    if (options_.deformationSampleDescents > 0) {
        std::mt19937 rng(20150801u);  // fixed: the search is deterministic
        std::vector<int> starts;      // feasible level-1 nodes with a correspondence
        for (int i = 0; i < static_cast<int>(r.nodes.size()); ++i)
            if (r.nodes[i].depth == 1 && !r.nodes[i].placement && r.nodes[i].feasible()) starts.push_back(i);
        std::vector<int> tips;  // the deepest feasible node of each descent
        for (int k = 0; k < options_.deformationSampleDescents && !starts.empty(); ++k)
            tips.push_back(starts[std::uniform_int_distribution<std::size_t>(0, starts.size() - 1)(rng)]);
        std::vector<bool> live(tips.size(), true);
        for (int depth = 2; depth <= options_.maxDepth; ++depth) {
            const std::size_t from = r.nodes.size();
            std::vector<std::pair<std::size_t, int>> grown;  // (descent, new node)
            for (std::size_t k = 0; k < tips.size(); ++k) {
                if (!live[k]) continue;
                const int turn = r.nodes[tips[k]].turn;  // copies: r.nodes grows below
                Pairs merged = r.nodes[tips[k]].pairs;
                std::set<int> usedA, usedB;
                for (const auto& [a, b] : merged) usedA.insert(a), usedB.insert(b);
                std::vector<const Pairs*> open;
                for (const Pairs& g : groups_.at(turn)) {
                    bool clash = false;
                    for (const auto& [a, b] : g) clash |= usedA.count(a) > 0 || usedB.count(b) > 0;
                    if (!clash && feasibleGroups.count({turn, g})) open.push_back(&g);
                }
                if (open.empty()) {
                    live[k] = false;
                    continue;
                }
                const Pairs& g = *open[std::uniform_int_distribution<std::size_t>(0, open.size() - 1)(rng)];
                merged.insert(merged.end(), g.begin(), g.end());
                std::sort(merged.begin(), merged.end());
                // Two descents may meet the same node: the second one follows the first.
                int existing = -1;
                for (std::size_t i = from; i < r.nodes.size() && existing < 0; ++i)
                    if (r.nodes[i].turn == turn && r.nodes[i].pairs == merged) existing = static_cast<int>(i);
                if (existing < 0 && !seen.insert({turn, merged}).second) {
                    live[k] = false;  // met an earlier node outside this batch (a designer's seed)
                    continue;
                }
                if (existing < 0) {
                    CorrespondenceNode child;
                    child.turn = turn;
                    child.parent = tips[k];
                    child.depth = depth;
                    child.pairs = std::move(merged);
                    existing = static_cast<int>(r.nodes.size());
                    r.nodes.push_back(std::move(child));
                }
                grown.push_back({k, existing});
            }
            if (grown.empty()) break;
            evaluateNodes(from);
            for (const auto& [k, node] : grown) {
                if (r.nodes[node].feasible()) tips[k] = node;
                else live[k] = false;  // pruned: the paper's search stops here too
            }
        }
        raw.clear();
        for (int tip : tips)
            if (const double d = rawDeformation(r.nodes[tip], 1.0); d > 0) raw.push_back(d);
        for (int tip : tips)
            if (const double d = rawDeformation(r.nodes[tip], 1.0); d > 0) r.normalizerSample.push_back(tip);
        if (!raw.empty()) {
            r.deformationNormalizer = upperMedian(raw);
            sampledNormalizer = true;
        }
    }
    for (CorrespondenceNode& n : r.nodes)
        for (TermValue& t : n.terms)
            if (t.normalisedBySearchDm) t.value /= r.deformationNormalizer;
    pool_.setDeformationNormalizer(r.deformationNormalizer);
    evaluatingNormalizer = r.deformationNormalizer;
    r.expanded = static_cast<int>(turns_.size());
    // Each group's own score: the total of its level-1 node (a pair's promise on its own).
    std::map<std::pair<int, Pairs>, double> groupScore;
    for (const CorrespondenceNode& n : r.nodes)
        if (n.depth == 1 && n.parent >= 0 && !n.placement) groupScore[{n.turn, n.pairs}] = n.total(options_.weights);

    // Best-first expansion within the budgets.
    while (true) {
        if (static_cast<int>(r.nodes.size()) >= budget || secondsSince(t0) > options_.timeBudgetSeconds) {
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
        // Each segment is paired in at most one group: an animal segment once, a base
        // segment with one animal segment or one mirrored pair (many-to-one). Letting a
        // base segment take further groups filled the tree with "everything onto the
        // chair's back" (torso, head and legs all on one panel), which reads as an animal
        // pushed through furniture, not as its parts becoming the base's parts.
        std::set<int> usedA, usedB;
        for (const auto& [a, b] : parent.pairs) usedA.insert(a), usedB.insert(b);
        // The candidate groups: no clash, not yet seen, feasible on their own (a group whose
        // own node is pruned prunes every correspondence that contains it), best first.
        struct Candidate {
            double own = 0, residual = 0;
            Pairs merged;
        };
        std::vector<Candidate> candidates;
        for (const Pairs& g : groups_.at(parent.turn)) {
            bool clash = false;
            for (const auto& [a, b] : g) clash |= usedA.count(a) > 0 || usedB.count(b) > 0;
            if (clash) continue;
            const auto score = groupScore.find({parent.turn, g});
            const double own = score == groupScore.end() ? kInf : score->second;
            if (!std::isfinite(own)) continue;
            Pairs merged = parent.pairs;
            merged.insert(merged.end(), g.begin(), g.end());
            std::sort(merged.begin(), merged.end());
            if (seen.count({parent.turn, merged})) continue;
            candidates.push_back({own, 0.0, std::move(merged)});
        }
        if (options_.branching > 0 && static_cast<int>(candidates.size()) > options_.branching) {
            // Half by the groups' own scores, the rest by consistency with the parent.
            auto byOwn = [](const Candidate& x, const Candidate& y) { return x.own < y.own; };
            std::stable_sort(candidates.begin(), candidates.end(), byOwn);
            const std::size_t keepOwn = (options_.branching + 1) / 2;
            for (std::size_t k = keepOwn; k < candidates.size(); ++k)
                candidates[k].residual = similarityResidual(candidates[k].merged, parent.turn);
            std::stable_sort(candidates.begin() + keepOwn, candidates.end(),
                             [](const Candidate& x, const Candidate& y) { return x.residual < y.residual; });
            candidates.resize(options_.branching);
        }
        const std::size_t from = r.nodes.size();
        for (Candidate& candidate : candidates) {
            Pairs& merged = candidate.merged;
            if (static_cast<int>(r.nodes.size()) >= budget) break;
            seen.insert({parent.turn, merged});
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
    // With sampled descents, D_m is already the tree's (above) and stays.
    const double provisional = r.deformationNormalizer;
    raw.clear();
    if (!sampledNormalizer)
        for (const CorrespondenceNode& n : r.nodes)
            if (!n.placement && n.depth > 0)
                if (const double d = rawDeformation(n, provisional); d > 0) raw.push_back(d);
    if (!raw.empty()) {
        r.deformationNormalizer = upperMedian(raw);
        for (CorrespondenceNode& n : r.nodes)
            for (TermValue& t : n.terms)
                if (t.normalisedBySearchDm) t.value *= provisional / r.deformationNormalizer;
        pool_.setDeformationNormalizer(r.deformationNormalizer);
    }
    for (CorrespondenceNode& n : r.nodes) n.phi.deformationNormalizer = r.deformationNormalizer;
    r.best = selectBestNode(r, options_.weights);
    r.seconds = secondsSince(t0);
    return r;
}

}  // namespace zm
