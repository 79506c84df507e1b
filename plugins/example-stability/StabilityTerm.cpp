#include "StabilityTerm.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace zm::example {
namespace {

/// Mass properties of one mesh under the three models, the best one chosen by the caller.
struct MassProperties {
    double volume = 0, area = 0;
    Eigen::Vector3d volumeCentroid = Eigen::Vector3d::Zero();
    Eigen::Vector3d areaCentroid = Eigen::Vector3d::Zero();
    Eigen::Vector3d vertexMean = Eigen::Vector3d::Zero();
    std::size_t vertices = 0;
};

MassProperties massProperties(const sdk::MeshView& mesh) {
    MassProperties m;
    m.vertices = mesh.vertices.size;
    if (m.vertices == 0) return m;
    for (const Eigen::Vector3d& p : mesh.vertices) m.vertexMean += p;
    m.vertexMean /= static_cast<double>(m.vertices);

    // Signed tetrahedra against the vertex mean o (not the origin: less cancellation):
    // V = Σ (a-o)·((b-o)×(c-o))/6, V·c_V = Σ V_f (o + (a-o + b-o + c-o)/4).
    const Eigen::Vector3d& o = m.vertexMean;
    Eigen::Vector3d vSum = Eigen::Vector3d::Zero(), aSum = Eigen::Vector3d::Zero();
    double volume = 0, area = 0;
    for (const Eigen::Vector3i& f : mesh.faces) {
        if (f.minCoeff() < 0 || static_cast<std::size_t>(f.maxCoeff()) >= m.vertices) continue;
        const Eigen::Vector3d a = mesh.vertices[f[0]] - o, b = mesh.vertices[f[1]] - o,
                              c = mesh.vertices[f[2]] - o;
        const double v = a.dot(b.cross(c)) / 6.0;
        volume += v;
        vSum += v * (a + b + c) / 4.0;
        const double t = 0.5 * (b - a).cross(c - a).norm();
        area += t;
        aSum += t * (a + b + c) / 3.0;
    }
    m.volume = std::abs(volume);
    if (volume != 0) m.volumeCentroid = o + vSum / volume;  // the sign cancels
    m.area = area;
    if (area > 0) m.areaCentroid = o + aSum / area;
    return m;
}

double cross2(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

double distanceToSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& q) {
    const Eigen::Vector2d ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0 ? std::clamp((q - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return (a + t * ab - q).norm();
}

}  // namespace

std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> points) {
    std::sort(points.begin(), points.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
        return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
    });
    points.erase(std::unique(points.begin(), points.end()), points.end());
    if (points.size() < 3) return points;
    std::vector<Eigen::Vector2d> hull(2 * points.size());
    std::size_t k = 0;
    for (const auto& p : points) {  // lower chain
        while (k >= 2 && cross2(hull[k - 2], hull[k - 1], p) <= 0) --k;
        hull[k++] = p;
    }
    for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {  // upper chain
        while (k >= lower && cross2(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
        hull[k++] = points[i];
    }
    hull.resize(k - 1);  // the last point repeats the first
    return hull;
}

double distanceToConvexPolygon(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& q) {
    const std::size_t n = polygon.size();
    if (n == 0) return std::numeric_limits<double>::infinity();
    if (n == 1) return (polygon[0] - q).norm();
    if (n >= 3) {
        bool inside = true;
        for (std::size_t i = 0; i < n && inside; ++i)
            inside = cross2(polygon[i], polygon[(i + 1) % n], q) >= 0;
        if (inside) return 0;
    }
    double d = std::numeric_limits<double>::infinity();
    const std::size_t edges = n == 2 ? 1 : n;
    for (std::size_t i = 0; i < edges; ++i) d = std::min(d, distanceToSegment(polygon[i], polygon[(i + 1) % n], q));
    return d;
}

StabilityAnalysis analyseStability(sdk::EvaluationContext& context, int upAxis, double tolerance) {
    StabilityAnalysis s;
    const sdk::MeshView meshes[2] = {context.baseDeformed(), context.animalDeformed()};
    const int a = (upAxis + 1) % 3, b = (upAxis + 2) % 3;  // the ground plane's axes

    // Centre of mass: one model for both meshes — solid if both (non-empty ones) enclose a
    // volume, else shells, else vertex clouds.
    MassProperties props[2];
    bool allSolid = true, allShell = true, any = false;
    for (int i = 0; i < 2; ++i) {
        props[i] = massProperties(meshes[i]);
        if (props[i].vertices == 0) continue;
        any = true;
        allSolid = allSolid && props[i].volume > 0;
        allShell = allShell && props[i].area > 0;
    }
    if (!any) return s;
    double mass = 0;
    for (const MassProperties& p : props) {
        if (p.vertices == 0) continue;
        const double w = allSolid ? p.volume : allShell ? p.area : static_cast<double>(p.vertices);
        s.centreOfMass += w * (allSolid ? p.volumeCentroid : allShell ? p.areaCentroid : p.vertexMean);
        mass += w;
    }
    s.centreOfMass /= mass;

    // Contacts: every vertex within the tolerance of the lowest one.
    s.groundHeight = std::numeric_limits<double>::infinity();
    for (const sdk::MeshView& m : meshes)
        for (const Eigen::Vector3d& p : m.vertices) s.groundHeight = std::min(s.groundHeight, p[upAxis]);
    std::vector<Eigen::Vector2d> contacts;
    for (const sdk::MeshView& m : meshes)
        for (const Eigen::Vector3d& p : m.vertices)
            if (p[upAxis] <= s.groundHeight + tolerance) contacts.emplace_back(p[a], p[b]);
    if (!s.centreOfMass.allFinite() || !std::isfinite(s.groundHeight)) return s;
    for (const Eigen::Vector2d& c : contacts)
        if (!c.allFinite()) return s;

    s.supportPolygon = convexHull(std::move(contacts));
    s.projectedCentre = {s.centreOfMass[a], s.centreOfMass[b]};
    s.distanceOutside = distanceToConvexPolygon(s.supportPolygon, s.projectedCentre);
    s.valid = std::isfinite(s.distanceOutside);
    return s;
}

sdk::ParameterSchema StabilityTerm::parameters() const {
    using Type = sdk::ParameterSpec::Type;
    return {
        {"contact-tolerance", "Contact tolerance",
         "Vertices this close to the lowest one (as a fraction of the scene diagonal) touch the ground.", Type::Real,
         0.01, 0.0, 0.2, {}},
        {"up-axis", "Up axis", "The axis along which the object stands (the host's shapes are upright along +y).",
         Type::Choice, 1, 0, 2, {"x", "y", "z"}},
    };
}

double StabilityTerm::evaluate(sdk::EvaluationContext& context, const sdk::ParameterValues& params) {
    const int upAxis = std::clamp(static_cast<int>(std::lround(params.get("up-axis", 1))), 0, 2);
    double diagonal = context.sceneDiagonal();
    if (!(diagonal > 0) || !std::isfinite(diagonal)) diagonal = 1;
    const StabilityAnalysis s = analyseStability(context, upAxis, params.get("contact-tolerance", 0.01) * diagonal);
    if (!s.valid) {
        // No geometry at all is nothing to topple; non-finite geometry is invalid.
        return context.baseDeformed().vertices.empty() && context.animalDeformed().vertices.empty()
                   ? 0.0
                   : std::numeric_limits<double>::infinity();
    }
    return s.distanceOutside / diagonal;
}

}  // namespace zm::example
