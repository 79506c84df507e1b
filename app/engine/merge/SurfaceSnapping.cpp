#include "merge/SurfaceSnapping.h"

#include "core/Error.h"
#include "geometry/MeshAdjacency.h"
#include "vdr/MeshQuery.h"

#include <Eigen/Eigenvalues>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <optional>

namespace zm {
namespace {

/// Where a vertex would go: a point of input `surface` and the normal of the face there.
struct Target {
    int surface = -1;  ///< -1: the vertex stays
    Vec3 point = Vec3::Zero();
    Vec3 normal = Vec3::Zero();
};

Vec3 faceNormal(const MeshQuery& q, int face) {
    const Tri& t = q.faces()[static_cast<std::size_t>(face)];
    const auto& v = q.vertices();
    const Vec3 n = (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]);
    const double len = n.norm();
    return len > 0 ? Vec3(n / len) : Vec3::Zero();
}

/// Neighbours of every vertex along the mesher's polygon edges (quads not split).
std::vector<std::vector<int>> polygonRings(const QuadMesh& m) {
    std::vector<std::vector<int>> ring(m.vertices.size());
    auto link = [&](int a, int b) {
        ring[a].push_back(b);
        ring[b].push_back(a);
    };
    for (const Tri& t : m.triangles)
        for (int k = 0; k < 3; ++k) link(t[k], t[(k + 1) % 3]);
    for (const Eigen::Vector4i& q : m.quads)
        for (int k = 0; k < 4; ++k) link(q[k], q[(k + 1) % 4]);
    for (auto& r : ring) {
        std::sort(r.begin(), r.end());
        r.erase(std::unique(r.begin(), r.end()), r.end());
    }
    return ring;
}

/// The two ways to split quad abcd: diagonal ac (0) or bd (1).
std::array<Tri, 2> split(const Eigen::Vector4i& q, int diagonal) {
    if (diagonal == 0) return {Tri(q[0], q[1], q[2]), Tri(q[0], q[2], q[3])};
    return {Tri(q[0], q[1], q[3]), Tri(q[1], q[2], q[3])};
}

int shorterDiagonal(const std::vector<Vec3>& p, const Eigen::Vector4i& q) {
    return (p[q[0]] - p[q[2]]).squaredNorm() <= (p[q[1]] - p[q[3]]).squaredNorm() ? 0 : 1;
}

class Snapper {
public:
    Snapper(const QuadMesh& mesh, const std::vector<const MeshQuery*>& surfaces, const std::vector<int>& surface,
            const std::vector<double>& weight, const SnapOptions& options)
        : mesh_(mesh), surfaces_(surfaces), surface_(surface), weight_(weight), o_(options),
          voxel_(options.voxelSize), ring_(polygonRings(mesh)) {
        // Reference orientation: the unsnapped surface as the mesher split it.
        vertexNormals(mesh.vertices, triangulate(mesh).faces, reference_);
    }

    TriangleMesh run(SnapStats& stats) {
        project(stats);
        placeOnFeatures();
        position_ = mesh_.vertices;
        level_.assign(position_.size(), kMeshed);
        for (std::size_t v = 0; v < position_.size(); ++v)
            if (target_[v].surface >= 0) setLevel(v, feature_[v] ? kFeature : kProjected);
        undoFolds(stats);
        for (std::size_t v = 0; v < position_.size(); ++v) {
            stats.snapped += level_[v] != kMeshed;
            stats.onFeatures += level_[v] == kFeature;
        }
        TriangleMesh out;
        out.vertices = position_;
        out.faces = mesh_.triangles;
        for (std::size_t i = 0; i < mesh_.quads.size(); ++i)
            for (const Tri& t : split(mesh_.quads[i], diagonal_[i])) out.faces.push_back(t);
        return out;
    }

private:
    /// How far a vertex went: onto an edge or corner, onto its closest point, or nowhere.
    enum Level : char { kMeshed, kProjected, kFeature };

