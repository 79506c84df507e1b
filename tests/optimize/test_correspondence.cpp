// The correspondence search of Section 7.1 (optimize/CorrespondenceSearch.h) and its parts:
// segment alignment against a hand-made transform, bilateral symmetry of default-library
// shapes, the planted correspondence (an animal searched against a base that is the same
// shape), pruning, and re-selection under new weights from the cached per-term energies.
#include "energy/AnimalPlacement.h"
#include "library/DefaultLibrary.h"
#include "optimize/CorrespondenceSearch.h"
#include "optimize/DesignOptimizer.h"
#include "io/MeshIO.h"
#include "shape/Annotations.h"
#include "shape/SidecarFiles.h"
#include "TestData.h"

#include <QFile>
#include <QtTest>

#include <Eigen/Geometry>

#include <map>

#include "core/Error.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <set>

using namespace zm;

namespace {

int segmentByName(const Shape& s, const std::string& name) {
    for (const auto& [id, info] : s.annotations.segments)
        if (info.name == name) return id;
    return -1;
}

/// A node's E_df^a (after D_m); -1 when it has none (roots, unevaluated nodes).
double animalDeformation(const CorrespondenceNode& n) {
    for (const TermValue& t : n.terms)
        if (t.id == "animal-deformation") return t.value;
    return -1.0;
}

double medianOf(std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
}

/// The animal turned into a base shape: same mesh and segments, every segment free.
Shape asBase(Shape s) {
    s.annotations.role = ShapeRole::Base;
    s.annotations.lbs.reset();
    s.annotations.ffd.reset();
    s.name += "-as-base";
    return s;
}

/// Proxies of 1500 faces and history-independent deformations: small, reproducible problems.
ProblemOptions smallProxies() {
    ProblemOptions po;
    po.baseProxyFaces = po.animalProxyFaces = 1500;
    po.deformerParameters["warm-start"] = 0;
    return po;
}

}  // namespace

class TestCorrespondence : public QObject {
    Q_OBJECT
    PluginHost host_;

private slots:
    void initTestCase() { host_.loadFrom({ZM_PLUGIN_DIR}); }

    void alignmentRecoversAKnownScaleAndShift() {
        // A 3 × 1 × 1 grid of points mapped by s = 0.7, t = (1, −2, 0.5): ICP from the
        // bounding-box start must recover it to 1e-6.
        std::vector<Vec3> source, target;
        for (int i = 0; i <= 12; ++i)
            for (int j = 0; j <= 4; ++j)
                for (int k = 0; k <= 4; ++k) source.emplace_back(0.25 * i, 0.25 * j, 0.25 * k);
        for (const Vec3& p : source) target.push_back(0.7 * p + Vec3(1, -2, 0.5));
        AlignmentOptions o;
        o.maxAnisotropy = 1.0;
        const SegmentAlignment a = alignSegment(source, target, o);
        QVERIFY((a.map.scale - Vec3::Constant(0.7)).norm() < 1e-6);
        QVERIFY((a.map.shift - Vec3(1, -2, 0.5)).norm() < 1e-6);
        QVERIFY(a.rms < 1e-6);
        // Scale limits hold even when the data asks for more.
        o.maxScale = 0.5;
        QVERIFY(std::abs(alignSegment(source, target, o).map.scale.x() - 0.5) < 1e-12);
        QVERIFY_THROWS_EXCEPTION(InputError, alignSegment({}, target));
    }

    void aLimbIsLaidAlongAnElongatedBaseSegment() {
        // A "tentacle" lying along +x, attached to its body at x = 0, aligned onto a "chair
        // leg" standing along y from the floor (y = 0) up to the seat (y = 1), where it
        // attaches: the tentacle must hang down the leg, root at the seat, tip on the floor.
        std::vector<Vec3> tentacle, leg;
        for (int i = 0; i <= 40; ++i)
            for (int k = 0; k < 8; ++k) {
                const double a = k * std::numbers::pi / 4;
                tentacle.emplace_back(0.025 * i, 0.04 * std::cos(a), 0.04 * std::sin(a));
                leg.emplace_back(2 + 0.03 * std::cos(a), 0.025 * i, 0.03 * std::sin(a));
            }
        const Vec3 root(0, 0, 0), seat(2, 1, 0);
        AlignmentOptions o;
        o.maxAnisotropy = 1.0;
        o.rotateLimbs = true;
        const SegmentAlignment hung = alignSegment(tentacle, leg, o, {&root, &seat});
        QVERIFY(hung.map.rotated);
        const Vec3 mappedRoot = hung.map.apply(root), mappedTip = hung.map.apply(Vec3(1, 0, 0));
        qInfo("root -> (%.3f %.3f %.3f), tip -> (%.3f %.3f %.3f), rms %.4f", mappedRoot.x(), mappedRoot.y(), mappedRoot.z(),
              mappedTip.x(), mappedTip.y(), mappedTip.z(), hung.rms);
        // Along the leg (x = 2, z = 0), root above tip, spanning most of it.
        for (const Vec3& p : {mappedRoot, mappedTip}) QVERIFY(std::hypot(p.x() - 2, p.z()) < 0.02);
        QVERIFY(mappedRoot.y() - mappedTip.y() > 0.6);
        QVERIFY(mappedRoot.y() > 0.8 && mappedTip.y() < 0.2);
        QVERIFY(hung.rms < 0.05);
        // Without the rotation the tentacle lies across the leg, far from most of it.
        o.rotateLimbs = false;
        const SegmentAlignment across = alignSegment(tentacle, leg, o, {&root, &seat});
        QVERIFY(!across.map.rotated);
        QVERIFY(across.rms > 4 * hung.rms);
        // A segment attached at its middle (a torso) is not turned: that would tip the animal.
        o.rotateLimbs = true;
        const Vec3 middle(0.5, 0, 0);
        QVERIFY(!alignSegment(tentacle, leg, o, {&middle, &seat}).map.rotated);
    }

