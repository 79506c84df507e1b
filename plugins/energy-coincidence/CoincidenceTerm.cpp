#include "CoincidenceTerm.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace zm::plugins {

namespace {

/// Free animal vertices binned in a uniform grid of cell size `cell`, for the nearest-vertex
/// queries within a few τ (beyond 3τ the kernel is below 1e-4 and counts as 0).
class PointGrid {
public:
    PointGrid(double cell) : cell_(cell) {}
    void add(const Eigen::Vector3d& p) { cells_[key(p)].push_back(p); }
    /// Squared distance to the nearest point within `rings` cells, +inf when none.
    double nearestSquared(const Eigen::Vector3d& p, int rings) const {
        double best = INFINITY;
        const Eigen::Vector3i c = index(p);
        for (int dx = -rings; dx <= rings; ++dx)
            for (int dy = -rings; dy <= rings; ++dy)
                for (int dz = -rings; dz <= rings; ++dz) {
                    auto it = cells_.find(pack(c + Eigen::Vector3i(dx, dy, dz)));
                    if (it == cells_.end()) continue;
                    for (const Eigen::Vector3d& q : it->second) best = std::min(best, (q - p).squaredNorm());
                }
        return best;
    }

private:
    Eigen::Vector3i index(const Eigen::Vector3d& p) const {
        return Eigen::Vector3i(static_cast<int>(std::floor(p.x() / cell_)), static_cast<int>(std::floor(p.y() / cell_)),
                               static_cast<int>(std::floor(p.z() / cell_)));
    }
    static std::uint64_t pack(const Eigen::Vector3i& c) {
        auto u = [](int v) { return static_cast<std::uint64_t>(static_cast<std::uint32_t>(v + (1 << 20)) & 0x1fffff); };
        return u(c.x()) | (u(c.y()) << 21) | (u(c.z()) << 42);
    }
    std::uint64_t key(const Eigen::Vector3d& p) const { return pack(index(p)); }
    double cell_;
    std::unordered_map<std::uint64_t, std::vector<Eigen::Vector3d>> cells_;
};

}  // namespace

sdk::ParameterSchema CoincidenceTerm::parameters() const {
    using Type = sdk::ParameterSpec::Type;
    return {
        {"reach", "Reach",
         "Distance (fraction of the scene diagonal) at which animal geometry still half-covers a point of the "
         "base: exp(−1) at this distance.",
         Type::Real, 0.03, 1e-4, 0.5, {}},
    };
}

double CoincidenceTerm::evaluate(sdk::EvaluationContext& context, const sdk::ParameterValues& params) {
    const sdk::MeshView base = context.baseDeformed();
    const sdk::MeshView animal = context.animalDeformed();
    const auto zones = context.animalVertexZones();
    if (base.vertices.size == 0 || base.faces.size == 0) return 0;
    const double tau = params.get("reach", 0.03) * context.sceneDiagonal();
    if (!(tau > 0) || !std::isfinite(tau)) return 1;
    PointGrid grid(tau);
    for (std::size_t v = 0; v < animal.vertices.size; ++v)
        if (v < zones.size && zones[v] > 0) grid.add(animal.vertices[v]);
    std::vector<double> area(base.vertices.size, 0.0);
    for (std::size_t f = 0; f < base.faces.size; ++f) {
        const auto& t = base.faces[f];
        const double a = 0.5 * (base.vertices[t[1]] - base.vertices[t[0]]).cross(base.vertices[t[2]] - base.vertices[t[0]]).norm();
        for (int k = 0; k < 3; ++k) area[t[k]] += a / 3.0;
    }
    double covered = 0, total = 0;
    for (std::size_t i = 0; i < base.vertices.size; ++i) {
        if (area[i] <= 0) continue;
        total += area[i];
        const double d2 = grid.nearestSquared(base.vertices[i], 3);
        if (std::isfinite(d2)) covered += area[i] * std::exp(-d2 / (tau * tau));
    }
    return total > 0 ? 2.0 * (1.0 - covered / total) : 0.0;  // on E_r's range [0, 2]: see the header
}

}  // namespace zm::plugins
