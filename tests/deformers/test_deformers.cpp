// Deformers (LBS with skinning-space ARAP, FFD), the shared SDK math (cotangent weights,
// adjacency, best-fit rotation, ARAP energy) and the animal deformation term E_df^a, checked
// against analytic results. The plugin sources are compiled into this test.
#include "AnimalDeformationTerm.h"
#include "FfdDeformer.h"
#include "LbsDeformer.h"
#include "ProceduralMeshes.h"

#include "zoomorph/sdk/math/ArapEnergy.h"
#include "zoomorph/sdk/math/BestFitRotation.h"
#include "zoomorph/sdk/math/CotangentWeights.h"
#include "zoomorph/sdk/math/VertexAdjacency.h"

#include <QtTest>

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

using namespace zm;
using zmtest::viewOf;

namespace {

Eigen::Matrix3d rotationAbout(const Eigen::Vector3d& axis, double angle) {
    return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

double maxDistance(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b) {
    double d = 0;
    for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, (a[i] - b[i]).norm());
    return d;
}

/// An evaluation context with only what E_df^a reads.
class FakeContext final : public sdk::EvaluationContext {
public:
    zmtest::Mesh rest, deformed;
    bool validDeformation = true;
    double normalizer = 1;
    int validCalls = 0;

    sdk::MeshView animalRest() override { return rest.view(); }
    sdk::MeshView animalDeformed() override { return deformed.view(); }
    sdk::ArrayView<Eigen::Vector3d> animalVertexNormals() override { return {}; }
    sdk::Adjacency animalVertexNeighbours() override { return {}; }
    sdk::ArrayView<std::uint8_t> animalFaceSalient() override { return {}; }
    sdk::ArrayView<Eigen::Vector3d> animalRestHandles() override { return {}; }
    sdk::ArrayView<Eigen::Vector3d> animalHandles() override { return {}; }
    bool animalDeformationValid() override {
        ++validCalls;
        return validDeformation;
    }
    double animalGeodesicDiameter() override { return 1; }
    double deformationNormalizer() override { return normalizer; }
    sdk::MeshView baseRest() override { return {}; }
    sdk::MeshView baseDeformed() override { return {}; }
    sdk::ArrayView<Eigen::Vector3d> baseSegmentScales() override { return {}; }
    sdk::ArrayView<std::int8_t> animalVertexZones() override { return {}; }
    sdk::ArrayView<std::uint8_t> animalVertexInsideBase() override { return {}; }
    sdk::ArrayView<double> animalDistanceToBase() override { return {}; }
    sdk::ArrayView<Eigen::Vector3d> animalDistanceGradient() override { return {}; }
    sdk::ArrayView<int> registrationSamples() override { return {}; }
    double sceneDiagonal() override { return 1; }
    Eigen::Vector3d up() override { return Eigen::Vector3d::UnitY(); }
    const sdk::SalientVisibility& salientVisibility() override { return visibility_; }

private:
    sdk::SalientVisibility visibility_;
};

}  // namespace

class TestDeformers : public QObject {
    Q_OBJECT

private slots:
    // ---- SDK math
    void cotangentWeightsOfSquare();
    void cotangentWeightsOfTetrahedron();
    void negativeCotangentWeights();
    void vertexAdjacencyOfSquare();
    void bestFitRotationMatchesSvd();
    void bestFitRotationDegenerate();
    void arapZeroAtRest();
    void arapZeroForRigidMotion();
    void arapStretchedSquare();
    void arapScaledTetrahedron();
    // ---- LBS
    void lbsBindErrors();
    void lbsTranslation();
    void lbsBendsChain();
    void lbsEnergyDecreases();
    void lbsValidity();
    void lbsFitHandles();
    // ---- FFD
    void ffdRestReproduces();
    void ffdTranslation();
    void ffdAffineShear();
    void ffdFitHandles();
    // ---- E_df^a
    void energyTerm();
};

// Square (0,0) (1,0) (1,1) (0,1), faces (0,1,2) (0,2,3): both triangles are right isosceles
// with the right angle at 1 resp. 3. Each side is opposite one 45° angle: w = ½ cot 45° = ½.
// The diagonal (0,2) is opposite the two right angles: w = ½ (cot 90° + cot 90°) = 0.
void TestDeformers::cotangentWeightsOfSquare() {
    const zmtest::Mesh m = zmtest::unitSquare();
    const auto edges = sdk::math::cotangentEdgeWeights(m.view());
    QCOMPARE(edges.size(), std::size_t(5));
    for (const auto& e : edges) {
        const double expected = (e.i == 0 && e.j == 2) ? 0.0 : 0.5;
        QVERIFY2(std::abs(e.w - expected) < 1e-15, qPrintable(QString("edge %1-%2: %3").arg(e.i).arg(e.j).arg(e.w)));
    }
}