    void aLimbIsWrappedRoundAStoutPart() {
        // A "tentacle" along +x from its root at (0, 0.3, 0), radius 0.04, length 1, bent round
        // a "mug body": a cylinder of radius 0.3 about the y axis from y = 0 to 0.6. The
        // tentacle's underside must lie on the body (at radius 0.3), its length round it (a
        // turn of 1 / 0.34 rad at the centre line), lengths along it kept, and a mirrored
        // limb turns away from the plane it is mirrored in.
        std::vector<Vec3> tentacle, body, plate;
        for (int i = 0; i <= 50; ++i)
            for (int k = 0; k < 12; ++k) {
                const double a = k * std::numbers::pi / 6;
                tentacle.emplace_back(0.02 * i, 0.3 + 0.04 * std::cos(a), 0.04 * std::sin(a));
            }
        for (int i = 0; i <= 30; ++i)
            for (int k = 0; k < 36; ++k) {
                const double a = k * std::numbers::pi / 18;
                body.emplace_back(0.3 * std::cos(a), 0.02 * i, 0.3 * std::sin(a));
                plate.emplace_back(0.01 * i * std::cos(a), 0.01 * (k % 2), 0.01 * i * std::sin(a));
            }
        const Vec3 root(0, 0.3, 0), up = Vec3::UnitY(), front = Vec3::UnitZ();
        const auto wrap = wrapLimb(tentacle, root, body, up, WrapSide{.mirrorNormal = front});
        QVERIFY(wrap.has_value());
        double innerMost = 1e9, outerMost = 0, lowest = 1e9, highest = -1e9;
        for (const Vec3& p : tentacle) {
            const Vec3 q = wrap->apply(p);
            const double r = std::hypot(q.x(), q.z());
            innerMost = std::min(innerMost, r), outerMost = std::max(outerMost, r);
            lowest = std::min(lowest, q.y()), highest = std::max(highest, q.y());
        }
        qInfo("wrapped: radius %.4f..%.4f, height %.4f..%.4f, turn %.3f rad", innerMost, outerMost, lowest, highest, wrap->turnAngle());
        QVERIFY(std::abs(innerMost - 0.3) < 0.01);           // the underside on the body
        QVERIFY(std::abs(outerMost - 0.38) < 0.015);         // the upper side one diameter out
        QVERIFY(lowest > 0.25 && highest < 0.35);            // round at the root's height
        QVERIFY(std::abs(std::abs(wrap->turnAngle()) - 1.0 / 0.34) < 0.05);
        const Vec3 middle(0.5, 0.3, 0);  // half way along: nearly a quarter turn round
        QVERIFY(wrap->apply(middle).z() > 0.2);                // from +x towards +z: away from the plane z = 0
        const Vec3 rootOn = wrap->rootTarget();
        QVERIFY(std::abs(std::hypot(rootOn.x(), rootOn.z()) - 0.34) < 0.005 && rootOn.x() > 0.33);
        // Lengths along the centre line are kept (an arc of radius 0.34).
        const Vec3 a = wrap->apply(Vec3(0.5, 0.3, 0)), b = wrap->apply(Vec3(0.52, 0.3, 0));
        QVERIFY(std::abs((a - b).norm() - 0.02) < 0.001);
        // The mirror limb (normal −z) turns the other way.
        const Vec3 back = -front;
        QVERIFY(wrapLimb(tentacle, root, body, up, WrapSide{.mirrorNormal = back})->apply(middle).z() < -0.2);
        // With the body on the −x side, the root goes onto the body's −x side.
        QVERIFY(wrapLimb(tentacle, root, body, up, WrapSide{.bodyDirection = -Vec3::UnitX()})->rootTarget().x() < -0.33);
        // A plate is not wrapped, nor a segment attached at its middle (a torso).
        QVERIFY(!wrapLimb(tentacle, root, plate, up).has_value());
        QVERIFY(!wrapLimb(tentacle, Vec3(0.5, 0.3, 0), body, up).has_value());
    }

    void tentaclesAreWrappedRoundTheMugBodyWhenLimbsAreFitted() {
        // With limbs fitted to parts (the search's laid-along run), a tentacle paired with the
        // default mug's body is bent round it: its points land near the body's surface (the
        // mug's outer wall is a cylinder of radius 45 mm about the y axis, 0 ≤ y ≤ 110 mm),
        // where the plain alignment scales the tentacle over the half body, mostly off it.
        const Shape mug = makeDefaultShape("mug"), octopus = makeDefaultShape("octopus");
        DesignProblem problem(mug, octopus, smallProxies());
        EvaluatorPool pool(problem, host_, 1);
        const int body = segmentByName(mug, "body"), tentacle = segmentByName(octopus, "tentacle-1");
        const double diagonal = problem.base().mesh.bounds().diagonal().norm();
        // The median distance of the aligned tentacle's vertices from the wall, in diagonals
        // (the median: the curled tip stands off the wall by design).
        auto medianDistanceFromWall = [&](const CorrespondenceSearch& search, int turn) {
            std::vector<double> d;
            const TriangleMesh& m = problem.animalProxy().mesh;
            for (int f = 0; f < m.faceCount(); ++f)
                if (problem.animalProxy().faceSegments[f] == tentacle) {
                    const Vec3 p = search.alignment(turn, tentacle, body).map.apply(search.turned(m.vertices[m.faces[f][0]], turn));
                    const double below = std::max({0.0, -p.y(), p.y() - 0.11});
                    d.push_back(std::hypot(std::hypot(p.x(), p.z()) - 0.045, below) / diagonal);
                }
            std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
            return d[d.size() / 2];
        };
        double plainDistance = 0;
        for (bool fitted : {false, true}) {
            CorrespondenceSearchOptions o;
            o.alignment.rotateLimbs = fitted;
            CorrespondenceSearch search(problem, pool, o);
            int wrapped = 0, seen = 0;
            double distance = 0;
            for (int turn : search.turns())
                for (const auto& g : search.pairGroups(turn))
                    for (const auto& [a, b] : g)
                        if (a == tentacle && b == body) {
                            ++seen;
                            wrapped += search.alignment(turn, a, b).map.wrap != nullptr;
                            distance += medianDistanceFromWall(search, turn);
                        }
            QVERIFY(seen > 0);
            distance /= seen;
            qInfo("limbs fitted %d: %d of %d tentacle-1 -> body alignments wrapped, median distance from the wall %.3f of the diagonal",
                  fitted, wrapped, seen, distance);
            QCOMPARE(wrapped, fitted ? seen : 0);
            if (!fitted) plainDistance = distance;
            else QVERIFY(distance < 0.04 && distance < 0.5 * plainDistance);
        }
    }

    void alignLimbsTurnsTentaclesOntoFreeLegsOnly() {
        // The search's option (`--limb-alignment on`): with it, a tentacle paired with the rocking
        // chair's leg is laid along the leg; without it, and onto the chair's rocker even with
        // it (elongated too, but Finite Restricted: the tentacle cannot take its place), the
        // local transform keeps the identity rotation.
        const Shape octopus = makeDefaultShape("octopus");
        const Shape base = makeDefaultShape("rocking-chair");
        DesignProblem problem(base, octopus, smallProxies());
        EvaluatorPool pool(problem, host_, 1);
        const int tentacle = segmentByName(octopus, "tentacle-1");
        for (const std::string partName : {"leg-front-left", "rocker-left"}) {
            const int part = segmentByName(base, partName);
            QVERIFY(tentacle >= 0 && part >= 0);
            for (bool align : {false, true}) {
                CorrespondenceSearchOptions o;
                o.alignment.rotateLimbs = align;
                CorrespondenceSearch search(problem, pool, o);
                int rotated = 0, seen = 0;
                for (int turn : search.turns())
                    for (const auto& group : search.pairGroups(turn))
                        for (const auto& [a, b] : group)
                            if (a == tentacle && b == part) ++seen, rotated += search.alignment(turn, a, b).map.rotated;
                qInfo("%s, align limbs %d: %d of %d tentacle-1 alignments rotated", partName.c_str(), align, rotated, seen);
                QVERIFY(seen > 0);
                QCOMPARE(rotated, align && partName == "leg-front-left" ? seen : 0);
            }
        }
    }

    void defaultShapesAreBilaterallySymmetric() {
        for (const std::string name : {"horse", "chair"}) {
            const Shape s = makeDefaultShape(name);
            const auto segments = segmentPoints(s.mesh, s.faceSegments, s.name);
            const BilateralSymmetry sym = detectBilateralSymmetry(segments, 1, s.mesh.bounds().diagonal().norm());
            QVERIFY2(sym.symmetric(), name.c_str());
            QCOMPARE(sym.coverage, 1.0);
            const int fl = segmentByName(s, "leg-front-left"), fr = segmentByName(s, "leg-front-right");
            QCOMPARE(sym.mirrorOf(fl), fr);
            QCOMPARE(sym.mirrorOf(fr), fl);
            const int middle = segmentByName(s, name == "horse" ? "torso" : "seat");
            QCOMPARE(sym.mirrorOf(middle), middle);
        }
    }

