// The design-quality figures (quality/DesignQuality.h) on boxes whose answers can be
// worked out by hand: an animal half inside its base, a slab covering a base's top,
// vertices pushed into restricted zones, T-shaped solids over their post, a rotated copy
// for the normal deviation, and the topology counts.
#include "geometry/MeshTopology.h"
#include "merge/VolumetricMerge.h"
#include "quality/DesignQuality.h"

#include "core/Error.h"

#include <QtTest>

#include <array>
#include <cmath>
#include <map>

using namespace zm;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// An axis-aligned box whose six sides are grids of squares of about `cell` (two
/// triangles each), vertices shared: closed, manifold, outward. Fine grids make the
/// face-centroid area fractions of the quality figures accurate.
TriangleMesh gridBox(const Vec3& lo, const Vec3& hi, double cell) {
    std::array<int, 3> n{};
    for (int a = 0; a < 3; ++a) n[a] = std::max(1, static_cast<int>(std::lround((hi[a] - lo[a]) / cell)));
    TriangleMesh m;
    std::map<std::array<int, 3>, int> index;
    auto vertex = [&](std::array<int, 3> g) {
        auto [it, added] = index.emplace(g, m.vertexCount());
        if (added) {
            Vec3 p;
            for (int a = 0; a < 3; ++a) p[a] = lo[a] + (hi[a] - lo[a]) * g[a] / n[a];
            m.vertices.push_back(p);
        }
        return it->second;
    };
    for (int axis = 0; axis < 3; ++axis)
        for (int side = 0; side < 2; ++side) {
            const int u = (axis + 1) % 3, v = (axis + 2) % 3;  // (u, v, axis) right-handed
            for (int i = 0; i < n[u]; ++i)
                for (int j = 0; j < n[v]; ++j) {
                    auto at = [&](int di, int dj) {
                        std::array<int, 3> g{};
                        g[axis] = side * n[axis];
                        g[u] = i + di;
                        g[v] = j + dj;
                        return vertex(g);
                    };
                    const int a = at(0, 0), b = at(1, 0), c = at(1, 1), d = at(0, 1);
                    if (side == 1) {  // normal +axis: counter-clockwise in (u, v)
                        m.faces.push_back({a, b, c});
                        m.faces.push_back({a, c, d});
                    } else {
                        m.faces.push_back({a, c, b});
                        m.faces.push_back({a, d, c});
                    }
                }
        }
    return m;
}

QualityInputs inputsFor(const TriangleMesh& base, std::vector<TriangleMesh> animals, double voxel) {
    QualityInputs in;
    in.base = base;
    in.baseFaceSegments.assign(base.faces.size(), 0);
    in.baseFaceLabels.assign(base.faces.size(), VdrLabel{});
    in.animals = std::move(animals);
    in.voxelSize = voxel;
    return in;
}

/// The union of base and animals by the project's own merge (no removals, no smoothing).
TriangleMesh mergedResult(const QualityInputs& in, std::vector<int> removeSegments = {}) {
    MergeInputs m;
    m.base = in.base;
    m.baseFaceSegments = in.baseFaceSegments;
    m.baseFaceLabels = in.baseFaceLabels;
    m.animals = in.animals;
    m.removeBaseSegments = std::move(removeSegments);
    MergeOptions o;
    o.voxelSize = in.voxelSize;
    o.smoothingIterations = 0;
    return mergeVolumetric(m, o).mesh;
}

VdrLabel label(VdrLabel::Zone zone, double distance) { return VdrLabel{zone, distance}; }

/// Faces of `m` whose outward normal is `direction` (within about a degree).
std::vector<int> facesFacing(const TriangleMesh& m, const Vec3& direction) {
    std::vector<int> out;
    for (int f = 0; f < m.faceCount(); ++f)
        if (m.faceNormal(f).dot(direction) > 0.9998) out.push_back(f);
    return out;
}

