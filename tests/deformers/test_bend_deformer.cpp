// The example "bend" deformer (plugins/example-bend), compiled here against the in-tree SDK,
// checked on a few vertices whose deformed positions are computed by hand, and the SDK 1.3
// DeformerBlock reader it parses its annotation block with. Its out-of-tree build against
// the installed package is packaging/package-test.sh.
#include "BendDeformer.h"

#include <zoomorph/sdk/DeformerBlock.h>

#include <QtTest>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

using zm::example::BendDeformer;
using V = Eigen::Vector3d;

namespace {

/// Bounding box x ∈ [0, 2], y, z ∈ [−0.2, 0.2] (so the spine is the x axis through the
/// origin: rest handles (0,0,0), (1,0,0), (2,0,0)), plus three probes.
const std::vector<V> kVertices = {
    {0, -0.2, -0.2}, {2, 0.2, 0.2},  // the box corners
    {2, 0.1, 0},                     // at the last handle, 0.1 above the spine
    {0.5, 0, 0.2},                   // halfway along the first segment, beside the spine
    {0.5, 0.2, 0},                   // halfway along the first segment, above the spine
};

struct Bound {
    BendDeformer deformer;
    std::string block;
    explicit Bound(std::string blockText = R"({"type":"bend","axis":"x","handles":3})") : block(std::move(blockText)) {
        zm::sdk::AnimalRig rig;
        rig.restMesh.vertices = {kVertices.data(), kVertices.size()};
        rig.deformerBlock = block;
        deformer.bind(rig, zm::sdk::defaultsOf(deformer.parameters()));
    }
    std::vector<V> deform(const std::vector<V>& handles) {
        std::vector<V> out;
        deformer.deform({handles.data(), handles.size()}, out);
        return out;
    }
    bool valid(const std::vector<V>& handles) const { return deformer.valid({handles.data(), handles.size()}); }
};

bool near(const V& a, const V& b, double tol = 1e-12) { return (a - b).norm() < tol; }

std::string bindError(const std::string& block) {
    try {
        Bound b(block);
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return {};
}

}  // namespace

class TestBendDeformer : public QObject {
    Q_OBJECT
private slots:
    void restHandlesLieOnTheAxis() {
        Bound b;
        const std::vector<V> h = b.deformer.restHandles();
        QCOMPARE(h.size(), std::size_t(3));
        QVERIFY(near(h[0], V(0, 0, 0)));
        QVERIFY(near(h[1], V(1, 0, 0)));
        QVERIFY(near(h[2], V(2, 0, 0)));
        const auto edges = b.deformer.handleEdges();
        QCOMPARE(edges.size(), std::size_t(2));
        QCOMPARE(edges[0], (std::array<int, 2>{0, 1}));
        QCOMPARE(edges[1], (std::array<int, 2>{1, 2}));
    }

    void restHandlesReproduceTheMesh() {
        Bound b;
        const std::vector<V> out = b.deform(b.deformer.restHandles());
        for (std::size_t i = 0; i < kVertices.size(); ++i) QVERIFY(near(out[i], kVertices[i]));
    }

    void bendingTheLastSegmentUpRotatesWhatHangsOnIt() {
        // The last handle from (2,0,0) to (1,1,0): segment 1 turns from +x to +y (90° about z),
        // segment 0 stays. Handle rotations: J0 = I, J1 = Rz(45°), J2 = Rz(90°).
        Bound b;
        const std::vector<V> out = b.deform({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}});
        // (2, 0.1, 0): t = 2 (u = 1 on segment 1), offset (0, 0.1, 0) turned by Rz(90°) = (−0.1, 0, 0).
        QVERIFY(near(out[2], V(0.9, 1, 0)));
        // (0.5, 0, 0.2): u = 0.5 on segment 0, rotation Rz(22.5°) leaves an offset along z alone.
        QVERIFY(near(out[3], V(0.5, 0, 0.2)));
        // (0.5, 0.2, 0): offset (0, 0.2, 0) turned by Rz(22.5°).
        const double a = std::numbers::pi / 8;
        QVERIFY(near(out[4], V(0.5 - 0.2 * std::sin(a), 0.2 * std::cos(a), 0)));
    }

    void stretchingMovesAlongTheSpine() {
        // Handles (0,0,0), (1.5,0,0), (3,0,0): every point's spine parameter keeps, x scales by 1.5,
        // the offsets keep their length (the spine stretches, the cross-section does not).
        Bound b;
        const std::vector<V> out = b.deform({{0, 0, 0}, {1.5, 0, 0}, {3, 0, 0}});
        QVERIFY(near(out[2], V(3, 0.1, 0)));
        QVERIFY(near(out[4], V(0.75, 0.2, 0)));
    }

    void aRigidMotionMovesTheAnimalRigidly() {
        Bound b;
        // A rotation about an axis across the spine (a twist about the spine itself has no
        // handle positions that show it) and a translation.
        const Eigen::Matrix3d r = Eigen::AngleAxisd(0.7, V(0, 0.6, 0.8)).toRotationMatrix();
        const V t(0.4, -1, 2);
        std::vector<V> h = b.deformer.restHandles();
        for (V& p : h) p = r * p + t;
        const std::vector<V> out = b.deform(h);
        for (std::size_t i = 0; i < kVertices.size(); ++i) QVERIFY(near(out[i], r * kVertices[i] + t, 1e-9));
    }