// Regular tetrahedron: every angle is 60°, every edge is in two faces: w = ½·2·cot 60° = 1/√3.
void TestDeformers::cotangentWeightsOfTetrahedron() {
    const zmtest::Mesh m = zmtest::regularTetrahedron();
    const auto edges = sdk::math::cotangentEdgeWeights(m.view());
    QCOMPARE(edges.size(), std::size_t(6));
    for (const auto& e : edges) QVERIFY(std::abs(e.w - 1.0 / std::sqrt(3.0)) < 1e-14);
}

// Two obtuse triangles sharing edge (0,1): apexes at (0.5, ±0.1): angle opposite the edge is
// 2·atan(0.5/0.1); cot = (0.1² − 0.5²) / (2·0.5·0.1) = −2.4 per triangle → w = −2.4.
void TestDeformers::negativeCotangentWeights() {
    zmtest::Mesh m{{{0, 0, 0}, {1, 0, 0}, {0.5, 0.1, 0}, {0.5, -0.1, 0}}, {{0, 1, 2}, {1, 0, 3}}};
    auto find01 = [](const std::vector<sdk::math::WeightedEdge>& es) {
        for (const auto& e : es)
            if (e.i == 0 && e.j == 1) return e.w;
        return std::numeric_limits<double>::quiet_NaN();
    };
    using sdk::math::NegativeWeights;
    QVERIFY(std::abs(find01(sdk::math::cotangentEdgeWeights(m.view(), NegativeWeights::Keep)) + 2.4) < 1e-12);
    QVERIFY(std::abs(find01(sdk::math::cotangentEdgeWeights(m.view(), NegativeWeights::Absolute)) - 2.4) < 1e-12);
    QCOMPARE(find01(sdk::math::cotangentEdgeWeights(m.view(), NegativeWeights::ClampToZero)), 0.0);
}

void TestDeformers::vertexAdjacencyOfSquare() {
    const zmtest::Mesh m = zmtest::unitSquare();
    const auto adj = sdk::math::vertexAdjacency(viewOf(m.faces), m.vertices.size());
    QCOMPARE(adj.offsets, (std::vector<int>{0, 3, 5, 8, 10}));
    QCOMPARE(adj.indices, (std::vector<int>{1, 2, 3, 0, 2, 0, 1, 3, 0, 2}));
    QCOMPARE(adj.view().offsets.size, std::size_t(5));
}

void TestDeformers::bestFitRotationMatchesSvd() {
    std::mt19937 rng(7);
    std::normal_distribution<double> g;
    for (int k = 0; k < 2000; ++k) {
        Eigen::Matrix3d S;
        for (int i = 0; i < 9; ++i) S(i) = g(rng);
        if (k % 3 == 0) S *= 1e-6;  // scale does not matter
        if (k % 3 == 1) S *= 1e6;
        const Eigen::Matrix3d R = sdk::math::bestFitRotation(S);
        const Eigen::Matrix3d Rs = sdk::math::bestFitRotationSvd(S);
        QVERIFY(std::abs(R.determinant() - 1) < 1e-12);
        QVERIFY((R * R.transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-12);
        // Same optimum value tr(R S) (the rotation itself may differ only where the optimum
        // is not unique, which random matrices avoid).
        QVERIFY(std::abs((R * S).trace() - (Rs * S).trace()) <= 1e-12 * S.norm());
        QVERIFY2((R - Rs).norm() < 1e-8, qPrintable(QString::number((R - Rs).norm())));
    }
    // A rotation is recovered from S = C Rᵀ with C symmetric positive definite.
    const Eigen::Matrix3d R0 = rotationAbout({1, 2, 3}, 2.5);
    const Eigen::Matrix3d C = Eigen::Vector3d(3, 2, 0.5).asDiagonal();
    QVERIFY((sdk::math::bestFitRotation(C * R0.transpose()) - R0).norm() < 1e-12);
}

void TestDeformers::bestFitRotationDegenerate() {
    using sdk::math::bestFitRotation;
    // S = 0 → identity.
    QCOMPARE(bestFitRotation(Eigen::Matrix3d::Zero()), Eigen::Matrix3d::Identity());
    // Rank 2 (a planar one-ring): unique proper rotation.
    const Eigen::Matrix3d R0 = rotationAbout({0.3, -1, 0.2}, 1.1);
    const Eigen::Matrix3d C2 = Eigen::Vector3d(2, 1, 0).asDiagonal();
    QVERIFY((bestFitRotation(C2 * R0.transpose()) - R0).norm() < 1e-10);
    // A reflection: det S < 0. Best rotation = SVD with the smallest singular column flipped.
    const Eigen::Matrix3d F = Eigen::Vector3d(3, 2, -1).asDiagonal();
    const Eigen::Matrix3d Rf = bestFitRotation(F * R0.transpose());
    QVERIFY(std::abs(Rf.determinant() - 1) < 1e-12);
    QVERIFY((Rf - R0).norm() < 1e-10);  // tr(R F R0ᵀ) is maximal at R = R0: 3 + 2 − 1
    // Rank 1 and equal-singular-value reflections (optimum not unique): any optimal rotation.
    for (const Eigen::Vector3d& sv : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(2, 1, -1)}) {
        const Eigen::Matrix3d S = Eigen::Matrix3d(sv.asDiagonal()) * R0.transpose();
        const Eigen::Matrix3d R = bestFitRotation(S);
        QVERIFY(std::abs(R.determinant() - 1) < 1e-12);
        QVERIFY(std::abs((R * S).trace() - (sdk::math::bestFitRotationSvd(S) * S).trace()) < 1e-12);
    }
}

