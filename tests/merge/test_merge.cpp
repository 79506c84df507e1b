// The removals and the volumetric merge (Section 7.3, merge/VolumetricMerge.h) on shapes
// built for each case: a column base (a "leg" under a "seat") and box animals placed to
// make each of the three removal conditions hold or fail; the VDR cut; seam-only smoothing;
// the result put back onto its inputs away from the seam (issue 14, point 8).
#include "SelfIntersections.h"
#include "geometry/MeshTopology.h"
#include "merge/LoopSmoothing.h"
#include "merge/Printability.h"
#include "merge/SurfaceFidelity.h"
#include "merge/SurfaceSnapping.h"
#include "merge/VolumetricMerge.h"
#include "vdr/MeshQuery.h"
#include "vdr/ZoneField.h"

#include <QtTest>

#include "core/Error.h"

#include <cmath>

using namespace zm;

namespace {

constexpr int kLeg = 0, kSeat = 1, kAnimalPart = 7;

/// An axis-aligned box split into `levels` horizontal bands of vertices (so it can carry
/// segments by height); outward winding.
TriangleMesh columnBox(const Vec3& lo, const Vec3& hi, std::vector<double> levels) {
    TriangleMesh m;
    levels.insert(levels.begin(), lo.y());
    levels.push_back(hi.y());
    const int n = static_cast<int>(levels.size());
    for (double y : levels) {
        m.vertices.emplace_back(lo.x(), y, lo.z());
        m.vertices.emplace_back(hi.x(), y, lo.z());
        m.vertices.emplace_back(hi.x(), y, hi.z());
        m.vertices.emplace_back(lo.x(), y, hi.z());
    }
    for (int l = 0; l + 1 < n; ++l)
        for (int k = 0; k < 4; ++k) {
            const int a = 4 * l + k, b = 4 * l + (k + 1) % 4, c = b + 4, d = a + 4;
            m.faces.push_back({a, b, c});
            m.faces.push_back({a, c, d});
        }
    m.faces.push_back({0, 2, 1});
    m.faces.push_back({0, 3, 2});
    const int t = 4 * (n - 1);
    m.faces.push_back({t, t + 1, t + 2});
    m.faces.push_back({t, t + 2, t + 3});
    for (Tri& f : m.faces) std::swap(f[1], f[2]);  // built inward above; outward now
    return m;
}

/// Base: a 0.4-wide column from y = 0 to 2; faces below y = 1 are the leg, above the seat.
MergeInputs columnBase(VdrLabel legLabel = {}, VdrLabel seatLabel = {}) {
    MergeInputs in;
    in.base = columnBox(Vec3(-0.2, 0, -0.2), Vec3(0.2, 2, 0.2), {1.0});
    for (const Tri& f : in.base.faces) {
        const double y = (in.base.vertices[f[0]].y() + in.base.vertices[f[1]].y() + in.base.vertices[f[2]].y()) / 3;
        in.baseFaceSegments.push_back(y < 1 ? kLeg : kSeat);
        in.baseFaceLabels.push_back(y < 1 ? legLabel : seatLabel);
    }
    return in;
}

void addAnimal(MergeInputs& in, const Vec3& lo, const Vec3& hi, bool paired) {
    in.animals.push_back(columnBox(lo, hi, {}));
    in.animalFaceSegments.push_back(std::vector<int>(in.animals.back().faces.size(), kAnimalPart));
    in.correspondences.push_back(paired ? std::vector<std::pair<int, int>>{{kAnimalPart, kLeg}} : std::vector<std::pair<int, int>>{});
    in.automaticRemovals = true;
}

MergeOptions coarse() {
    MergeOptions o;
    o.voxelSize = 0.02;
    return o;
}

const RemovalDecision* decisionFor(const MergeResult& r, int baseSegment) {
    for (const RemovalDecision& d : r.stats.removals)
        if (d.baseSegment == baseSegment) return &d;
    return nullptr;
}

/// Two boxes at offsets that fall between voxel centres: a wide "base" slab and an
/// "animal" block standing on it and sticking out over one side.
MergeInputs twoBoxes() {
    MergeInputs in;
    in.base = columnBox(Vec3(-0.413, 0.031, -0.297), Vec3(0.389, 0.263, 0.305), {});
    in.baseFaceSegments.assign(in.base.faces.size(), kSeat);
    in.baseFaceLabels.assign(in.base.faces.size(), VdrLabel{});
    in.animals.push_back(columnBox(Vec3(0.107, 0.187, -0.121), Vec3(0.517, 0.611, 0.093), {}));
    return in;
}

/// A 3 x 3 grid of vertices in the plane z = 0 (four quads facing +z), for snapping alone.
QuadMesh flatPatch() {
    QuadMesh m;
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 3; ++x) m.vertices.emplace_back(x, y, 0);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 2; ++x) {
            const int a = 3 * y + x;
            m.quads.emplace_back(a, a + 1, a + 4, a + 3);
        }
    return m;
}

