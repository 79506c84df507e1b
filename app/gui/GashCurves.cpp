#include "gui/GashCurves.h"

#include "document/DesignSession.h"

#include "energy/DesignProblem.h"
#include "energy/EnergyEvaluator.h"

#include <Eigen/Geometry>

#include <algorithm>

namespace zm::gui {

namespace {

Eigen::AlignedBox3d boxOf(const TriangleMesh& m, const Tri& t) {
    Eigen::AlignedBox3d b;
    for (int k = 0; k < 3; ++k) b.extend(m.vertices[static_cast<std::size_t>(t[k])]);
    return b;
}

/// The segment where triangle (p0, p1, p2) crosses the plane n·x = d, if it does.
bool planeCrossing(const std::array<Vec3, 3>& p, const Vec3& n, double d, Vec3& a, Vec3& b) {
    std::array<double, 3> s;
    for (int k = 0; k < 3; ++k) s[k] = n.dot(p[k]) - d;
    // A vertex exactly on the plane counts as above it, so each crossing is found once.
    auto above = [&](int k) { return s[k] >= 0; };
    Vec3 hits[2];
    int count = 0;
    for (int k = 0; k < 3 && count < 2; ++k) {
        const int l = (k + 1) % 3;
        if (above(k) == above(l)) continue;
        const double t = s[k] / (s[k] - s[l]);
        hits[count++] = p[k] + t * (p[l] - p[k]);
    }
    if (count < 2) return false;
    a = hits[0];
    b = hits[1];
    return true;
}

/// Clips segment a–b (in the triangle's plane) to triangle q; false when nothing is left.
bool clipToTriangle(const std::array<Vec3, 3>& q, const Vec3& n, Vec3& a, Vec3& b) {
    double t0 = 0, t1 = 1;
    const Vec3 dir = b - a;
    for (int k = 0; k < 3; ++k) {
        const Vec3 edge = q[(k + 1) % 3] - q[k];
        const Vec3 inward = n.cross(edge);  // points into the triangle for a counter-clockwise face
        const double fa = inward.dot(a - q[k]), fd = inward.dot(dir);
        if (fd == 0) {
            if (fa < 0) return false;
            continue;
        }
        const double t = -fa / fd;
        if (fd > 0) t0 = std::max(t0, t);
        else t1 = std::min(t1, t);
        if (t0 > t1) return false;
    }
    const Vec3 a0 = a;
    a = a0 + t0 * dir;
    b = a0 + t1 * dir;
    return (b - a).squaredNorm() > 0;
}

}  // namespace

std::vector<CurveSegment> surfaceCrossings(const TriangleMesh& surface, const TriangleMesh& cutter) {
    std::vector<CurveSegment> out;
    std::vector<Eigen::AlignedBox3d> boxes(surface.faces.size());
    for (std::size_t f = 0; f < surface.faces.size(); ++f) boxes[f] = boxOf(surface, surface.faces[f]);
    auto corners = [](const TriangleMesh& m, const Tri& t) {
        return std::array<Vec3, 3>{m.vertices[static_cast<std::size_t>(t[0])], m.vertices[static_cast<std::size_t>(t[1])],
                                   m.vertices[static_cast<std::size_t>(t[2])]};
    };
    for (const Tri& ct : cutter.faces) {
        const Eigen::AlignedBox3d cb = boxOf(cutter, ct);
        const std::array<Vec3, 3> p = corners(cutter, ct);
        for (std::size_t f = 0; f < surface.faces.size(); ++f) {
            if (!cb.intersects(boxes[f])) continue;
            const std::array<Vec3, 3> q = corners(surface, surface.faces[f]);
            const Vec3 n = (q[1] - q[0]).cross(q[2] - q[0]);
            if (n.squaredNorm() == 0) continue;  // degenerate base face
            Vec3 a, b;
            if (!planeCrossing(p, n, n.dot(q[0]), a, b)) continue;
            if (clipToTriangle(q, n, a, b)) out.push_back({a, b});
        }
    }
    return out;
}

double GashCurves::length() const {
    double l = 0;
    for (const CurveSegment& s : segments) l += (s.b - s.a).norm();
    return l;
}

GashCurves computeGashCurves(const doc::DesignSession& session, PluginHost& host, std::mutex& pluginMutex) {
    GashCurves out;
    if (!session.problem) return out;
    const DesignProblem& problem = *session.problem;
    {
        const std::lock_guard<std::mutex> lock(pluginMutex);
        EnergyEvaluator evaluator(problem, host);
        // The deformation terms alone deform both proxies (what the full evaluation would).
        evaluator.evaluateDeformationOnly(session.configuration);
        out.deformedBase.faces = problem.baseProxy().mesh.faces;
        out.deformedBase.vertices = evaluator.deformedBase();
        out.deformedAnimal.faces = problem.animalProxy().mesh.faces;
        out.deformedAnimal.vertices = evaluator.deformedAnimal();
    }
    // Deformers that leave a shape at rest may report no positions: use the rest proxy.
    if (out.deformedBase.vertices.size() != problem.baseProxy().mesh.vertices.size())
        out.deformedBase.vertices = problem.baseProxy().mesh.vertices;
    if (out.deformedAnimal.vertices.size() != problem.animalProxy().mesh.vertices.size())
        out.deformedAnimal.vertices = problem.animalProxy().mesh.vertices;
    out.segments = surfaceCrossings(out.deformedBase, out.deformedAnimal);
    return out;
}

}  // namespace zm::gui
