// Tests of the VDR engine: exact closest points, the BVH (against brute force, after
// refits), signed distance and inside tests (closed, nearly closed, overlapping parts,
// a real chair), and the zone function of Eq. (1) on a hand-labelled unit cube.
#include "TestData.h"
#include "VdrTestMeshes.h"

#include "core/Error.h"
#include "geometry/MeshTopology.h"
#include "io/MeshIO.h"
#include "shape/ShapeIO.h"
#include "vdr/MeshQuery.h"
#include "vdr/PointList.h"
#include "vdr/RayVote.h"
#include "vdr/SignedDistanceField.h"
#include "vdr/TriangleClosestPoint.h"
#include "vdr/ReplacedSegments.h"
#include "vdr/ZoneField.h"

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <map>
#include <limits>
#include <random>

using zm::Vec3;
using zm::VdrLabel;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Labels of the cube exercising the four cases of Eq. (1):
//   y = 0 (faces 0-1) Infinite Free       y = 1 (2-3) Infinite Restricted
//   x = 0 (faces 4-5) Finite Restricted   x = 1 (6-7) Finite Free, beta = 0.5
//   z = 0, z = 1 (8-11) Infinite Free
std::vector<VdrLabel> cubeLabels() {
    const VdrLabel infFree{VdrLabel::Zone::Free, kInf};
    const VdrLabel infRestricted{VdrLabel::Zone::Restricted, kInf};
    const VdrLabel finFree{VdrLabel::Zone::Free, 0.5};
    const VdrLabel finRestricted{VdrLabel::Zone::Restricted, 0.5};
    return {infFree, infFree, infRestricted, infRestricted, finRestricted, finRestricted,
            finFree, finFree, infFree, infFree, infFree, infFree};
}

// Analytic signed distance to the box [lo, hi].
double boxSignedDistance(const Vec3& p, const Vec3& lo, const Vec3& hi) {
    const Vec3 c = 0.5 * (lo + hi), h = 0.5 * (hi - lo);
    const Vec3 q = (p - c).cwiseAbs() - h;
    return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

std::vector<Vec3> randomPoints(int n, const Vec3& lo, const Vec3& hi, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<Vec3> pts;
    for (int i = 0; i < n; ++i) pts.emplace_back(lo + (hi - lo).cwiseProduct(Vec3(u(rng), u(rng), u(rng))));
    return pts;
}

zm::ClosestPoint bruteForceClosest(const zm::TriangleMesh& m, const Vec3& p) {
    zm::ClosestPoint best;
    for (int f = 0; f < m.faceCount(); ++f) {
        const auto& t = m.faces[static_cast<std::size_t>(f)];
        const auto tp = zm::closestPointOnTriangle(p, m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]);
        const double d2 = (tp.point - p).squaredNorm();
        if (d2 < best.distanceSquared) best.face = f, best.point = tp.point, best.distanceSquared = d2;
    }
    return best;
}

std::vector<Vec3> scaled(const std::vector<Vec3>& v, double s) {
    std::vector<Vec3> out;
    for (const Vec3& p : v) out.push_back(s * p);
    return out;
}

}  // namespace

class TestVdr : public QObject {
    Q_OBJECT

private slots:
    // ---- closest point on one triangle
    void triangleRegions() {
        const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
        struct Case {
            Vec3 p, closest;
            zm::TriangleFeature feature;
        };
        const Case cases[] = {
            {{0.2, 0.2, 1}, {0.2, 0.2, 0}, zm::TriangleFeature::Interior},
            {{-1, -1, 0.5}, a, zm::TriangleFeature::Vertex0},
            {{2, -0.5, 0}, b, zm::TriangleFeature::Vertex1},
            {{-0.5, 3, -1}, c, zm::TriangleFeature::Vertex2},
            {{0.5, -1, 0}, {0.5, 0, 0}, zm::TriangleFeature::Edge01},
            {{1, 1, 0}, {0.5, 0.5, 0}, zm::TriangleFeature::Edge12},
            {{-2, 0.25, 0.3}, {0, 0.25, 0}, zm::TriangleFeature::Edge20},
        };
        for (const Case& k : cases) {
            const auto r = zm::closestPointOnTriangle(k.p, a, b, c);
            QVERIFY2((r.point - k.closest).norm() < 1e-15, qPrintable(QString::number(r.point.x())));
            QCOMPARE(static_cast<int>(r.feature), static_cast<int>(k.feature));
            const Vec3 fromBary = r.barycentric[0] * a + r.barycentric[1] * b + r.barycentric[2] * c;
            QVERIFY((fromBary - r.point).norm() < 1e-15);
        }
    }