TriangleMesh triangleAt(const Vec3& a, const Vec3& b, const Vec3& c) {
    TriangleMesh t;
    t.vertices = {a, b, c};
    t.faces = {Tri(0, 1, 2)};
    return t;
}

double minY(const TriangleMesh& m) {
    double y = INFINITY;
    for (const Vec3& v : m.vertices) y = std::min(y, v.y());
    return y;
}

}  // namespace

class TestMerge : public QObject {
    Q_OBJECT

private slots:
    void removesALegReplacedByAnOverlappingAnimalPart() {
        // A wider animal "leg" from y = -0.3 to 1.4: it replaces the base leg and reaches
        // into the seat, so all three conditions hold.
        MergeInputs in = columnBase();
        addAnimal(in, Vec3(-0.3, -0.3, -0.3), Vec3(0.3, 1.4, 0.3), true);
        const MergeResult r = mergeVolumetric(in, coarse());
        const RemovalDecision* d = decisionFor(r, kLeg);
        QVERIFY(d);
        QVERIFY(d->removed);
        QVERIFY(!d->revealsGash);
        QVERIFY(d->adjacentNotOverlapped.empty());
        QVERIFY(!d->revealsBaseCut);  // the animal leg hides the leg's cut under the seat
        QCOMPARE(r.stats.removedBaseSegments, std::vector<int>{kLeg});
        QVERIFY(r.stats.removedBaseVoxels > 0);
        const PrintabilityReport p = printabilityReport(r.mesh);
        QVERIFY(p.topology.closed() && p.topology.manifold());
        QCOMPARE(p.topology.components, 1);
    }

    void keepsALegWithoutACorrespondingAnimalSegment() {  // condition 2
        MergeInputs in = columnBase();
        addAnimal(in, Vec3(-0.3, -0.3, -0.3), Vec3(0.3, 1.4, 0.3), false);
        const MergeResult r = mergeVolumetric(in, coarse());
        QVERIFY(r.stats.removals.empty());
        QVERIFY(r.stats.removedBaseSegments.empty());
    }

    void keepsALegWhosePartnerDoesNotReachTheSeat() {  // condition 3
        // The animal part stops at y = 0.6: removing the leg would leave it hanging apart
        // from the seat (the paper's Fig. 16).
        MergeInputs in = columnBase();
        addAnimal(in, Vec3(-0.3, -0.3, -0.3), Vec3(0.3, 0.6, 0.3), true);
        const MergeResult r = mergeVolumetric(in, coarse());
        const RemovalDecision* d = decisionFor(r, kLeg);
        QVERIFY(d);
        QVERIFY(!d->removed);
        QCOMPARE(d->adjacentNotOverlapped, std::vector<int>{kSeat});
        // The leg is still there: the result spans the base's full height.
        QVERIFY(std::abs(minY(r.mesh) - (-0.3)) < 0.05);
        QCOMPARE(printabilityReport(r.mesh).topology.components, 1);
    }

    void keepsALegOnTheFloorWhosePartnerDoesNotReachIt() {  // condition 4 (support)
        // The animal part overlaps the leg and the seat (conditions 1-3 hold) but ends at
        // y = 0.3, above the floor at y = 0: without the leg the design would stand on
        // nothing (the default chair + dog tipped this way). Band: max(h, 1 % of 2) = 0.02.
        MergeInputs in = columnBase();
        addAnimal(in, Vec3(-0.3, 0.3, -0.3), Vec3(0.3, 1.4, 0.3), true);
        const MergeResult r = mergeVolumetric(in, coarse());
        const RemovalDecision* d = decisionFor(r, kLeg);
        QVERIFY(d);
        QVERIFY(d->adjacentNotOverlapped.empty() && !d->revealsGash && !d->manyToOne);
        QVERIFY(d->removesSupport);
        QVERIFY(!d->removed);
        QVERIFY(std::abs(minY(r.mesh)) < 0.03);  // the leg still carries it
        // Ending 0.01 above the floor (inside the band) the animal reaches it: removed.
        MergeInputs reaching = columnBase();
        addAnimal(reaching, Vec3(-0.3, 0.01, -0.3), Vec3(0.3, 1.4, 0.3), true);
        const MergeResult reached = mergeVolumetric(reaching, coarse());  // decisionFor points into it
        const RemovalDecision* e = decisionFor(reached, kLeg);
        QVERIFY(e);
        QVERIFY(!e->removesSupport);
        QVERIFY(e->removed);
        // A leg along the y axis pointing down (up = -y): the "floor" is the top, y = 2,
        // which the leg does not touch, so nothing is taken away.
        in.up = UpAxis{1, -1};
        const MergeResult pointingDown = mergeVolumetric(in, coarse());
        const RemovalDecision* f = decisionFor(pointingDown, kLeg);
        QVERIFY(f);
        QVERIFY(!f->removesSupport);
    }

