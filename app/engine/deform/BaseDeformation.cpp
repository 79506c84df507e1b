#include "deform/BaseDeformation.h"

#include "core/Error.h"

#include <zoomorph/sdk/math/BaseScaleEnergy.h>

#include <algorithm>
#include <array>
#include <limits>
#include <map>
#include <numeric>
#include <set>

namespace zm {
namespace {

/// Grounded parts whose extents along up differ by at most this fraction are "one height".
constexpr double kSameHeight = 0.03;

struct UnionFind {
    std::vector<int> p;
    explicit UnionFind(int n) : p(n) { std::iota(p.begin(), p.end(), 0); }
    int find(int x) { return p[x] == x ? x : p[x] = find(p[x]); }
    void unite(int a, int b) { p[find(a)] = find(b); }
};

}  // namespace

BaseDeformationModel::BaseDeformationModel(const Shape& base, const BaseModelOptions& options) : mesh_(base.mesh), restBox_(base.mesh.bounds()) {
    if (!base.segmented()) throw InputError(base.name, "the base shape has no segmentation");
    segmentation_ = densify(base.faceSegments);
    const int k = segmentation_.count();
    auto dense = [&](int id, const std::string& what) {
        auto it = std::lower_bound(segmentation_.ids.begin(), segmentation_.ids.end(), id);
        if (it == segmentation_.ids.end() || *it != id)
            throw InputError(base.name, what + " names segment " + std::to_string(id) + ", which has no faces");
        return static_cast<int>(it - segmentation_.ids.begin());
    };
    upAxis_ = base.annotations.up.axis;

    // Parts: shared-transform groups merged (overlapping groups merge transitively).
    UnionFind groups(k);
    for (const auto& g : base.annotations.constraints.sharedTransformGroups)
        for (std::size_t i = 1; i < g.size(); ++i)
            groups.unite(dense(g[0], "constraints.sharedTransform"), dense(g[i], "constraints.sharedTransform"));
    partOfSegment_.assign(k, -1);
    std::vector<int> partOfRoot(k, -1);
    for (int s = 0; s < k; ++s) {
        int root = groups.find(s);
        if (partOfRoot[root] < 0) {
            partOfRoot[root] = static_cast<int>(parts_.size());
            parts_.push_back({});
        }
        partOfSegment_[s] = partOfRoot[root];
        parts_[partOfSegment_[s]].segments.push_back(s);
    }
    // Part origins: centre of the part's bounding box; names from the annotations.
    std::vector<Eigen::AlignedBox3d> boxes(parts_.size());
    for (int f = 0; f < mesh_.faceCount(); ++f)
        for (int c = 0; c < 3; ++c) boxes[partOfSegment_[segmentation_.faceSegment[f]]].extend(mesh_.vertices[mesh_.faces[f][c]]);
    for (std::size_t p = 0; p < parts_.size(); ++p) {
        parts_[p].origin = boxes[p].center();
        for (int s : parts_[p].segments) {
            auto it = base.annotations.segments.find(segmentation_.ids[s]);
            std::string n = it != base.annotations.segments.end() && !it->second.name.empty()
                                ? it->second.name : "segment" + std::to_string(segmentation_.ids[s]);
            parts_[p].name += (parts_[p].name.empty() ? "" : "+") + n;
        }
    }

    // The parts on the ground: a positive scale keeps each part's lowest vertex its lowest.
    lowestVertex_.assign(parts_.size(), -1);
    for (int f = 0; f < mesh_.faceCount(); ++f) {
        const int part = partOfSegment_[segmentation_.faceSegment[f]];
        for (int c = 0; c < 3; ++c) {
            const int v = mesh_.faces[f][c];
            if (lowestVertex_[part] < 0 || mesh_.vertices[v][upAxis_] < mesh_.vertices[lowestVertex_[part]][upAxis_])
                lowestVertex_[part] = v;
        }
    }
    const Eigen::AlignedBox3d& box = restBox_;
    const double reach = box.min()[upAxis_] + 0.01 * box.diagonal().norm();
    for (std::size_t p = 0; p < parts_.size(); ++p)
        if (lowestVertex_[p] >= 0 && mesh_.vertices[lowestVertex_[p]][upAxis_] <= reach) grounded_.push_back(static_cast<int>(p));
    if (grounded_.size() < 2) grounded_.clear();  // one part on the ground: the shift keeps it there

    // Scale variables: (part, axis), merged by equal-scale constraints.
    const int P = partCount();
    UnionFind vars(3 * P);
    std::vector<EqualScaleConstraint> equalScales = base.annotations.constraints.equalScales;
    equalScales.insert(equalScales.end(), options.extraEqualScales.begin(), options.extraEqualScales.end());
    for (const auto& e : equalScales) {
        std::vector<int> slots;
        for (int id : e.segments)
            for (int axis : e.axes) slots.push_back(3 * partOfSegment_[dense(id, "constraints.equalScale")] + axis);
        for (std::size_t i = 1; i < slots.size(); ++i) vars.unite(slots[0], slots[i]);
    }
    // Grounded parts of one height share their up-axis scale (Section 6.2: "ensuring that
    // the legs of a chair have equal length"), whether or not the annotations say so: a
    // shorter leg lifts its foot off the floor (adjacencyGap), so with independent leg
    // scales most refinement candidates of a base annotated without the constraint (the
    // benchmark chairs and tables: 37–61 % of CMA-ES candidates infeasible, no progress)
    // were infinite.
    if (options.groundedPartsShareHeight) {
        std::vector<std::pair<double, int>> heights;  // (extent along up, part)
        for (int p : grounded_) heights.push_back({boxes[p].sizes()[upAxis_], p});
        std::sort(heights.begin(), heights.end());
        for (std::size_t i = 1; i < heights.size(); ++i)
            if (heights[i].first - heights[i - 1].first <= kSameHeight * heights[i].first) {
                vars.unite(3 * heights[i - 1].second + upAxis_, 3 * heights[i].second + upAxis_);
                derivedEqualScales_.push_back({{segmentation_.ids[parts_[heights[i - 1].second].segments.front()],
                                                segmentation_.ids[parts_[heights[i].second].segments.front()]},
                                               {upAxis_}});
            }
    }
    variableOf_.assign(3 * P, -1);
    std::vector<int> varOfRoot(3 * P, -1);
    for (int slot = 0; slot < 3 * P; ++slot) {
        int root = vars.find(slot);
        if (varOfRoot[root] < 0) varOfRoot[root] = variableCount_++;
        variableOf_[slot] = varOfRoot[root];
    }

    // Contacts between different parts.
    for (SegmentContact c : segmentContacts(mesh_, segmentation_.faceSegment, k)) {
        c.a = partOfSegment_[c.a];
        c.b = partOfSegment_[c.b];
        if (c.a != c.b) contacts_.push_back(c);
    }

    // Per-axis system (L + λI) t = b; L = weighted Laplacian of the part contact graph.
    double total = 0;
    for (const auto& c : contacts_) total += c.length;
    const double mean = contacts_.empty() ? 1.0 : total / contacts_.size();
    const double lambda = 1e-3;  // relative to a mean contact weight of 1: a gentle anchor
    std::vector<Eigen::Triplet<double>> triplets;
    for (int p = 0; p < P; ++p) triplets.emplace_back(p, p, lambda);
    for (const auto& c : contacts_) {
        const double w = c.length / mean;
        triplets.emplace_back(c.a, c.a, w);
        triplets.emplace_back(c.b, c.b, w);
        triplets.emplace_back(c.a, c.b, -w);
        triplets.emplace_back(c.b, c.a, -w);
    }
    Eigen::SparseMatrix<double> L(P, P);
    L.setFromTriplets(triplets.begin(), triplets.end());
    solver_ = std::make_unique<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>>(L);

    vertexParts_.assign(mesh_.vertexCount(), {});
    for (int f = 0; f < mesh_.faceCount(); ++f) {
        const int part = partOfSegment_[segmentation_.faceSegment[f]];
        for (int c = 0; c < 3; ++c) {
            auto& list = vertexParts_[mesh_.faces[f][c]];
            if (std::find(list.begin(), list.end(), part) == list.end()) list.push_back(part);
        }
    }
    // Per pair of parts sharing vertices, the shared vertices lowest and highest along each axis.
    std::map<std::pair<int, int>, std::array<int, 6>> extremes;
    for (int v = 0; v < mesh_.vertexCount(); ++v) {
        const auto& list = vertexParts_[v];
        for (std::size_t i = 1; i < list.size(); ++i)
            for (std::size_t j = 0; j < i; ++j) {
                const std::pair<int, int> key{std::min(list[i], list[j]), std::max(list[i], list[j])};
                auto [it, fresh] = extremes.try_emplace(key);
                for (int e = 0; e < 6; ++e) {
                    const int axis = e / 2;
                    const bool low = e % 2 == 0;
                    const double x = mesh_.vertices[v][axis];
                    if (fresh || (low ? x < mesh_.vertices[it->second[e]][axis] : x > mesh_.vertices[it->second[e]][axis]))
                        it->second[e] = v;
                }
            }
    }
    for (int v = 0; v < mesh_.vertexCount(); ++v)
        if (vertexParts_[v].size() > 1) sharedVertices_.push_back(v);
    for (const auto& [key, vertices] : extremes) {
        std::set<int> distinct(vertices.begin(), vertices.end());
        for (int v : distinct) sharedSamples_.push_back({v, key.first, key.second});
    }
    // Measured from where they stood: legs whose feet differ by a tessellation step at rest
    // are not lifted.
    restLifts_ = groundLifts(std::vector<PartTransform>(parts_.size()));
}

std::vector<int> BaseDeformationModel::groundedParts() const { return grounded_; }

std::vector<double> BaseDeformationModel::groundLifts(const std::vector<PartTransform>& t) const {
    if (grounded_.empty()) return {};
    auto lowest = [&](std::size_t p) { return t[p].apply(mesh_.vertices[lowestVertex_[p]])[upAxis_]; };
    double ground = std::numeric_limits<double>::infinity();
    for (std::size_t p = 0; p < parts_.size(); ++p)
        if (lowestVertex_[p] >= 0) ground = std::min(ground, lowest(p));
    std::vector<double> lifts;
    for (std::size_t k = 0; k < grounded_.size(); ++k)
        lifts.push_back(lowest(grounded_[k]) - ground - (k < restLifts_.size() ? restLifts_[k] : 0.0));
    return lifts;
}

double BaseDeformationModel::groundGap(const std::vector<PartTransform>& t) const {
    double gap = 0;
    for (double lift : groundLifts(t)) gap = std::max(gap, lift);
    return gap;
}

std::vector<Vec3> BaseDeformationModel::adjacencyMismatch(const std::vector<PartTransform>& t) const {
    std::vector<Vec3> out;
    out.reserve(sharedSamples_.size());
    for (const SharedSample& s : sharedSamples_)
        out.push_back(t[s.partA].apply(mesh_.vertices[s.vertex]) - t[s.partB].apply(mesh_.vertices[s.vertex]));
    for (double lift : groundLifts(t)) {
        Vec3 v = Vec3::Zero();
        v[upAxis_] = lift;
        out.push_back(v);
    }
    return out;
}

BaseDeformationModel::~BaseDeformationModel() = default;

std::string BaseDeformationModel::variableName(int k) const {
    std::string name;
    for (int slot = 0; slot < 3 * partCount(); ++slot)
        if (variableOf_[slot] == k)
            name += (name.empty() ? "" : "=") + parts_[slot / 3].name + "." + static_cast<char>('x' + slot % 3);
    return name;
}

std::vector<Vec3> BaseDeformationModel::segmentScales(const std::vector<double>& params) const {
    if (static_cast<int>(params.size()) != variableCount_)
        throw UsageError("", "base configuration has " + std::to_string(params.size()) + " scales, the model needs " +
                                 std::to_string(variableCount_));
    std::vector<Vec3> out(segmentCount());
    for (int s = 0; s < segmentCount(); ++s)
        for (int a = 0; a < 3; ++a) out[s][a] = params[variableOf_[3 * partOfSegment_[s] + a]];
    return out;
}

std::vector<PartTransform> BaseDeformationModel::partTransforms(const std::vector<double>& params) const {
    const std::vector<Vec3> scales = segmentScales(params);
    const int P = partCount();
    std::vector<PartTransform> t(P);
    for (int p = 0; p < P; ++p) {
        t[p].origin = parts_[p].origin;
        t[p].scale = scales[parts_[p].segments.front()];
    }
    const double mean = [&] {
        double s = 0;
        for (const auto& c : contacts_) s += c.length;
        return contacts_.empty() ? 1.0 : s / contacts_.size();
    }();
    for (int axis = 0; axis < 3; ++axis) {
        Eigen::VectorXd b = Eigen::VectorXd::Zero(P);
        for (const auto& c : contacts_) {
            const double w = c.length / mean;
            // Scaled-only images of the contact point under each part's transform.
            const double ya = t[c.a].scale[axis] * (c.point[axis] - t[c.a].origin[axis]) + t[c.a].origin[axis];
            const double yb = t[c.b].scale[axis] * (c.point[axis] - t[c.b].origin[axis]) + t[c.b].origin[axis];
            b[c.a] += w * (yb - ya);
            b[c.b] += w * (ya - yb);
        }
        const Eigen::VectorXd x = solver_->solve(b);
        for (int p = 0; p < P; ++p) t[p].translation[axis] = x[p];
    }
    // Grounding: keep the lowest point along the up axis and the horizontal bbox centre.
    std::vector<Vec3> moved;
    applyTransforms(t, moved);
    Eigen::AlignedBox3d newBox;
    for (const Vec3& v : moved) newBox.extend(v);
    Vec3 shift = restBox_.center() - newBox.center();
    shift[upAxis_] = restBox_.min()[upAxis_] - newBox.min()[upAxis_];
    for (auto& pt : t) pt.translation += shift;
    return t;
}

void BaseDeformationModel::applyTransforms(const std::vector<PartTransform>& t, std::vector<Vec3>& out) const {
    out.resize(mesh_.vertexCount());
    for (int v = 0; v < mesh_.vertexCount(); ++v) {
        const auto& parts = vertexParts_[v];
        if (parts.empty()) {
            out[v] = mesh_.vertices[v];
            continue;
        }
        Vec3 sum = Vec3::Zero();
        for (int p : parts) sum += t[p].apply(mesh_.vertices[v]);
        out[v] = sum / static_cast<double>(parts.size());
    }
}

double BaseDeformationModel::adjacencyGap(const std::vector<PartTransform>& t) const {
    double gap = 0;
    for (int v : sharedVertices_) {
        const auto& parts = vertexParts_[v];
        for (std::size_t i = 1; i < parts.size(); ++i)
            for (std::size_t k = 0; k < i; ++k)
                gap = std::max(gap, (t[parts[i]].apply(mesh_.vertices[v]) - t[parts[k]].apply(mesh_.vertices[v])).norm());
    }
    return std::max(gap, groundGap(t));
}

void BaseDeformationModel::deform(const std::vector<PartTransform>& t, std::vector<Vec3>& out) const {
    applyTransforms(t, out);
}

void BaseDeformationModel::deform(const std::vector<double>& params, std::vector<Vec3>& out) const {
    applyTransforms(partTransforms(params), out);
}

double baseDeformationEnergy(const std::vector<Vec3>& s) { return sdk::math::baseScaleEnergy(s); }

}  // namespace zm