    void benchmarkAnimalsArePoseTolerantlySymmetric() {
        // Every benchmark animal whose up axis the manifest gives (ants 81–90, teddies
        // 161–170, fourlegs 381–390 present; annotator 0). The centroid test found 18 of these
        // 25 symmetric (docs/results.md, session 17); the junction test must find at least 24,
        // with the walking horse 387 and the sitting teddies 163–167 among them, each with two
        // mirror pairs (167: one).
        ZM_REQUIRE_SHARED_DATA();
        QFile manifest(QString::fromStdString(zmtest::sharedPath(QStringLiteral("benchmark/manifest.csv"))));
        QVERIFY(manifest.open(QIODevice::ReadOnly | QIODevice::Text));
        int animals = 0, symmetric = 0;
        QStringList asymmetric, crossedPairs;
        for (const QByteArray& line : manifest.readAll().split('\n')) {
            const QList<QByteArray> f = line.trimmed().split(',');
            if (f.size() != 4 || f[2] != "animal" || (f[3] != "x" && f[3] != "y" && f[3] != "z")) continue;
            const QString id = QString::fromLatin1(f[0]);
            const TriangleMesh mesh = readMesh(zmtest::sharedPath(QStringLiteral("benchmark/%1.off").arg(id)));
            const std::vector<int> seg = readSegmentation(zmtest::sharedPath(QStringLiteral("benchmark/%1_0.seg").arg(id)));
            const BilateralSymmetry sym = detectBilateralSymmetry(segmentPoints(mesh, seg, id.toStdString()), f[3][0] - 'x',
                                                                  mesh.bounds().diagonal().norm());
            ++animals;
            if (sym.symmetric()) ++symmetric;
            else asymmetric << id;
            // The two segments of every mirror pair lie on opposite sides (sideOfMirrorPair),
            // though a posed pair's centroids may both lie on one side of the plane.
            const auto points = segmentPoints(mesh, seg, id.toStdString());
            for (const SegmentPoints& p : points) {
                const int m = sym.mirrorOf(p.id);
                if (m < 0 || m == p.id) {
                    QCOMPARE(sideOfMirrorPair(sym, points, p), 0);
                    continue;
                }
                const SegmentPoints& q = *std::find_if(points.begin(), points.end(), [&](const SegmentPoints& t) { return t.id == m; });
                const int side = sideOfMirrorPair(sym, points, p);
                QVERIFY2(side != 0 && side == -sideOfMirrorPair(sym, points, q), qPrintable(id));
                if (p.id < m && (p.centroid[sym.normalAxis] > sym.planeOffset) == (q.centroid[sym.normalAxis] > sym.planeOffset))
                    crossedPairs << QStringLiteral("%1:%2/%3").arg(id).arg(p.id).arg(m);
            }
            if (id == QLatin1String("387") || (id.toInt() >= 163 && id.toInt() <= 167)) {
                int distinct = 0;  // segments mirrored onto another one (2 per mirror pair)
                for (const auto& [s, m] : sym.mirror) distinct += s != m;
                QVERIFY2(sym.symmetric() && distinct >= (id == QLatin1String("167") ? 2 : 4), qPrintable(id));
            }
        }
        qInfo("%d of %d benchmark animals symmetric; not: %s", symmetric, animals, qPrintable(asymmetric.join(QLatin1Char(' '))));
        qInfo("mirror pairs with both centroids on one side of the plane: %s", qPrintable(crossedPairs.join(QLatin1Char(' '))));
        QVERIFY(animals >= 20);
        QVERIFY(symmetric >= animals - 1);
    }

    void aCrossedPairStaysOnOppositeSides() {
        // A posed pair of legs whose centroids both lie right of the plane x = 0 (one crosses
        // under the body): their hips decide, so the search pairs one left and one right.
        BilateralSymmetry sym;
        sym.normalAxis = 0;
        sym.planeOffset = 0;
        sym.mirror = {{1, 2}, {2, 1}, {3, 3}};
        SegmentPoints left, right, torso;
        left.id = 1;
        left.centroid = Vec3(0.30, 0, 0);
        left.junction = Vec3(0.10, 0.5, 0);
        left.hasJunction = true;
        right.id = 2;
        right.centroid = Vec3(0.05, 0, 0);
        right.junction = Vec3(-0.10, 0.5, 0);
        right.hasJunction = true;
        torso.id = 3;
        const std::vector<SegmentPoints> points{left, right, torso};
        QCOMPARE(sideOfMirrorPair(sym, points, left), 1);
        QCOMPARE(sideOfMirrorPair(sym, points, right), -1);
        QCOMPARE(sideOfMirrorPair(sym, points, torso), 0);
        // Without junctions, the centroids against each other.
        std::vector<SegmentPoints> bare = points;
        bare[0].hasJunction = bare[1].hasJunction = false;
        QCOMPARE(sideOfMirrorPair(sym, bare, bare[0]), 1);
        QCOMPARE(sideOfMirrorPair(sym, bare, bare[1]), -1);
    }

    void everyDefaultShapeIsSymmetric() {
        // The default library is modelled symmetric: every shape must be found so, with all
        // its area mirrored. The vase's body and inside meet only each other, along the rim,
        // so their junctions coincide; the centroid breaks that tie (each mirrors itself).
        for (const std::string& name : defaultLibraryNames()) {
            const Shape s = makeDefaultShape(name);
            const BilateralSymmetry sym = detectBilateralSymmetry(segmentPoints(s.mesh, s.faceSegments, s.name), s.annotations.up.axis,
                                                                  s.mesh.bounds().diagonal().norm());
            qInfo("%s: normal axis %d, coverage %.3f", name.c_str(), sym.normalAxis, sym.coverage);
            QVERIFY2(sym.symmetric(), name.c_str());
            QVERIFY2(sym.coverage > 0.999, name.c_str());
        }
    }