/// A tetrahedron of edge ~size around c: four result vertices at one place.
TriangleMesh tinyTetra(const Vec3& c, double size) {
    TriangleMesh m;
    m.vertices = {c + size * Vec3(1, 1, 1), c + size * Vec3(1, -1, -1), c + size * Vec3(-1, 1, -1), c + size * Vec3(-1, -1, 1)};
    m.faces = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
    return m;
}

int closestVertex(const TriangleMesh& m, const Vec3& p) {
    int best = 0;
    for (int v = 1; v < m.vertexCount(); ++v)
        if ((m.vertices[v] - p).squaredNorm() < (m.vertices[best] - p).squaredNorm()) best = v;
    return best;
}

}  // namespace

class TestDesignQuality : public QObject {
    Q_OBJECT
private slots:
    void boxAnimalHalfInsideKeepsHalfItsSurface() {
        // Animal 1 x 0.5 x 0.5 from x = 0.5 to 1.5 through the unit base: of its 2.5 area,
        // the outer half of the four sides (1.0) and the far end (0.25) stay: 0.5. Faces
        // within a voxel under the base's x = 1 side also count (4 x 0.5 x h = 0.04 → +0.016).
        const double h = 0.02;
        const TriangleMesh base = gridBox(Vec3(0, 0, 0), Vec3(1, 1, 1), 0.02);
        const TriangleMesh animal = gridBox(Vec3(0.5, 0.25, 0.25), Vec3(1.5, 0.75, 0.75), 0.02);
        QualityInputs in = inputsFor(base, {animal}, h);
        // Salient: the half outside, then the deep inside half.
        std::vector<std::uint8_t> outside(animal.faces.size()), deep(animal.faces.size());
        for (int f = 0; f < animal.faceCount(); ++f) {
            outside[f] = animal.faceCentroid(f).x() > 1.0;
            deep[f] = animal.faceCentroid(f).x() < 0.9;
        }
        const TriangleMesh result = mergedResult(in);
        in.animalSalient = {outside};
        DesignQuality q = measureDesignQuality(result, in);
        QVERIFY2(std::abs(q.animalKept - 0.516) < 0.02, qPrintable(QString::number(q.animalKept)));
        QVERIFY2(q.salientKept > 0.97, qPrintable(QString::number(q.salientKept)));
        in.animalSalient = {deep};
        q = measureDesignQuality(result, in);
        QCOMPARE(q.salientKept, 0.0);
        in.animalSalient.clear();
        q = measureDesignQuality(result, in);
        QVERIFY(std::isnan(q.salientKept));
        QCOMPARE(q.pieces, 1);
        QVERIFY(q.closed && q.manifold);
        QCOMPARE(q.intrusion, 0.0);
        QVERIFY(q.seconds >= 0);
    }

    void animalBuriedInARemovedSegmentIsKept() {
        // A thin animal inside the lower half (segment 1) of a column: buried (kept 0)
        // unless the merge removed segment 1, when its whole surface is the result's.
        const double h = 0.02;
        const TriangleMesh base = gridBox(Vec3(-0.3, 0, -0.3), Vec3(0.3, 2, 0.3), 0.05);
        const TriangleMesh animal = gridBox(Vec3(-0.1, 0.2, -0.1), Vec3(0.1, 0.8, 0.1), 0.02);
        QualityInputs in = inputsFor(base, {animal}, h);
        for (int f = 0; f < base.faceCount(); ++f) in.baseFaceSegments[f] = base.faceCentroid(f).y() < 1 ? 1 : 2;
        DesignQuality q = measureDesignQuality(mergedResult(in), in);
        QCOMPARE(q.animalKept, 0.0);
        in.removedBaseSegments = {1};
        const TriangleMesh result = mergedResult(in, {1});
        q = measureDesignQuality(result, in);
        QVERIFY2(q.animalKept > 0.95, qPrintable(QString::number(q.animalKept)));
        QCOMPARE(q.pieces, 2);  // the seat and the animal no longer touch
    }