    void keepsALegThatHidesAGash() {  // condition 1
        // The leg is a restricted zone (β = 0.05): the animal part is carved where it
        // passes through the leg, and that cut lies inside the leg. Removing the leg would
        // show the cut, so the leg stays.
        VdrLabel restricted;
        restricted.zone = VdrLabel::Zone::Restricted;
        restricted.distance = 0.05;
        MergeInputs in = columnBase(restricted, {});
        addAnimal(in, Vec3(-0.1, 0.3, -0.5), Vec3(0.1, 1.4, 0.5), true);
        const MergeResult r = mergeVolumetric(in, coarse());
        QVERIFY(r.stats.restrictedAnimalVoxels > 0);
        const RemovalDecision* d = decisionFor(r, kLeg);
        QVERIFY(d);
        QVERIFY(d->revealsGash);
        QVERIFY(d->gashVoxels > 0);
        QVERIFY(!d->removed);
    }

    void keepsASegmentWhoseRemovalWouldShowTheBasesOwnCut() {  // condition 1 for the base
        // A slab whose top is one segment and its sides and bottom another (a vase's thin
        // wall: "inside" and "body"). A small animal on the top is paired with the sides and
        // overlaps the top, so conditions 1-3 hold; but removing the sides would leave the
        // voxel boundary between them and the top -- the slab's mid-plane -- as the visible
        // base. The sides stay.
        constexpr int kTop = 2, kSides = 3;
        MergeInputs in;
        in.base = columnBox(Vec3(-0.3, 0, -0.3), Vec3(0.3, 0.1, 0.3), {});
        for (int f = 0; f < in.base.faceCount(); ++f)
            in.baseFaceSegments.push_back(in.base.faceNormal(f).y() > 0.9 ? kTop : kSides);
        in.baseFaceLabels.assign(in.base.faces.size(), VdrLabel{});
        addAnimal(in, Vec3(-0.1, 0.07, -0.1), Vec3(0.1, 0.3, 0.1), true);
        in.correspondences[0] = {{kAnimalPart, kSides}};
        const MergeResult r = mergeVolumetric(in, coarse());
        const RemovalDecision* d = decisionFor(r, kSides);
        QVERIFY(d);
        const double sides = 4 * 0.6 * 0.1 + 0.36;
        qInfo("exposed cut %.4f (the sides' area is %.4f)", d->exposedCutArea, sides);
        QVERIFY(!d->revealsGash && d->adjacentNotOverlapped.empty());
        QVERIFY(d->revealsBaseCut);
        QVERIFY(d->exposedCutArea > 0.4 * sides);  // about the mid-plane (0.5 x 0.5) less the animal (0.2 x 0.2)
        QVERIFY(!d->removed);
        QVERIFY(r.stats.removedBaseSegments.empty());
    }

    void keepsALegWhoseRemovalWouldLeaveAnAnimalPartFloating() {  // the result stays one piece
        // The animal's leg part covers the front half of the base leg from below the floor
        // into the seat, so conditions 1-4 hold and the leg would go. A second animal part
        // holds on to the back of the base leg only (7 voxels from the first): without the
        // leg it would float, as a horse's head did above a rocking chair's removed back.
        MergeInputs alone = columnBase();
        addAnimal(alone, Vec3(-0.3, -0.3, -0.3), Vec3(0.3, 1.4, 0.0), true);
        const MergeResult withoutTheOtherPart = mergeVolumetric(alone, coarse());
        const RemovalDecision* control = decisionFor(withoutTheOtherPart, kLeg);
        QVERIFY(control);
        QVERIFY(control->removed);
        QVERIFY(!control->disconnects);

        MergeInputs in = alone;
        addAnimal(in, Vec3(-0.1, 0.3, 0.15), Vec3(0.1, 0.6, 0.6), false);
        const MergeResult r = mergeVolumetric(in, coarse());
        const RemovalDecision* d = decisionFor(r, kLeg);
        QVERIFY(d);
        QVERIFY(!d->revealsGash && d->adjacentNotOverlapped.empty() && !d->removesSupport && !d->revealsBaseCut);
        QVERIFY(d->disconnects);
        QVERIFY(!d->removed);
        QVERIFY(r.stats.removedBaseSegments.empty());
        QCOMPARE(printabilityReport(r.mesh).topology.components, 1);
    }