    void aWalkingPoseKeepsTheLegsMirrored() {
        // The default horse with its legs swung as in a walk: each left leg 25° forward and
        // its right mirror 25° back, about the hip. The legs' centroids are then 2 × 0.1 of
        // the diagonal from mirror images, but where they meet the torso is not: the
        // junction test must still pair left with right. Real benchmark animals are posed
        // like this (horse 387), and the centroid test found them asymmetric.
        Shape horse = makeDefaultShape("horse");
        const double diagonal = horse.mesh.bounds().diagonal().norm();
        const int torso = segmentByName(horse, "torso");
        auto before = segmentPoints(horse.mesh, horse.faceSegments, horse.name);
        const BilateralSymmetry rest = detectBilateralSymmetry(before, 1, diagonal);
        QCOMPARE(rest.normalAxis, 0);
        std::vector<int> vertexSegment(horse.mesh.vertexCount(), -1);  // −1: on a boundary
        for (int f = 0; f < horse.mesh.faceCount(); ++f)
            for (int v : horse.mesh.faces[f]) {
                int& s = vertexSegment[v];
                s = (s == -1 || s == horse.faceSegments[f]) ? horse.faceSegments[f] : -2;
            }
        for (const auto& [left, sign] : std::vector<std::pair<std::string, double>>{{"leg-front-left", 1}, {"leg-front-right", -1},
                                                                                  {"leg-back-left", 1}, {"leg-back-right", -1}}) {
            const int id = segmentByName(horse, left);
            const SegmentPoints& leg = *std::find_if(before.begin(), before.end(), [&](const SegmentPoints& s) { return s.id == id; });
            QVERIFY(leg.hasJunction);
            // Swing about the lateral axis (the mirror plane's normal, x) through the hip.
            const Eigen::Matrix3d R = Eigen::AngleAxisd(sign * 25.0 * std::numbers::pi / 180, Vec3::UnitX()).toRotationMatrix();
            for (int v : leg.vertices)
                if (vertexSegment[v] == id) horse.mesh.vertices[v] = leg.junction + R * (horse.mesh.vertices[v] - leg.junction);
        }
        const auto posed = segmentPoints(horse.mesh, horse.faceSegments, horse.name);
        auto find = [&](const std::string& name) {
            const int id = segmentByName(horse, name);
            return *std::find_if(posed.begin(), posed.end(), [&](const SegmentPoints& s) { return s.id == id; });
        };
        Vec3 reflected = find("leg-front-left").centroid;
        reflected.x() = 2 * rest.planeOffset - reflected.x();
        const double centroidGap = (reflected - find("leg-front-right").centroid).norm() / diagonal;
        qInfo("posed front legs: centroids %.3f diagonals from mirror images (tolerance 0.06)", centroidGap);
        QVERIFY2(centroidGap > 0.1, "the pose must defeat a centroid test");
        const BilateralSymmetry sym = detectBilateralSymmetry(posed, 1, diagonal);
        QVERIFY(sym.symmetric());
        QCOMPARE(sym.normalAxis, 0);
        QCOMPARE(sym.mirrorOf(segmentByName(horse, "leg-front-left")), segmentByName(horse, "leg-front-right"));
        QCOMPARE(sym.mirrorOf(segmentByName(horse, "leg-back-left")), segmentByName(horse, "leg-back-right"));
        QCOMPARE(sym.mirrorOf(torso), torso);
    }

    void aSittingTeddyIsMirroredLeftToRight() {
        // Benchmark teddy 163 (annotator 0) sits with its arms posed differently. It is thin
        // front to back, so every segment lies within tolerance of that plane and "mirrors
        // itself" there, covering more area than the left-right plane, which pairs the ears
        // and the legs. The plane that pairs segments must win.
        ZM_REQUIRE_SHARED_DATA();
        const TriangleMesh mesh = readMesh(zmtest::sharedPath("benchmark/163.off"));
        const std::vector<int> seg = readSegmentation(zmtest::sharedPath("benchmark/163_0.seg"));
        const auto segments = segmentPoints(mesh, seg, "163.off");
        const BilateralSymmetry sym = detectBilateralSymmetry(segments, 1, mesh.bounds().diagonal().norm());
        qInfo("teddy 163: normal axis %d, coverage %.3f, %zu mirrored", sym.normalAxis, sym.coverage, sym.mirror.size());
        QVERIFY(sym.symmetric());
        QCOMPARE(sym.normalAxis, 0);
        // Segments 1, 2 are the ears and 5, 6 the legs in 163_0.seg (tests/quality/pairs/teddy-163.shape.json).
        QCOMPARE(sym.mirrorOf(1), 2);
        QCOMPARE(sym.mirrorOf(5), 6);
        QCOMPARE(sym.mirrorOf(0), 0);  // the body
    }

    void findsThePlantedCorrespondence() {
        // Base = the horse itself: the identity correspondence (each segment on itself,
        // unturned, unscaled) reproduces the base exactly and must be the best.
        const Shape horse = makeDefaultShape("horse");
        ProblemOptions po;
        po.baseProxyFaces = po.animalProxyFaces = 2000;
        po.deformerParameters["warm-start"] = 0;
        DesignProblem problem(asBase(horse), horse, po);
        EvaluatorPool pool(problem, host_, 2);
        CorrespondenceSearchOptions o;
        o.nodeBudget = 120;
        CorrespondenceSearch search(problem, pool, o);
        QCOMPARE(search.turns(), (std::vector<int>{0, 2}));  // the mirror planes must coincide
        const CorrespondenceSearchResult r = search.run();
        QVERIFY(r.best >= 0);
        const CorrespondenceNode& best = r.bestNode();
        QCOMPARE(best.turn, 0);
        for (const auto& [a, b] : best.pairs) QCOMPARE(a, b);
        // Among the single pairs, the torso on the torso beats the torso on any other segment.
        const int torso = segmentByName(horse, "torso");
        double onItself = INFINITY, elsewhere = INFINITY;
        for (const CorrespondenceNode& n : r.nodes)
            if (n.turn == 0 && n.pairs.size() == 1 && n.pairs[0].first == torso)
                (n.pairs[0].second == torso ? onItself : elsewhere) = std::min(n.pairs[0].second == torso ? onItself : elsewhere, n.total({}));
        qInfo("torso on torso E = %.4f, best other E = %.4f, best node E = %.4f (%zu pairs), %zu nodes, %d pruned",
              onItself, elsewhere, best.total({}), best.pairs.size(), r.nodes.size(), r.pruned);
        QVERIFY(onItself < elsewhere);
        QVERIFY(std::abs(best.phi.animalScale - 1.0) < 0.05);
    }

    void pinnedHandlesStayPutInSearchAndRefinement() {  // pose constraints
        const ProblemOptions po = smallProxies();
        DesignProblem problem(makeDefaultShape("stool"), makeDefaultShape("dog"), po);
        OptimizerOptions o;
        o.searchNodeBudget = 60;
        o.maxGenerations = 6;
        // The user pins a handle where an unconstrained search put it, nudged a little
        // (a pose edit); every visited configuration must keep it there.
        const Configuration free = DesignOptimizer(problem, host_, o).searchCorrespondence({}, nullptr).bestNode().phi;
        const Vec3 where = free.animalHandles[0] + Vec3(0, 0.01, 0);
        o.pinnedHandles[0] = where;
        DesignOptimizer optimizer(problem, host_, o);
        const OptimizerResult r = optimizer.run();
        int feasible = 0;
        for (const CorrespondenceNode& n : r.search.nodes) {
            if (n.terms.empty()) continue;
            feasible += n.feasible();
            QVERIFY((n.phi.animalHandles[0] - where).norm() < 1e-12);
        }
        QVERIFY(feasible > 0);
        QVERIFY((r.refined.animalHandles[0] - where).norm() < 1e-12);
        QCOMPARE(r.refined.pinnedHandles, std::vector<int>{0});
    }

    void aNonAnimalShapeWithAnFfdLatticeCanBeTheAnimal() {  // Fig. 19b
        // A vase (a man-made, segmented shape) deformed by a 3×3×3 FFD lattice merges with
        // a stool: the search and the refinement work on the lattice points.
        Shape vase = makeDefaultShape("vase");
        vase.annotations.role = ShapeRole::Animal;
        vase.annotations.ffd = FfdDeformerSpec{3, 3, 3};
        ProblemOptions po;
        po.baseProxyFaces = po.animalProxyFaces = 1500;
        DesignProblem problem(makeDefaultShape("stool"), vase, po);
        QCOMPARE(problem.deformerId(), std::string("ffd"));
        OptimizerOptions o;
        o.searchNodeBudget = 60;
        o.maxGenerations = 8;
        DesignOptimizer optimizer(problem, host_, o);
        const OptimizerResult r = optimizer.run();
        QCOMPARE(r.refined.animalHandles.size(), std::size_t(27));
        QVERIFY(r.searchedEnergy.valid());
        QVERIFY(r.refinedEnergy.total <= r.searchedEnergy.total + 1e-12);
        QVERIFY(r.search.nodes.size() > 1);
    }

