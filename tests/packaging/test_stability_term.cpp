// The example stability term (plugins/example-stability) on boxes whose centre of mass
// and support polygon are known by hand.
#include "StabilityTerm.h"

#include <zoomorph/sdk/Plugin.h>

#include <QtTest>

#include <array>
#include <cmath>
#include <limits>
#include <memory>

// The plugin's entry points (Plugin.cpp, compiled in).
extern "C" const char* zoomorph_plugin_interface();
extern "C" int zoomorph_plugin_register(zm::sdk::PluginRegistrar*, int, int);

namespace {

using Eigen::Vector3d;

struct Mesh {
    std::vector<Vector3d> vertices;
    std::vector<Eigen::Vector3i> faces;

    /// Appends the closed axis-aligned box [lo, hi], faces outward.
    Mesh& box(const Vector3d& lo, const Vector3d& hi) {
        const int o = static_cast<int>(vertices.size());
        for (int i = 0; i < 8; ++i)
            vertices.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
        const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                 {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
        for (const auto& q : quads) {
            faces.emplace_back(o + q[0], o + q[1], o + q[2]);
            faces.emplace_back(o + q[0], o + q[2], o + q[3]);
        }
        return *this;
    }
    Mesh& flipped() {
        for (auto& f : faces) std::swap(f[1], f[2]);
        return *this;
    }
    /// Cyclic permutation of coordinates (x, y, z) -> (z, x, y): the y-up box becomes z-up.
    Mesh& yUpToZUp() {
        for (auto& v : vertices) v = Vector3d(v.z(), v.x(), v.y());
        return *this;
    }
    zm::sdk::MeshView view() const { return {{vertices.data(), vertices.size()}, {faces.data(), faces.size()}}; }
};

/// Only what the stability term reads: the deformed proxies and the scene diagonal.
class StabilityContext final : public zm::sdk::EvaluationContext {
public:
    Mesh base, animal;
    double diagonal = 10;
    zm::sdk::SalientVisibility visibility;

    zm::sdk::MeshView animalRest() override { return animal.view(); }
    zm::sdk::MeshView animalDeformed() override { return animal.view(); }
    zm::sdk::ArrayView<Vector3d> animalVertexNormals() override { return {}; }
    zm::sdk::Adjacency animalVertexNeighbours() override { return {}; }
    zm::sdk::ArrayView<std::uint8_t> animalFaceSalient() override { return {}; }
    zm::sdk::ArrayView<Vector3d> animalRestHandles() override { return {}; }
    zm::sdk::ArrayView<Vector3d> animalHandles() override { return {}; }
    bool animalDeformationValid() override { return true; }
    double animalGeodesicDiameter() override { return 1; }
    double deformationNormalizer() override { return 1; }
    zm::sdk::MeshView baseRest() override { return base.view(); }
    zm::sdk::MeshView baseDeformed() override { return base.view(); }
    zm::sdk::ArrayView<Vector3d> baseSegmentScales() override { return {}; }
    zm::sdk::ArrayView<std::int8_t> animalVertexZones() override { return {}; }
    zm::sdk::ArrayView<std::uint8_t> animalVertexInsideBase() override { return {}; }
    zm::sdk::ArrayView<double> animalDistanceToBase() override { return {}; }
    zm::sdk::ArrayView<Vector3d> animalDistanceGradient() override { return {}; }
    zm::sdk::ArrayView<int> registrationSamples() override { return {}; }
    double sceneDiagonal() override { return diagonal; }
    Eigen::Vector3d up() override { return Eigen::Vector3d::UnitY(); }
    const zm::sdk::SalientVisibility& salientVisibility() override { return visibility; }
};

class Registrar final : public zm::sdk::PluginRegistrar {
public:
    std::vector<std::unique_ptr<zm::sdk::EnergyTerm>> terms;
    int deformers = 0;
    void addEnergyTerm(std::function<std::unique_ptr<zm::sdk::EnergyTerm>()> f) override { terms.push_back(f()); }
    void addAnimalDeformer(std::function<std::unique_ptr<zm::sdk::AnimalDeformer>()>) override { ++deformers; }
};

bool near(double a, double b, double eps = 1e-12) { return std::abs(a - b) <= eps; }

}  // namespace

using zm::example::StabilityTerm;

class TestStabilityTerm : public QObject {
    Q_OBJECT
    zm::sdk::ParameterValues defaults_ = zm::sdk::defaultsOf(StabilityTerm().parameters());

private slots:
    void standingCubeIsStable() {
        StabilityContext c;
        c.base.box({0, 0, 0}, {1, 1, 1});
        const auto s = zm::example::analyseStability(c, 1, 0.01);
        QVERIFY(s.valid);
        QVERIFY(s.centreOfMass.isApprox(Vector3d(0.5, 0.5, 0.5), 1e-12));
        QCOMPARE(s.groundHeight, 0.0);
        QCOMPARE(s.supportPolygon.size(), std::size_t(4));  // the bottom square
        QCOMPARE(s.distanceOutside, 0.0);
        QCOMPARE(StabilityTerm().evaluate(c, defaults_), 0.0);
    }

