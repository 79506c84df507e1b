// The base deformation model of Section 6.2 and E_df^b of Eq. (4), on a unit cube whose
// top face is one segment ("seat") and the rest another ("body").
#include "ShapeFixtures.h"

#include "core/Error.h"
#include "deform/BaseDeformation.h"
#include "library/DefaultLibrary.h"

#include <QtTest>

#include <set>

using namespace zm;

namespace {
Shape twoPartCube() {
    Shape s;
    s.name = "cube";
    s.mesh = zmtest::unitCube();
    s.faceSegments = {0, 0, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0};  // faces 2,3 = top (y = 1)
    s.annotations.segments[0].name = "body";
    s.annotations.segments[1].name = "seat";
    return s;
}
}  // namespace

class TestBaseDeformation : public QObject {
    Q_OBJECT
private slots:
    void restParametersLeaveTheMeshUnchanged() {
        const Shape s = twoPartCube();
        BaseDeformationModel model(s);
        QCOMPARE(model.parameterCount(), 6);  // 2 parts × 3 axes
        std::vector<Vec3> out;
        model.deform(model.restParameters(), out);
        for (int v = 0; v < 8; ++v) QVERIFY((out[v] - s.mesh.vertices[v]).norm() < 1e-9);
    }

    void stretchingTheBodyLiftsTheSeatAndKeepsTheFloor() {
        // Body scaled ×2 in y about its centre (y = 0.5): its top would go to 1.5, the seat
        // (flat at y = 1) must follow. Hand computation: the attached, grounded result has
        // the bottom at y = 0 and the top at y = 2.
        const Shape s = twoPartCube();
        BaseDeformationModel model(s);
        std::vector<double> p = model.restParameters();
        p[1] = 2.0;  // variable of (part 0 = body, axis y)
        QCOMPARE(model.variableName(1), std::string("body.y"));
        std::vector<Vec3> out;
        model.deform(p, out);
        for (int v = 0; v < 8; ++v) {
            const double expectedY = s.mesh.vertices[v].y() == 0 ? 0.0 : 2.0;
            QVERIFY2(std::abs(out[v].y() - expectedY) < 2e-3, qPrintable(QString::number(out[v].y())));
            QVERIFY(std::abs(out[v].x() - s.mesh.vertices[v].x()) < 1e-9);
        }
    }

    void sharedTransformAndEqualScaleReduceTheParameters() {
        Shape s = twoPartCube();
        s.annotations.constraints.equalScales = {{{0}, {0, 2}}};  // body: x and z scale together
        QCOMPARE(BaseDeformationModel(s).parameterCount(), 5);
        s.annotations.constraints.sharedTransformGroups = {{0, 1}};
        BaseDeformationModel one(s);
        QCOMPARE(one.partCount(), 1);
        QCOMPARE(one.parameterCount(), 2);  // (x = z), y
        std::vector<Vec3> out;
        one.deform(std::vector<double>{2.0, 1.0}, out);  // uniform in x/z about the centre
        QVERIFY(std::abs(out[1].x() - 1.5) < 1e-9);  // vertex (1,0,0) -> x = 2·(1 − 0.5) + 0.5
    }

