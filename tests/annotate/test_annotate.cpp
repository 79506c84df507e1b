// Automatic annotation: the Rand Index error against hand counts and brute force, the
// upright suggestion on rotated shapes, sliver merging, the skeleton from a curve
// skeleton, bone-heat weights, and the whole pipeline on default-library and real meshes.
#include "TestData.h"

#include "annotate/AutoAnnotate.h"
#include "annotate/BoneHeat.h"
#include "annotate/RandIndex.h"
#include "annotate/SkeletonFromCurve.h"
#include "annotate/UprightEstimate.h"
#include "core/Error.h"
#include "geometry/MeshTopology.h"
#include "library/DefaultLibrary.h"
#include "shape/Reorient.h"
#include "shape/ShapeIO.h"

#include <QtTest>

#include <cmath>
#include <random>
#include <set>

using namespace zm;

namespace {

/// Rand index error by the definition: every pair of faces.
double bruteRandError(const std::vector<int>& a, const std::vector<int>& b, const std::vector<double>* w) {
    double dis = 0, all = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
        for (std::size_t j = i + 1; j < a.size(); ++j) {
            const double wij = w ? (*w)[i] * (*w)[j] : 1.0;
            all += wij;
            if ((a[i] == a[j]) != (b[i] == b[j])) dis += wij;
        }
    return all > 0 ? dis / all : 0;
}

/// A closed tube along +y (radius r, length l, `rings` × `sides` grid) with capped ends.
TriangleMesh tube(double r, double l, int rings, int sides) {
    TriangleMesh m;
    for (int i = 0; i <= rings; ++i)
        for (int k = 0; k < sides; ++k) {
            const double a = 2 * M_PI * k / sides;
            m.vertices.emplace_back(r * std::cos(a), l * i / rings, r * std::sin(a));
        }
    auto at = [&](int i, int k) { return i * sides + (k % sides); };
    for (int i = 0; i < rings; ++i)
        for (int k = 0; k < sides; ++k) {
            m.faces.emplace_back(at(i, k), at(i + 1, k), at(i + 1, k + 1));
            m.faces.emplace_back(at(i, k), at(i + 1, k + 1), at(i, k + 1));
        }
    const int bottom = m.vertexCount(), top = bottom + 1;
    m.vertices.emplace_back(0, 0, 0);
    m.vertices.emplace_back(0, l, 0);
    for (int k = 0; k < sides; ++k) {
        m.faces.emplace_back(bottom, at(0, k), at(0, k + 1));
        m.faces.emplace_back(top, at(rings, k + 1), at(rings, k));
    }
    // Outward orientation check: flip if the volume is negative.
    if (m.signedVolume() < 0) m.flipOrientation();
    return m;
}

}  // namespace

class TestAnnotate : public QObject {
    Q_OBJECT
private slots:
    void randIndexByHandAndBruteForce() {
        // a = {01}{23}, b = {02}{13}: of the 6 pairs only (0,3) and (1,2) agree.
        QVERIFY(std::abs(randIndexError({0, 0, 1, 1}, {0, 1, 0, 1}) - 4.0 / 6.0) < 1e-15);
        QCOMPARE(randIndexError({3, 3, 7, 7, 1}, {0, 0, 5, 5, 2}), 0.0);  // relabelled: identical
        QCOMPARE(randIndexError({1}, {2}), 0.0);
        std::mt19937 rng(1);
        std::uniform_int_distribution<int> seg(0, 4);
        std::uniform_real_distribution<double> area(0.1, 2.0);
        for (int trial = 0; trial < 20; ++trial) {
            std::vector<int> a(60), b(60);
            std::vector<double> w(60);
            for (int i = 0; i < 60; ++i) a[i] = seg(rng), b[i] = seg(rng) % (1 + trial % 4), w[i] = area(rng);
            QVERIFY(std::abs(randIndexError(a, b) - bruteRandError(a, b, nullptr)) < 1e-12);
            QVERIFY(std::abs(randIndexErrorWeighted(a, b, w) - bruteRandError(a, b, &w)) < 1e-12);
        }
        QVERIFY_THROWS_EXCEPTION(UsageError, randIndexError({0, 1}, {0}));
    }