    void solidCentroidWeightsByVolume() {
        // 2x2x2 cube (volume 8, centre x = 1) and a unit cube beside it (volume 1, x = 2.5):
        // x = (8·1 + 1·2.5) / 9; the contacts of both span x in [0, 3]: inside.
        StabilityContext c;
        c.base.box({0, 0, 0}, {2, 2, 2});
        c.animal.box({2, 0, 0}, {3, 1, 1});
        const auto s = zm::example::analyseStability(c, 1, 0.01);
        QVERIFY(near(s.centreOfMass.x(), 10.5 / 9));
        QVERIFY(near(s.centreOfMass.y(), (8 * 1.0 + 0.5) / 9));
        QCOMPARE(s.distanceOutside, 0.0);
        // Faces wound inward give the same centre of mass.
        c.animal.flipped();
        QVERIFY(zm::example::analyseStability(c, 1, 0.01).centreOfMass.isApprox(s.centreOfMass, 1e-12));
    }

    void overhangingAnimalTopples() {
        // Unit cube on the ground and an equal cube floating at x in [3, 4]: the centre of
        // mass is at x = 2, one unit beyond the support square x in [0, 1]; L = 10.
        StabilityContext c;
        c.base.box({0, 0, 0}, {1, 1, 1});
        c.animal.box({3, 1, 0}, {4, 2, 1});
        const auto s = zm::example::analyseStability(c, 1, 0.01);
        QVERIFY(near(s.centreOfMass.x(), 2.0));
        QVERIFY(near(s.distanceOutside, 1.0));
        QVERIFY(near(StabilityTerm().evaluate(c, defaults_), 0.1));
        // The energy grows with the distance outside: move the animal one unit further.
        for (auto& v : c.animal.vertices) v.x() += 2;  // centre of mass x = 3: 2 outside
        QVERIFY(near(StabilityTerm().evaluate(c, defaults_), 0.2));
        // ... and scales with the scene: same shape, twice the diagonal -> half the energy.
        c.diagonal = 20;
        QVERIFY(near(StabilityTerm().evaluate(c, defaults_), 0.1));
    }

    void diagonalDistanceToACorner() {
        StabilityContext c;
        c.base.box({0, 0, 0}, {1, 1, 1});
        c.animal.box({3, 1, 3}, {4, 2, 4});  // centre of mass (2, ·, 2): corner (1, 1) at √2
        QVERIFY(near(zm::example::analyseStability(c, 1, 0.01).distanceOutside, std::sqrt(2.0)));
    }