    void setLevel(std::size_t v, Level level) {
        level_[v] = level;
        const Vec3& raw = mesh_.vertices[v];
        const Vec3& goal = level == kFeature ? *feature_[v] : target_[v].point;
        position_[v] = level == kMeshed ? raw : Vec3(raw + weight_[v] * (goal - raw));
    }

    bool buried(const Vec3& p) const {
        return o_.unionDistance && o_.unionDistance(p) < -o_.maxBuriedVoxels * voxel_;
    }

    /// Every assigned vertex to its closest point, unless too far or on another sheet.
    void project(SnapStats& stats) {
        const std::size_t n = mesh_.vertices.size();
        target_.assign(n, {});
        std::vector<char> verdict(n, 0);  // 1 too far, 2 other sheet
        const double maxMove = o_.maxMoveVoxels * voxel_;
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 256), [&](const auto& range) {
            for (std::size_t v = range.begin(); v != range.end(); ++v) {
                const int s = surface_[v];
                if (s < 0 || !(weight_[v] > 0)) continue;
                const ClosestPoint cp = surfaces_[s]->closestPoint(mesh_.vertices[v]);
                const Vec3 normal = faceNormal(*surfaces_[s], cp.face);
                // A vertex on a crisp edge has a normal between the two faces' (45° from
                // each on a right angle): 75° is allowed, facing away is not.
                if (cp.distance() > maxMove) verdict[v] = 1;
                else if (normal.dot(reference_[v]) < 0.25) verdict[v] = 2;
                else if (buried(cp.point)) verdict[v] = 3;
                else target_[v] = {s, cp.point, normal};
            }
        });
        for (std::size_t v = 0; v < n; ++v) {
            stats.candidates += surface_[v] >= 0 && weight_[v] > 0;
            stats.tooFar += verdict[v] == 1;
            stats.otherSheet += verdict[v] == 2;
            stats.buried += verdict[v] == 3;
        }
    }

    /// The dual-contouring quadric of a vertex's own and its neighbours' tangent planes,
    /// solved within its voxel cell; a point on a crisp edge or corner, or nothing.
    std::optional<Vec3> featurePoint(std::size_t v) const {
        const Target& t0 = target_[v];
        const double cosFeature = std::cos(o_.featureAngle * M_PI / 180.0);
        // The vertex's cell: voxel centres are at integer multiples of the voxel.
        const Vec3 lo = (mesh_.vertices[v] / voxel_).array().floor().matrix() * voxel_;
        auto crossesCell = [&](const Target& t) {
            double below = INFINITY, above = -INFINITY;
            for (int corner = 0; corner < 8; ++corner) {
                const Vec3 c = lo + voxel_ * Vec3(corner & 1, (corner >> 1) & 1, (corner >> 2) & 1);
                const double h = t.normal.dot(c - t.point);
                below = std::min(below, h), above = std::max(above, h);
            }
            return below <= 0 && above >= 0;
        };
        Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
        Vec3 r = Vec3::Zero();
        bool feature = false;
        auto add = [&](const Target& t) {
            if (t.surface != t0.surface || (t.point - t0.point).norm() > 2 * voxel_) return;
            const double c = t.normal.dot(t0.normal);
            if (c < -0.5) return;  // the far side of a thin part
            if (!crossesCell(t)) return;  // a face that ends before this cell (a corner's third side)
            feature |= c < cosFeature;
            A += t.normal * t.normal.transpose();
            r += t.normal * t.normal.dot(t.point - t0.point);
        };
        add(t0);
        for (int w : ring_[v]) add(target_[w]);
        if (!feature) return std::nullopt;
        // The cell's corners see the faces that meet in it, also those no neighbour was
        // projected onto (the third side at a corner).
        const MeshQuery& q = *surfaces_[t0.surface];
        for (int corner = 0; corner < 8; ++corner) {
            const ClosestPoint cp = q.closestPoint(lo + voxel_ * Vec3(corner & 1, (corner >> 1) & 1, (corner >> 2) & 1));
            if (cp.distance() < 2 * voxel_) add({t0.surface, cp.point, faceNormal(q, cp.face)});
        }
        // Directions of small curvature are left to the mass point (the plain projection),
        // so an edge keeps each vertex where it was along it.
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(A);
        // Two planes at the feature angle θ give eigenvalues in the ratio tan²(θ/2) (equal
        // weights); a tenth of that still counts as a direction the planes fix.
        const double largest = eigen.eigenvalues()(2);
        const double halfAngle = 0.5 * o_.featureAngle * M_PI / 180.0;
        const double smallest = 0.1 * std::tan(halfAngle) * std::tan(halfAngle) * largest;
        Vec3 delta = Vec3::Zero();
        for (int i = 0; i < 3; ++i) {
            const double lambda = eigen.eigenvalues()(i);
            if (lambda > smallest)
                delta += eigen.eigenvectors().col(i) * (eigen.eigenvectors().col(i).dot(r) / lambda);
        }
        const Vec3 x = t0.point + delta;
        // Within the vertex's cell, so that each cell the edge crosses gives one vertex on
        // it (and two cells never give the same point).
        const Vec3 local = (x - lo) / voxel_;
        if ((local.array() < 1e-3).any() || (local.array() > 1 - 1e-3).any()) return std::nullopt;
        const ClosestPoint cp = q.closestPoint(x);
        if (cp.distance() > 0.02 * voxel_ || faceNormal(q, cp.face).dot(reference_[v]) < 0.25 || buried(cp.point))
            return std::nullopt;
        return cp.point;
    }

    void placeOnFeatures() {
        feature_.assign(target_.size(), std::nullopt);
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, target_.size(), 256), [&](const auto& range) {
            for (std::size_t v = range.begin(); v != range.end(); ++v)
                if (target_[v].surface >= 0) feature_[v] = featurePoint(v);
        });
    }

    bool folded(const Tri& t) const {
        const Vec3 n = (position_[t[1]] - position_[t[0]]).cross(position_[t[2]] - position_[t[0]]);
        const Vec3 ref = reference_[t[0]] + reference_[t[1]] + reference_[t[2]];
        return n.dot(ref) <= 0 || n.norm() <= 1e-9 * voxel_ * voxel_;
    }

    /// Distance of the midpoint of p-q to the surface both lie on, or infinity.
    double midpointError(int a, int b, int s) const {
        return surfaces_[s]->closestPoint(0.5 * (position_[a] + position_[b])).distance();
    }

    int chooseDiagonal(const Eigen::Vector4i& q) const {
        const int shorter = shorterDiagonal(position_, q);
        bool fold[2];
        for (int d = 0; d < 2; ++d) {
            const auto tris = split(q, d);
            fold[d] = folded(tris[0]) || folded(tris[1]);
        }
        if (fold[0] != fold[1]) return fold[0] ? 1 : 0;
        const int s = target_[q[0]].surface;
        bool onOneSurface = s >= 0;
        for (int k = 0; k < 4 && onOneSurface; ++k)
            onOneSurface = level_[q[k]] != kMeshed && target_[q[k]].surface == s && weight_[q[k]] >= 1;
        if (!onOneSurface) return shorter;
        // A flat quad splits either way; a bent one (across an edge) along the diagonal
        // that lies on the surface.
        const Vec3 n = (position_[q[1]] - position_[q[0]]).cross(position_[q[2]] - position_[q[0]]);
        if (n.norm() == 0 || std::abs(n.normalized().dot(position_[q[3]] - position_[q[0]])) < 0.01 * voxel_) return shorter;
        const double e0 = midpointError(q[0], q[2], s), e1 = midpointError(q[1], q[3], s);
        if (std::abs(e0 - e1) < 1e-3 * voxel_) return shorter;
        return e0 < e1 ? 0 : 1;
    }

    /// Splits the quads touching a changed vertex; a folded face takes its vertices one
    /// level back (edge point, then plain projection, then where the mesher put them),
    /// those that went farthest first, until no face folds. Levels only go down: it ends.
    void undoFolds(SnapStats& stats) {
        diagonal_.assign(mesh_.quads.size(), 0);
        std::vector<char> dirty(position_.size(), 1);
        std::vector<char> refused(position_.size(), 0);
        for (int round = 0; round < 64; ++round) {
            tbb::parallel_for(tbb::blocked_range<std::size_t>(0, mesh_.quads.size(), 256), [&](const auto& range) {
                for (std::size_t i = range.begin(); i != range.end(); ++i) {
                    const Eigen::Vector4i& q = mesh_.quads[i];
                    if (dirty[q[0]] || dirty[q[1]] || dirty[q[2]] || dirty[q[3]]) diagonal_[i] = chooseDiagonal(q);
                }
            });
            std::fill(dirty.begin(), dirty.end(), 0);
            std::vector<Tri> foldedFaces;
            for (const Tri& t : mesh_.triangles)
                if (folded(t)) foldedFaces.push_back(t);
            for (std::size_t i = 0; i < mesh_.quads.size(); ++i)
                for (const Tri& t : split(mesh_.quads[i], diagonal_[i]))
                    if (folded(t)) foldedFaces.push_back(t);
            bool changed = false;
            for (const Tri& t : foldedFaces) {
                // A face one of whose vertices already went back this round is looked at again next round.
                if (dirty[t[0]] == 2 || dirty[t[1]] == 2 || dirty[t[2]] == 2) continue;
                const char top = std::max({level_[t[0]], level_[t[1]], level_[t[2]]});
                if (top == kMeshed) continue;  // folded as meshed: nothing of ours
                for (int k = 0; k < 3; ++k) {
                    const int v = t[k];
                    if (level_[v] != top) continue;
                    setLevel(v, static_cast<Level>(top - 1));
                    refused[v] |= level_[v] == kMeshed;
                    changed = true;
                    for (int w : ring_[v]) dirty[w] = std::max<char>(dirty[w], 1);
                    dirty[v] = 2;
                }
            }
            if (!changed) break;
        }
        for (std::size_t v = 0; v < refused.size(); ++v) stats.folds += refused[v];
    }

    const QuadMesh& mesh_;
    const std::vector<const MeshQuery*>& surfaces_;
    const std::vector<int>& surface_;
    const std::vector<double>& weight_;
    SnapOptions o_;
    double voxel_;
    std::vector<std::vector<int>> ring_;
    std::vector<Vec3> reference_;   // unit vertex normals of the unsnapped mesh
    std::vector<Target> target_;
    std::vector<std::optional<Vec3>> feature_;  // a point on a crisp edge or corner
    std::vector<char> level_;
    std::vector<Vec3> position_;
    std::vector<int> diagonal_;
};

}  // namespace