void TestDeformers::arapZeroAtRest() {
    const zmtest::Mesh m = zmtest::tube(2.0, 0.3, 12, 16);
    const sdk::math::ArapEnergy arap(m.view());
    QCOMPARE(arap.evaluate(m.vertices), 0.0);
}

void TestDeformers::arapZeroForRigidMotion() {
    const zmtest::Mesh m = zmtest::tube(2.0, 0.3, 12, 16);
    const sdk::math::ArapEnergy arap(m.view());
    const Eigen::Matrix3d R = rotationAbout({1, -2, 0.5}, 2.2);
    std::vector<Eigen::Vector3d> moved;
    for (const auto& p : m.vertices) moved.push_back(R * p + Eigen::Vector3d(5, -3, 7));
    const double D = arap.evaluate(moved);
    QVERIFY2(D <= 1e-9 * arap.restScale(), qPrintable(QString("D = %1, scale %2").arg(D).arg(arap.restScale())));
    // Something non-rigid is clearly positive.
    std::vector<Eigen::Vector3d> bent = moved;
    for (auto& p : bent) p.x() += 0.2 * p.y() * p.y();
    QVERIFY(arap.evaluate(bent) > 1e-4 * arap.restScale());
}

// The square scaled by 2 along x. Weights (see cotangentWeightsOfSquare): ½ on the four sides,
// 0 on the diagonal. Each vertex has one x-side and one y-side, e.g. vertex 0:
//   S_0 = ½[(−1,0,0)(−2,0,0)ᵀ + (0,−1,0)(0,−1,0)ᵀ] = diag(1, ½, 0)  → R_0 = I
// (S diagonal and non-negative), likewise for all vertices. Per directed x-side:
//   ½ ‖(2,0,0) − (1,0,0)‖² = ½; the y-sides are unchanged. Two x-sides, each counted from both
// ends: D = 4 · ½ = 2.
void TestDeformers::arapStretchedSquare() {
    const zmtest::Mesh m = zmtest::unitSquare();
    const sdk::math::ArapEnergy arap(m.view());
    std::vector<Eigen::Vector3d> stretched = m.vertices;
    for (auto& p : stretched) p.x() *= 2;
    std::vector<Eigen::Matrix3d> R;
    const double D = arap.evaluate(stretched, nullptr, &R);
    QVERIFY2(std::abs(D - 2.0) < 1e-12, qPrintable(QString::number(D, 'g', 17)));
    for (const auto& r : R) QVERIFY((r - Eigen::Matrix3d::Identity()).norm() < 1e-12);
}

// Regular tetrahedron (edge ℓ = 2√2, ℓ² = 8), uniformly scaled by s = 2 (then rotated and
// moved, which must not matter). w = 1/√3 on all 6 edges; S_i = s Σ_j w e eᵀ is symmetric
// positive definite → R_i = I (in the rotated frame: the rotation). Each of the 12 directed
// edges contributes w ‖s e − e‖² = (s − 1)² ℓ² / √3: D = 12 · 8 / √3 = 96/√3 ≈ 55.4256.
void TestDeformers::arapScaledTetrahedron() {
    const zmtest::Mesh m = zmtest::regularTetrahedron();
    const sdk::math::ArapEnergy arap(m.view());
    const Eigen::Matrix3d R = rotationAbout({0, 1, 1}, 0.7);
    std::vector<Eigen::Vector3d> scaled;
    for (const auto& p : m.vertices) scaled.push_back(R * (2.0 * p) + Eigen::Vector3d(1, 2, 3));
    const double D = arap.evaluate(scaled);
    QVERIFY2(std::abs(D - 96.0 / std::sqrt(3.0)) < 1e-10, qPrintable(QString::number(D, 'g', 17)));
}