    void slabOnTheTopCoincidesWithTheFreeSurface() {
        // A slab over the whole top of the unit box, 0.1 down its sides: it covers the top
        // (1), the upper 0.1 of the sides (0.4) and touches a further voxel of them (0.08)
        // out of 6: 0.247. With the top restricted only the 0.48 of the 5 free units: 0.096.
        const double h = 0.02;
        const TriangleMesh base = gridBox(Vec3(0, 0, 0), Vec3(1, 1, 1), 0.02);
        const TriangleMesh slab = gridBox(Vec3(-0.1, 0.9, -0.1), Vec3(1.1, 1.2, 1.1), 0.05);
        QualityInputs in = inputsFor(base, {slab}, h);
        const TriangleMesh result = mergedResult(in);
        DesignQuality q = measureDesignQuality(result, in);
        QVERIFY2(std::abs(q.coincidence - 1.48 / 6) < 0.01, qPrintable(QString::number(q.coincidence)));
        for (int f : facesFacing(base, Vec3::UnitY())) in.baseFaceLabels[f] = label(VdrLabel::Zone::Restricted, kInf);
        q = measureDesignQuality(result, in);
        QVERIFY2(std::abs(q.coincidence - 0.48 / 5) < 0.01, qPrintable(QString::number(q.coincidence)));
        // The slab lies in the restricted zone above the top (the merge was told nothing):
        // its upper vertices are 0.2 = 10 voxels deep.
        QVERIFY(q.intrusion > 0.1);
    }

    void verticesPushedIntoARestrictedZoneIntrude() {
        // The result is the base itself with single vertices moved: 3 voxels up out of the
        // restricted top (counts), half a voxel up (does not), 3 voxels out of a free side
        // (does not), and past a finite-free side's 0.1 by 3 voxels (counts).
        const double h = 0.02;
        const TriangleMesh base = gridBox(Vec3(0, 0, 0), Vec3(1, 1, 1), 0.1);
        QualityInputs in = inputsFor(base, {gridBox(Vec3(3, 0, 0), Vec3(3.5, 0.5, 0.5), 0.1)}, h);
        for (int f : facesFacing(base, Vec3::UnitY())) in.baseFaceLabels[f] = label(VdrLabel::Zone::Restricted, kInf);
        for (int f : facesFacing(base, Vec3::UnitZ())) in.baseFaceLabels[f] = label(VdrLabel::Zone::Free, 0.1);
        TriangleMesh result = base;
        QCOMPARE(measureDesignQuality(result, in).intrusion, 0.0);
        result.vertices[closestVertex(base, Vec3(0.5, 1, 0.5))].y() += 3 * h;
        result.vertices[closestVertex(base, Vec3(0.3, 1, 0.3))].y() += 0.5 * h;
        result.vertices[closestVertex(base, Vec3(0, 0.5, 0.5))].x() -= 3 * h;
        const double n = result.vertexCount();
        QCOMPARE(measureDesignQuality(result, in).intrusion, 1 / n);
        result.vertices[closestVertex(base, Vec3(0.5, 0.5, 1))].z() += 0.1 + 3 * h;
        result.vertices[closestVertex(base, Vec3(0.3, 0.3, 1))].z() += 0.1 - 0.5 * h;  // still within beta
        QCOMPARE(measureDesignQuality(result, in).intrusion, 2 / n);
        // A finite-restricted shell (a wheel's 0.1): 3 voxels out is inside the shell, counts.
        for (int f : facesFacing(base, -Vec3::UnitX())) in.baseFaceLabels[f] = label(VdrLabel::Zone::Restricted, 0.1);
        QCOMPARE(measureDesignQuality(result, in).intrusion, 3 / n);
    }