    void uprightRecoversRotatedShapes() {
        // Default-library shapes (all +y up) turned to each of the six axes. The estimate
        // (UprightEstimate.h) favours +y/+z (UprightWeights::axisPrior, fitted on the real
        // benchmark meshes, which follow that convention), so for the other four axes the
        // physical cues must overcome the prior: report every case, require nearly all the
        // conventional ones. With the issue-16 weights 25 of 60 are recovered, 19 of 20
        // conventional; with the earlier stability-gated score and a 0.3 prior it was all 20
        // conventional and >= 45 of 60: the strong prior that lifts the real benchmark from
        // 61 to 68 of 72 costs these synthetic rotations (docs/library-and-kernel.md).
        int right = 0, total = 0, conventionalRight = 0, conventional = 0;
        for (const std::string name : {"vase", "mug", "stool", "table", "lamp", "chair", "armchair", "horse", "cow", "dog"}) {
            const Shape s = makeDefaultShape(name);
            for (int k = 0; k < 6; ++k) {
                const UpAxis target{k / 2, k % 2 ? -1 : 1};
                Shape turned = s;
                rotateShape(turned, rotationBetweenAxes(UpAxis{1, 1}, target));
                const UprightEstimate e = estimateUpright(turned.mesh);
                const bool ok = e.up == target;
                right += ok, ++total;
                if (!ok) {
                    QString why;
                    for (const UprightCandidate& c : e.candidates)
                        why += QString(" %1[st %2 flat %3 fp %4 h %5 = %6]").arg(c.up.toString().c_str()).arg(c.stability, 0, 'f', 2)
                                   .arg(c.flatSupport, 0, 'f', 2).arg(c.footprint, 0, 'f', 2).arg(c.centroidHeight, 0, 'f', 2)
                                   .arg(c.score, 0, 'f', 2);
                    qInfo("%s turned to %s: got %s;%s", name.c_str(), target.toString().c_str(), e.up.toString().c_str(), qPrintable(why));
                }
                if (target.sign > 0 && target.axis != 0) conventionalRight += ok, ++conventional;
            }
        }
        qInfo("%d of %d orientations recovered, %d of %d conventional (+y, +z)", right, total, conventionalRight, conventional);
        QVERIFY(conventionalRight >= conventional - 2);
        QVERIFY(right >= 24);
    }

    void mergeSmallSegmentsMergesIntoTheLongestContact() {
        // A tube cut into rings of faces: 3 big bands and one thin band between band 0 and 1.
        const TriangleMesh m = tube(0.5, 4.0, 40, 16);
        std::vector<int> seg(m.faceCount());
        for (int f = 0; f < m.faceCount(); ++f) {
            const double y = m.faceCentroid(f).y();
            seg[f] = y < 1.0 ? 10 : (y < 1.1 ? 20 : (y < 2.5 ? 30 : 40));
        }
        const std::vector<int> merged = mergeSmallSegments(m, seg, 0.05);
        QCOMPARE(static_cast<int>(std::set<int>(merged.begin(), merged.end()).size()), 3);
        QCOMPARE(merged[0], 0);  // renumbered by first face
        for (int f = 0; f < m.faceCount(); ++f) QVERIFY(merged[f] >= 0 && merged[f] < 3);
        const std::vector<int> kept = mergeSmallSegments(m, seg, 0.0);  // nothing is small: only renumbered
        QCOMPARE(static_cast<int>(std::set<int>(kept.begin(), kept.end()).size()), 4);
        // The thin band (20) went to a neighbour (10 or 30; both boundaries are equal
        // circles), never to the band it does not touch (40).
        auto labelOf = [&](int band) {
            for (int f = 0; f < m.faceCount(); ++f)
                if (seg[f] == band) return merged[f];
            return -1;
        };
        const int thin = labelOf(20);
        QVERIFY(thin == labelOf(10) || thin == labelOf(30));
        QVERIFY(thin != labelOf(40));
    }