void TestDeformers::lbsBindErrors() {
    const zmtest::ChainRig c = zmtest::chainRig(2.0, 0.2, 21, 12, 2);
    auto bindThrows = [](const sdk::AnimalRig& rig, const char* needle) {
        plugins::lbs::LbsDeformer d;
        try {
            d.bind(rig, sdk::defaultsOf(d.parameters()));
        } catch (const std::runtime_error& e) {
            return QString(e.what()).contains(needle);
        }
        return false;
    };
    {
        Eigen::MatrixXd w = c.weights.topRows(c.weights.rows() - 1);
        sdk::AnimalRig rig = c.rig();
        rig.weights = &w;
        QVERIFY(bindThrows(rig, "rows"));
    }
    {
        Eigen::MatrixXd w(c.weights.rows(), 3);
        w << c.weights, Eigen::VectorXd::Zero(c.weights.rows());
        sdk::AnimalRig rig = c.rig();
        rig.weights = &w;
        QVERIFY(bindThrows(rig, "columns"));
    }
    {
        sdk::AnimalRig rig = c.rig();
        rig.joints = {};
        rig.bones = {};
        QVERIFY(bindThrows(rig, "empty"));
    }
    {
        Eigen::MatrixXd w = c.weights;
        w(5, 1) = std::numeric_limits<double>::quiet_NaN();
        sdk::AnimalRig rig = c.rig();
        rig.weights = &w;
        QVERIFY(bindThrows(rig, "NaN"));
    }
    plugins::lbs::LbsDeformer ok;
    ok.bind(c.rig(), sdk::defaultsOf(ok.parameters()));
    QCOMPARE(ok.restHandles().size(), std::size_t(3));
}

void TestDeformers::lbsTranslation() {
    const zmtest::ChainRig c = zmtest::chainRig(4.0, 0.3, 41, 16, 4);
    plugins::lbs::LbsDeformer d;
    d.bind(c.rig(), sdk::defaultsOf(d.parameters()));
    const Eigen::Vector3d t(0.7, -1.3, 2.1);
    std::vector<Eigen::Vector3d> handles = d.restHandles();
    for (auto& h : handles) h += t;
    std::vector<Eigen::Vector3d> out;
    d.deform(viewOf(handles), out);
    QCOMPARE(out.size(), c.mesh.vertices.size());
    double err = 0;
    for (std::size_t i = 0; i < out.size(); ++i) err = std::max(err, (out[i] - (c.mesh.vertices[i] + t)).norm());
    QVERIFY2(err < 1e-12, qPrintable(QString::number(err)));
    // Also from a cold start (no warm start, initial guess only).
    sdk::ParameterValues cold = sdk::defaultsOf(d.parameters());
    cold.set("warm-start", 0);
    plugins::lbs::LbsDeformer d2;
    d2.bind(c.rig(), cold);
    d2.deform(viewOf(handles), out);
    for (std::size_t i = 0; i < out.size(); ++i) QVERIFY((out[i] - (c.mesh.vertices[i] + t)).norm() < 1e-12);
}

// Two bones along x (joints 0, 1, 2 at x = 0, 1, 2), blend ±0.2 around x = 1. Rotating the
// child joint by θ = 60° about the middle joint (z axis): the far part (weight 1 on bone 1)
// must turn by θ about the middle joint, the near part (weight 1 on bone 0) stay where it is.
// Not exactly rigidly: the ARAP optimum spreads the distortion of the blend region over the
// two bones' affine transforms (the cross-sections of both parts flatten slightly; the energy
// is ~10% below the rigid-bones pose), so the per-vertex tolerance is 10% of the tube radius,
// while the parts' centroids and the bend angle are checked tightly.
void TestDeformers::lbsBendsChain() {
    const zmtest::ChainRig c = zmtest::chainRig(2.0, 0.2, 41, 16, 2);
    plugins::lbs::LbsDeformer d;
    sdk::ParameterValues params = sdk::defaultsOf(d.parameters());
    params.set("iterations", 200);
    d.bind(c.rig(), params);
    const double theta = std::numbers::pi / 3;
    const Eigen::Matrix3d Rz = rotationAbout({0, 0, 1}, theta);
    std::vector<Eigen::Vector3d> handles = d.restHandles();
    handles[2] = handles[1] + Rz * (handles[2] - handles[1]);
    std::vector<Eigen::Vector3d> out;
    d.deform(viewOf(handles), out);

    double farErr = 0, nearErr = 0;
    Eigen::Vector3d farCentroid = Eigen::Vector3d::Zero(), farExpected = Eigen::Vector3d::Zero();
    Eigen::Vector3d nearShift = Eigen::Vector3d::Zero();
    int farCount = 0, nearCount = 0;
    for (std::size_t i = 0; i < out.size(); ++i) {
        const Eigen::Vector3d& p = c.mesh.vertices[i];
        if (p.x() >= 1.6) {
            const Eigen::Vector3d expected = handles[1] + Rz * (p - handles[1]);
            farErr = std::max(farErr, (out[i] - expected).norm());
            farCentroid += out[i];
            farExpected += expected;
            ++farCount;
        }
        if (p.x() <= 0.6) {
            nearErr = std::max(nearErr, (out[i] - p).norm());
            nearShift += out[i] - p;
            ++nearCount;
        }
    }
    farCentroid /= farCount;
    farExpected /= farCount;
    nearShift /= nearCount;
    const Eigen::Vector3d dirExpected = farExpected - handles[1], dirNow = farCentroid - handles[1];
    const double angle = theta + std::atan2(dirExpected.cross(dirNow).z(), dirExpected.dot(dirNow));
    qInfo("bend: far-part angle %.4f deg (expected 60), far centroid error %.1e, far max error %.1e, "
          "near centroid shift %.1e, near max displacement %.1e (radius 0.2)",
          angle * 180 / std::numbers::pi, (farCentroid - farExpected).norm(), farErr, nearShift.norm(), nearErr);
    QVERIFY(std::abs(angle - theta) < 0.1 * std::numbers::pi / 180);  // within 0.1 degree
    QVERIFY((farCentroid - farExpected).norm() < 2e-3);
    QVERIFY(nearShift.norm() < 2e-3);
    QVERIFY(farErr < 0.1 * 0.2);
    QVERIFY(nearErr < 0.1 * 0.2);
}