    // ---- issue 14: the fixes of the design-quality issue, each with a check that failed before

    void turnedRootsAndSimilarityPairsDeformNothing() {
        // Point 2: the turn is applied outside the deformer (AnimalPlacement.h), so the rest
        // pose under every allowed turn — the half turn included — and every single
        // on-plane pair (a similarity map: a pure translation in the deformer's frame)
        // deform nothing. Before, the half turn went through the LBS solver, whose
        // shortest-arc start flipped bones: E_df^a ≈ 1.03–1.10 instead of 0.
        const ProblemOptions po = smallProxies();
        DesignProblem problem(makeDefaultShape("chair"), makeDefaultShape("horse"), po);
        EvaluatorPool pool(problem, host_, 1);
        CorrespondenceSearchOptions o;
        o.surfacePull = 0;  // the local transforms only: similarity maps
        o.fitBase = false;  // the base at rest, so a single pair's φ(c) is the similarity itself
        o.minGlobalScale = 0.1, o.maxGlobalScale = 10;  // σ = the pair's own scale, unclamped
        CorrespondenceSearch search(problem, pool, o);
        QVERIFY(std::find(search.turns().begin(), search.turns().end(), 2) != search.turns().end());
        int checked = 0;
        for (int turn : search.turns()) {
            Configuration c;
            QVERIFY(search.configurationFor({}, turn, pool[0], c));
            QCOMPARE(c.animalTurn, turn * std::numbers::pi / 2);
            QVERIFY(std::abs(pool[0].evaluate(c).term("animal-deformation")) < 1e-9);
            for (const auto& g : search.pairGroups(turn)) {
                if (g.size() != 1) continue;
                const auto [a, b] = g[0];
                const double pairScale = std::cbrt(search.alignment(turn, a, b).map.scale.prod());
                if (std::abs(search.scaleFor(g, turn) - pairScale) > 1e-9) continue;  // σ clamped: not a similarity
                QVERIFY(search.configurationFor(g, turn, pool[0], c));
                const double e = pool[0].evaluate(c).term("animal-deformation");
                QVERIFY2(std::abs(e) < 1e-6, qPrintable(QString("turn %1, pair (%2, %3): E_df^a = %4").arg(turn).arg(a).arg(b).arg(e)));
                ++checked;
            }
        }
        qInfo("%d single-pair nodes checked at zero deformation", checked);
        QVERIFY(checked >= 8);
    }

    void aTwoLegCorrespondenceFitsWithoutStretchingBones() {
        // Point 1: the horse's front legs on the chair's front legs. The fit poses the whole
        // animal (ARAP in the skinning subspace with a pull of the bones towards their rest
        // length): every bone within C's ±50 % and the legs brought much closer to their
        // targets than the rigid start. (Before, fitHandles stretched bones 7–25×.)
        const ProblemOptions po = smallProxies();
        const Shape chair = makeDefaultShape("chair"), horse = makeDefaultShape("horse");
        DesignProblem problem(chair, horse, po);
        EvaluatorPool pool(problem, host_, 1);
        CorrespondenceSearch search(problem, pool, CorrespondenceSearchOptions{});
        const int fl = segmentByName(horse, "leg-front-left"), fr = segmentByName(horse, "leg-front-right");
        const int bl = segmentByName(chair, "leg-front-left"), br = segmentByName(chair, "leg-front-right");
        int fitted = 0;
        for (int turn : search.turns())
            for (const auto& g : search.pairGroups(turn)) {
                const bool legsOnLegs = g.size() == 2 && std::all_of(g.begin(), g.end(), [&](const auto& p) {
                    return (p.first == fl || p.first == fr) && (p.second == bl || p.second == br);
                });
                if (!legsOnLegs) continue;
                Configuration c;
                QVERIFY(search.configurationFor(g, turn, pool[0], c));
                const std::vector<Vec3> u = unplacedHandles(c, problem.animalCentre(), problem.up());
                const auto& skeleton = problem.animal().annotations.lbs->skeleton;
                double worst = 0;
                for (const Bone& bone : skeleton.bones) {
                    const double rest = (skeleton.joints[bone.child] - skeleton.joints[bone.parent]).norm();
                    worst = std::max(worst, std::abs((u[bone.child] - u[bone.parent]).norm() / rest - 1.0));
                }
                const EnergyBreakdown e = pool[0].evaluate(c);
                qInfo("turn %d: worst bone stretch %.3f, E_df^a %.4g, E %.4f", turn, worst, e.term("animal-deformation"), e.total);
                QVERIFY2(worst <= 0.5, qPrintable(QString("a bone stretched by %1").arg(worst)));
                QVERIFY(e.valid());
                ++fitted;
            }
        QVERIFY(fitted >= 1);
    }

    void tentaclesPairManyToOneWithAMugBody() {
        // Point 4: a mirrored pair of tentacles onto the mug's body (on the mirror plane) is a
        // pair group, and its φ(c) is feasible. Before, off-plane animal parts could only
        // pair with off-plane base parts, so no tentacle could ever touch the body.
        const ProblemOptions po = smallProxies();
        const Shape mug = makeDefaultShape("mug"), octopus = makeDefaultShape("octopus");
        DesignProblem problem(mug, octopus, po);
        EvaluatorPool pool(problem, host_, 1);
        CorrespondenceSearch search(problem, pool, CorrespondenceSearchOptions{});
        const int body = segmentByName(mug, "body");
        std::set<int> tentacles;
        for (int i = 1; i <= 8; ++i) tentacles.insert(segmentByName(octopus, "tentacle-" + std::to_string(i)));
        int groups = 0, feasible = 0;
        for (int turn : search.turns())
            for (const auto& g : search.pairGroups(turn)) {
                if (g.size() != 2 || g[0].second != body || g[1].second != body) continue;
                if (!tentacles.count(g[0].first) || !tentacles.count(g[1].first)) continue;
                QVERIFY(g[0].first != g[1].first);
                ++groups;
                Configuration c;
                QVERIFY(search.configurationFor(g, turn, pool[0], c));
                feasible += pool[0].evaluate(c).valid();
            }
        qInfo("%d tentacle-pair groups on the mug body, %d feasible", groups, feasible);
        QVERIFY(groups >= 4);  // the four mirrored tentacle pairs, at least under one turn
        QVERIFY(feasible >= 1);
    }

