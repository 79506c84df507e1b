// Each energy-term plugin against values computed by hand on tiny inputs (the plugin
// sources are compiled in; test_energy_evaluator loads the real .so files).
#include "MockContext.h"

#include "energy-attachment/AttachmentTerm.h"
#include "energy-coincidence/CoincidenceTerm.h"
#include "energy-base-deformation/BaseDeformationTerm.h"
#include "energy-gash/GashTerm.h"
#include "energy-registration/RegistrationTerm.h"
#include "energy-standing/StandingTerm.h"
#include "energy-visual-salience/VisualSalienceTerm.h"

#include <QtTest>

#include <Eigen/Geometry>

#include <random>

#include <cmath>

using namespace zm;
using zmtest::MockContext;

namespace {
/// An axis-aligned box [lo, hi] as 12 outward triangles, appended to (vertices, faces).
void addBox(std::vector<Eigen::Vector3d>& vertices, std::vector<Eigen::Vector3i>& faces, const Eigen::Vector3d& lo,
            const Eigen::Vector3d& hi) {
    const int o = static_cast<int>(vertices.size());
    for (int k = 0; k < 8; ++k) vertices.emplace_back(k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(), k & 4 ? hi.z() : lo.z());
    const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : quads) {
        faces.emplace_back(o + q[0], o + q[1], o + q[2]);
        faces.emplace_back(o + q[0], o + q[2], o + q[3]);
    }
}
}  // namespace

class TestEnergyTerms : public QObject {
    Q_OBJECT
private slots:
    void baseDeformationEq4() {
        MockContext c;
        plugins::BaseDeformationTerm t;
        c.scales = {Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(1, 1, 1)};
        QCOMPARE(t.evaluate(c, {}), 0.0);  // uniform scaling costs nothing
        c.scales = {Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(2, 2, 2)};
        QCOMPARE(t.evaluate(c, {}), 1.0);  // 9 terms of (1 − 2)², K = 9
        QVERIFY(t.deformationOnly());
    }

    // Section 6.2's adjacency constraint (plugin 1.1.0): beyond the tolerance (0.02 of the
    // base diagonal by default) the base comes apart and E_df^b is infinite, like E_df^a
    // outside C(φ_a); at 1 the constraint is off.
    void baseDeformationIsInfiniteWhenThePartsComeApart() {
        MockContext c;
        plugins::BaseDeformationTerm t;
        const sdk::ParameterValues defaults = sdk::defaultsOf(t.parameters());
        c.scales = {Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(2, 2, 2)};
        c.adjacencyGap = 0.02;  // at the tolerance: allowed
        QCOMPARE(t.evaluate(c, defaults), 1.0);
        c.adjacencyGap = 0.0201;
        QVERIFY(std::isinf(t.evaluate(c, defaults)));
        sdk::ParameterValues loose;
        loose.set("adjacency-tolerance", 0.05);
        QCOMPARE(t.evaluate(c, loose), 1.0);
        sdk::ParameterValues off;
        off.set("adjacency-tolerance", 1.0);
        c.adjacencyGap = 3.0;
        QCOMPARE(t.evaluate(c, off), 1.0);
    }