    void skeletonFromAStarCurve() {
        // Centre with three arms of 20 points (length 1), plus a 2-point spur of length 0.02.
        cgal::CurveSkeleton c;
        c.points.push_back(Vec3::Zero());
        const Vec3 dirs[] = {Vec3::UnitX(), Vec3::UnitY(), -Vec3::UnitX()};
        for (const Vec3& d : dirs) {
            int prev = 0;
            for (int i = 1; i <= 20; ++i) {
                c.points.push_back(d * i / 20.0);
                const int now = static_cast<int>(c.points.size()) - 1;
                c.edges.emplace_back(prev, now);
                prev = now;
            }
        }
        c.points.push_back(Vec3(0, -0.02, 0));
        c.edges.emplace_back(0, static_cast<int>(c.points.size()) - 1);
        SkeletonFromCurveOptions o;
        o.boneFraction = 0.5;  // D = 2: arms of length 1 → one bone each
        const Skeleton sk = skeletonFromCurve(c, Vec3(0.01, 0, 0), 2.0, o);
        QCOMPARE(sk.boneCount(), 3);  // the spur is pruned
        QVERIFY(sk.joints[0].norm() < 1e-12);  // the root is the branch point
        for (const Bone& b : sk.bones) {
            QCOMPARE(b.parent, 0);
            QVERIFY(std::abs((sk.joints[b.child] - sk.joints[b.parent]).norm() - 1.0) < 1e-9);
        }
        o.boneFraction = 0.25;  // two bones per arm
        QCOMPARE(skeletonFromCurve(c, Vec3::Zero(), 2.0, o).boneCount(), 6);
        QVERIFY_THROWS_EXCEPTION(InputError, skeletonFromCurve(cgal::CurveSkeleton{}, Vec3::Zero(), 1.0));
    }

    void boneHeatOnATube() {
        const TriangleMesh m = tube(0.3, 4.0, 40, 16);
        Skeleton sk;
        sk.joints = {Vec3(0, 0.2, 0), Vec3(0, 2, 0), Vec3(0, 3.8, 0)};
        sk.bones = {{0, 1}, {1, 2}};
        const SkinningWeights W = boneHeatWeights(m, sk);
        QCOMPARE(W.rows(), static_cast<Eigen::Index>(m.vertexCount()));
        QCOMPARE(W.cols(), Eigen::Index(2));
        for (int i = 0; i < m.vertexCount(); ++i) {
            QVERIFY(std::abs(W.row(i).sum() - 1) < 1e-9);
            QVERIFY(W.row(i).minCoeff() >= 0);
            const double y = m.vertices[i].y();
            if (y < 1.0) QVERIFY2(W(i, 0) > 0.9, qPrintable(QString::number(W(i, 0))));
            if (y > 3.0) QVERIFY(W(i, 1) > 0.9);
        }
        // Smooth across the joint: both bones share the vertices near y = 2.
        int shared = 0;
        for (int i = 0; i < m.vertexCount(); ++i)
            if (std::abs(m.vertices[i].y() - 2) < 0.15) shared += W(i, 0) > 0.2 && W(i, 1) > 0.2;
        QVERIFY(shared > 0);
        // Bone 1 invisible everywhere: all weight goes to bone 0.
        const Vec3 j1 = sk.joints[1];
        const SkinningWeights V = boneHeatWeights(m, sk, [&](const Vec3&, const Vec3& b) { return b.y() > j1.y() + 1e-9; });
        QVERIFY(V.col(0).minCoeff() > 0.5);
        QVERIFY_THROWS_EXCEPTION(UsageError, boneHeatWeights(m, Skeleton{}));
    }

    void annotatesADefaultAnimal() {
        Shape s = makeDefaultShape("dog");
        s.faceSegments.clear();
        s.annotations = ShapeAnnotations{};
        s.annotations.role = ShapeRole::Animal;
        const TopologyReport topo = analyzeTopology(s.mesh);
        const AnnotateReport r = annotateShape(s);
        QVERIFY(r.upEstimated);
        QVERIFY2(r.upright.margin >= 0 && r.upright.margin <= 4, qPrintable(QString::number(r.upright.margin)));
        QCOMPARE(static_cast<int>(s.faceSegments.size()), s.mesh.faceCount());
        QVERIFY(r.segments >= 2);
        QCOMPARE(static_cast<int>(s.segmentIds().size()), r.segments);
        QCOMPARE(static_cast<int>(s.annotations.segments.size()), r.segments);
        QVERIFY(checkShapeConsistency(s, "dog").size() <= 1);
        if (topo.watertight() && topo.components == 1) {
            QVERIFY2(r.rigged, r.rigMessage.c_str());
            const auto& W = s.annotations.lbs->weights;
            QCOMPARE(W.rows(), static_cast<Eigen::Index>(s.mesh.vertexCount()));
            QCOMPARE(W.cols(), static_cast<Eigen::Index>(s.annotations.lbs->skeleton.boneCount()));
            QVERIFY(r.bones >= 4);
            for (Eigen::Index i = 0; i < W.rows(); ++i) QVERIFY(std::abs(W.row(i).sum() - 1) < 1e-9);
        } else {
            QVERIFY(!r.rigged);
            QVERIFY(r.rigMessage.find("closed") != std::string::npos);
        }
    }