void TestDeformers::lbsEnergyDecreases() {
    const zmtest::ChainRig c = zmtest::chainRig(3.0, 0.25, 31, 12, 3);
    plugins::lbs::SkinningArapSolver solver;
    solver.bind(c.mesh.view(), c.joints, c.bones, c.weights, {});
    std::vector<Eigen::Vector3d> handles = c.joints;
    handles[2] = handles[1] + rotationAbout({0, 1, 1}, 0.8) * (handles[2] - handles[1]);
    handles[3] = handles[2] + rotationAbout({1, 0, 1}, -0.6) * (c.joints[3] - c.joints[2]);
    auto T = solver.initialGuess(viewOf(handles));
    double previous = solver.energy(T);
    for (int it = 0; it < 30; ++it) {
        solver.solve(viewOf(handles), T, 1, 0);
        const double e = solver.energy(T);
        QVERIFY2(e <= previous * (1 + 1e-12) + 1e-15, qPrintable(QString("iteration %1: %2 > %3").arg(it).arg(e).arg(previous)));
        previous = e;
    }
    // The warm start carried over to other joint positions satisfies their constraints exactly.
    std::vector<Eigen::Vector3d> other = c.joints;
    other[3] = other[2] + 1.3 * (rotationAbout({0, 0, 1}, -1.0) * (c.joints[3] - c.joints[2]));
    other[1] += Eigen::Vector3d(0.1, 0.2, -0.1);
    const auto moved = solver.transport(T, viewOf(handles), viewOf(other));
    std::vector<Eigen::Vector3d> viaTransport, viaGuess;
    solver.skin(moved, viaTransport);
    solver.skin(solver.initialGuess(viewOf(other)), viaGuess);
    // The two cap centres are vertices exactly at joints 0 and 3 (weight 1 on the end bones).
    QVERIFY((viaTransport.back() - other[3]).norm() < 1e-12);
    QVERIFY((viaGuess.back() - other[3]).norm() < 1e-12);
    QVERIFY((viaTransport[viaTransport.size() - 2] - other[0]).norm() < 1e-12);
    // Warm start: repeating the same handles converges (the iteration stops early).
    plugins::lbs::LbsDeformer d;
    d.bind(c.rig(), sdk::defaultsOf(d.parameters()));
    std::vector<Eigen::Vector3d> out;
    int last = 0;
    for (int k = 0; k < 60; ++k) {
        d.deform(viewOf(handles), out);
        last = d.lastIterations();
    }
    QVERIFY2(last < 4, qPrintable(QString::number(last)));
}

void TestDeformers::lbsValidity() {
    const zmtest::ChainRig c = zmtest::chainRig(2.0, 0.2, 21, 12, 2);
    plugins::lbs::LbsDeformer d;
    d.bind(c.rig(), sdk::defaultsOf(d.parameters()));  // ±50 %, 100°
    std::vector<Eigen::Vector3d> h = d.restHandles();
    QVERIFY(d.valid(viewOf(h)));
    // Bone 1 stretched by 40 % → valid; by 60 % → invalid; compressed by 60 % → invalid.
    h[2] = {2.4, 0, 0};
    QVERIFY(d.valid(viewOf(h)));
    h[2] = {2.6, 0, 0};
    QVERIFY(!d.valid(viewOf(h)));
    h[2] = {1.4, 0, 0};
    QVERIFY(!d.valid(viewOf(h)));
    // Joint angle: rest angle between the bones is 0°; bending by 90° is valid, by 110° not.
    h = d.restHandles();
    h[2] = h[1] + rotationAbout({0, 0, 1}, 90 * std::numbers::pi / 180) * Eigen::Vector3d(1, 0, 0);
    QVERIFY(d.valid(viewOf(h)));
    h[2] = h[1] + rotationAbout({0, 1, 0}, 110 * std::numbers::pi / 180) * Eigen::Vector3d(1, 0, 0);
    QVERIFY(!d.valid(viewOf(h)));
    // Rigid motions of the whole skeleton are valid.
    h = d.restHandles();
    for (auto& p : h) p = rotationAbout({1, 1, 0}, 2.0) * p + Eigen::Vector3d(3, 0, 1);
    QVERIFY(d.valid(viewOf(h)));
    // Thresholds are parameters.
    sdk::ParameterValues strict = sdk::defaultsOf(d.parameters());
    strict.set("max-joint-angle-change", 45);
    strict.set("max-bone-stretch", 0.1);
    d.bind(c.rig(), strict);
    h = d.restHandles();
    h[2] = h[1] + rotationAbout({0, 0, 1}, 50 * std::numbers::pi / 180) * Eigen::Vector3d(1, 0, 0);
    QVERIFY(!d.valid(viewOf(h)));
    h[2] = {2.15, 0, 0};
    QVERIFY(!d.valid(viewOf(h)));
    h[2] = {2.05, 0, 0};
    QVERIFY(d.valid(viewOf(h)));
    // Wrong count or NaN → invalid.
    h.pop_back();
    QVERIFY(!d.valid(viewOf(h)));
}