    void aBaseSegmentTakesOneAnimalSegmentOrOneMirroredPair() {
        // Each base segment is paired in at most one group. Before, a base segment could take
        // any number of groups and the chair + horse search filled up with torso, head and
        // legs all on the chair's back (4–6 pairs on one segment), the horse pushed through it.
        const ProblemOptions po = smallProxies();
        DesignProblem problem(makeDefaultShape("chair"), makeDefaultShape("horse"), po);
        EvaluatorPool pool(problem, host_, 2);
        CorrespondenceSearchOptions o;
        o.nodeBudget = 160;
        const CorrespondenceSearchResult r = CorrespondenceSearch(problem, pool, o).run();
        int deep = 0;
        for (const CorrespondenceNode& n : r.nodes) {
            deep += n.depth >= 3;
            std::map<int, std::vector<int>> onBase;
            for (const auto& [a, b] : n.pairs) onBase[b].push_back(a);
            for (const auto& [b, as] : onBase) {
                QVERIFY2(as.size() <= 2, qPrintable(QString("base segment %1 takes %2 animal segments").arg(b).arg(as.size())));
                if (as.size() == 2) QCOMPARE(r.animalSymmetry.mirrorOf(as[0]), as[1]);
            }
        }
        QVERIFY(deep > 0);  // the search went deep enough for the rule to matter
    }

    void theBaseMeetsTheAnimalInPhi() {
        // φ(c) fits the base's scales too (BaseFit.h): for the horse's four legs on the chair's
        // four legs the chair's proportions move towards the horse's, which costs the horse
        // less deformation than reaching a chair at rest, at a small E_df^b.
        const ProblemOptions po = smallProxies();
        const Shape chair = makeDefaultShape("chair"), horse = makeDefaultShape("horse");
        DesignProblem problem(chair, horse, po);
        EvaluatorPool pool(problem, host_, 1);
        CorrespondenceSearchOptions fitted, atRest;
        atRest.fitBase = false;
        CorrespondenceSearch withBase(problem, pool, fitted), withoutBase(problem, pool, atRest);
        std::vector<std::pair<int, int>> legs;
        for (const char* name : {"leg-front-left", "leg-front-right", "leg-back-left", "leg-back-right"})
            legs.push_back({segmentByName(horse, name), segmentByName(chair, name)});
        std::sort(legs.begin(), legs.end());
        Configuration a, b;
        QVERIFY(withBase.configurationFor(legs, 0, pool[0], a));
        QVERIFY(withoutBase.configurationFor(legs, 0, pool[0], b));
        double moved = 0;
        for (double s : a.baseScales) moved = std::max(moved, std::abs(std::log(s)));
        for (double s : b.baseScales) QCOMPARE(s, 1.0);
        const EnergyBreakdown ea = pool[0].evaluate(a), eb = pool[0].evaluate(b);
        qInfo("base scale moved by up to %.0f %%; E_df^a %.4g (base fitted) vs %.4g (base at rest); E_df^b %.4f", 100 * (std::exp(moved) - 1),
              ea.term("animal-deformation"), eb.term("animal-deformation"), ea.term("base-deformation"));
        QVERIFY(moved > std::log(1.1));
        QVERIFY(ea.valid() && eb.valid());
        QVERIFY(ea.term("animal-deformation") < eb.term("animal-deformation"));
        QVERIFY(ea.term("base-deformation") < 0.5);
    }

    void theBaseFitKeepsTheArmchairInOnePiece() {
        // Section 6.2: the base's translations preserve its segment adjacencies. Fitting the
        // armchair to the horse's legs narrows the seat; its armrests hold on to the back as
        // well, so unless the back narrows with it they come apart (the fit without the
        // attachment residuals left gaps of 0.10–0.12 of the diagonal, and the merge kept
        // the armrests by slivers). The fitted φ(c) keeps every gap within the tolerance the
        // base-deformation term allows (0.02), so the node is feasible.
        const ProblemOptions po = smallProxies();
        const Shape armchair = makeDefaultShape("armchair"), horse = makeDefaultShape("horse");
        DesignProblem problem(armchair, horse, po);
        EvaluatorPool pool(problem, host_, 1);
        CorrespondenceSearchOptions attached, loose;
        loose.baseFit.adjacencyWeight = 0;
        loose.keepBaseAttached = false;  // the session-10 fit
        CorrespondenceSearch search(problem, pool, attached), before(problem, pool, loose);
        std::vector<std::pair<int, int>> legs;
        for (const char* name : {"leg-front-left", "leg-front-right", "leg-back-left", "leg-back-right"})
            legs.push_back({segmentByName(horse, name), segmentByName(armchair, name)});
        std::sort(legs.begin(), legs.end());
        Configuration a, b;
        QVERIFY(search.configurationFor(legs, 0, pool[0], a));
        QVERIFY(before.configurationFor(legs, 0, pool[0], b));
        const BaseDeformationModel& model = problem.baseModel();
        const double diagonal = armchair.mesh.bounds().diagonal().norm();
        const double gap = model.adjacencyGap(model.partTransforms(a.baseScales)) / diagonal;
        const double gapBefore = model.adjacencyGap(model.partTransforms(b.baseScales)) / diagonal;
        double moved = 0;
        for (double s : a.baseScales) moved = std::max(moved, std::abs(std::log(s)));
        qInfo("adjacency gap %.4f (attached fit) vs %.4f (without); base scales moved by up to %.0f %%", gap, gapBefore,
              100 * (std::exp(moved) - 1));
        QVERIFY(gapBefore > 0.03);  // the case the constraint is for
        QVERIFY(gap <= 0.02 + 1e-12);
        QVERIFY(moved > std::log(1.1));  // the base still meets the horse
        const EnergyBreakdown ea = pool[0].evaluate(a), eb = pool[0].evaluate(b);
        QVERIFY(ea.valid());
        QVERIFY(std::isinf(eb.term("base-deformation")));  // infeasible under the constraint
    }

    void aDesignersCorrespondenceIsEvaluatedUnderEveryTurn() {
        // Section 8 (directing the design): a correspondence given by the designer is a node
        // of the search under every root turn, whatever the budget does with the rest.
        const ProblemOptions po = smallProxies();
        const Shape chair = makeDefaultShape("chair"), horse = makeDefaultShape("horse");
        DesignProblem problem(chair, horse, po);
        EvaluatorPool pool(problem, host_, 2);
        CorrespondenceSearchOptions o;
        o.nodeBudget = 30;  // far too few for the tree to reach four pairs by itself
        std::vector<std::pair<int, int>> seed{{segmentByName(horse, "torso"), segmentByName(chair, "seat")},
                                              {segmentByName(horse, "neck"), segmentByName(chair, "back")}};
        std::sort(seed.begin(), seed.end());
        o.seedCorrespondences = {seed};
        CorrespondenceSearch search(problem, pool, o);
        const CorrespondenceSearchResult r = search.run();
        std::set<int> turns;
        for (const CorrespondenceNode& n : r.nodes)
            if (n.pairs == seed) {
                turns.insert(n.turn);
                QVERIFY(!n.terms.empty());
            }
        QCOMPARE(turns.size(), search.turns().size());

        // Named left to left, the four legs cross the mirror plane once the horse is half
        // turned: they are evaluated under the turns that keep each pair on its side only.
        std::vector<std::pair<int, int>> legs;
        for (const char* name : {"leg-front-left", "leg-front-right", "leg-back-left", "leg-back-right"})
            legs.push_back({segmentByName(horse, name), segmentByName(chair, name)});
        std::sort(legs.begin(), legs.end());
        o.seedCorrespondences = {legs};
        CorrespondenceSearch legSearch(problem, pool, o);
        const CorrespondenceSearchResult lr = legSearch.run();
        std::set<int> legTurns;
        for (const CorrespondenceNode& n : lr.nodes)
            if (n.pairs == legs) {
                legTurns.insert(n.turn);
                QVERIFY(!n.terms.empty());
            }
        QVERIFY(!legTurns.empty());
        QVERIFY(legTurns.size() < legSearch.turns().size());
        // A left leg on a left leg and a left leg on a right leg cross under every turn: a
        // clear error, not a silent search without the designer's pairs.
        std::vector<std::pair<int, int>> crossing{{segmentByName(horse, "leg-front-left"), segmentByName(chair, "leg-front-left")},
                                                  {segmentByName(horse, "leg-back-left"), segmentByName(chair, "leg-back-right")}};
        std::sort(crossing.begin(), crossing.end());
        o.seedCorrespondences = {crossing};
        CorrespondenceSearch crossingSearch(problem, pool, o);
        QVERIFY_THROWS_EXCEPTION(UsageError, crossingSearch.run());
    }

