#include "CoincidenceTerm.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <unordered_map>
#include <vector>

namespace zm::plugins {

namespace {

/// Free animal vertices binned in a uniform grid of cell size `cell`, for the nearest-vertex
/// queries within a few τ (beyond 3τ the kernel is below 1e-4 and counts as 0). Cells are
/// floor(p / cell); the points are stored cell by cell (counting sort) in a dense array over
/// the points' cell range when that has at most kMaxDenseCells cells — a lookup is then an
/// index, not a hash (this term was 19 % of a chair + horse design's time with hashing; issue
/// 18) — and in a hash map otherwise (a tiny `reach`). Both visit the same cells, so the
/// answers are identical.
class PointGrid {
public:
    static constexpr long long kMaxDenseCells = 1 << 22;

    PointGrid(double cell, const std::vector<Eigen::Vector3d>& points) : cell_(cell) {
        if (points.empty()) return;
        lo_ = hi_ = index(points[0]);
        for (const Eigen::Vector3d& p : points) {
            const Eigen::Vector3i c = index(p);
            lo_ = lo_.cwiseMin(c), hi_ = hi_.cwiseMax(c);
        }
        const Eigen::Vector3i n = hi_ - lo_ + Eigen::Vector3i::Ones();
        const long long cells = static_cast<long long>(n.x()) * n.y() * n.z();
        dense_ = cells <= kMaxDenseCells;
        if (!dense_) {
            for (const Eigen::Vector3d& p : points) hashed_[pack(index(p))].push_back(p);
            return;
        }
        dims_ = n;
        start_.assign(static_cast<std::size_t>(cells) + 1, 0);
        for (const Eigen::Vector3d& p : points) ++start_[denseIndex(index(p)) + 1];
        for (std::size_t i = 1; i < start_.size(); ++i) start_[i] += start_[i - 1];
        items_.resize(points.size());
        std::vector<int> fill(start_.begin(), start_.end() - 1);
        for (const Eigen::Vector3d& p : points) items_[fill[denseIndex(index(p))]++] = p;
    }

