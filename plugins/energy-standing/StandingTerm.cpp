#include "StandingTerm.h"

#include <zoomorph/sdk/math/ConvexPolygon.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace zm::plugins {
namespace {

/// Volume and area of one mesh with their centroids.
struct Mass {
    double volume = 0, area = 0;
    Eigen::Vector3d volumeCentroid = Eigen::Vector3d::Zero(), areaCentroid = Eigen::Vector3d::Zero();
};

Mass massOf(const sdk::MeshView& mesh) {
    Mass m;
    if (mesh.vertices.size == 0) return m;
    Eigen::Vector3d o = Eigen::Vector3d::Zero();  // tetrahedra against the vertex mean: less cancellation
    for (const Eigen::Vector3d& p : mesh.vertices) o += p;
    o /= static_cast<double>(mesh.vertices.size);
    double volume = 0;
    Eigen::Vector3d vSum = Eigen::Vector3d::Zero(), aSum = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3i& f : mesh.faces) {
        if (f.minCoeff() < 0 || static_cast<std::size_t>(f.maxCoeff()) >= mesh.vertices.size) continue;
        const Eigen::Vector3d a = mesh.vertices[f[0]] - o, b = mesh.vertices[f[1]] - o, c = mesh.vertices[f[2]] - o;
        const double v = a.dot(b.cross(c)) / 6.0;
        volume += v;
        vSum += v * (a + b + c) / 4.0;
        const double t = 0.5 * (b - a).cross(c - a).norm();
        m.area += t;
        aSum += t * (a + b + c) / 3.0;
    }
    m.volume = std::abs(volume);
    m.volumeCentroid = volume != 0 ? Eigen::Vector3d(o + vSum / volume) : o;  // the sign cancels
    m.areaCentroid = m.area > 0 ? Eigen::Vector3d(o + aSum / m.area) : o;
    return m;
}

/// Uniform solids when both shapes enclose a volume; otherwise (an open or flat proxy)
/// both are weighted by their area, so that neither is counted as weightless.
Eigen::Vector3d centreOfMass(const Mass& b, const Mass& a) {
    if (b.volume > 0 && a.volume > 0)
        return (b.volume * b.volumeCentroid + a.volume * a.volumeCentroid) / (b.volume + a.volume);
    if (b.area + a.area > 0) return (b.area * b.areaCentroid + a.area * a.areaCentroid) / (b.area + a.area);
    return Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
}

}  // namespace

StandingAnalysis analyseStanding(sdk::EvaluationContext& context, double contactBand) {
    StandingAnalysis s;
    const sdk::MeshView base = context.baseDeformed(), animal = context.animalDeformed();
    const Eigen::Vector3d up = context.up();
    if (base.vertices.size + animal.vertices.size == 0 || !(up.norm() > 0)) return s;
    // Ground-plane axes: the two coordinate axes other than the (axis-aligned) up.
    int upAxis = 0;
    up.cwiseAbs().maxCoeff(&upAxis);
    const int a0 = (upAxis + 1) % 3, a1 = (upAxis + 2) % 3;
    const double sign = up[upAxis] > 0 ? 1.0 : -1.0;

    s.centreOfMass = centreOfMass(massOf(base), massOf(animal));

    // Animal geometry in a restricted zone is carved away by the merge (Section 7.3): it
    // holds nothing up, so the ground and the contacts come from the base and the free
    // animal vertices only (the footprint and the height from everything).
    const auto zones = context.animalVertexZones();
    auto canTouch = [&](bool isAnimal, std::size_t v) { return !isAnimal || v >= zones.size || zones[v] >= 0; };
    double lowest = std::numeric_limits<double>::infinity(), bottom = lowest, highest = -lowest;
    Eigen::AlignedBox2d footprint;
    auto scan = [&](const sdk::MeshView& m, bool isAnimal) {
        for (std::size_t v = 0; v < m.vertices.size; ++v) {
            const Eigen::Vector3d& p = m.vertices[v];
            const double h = sign * p[upAxis];
            bottom = std::min(bottom, h), highest = std::max(highest, h);
            if (canTouch(isAnimal, v)) lowest = std::min(lowest, h);
            footprint.extend(Eigen::Vector2d(p[a0], p[a1]));
        }
    };
    scan(base, false), scan(animal, true);
    const double band = contactBand * (highest - bottom);
    std::vector<Eigen::Vector2d> contacts;
    auto touch = [&](const sdk::MeshView& m, bool isAnimal) {
        for (std::size_t v = 0; v < m.vertices.size; ++v) {
            const Eigen::Vector3d& p = m.vertices[v];
            if (canTouch(isAnimal, v) && sign * p[upAxis] <= lowest + band) contacts.emplace_back(p[a0], p[a1]);
        }
    };
    touch(base, false), touch(animal, true);
    s.supportPolygon = sdk::math::convexHull(std::move(contacts));
    s.projectedCentre = Eigen::Vector2d(s.centreOfMass[a0], s.centreOfMass[a1]);
    s.footprintDiagonal = footprint.diagonal().norm();
    if (!(s.footprintDiagonal > 0) || !s.centreOfMass.allFinite()) return s;
    s.marginRelative = sdk::math::signedDistanceInside(s.supportPolygon, s.projectedCentre) / s.footprintDiagonal;
    s.valid = std::isfinite(s.marginRelative);
    return s;
}

sdk::ParameterSchema StandingTerm::parameters() const {
    using Type = sdk::ParameterSpec::Type;
    return {
        {"margin", "Margin",
         "How far inside its support polygon (a fraction of the footprint's diagonal) the centre of mass must be for "
         "the term to vanish.",
         Type::Real, 0.05, 1e-3, 0.5, {}},
        {"contact-band", "Contact band",
         "Vertices within this fraction of the object's height above its lowest point rest on the ground. Half "
         "the design-quality check's band (1 %): the merge can round a thin foot off by about a voxel.",
         Type::Real, 0.005, 1e-4, 0.2, {}},
    };
}

double StandingTerm::evaluate(sdk::EvaluationContext& context, const sdk::ParameterValues& params) {
    const StandingAnalysis s = analyseStanding(context, params.get("contact-band", 0.005));
    if (!s.valid) return std::numeric_limits<double>::infinity();
    const double m0 = params.get("margin", 0.05);
    return std::max(0.0, m0 - s.marginRelative) / m0;
}

}  // namespace zm::plugins