    // Above maxDirectFaces the annotation runs on a decimated proxy and is carried back
    // (issue 8: a 2 M-face mesh must not take unbounded time). The dog at a low threshold
    // stands in for a huge mesh: every face gets a segment, the weights cover every vertex,
    // and the segmentation agrees with the direct one (Rand Index error, RandIndex.h).
    void annotatesALargeMeshThroughAProxy() {
        Shape direct = makeDefaultShape("dog");
        direct.faceSegments.clear();
        direct.annotations = ShapeAnnotations{};
        direct.annotations.role = ShapeRole::Animal;
        Shape viaProxy = direct;
        annotateShape(direct);
        AnnotateOptions o;
        o.maxDirectFaces = direct.mesh.faceCount() / 4;
        o.proxyFaces = direct.mesh.faceCount() / 6;
        const AnnotateReport r = annotateShape(viaProxy, o);
        QVERIFY(r.proxyFaces > 0 && r.proxyFaces <= o.proxyFaces + 10);
        QCOMPARE(static_cast<int>(viaProxy.faceSegments.size()), viaProxy.mesh.faceCount());
        QVERIFY(r.segments >= 2);
        QCOMPARE(static_cast<int>(viaProxy.segmentIds().size()), r.segments);
        const double error = randIndexError(direct.faceSegments, viaProxy.faceSegments);
        qInfo("dog %d faces via a %d-face proxy: %d segments (direct %d), Rand Index error %.3f, proxy %.2f s",
              viaProxy.mesh.faceCount(), r.proxyFaces, r.segments, static_cast<int>(direct.segmentIds().size()), error,
              r.proxySeconds);
        QVERIFY2(error < 0.25, qPrintable(QString::number(error)));
        if (r.rigged) {
            const auto& W = viaProxy.annotations.lbs->weights;
            QCOMPARE(W.rows(), static_cast<Eigen::Index>(viaProxy.mesh.vertexCount()));
            for (Eigen::Index i = 0; i < W.rows(); ++i) QVERIFY(std::abs(W.row(i).sum() - 1) < 1e-9);
        }
    }

    void openMeshGetsAClearMessage() {
        Shape s;
        s.name = "open";
        s.mesh = tube(0.3, 2.0, 10, 12);
        s.mesh.faces.resize(s.mesh.faceCount() - 12);  // drop one cap
        s.annotations.role = ShapeRole::Animal;
        const AnnotateReport r = annotateShape(s);
        QVERIFY(!r.rigged);
        QVERIFY2(r.rigMessage.find("closed") != std::string::npos && r.rigMessage.find("boundary edge") != std::string::npos,
                 r.rigMessage.c_str());
        QVERIFY(s.annotations.ffd.has_value());  // an animal still gets a deformer
        QVERIFY(s.segmented());
    }

    void annotatesARealUnlabelledMesh() {
        ZM_REQUIRE_SHARED_DATA();
        LoadedShape l = loadShape(zmtest::sharedPath("unlabeled/fish/fish_low_resolution.obj"));
        l.shape.annotations.role = ShapeRole::Animal;
        const AnnotateReport r = annotateShape(l.shape);
        qInfo("fish: %d segments, rigged %d (%d bones) %s; %.1f s + %.1f s + %.1f s", r.segments, int(r.rigged), r.bones,
              r.rigMessage.c_str(), r.segmentSeconds, r.skeletonSeconds, r.weightsSeconds);
        // At CGAL's default smoothing (0.26) the graph cut makes this coarse mesh (1886 faces)
        // one segment; the retry with half the smoothing finds body, tail and fins.
        QVERIFY2(r.segments >= 3, qPrintable(QString::number(r.segments)));
        QVERIFY(r.smoothing < 0.26);
        QCOMPARE(static_cast<int>(l.shape.segmentIds().size()), r.segments);
        bool said = false;
        for (const std::string& m : r.messages) said = said || m.find("used " ) != std::string::npos;
        QVERIFY(said);
        QVERIFY(r.rigged || !r.rigMessage.empty());
    }