    void registrationEq5() {
        MockContext c;
        plugins::RegistrationTerm t;
        const auto params = sdk::defaultsOf(t.parameters());
        c.samples = {0, 1};
        c.diagonal = 4.0;  // σ_v = ¼ · 4 = 1
        c.distance = {0.0, 0.0};
        c.normals = {Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitY()};
        c.gradient = c.normals;
        QVERIFY(std::abs(t.evaluate(c, params)) < 1e-15);  // touching and parallel: 2 − 1 − 1
        // Both samples at d = σ_v with normals perpendicular to the gradient (angle π/2 = 2σ_n):
        c.distance = {1.0, 1.0};
        c.gradient = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitX()};
        const double expected = 2.0 - std::exp(-1.0) - std::exp(-4.0);
        QVERIFY(std::abs(t.evaluate(c, params) - expected) < 1e-12);
    }

    void visualSalienceEq6() {
        MockContext c;
        plugins::VisualSalienceTerm t;
        QCOMPARE(t.evaluate(c, {}), 0.0);  // no salient faces
        c.visibility.salientArea = 2.0;
        c.visibility.visibleAreaPerView = {2, 2, 1, 0, 0, 1, 2, 0};  // sum 8
        QCOMPARE(t.evaluate(c, {}), -8.0 / (2.0 * 8.0));
        c.visibility.visibleAreaPerView.assign(8, 2.0);  // fully visible everywhere
        QCOMPARE(t.evaluate(c, {}), -1.0);
    }

    void visualSalienceRelativeToTheAnimalAlone() {
        MockContext c;
        plugins::VisualSalienceTerm t;
        const sdk::ParameterValues defaults = sdk::defaultsOf(t.parameters());
        sdk::ParameterValues paper;
        paper.set("relative-to-alone", 0);
        c.visibility.salientArea = 2.0;
        c.visibility.visibleAreaPerView = {1, 1, 0, 0, 0, 0, 0, 0};  // Eq. (6): -2 / 16 = -0.125
        // Without the host's alone measure (a host before SDK 1.2): Eq. (6) as it is.
        QCOMPARE(t.evaluate(c, defaults), -0.125);
        // Alone, the animal shows 0.25 of its salient area on average (its rest proxy's area 4):
        // E_vs = -0.125 / 0.25 = -0.5.
        // On E_r's range by default (range 2): -2 × 0.5 = -1; at range 1 (before session 11) -0.5.
        c.alone.salientArea = 4.0;
        c.alone.visibleAreaPerView.assign(8, 1.0);
        QCOMPARE(t.evaluate(c, defaults), -1.0);
        sdk::ParameterValues unitRange;
        unitRange.set("range", 1.0);
        QCOMPARE(t.evaluate(c, unitRange), -0.5);
        QCOMPARE(t.evaluate(c, paper), -0.125);  // the range scales only the relative value
        // Shown better than alone (a raised head): the ratio is clamped to 1, E_vs to -range.
        c.visibility.visibleAreaPerView.assign(8, 1.0);  // 0.5
        QCOMPARE(t.evaluate(c, defaults), -2.0);
        QCOMPARE(t.evaluate(c, unitRange), -1.0);
        // Nothing salient visible alone: the ratio is undefined; Eq. (6) is used.
        c.alone.visibleAreaPerView.assign(8, 0.0);
        QCOMPARE(t.evaluate(c, defaults), -0.5);
    }

    void gashEq7() {
        // A ladder: a0 — a1 (free, outside the base, 2 apart) each joined to b0, b1
        // (restricted, outside). a0 and a1 are gash vertices; the edge a0–a1 is the gash.
        MockContext c;
        plugins::GashTerm t;
        c.deformedVertices = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(2, 0, 0), Eigen::Vector3d(0, 1, 0),
                              Eigen::Vector3d(2, 1, 0)};
        c.setEdges(4, {{0, 1}, {0, 2}, {1, 3}, {2, 3}});
        c.zones = {1, 1, -1, -1};
        c.inside = {0, 0, 0, 0};
        c.geodesicDiameter = 4.0;
        QCOMPARE(plugins::gashVertices(c), (std::vector<char>{1, 1, 0, 0}));
        QCOMPARE(t.evaluate(c, {}), 2.0 / 4.0);  // length 2, K_g = 4, each edge once
        // If a1 lies inside the base the cut there is hidden: no gash edge remains.
        c.inside = {0, 1, 0, 0};
        QCOMPARE(t.evaluate(c, {}), 0.0);
        // A restricted neighbour inside the base does not make a visible gash either.
        c.inside = {0, 0, 1, 1};
        QCOMPARE(t.evaluate(c, {}), 0.0);
    }

    void attachmentKeepsOnePiece() {
        // A chain 0 — 1 — 2 — 3 — 4 — 5; vertex 2 is restricted, so the free vertices form
        // {0, 1} and {3, 4, 5}. Only vertex 0 touches the base: {3, 4, 5} is detached,
        // E_at = penalty · 3 / 6.
        MockContext c;
        plugins::AttachmentTerm t;
        c.deformedVertices.assign(6, Eigen::Vector3d::Zero());
        c.setEdges(6, {{0, 1}, {1, 2}, {2, 3}, {3, 4}, {4, 5}});
        c.zones = {1, 1, -1, 1, 1, 1};
        c.inside = {1, 0, 0, 0, 0, 0};
        c.distance = {0.5, 1, 1, 1, 1, 1};  // vertex 0 half a diagonal deep in the base
        sdk::ParameterValues p;
        p.set("penalty", 4.0);
        p.set("hidden-weight", 0.0);
        QCOMPARE(t.evaluate(c, p), 4.0 * 3 / 6);
        // The hidden part: vertex 0 is buried deep in the base and vertex 2 carved away, so 4 of
        // the 6 vertices show: + hidden-weight · 2/6.
        p.set("hidden-weight", 1.5);
        QVERIFY(std::abs(t.evaluate(c, p) - (4.0 * 3 / 6 + 1.5 * 2 / 6)) < 1e-12);
        // Inside the base but on its surface (within buried-depth, 1 % of the diagonal): shown.
        c.distance[0] = 0.005 * c.sceneDiagonal();
        QVERIFY(std::abs(t.evaluate(c, p) - (4.0 * 3 / 6 + 1.5 * 1 / 6)) < 1e-12);
        c.distance[0] = 0.5;
        p.set("hidden-weight", 0.0);
        // Vertex 5 within the contact distance (0.005 × scene diagonal) attaches the rest.
        c.distance[5] = 0.001 * c.sceneDiagonal();
        QCOMPARE(t.evaluate(c, p), 0.0);
        // 60 vertices, all but one restricted: under 10 % kept, the animal has vanished
        // (although the one left touches the base).
        std::vector<std::int8_t> z(60, -1);
        z[0] = 1;
        c.zones = z;
        c.inside.assign(60, 1);
        c.distance.assign(60, 0);
        c.setEdges(60, {});
        QCOMPARE(t.evaluate(c, p), 4.0);
    }

    void coincidenceMeasuresTheBaseCoveredByFreeAnimal() {
        // A base of two triangles forming the unit square (vertex areas 1/6, 1/3, 1/6, 1/3 for
        // the corners (0,0), (1,0), (1,1), (0,1) with the diagonal (1,0)–(0,1)). One free
        // animal vertex sits on corner (1,0) and one 0.1 above corner (0,1): with τ = 0.1,
        // covered = 1/3 · 1 + 1/3 · e⁻¹, E_co = 2 (1 − (1 + e⁻¹)/3).
        MockContext c;
        plugins::CoincidenceTerm t;
        c.baseVertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
        c.baseFaces = {{0, 1, 3}, {1, 2, 3}};
        c.deformedVertices = {{1, 0, 0}, {0, 1, 0.1}, {5, 5, 5}};
        c.zones = {1, 1, 1};
        sdk::ParameterValues p;
        p.set("reach", 0.1 / c.sceneDiagonal());
        QVERIFY(std::abs(t.evaluate(c, p) - 2 * (1.0 - (1.0 + std::exp(-1.0)) / 3.0)) < 1e-12);
        // Animal geometry in a restricted zone will be carved away: it covers nothing.
        c.zones = {-1, 1, 1};
        QVERIFY(std::abs(t.evaluate(c, p) - 2 * (1.0 - std::exp(-1.0) / 3.0)) < 1e-12);
        // No animal near the base at all.
        c.zones = {-1, -1, 1};
        QCOMPARE(t.evaluate(c, p), 2.0);
    }

    void coincidenceCountsOnlyTheFreeBase() {
        // The unit square of the test above, its face (1,0)–(1,1)–(0,1) restricted (SDK 1.4
        // baseFaceZones): only the free face's corners count, 1/6 of area each, 1/2 in all.
        MockContext c;
        plugins::CoincidenceTerm t;
        c.baseVertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
        c.baseFaces = {{0, 1, 3}, {1, 2, 3}};
        c.zones = {1, 1};
        sdk::ParameterValues p;
        // One free animal vertex on corner (0,0) (only in the free face), one far away.
        c.deformedVertices = {{0, 0, 0}, {5, 5, 5}};
        p.set("reach", 0.01 / c.sceneDiagonal());
        QVERIFY(std::abs(t.evaluate(c, p) - 2 * (1.0 - 1.0 / 6.0)) < 1e-12);  // every face counted: 5/3
        c.baseZones = {1, -1};
        QVERIFY(std::abs(t.evaluate(c, p) - 2 * (1.0 - (1.0 / 6.0) / 0.5)) < 1e-12);  // free only: 4/3
        // On corner (1,1), which only the restricted face has: it covers nothing free.
        c.deformedVertices = {{1, 1, 0}, {5, 5, 5}};
        QCOMPARE(t.evaluate(c, p), 2.0);
        c.baseZones = {};
        QVERIFY(std::abs(t.evaluate(c, p) - 2 * (1.0 - 1.0 / 6.0)) < 1e-12);
        // No free face at all: nothing to measure.
        c.baseZones = {-1, -1};
        QCOMPARE(t.evaluate(c, p), 0.0);
    }

    void coincidencePartsWeighting() {
        // Two base parts: the unit square (segment 0, area 1) and a square of side 0.1 far
        // away (segment 7, area 0.01), whose four corners carry free animal vertices; τ is
        // tiny, so part 7 is covered completely and part 0 not at all. By area (parts 0):
        // E_co = 2 (1 − 0.01/1.01); each part counted equally (parts 1): 2 (1 − 1/2) = 1;
        // parts ½ weighs each part by √area: 2 (1 − 0.1/1.1).
        MockContext c;
        plugins::CoincidenceTerm t;
        c.baseVertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {10, 0, 0}, {10.1, 0, 0}, {10.1, 0.1, 0}, {10, 0.1, 0}};
        c.baseFaces = {{0, 1, 3}, {1, 2, 3}, {4, 5, 7}, {5, 6, 7}};
        c.deformedVertices = {{10, 0, 0}, {10.1, 0, 0}, {10.1, 0.1, 0}, {10, 0.1, 0}};
        c.zones = {1, 1, 1, 1};
        c.baseSegments = {0, 0, 7, 7};
        sdk::ParameterValues p;
        p.set("reach", 1e-3 / c.sceneDiagonal());
        const double byArea = 2 * (1.0 - 0.01 / 1.01);
        QVERIFY(std::abs(t.evaluate(c, p) - byArea) < 1e-9);  // the default: parts 0
        p.set("parts", 1.0);
        QVERIFY(std::abs(t.evaluate(c, p) - 1.0) < 1e-9);
        p.set("parts", 0.5);
        QVERIFY(std::abs(t.evaluate(c, p) - 2 * (1.0 - 0.1 / 1.1)) < 1e-9);
        // Restricted faces leave their part's free area: part 0 half restricted changes
        // nothing at parts 1 (it is still uncovered), and part 7 wholly restricted leaves
        // part 0 alone, uncovered: 2.
        p.set("parts", 1.0);
        c.baseZones = {1, -1, 1, 1};
        QVERIFY(std::abs(t.evaluate(c, p) - 1.0) < 1e-9);
        c.baseZones = {1, 1, -1, -1};
        QVERIFY(std::abs(t.evaluate(c, p) - 2.0) < 1e-9);
        // A host without segments (SDK ≤ 1.5): the area fraction whatever the weighting.
        c.baseZones = {};
        c.baseSegments = {};
        QVERIFY(std::abs(t.evaluate(c, p) - byArea) < 1e-9);
    }

    void coincidenceGridAgreesWithBruteForce() {
        // The term finds each base vertex's nearest free animal vertex in a grid of cell τ
        // (dense over the points' cells, hashed when those would be more than 4 M). Against
        // the brute-force minimum over all points, only points beyond 3τ may be missed, each
        // worth < e⁻⁹ of a vertex's area: |ΔE| < 2 e⁻⁹. Two reaches: dense (τ = 0.05) and
        // hashed (τ = 0.002: 500³ cells over the unit square's cloud).
        for (const double tau : {0.05, 0.002}) {
            MockContext c;
            plugins::CoincidenceTerm t;
            const int n = 20;
            for (int i = 0; i <= n; ++i)
                for (int j = 0; j <= n; ++j) c.baseVertices.push_back({double(i) / n, double(j) / n, 0});
            for (int i = 0; i < n; ++i)
                for (int j = 0; j < n; ++j) {
                    const int a = i * (n + 1) + j, b = a + n + 1;
                    c.baseFaces.push_back({a, b, a + 1});
                    c.baseFaces.push_back({a + 1, b, b + 1});
                }
            std::mt19937 rng(7);
            std::uniform_real_distribution<double> u(-1, 1);
            for (const Eigen::Vector3d& v : c.baseVertices)  // near every other vertex, up to 0.9τ away
                if (u(rng) > 0) c.deformedVertices.push_back(v + 0.5 * tau * Eigen::Vector3d(u(rng), u(rng), u(rng)));
            c.deformedVertices.push_back({3, 3, 3});
            c.zones.assign(c.deformedVertices.size(), 1);
            sdk::ParameterValues p;
            p.set("reach", tau / c.sceneDiagonal());
            std::vector<double> area(c.baseVertices.size(), 0.0);
            for (const auto& f : c.baseFaces) {
                const double a = 0.5 * (c.baseVertices[f[1]] - c.baseVertices[f[0]])
                                           .cross(c.baseVertices[f[2]] - c.baseVertices[f[0]])
                                           .norm();
                for (int k = 0; k < 3; ++k) area[f[k]] += a / 3;
            }
            double covered = 0, total = 0;
            for (std::size_t i = 0; i < c.baseVertices.size(); ++i) {
                double d2 = INFINITY;
                for (const Eigen::Vector3d& q : c.deformedVertices) d2 = std::min(d2, (q - c.baseVertices[i]).squaredNorm());
                covered += area[i] * std::exp(-d2 / (tau * tau));
                total += area[i];
            }
            const double expected = 2 * (1 - covered / total), got = t.evaluate(c, p);
            QVERIFY2(expected > 0.2 && expected < 1.8, qPrintable(QString::number(expected)));  // a test that can fail
            QVERIFY2(std::abs(got - expected) < 2 * std::exp(-9.0),
                     qPrintable(QString("tau %1: %2 against %3").arg(tau).arg(got).arg(expected)));
        }
    }

    void standingMeasuresTheMarginOfTheCentreOfMass() {
        // The base is the unit cube on the ground; the animal a unit cube of the same volume.
        // Support polygon: the base's bottom square; margin m over the footprint diagonal;
        // E_st = max(0, 0.05 − m) / 0.05.
        plugins::StandingTerm t;
        const sdk::ParameterValues p = sdk::defaultsOf(t.parameters());
        auto energyWithAnimalAt = [&](const Eigen::Vector3d& lo, const Eigen::Vector3d& up) {
            MockContext c;
            c.upVector = up;
            auto place = [&](Eigen::Vector3d v) {  // y up in the layout below; z up when asked
                return up.z() > 0 ? Eigen::Vector3d(v.x(), v.z(), v.y()) : v;
            };
            std::vector<Eigen::Vector3d> bv, av;
            addBox(bv, c.baseFaces, {0, 0, 0}, {1, 1, 1});
            addBox(av, c.faces, lo, lo + Eigen::Vector3d::Ones());
            for (auto& v : bv) c.baseVertices.push_back(place(v));
            for (auto& v : av) c.deformedVertices.push_back(place(v));
            if (up.z() > 0)  // the permutation mirrors the boxes: turn their faces back outward
                for (auto* f : {&c.baseFaces, &c.faces})
                    for (auto& tri : *f) std::swap(tri[1], tri[2]);
            return t.evaluate(c, p);
        };
        // On top of the base: centre (0.5, 0.5), 0.5 inside; footprint diagonal √2 → m = 0.354: 0.
        QCOMPARE(energyWithAnimalAt({0, 1, 0}, Eigen::Vector3d::UnitY()), 0.0);
        // Beside it, off the ground: the centre of mass x = (0.5 + 1.5) / 2 = 1 is on the
        // support square's edge: m = 0, E = 1.
        QVERIFY(std::abs(energyWithAnimalAt({1, 0.5, 0}, Eigen::Vector3d::UnitY()) - 1.0) < 1e-9);
        // Further out: x = (0.5 + 2) / 2 = 1.25, 0.25 outside; footprint [0, 2.5] × [0, 1],
        // diagonal √7.25: m = −0.25 / √7.25, E = (0.05 − m) / 0.05.
        const double m = -0.25 / std::sqrt(7.25), expected = (0.05 - m) / 0.05;
        QVERIFY(std::abs(energyWithAnimalAt({1.5, 0.5, 0}, Eigen::Vector3d::UnitY()) - expected) < 1e-9);
        // The same scene with +z up (EvaluationContext::up): the same energy.
        QVERIFY(std::abs(energyWithAnimalAt({1.5, 0.5, 0}, Eigen::Vector3d::UnitZ()) - expected) < 1e-9);

        // A 2 × 1 × 1 animal beside the base reaching half a unit below it: centre of mass
        // x = (1 · 0.5 + 2 · 2) / 3 = 1.5; footprint [0, 3] × [0, 1], diagonal √10. Free, its
        // bottom is the ground and holds it up (0.5 inside: m = 0.5 / √10, E = 0); in a
        // restricted zone the merge carves it away, the base's bottom is the ground and the
        // centre is 0.5 outside (E = (0.05 + 0.5 / √10) / 0.05).
        MockContext c;
        addBox(c.baseVertices, c.baseFaces, {0, 0, 0}, {1, 1, 1});
        addBox(c.deformedVertices, c.faces, {1, -0.5, 0}, {3, 0.5, 1});
        c.zones.assign(c.deformedVertices.size(), 1);
        QCOMPARE(t.evaluate(c, p), 0.0);
        c.zones.assign(c.deformedVertices.size(), -1);
        QVERIFY(std::abs(t.evaluate(c, p) - (0.05 + 0.5 / std::sqrt(10.0)) / 0.05) < 1e-9);
    }
};

QTEST_APPLESS_MAIN(TestEnergyTerms)
#include "test_energy_terms.moc"