// Known deformation of a 3-bone chain (bends at joints 1 and 2); targets = the deformed far
// segment (x >= 2.2, weight 1 on bone 2). The fitted joints must make deform() reproduce the
// targets.
//  (a) joints 0 and 1 pinned at their (true) rest positions: the far segment is determined by
//      joints 2 and 3 → reproduced to 0.1% of the tube radius.
//  (b) only joint 0 pinned: joint 1 is then free and the "as rigid as possible elsewhere" fit
//      spreads the bend over both joints (a lower-energy pose than the known one), so the far
//      segment's placement (centroid) is reproduced but its cross-section, which follows from
//      the ARAP balance and not from the handles directly, differs slightly: 5% of the radius.
void TestDeformers::lbsFitHandles() {
    const zmtest::ChainRig c = zmtest::chainRig(3.0, 0.25, 31, 12, 3);
    plugins::lbs::LbsDeformer d;
    sdk::ParameterValues params = sdk::defaultsOf(d.parameters());
    params.set("iterations", 100);
    // The solver's accuracy: targets weighted high, many iterations, no bone-length pull
    // (the defaults trade accuracy for speed and rigid bones: checked at the end).
    params.set("fit-target-weight", 1e4);
    params.set("fit-iterations", 60);
    params.set("fit-bone-weight", 0);
    d.bind(c.rig(), params);
    std::vector<Eigen::Vector3d> truth = c.joints;
    truth[2] = truth[1] + rotationAbout({0, 0, 1}, 0.5) * (c.joints[2] - c.joints[1]);
    truth[3] = truth[2] + rotationAbout({0, 1, 0.3}, 0.7) * rotationAbout({0, 0, 1}, 0.5) * (c.joints[3] - c.joints[2]);
    std::vector<Eigen::Vector3d> known;
    d.deform(viewOf(truth), known);

    std::vector<int> ids;
    std::vector<Eigen::Vector3d> targets;
    for (std::size_t i = 0; i < known.size(); ++i)
        if (c.mesh.vertices[i].x() >= 2.2) {
            ids.push_back(static_cast<int>(i));
            targets.push_back(known[i]);
        }
    for (const int pinnedCount : {2, 1}) {
        std::vector<bool> pinned(c.joints.size(), false);
        for (int j = 0; j < pinnedCount; ++j) pinned[j] = true;
        plugins::lbs::LbsDeformer fresh;  // no warm-start history from the known deformation
        fresh.bind(c.rig(), params);
        std::vector<Eigen::Vector3d> fitted;
        QVERIFY(fresh.fitHandles(ids, targets, c.joints, pinned, fitted));
        QCOMPARE(fitted.size(), c.joints.size());
        for (int j = 0; j < pinnedCount; ++j) QCOMPARE(fitted[j], c.joints[j]);  // pinned exactly
        std::vector<Eigen::Vector3d> out;
        fresh.deform(viewOf(fitted), out);
        double err = 0;
        Eigen::Vector3d centroidErr = Eigen::Vector3d::Zero();
        for (std::size_t k = 0; k < ids.size(); ++k) {
            err = std::max(err, (out[ids[k]] - targets[k]).norm());
            centroidErr += out[ids[k]] - targets[k];
        }
        centroidErr /= double(ids.size());
        double jointErr = 0;
        for (std::size_t j = 0; j < truth.size(); ++j) jointErr = std::max(jointErr, (fitted[j] - truth[j]).norm());
        qInfo("LBS fit, %d joint(s) pinned: max target error %.1e, centroid error %.1e, max joint error %.1e "
              "(chain length 3, radius 0.25)",
              pinnedCount, err, centroidErr.norm(), jointErr);
        QVERIFY(centroidErr.norm() < 1e-4);
        QVERIFY(err < (pinnedCount == 2 ? 1e-3 : 5e-2) * 0.25);
        QVERIFY(fresh.valid(viewOf(fitted)));
    }
    // With the default bone-length pull, targets that ask for a bone twice as long (the far
    // segment's targets pushed out along the chain) are met by the bones keeping their
    // length: every bone stays within C's ±50 %, where the unregularised fit stretches them.
    {
        std::vector<Eigen::Vector3d> far = targets;
        for (Eigen::Vector3d& t : far) t.x() += 2.0;
        auto worstStretch = [&](const sdk::ParameterValues& pv) {
            plugins::lbs::LbsDeformer f;
            f.bind(c.rig(), pv);
            std::vector<bool> pinned(c.joints.size(), false);
            pinned[0] = true;
            std::vector<Eigen::Vector3d> fitted;
            if (!f.fitHandles(ids, far, c.joints, pinned, fitted)) return -1.0;
            double worst = 0;
            for (const auto& [p0, p1] : c.bones)
                worst = std::max(worst, std::abs((fitted[p1] - fitted[p0]).norm() / (c.joints[p1] - c.joints[p0]).norm() - 1.0));
            return worst;
        };
        const double unregularised = worstStretch(params);
        const double regularised = worstStretch(sdk::defaultsOf(d.parameters()));
        qInfo("LBS fit to targets 2 beyond reach: worst bone stretch %.2f without, %.2f with the bone-length pull",
              unregularised, regularised);
        QVERIFY(unregularised > 0.5);
        QVERIFY(regularised >= 0 && regularised < 0.5);
    }
    // Nothing to fit against and nothing pinned: underdetermined.
    plugins::lbs::LbsDeformer e;
    e.bind(c.rig(), params);
    std::vector<Eigen::Vector3d> h;
    QVERIFY(!e.fitHandles({}, {}, c.joints, {}, h));
}