TriangleMesh triangulate(const QuadMesh& mesh) {
    TriangleMesh out;
    out.vertices = mesh.vertices;
    out.faces = mesh.triangles;
    out.faces.reserve(mesh.triangles.size() + 2 * mesh.quads.size());
    for (const Eigen::Vector4i& q : mesh.quads)
        for (const Tri& t : split(q, shorterDiagonal(mesh.vertices, q))) out.faces.push_back(t);
    return out;
}

TriangleMesh snapToSurfaces(const QuadMesh& mesh, const std::vector<const MeshQuery*>& surfaces,
                            const std::vector<int>& surface, const std::vector<double>& weight,
                            const SnapOptions& options, SnapStats* stats) {
    if (!(options.voxelSize > 0)) throw UsageError("", "snapToSurfaces: the voxel size must be positive");
    if (surface.size() != mesh.vertices.size() || weight.size() != mesh.vertices.size())
        throw UsageError("", "snapToSurfaces: one surface index and one weight per vertex are needed");
    for (int s : surface)
        if (s >= static_cast<int>(surfaces.size()) || (s >= 0 && !surfaces[s]))
            throw UsageError("", "snapToSurfaces: surface index out of range");
    const auto start = std::chrono::steady_clock::now();
    SnapStats local;
    TriangleMesh out = Snapper(mesh, surfaces, surface, weight, options).run(local);
    local.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (stats) *stats = local;
    return out;
}

}  // namespace zm
