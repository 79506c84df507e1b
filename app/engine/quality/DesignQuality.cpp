// Design-quality figures (see the header for every definition).
#include "quality/DesignQuality.h"

#include "core/Error.h"
#include "geometry/ConvexHull2d.h"
#include "geometry/MeshTopology.h"
#include "vdr/MeshQuery.h"
#include "vdr/SignedDistanceField.h"
#include "vdr/ZoneField.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <set>

namespace zm {
namespace {

std::vector<Vec3> faceCentroids(const TriangleMesh& m) {
    std::vector<Vec3> c(m.faces.size());
    for (int f = 0; f < m.faceCount(); ++f) c[f] = m.faceCentroid(f);
    return c;
}

void check(bool ok, const std::string& what) {
    if (!ok) throw UsageError("", "design quality: " + what);
}

/// The points around v at which the zone must also be restricted for v to count as
/// intruding: v +- h along the distance gradient g (depth along gamma), along the three
/// axes and the eight cube diagonals (across the boundary between the zones of two
/// differently labelled faces, where the closest face changes).
std::vector<Vec3> ballSamples(const Vec3& v, const Vec3& g, double h) {
    std::vector<Vec3> s = {v + h * g, v - h * g};
    for (int a = 0; a < 3; ++a)
        for (double sign : {-1.0, 1.0}) s.push_back(v + sign * h * Vec3::Unit(a));
    for (int k = 0; k < 8; ++k)
        s.push_back(v + h / std::sqrt(3.0) * Vec3(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1));
    return s;
}

/// Solid centre of mass of a closed outward mesh: sum of signed tetrahedra (ref, a, b, c).
/// Falls back to the area-weighted surface centroid when the volume is not positive.
Vec3 centreOfMass(const TriangleMesh& m) {
    const Vec3 ref = m.bounds().center();  // a nearby reference keeps the sums well conditioned
    double volume = 0, area = 0;
    Vec3 moment = Vec3::Zero(), surface = Vec3::Zero();
    for (int f = 0; f < m.faceCount(); ++f) {
        const Tri& t = m.faces[f];
        const Vec3 a = m.vertices[t[0]] - ref, b = m.vertices[t[1]] - ref, c = m.vertices[t[2]] - ref;
        const double v = a.dot(b.cross(c)) / 6.0;
        volume += v;
        moment += v * (a + b + c) / 4.0;
        const double s = m.faceArea(f);
        area += s;
        surface += s * (a + b + c) / 3.0;
    }
    if (volume > 0) return ref + moment / volume;
    return area > 0 ? ref + surface / area : ref;
}

void measureStanding(const TriangleMesh& result, const UpAxis& up, double h, DesignQuality& q) {
    const Vec3 u = up.vector();
    const int a0 = (up.axis + 1) % 3, a1 = (up.axis + 2) % 3;
    double low = std::numeric_limits<double>::infinity(), high = -low;
    Eigen::AlignedBox2d footprint;
    for (const Vec3& p : result.vertices) {
        low = std::min(low, p.dot(u));
        high = std::max(high, p.dot(u));
        footprint.extend(Eigen::Vector2d(p[a0], p[a1]));
    }
    const double tolerance = std::max(h, 0.01 * (high - low));
    std::vector<Eigen::Vector2d> contact;
    for (const Vec3& p : result.vertices)
        if (p.dot(u) <= low + tolerance) contact.emplace_back(p[a0], p[a1]);
    q.supportPoints = static_cast<int>(contact.size());
    const std::vector<Eigen::Vector2d> hull = convexHull2d(std::move(contact));
    const Vec3 c = centreOfMass(result);
    q.standMargin = signedDistanceInsideConvex2d(hull, Eigen::Vector2d(c[a0], c[a1]));
    const double diagonal = footprint.diagonal().norm();
    q.standMarginRelative = diagonal > 0 ? q.standMargin / diagonal : 0.0;
    q.stands = std::isfinite(q.standMarginRelative) && q.standMarginRelative >= DesignQuality::kStandMargin;
}

/// Nearest-rank percentile (p in (0, 1]) of unsorted values; NaN when empty.
double percentile(std::vector<double> values, double p) {
    if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
    const std::size_t rank = static_cast<std::size_t>(std::ceil(p * static_cast<double>(values.size())));
    const std::size_t k = std::clamp<std::size_t>(rank, 1, values.size()) - 1;
    std::nth_element(values.begin(), values.begin() + static_cast<long>(k), values.end());
    return values[k];
}

double angleDegrees(const Vec3& a, const Vec3& b) {
    return std::acos(std::clamp(a.dot(b), -1.0, 1.0)) * 180.0 / std::numbers::pi;
}

}  // namespace

std::vector<std::uint8_t> faceSalience(const Shape& animal) {
    std::vector<std::uint8_t> s(animal.mesh.faces.size());
    for (int f = 0; f < animal.mesh.faceCount(); ++f) s[f] = animal.faceSalient(f) ? 1 : 0;
    return s;
}

QualityInputs qualityInputs(const MergeInputs& merged, const MergeStats& stats,
                            std::vector<std::vector<std::uint8_t>> animalSalient, const UpAxis& up) {
    QualityInputs in;
    in.base = merged.base;
    in.baseFaceSegments = merged.baseFaceSegments;
    in.baseFaceLabels = effectiveBaseLabels(merged);  // the labels the merge cut with
    in.removedBaseSegments = stats.removedBaseSegments;
    in.animals = merged.animals;
    in.animalSalient = std::move(animalSalient);
    in.up = up;
    in.voxelSize = stats.voxelSize;
    return in;
}

DesignQuality measureDesignQuality(const TriangleMesh& result, const QualityInputs& in) {
    const auto t0 = std::chrono::steady_clock::now();
    const double h = in.voxelSize;
    check(!result.empty(), "the result mesh has no faces");
    check(!in.base.empty(), "the deformed base has no faces");
    check(!in.animals.empty(), "no animal");
    check(h > 0 && std::isfinite(h), "the voxel size must be positive");
    check(in.baseFaceLabels.size() == in.base.faces.size(), "one VDR label per base face expected");
    check(in.baseFaceSegments.empty() || in.baseFaceSegments.size() == in.base.faces.size(),
          "one segment per base face expected");
    check(in.animalSalient.empty() || in.animalSalient.size() == in.animals.size(), "salience for every animal or none");
    for (std::size_t k = 0; k < in.animals.size(); ++k) {
        check(!in.animals[k].empty(), "animal " + std::to_string(k + 1) + " has no faces");
        if (!in.animalSalient.empty())
            check(in.animalSalient[k].empty() || in.animalSalient[k].size() == in.animals[k].faces.size(),
                  "one salience flag per face of animal " + std::to_string(k + 1) + " expected");
    }

    DesignQuality q;
    q.voxelSize = h;
    const MeshQuery resultQuery(result);
    const ZoneField zones(in.base, in.baseFaceLabels);
    const SignedDistanceField& baseField = zones.distanceField();
    std::vector<std::unique_ptr<SignedDistanceField>> animalFields;
    for (const TriangleMesh& a : in.animals) animalFields.push_back(std::make_unique<SignedDistanceField>(a));
    const std::set<int> removed(in.removedBaseSegments.begin(), in.removedBaseSegments.end());
    auto removedFace = [&](int f) {
        return f >= 0 && !in.baseFaceSegments.empty() && removed.count(in.baseFaceSegments[f]) > 0;
    };

    // animalKept / salientKept.
    double area = 0, kept = 0, salientArea = 0, salientKept = 0;
    std::vector<ClosestPoint> onResult;
    std::vector<DistanceSample> inBase;
    for (std::size_t k = 0; k < in.animals.size(); ++k) {
        const TriangleMesh& a = in.animals[k];
        const std::vector<Vec3> c = faceCentroids(a);
        resultQuery.closestPoints(c, onResult);
        baseField.sample(c, inBase);
        const std::vector<std::uint8_t>* salient = in.animalSalient.empty() ? nullptr : &in.animalSalient[k];
        for (int f = 0; f < a.faceCount(); ++f) {
            const double s = a.faceArea(f);
            const bool buried = inBase[f].inside && inBase[f].distance > h && !removedFace(inBase[f].face);
            const bool isKept = onResult[f].distance() <= h && !buried;
            area += s;
            kept += isKept ? s : 0;
            if (salient && !salient->empty() && (*salient)[f]) {
                salientArea += s;
                salientKept += isKept ? s : 0;
            }
        }
    }
    q.animalKept = area > 0 ? kept / area : 0;
    if (salientArea > 0) q.salientKept = salientKept / salientArea;

    // coincidence: free base faces touched or covered by an animal.
    {
        const std::vector<Vec3> c = faceCentroids(in.base);
        std::vector<char> touched(c.size(), 0);
        std::vector<DistanceSample> s;
        for (const auto& field : animalFields) {
            field->sample(c, s);
            for (std::size_t f = 0; f < c.size(); ++f)
                if (s[f].inside || s[f].distance <= h) touched[f] = 1;
        }
        double free = 0, covered = 0;
        for (int f = 0; f < in.base.faceCount(); ++f) {
            if (in.baseFaceLabels[f].alpha() < 0) continue;
            const double a = in.base.faceArea(f);
            free += a;
            covered += touched[f] ? a : 0;
        }
        q.coincidence = free > 0 ? covered / free : 0;
    }

    // intrusion: result vertices more than a voxel deep in a restricted zone — restricted
    // themselves and at every sample of the ball of radius h around them.
    {
        ZoneQueryResult at;
        zones.evaluate(result.vertices, at);
        std::vector<Vec3> samples;
        std::vector<int> owner;
        for (int v = 0; v < result.vertexCount(); ++v) {
            if (at.zone[v] >= 0) continue;
            for (const Vec3& p : ballSamples(result.vertices[v], at.gradient[v], h)) {
                samples.push_back(p);
                owner.push_back(v);
            }
        }
        ZoneQueryResult around;
        zones.evaluate(samples, around);
        std::vector<char> deep(result.vertices.size(), 0);
        for (std::size_t k = 0; k < samples.size(); ++k) deep[owner[k]] = 1;
        for (std::size_t k = 0; k < samples.size(); ++k)
            if (around.zone[k] >= 0) deep[owner[k]] = 0;
        const long long count = std::count(deep.begin(), deep.end(), 1);
        q.intrusion = result.vertexCount() > 0 ? static_cast<double>(count) / result.vertexCount() : 0;
    }

    measureStanding(result, in.up, h, q);

    const TopologyReport topology = analyzeTopology(result);
    q.pieces = topology.components;
    q.closed = topology.closed();
    q.manifold = topology.manifold();

    // Normal deviation away from the seam.
    {
        const std::vector<Vec3> c = faceCentroids(result);
        std::vector<DistanceSample> toBase;
        baseField.sample(c, toBase);
        std::vector<double> animalDistance(c.size(), std::numeric_limits<double>::infinity());
        std::vector<Vec3> animalNormal(c.size(), Vec3::Zero());
        std::vector<DistanceSample> s;
        for (std::size_t k = 0; k < animalFields.size(); ++k) {
            animalFields[k]->sample(c, s);
            for (std::size_t f = 0; f < c.size(); ++f)
                if (s[f].distance < animalDistance[f]) {
                    animalDistance[f] = s[f].distance;
                    animalNormal[f] = in.animals[k].faceNormal(s[f].face);
                }
        }
        std::vector<double> angles;
        long long fresh = 0;
        for (int f = 0; f < result.faceCount(); ++f) {
            const bool nearBase = toBase[f].distance <= 2 * h, nearAnimal = animalDistance[f] <= 2 * h;
            if (nearBase && nearAnimal) continue;  // the seam
            if (!nearBase && !nearAnimal) {
                ++fresh;
                continue;
            }
            if (result.faceArea(f) <= 0) continue;
            const Vec3 input = nearBase ? in.base.faceNormal(toBase[f].face) : animalNormal[f];
            angles.push_back(angleDegrees(result.faceNormal(f), input));
        }
        q.newSurfaceFraction = static_cast<double>(fresh) / result.faceCount();
        q.normalDeviationFaces = static_cast<int>(angles.size());
        q.normalDeviationP90Degrees = percentile(std::move(angles), 0.9);
    }
    q.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return q;
}

std::string qualitySummary(const DesignQuality& q) {
    auto fixed = [](double v, int digits) {
        if (std::isnan(v)) return std::string("n/a");
        char b[32];
        std::snprintf(b, sizeof b, "%.*f", digits, v);
        return std::string(b);
    };
    return "animal kept " + fixed(q.animalKept, 2) + ", salient kept " + fixed(q.salientKept, 2) + ", coincidence " +
           fixed(q.coincidence, 2) + ", intrusion " + fixed(100 * q.intrusion, 2) + " %, " +
           (q.stands ? "stands" : "tips over") + " (margin " + fixed(q.standMarginRelative, 3) + "), " +
           std::to_string(q.pieces) + (q.pieces == 1 ? " piece, " : " pieces, ") + (q.closed ? "closed, " : "open, ") +
           (q.manifold ? "manifold" : "non-manifold") + ", normal deviation p90 " + fixed(q.normalDeviationP90Degrees, 1) +
           " deg";
}

}  // namespace zm