namespace {
struct FfdSetup {
    zmtest::Mesh mesh = zmtest::tube(2.0, 0.4, 15, 14);
    sdk::AnimalRig rig(std::array<int, 3> dims) const {
        sdk::AnimalRig r;
        r.restMesh = mesh.view();
        r.lattice = dims;
        return r;
    }
};
}  // namespace

void TestDeformers::ffdRestReproduces() {
    FfdSetup s;
    for (const std::array<int, 3> dims : {std::array<int, 3>{2, 2, 2}, std::array<int, 3>{3, 4, 5}}) {
        plugins::ffd::FfdDeformer d;
        d.bind(s.rig(dims), sdk::defaultsOf(d.parameters()));
        const auto rest = d.restHandles();
        QCOMPARE(rest.size(), std::size_t(dims[0] * dims[1] * dims[2]));
        QVERIFY(d.valid(viewOf(rest)));
        std::vector<Eigen::Vector3d> out;
        d.deform(viewOf(rest), out);
        QVERIFY(maxDistance(out, s.mesh.vertices) < 1e-12);
    }
    plugins::ffd::FfdDeformer bad;
    QVERIFY_THROWS_EXCEPTION(std::runtime_error, bad.bind(s.rig({2, 1, 2}), {}));
}

void TestDeformers::ffdTranslation() {
    FfdSetup s;
    plugins::ffd::FfdDeformer d;
    d.bind(s.rig({3, 3, 3}), sdk::defaultsOf(d.parameters()));
    auto h = d.restHandles();
    const Eigen::Vector3d t(-1, 0.5, 3);
    for (auto& p : h) p += t;
    std::vector<Eigen::Vector3d> out, expected = s.mesh.vertices;
    for (auto& p : expected) p += t;
    d.deform(viewOf(h), out);
    QVERIFY(maxDistance(out, expected) < 1e-12);
}

// Bernstein polynomials reproduce linear functions, so an affine map of the control points
// (here a shear plus a rotation, scale and translation) maps the mesh by the same map.
void TestDeformers::ffdAffineShear() {
    FfdSetup s;
    plugins::ffd::FfdDeformer d;
    d.bind(s.rig({4, 3, 3}), sdk::defaultsOf(d.parameters()));
    Eigen::Matrix3d shear = Eigen::Matrix3d::Identity();
    shear(0, 1) = 0.8;
    shear(2, 0) = -0.3;
    const Eigen::Matrix3d A = rotationAbout({1, 2, 0}, 0.4) * shear * Eigen::Vector3d(1.5, 0.7, 1).asDiagonal();
    const Eigen::Vector3d t(0.2, 0.1, -4);
    auto h = d.restHandles();
    for (auto& p : h) p = A * p + t;
    std::vector<Eigen::Vector3d> out, expected = s.mesh.vertices;
    for (auto& p : expected) p = A * p + t;
    d.deform(viewOf(h), out);
    QVERIFY(maxDistance(out, expected) < 1e-12);
}