    void contactTolerance() {
        // A second foot 0.05 above the ground: a contact with tolerance 0.1, not with 0.01.
        StabilityContext c;
        c.base.box({0, 0, 0}, {1, 1, 1});
        c.animal.box({3, 0.05, 0}, {4, 1.05, 1});  // centre of mass x = 2
        QVERIFY(near(zm::example::analyseStability(c, 1, 0.01).distanceOutside, 1.0));
        QCOMPARE(zm::example::analyseStability(c, 1, 0.1).distanceOutside, 0.0);
        auto p = defaults_;
        p.set("contact-tolerance", 0.01);  // × L = 10: 0.1
        QCOMPARE(StabilityTerm().evaluate(c, p), 0.0);
        p.set("contact-tolerance", 0.001);
        QVERIFY(near(StabilityTerm().evaluate(c, p), 0.1));
    }

    void upAxisZ() {
        StabilityContext c;
        c.base.box({0, 0, 0}, {1, 1, 1}).yUpToZUp();
        c.animal.box({3, 1, 0}, {4, 2, 1}).yUpToZUp();
        auto p = defaults_;
        p.set("up-axis", 2);
        QVERIFY(near(StabilityTerm().evaluate(c, p), 0.1));
        p.set("up-axis", 1);  // wrong axis: the shape "stands" on its side, differently
        QVERIFY(StabilityTerm().evaluate(c, p) != 0.1);
    }

    void degenerateSupports() {
        // A point and a segment as support polygons.
        using V2 = Eigen::Vector2d;
        QCOMPARE(zm::example::distanceToConvexPolygon({V2(0, 0)}, V2(3, 4)), 5.0);
        QCOMPARE(zm::example::distanceToConvexPolygon({V2(0, 0), V2(2, 0)}, V2(1, 1)), 1.0);
        QCOMPARE(zm::example::distanceToConvexPolygon({V2(0, 0), V2(2, 0)}, V2(1, 0)), 0.0);
        const auto hull = zm::example::convexHull({V2(0, 0), V2(1, 0), V2(2, 0), V2(2, 2), V2(1, 1), V2(0, 2)});
        QCOMPARE(hull.size(), std::size_t(4));  // collinear (1,0) and interior (1,1) dropped
        QCOMPARE(zm::example::distanceToConvexPolygon(hull, V2(1, 1)), 0.0);
        QCOMPARE(zm::example::distanceToConvexPolygon(hull, V2(2, 1)), 0.0);  // on the boundary
        QVERIFY(near(zm::example::distanceToConvexPolygon(hull, V2(3, 1)), 1.0));
    }

    void invalidGeometry() {
        StabilityContext c;
        QCOMPARE(StabilityTerm().evaluate(c, defaults_), 0.0);  // nothing to topple
        c.base.box({0, 0, 0}, {1, 1, 1});
        c.base.vertices[7].x() = std::numeric_limits<double>::quiet_NaN();
        QVERIFY(std::isinf(StabilityTerm().evaluate(c, defaults_)));  // never NaN
    }

    void pluginEntryPoints() {
        QCOMPARE(QByteArray(zoomorph_plugin_interface()), QByteArray(ZOOMORPH_PLUGIN_INTERFACE_ID));
        Registrar r;
        QCOMPARE(zoomorph_plugin_register(&r, ZOOMORPH_SDK_VERSION_MAJOR + 1, 0), 1);  // refuses SDK 2.x
        QCOMPARE(zoomorph_plugin_register(&r, ZOOMORPH_SDK_VERSION_MAJOR, ZOOMORPH_SDK_VERSION_MINOR), 0);
        QCOMPARE(r.terms.size(), std::size_t(1));
        QCOMPARE(r.deformers, 0);
        QCOMPARE(QString::fromStdString(r.terms[0]->id()), QStringLiteral("stability"));
        QVERIFY(!r.terms[0]->deformationOnly());
    }
};

QTEST_APPLESS_MAIN(TestStabilityTerm)
#include "test_stability_term.moc"