    void manualRemovalsNeedNoConditions() {
        MergeInputs in = columnBase();
        addAnimal(in, Vec3(-0.3, 1.2, -0.3), Vec3(0.3, 1.8, 0.3), false);
        in.removeBaseSegments = {kLeg};
        const MergeResult r = mergeVolumetric(in, coarse());
        QCOMPARE(r.stats.removedBaseSegments, std::vector<int>{kLeg});
        QVERIFY(minY(r.mesh) > 0.9);  // the leg is gone
    }

    void noResultVertexInARestrictedZoneBeyondOneVoxel() {
        // The seat is restricted up to 0.15 around it; an animal box crosses the seat.
        VdrLabel restricted;
        restricted.zone = VdrLabel::Zone::Restricted;
        restricted.distance = 0.15;
        MergeInputs in = columnBase({}, restricted);
        addAnimal(in, Vec3(-0.6, 1.3, -0.1), Vec3(0.6, 1.6, 0.1), false);
        const MergeOptions o = coarse();
        const MergeResult r = mergeVolumetric(in, o);
        QVERIFY(r.stats.restrictedAnimalVoxels > 0);
        const ZoneField zones(in.base, in.baseFaceLabels);
        const MeshQuery baseSurface(in.base);
        int offending = 0, restrictedAnimal = 0;
        const double voxel = o.voxelSize;
        for (const Vec3& p : r.mesh.vertices) {
            if (zones.zone(p) >= 0) continue;
            if (baseSurface.closestPoint(p).distance() <= 1.5 * voxel) continue;  // the base's own surface
            ++restrictedAnimal;
            bool nearFree = false;
            for (int axis = 0; axis < 3 && !nearFree; ++axis)
                for (double s : {-1.0, 1.0}) nearFree |= zones.zone(p + s * voxel * Vec3::Unit(axis)) >= 0;
            offending += !nearFree;
        }
        qInfo("%d restricted vertices off the base surface, %d more than a voxel inside the zone", restrictedAnimal, offending);
        QCOMPARE(offending, 0);
    }

    void smoothingOnlyChangesTheSeam() {
        MergeInputs in = columnBase();
        addAnimal(in, Vec3(-0.5, 1.3, -0.1), Vec3(0.5, 1.6, 0.1), false);
        MergeOptions sharp = coarse(), smooth = coarse();
        sharp.smoothingIterations = 0;
        smooth.smoothingIterations = 6;
        const MergeResult a = mergeVolumetric(in, sharp), b = mergeVolumetric(in, smooth);
        QVERIFY(b.stats.seamVoxels > 0);
        const MeshQuery unsmoothed(a.mesh), baseSurface(in.base), animalSurface(in.animals[0]);
        const double voxel = smooth.voxelSize, reach = (smooth.seamWidthVoxels + 2) * voxel;
        int moved = 0, movedOutsideSeam = 0;
        for (const Vec3& p : b.mesh.vertices) {
            if (unsmoothed.closestPoint(p).distance() <= 0.25 * voxel) continue;
            ++moved;
            const bool seam = baseSurface.closestPoint(p).distance() < reach && animalSurface.closestPoint(p).distance() < reach;
            movedOutsideSeam += !seam;
        }
        qInfo("%d of %zu vertices moved by smoothing, %d of them outside the seam", moved, b.mesh.vertices.size(), movedOutsideSeam);
        QVERIFY(moved > 0);
        QCOMPARE(movedOutsideSeam, 0);
    }