    // Section 6.2 preserves adjacencies; least squares can only when the scales agree. The
    // seat ×2 in x about its centre (x = 0.5), the body at rest: the contact point (the
    // shared edges' mean, x = 0.5) maps to itself under both, so no translation, and each of
    // the four shared top vertices goes to x = 2(x − 0.5) + 0.5 under the seat and stays
    // under the body: 0.5 apart. Scaling both parts alike keeps them together.
    void theAdjacencyGapIsWhereSharedVerticesPartWays() {
        const Shape s = twoPartCube();
        BaseDeformationModel model(s);
        QCOMPARE(model.adjacencyGap(model.partTransforms(model.restParameters())), 0.0);
        std::vector<double> p = model.restParameters();
        p[3] = 2.0;  // (part 1 = seat, axis x)
        QCOMPARE(model.variableName(3), std::string("seat.x"));
        QVERIFY(std::abs(model.adjacencyGap(model.partTransforms(p)) - 0.5) < 1e-9);
        const std::vector<Vec3> mismatch = model.adjacencyMismatch(model.partTransforms(p));
        QVERIFY(!mismatch.empty() && mismatch.size() <= 4);  // the extremes among the 4 shared vertices
        for (const Vec3& m : mismatch) QVERIFY2(std::abs(m.norm() - 0.5) < 1e-9, qPrintable(QString::number(m.norm())));
        p[0] = 2.0;  // the body too
        QVERIFY(model.adjacencyGap(model.partTransforms(p)) < 1e-9);
    }

    void groundedLegsOfOneHeightShareTheirScale() {
        // Session 13: the benchmark chairs and tables are annotated without equal-scale
        // constraints, so each leg had its own y scale; a shorter leg lifts its foot
        // (adjacencyGap: infinite E_df^b beyond the tolerance) and 37–61 % of their CMA-ES
        // candidates were infeasible. Grounded parts of one height now share the up-axis
        // scale: the default table without its constraints has one y variable for its four
        // legs (and still its own x and z per leg), and any value of it keeps all four down.
        Shape table = makeDefaultShape("table");
        table.annotations.constraints.equalScales.clear();
        BaseDeformationModel model(table);
        std::set<std::string> legsY;
        int legXZ = 0;
        for (int k = 0; k < model.parameterCount(); ++k) {
            const std::string name = model.variableName(k);
            if (name.find("leg-") == std::string::npos) continue;
            if (name.find(".y") != std::string::npos) legsY.insert(name);
            else ++legXZ;
        }
        QCOMPARE(static_cast<int>(legsY.size()), 1);  // one variable, named after all four
        const std::string shared = *legsY.begin();
        for (const char* leg : {"leg-front-left.y", "leg-front-right.y", "leg-back-left.y", "leg-back-right.y"})
            QVERIFY2(shared.find(leg) != std::string::npos, shared.c_str());
        QCOMPARE(legXZ, 8);
        // A proxy's model takes these ties instead of deriving its own (DesignProblem):
        // the same variables, whatever the proxy's tessellation does to the feet.
        QCOMPARE(static_cast<int>(model.derivedEqualScales().size()), 3);
        BaseModelOptions given;
        given.groundedPartsShareHeight = false;
        given.extraEqualScales = model.derivedEqualScales();
        const BaseDeformationModel same(table, given);
        QCOMPARE(same.parameterCount(), model.parameterCount());
        for (int v = 0; v < model.parameterCount(); ++v) QCOMPARE(same.variableName(v), model.variableName(v));
        int k = -1;
        for (int v = 0; v < model.parameterCount(); ++v)
            if (model.variableName(v) == shared) k = v;
        for (double s : {0.6, 0.8, 1.25, 1.6}) {
            std::vector<double> p = model.restParameters();
            p[k] = s;
            const double gap = model.groundGap(model.partTransforms(p));
            QVERIFY2(gap < 1e-6, qPrintable(QString("legs x%1: lift %2").arg(s).arg(gap)));  // rounding of feet a hair apart at rest
        }
    }