    void theBoundaryBetweenTwoLabelsIsNotAnIntrusion() {
        // Two unit boxes 1 apart: A restricted all round (Infinite Restricted), B free. The
        // zones meet on the plane x = 1.5 (where the closest face changes from A to B). A
        // cut the merge left half a voxel on A's side of it is not an intrusion, although
        // it is 0.5 deep in A's zone; three voxels on A's side it is.
        const double h = 0.02;
        TriangleMesh base = gridBox(Vec3(0, 0, 0), Vec3(1, 1, 1), 0.25);
        const int facesOfA = base.faceCount();
        base.append(gridBox(Vec3(2, 0, 0), Vec3(3, 1, 1), 0.25));
        QualityInputs in = inputsFor(base, {gridBox(Vec3(5, 0, 0), Vec3(5.5, 0.5, 0.5), 0.1)}, h);
        for (int f = 0; f < facesOfA; ++f) in.baseFaceLabels[f] = label(VdrLabel::Zone::Restricted, kInf);
        TriangleMesh result = base;
        result.append(tinyTetra(Vec3(1.5 - 0.5 * h, 0.5, 0.5), 0.01 * h));
        const double n = result.vertexCount() + 4;
        result.append(tinyTetra(Vec3(1.5 - 3 * h, 0.5, 0.5), 0.01 * h));
        QCOMPARE(measureDesignQuality(result, in).intrusion, 4 / n);
    }

    void aTLeaningOverItsPostTipsOver() {
        // Post 0.2 x 1 x 0.2 at the origin; arm 0.2 thick on top. Arm from x = -0.1 to 2:
        // centre of mass x = 0.084 * 0.95 / 0.124 = 0.64355, 0.54355 outside the post.
        const double h = 0.02;
        const TriangleMesh post = gridBox(Vec3(-0.1, 0, -0.1), Vec3(0.1, 1, 0.1), 0.1);
        TriangleMesh leaning = post;
        leaning.append(gridBox(Vec3(-0.1, 1, -0.1), Vec3(2, 1.2, 0.1), 0.1));
        QualityInputs in = inputsFor(post, {post}, h);
        DesignQuality q = measureDesignQuality(leaning, in);
        QVERIFY(!q.stands);
        QVERIFY2(std::abs(q.standMargin + (0.084 * 0.95 / 0.124 - 0.1)) < 1e-9, qPrintable(QString::number(q.standMargin)));
        QCOMPARE(q.supportPoints, 9);  // the post's 3 x 3 bottom grid
        QCOMPARE(q.pieces, 2);          // two boxes touching along a face share no vertex

        // Symmetric arm: the centre of mass is over the post's centre, 0.1 from its edge;
        // the footprint diagonal is sqrt(2^2 + 0.2^2).
        TriangleMesh balanced = post;
        balanced.append(gridBox(Vec3(-1, 1, -0.1), Vec3(1, 1.2, 0.1), 0.1));
        q = measureDesignQuality(balanced, in);
        QVERIFY(q.stands);
        QVERIFY(std::abs(q.standMargin - 0.1) < 1e-9);
        QVERIFY(std::abs(q.standMarginRelative - 0.1 / std::sqrt(4.04)) < 1e-9);

        // The same leaning T with +z up (rotated +90 degrees about x): still tips over.
        const Eigen::Matrix3d toZ = Eigen::AngleAxisd(M_PI / 2, Vec3::UnitX()).toRotationMatrix();
        TriangleMesh rotated = leaning, rotatedPost = post;
        rotated.transform(toZ);
        rotatedPost.transform(toZ);
        QualityInputs inZ = inputsFor(rotatedPost, {rotatedPost}, h);
        inZ.up = UpAxis{2, 1};
        q = measureDesignQuality(rotated, inZ);
        QVERIFY(!q.stands);
        QVERIFY(std::abs(q.standMargin + 0.54355) < 1e-4);
        // ...and read with the wrong up axis (+y, now horizontal) it lies on its side, stably.
        inZ.up = UpAxis{1, 1};
        QVERIFY(measureDesignQuality(rotated, inZ).standMargin > 0);
    }