    void keepsTheInputPlanesAndEdgesAwayFromTheSeam() {
        // Issue 14, point 8: away from the seam the union is the inputs themselves, flat
        // faces, crisp edges and corners included -- not their voxel copy.
        const MergeInputs in = twoBoxes();
        const MergeOptions o = coarse();
        const MergeResult r = mergeVolumetric(in, o);
        FidelityOptions f;
        f.voxelSize = o.voxelSize;
        // Beyond the smoothing's reach: the seam width, and the voxel the mesher's cells span.
        f.seamVoxels = o.seamWidthVoxels + 1.5;
        const FidelityReport fid = surfaceFidelity(r.mesh, {in.base, in.animals[0]}, f);
        qInfo("snapped %d of %d vertices (%d on edges/corners, %d refused as folds); %d faces measured, "
              "angle p90 %.4f max %.4f deg, distance max %.3g",
              r.stats.snap.snapped, r.mesh.vertexCount(), r.stats.snap.onFeatures, r.stats.snap.folds, fid.measured,
              fid.angleP90, fid.angleMax, fid.distanceMax);
        QVERIFY(fid.measured > r.mesh.faceCount() / 2);
        if (qEnvironmentVariableIsSet("ZM_DEBUG_SNAP")) {
            const MeshQuery qb(in.base), qa(in.animals[0]);
            int shown = 0;
            for (int fi = 0; fi < r.mesh.faceCount() && shown < 30; ++fi) {
                const Vec3 c = r.mesh.faceCentroid(fi);
                const ClosestPoint b = qb.closestPoint(c), a = qa.closestPoint(c);
                const bool ownB = b.distanceSquared < a.distanceSquared;
                const ClosestPoint& own = ownB ? b : a;
                const double other = ownB ? a.distance() : b.distance();
                if (other <= f.seamVoxels * o.voxelSize || own.distance() > o.voxelSize) continue;
                const MeshQuery& q = ownB ? qb : qa;
                const Tri& t = q.faces()[own.face];
                const Vec3 n = (q.vertices()[t[1]] - q.vertices()[t[0]]).cross(q.vertices()[t[2]] - q.vertices()[t[0]]).normalized();
                if (r.mesh.faceNormal(fi).dot(n) > std::cos(M_PI / 180)) continue;
                ++shown;
                const Tri& rt = r.mesh.faces[fi];
                qInfo("face %d %s n=(%.2f %.2f %.2f) in=(%.2f %.2f %.2f)", fi, ownB ? "base" : "animal", r.mesh.faceNormal(fi).x(), r.mesh.faceNormal(fi).y(), r.mesh.faceNormal(fi).z(), n.x(), n.y(), n.z());
                for (int k = 0; k < 3; ++k) {
                    const Vec3 v = r.mesh.vertices[rt[k]] / o.voxelSize;
                    qInfo("   v%d (%.3f %.3f %.3f) d=%.3g", rt[k], v.x(), v.y(), v.z(), q.closestPoint(r.mesh.vertices[rt[k]]).distance() / o.voxelSize);
                }
            }
        }
        QVERIFY2(fid.angleMax < 1.0, qPrintable(QString::number(fid.angleMax)));
        QVERIFY2(fid.distanceMax < 1e-6, qPrintable(QString::number(fid.distanceMax)));
        QVERIFY(r.stats.snap.onFeatures > 0);
        // The base's four corners away from the animal are vertices of the result.
        const MeshQuery result(r.mesh);
        for (const Vec3& corner : {Vec3(-0.413, 0.031, -0.297), Vec3(-0.413, 0.263, 0.305), Vec3(-0.413, 0.031, 0.305),
                                   Vec3(-0.413, 0.263, -0.297)}) {
            double nearest = INFINITY;
            for (const Vec3& v : r.mesh.vertices) nearest = std::min(nearest, (v - corner).norm());
            QVERIFY2(nearest < 1e-6, qPrintable(QString::number(nearest)));
        }
        const PrintabilityReport p = printabilityReport(r.mesh);
        QVERIFY(p.topology.watertight());
        QCOMPARE(p.topology.components, 1);
        QCOMPARE(test::selfIntersectingPairs(r.mesh), 0LL);
        // Today's voxel surface everywhere is what this replaces: it fails the same check.
        MergeOptions voxelOnly = o;
        voxelOnly.snapToInputs = false;
        const FidelityReport before = surfaceFidelity(mergeVolumetric(in, voxelOnly).mesh, {in.base, in.animals[0]}, f);
        qInfo("voxel surface: angle p90 %.2f max %.2f deg, distance max %.3g", before.angleP90, before.angleMax,
              before.distanceMax);
        QVERIFY(before.angleMax > 10 && before.distanceMax > 0.1 * o.voxelSize);
    }