    void theExpansionReachesThreeGroupCorrespondences() {
        // Each expansion adds the parent's best `branching` groups (half by their own score,
        // half by agreeing with the parent on one similarity). With every group as a child
        // (~60 per turn for the chair and the cow, next to 52 rigid placements) the design's
        // default budget is spread over few expansions: without the standing term the
        // chair + cow design was the cow hanging from the chair's back by its front legs;
        // with it, every-group expansion reached four groups but a worse node (E 3.61)
        // than 8 children per expansion (E 3.15, legs -> legs with the udder on the seat).
        // Since E_vs is relative to the animal alone (session 8) both find legs -> legs with
        // three groups (E 2.534 every group, 2.540 with 8 children). With E_vs on [−2, 0] and
        // the base's adjacency constraint (session 11) both reach four groups, all legs on
        // legs (E 1.693 every group, 1.816 with 8 children: the constraint prunes base fits
        // the exhaustive expansion has more of to choose from). 8 children must not lose
        // more than about a tenth of the exhaustive expansion's energy at the same budget.
        DesignProblem problem(makeDefaultShape("chair"), makeDefaultShape("cow"), ProblemOptions{});
        auto search = [&](int branching) {
            OptimizerOptions o;  // the design's defaults (budget, placements, terms)
            o.searchBranching = branching;
            return DesignOptimizer(problem, host_, o).searchCorrespondence({}, nullptr);
        };
        const CorrespondenceSearchResult full = search(0), limited = search(8);
        auto deepest = [](const CorrespondenceSearchResult& r) {
            int d = 0;
            for (const CorrespondenceNode& n : r.nodes) d = std::max(d, n.feasible() ? n.depth : 0);
            return d;
        };
        auto legsOnLegs = [&](const CorrespondenceNode& n) {
            int legs = 0;
            for (const auto& [a, b] : n.pairs)
                legs += problem.animal().annotations.segments.at(a).name.rfind("leg", 0) == 0 &&
                        problem.base().annotations.segments.at(b).name.rfind("leg", 0) == 0;
            return legs;
        };
        qInfo("best node: %d groups, %d legs on legs, E %.3f (every group a child, deepest %d); %d groups, %d legs on "
              "legs, E %.3f (8 children, deepest %d)",
              full.bestNode().depth, legsOnLegs(full.bestNode()), full.bestNode().total({}), deepest(full),
              limited.bestNode().depth, legsOnLegs(limited.bestNode()), limited.bestNode().total({}), deepest(limited));
        QVERIFY(limited.bestNode().depth >= 3);
        QCOMPARE(legsOnLegs(limited.bestNode()), 4);
        QVERIFY(limited.bestNode().total({}) < 1.1 * full.bestNode().total({}));
    }

    void deformationNormalizerIsTheMedianOverTheSearch() {
        // Point 5, without the sampled descents: D_m (Eq. 3) is the median of the raw
        // deformation energies met during the whole search (not of its first level only):
        // after normalisation the median E_df^a over the deforming nodes is 1.
        const ProblemOptions po = smallProxies();
        DesignProblem problem(makeDefaultShape("stool"), makeDefaultShape("dog"), po);
        EvaluatorPool pool(problem, host_, 2);
        CorrespondenceSearchOptions o;
        o.nodeBudget = 120;
        o.deformationSampleDescents = 0;
        const CorrespondenceSearchResult r = CorrespondenceSearch(problem, pool, o).run();
        QVERIFY(r.normalizerSample.empty());
        std::vector<double> values;
        int deeper = 0;
        for (const CorrespondenceNode& n : r.nodes) {
            if (n.placement || n.depth == 0) continue;
            deeper += n.depth >= 2;
            if (const double d = animalDeformation(n); std::isfinite(d) && d > 0) values.push_back(d);
        }
        QVERIFY(deeper > 0);  // the median is over more than the first level
        const double median = medianOf(values);
        QVERIFY2(std::abs(median - 1.0) < 1e-9, qPrintable(QString::number(median)));
        QVERIFY(r.deformationNormalizer > 0);
    }

    void deformationNormalizerIsSampledOverTheTree() {
        // Session 13: the paper's search visits the whole pruned tree, whose nodes are nearly
        // all deep; a budgeted best-first search visits mostly level 1. D_m is the median raw
        // deformation of the deepest feasible nodes of seeded random descents: after
        // normalisation the median E_df^a over that sample is 1, the sample lies below level
        // 1, the same search gives the same D_m, and it exceeds the median over level 1 (the
        // D_m a budget-bound search had on real pairs), since deeper nodes bend the animal more.
        const ProblemOptions po = smallProxies();
        DesignProblem problem(makeDefaultShape("chair"), makeDefaultShape("horse"), po);
        EvaluatorPool pool(problem, host_, 2);
        CorrespondenceSearchOptions o;
        o.nodeBudget = 120;
        o.deformationSampleDescents = 12;
        const CorrespondenceSearchResult r = CorrespondenceSearch(problem, pool, o).run();
        QVERIFY(!r.normalizerSample.empty());
        QVERIFY(static_cast<int>(r.normalizerSample.size()) <= o.deformationSampleDescents);
        std::vector<double> sample, levelOne;
        int deep = 0;
        for (int i : r.normalizerSample) {
            sample.push_back(animalDeformation(r.nodes[i]));
            deep += r.nodes[i].depth >= 2;
            QVERIFY(r.nodes[i].feasible());
        }
        for (const CorrespondenceNode& n : r.nodes)
            if (n.depth == 1 && !n.placement && n.feasible() && animalDeformation(n) > 0) levelOne.push_back(animalDeformation(n));
        const double sampled = medianOf(sample), first = medianOf(levelOne);
        qInfo("D_m %.4g; sample of %zu (%d below level 1): median E_df^a %.6f; level-1 median E_df^a %.4f",
              r.deformationNormalizer, sample.size(), deep, sampled, first);
        QVERIFY2(std::abs(sampled - 1.0) < 1e-9, qPrintable(QString::number(sampled)));
        QVERIFY(2 * deep > static_cast<int>(sample.size()));
        QVERIFY(first < 1.0);
        const CorrespondenceSearchResult again = CorrespondenceSearch(problem, pool, o).run();
        QCOMPARE(again.deformationNormalizer, r.deformationNormalizer);
    }