    /// Squared distance to the nearest point within `rings` cells, +inf when none.
    double nearestSquared(const Eigen::Vector3d& p, int rings) const {
        double best = INFINITY;
        const Eigen::Vector3i c = index(p);
        if (!dense_) {
            for (int dx = -rings; dx <= rings; ++dx)
                for (int dy = -rings; dy <= rings; ++dy)
                    for (int dz = -rings; dz <= rings; ++dz) {
                        auto it = hashed_.find(pack(c + Eigen::Vector3i(dx, dy, dz)));
                        if (it == hashed_.end()) continue;
                        for (const Eigen::Vector3d& q : it->second) best = std::min(best, (q - p).squaredNorm());
                    }
            return best;
        }
        // Cells outside the points' range are empty: clip the window to it.
        const Eigen::Vector3i from = (c - Eigen::Vector3i::Constant(rings)).cwiseMax(lo_);
        const Eigen::Vector3i to = (c + Eigen::Vector3i::Constant(rings)).cwiseMin(hi_);
        for (int x = from.x(); x <= to.x(); ++x)
            for (int y = from.y(); y <= to.y(); ++y)
                for (int z = from.z(); z <= to.z(); ++z) {
                    const std::size_t cell = denseIndex(Eigen::Vector3i(x, y, z));
                    for (int k = start_[cell]; k < start_[cell + 1]; ++k)
                        best = std::min(best, (items_[k] - p).squaredNorm());
                }
        return best;
    }

private:
    Eigen::Vector3i index(const Eigen::Vector3d& p) const {
        return Eigen::Vector3i(static_cast<int>(std::floor(p.x() / cell_)), static_cast<int>(std::floor(p.y() / cell_)),
                               static_cast<int>(std::floor(p.z() / cell_)));
    }
    std::size_t denseIndex(const Eigen::Vector3i& c) const {
        const Eigen::Vector3i r = c - lo_;
        return (static_cast<std::size_t>(r.x()) * dims_.y() + r.y()) * dims_.z() + r.z();
    }
    static std::uint64_t pack(const Eigen::Vector3i& c) {
        auto u = [](int v) { return static_cast<std::uint64_t>(static_cast<std::uint32_t>(v + (1 << 20)) & 0x1fffff); };
        return u(c.x()) | (u(c.y()) << 21) | (u(c.z()) << 42);
    }
    double cell_;
    bool dense_ = true;
    Eigen::Vector3i lo_ = Eigen::Vector3i::Zero(), hi_ = Eigen::Vector3i::Constant(-1), dims_ = Eigen::Vector3i::Zero();
    std::vector<int> start_{0};
    std::vector<Eigen::Vector3d> items_;
    std::unordered_map<std::uint64_t, std::vector<Eigen::Vector3d>> hashed_;
};

}  // namespace

sdk::ParameterSchema CoincidenceTerm::parameters() const {
    using Type = sdk::ParameterSpec::Type;
    return {
        {"reach", "Reach",
         "Distance (fraction of the scene diagonal) at which animal geometry still half-covers a point of the "
         "base: exp(−1) at this distance.",
         Type::Real, 0.03, 1e-4, 0.5, {}},
        {"parts", "Parts weighting",
         "How the base's parts share the reward: 0 weights every point by its area (a chair's back panel outweighs "
         "its four legs together), 1 counts each free part (segment) equally by its covered fraction; between, "
         "each part weighs its free area to the power 1 − parts.",
         Type::Real, 0.0, 0.0, 1.0, {}},
    };
}

double CoincidenceTerm::evaluate(sdk::EvaluationContext& context, const sdk::ParameterValues& params) {
    const sdk::MeshView base = context.baseDeformed();
    const sdk::MeshView animal = context.animalDeformed();
    const auto zones = context.animalVertexZones();
    if (base.vertices.size == 0 || base.faces.size == 0) return 0;
    const double tau = params.get("reach", 0.03) * context.sceneDiagonal();
    if (!(tau > 0) || !std::isfinite(tau)) return 1;
    std::vector<Eigen::Vector3d> free;
    free.reserve(animal.vertices.size);
    for (std::size_t v = 0; v < animal.vertices.size; ++v)
        if (v < zones.size && zones[v] > 0) free.push_back(animal.vertices[v]);
    const PointGrid grid(tau, free);
    // Only free faces count (SDK 1.4; all faces from an older host): see the header.
    const auto faceZones = context.baseFaceZones();
    const bool freeOnly = faceZones.size == base.faces.size;
    // Coverage g_i = exp(−d_i²/τ²) of a base vertex on a free face; a face counts a third of
    // its area for each of its vertices.
    auto coverageAt = [&](const Eigen::Vector3d& p) {
        const double d2 = grid.nearestSquared(p, 3);
        return std::isfinite(d2) ? std::exp(-d2 / (tau * tau)) : 0.0;
    };
    const double partsWeighting = std::clamp(params.get("parts", 0.0), 0.0, 1.0);
    const auto faceSegments = context.baseFaceSegments();  // SDK 1.6
    // At parts 0 the whole free surface is one part: the plain area fraction, summed in the
    // order of plugin 1.1 so that its designs are reproduced to the last bit.
    const bool byPart = partsWeighting > 0 && faceSegments.size == base.faces.size;
    if (!byPart) {
        std::vector<double> area(base.vertices.size, 0.0);
        for (std::size_t f = 0; f < base.faces.size; ++f) {
            if (freeOnly && faceZones[f] < 0) continue;
            const auto& t = base.faces[f];
            const double a = 0.5 * (base.vertices[t[1]] - base.vertices[t[0]]).cross(base.vertices[t[2]] - base.vertices[t[0]]).norm();
            for (int k = 0; k < 3; ++k) area[t[k]] += a / 3.0;
        }
        double covered = 0, total = 0;
        for (std::size_t i = 0; i < base.vertices.size; ++i) {
            if (area[i] <= 0) continue;
            total += area[i];
            covered += area[i] * coverageAt(base.vertices[i]);
        }
        return total > 0 ? 2.0 * (1.0 - covered / total) : 0.0;  // on E_r's range [0, 2]: see the header
    }
    std::vector<double> coverage(base.vertices.size, -1.0);  // per vertex, once: shared by its faces
    auto coverageOf = [&](int v) {
        if (coverage[v] < 0) coverage[v] = coverageAt(base.vertices[v]);
        return coverage[v];
    };
    std::map<int, std::pair<double, double>> parts;  // segment → (covered area, free area)
    for (std::size_t f = 0; f < base.faces.size; ++f) {
        if (freeOnly && faceZones[f] < 0) continue;
        const auto& t = base.faces[f];
        const double a = 0.5 * (base.vertices[t[1]] - base.vertices[t[0]]).cross(base.vertices[t[2]] - base.vertices[t[0]]).norm();
        auto& [covered, total] = parts[faceSegments[f]];
        for (int k = 0; k < 3; ++k) covered += a / 3.0 * coverageOf(t[k]);
        total += a;
    }
    // Each part weighs A_s^(1 − parts): its area at 0 (the plain area fraction), 1 at 1.
    const double exponent = 1.0 - partsWeighting;
    double covered = 0, total = 0;
    for (const auto& [segment, sums] : parts) {
        if (!(sums.second > 0)) continue;
        const double w = std::pow(sums.second, exponent);
        covered += w * sums.first / sums.second;
        total += w;
    }
    return total > 0 ? 2.0 * (1.0 - covered / total) : 0.0;  // on E_r's range [0, 2]: see the header
}

}  // namespace zm::plugins