    void snapsOntoACurvedSurface() {
        // A finely tessellated sphere as the base alone: every vertex goes onto it, and the
        // faces follow its facets (the voxel copy is off by a few degrees).
        MergeInputs in;
        const int rings = 96, segments = 192;
        const double radius = 0.5;
        in.base.vertices.emplace_back(0, radius, 0);
        for (int i = 1; i < rings; ++i)
            for (int j = 0; j < segments; ++j) {
                const double th = M_PI * i / rings, ph = 2 * M_PI * j / segments;
                in.base.vertices.emplace_back(radius * std::sin(th) * std::cos(ph), radius * std::cos(th),
                                              radius * std::sin(th) * std::sin(ph));
            }
        in.base.vertices.emplace_back(0, -radius, 0);
        const int last = in.base.vertexCount() - 1;
        auto at = [&](int i, int j) { return 1 + (i - 1) * segments + (j % segments); };
        for (int j = 0; j < segments; ++j) {
            in.base.faces.emplace_back(0, at(1, j + 1), at(1, j));
            in.base.faces.emplace_back(last, at(rings - 1, j), at(rings - 1, j + 1));
            for (int i = 1; i + 1 < rings; ++i) {
                in.base.faces.emplace_back(at(i, j), at(i, j + 1), at(i + 1, j + 1));
                in.base.faces.emplace_back(at(i, j), at(i + 1, j + 1), at(i + 1, j));
            }
        }
        if (in.base.signedVolume() < 0) in.base.flipOrientation();
        in.baseFaceSegments.assign(in.base.faces.size(), kSeat);
        in.baseFaceLabels.assign(in.base.faces.size(), VdrLabel{});
        const MergeOptions o = coarse();
        const MergeResult r = mergeVolumetric(in, o);
        FidelityOptions f;
        f.voxelSize = o.voxelSize;
        const FidelityReport fid = surfaceFidelity(r.mesh, {in.base}, f);
        MergeOptions voxelOnly = o;
        voxelOnly.snapToInputs = false;
        const FidelityReport before = surfaceFidelity(mergeVolumetric(in, voxelOnly).mesh, {in.base}, f);
        qInfo("sphere: %d of %d snapped, angle p90 %.3f max %.3f deg; voxel surface p90 %.3f max %.3f deg",
              r.stats.snap.snapped, r.mesh.vertexCount(), fid.angleP90, fid.angleMax, before.angleP90, before.angleMax);
        QCOMPARE(r.stats.snap.snapped, r.mesh.vertexCount());
        const MeshQuery sphere(in.base);
        for (const Vec3& v : r.mesh.vertices) QVERIFY(sphere.closestPoint(v).distance() < 1e-9);
        // Facets finer than a voxel cannot all be reproduced by one vertex per voxel cell:
        // the faces follow the sphere to within its own facet angle (360° / 192 = 1.875°).
        QVERIFY2(fid.angleP90 < 1.875 && fid.angleP90 < before.angleP90, qPrintable(QString::number(fid.angleP90)));
        QVERIFY(printabilityReport(r.mesh).topology.watertight());
        QCOMPARE(test::selfIntersectingPairs(r.mesh), 0LL);
    }

    void keepsOverlappingPiecesOfOneInputClean() {
        // One base made of two overlapping closed pieces: a post leaning through a seat
        // (the default chair's posts and legs are such pieces). The seat's top goes on
        // inside the post; a snap must never pull a vertex in there, fold or cross a face.
        MergeInputs in;
        in.base = columnBox(Vec3(-0.397, 0.013, -0.389), Vec3(0.403, 0.117, 0.411), {});
        const Vec3 postLo(-0.061, -0.493, -0.047), postHi(0.043, 0.611, 0.057);
        TriangleMesh post = columnBox(postLo, postHi, {});
        const Eigen::Matrix3d lean = Eigen::AngleAxisd(0.7, Vec3::UnitZ()).toRotationMatrix();
        post.transform(lean);
        in.base.append(post);
        in.baseFaceSegments.assign(in.base.faces.size(), kSeat);
        in.baseFaceLabels.assign(in.base.faces.size(), VdrLabel{});
        const MergeOptions o = coarse();
        const MergeResult r = mergeVolumetric(in, o);
        auto box = [](const Vec3& p, const Vec3& lo, const Vec3& hi) {  // signed distance, exact outside
            const Vec3 c = 0.5 * (lo + hi), h = 0.5 * (hi - lo);
            const Vec3 q = (p - c).cwiseAbs() - h;
            return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
        };
        double deepest = 0;
        for (const Vec3& v : r.mesh.vertices) {
            const double d = std::min(box(v, Vec3(-0.397, 0.013, -0.389), Vec3(0.403, 0.117, 0.411)),
                                      box(lean.transpose() * v, postLo, postHi));
            deepest = std::min(deepest, d);
        }
        qInfo("%d snapped (%d on edges/corners), %d refused as buried; deepest vertex %.3f voxels inside",
              r.stats.snap.snapped, r.stats.snap.onFeatures, r.stats.snap.buried, -deepest / o.voxelSize);
        QVERIFY(r.stats.snap.onFeatures > 0);
        QVERIFY2(deepest > -0.5 * o.voxelSize, qPrintable(QString::number(deepest / o.voxelSize)));
        const PrintabilityReport p = printabilityReport(r.mesh);
        QVERIFY(p.topology.watertight());
        QCOMPARE(p.topology.components, 1);
        QCOMPARE(test::selfIntersectingPairs(r.mesh), 0LL);
    }