    void normalDeviationOfARotatedCopy() {
        // The base itself deviates by 0 degrees. A copy rotated by 2 degrees about the
        // axis (1, 1, 0): the normals of the z sides turn by 2 degrees, those of the x and y
        // sides by acos(cos 2 + (1 - cos 2) / 2) = 1.41; the faces along the edges whose
        // closest input face is on the neighbouring side (about 90 degrees) are under 10 %.
        const double h = 0.02;
        const TriangleMesh base = gridBox(Vec3(0, 0, 0), Vec3(1, 1, 1), 0.05);
        const QualityInputs in = inputsFor(base, {gridBox(Vec3(4, 0, 0), Vec3(4.5, 0.5, 0.5), 0.1)}, h);
        DesignQuality q = measureDesignQuality(base, in);
        QVERIFY(q.normalDeviationP90Degrees < 1e-6);
        QCOMPARE(q.normalDeviationFaces, base.faceCount());
        QCOMPARE(q.newSurfaceFraction, 0.0);
        TriangleMesh rotated = base;
        rotated.transform(Eigen::AngleAxisd(2 * M_PI / 180, Vec3(1, 1, 0).normalized()).toRotationMatrix());
        const Vec3 shift = base.bounds().center() - rotated.bounds().center();
        for (Vec3& v : rotated.vertices) v += shift;
        q = measureDesignQuality(rotated, in);
        QVERIFY2(std::abs(q.normalDeviationP90Degrees - 2.0) < 0.05, qPrintable(QString::number(q.normalDeviationP90Degrees)));
        // Grown by 20 % about its centre (every side 5 voxels out), the copy is new
        // surface: nothing to compare.
        TriangleMesh far = base;
        for (Vec3& v : far.vertices) v = Vec3::Constant(0.5) + 1.2 * (v - Vec3::Constant(0.5));
        q = measureDesignQuality(far, in);
        QVERIFY(q.newSurfaceFraction > 0.99);
        QVERIFY(q.normalDeviationFaces < base.faceCount() / 100);
    }

    void topologyOfOpenAndSeveralPieces() {
        const double h = 0.02;
        const TriangleMesh base = gridBox(Vec3(0, 0, 0), Vec3(1, 1, 1), 0.25);
        const QualityInputs in = inputsFor(base, {base}, h);
        TriangleMesh open = base;
        open.faces.pop_back();
        DesignQuality q = measureDesignQuality(open, in);
        QVERIFY(!q.closed);
        QCOMPARE(q.pieces, 1);
        TriangleMesh two = base;
        TriangleMesh other = base;
        for (Vec3& v : other.vertices) v.x() += 2;
        two.append(other);
        q = measureDesignQuality(two, in);
        QCOMPARE(q.pieces, 2);
        QVERIFY(q.closed && q.manifold);
    }

    void badInputsAreRefused() {
        const TriangleMesh base = gridBox(Vec3(0, 0, 0), Vec3(1, 1, 1), 0.5);
        QualityInputs in = inputsFor(base, {base}, 0.02);
        in.baseFaceLabels.pop_back();
        QVERIFY_THROWS_EXCEPTION(UsageError, measureDesignQuality(base, in));
        in = inputsFor(base, {base}, 0);
        QVERIFY_THROWS_EXCEPTION(UsageError, measureDesignQuality(base, in));
        in = inputsFor(base, {}, 0.02);
        QVERIFY_THROWS_EXCEPTION(UsageError, measureDesignQuality(base, in));
        in = inputsFor(base, {base}, 0.02);
        in.animalSalient = {std::vector<std::uint8_t>(3, 1)};
        QVERIFY_THROWS_EXCEPTION(UsageError, measureDesignQuality(base, in));
        QVERIFY_THROWS_EXCEPTION(UsageError, measureDesignQuality(TriangleMesh{}, inputsFor(base, {base}, 0.02)));
    }

    void summaryNamesEveryFigure() {
        DesignQuality q;
        q.animalKept = 0.625;
        q.coincidence = 0.2;
        q.pieces = 1;
        q.closed = q.manifold = q.stands = true;
        const std::string s = qualitySummary(q);
        QVERIFY2(s.find("animal kept 0.62") != std::string::npos || s.find("animal kept 0.63") != std::string::npos, s.c_str());
        QVERIFY(s.find("salient kept n/a") != std::string::npos);
        QVERIFY(s.find("stands") != std::string::npos && s.find("1 piece,") != std::string::npos);
    }
};

QTEST_APPLESS_MAIN(TestDesignQuality)
#include "test_design_quality.moc"
