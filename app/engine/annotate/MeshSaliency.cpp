#include "annotate/MeshSaliency.h"

#include "geometry/MeshAdjacency.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_map>

namespace zm {
namespace {

/// A uniform grid over the vertices for radius queries.
class VertexGrid {
public:
    VertexGrid(const std::vector<Vec3>& points, double cell) : points_(points), cell_(cell) {
        for (int i = 0; i < static_cast<int>(points.size()); ++i) cells_[key(cellOf(points[i]))].push_back(i);
    }
    /// Calls fn(index, squared distance) for every point within r of p.
    template <class Fn>
    void within(const Vec3& p, double r, Fn&& fn) const {
        const Eigen::Vector3i lo = cellOf(p - Vec3::Constant(r)), hi = cellOf(p + Vec3::Constant(r));
        const double r2 = r * r;
        for (int x = lo.x(); x <= hi.x(); ++x)
            for (int y = lo.y(); y <= hi.y(); ++y)
                for (int z = lo.z(); z <= hi.z(); ++z) {
                    auto it = cells_.find(key({x, y, z}));
                    if (it == cells_.end()) continue;
                    for (int i : it->second) {
                        const double d2 = (points_[i] - p).squaredNorm();
                        if (d2 <= r2) fn(i, d2);
                    }
                }
    }

private:
    Eigen::Vector3i cellOf(const Vec3& p) const {
        return {static_cast<int>(std::floor(p.x() / cell_)), static_cast<int>(std::floor(p.y() / cell_)),
                static_cast<int>(std::floor(p.z() / cell_))};
    }
    static long long key(const Eigen::Vector3i& c) {
        // 21 bits per axis: the grid spans at most a few hundred cells per axis here.
        const auto u = [](int v) { return static_cast<long long>(v + (1 << 20)) & ((1LL << 21) - 1); };
        return (u(c.x()) << 42) | (u(c.y()) << 21) | u(c.z());
    }
    const std::vector<Vec3>& points_;
    double cell_;
    std::unordered_map<long long, std::vector<int>> cells_;
};

}  // namespace

std::vector<double> vertexMeanCurvature(const TriangleMesh& mesh) {
    const int n = mesh.vertexCount();
    std::vector<Vec3> k(n, Vec3::Zero());
    std::vector<double> area(n, 0.0);
    for (const Tri& t : mesh.faces) {
        const Vec3* x[3] = {&mesh.vertices[t[0]], &mesh.vertices[t[1]], &mesh.vertices[t[2]]};
        const double a = 0.5 * (*x[1] - *x[0]).cross(*x[2] - *x[0]).norm();
        if (!(a > 0)) continue;
        double cot[3];
        for (int c = 0; c < 3; ++c) {
            const Vec3 u = *x[(c + 1) % 3] - *x[c], w = *x[(c + 2) % 3] - *x[c];
            cot[c] = u.dot(w) / std::max(u.cross(w).norm(), 1e-300);
        }
        const bool obtuse = cot[0] < 0 || cot[1] < 0 || cot[2] < 0;
        for (int c = 0; c < 3; ++c) {
            // The cotangent at corner c weighs the opposite edge (i, j).
            const int i = t[(c + 1) % 3], j = t[(c + 2) % 3];
            k[i] += cot[c] * (mesh.vertices[i] - mesh.vertices[j]);
            k[j] += cot[c] * (mesh.vertices[j] - mesh.vertices[i]);
            // Mixed Voronoi area (Meyer et al. 2003): the Voronoi share for non-obtuse
            // triangles, else half the triangle at the obtuse corner and a quarter elsewhere.
            // (A barycentric third is 25 % off on the long triangles of a UV sphere.)
            if (!obtuse) {
                const double e1 = (*x[c] - *x[(c + 1) % 3]).squaredNorm(), e2 = (*x[c] - *x[(c + 2) % 3]).squaredNorm();
                area[t[c]] += (e1 * cot[(c + 2) % 3] + e2 * cot[(c + 1) % 3]) / 8.0;
            } else {
                area[t[c]] += cot[c] < 0 ? a / 2.0 : a / 4.0;
            }
        }
    }
    std::vector<Vec3> normals;
    vertexNormals(mesh.vertices, mesh.faces, normals);
    std::vector<double> h(n, 0.0);
    // Σ cot (x_i − x_j) = 2A · (2H n) with n outward for a convex surface: H = (K · n) / 4A.
    for (int v = 0; v < n; ++v)
        if (area[v] > 0) h[v] = k[v].dot(normals[v]) / (4.0 * area[v]);
    return h;
}

std::vector<double> meshSaliency(const TriangleMesh& mesh, const MeshSaliencyOptions& options) {
    const int n = mesh.vertexCount();
    std::vector<double> out(n, 0.0);
    if (n == 0 || options.scales.empty() || !(mesh.surfaceArea() > 0)) return out;
    const std::vector<double> curvature = vertexMeanCurvature(mesh);
    const double eps = options.epsilonFraction * mesh.bounds().diagonal().norm();
    // Every σ and 2σ the levels need, each averaged once.
    std::vector<double> sigmas;
    for (double s : options.scales) sigmas.push_back(s * eps), sigmas.push_back(2 * s * eps);
    std::sort(sigmas.begin(), sigmas.end());
    sigmas.erase(std::unique(sigmas.begin(), sigmas.end()), sigmas.end());
    const double reach = 2 * sigmas.back();  // the paper's 2σ window for the largest σ
    const VertexGrid grid(mesh.vertices, reach);
    std::vector<std::vector<double>> average(sigmas.size(), std::vector<double>(n, 0.0));
    std::vector<double> num(sigmas.size()), den(sigmas.size());
    for (int v = 0; v < n; ++v) {
        std::fill(num.begin(), num.end(), 0.0);
        std::fill(den.begin(), den.end(), 0.0);
        grid.within(mesh.vertices[v], reach, [&](int x, double d2) {
            for (std::size_t s = 0; s < sigmas.size(); ++s) {
                if (d2 > 4 * sigmas[s] * sigmas[s]) continue;
                const double w = std::exp(-d2 / (2 * sigmas[s] * sigmas[s]));
                num[s] += w * curvature[x], den[s] += w;
            }
        });
        for (std::size_t s = 0; s < sigmas.size(); ++s) average[s][v] = den[s] > 0 ? num[s] / den[s] : 0.0;
    }
    const auto index = [&](double sigma) {
        return static_cast<std::size_t>(std::lower_bound(sigmas.begin(), sigmas.end(), sigma - 1e-12 * sigma) - sigmas.begin());
    };
    const VertexAdjacency adj = vertexAdjacency(mesh);
    for (double s : options.scales) {
        const std::vector<double>& g1 = average[index(s * eps)];
        const std::vector<double>& g2 = average[index(2 * s * eps)];
        std::vector<double> level(n);
        double hi = 0;
        for (int v = 0; v < n; ++v) hi = std::max(hi, level[v] = std::abs(g1[v] - g2[v]));
        if (!(hi > 0)) continue;
        for (double& x : level) x /= hi;
        // Non-linear suppression: mean of the local maxima other than the global one.
        double sum = 0;
        int count = 0;
        bool globalSeen = false;
        for (int v = 0; v < n; ++v) {
            if (adj.offsets[v] == adj.offsets[v + 1]) continue;
            bool peak = true;
            for (int k = adj.offsets[v]; k < adj.offsets[v + 1] && peak; ++k) peak = level[adj.indices[k]] <= level[v];
            if (!peak) continue;
            if (!globalSeen && level[v] >= 1.0) {
                globalSeen = true;
                continue;
            }
            sum += level[v], ++count;
        }
        const double mean = count > 0 ? sum / count : 0.0;
        const double factor = (1.0 - mean) * (1.0 - mean);
        for (int v = 0; v < n; ++v) out[v] += factor * level[v];
    }
    const double top = *std::max_element(out.begin(), out.end());
    if (top > 0)
        for (double& x : out) x /= top;
    return out;
}

std::vector<std::pair<int, double>> segmentMeans(const TriangleMesh& mesh, const std::vector<int>& faceSegments,
                                                 const std::vector<double>& vertexValues) {
    std::map<int, std::pair<double, double>> acc;  // id -> (Σ a·value, Σ a)
    for (int f = 0; f < mesh.faceCount() && f < static_cast<int>(faceSegments.size()); ++f) {
        const Tri& t = mesh.faces[f];
        const double a = mesh.faceArea(f);
        const double value = (vertexValues[t[0]] + vertexValues[t[1]] + vertexValues[t[2]]) / 3.0;
        auto& [sum, w] = acc[faceSegments[f]];
        sum += a * value, w += a;
    }
    std::vector<std::pair<int, double>> out;
    for (const auto& [id, sw] : acc) out.emplace_back(id, sw.second > 0 ? sw.first / sw.second : 0.0);
    return out;
}

}  // namespace zm