    void validRefusesAbsurdHandles() {
        Bound b;
        QVERIFY(b.valid(b.deformer.restHandles()));
        QVERIFY(b.valid({{0, 0, 0}, {1, 0, 0}, {1.7, 0.7, 0}}));   // a 45° bend: fine
        QVERIFY(!b.valid({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}));      // 90° > the default 75°
        QVERIFY(!b.valid({{0, 0, 0}, {1, 0, 0}, {4, 0, 0}}));      // a segment 3× its rest length
        QVERIFY(!b.valid({{0, 0, 0}, {1, 0, 0}, {1.1, 0, 0}}));    // a segment collapsed to a tenth
        QVERIFY(!b.valid({{0, 0, 0}, {1, 0, 0}, {0, 0, 0}}));      // folded back on itself
        const double nan = std::numeric_limits<double>::quiet_NaN();
        QVERIFY(!b.valid({{0, 0, 0}, {1, 0, 0}, {nan, 0, 0}}));
        QVERIFY(!b.valid({{0, 0, 0}, {1, 0, 0}}));                 // wrong handle count
    }

    void fitFindsATranslatedAndStretchedSpine() {
        // Targets: where a translated, stretched spine puts every probe. The linearised fit is
        // exact for that (no rotation), so it recovers the handles.
        Bound b;
        const std::vector<V> truth = {{0.5, 1, 0}, {2, 1, 0}, {3.5, 1, 0}};
        const std::vector<V> targets = b.deform(truth);
        const std::vector<int> ids = {0, 1, 2, 3, 4};
        std::vector<V> fitted;
        QVERIFY(b.deformer.fitHandles(ids, targets, b.deformer.restHandles(), {}, fitted));
        QCOMPARE(fitted.size(), std::size_t(3));
        for (int h = 0; h < 3; ++h) QVERIFY2(near(fitted[h], truth[h], 0.02), qPrintable(QString::number((fitted[h] - truth[h]).norm())));
        // A pinned handle keeps its initial position.
        QVERIFY(b.deformer.fitHandles(ids, targets, b.deformer.restHandles(), {true, false, false}, fitted));
        QVERIFY(near(fitted[0], V(0, 0, 0)));
        QVERIFY(!b.deformer.fitHandles({99}, {V::Zero()}, b.deformer.restHandles(), {}, fitted));  // no such vertex
    }

    void autoAxisAndHandleCountComeFromTheBlock() {
        Bound b(R"({"type":"bend","handles":7})");
        QCOMPARE(b.deformer.axis(), 0);  // the box is longest along x
        QCOMPARE(b.deformer.restHandles().size(), std::size_t(7));
    }

    void badBlocksAreRefusedWithTheKey() {
        QVERIFY(bindError(R"({"type":"bend","axis":"w"})").find("deformer.axis") != std::string::npos);
        QVERIFY(bindError(R"({"type":"bend","handles":2})").find("deformer.handles") != std::string::npos);
        QVERIFY(bindError(R"({"type":"bend","handles":4.5})").find("deformer.handles") != std::string::npos);
        QVERIFY(bindError(R"({"type":"bend","spine":3})").find("unknown key \"spine\"") != std::string::npos);
        QVERIFY(bindError(R"({"type":"bend",)").find("deformer") != std::string::npos);
        QVERIFY(bindError("").find("no \"deformer\" block") != std::string::npos);
        QVERIFY(bindError(R"({"type":"bend","x-note":"kept"})").empty());  // extensions are allowed
    }

    void deformerBlockReadsFlatObjects() {
        // (A plain literal: moc misreads backslashes inside raw strings.)
        const zm::sdk::DeformerBlock b(" {\"type\":\"bend\", \"s\":\"a\\\"b\\u00e9\", \"n\":-2.5e1, \"on\":true, "
                                       "\"off\":false, \"z\":null, \"v\":[1, 2.5, -3]} ");
        QCOMPARE(b.string("type", ""), std::string("bend"));
        QCOMPARE(b.string("s", ""), std::string("a\"b\xc3\xa9"));
        QCOMPARE(b.number("n", 0), -25.0);
        QVERIFY(b.boolean("on", false));
        QVERIFY(!b.boolean("off", true));
        QCOMPARE(b.numbers("v"), (std::vector<double>{1, 2.5, -3}));
        QCOMPARE(b.number("missing", 4.0), 4.0);
        QVERIFY_THROWS_EXCEPTION(std::runtime_error, b.number("s", 0));  // a string, not a number
        QVERIFY_THROWS_EXCEPTION(std::runtime_error, zm::sdk::DeformerBlock(R"({"a":{"b":1}})"));
        QVERIFY_THROWS_EXCEPTION(std::runtime_error, zm::sdk::DeformerBlock(R"({"a":1,"a":2})"));
        QVERIFY_THROWS_EXCEPTION(std::runtime_error, zm::sdk::DeformerBlock(R"({"a":inf})"));
        QVERIFY_THROWS_EXCEPTION(std::runtime_error, zm::sdk::DeformerBlock(R"({"a":1} x)"));
    }
};

QTEST_APPLESS_MAIN(TestBendDeformer)
#include "test_bend_deformer.moc"