    void aLegLiftedOffTheGroundIsAGap() {
        // The floor counts as a part the grounded parts are attached to. The default table
        // without its equal-scale constraints (as a benchmark table annotated without them):
        // its four legs stand on the ground; one leg ×0.8 in y about its centre keeps its top
        // at the apron and lifts its foot by a fifth of its height. All four ×0.8: the table
        // is lower and stands on all four.
        // Its legs are one height, so by default they share their y scale (below,
        // groundedLegsOfOneHeightShareTheirScale); here each keeps its own.
        Shape table = makeDefaultShape("table");
        table.annotations.constraints.equalScales.clear();
        BaseModelOptions independent;
        independent.groundedPartsShareHeight = false;
        BaseDeformationModel model(table, independent);
        std::set<std::string> grounded;
        for (int part : model.groundedParts()) {
            const std::string name = model.variableName(3 * part);  // variable k = 3·part + axis without ties
            grounded.insert(name.substr(0, name.find('.')));
        }
        QCOMPARE(grounded, (std::set<std::string>{"leg-front-left", "leg-front-right", "leg-back-left", "leg-back-right"}));
        QVERIFY(model.groundGap(model.partTransforms(model.restParameters())) < 1e-9);
        int legY = -1;
        std::vector<int> allLegsY;
        for (int k = 0; k < model.parameterCount(); ++k) {
            const std::string name = model.variableName(k);
            if (name == "leg-front-left.y") legY = k;
            if (name.rfind("leg-", 0) == 0 && name.size() > 2 && name.substr(name.size() - 2) == ".y") allLegsY.push_back(k);
        }
        QVERIFY(legY >= 0);
        QCOMPARE(static_cast<int>(allLegsY.size()), 4);
        double legHeight = 0;  // from the rest mesh: the leg segment's extent in y
        {
            double lo = 1e300, hi = -1e300;
            int id = -1;
            for (const auto& [sid, info] : table.annotations.segments)
                if (info.name == "leg-front-left") id = sid;
            for (int f = 0; f < table.mesh.faceCount(); ++f)
                if (table.faceSegments[f] == id)
                    for (int c = 0; c < 3; ++c) {
                        lo = std::min(lo, table.mesh.vertices[table.mesh.faces[f][c]].y());
                        hi = std::max(hi, table.mesh.vertices[table.mesh.faces[f][c]].y());
                    }
            legHeight = hi - lo;
        }
        std::vector<double> p = model.restParameters();
        p[legY] = 0.8;
        const std::vector<PartTransform> oneLeg = model.partTransforms(p);
        const double lift = model.groundGap(oneLeg);
        QVERIFY2(std::abs(lift - 0.2 * legHeight) < 0.1 * 0.2 * legHeight,
                 qPrintable(QString("lift %1, a fifth of the leg %2").arg(lift).arg(0.2 * legHeight)));
        QVERIFY(model.adjacencyGap(oneLeg) >= lift);
        QCOMPARE(static_cast<int>(model.adjacencyMismatch(oneLeg).size()),
                 static_cast<int>(model.adjacencyMismatch(model.partTransforms(model.restParameters())).size()));
        for (int k : allLegsY) p[k] = 0.8;
        QVERIFY(model.groundGap(model.partTransforms(p)) < 1e-9);
    }

    void unknownConstraintSegmentIsAnError() {
        Shape s = twoPartCube();
        s.annotations.constraints.sharedTransformGroups = {{0, 7}};
        QVERIFY_THROWS_EXCEPTION(InputError, BaseDeformationModel{s});
    }

    void baseDeformationEnergyMatchesEquation4() {
        QCOMPARE(baseDeformationEnergy({Vec3(1, 1, 1)}), 0.0);
        QCOMPARE(baseDeformationEnergy({Vec3(1, 1, 1), Vec3(1, 1, 1)}), 0.0);
        // One pair, 9 (u, v) terms each (1 − 2)² = 1: sum 9, K = 9.
        QCOMPARE(baseDeformationEnergy({Vec3(1, 1, 1), Vec3(2, 2, 2)}), 1.0);
        // Non-uniform within a pair: s1 = (1,1,1), s2 = (1,1,3): terms with v = z are 4 (×3).
        QVERIFY(std::abs(baseDeformationEnergy({Vec3(1, 1, 1), Vec3(1, 1, 3)}) - 12.0 / 9.0) < 1e-15);
    }
};

QTEST_APPLESS_MAIN(TestBaseDeformation)
#include "test_base_deformation.moc"