    void openSheetGetsAClearMessage() {
        // A flat open grid: no inward ray meets the surface, the SDF is undefined.
        Shape s;
        s.name = "sheet";
        const int n = 12;
        for (int i = 0; i <= n; ++i)
            for (int k = 0; k <= n; ++k) s.mesh.vertices.emplace_back(i / double(n), 0.0, k / double(n));
        for (int i = 0; i < n; ++i)
            for (int k = 0; k < n; ++k) {
                const int a = i * (n + 1) + k, b = a + 1, c = a + n + 1, d = c + 1;
                s.mesh.faces.push_back({a, b, d});
                s.mesh.faces.push_back({a, d, c});
            }
        AnnotateOptions o;
        o.up = UpAxis{1, 1};
        try {
            annotateShape(s, o);
            QFAIL("an open sheet was segmented");
        } catch (const InputError& e) {
            const std::string what = e.what();
            QVERIFY2(what.rfind("sheet: ", 0) == 0 && what.find("shape diameter is undefined") != std::string::npos, e.what());
        }
    }

    void inwardFacingMeshIsSegmentedLikeTheOutwardOne() {
        Shape out;
        out.name = "out";
        out.mesh = tube(0.3, 2.0, 10, 12);
        // A thick bulb on one end so that the SDF has two levels.
        for (Vec3& v : out.mesh.vertices)
            if (v.y() > 1.2) v = Vec3(v.x() * 3, v.y(), v.z() * 3);
        Shape in = out;
        for (Tri& t : in.mesh.faces) std::swap(t[1], t[2]);
        AnnotateOptions o;
        o.up = UpAxis{1, 1};
        const AnnotateReport ro = annotateShape(out, o), ri = annotateShape(in, o);
        QVERIFY(!ro.sdfFlipped);
        QVERIFY(ri.sdfFlipped);
        QVERIFY(ro.segments >= 2);
        QCOMPARE(ri.segments, ro.segments);
        QVERIFY(randIndexError(in.faceSegments, out.faceSegments) < 1e-9);
    }

    void realOpenMeshesAreSegmentedOrRefusedClearly() {
        ZM_REQUIRE_SHARED_DATA();
        // The alligator is an open surface (433 boundary edges); beetle open + 2 components.
        for (const char* file : {"unlabeled/common/alligator.obj", "unlabeled/common/beetle.obj"}) {
            LoadedShape l = loadShape(zmtest::sharedPath(file));
            l.shape.annotations.role = ShapeRole::Animal;
            AnnotateOptions o;
            o.up = UpAxis{1, 1};
            try {
                const AnnotateReport r = annotateShape(l.shape, o);
                qInfo("%s: %d segments (smoothing %.3g), rigged %d: %s", file, r.segments, r.smoothing, int(r.rigged),
                      r.rigMessage.c_str());
                QVERIFY(r.segments >= 1);
                QCOMPARE(static_cast<int>(l.shape.faceSegments.size()), l.shape.mesh.faceCount());
                QVERIFY(!r.rigged);
                QVERIFY(r.rigMessage.find("boundary edge") != std::string::npos);
            } catch (const InputError& e) {
                qInfo("%s: %s", file, e.what());
                QVERIFY2(std::string(e.what()).find("shape diameter") != std::string::npos, e.what());
            }
        }
    }

    void segmentsABenchmarkModelLikeAHuman() {
        ZM_REQUIRE_SHARED_DATA();
        // A chair (101): the SDF segmentation must be clearly closer to the human one than an
        // unsegmented mesh is (Rand Index error; Chen et al. 2009).
        LoadedShape l = loadShape(zmtest::sharedPath("benchmark/101.off"));
        const std::vector<int> human = l.shape.faceSegments;
        AnnotateOptions o;
        o.up = UpAxis{1, 1};
        o.rig = false;
        annotateShape(l.shape, o);
        const double err = randIndexError(l.shape.faceSegments, human);
        const double none = randIndexError(std::vector<int>(human.size(), 0), human);
        qInfo("chair 101: Rand Index error %.3f (one segment: %.3f)", err, none);
        QVERIFY(err < none / 1.5);
        QVERIFY(err < 0.45);  // measured 0.377; the benchmark's chairs average 0.35 (docs/library-and-kernel.md)
    }
};

QTEST_APPLESS_MAIN(TestAnnotate)
#include "test_annotate.moc"
