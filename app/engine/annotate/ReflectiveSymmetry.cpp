// Mirror symmetry about the coordinate planes through the centroid (see the header).
#include "annotate/ReflectiveSymmetry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <unordered_map>

namespace zm {
namespace {

/// Points hashed into cubic cells of side h; nearest neighbour by growing shells of cells.
class PointGrid {
public:
    PointGrid(const std::vector<Vec3>& points, double cell) : points_(points), h_(cell) {
        for (int i = 0; i < static_cast<int>(points.size()); ++i) cells_[key(cellOf(points[i]))].push_back(i);
    }
    double nearestDistance(const Vec3& p) const {
        const Eigen::Vector3i c = cellOf(p);
        double best = std::numeric_limits<double>::infinity();
        for (int r = 0; r < 64; ++r) {
            // Every point in shell r is at least (r − 1) h away: stop once that exceeds best.
            if ((r - 1) * h_ > best) break;
            for (int dx = -r; dx <= r; ++dx)
                for (int dy = -r; dy <= r; ++dy)
                    for (int dz = -r; dz <= r; ++dz) {
                        if (std::max({std::abs(dx), std::abs(dy), std::abs(dz)}) != r) continue;
                        const auto it = cells_.find(key(c + Eigen::Vector3i(dx, dy, dz)));
                        if (it == cells_.end()) continue;
                        for (int i : it->second) best = std::min(best, (points_[i] - p).norm());
                    }
        }
        return best;
    }

private:
    Eigen::Vector3i cellOf(const Vec3& p) const {
        return Eigen::Vector3i(static_cast<int>(std::floor(p.x() / h_)), static_cast<int>(std::floor(p.y() / h_)),
                               static_cast<int>(std::floor(p.z() / h_)));
    }
    static long long key(const Eigen::Vector3i& c) {
        return (static_cast<long long>(c.x() & 0x1fffff) << 42) | (static_cast<long long>(c.y() & 0x1fffff) << 21) |
               static_cast<long long>(c.z() & 0x1fffff);
    }
    const std::vector<Vec3>& points_;
    double h_;
    std::unordered_map<long long, std::vector<int>> cells_;
};

}  // namespace

std::vector<Vec3> sampleSurface(const TriangleMesh& mesh, int count, unsigned seed) {
    std::vector<double> cumulative(mesh.faceCount());
    double total = 0;
    for (int f = 0; f < mesh.faceCount(); ++f) cumulative[f] = total += mesh.faceArea(f);
    std::vector<Vec3> out;
    if (!(total > 0) || count <= 0) return out;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    out.reserve(count);
    for (int i = 0; i < count; ++i) {
        const double pick = u(rng) * total;
        const int f = std::min<int>(mesh.faceCount() - 1,
                                    static_cast<int>(std::lower_bound(cumulative.begin(), cumulative.end(), pick) - cumulative.begin()));
        double r1 = u(rng), r2 = u(rng);
        if (r1 + r2 > 1) r1 = 1 - r1, r2 = 1 - r2;
        const Tri& t = mesh.faces[f];
        const Vec3& a = mesh.vertices[t[0]];
        out.push_back(a + r1 * (mesh.vertices[t[1]] - a) + r2 * (mesh.vertices[t[2]] - a));
    }
    return out;
}

std::array<double, 3> axisPlaneAsymmetry(const TriangleMesh& mesh, int samples) {
    std::array<double, 3> out{0, 0, 0};
    const std::vector<Vec3> pts = sampleSurface(mesh, samples);
    if (pts.empty()) return out;
    Vec3 c = Vec3::Zero();
    for (const Vec3& p : pts) c += p;
    c /= static_cast<double>(pts.size());
    const double diag = mesh.bounds().diagonal().norm();
    if (!(diag > 0)) return out;
    // Cell ≈ the mean sample spacing on a surface of this size.
    const double cell = std::sqrt(mesh.surfaceArea() / static_cast<double>(pts.size())) * 2.0;
    const PointGrid grid(pts, cell);
    for (int a = 0; a < 3; ++a) {
        double sum = 0;
        for (const Vec3& p : pts) {
            Vec3 q = p;
            q[a] = 2 * c[a] - p[a];
            sum += grid.nearestDistance(q);
        }
        out[a] = sum / static_cast<double>(pts.size()) / diag;
    }
    return out;
}

}  // namespace zm