    void levelOneIsCompleteUnderEveryTurn() {
        // Session 13: with a budget smaller than level 1, the groups were evaluated turn by
        // turn until the budget ran out, so the last turns had no node at all (the real
        // chair-101 + horse-387: 72 groups under turns 0 and 1, 40 under 2, none under 3)
        // and no correspondence of two groups was evaluated. Level 1 is now complete and
        // the levels below get their own nodes.
        const ProblemOptions po = smallProxies();
        DesignProblem problem(makeDefaultShape("chair"), makeDefaultShape("horse"), po);
        EvaluatorPool pool(problem, host_, 2);
        CorrespondenceSearchOptions o;
        o.nodeBudget = 20;  // fewer than level 1's groups under one turn
        o.minDeepNodes = 24;
        o.deformationSampleDescents = 4;
        CorrespondenceSearch search(problem, pool, o);
        const CorrespondenceSearchResult r = search.run();
        std::map<int, int> levelOne;
        int levelOneTotal = 0, deeper = 0;
        for (const CorrespondenceNode& n : r.nodes) {
            if (n.placement) continue;
            if (n.depth == 1) ++levelOne[n.turn], ++levelOneTotal;
            deeper += n.depth >= 2;
        }
        for (int turn : search.turns())
            QCOMPARE(levelOne[turn], static_cast<int>(search.pairGroups(turn).size()));
        qInfo("%d level-1 nodes under %zu turns, %d deeper nodes, %zu in all", levelOneTotal, search.turns().size(), deeper,
              r.nodes.size());
        QVERIFY(deeper >= o.minDeepNodes / 2);
        QVERIFY(static_cast<int>(r.nodes.size()) <= levelOneTotal + static_cast<int>(search.turns().size()) + o.minDeepNodes + 8);
    }

    void baseScalesMoveInRefinement() {
        // Point 6: each kind of variable has its own CMA-ES step, so the base can adapt to the
        // animal (paper Figs. 12b, 15). Before, one step of 0.5 % froze the base scales.
        const ProblemOptions po = smallProxies();
        DesignProblem problem(makeDefaultShape("chair"), makeDefaultShape("horse"), po);
        OptimizerOptions o;
        o.searchNodeBudget = 40;
        o.maxGenerations = 12;
        o.stallWindow = 100;
        DesignOptimizer optimizer(problem, host_, o);
        const OptimizerResult r = optimizer.run();
        double largest = 0;
        for (std::size_t k = 0; k < r.refined.baseScales.size(); ++k)
            largest = std::max(largest, std::abs(std::log(r.refined.baseScales[k] / r.searched.baseScales[k])));
        qInfo("largest base-scale change in refinement: %.2f %%", 100 * largest);
        QVERIFY(r.refinedEnergy.total <= r.searchedEnergy.total + 1e-12);
        QVERIFY(largest > 0.01);
    }

    void prunedNodesAreNeverExpandedAndWeightsReselect() {
        const ProblemOptions po = smallProxies();
        DesignProblem problem(makeDefaultShape("chair"), makeDefaultShape("horse"), po);
        EvaluatorPool pool(problem, host_, 2);
        CorrespondenceSearchOptions o;
        o.nodeBudget = 150;
        const CorrespondenceSearchResult r = CorrespondenceSearch(problem, pool, o).run();
        QVERIFY(r.nodes.size() <= 150);
        int infeasible = 0;
        for (const CorrespondenceNode& n : r.nodes) {
            infeasible += !n.feasible();
            if (n.parent >= 0) QVERIFY2(r.nodes[n.parent].feasible(), "a child of a pruned node was created");
            if (!n.feasible()) QVERIFY(!n.expanded || n.parent < 0);
            // Every animal segment is paired at most once (a base segment may take several).
            std::set<int> as;
            for (const auto& [a, b] : n.pairs) QVERIFY(as.insert(a).second);
        }
        QCOMPARE(r.pruned, infeasible);
        // Re-selection from the cache equals a brute-force argmin, over the nodes with a
        // correspondence, for new weights.
        const EnergyWeights w{{"registration", 5.0}, {"gash", 0.1}};
        int brute = -1;
        for (int i = 0; i < static_cast<int>(r.nodes.size()); ++i)
            if (!r.nodes[i].pairs.empty() && r.nodes[i].feasible() && (brute < 0 || r.nodes[i].total(w) < r.nodes[brute].total(w)))
                brute = i;
        QVERIFY(brute >= 0);
        QCOMPARE(selectBestNode(r, w), brute);
        // The cached total is the weighted sum of the terms (hand check on the best node).
        const CorrespondenceNode& n = r.nodes[brute];
        double sum = 0;
        for (const TermValue& t : n.terms) sum += (t.id == "registration" ? 5.0 : t.id == "gash" ? 0.1 : 1.0) * t.value;
        QVERIFY(std::abs(sum - n.total(w)) < 1e-12);
        // A fresh evaluation of the selected φ reproduces the cached energy.
        pool.setDeformationNormalizer(r.deformationNormalizer);
        const EnergyBreakdown e = pool[0].evaluate(n.phi, w);
        QVERIFY2(std::abs(e.total - n.total(w)) < 1e-6 * std::max(1.0, std::abs(e.total)),
                 qPrintable(QString("%1 vs %2").arg(e.total).arg(n.total(w))));
    }

    // Section 7.1 selects φ̂ with its correspondence ĉ: a node without one (a root or a rigid
    // placement) wins only when no correspondence is feasible, or when placements compete.
    void aPlacementIsOnlyTheFallbackOfTheSelection() {
        auto node = [](std::vector<std::pair<int, int>> pairs, bool placement, double deformation, double coincidence) {
            CorrespondenceNode n;
            n.pairs = std::move(pairs);
            n.depth = n.pairs.empty() ? 0 : 1;
            n.placement = placement;
            n.terms = {{"animal-deformation", "", 1, deformation, false, "", false}, {"coincidence", "", 1, coincidence, false, "", false}};
            return n;
        };
        CorrespondenceSearchResult r;
        r.nodes.push_back(node({}, false, 0.0, 1.9));               // root: 1.9
        r.nodes.push_back(node({}, true, 0.0, 1.7));                // placement: 1.7, lowest
        r.nodes.push_back(node({{0, 1}}, false, 1.0, 1.4));         // correspondence: 2.4
        r.nodes.push_back(node({{0, 2}, {1, 3}}, false, 1.1, 1.2)); // correspondence: 2.3
        QCOMPARE(selectBestNode(r, {}), 3);
        // New weights re-select among the correspondences: 3 x 1.0 + 1.4 = 4.4 < 3 x 1.1 + 1.2 = 4.5.
        QCOMPARE(selectBestNode(r, {{"animal-deformation", 3.0}}), 2);
        r.placementsCompete = true;
        QCOMPARE(selectBestNode(r, {}), 1);
        r.placementsCompete = false;
        // Every correspondence invalid (C(φ_a) = ∞ of Eq. 3): the placement is the fallback.
        r.nodes[2].terms[0].value = r.nodes[3].terms[0].value = std::numeric_limits<double>::infinity();
        QCOMPARE(selectBestNode(r, {}), 1);
        r.nodes[1].terms[1].value = std::numeric_limits<double>::infinity();
        QCOMPARE(selectBestNode(r, {}), 0);
        r.nodes[0].terms[1].value = std::numeric_limits<double>::infinity();
        QCOMPARE(selectBestNode(r, {}), -1);
    }
};

QTEST_GUILESS_MAIN(TestCorrespondence)
#include "test_correspondence.moc"