    void refusesASnapThatWouldFoldAFace() {
        // The centre vertex's closest point lies beyond its own ring: moving it there would
        // turn faces over, so it stays; a surface just above the patch is taken.
        const QuadMesh patch = flatPatch();
        std::vector<int> surface(patch.vertices.size(), -1);
        std::vector<double> weight(patch.vertices.size(), 0.0);
        surface[4] = 0, weight[4] = 1;
        SnapOptions o;
        o.voxelSize = 3;  // so that the 1.6 move is not refused as too far
        const MeshQuery beyond(triangleAt(Vec3(2.6, 0.5, 0), Vec3(3, 0.5, 0), Vec3(2.6, 1.5, 0)));
        SnapStats stats;
        const TriangleMesh kept = snapToSurfaces(patch, {&beyond}, surface, weight, o, &stats);
        QCOMPARE(stats.candidates, 1);
        QCOMPARE(stats.folds, 1);
        QCOMPARE(stats.snapped, 0);
        QVERIFY((kept.vertices[4] - Vec3(1, 1, 0)).norm() == 0);
        for (int fIndex = 0; fIndex < kept.faceCount(); ++fIndex) QVERIFY(kept.faceNormal(fIndex).z() > 0.99);

        const MeshQuery above(triangleAt(Vec3(-5, -5, 0.1), Vec3(5, -5, 0.1), Vec3(0, 5, 0.1)));
        const TriangleMesh moved = snapToSurfaces(patch, {&above}, surface, weight, o, &stats);
        QCOMPARE(stats.snapped, 1);
        QCOMPARE(stats.folds, 0);
        QVERIFY((moved.vertices[4] - Vec3(1, 1, 0.1)).norm() < 1e-12);
    }

    void snapsOnlyAsFarAsTheWeightSaysAndNeverIntoTheSolid() {
        const QuadMesh patch = flatPatch();
        std::vector<int> surface(patch.vertices.size(), 0);
        std::vector<double> weight(patch.vertices.size(), 0.5);
        SnapOptions o;
        o.voxelSize = 1;
        const MeshQuery above(triangleAt(Vec3(-5, -5, 0.2), Vec3(5, -5, 0.2), Vec3(0, 5, 0.2)));
        const TriangleMesh half = snapToSurfaces(patch, {&above}, surface, weight, o);
        for (const Vec3& v : half.vertices) QVERIFY(std::abs(v.z() - 0.1) < 1e-12);
        // A target inside the union (the hidden part of an overlapping piece) is refused.
        o.unionDistance = [](const Vec3& p) { return p.z() > 0.15 ? -1.0 : 0.0; };
        weight.assign(weight.size(), 1.0);
        SnapStats stats;
        const MeshQuery shallow(triangleAt(Vec3(-5, -5, 0.1), Vec3(5, -5, 0.1), Vec3(0, 5, 0.1)));
        snapToSurfaces(patch, {&shallow}, surface, weight, o, &stats);
        QCOMPARE(stats.snapped, 9);
        snapToSurfaces(patch, {&above}, surface, weight, o, &stats);
        QCOMPARE(stats.buried, 9);
        QCOMPARE(stats.snapped, 0);
        surface[0] = 1;  // no such surface
        QVERIFY_THROWS_EXCEPTION(UsageError, snapToSurfaces(patch, {&above}, surface, weight, o));
    }