void TestDeformers::ffdFitHandles() {
    FfdSetup s;
    std::vector<int> ids;
    for (std::size_t i = 0; i < s.mesh.vertices.size(); ++i)
        if (s.mesh.vertices[i].x() < 0.9) ids.push_back(static_cast<int>(i));  // one "segment"
    {
        // An affine deformation is recovered from one segment (smoothness ignores affine maps).
        plugins::ffd::FfdDeformer d;
        d.bind(s.rig({3, 3, 3}), sdk::defaultsOf(d.parameters()));
        const Eigen::Matrix3d A = rotationAbout({0, 1, 1}, 0.6) * Eigen::Vector3d(1.2, 0.9, 1).asDiagonal();
        auto truth = d.restHandles();
        for (auto& p : truth) p = A * p + Eigen::Vector3d(0.5, 0, 0);
        std::vector<Eigen::Vector3d> known, out, fitted;
        d.deform(viewOf(truth), known);
        std::vector<Eigen::Vector3d> targets;
        for (int id : ids) targets.push_back(known[id]);
        QVERIFY(d.fitHandles(ids, targets, d.restHandles(), {}, fitted));
        d.deform(viewOf(fitted), out);
        double err = 0;
        for (std::size_t k = 0; k < ids.size(); ++k) err = std::max(err, (out[ids[k]] - targets[k]).norm());
        qInfo("FFD fit (affine, 3x3x3): max target error %.2e, whole-mesh error %.2e", err, maxDistance(out, known));
        QVERIFY(err < 1e-4);
        QVERIFY(maxDistance(out, known) < 1e-3);
    }
    {
        // A random 2×2×2 lattice deformation with two controls pinned at their true positions.
        plugins::ffd::FfdDeformer d;
        d.bind(s.rig({2, 2, 2}), sdk::defaultsOf(d.parameters()));
        std::mt19937 rng(3);
        std::uniform_real_distribution<double> u(-0.3, 0.3);
        auto truth = d.restHandles();
        for (auto& p : truth) p += Eigen::Vector3d(u(rng), u(rng), u(rng));
        std::vector<Eigen::Vector3d> known, out, fitted;
        d.deform(viewOf(truth), known);
        std::vector<Eigen::Vector3d> targets;
        for (int id : ids) targets.push_back(known[id]);
        std::vector<bool> pinned(truth.size(), false);
        auto initial = d.restHandles();
        pinned[7] = true;
        initial[7] = truth[7];
        QVERIFY(d.fitHandles(ids, targets, initial, pinned, fitted));
        QCOMPARE(fitted[7], truth[7]);
        d.deform(viewOf(fitted), out);
        double err = 0;
        for (std::size_t k = 0; k < ids.size(); ++k) err = std::max(err, (out[ids[k]] - targets[k]).norm());
        qInfo("FFD fit (random, 2x2x2, one pinned): max target error %.2e", err);
        QVERIFY(err < 1e-3);
    }
}

void TestDeformers::energyTerm() {
    plugins::energy::AnimalDeformationTerm term;
    QCOMPARE(QString::fromStdString(term.id()), QString("animal-deformation"));
    QCOMPARE(QString::fromStdString(term.label()), QString("Animal deformation (E_df^a)"));
    QVERIFY(term.deformationOnly());
    const sdk::ParameterValues params = sdk::defaultsOf(term.parameters());

    FakeContext ctx;
    ctx.rest = zmtest::unitSquare();
    ctx.deformed = ctx.rest;
    for (auto& p : ctx.deformed.vertices) p.x() *= 2;  // D = 2 (arapStretchedSquare)
    ctx.normalizer = 4;
    QVERIFY(std::abs(term.evaluate(ctx, params) - 0.5) < 1e-12);  // D / D_m
    ctx.normalizer = 0;  // not established: treated as 1
    QVERIFY(std::abs(term.evaluate(ctx, params) - 2.0) < 1e-12);
    ctx.validDeformation = false;  // C = +∞
    QVERIFY(std::isinf(term.evaluate(ctx, params)) && term.evaluate(ctx, params) > 0);
    ctx.validDeformation = true;
    ctx.normalizer = 1;
    QCOMPARE(term.rebuildCount(), 1);  // cached across calls
    // A different rest mesh (the tetrahedron, scaled by 2: D = 96/√3) rebuilds the cache.
    ctx.rest = zmtest::regularTetrahedron();
    ctx.deformed = ctx.rest;
    for (auto& p : ctx.deformed.vertices) p *= 2;
    QVERIFY(std::abs(term.evaluate(ctx, params) - 96.0 / std::sqrt(3.0)) < 1e-10);
    QCOMPARE(term.rebuildCount(), 2);
    // Same buffers, coordinates edited in place: the fingerprint notices.
    ctx.rest.vertices[0] *= 1.1;
    term.evaluate(ctx, params);
    QCOMPARE(term.rebuildCount(), 3);
}

QTEST_APPLESS_MAIN(TestDeformers)
#include "test_deformers.moc"