    void degenerateTriangle() {
        // Collinear corners: closest point of the segments, always finite.
        const auto r = zm::closestPointOnTriangle(Vec3(0.5, 1, 0), Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0));
        QVERIFY(r.point.allFinite());
        QVERIFY((r.point - Vec3(0.5, 0, 0)).norm() < 1e-15);
        const auto s = zm::closestPointOnTriangle(Vec3(1, 1, 1), Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(0, 0, 0));
        QVERIFY(s.point.isZero());
    }

    // ---- the BVH
    void closestPointMatchesBruteForce() {
        const zm::TriangleMesh sphere = zmtest::uvSphere(24, 13);
        zm::MeshQuery q(sphere);
        for (const Vec3& p : randomPoints(500, Vec3(-2, -2, -2), Vec3(2, 2, 2), 7)) {
            const auto fast = q.closestPoint(p);
            const auto slow = bruteForceClosest(sphere, p);
            QVERIFY(std::abs(fast.distanceSquared - slow.distanceSquared) <= 1e-12 * slow.distanceSquared + 1e-300);
        }
    }

    void refitFollowsVertices() {
        zm::TriangleMesh sphere = zmtest::uvSphere(20, 11);
        zm::MeshQuery q(sphere);
        // Per-half scale + translation, as the base segments deform.
        for (int step = 1; step <= 3; ++step) {
            for (Vec3& v : sphere.vertices)
                v = v.y() > 0 ? Vec3(1.3 * v.x(), 0.8 * v.y() + 0.1 * step, v.z())
                              : Vec3(v.x(), 1.1 * v.y(), 0.7 * v.z() - 0.2);
            q.updateVertices(sphere.vertices);
            for (const Vec3& p : randomPoints(200, Vec3(-3, -3, -3), Vec3(3, 3, 3), 11u + step)) {
                const auto fast = q.closestPoint(p);
                const auto slow = bruteForceClosest(sphere, p);
                QVERIFY(std::abs(fast.distanceSquared - slow.distanceSquared) <= 1e-12 * slow.distanceSquared + 1e-300);
            }
        }
        QVERIFY_THROWS_EXCEPTION(zm::UsageError, q.updateVertices({Vec3::Zero()}));
    }

    void hintDoesNotChangeResult() {
        const zm::TriangleMesh sphere = zmtest::uvSphere(16, 9);
        zm::MeshQuery q(sphere);
        for (const Vec3& p : randomPoints(100, Vec3(-2, -2, -2), Vec3(2, 2, 2), 3)) {
            const auto a = q.closestPoint(p);
            const auto b = q.closestPoint(p, (a.face * 7 + 5) % sphere.faceCount());
            QCOMPARE(a.face, b.face);
            QCOMPARE(a.distanceSquared, b.distanceSquared);
        }
    }

    void rays() {
        zm::MeshQuery q(zmtest::vdrUnitCube());
        const auto hit = q.firstHit(Vec3(0.3, 0.6, -1), Vec3(0, 0, 1));
        QVERIFY(hit);
        QVERIFY(hit->face == 8 || hit->face == 9);
        QCOMPARE(hit->t, 1.0);
        QVERIFY(!q.firstHit(Vec3(0.3, 0.6, -1), Vec3(0, 0, -1)));
        QVERIFY(!q.firstHit(Vec3(0.3, 0.6, -1), Vec3(0, 0, 1), 0.5));
        // Through the shared diagonal of two triangles: one crossing each way, not two.
        std::vector<zm::RayCrossing> c;
        q.crossings(Vec3(0.5, 0.5, -1), Vec3(0, 0, 1), c);
        QCOMPARE(int(c.size()), 2);
        QCOMPARE(c[0].sign, -1);
        QCOMPARE(c[1].sign, 1);
        QCOMPARE(q.windingAlongRay(Vec3(0.5, 0.5, 0.5), Vec3(0.3, 0.2, 1)), 1);
        QCOMPARE(q.windingAlongRay(Vec3(0.5, 0.5, 1.5), Vec3(0.3, 0.2, -1)), 0);
        // Batched == single.
        const std::vector<Vec3> origins{{0.2, 0.2, -1}, {0.7, -1, 0.4}, {5, 5, 5}};
        const std::vector<Vec3> dirs{{0, 0, 1}, {0, 1, 0}, {1, 0, 0}};
        std::vector<std::optional<zm::RayHit>> hits;
        q.firstHits(origins, dirs, hits);
        for (std::size_t i = 0; i < origins.size(); ++i) {
            const auto one = q.firstHit(origins[i], dirs[i]);
            QCOMPARE(bool(one), bool(hits[i]));
            if (one) QCOMPARE(one->face, hits[i]->face);
        }
    }

    void rejectsBadMeshes() {
        QVERIFY_THROWS_EXCEPTION(zm::UsageError, zm::MeshQuery(zm::TriangleMesh{}));
        zm::TriangleMesh bad = zmtest::vdrUnitCube();
        bad.faces[3][1] = 99;
        QVERIFY_THROWS_EXCEPTION(zm::UsageError, zm::MeshQuery{bad});
        zm::TriangleMesh nan = zmtest::vdrUnitCube();
        nan.vertices[2].x() = std::nan("");
        QVERIFY_THROWS_EXCEPTION(zm::UsageError, zm::MeshQuery{nan});
        // Non-finite queries are refused, also from the batched (parallel) calls.
        zm::MeshQuery q(zmtest::vdrUnitCube());
        const Vec3 nanPoint(std::nan(""), 0, 0);
        QVERIFY_THROWS_EXCEPTION(zm::UsageError, q.closestPoint(nanPoint));
        QVERIFY_THROWS_EXCEPTION(zm::UsageError, q.firstHit(Vec3::Zero(), Vec3::Zero()));
        std::vector<Vec3> pts(500, Vec3(0.5, 0.5, 0.5));
        pts[321] = nanPoint;
        std::vector<zm::ClosestPoint> out;
        QVERIFY_THROWS_EXCEPTION(zm::UsageError, q.closestPoints(pts, out));
        std::vector<Vec3> moved = zmtest::vdrUnitCube().vertices;
        moved[4].y() = std::numeric_limits<double>::infinity();
        QVERIFY_THROWS_EXCEPTION(zm::UsageError, q.updateVertices(moved));
    }

    void voteDirectionsAreGeneric() {
        for (int n = 1; n <= 15; n += 2) {
            const auto dirs = zm::voteDirections(n);
            QCOMPARE(int(dirs.size()), n);
            for (const Vec3& d : dirs) {
                QVERIFY(std::abs(d.norm() - 1) < 1e-12);
                QVERIFY(d.cwiseAbs().minCoeff() > 0.02);  // none in a coordinate plane
            }
        }
        QVERIFY_THROWS_EXCEPTION(zm::UsageError, zm::voteDirections(4));
    }

    // ---- signed distance and the inside test
    void cubeSignedDistanceIsAnalytic() {
        const zm::SignedDistanceField f(zmtest::vdrUnitCube());
        QCOMPARE(f.method(), zm::InsideMethod::PseudoNormal);
        for (const Vec3& p : randomPoints(3000, Vec3(-1, -1, -1), Vec3(2, 2, 2), 1)) {
            const double expected = boxSignedDistance(p, Vec3(0, 0, 0), Vec3(1, 1, 1));
            QVERIFY2(std::abs(f.signedDistance(p) - expected) < 1e-12,
                     qPrintable(QString("%1 %2 %3").arg(p.x()).arg(p.y()).arg(p.z())));
        }
        // Points on axis-aligned lines through corners and edges: the worst case for
        // single-ray parity tests, no problem for pseudo-normals.
        QCOMPARE(f.signedDistance(Vec3(0.5, 0.5, 0.5)), -0.5);
        QCOMPARE(f.signedDistance(Vec3(2, 2, 2)), std::sqrt(3.0));
        QCOMPARE(f.signedDistance(Vec3(2, 2, 0.5)), std::sqrt(2.0));
        QCOMPARE(f.signedDistance(Vec3(0.5, 0.5, 1.0)), 0.0);
    }

    void rayVoteAgreesOnClosedMesh() {
        zm::SignedDistanceOptions o;
        o.method = zm::InsideMethod::RayVote;
        const zm::SignedDistanceField vote(zmtest::vdrUnitCube(), o);
        const zm::SignedDistanceField pn(zmtest::vdrUnitCube());
        for (const Vec3& p : randomPoints(2000, Vec3(-0.5, -0.5, -0.5), Vec3(1.5, 1.5, 1.5), 5)) {
            QCOMPARE(vote.inside(p), pn.inside(p));
            QCOMPARE(vote.signedDistance(p), pn.signedDistance(p));
        }
        // Exactly on the grid lines through edges and corners.
        for (double x : {0.0, 0.5, 1.0})
            for (double y : {-0.5, 0.5, 1.5}) {
                const Vec3 p(x, y, 0.5);
                QCOMPARE(vote.inside(p), pn.inside(p));
            }
    }

    void nearlyClosedCube() {
        zm::TriangleMesh holed = zmtest::vdrUnitCube();
        holed.faces.erase(holed.faces.begin() + 11);  // half of the z = 1 side
        const zm::SignedDistanceField f(holed);
        QCOMPARE(f.method(), zm::InsideMethod::RayVote);
        QVERIFY(!f.topology().closed());
        int checked = 0;
        for (double x = 0.2; x <= 0.81; x += 0.15)
            for (double y = 0.2; y <= 0.81; y += 0.15)
                for (double z = 0.2; z <= 0.81; z += 0.15) {
                    QVERIFY2(f.inside(Vec3(x, y, z)), qPrintable(QString("%1 %2 %3").arg(x).arg(y).arg(z)));
                    ++checked;
                }
        QCOMPARE(checked, 125);
        for (const Vec3& p : {Vec3(0.5, 0.5, -0.5), Vec3(2, 2, 2), Vec3(-1, 0.5, 0.5), Vec3(0.5, 1.7, 0.5),
                              Vec3(0.3, 0.6, 1.5)})
            QVERIFY(!f.inside(p));
    }

    void inconsistentOrientation() {
        zm::TriangleMesh m = zmtest::vdrUnitCube();
        std::swap(m.faces[6][1], m.faces[6][2]);  // one triangle of x = 1 faces inward
        const zm::SignedDistanceField f(m);
        QCOMPARE(f.method(), zm::InsideMethod::RayVote);
        QCOMPARE(f.voteRule(), zm::VoteRule::Parity);
        for (const Vec3& p : randomPoints(500, Vec3(-1, -1, -1), Vec3(2, 2, 2), 8)) {
            const double expected = boxSignedDistance(p, Vec3(0, 0, 0), Vec3(1, 1, 1));
            if (std::abs(expected) > 1e-9) QCOMPARE(f.inside(p), expected < 0);
        }
    }

    void overlappingPartsAreAUnion() {
        // Two closed boxes that overlap: each is watertight, the union is what counts.
        zm::TriangleMesh m = zmtest::subdividedBox(Vec3(0, 0, 0), Vec3(2, 1, 1), 2);
        m.append(zmtest::subdividedBox(Vec3(1.5, -0.5, 0.25), Vec3(1.9, 1.5, 0.75), 2));
        const zm::SignedDistanceField f(m);
        QCOMPARE(f.method(), zm::InsideMethod::PseudoNormal);
        QCOMPARE(f.topology().components, 2);
        // Inside the big box, closest to the small box's faces inside it.
        QVERIFY(f.inside(Vec3(1.45, 0.5, 0.5)));
        QVERIFY(f.inside(Vec3(1.7, 0.9, 0.3)));
        QVERIFY(f.inside(Vec3(1.7, 1.3, 0.5)));   // only in the small box
        QVERIFY(!f.inside(Vec3(1.7, 1.3, 0.9)));  // above the big box, beside the small one
        QVERIFY(!f.inside(Vec3(2.2, 0.5, 0.5)));
    }

    void gradientIsUnitAndPointsAway() {
        const zm::TriangleMesh sphere = zmtest::uvSphere(24, 13);
        const zm::SignedDistanceField f(sphere);
        for (const Vec3& p : randomPoints(400, Vec3(-2, -2, -2), Vec3(2, 2, 2), 9)) {
            const auto s = f.sample(p);
            QVERIFY(std::abs(s.gradient.norm() - 1) < 1e-12);
            QVERIFY(s.gradient.dot(p - s.closest) > 0);
            // Moving along the gradient increases the unsigned distance.
            const double eps = 1e-6;
            QVERIFY(f.sample(p + eps * s.gradient).distance > s.distance);
            if (p.norm() < 0.9) QVERIFY(s.inside);   // the polygonal sphere lies within r = 1
            if (p.norm() > 1.0) QVERIFY(!s.inside);  // and contains r = 0.9
        }
        // On the surface: the face normal.
        const zm::SignedDistanceField cube(zmtest::vdrUnitCube());
        const auto on = cube.sample(Vec3(0.3, 1.0, 0.6));
        QVERIFY(on.onSurface && on.inside);
        QCOMPARE(on.distance, 0.0);
        QVERIFY((on.gradient - Vec3(0, 1, 0)).norm() < 1e-15);
    }

    // ---- the zone function, Eq. (1)
    void zoneFunctionCases() {
        const VdrLabel finFree{VdrLabel::Zone::Free, 0.5}, finRes{VdrLabel::Zone::Restricted, 0.5};
        const VdrLabel infFree{VdrLabel::Zone::Free, kInf}, infRes{VdrLabel::Zone::Restricted, kInf};
        for (const VdrLabel& l : {finFree, finRes, infFree, infRes}) {
            QCOMPARE(zm::zoneOf(-1, l), 1);
            QCOMPARE(zm::zoneOf(0, l), 1);
        }
        QCOMPARE(zm::zoneOf(0.2, finFree), 1);
        QCOMPARE(zm::zoneOf(0.5, finFree), -1);  // gamma >= beta
        QCOMPARE(zm::zoneOf(0.2, finRes), -1);
        QCOMPARE(zm::zoneOf(0.5, finRes), 1);
        QCOMPARE(zm::zoneOf(1e300, infFree), 1);
        QCOMPARE(zm::zoneOf(1e-300, infRes), -1);
        QCOMPARE(zm::zoneOf(1e300, infRes), -1);
    }

    void cubeZones() {
        const zm::ZoneField z(zmtest::vdrUnitCube(), cubeLabels());
        struct Case {
            Vec3 p;
            int zone;
            int face;  // expected closest face, -1 = don't check
        };
        const Case cases[] = {
            // inside: free whatever the closest label (centre: all sides tie -> face 0)
            {{0.5, 0.5, 0.5}, 1, 0},
            {{0.5, 0.9, 0.3}, 1, -1},    // closest to the Infinite Restricted top
            {{0.05, 0.5, 0.5}, 1, -1},   // closest to the Finite Restricted side
            // exactly on a face: gamma = 0 -> free
            {{0.3, 1.0, 0.6}, 1, -1},
            {{0.0, 0.4, 0.7}, 1, -1},
            // Infinite Free (y = 0)
            {{0.3, -0.2, 0.6}, 1, -1},
            {{0.3, -100, 0.6}, 1, -1},
            // Infinite Restricted (y = 1)
            {{0.3, 1.2, 0.6}, -1, -1},
            {{0.3, 100, 0.6}, -1, -1},
            {{0.3, 1.0 + 1e-6, 0.6}, -1, -1},
            // Finite Free (x = 1, beta = 0.5)
            {{1.2, 0.5, 0.4}, 1, -1},
            {{1.5, 0.5, 0.4}, -1, -1},  // gamma = beta exactly: -alpha
            {{1.7, 0.5, 0.4}, -1, -1},
            {{100, 0.5, 0.4}, -1, -1},
            // Finite Restricted (x = 0, beta = 0.5)
            {{-0.2, 0.5, 0.4}, -1, -1},
            {{-0.5, 0.5, 0.4}, 1, -1},  // gamma = beta exactly
            {{-0.7, 0.5, 0.4}, 1, -1},
            {{-100, 0.5, 0.4}, 1, -1},
            // Edge between top (face 3, Infinite Restricted) and x = 1 (face 6, Finite
            // Free): equidistant, the lower index wins -> restricted although
            // gamma = 0.42 < 0.5 would be free for face 6.
            {{1.3, 1.3, 0.4}, -1, 3},
            // Corner (1,1,1): faces 2, 3, 6, 7, 10, 11 tie -> face 2 (top).
            {{1.2, 1.2, 1.2}, -1, 2},
            // Corner (0,0,0) from outside: faces 0, 1, 4, 5, 8, 9 tie -> face 0 (free).
            {{-0.1, -0.1, -0.1}, 1, 0},
            // Inside, equidistant to top and x = 1: still free, lowest face.
            {{0.95, 0.95, 0.4}, 1, 3},
        };
        for (const Case& c : cases) {
            const auto s = z.query(c.p);
            const QString where = QString("(%1, %2, %3)").arg(c.p.x()).arg(c.p.y()).arg(c.p.z());
            QVERIFY2(s.zone == c.zone, qPrintable(where + " zone " + QString::number(s.zone)));
            QVERIFY2(c.face < 0 || s.distance.face == c.face,
                     qPrintable(where + " face " + QString::number(s.distance.face)));
            QCOMPARE(z.zone(c.p), c.zone);
        }
    }

    // Outside a convex edge between differently labelled faces, the face p lies most in
    // front of gives the label (ZoneField.h), not the lowest face index.
    void labelBorderEdgeTakesTheFaceInFront() {
        const zm::ZoneField z(zmtest::vdrUnitCube(), cubeLabels());
        // Edge between the top (y = 1, Infinite Restricted) and x = 1 (Finite Free, 0.5).
        // Beside the edge: in front of x = 1, gamma = |(0.4, 0.1)| = 0.41 < 0.5 -> free
        // (the lowest index, the top, said restricted).
        QCOMPARE(z.zone({1.4, 1.1, 0.4}), 1);
        // Above the edge: in front of the top -> restricted.
        QCOMPARE(z.zone({1.1, 1.4, 0.4}), -1);
        // Beside the edge but beyond beta: x = 1's Finite Free gives -alpha = restricted.
        QCOMPARE(z.zone({1.6, 1.1, 0.4}), -1);
        // Corner (0, 0, 0) seen mostly from x < 0: the Finite Restricted x = 0 face decides
        // (gamma = 0.47 < 0.5 -> restricted); the lowest index (y = 0, free) said free.
        QCOMPARE(z.zone({-0.45, -0.1, -0.1}), -1);
    }

    // The zones do not depend on how the surface is triangulated or numbered: a decimated
    // proxy of a base must see the zones the full mesh has (measured on table + bird: the
    // energy saw a head above the table top as free, the full-resolution merge cut it away).
    void zonesDoNotDependOnTheTriangulation() {
        const zm::TriangleMesh cube = zmtest::vdrUnitCube();
        const std::vector<VdrLabel> labels = cubeLabels();
        // Every triangle split in four at its edge midpoints, the faces numbered backwards.
        zm::TriangleMesh fine;
        fine.vertices = cube.vertices;
        std::map<std::pair<int, int>, int> midpoint;
        auto mid = [&](int a, int b) {
            const auto key = std::minmax(a, b);
            auto [it, added] = midpoint.try_emplace({key.first, key.second}, static_cast<int>(fine.vertices.size()));
            if (added) fine.vertices.push_back(0.5 * (cube.vertices[a] + cube.vertices[b]));
            return it->second;
        };
        std::vector<VdrLabel> fineLabels;
        for (std::size_t f = 0; f < cube.faces.size(); ++f) {
            const zm::Tri& t = cube.faces[f];
            const int ab = mid(t[0], t[1]), bc = mid(t[1], t[2]), ca = mid(t[2], t[0]);
            for (const zm::Tri& child : {zm::Tri{t[0], ab, ca}, zm::Tri{ab, t[1], bc}, zm::Tri{ca, bc, t[2]}, zm::Tri{ab, bc, ca}}) {
                fine.faces.push_back(child);
                fineLabels.push_back(labels[f]);
            }
        }
        std::reverse(fine.faces.begin(), fine.faces.end());
        std::reverse(fineLabels.begin(), fineLabels.end());
        const zm::ZoneField coarseField(cube, labels), fineField(fine, fineLabels);
        int differ = 0, nearBorder = 0;
        for (const Vec3& p : randomPoints(4000, Vec3(-0.8, -0.8, -0.8), Vec3(1.8, 1.8, 1.8), 7)) {
            const int a = coarseField.zone(p), b = fineField.zone(p);
            differ += a != b;
            nearBorder += coarseField.query(p).distance.feature != zm::TriangleFeature::Interior;
        }
        QVERIFY2(nearBorder > 1000, qPrintable(QString::number(nearBorder)));  // the test does reach the edges
        QVERIFY2(differ == 0, qPrintable(QString("%1 of 4000 points change zone with the triangulation").arg(differ)));
    }

    // Issue 14: a Finite Free part that the paired animal segment really lies along is
    // replaced by it and loses its finite shell; claimed-but-unrealised pairs and
    // restricted parts relax nothing.
    void replacedSegmentsRelaxOnlyRealisedFiniteFreeParts() {
        // Issue 14: a Finite Free part that the paired animal segment lies along *and*
        // covers is replaced by it and loses its finite shell; a claimed-but-unrealised
        // pair, a segment that touches only a corner of the part, and restricted parts
        // relax nothing.
        const zm::TriangleMesh cube = zmtest::vdrUnitCube();
        const zm::ZoneField z(cube, cubeLabels());
        // Segments: 7 = the Finite Free side x = 1 (faces 6-7), 3 = the Infinite
        // Restricted top (faces 2-3), 0 = everything else.
        std::vector<int> faceSegments(12, 0);
        faceSegments[6] = faceSegments[7] = 7;
        faceSegments[2] = faceSegments[3] = 3;
        struct Animal {
            std::vector<Vec3> points;
            std::vector<int> segments;
            zm::ZoneQueryResult zones;
        };
        auto animal = [&](std::vector<Vec3> points) {
            Animal a{std::move(points), {}, {}};
            a.segments.assign(a.points.size(), 10);
            z.evaluate(a.points, a.zones);
            return a;
        };
        auto replaced = [&](const Animal& a, const std::vector<std::pair<int, int>>& pairs) {
            return zm::replacedBaseSegments({a.points, a.segments, a.zones, cube.vertices, cube.faces, faceSegments, z.labels()},
                                            pairs);
        };
        // Animal segment 10 along the side x = 1: points 0.2 off it, near the centroids of its
        // two faces (1, 2/3, 1/3) and (1, 1/3, 2/3) (within beta = 0.5: they cover the side),
        // and one 0.7 off (beyond the shell).
        Animal along = animal({{1.2, 0.6, 0.35}, {1.2, 0.35, 0.6}, {1.2, 0.5, 0.5}, {1.7, 0.5, 0.5}});
        QCOMPARE(int(along.zones.zone[3]), -1);  // beyond the shell: restricted by Eq. (1)
        const std::vector<std::pair<int, int>> legPair{{10, 7}};
        const std::vector<int> r = replaced(along, legPair);
        QCOMPARE(r, std::vector<int>{7});
        const auto relaxed = zm::labelsWithReplacedSegments(z.labels(), faceSegments, r);
        QVERIFY(relaxed[6].infinite() && relaxed[6].zone == VdrLabel::Zone::Free);
        QCOMPARE(relaxed[2], z.labels()[2]);  // other faces unchanged
        zm::rezone(along.zones, relaxed);
        for (std::size_t v = 0; v < along.points.size(); ++v) QCOMPARE(int(along.zones.zone[v]), 1);
        // Unrealised: most points beyond the shell.
        QVERIFY(replaced(animal({{1.2, 0.5, 0.5}, {1.7, 0.5, 0.5}, {1.8, 0.4, 0.5}, {1.9, 0.6, 0.5}}), legPair).empty());
        // Along the part but at one corner only: it does not cover the part (an ear at the
        // top of a table leg).
        QVERIFY(replaced(animal({{1.1, 0.95, 0.95}, {1.15, 0.9, 0.95}, {1.1, 0.95, 0.9}}), legPair).empty());
        // Not paired, or paired with a restricted part: nothing is replaced.
        QVERIFY(replaced(along, {{11, 7}}).empty());
        QVERIFY(replaced(animal({{0.3, 1.1, 0.6}, {0.6, 1.1, 0.3}}), {{10, 3}}).empty());
    }

    void zonesFollowTheDeformation() {
        zm::ZoneField z(zmtest::vdrUnitCube(), cubeLabels());
        QCOMPARE(z.zone(Vec3(1.5, 0.5, 0.5)), -1);  // beyond the Finite Free beta
        QCOMPARE(z.zone(Vec3(0.5, 1.5, 0.5)), -1);  // above the restricted top
        z.updateVertices(scaled(zmtest::vdrUnitCube().vertices, 2.0));  // cube [0, 2]^3
        QCOMPARE(z.zone(Vec3(1.5, 0.5, 0.5)), 1);   // now inside
        QCOMPARE(z.zone(Vec3(0.5, 1.5, 0.5)), 1);   // inside
        QCOMPARE(z.zone(Vec3(2.3, 1.0, 0.8)), 1);   // within beta of x = 2
        QCOMPARE(z.zone(Vec3(2.6, 1.0, 0.8)), -1);  // beyond it (beta stays absolute)
        QCOMPARE(z.zone(Vec3(1.0, 2.2, 0.8)), -1);  // above the top
        QCOMPARE(z.zone(Vec3(-0.3, 1.0, 0.8)), -1); // within beta of x = 0 (restricted)
        QCOMPARE(z.zone(Vec3(-0.6, 1.0, 0.8)), 1);
        QCOMPARE(z.distanceField().signedDistance(Vec3(1, 1, 1)), -1.0);
    }

    void batchedEqualsSingle() {
        zm::ZoneField z(zmtest::vdrUnitCube(), cubeLabels());
        z.updateVertices(scaled(zmtest::vdrUnitCube().vertices, 1.5));
        std::vector<Vec3> pts = randomPoints(5000, Vec3(-1, -1, -1), Vec3(2.5, 2.5, 2.5), 21);
        pts.push_back(Vec3(1.5, 1.5, 1.5));  // a corner, exactly on the surface
        zm::ZoneQueryResult r;
        z.evaluate(pts, r);
        QCOMPARE(r.size(), pts.size());
        int restricted = 0;
        for (std::size_t i = 0; i < pts.size(); ++i) {
            const auto s = z.query(pts[i]);
            QCOMPARE(int(r.zone[i]), s.zone);
            QCOMPARE(r.inside[i] != 0, s.distance.inside);
            QCOMPARE(r.distance[i], s.distance.distance);
            QCOMPARE(r.face[i], s.distance.face);
            QCOMPARE(r.gradient[i], s.distance.gradient);
            restricted += r.zone[i] < 0;
        }
        QVERIFY(restricted > 100 && restricted < 4900);  // both zones are exercised
        // Reusing the faces as seeds changes nothing.
        zm::ZoneQueryResult again = r;
        z.evaluate(pts, again, true);
        QCOMPARE(again.face, r.face);
        QCOMPARE(again.zone, r.zone);
    }

    void labelsFromShape() {
        zm::Shape s;
        s.mesh = zmtest::vdrUnitCube();
        s.faceSegments = {0, 0, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0};
        s.annotations.segments[0] = {"body", {VdrLabel::Zone::Free, 0.25}, false};
        s.annotations.segments[1] = {"seat", {VdrLabel::Zone::Restricted, kInf}, false};
        s.annotations.faceOverrides[7] = {VdrLabel{VdrLabel::Zone::Restricted, 0.1}, std::nullopt};
        const zm::ZoneField z(s);
        QCOMPARE(z.zone(Vec3(0.5, 1.3, 0.5)), -1);   // seat: Infinite Restricted
        QCOMPARE(z.zone(Vec3(0.5, -0.2, 0.5)), 1);   // body: within 0.25
        QCOMPARE(z.zone(Vec3(0.5, -0.3, 0.5)), -1);  // body: beyond 0.25
        QCOMPARE(z.zone(Vec3(1.05, 0.2, 0.8)), -1);  // face 7 override: within 0.1 restricted
        QCOMPARE(z.zone(Vec3(1.2, 0.2, 0.8)), 1);
        QVERIFY_THROWS_EXCEPTION(zm::UsageError, zm::ZoneField(s.mesh, std::vector<VdrLabel>(3)));
    }

    // ---- point lists
    void pointLists() {
        const auto pts = zm::parsePointList("# header\n1 2 3\n\n  -0.5\t+2e-1 4 # note\r\n7 8 9", "pts.txt");
        QCOMPARE(int(pts.size()), 3);
        QCOMPARE(pts[1], Vec3(-0.5, 0.2, 4));
        QCOMPARE(pts[2], Vec3(7, 8, 9));
        QVERIFY(zm::parsePointList("", "empty").empty());
        auto message = [](const std::string& text) {
            try {
                zm::parsePointList(text, "pts.txt");
            } catch (const zm::InputError& e) {
                return std::string(e.what());
            }
            return std::string("no error");
        };
        QCOMPARE(message("1 2 3\n1 2\n"), std::string("pts.txt: line 2: expected three numbers 'x y z', found 2 fields"));
        QCOMPARE(message("1 2 3\n\n1 x 3\n"), std::string("pts.txt: line 3: not a number: 'x'"));
        QCOMPARE(message("1 nan 3\n"), std::string("pts.txt: line 1: coordinate is not finite: 'nan'"));
        QVERIFY_THROWS_EXCEPTION(zm::IoError, zm::readPointList("/nonexistent/points.txt"));
    }

    // ---- a real chair from the segmentation benchmark
    void benchmarkChair() {
        ZM_REQUIRE_SHARED_DATA();
        const zm::LoadedShape loaded = zm::loadShape(zmtest::sharedPath("benchmark/101.off"));
        const zm::TriangleMesh& m = loaded.shape.mesh;
        const zm::SignedDistanceField f(m);
        qInfo("101.off: %d faces, %s, inside test %s", m.faceCount(),
              f.topology().watertight() ? "watertight" : "not watertight",
              f.method() == zm::InsideMethod::PseudoNormal ? "pseudo-normals" : "ray vote");
        const double diag = m.bounds().diagonal().norm();

        std::mt19937 rng(101);
        std::uniform_real_distribution<double> u(0, 1);
        std::vector<Vec3> inward, outward;
        const double inOffset = 1e-3 * diag, outOffset = 1e-2 * diag;
        for (int i = 0; i < 2000; ++i) {
            const int face = static_cast<int>(u(rng) * m.faceCount()) % m.faceCount();
            double a = u(rng), b = u(rng);
            if (a + b > 1) a = 1 - a, b = 1 - b;
            const auto& t = m.faces[static_cast<std::size_t>(face)];
            const Vec3 p = (1 - a - b) * m.vertices[t[0]] + a * m.vertices[t[1]] + b * m.vertices[t[2]];
            const Vec3 n = m.faceNormal(face);
            // Keep an offset point only when no other surface is nearer than the offset:
            // then the segment to it crosses nothing and its side is certain.
            const Vec3 pin = p - inOffset * n, pout = p + outOffset * n;
            if (f.sample(pin).distance >= 0.999 * inOffset) inward.push_back(pin);
            if (f.sample(pout).distance >= 0.999 * outOffset) outward.push_back(pout);
        }
        QVERIFY2(inward.size() > 1000 && outward.size() > 1000, "too few certain samples");
        std::vector<zm::DistanceSample> s;
        f.sample(inward, s);
        for (const auto& x : s) QVERIFY(x.inside);
        f.sample(outward, s);
        for (const auto& x : s) QVERIFY(!x.inside);

        Vec3 centroid = Vec3::Zero();
        for (const Vec3& p : inward) centroid += p / static_cast<double>(inward.size());
        qInfo("centroid of the inward cloud: signed distance %.4g (diagonal %.4g)", f.signedDistance(centroid), diag);

        // The two inside tests agree away from the surface.
        zm::SignedDistanceOptions o;
        o.method = zm::InsideMethod::RayVote;
        const zm::SignedDistanceField vote(m, o);
        int compared = 0;
        const auto box = m.bounds();
        for (const Vec3& p : randomPoints(3000, box.min(), box.max(), 42)) {
            const auto a = f.sample(p);
            if (a.distance < 1e-3 * diag) continue;
            QCOMPARE(vote.sample(p).inside, a.inside);
            ++compared;
        }
        QVERIFY(compared > 2000);
    }
};

QTEST_GUILESS_MAIN(TestVdr)
#include "test_vdr.moc"