    void loopSmoothingSubdividesAndStaysClosed() {
        // A cube (8 vertices, 18 edges, 12 triangles): one Loop level gives V + E = 26
        // vertices and 4F = 48 faces; it stays closed and manifold, and shrinks inside
        // the cube (Loop does not interpolate) without collapsing.
        const TriangleMesh cube = columnBox(Vec3(0, 0, 0), Vec3(1, 1, 1), {});
        const TriangleMesh once = loopSubdivide(cube, 1);
        QCOMPARE(once.vertexCount(), 26);
        QCOMPARE(once.faceCount(), 48);
        const PrintabilityReport p = printabilityReport(once);
        QVERIFY(p.topology.watertight());
        QVERIFY2(p.volume > 0.2 && p.volume < 1.0, qPrintable(QString::number(p.volume)));
        const TriangleMesh twice = loopSubdivide(cube, 2);
        QCOMPARE(twice.faceCount(), 192);
        QVERIFY(printabilityReport(twice).volume < p.volume);  // converging towards the limit surface
        QVERIFY_THROWS_EXCEPTION(UsageError, loopSubdivide(cube, 0));
    }

    void fillsSealedAirPocketsAndKeepsRealPieces() {
        // A solid cube with a pocket: the pocket's wall is a smaller cube facing inwards
        // (negative volume). A separate solid box beside it is a real piece, and an open
        // inward-facing patch is not a pocket (no volume to speak of): both stay.
        auto append = [](TriangleMesh& to, const TriangleMesh& m, bool inwards) {
            const int base = to.vertexCount();
            for (const Vec3& v : m.vertices) to.vertices.push_back(v);
            for (Tri t : m.faces) {
                if (inwards) std::swap(t[1], t[2]);
                to.faces.push_back({t[0] + base, t[1] + base, t[2] + base});
            }
        };
        TriangleMesh mesh;
        append(mesh, columnBox(Vec3(0, 0, 0), Vec3(1, 1, 1), {}), false);
        append(mesh, columnBox(Vec3(0.3, 0.3, 0.3), Vec3(0.6, 0.6, 0.6), {}), true);  // the pocket
        append(mesh, columnBox(Vec3(2, 0, 0), Vec3(2.5, 0.5, 0.5), {}), false);        // a real piece
        TriangleMesh openPatch = columnBox(Vec3(4, 0, 0), Vec3(4.2, 0.2, 0.2), {});
        openPatch.faces.resize(2);  // one side only: open
        append(mesh, openPatch, true);
        const double patch = -openPatch.signedVolume();  // what the inward patch adds to the sum
        QCOMPARE(printabilityReport(mesh).topology.components, 4);
        QVERIFY(std::abs(mesh.signedVolume() - (1.0 - 0.027 + 0.125 + patch)) < 1e-9);

        const std::vector<int> filled = fillEnclosedVoids(mesh);
        QCOMPARE(filled, std::vector<int>{12});
        const PrintabilityReport after = printabilityReport(mesh);
        QCOMPARE(after.topology.components, 3);  // cube, box, open patch
        QCOMPARE(mesh.faceCount(), 12 + 12 + 2);
        QVERIFY2(std::abs(after.volume - (1.0 + 0.125 + patch)) < 1e-9, qPrintable(QString::number(after.volume)));
        // Nothing to fill the second time; a mesh that is all pocket (inside out) is left alone.
        QVERIFY(fillEnclosedVoids(mesh).empty());
        TriangleMesh insideOut;
        append(insideOut, columnBox(Vec3(0, 0, 0), Vec3(1, 1, 1), {}), true);
        append(insideOut, columnBox(Vec3(2, 0, 0), Vec3(3, 1, 1), {}), true);
        QVERIFY(fillEnclosedVoids(insideOut).empty());
        QCOMPARE(insideOut.faceCount(), 24);
    }

    void refusesImpossibleInputsBeforeAllocating() {
        MergeInputs in = columnBase();
        MergeOptions o;
        o.voxelSize = 1e-5;  // ~10^15 voxels
        QVERIFY_THROWS_EXCEPTION(UsageError, mergeVolumetric(in, o));
        MergeInputs bad = columnBase();
        addAnimal(bad, Vec3(-0.3, -0.3, -0.3), Vec3(0.3, 1.4, 0.3), true);
        bad.animalFaceSegments[0].pop_back();
        QVERIFY_THROWS_EXCEPTION(UsageError, mergeVolumetric(bad, coarse()));
    }
};

QTEST_GUILESS_MAIN(TestMerge)
#include "test_merge.moc"
