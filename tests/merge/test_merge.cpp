// The removals and the volumetric merge (Section 7.3, merge/VolumetricMerge.h) on shapes
// built for each case: a column base (a "leg" under a "seat") and box animals placed to
// make each of the three removal conditions hold or fail; the VDR cut; seam-only smoothing.
#include "geometry/MeshTopology.h"
#include "merge/LoopSmoothing.h"
#include "merge/Printability.h"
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
