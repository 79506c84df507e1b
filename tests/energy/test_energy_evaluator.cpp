// The configuration energy through the real plugins (loaded as .so files by the host) on
// default-library pairs: values at rest, determinism, and the direction each term must
// move when the configuration changes in a known way.
#include "core/Error.h"
#include "energy/EnergyEvaluator.h"
#include "proxy/MeshDecimation.h"
#include "proxy/ShapeProxy.h"
#include "library/DefaultLibrary.h"

#include <QtTest>

#include <array>
#include <cmath>
#include <set>

using namespace zm;

class TestEnergyEvaluator : public QObject {
    Q_OBJECT
    PluginHost host_;
    std::unique_ptr<DesignProblem> problem_;
    std::unique_ptr<EnergyEvaluator> evaluator_;

private slots:
    void initTestCase() {
        host_.loadFrom({ZM_PLUGIN_DIR});
        for (const auto& r : host_.plugins())
            QVERIFY2(r.status == PluginRecord::Status::Loaded, (r.manifest.path + ": " + r.message).c_str());
        ProblemOptions o;
        o.baseProxyFaces = o.animalProxyFaces = 3000;
        problem_ = std::make_unique<DesignProblem>(makeDefaultShape("chair"), makeDefaultShape("horse"), o);
        evaluator_ = std::make_unique<EnergyEvaluator>(*problem_, host_);
    }

    void proxiesAreSmallAndKeepSegments() {
        QVERIFY(problem_->baseProxy().mesh.faceCount() <= 3100);
        QVERIFY(problem_->animalProxy().mesh.faceCount() <= 3100);
        QCOMPARE(problem_->baseProxy().segmentIds().size(), problem_->base().segmentIds().size());
        QCOMPARE(problem_->animalProxy().segmentIds().size(), problem_->animal().segmentIds().size());
    }

    // The base proxy keeps every vertex of its segment and label borders (ShapeProxy.h), so no
    // proxy face straddles two labels; a decimation without the borders loses most of them.
    void baseProxyKeepsLabelBorders() {
        const Shape& full = problem_->base();
        const std::vector<int> classes = labelBorderClasses(full);
        QCOMPARE(classes.size(), static_cast<std::size_t>(full.mesh.faceCount()));
        std::vector<std::set<int>> around(full.mesh.vertices.size());
        for (int f = 0; f < full.mesh.faceCount(); ++f)
            for (int v : full.mesh.faces[f]) around[v].insert(classes[f]);
        auto kept = [&](const TriangleMesh& proxy) {
            std::set<std::array<double, 3>> at;
            for (const Vec3& p : proxy.vertices) at.insert({p.x(), p.y(), p.z()});
            int border = 0, found = 0;
            for (std::size_t v = 0; v < around.size(); ++v) {
                if (around[v].size() < 2) continue;
                ++border;
                const Vec3& p = full.mesh.vertices[v];
                found += at.count({p.x(), p.y(), p.z()}) > 0;
            }
            return std::pair{border, found};
        };
        const auto [border, found] = kept(problem_->baseProxy().mesh);
        QVERIFY2(border > 100, qPrintable(QString::number(border)));
        QCOMPARE(found, border);
        const auto [border2, foundUnconstrained] = kept(decimateMesh(full.mesh, 3000));
        qInfo("chair: %d border vertices; the proxy keeps %d, a decimation without borders %d", border, found,
              foundUnconstrained);
        QVERIFY2(foundUnconstrained < border2 / 2,
                 qPrintable(QString("%1 of %2 without the borders").arg(foundUnconstrained).arg(border2)));
    }

    void restConfiguration() {
        const Configuration rest = evaluator_->restConfiguration();
        const EnergyBreakdown e = evaluator_->evaluate(rest);
        QCOMPARE(e.terms.size(), std::size_t(8));  // the paper's five + attachment, coincidence, standing
        QVERIFY(e.term("attachment") >= 0 && e.term("attachment") <= 5);  // in [0, penalty]
        QVERIFY2(std::abs(e.term("animal-deformation")) < 1e-9, qPrintable(QString::number(e.term("animal-deformation"))));
        QCOMPARE(e.term("base-deformation"), 0.0);
        QVERIFY(e.term("registration") >= 0 && e.term("registration") <= 2);
        QVERIFY(e.term("visual-salience") >= -2 && e.term("visual-salience") <= 0);  // on E_r's range
        QVERIFY(e.term("visual-salience") < 0);  // the horse's head is salient and visible somewhere
        QVERIFY(e.term("gash") >= 0);
        QVERIFY(e.valid());
        // Deterministic: the same configuration gives the same energy.
        const EnergyBreakdown again = evaluator_->evaluate(rest);
        QCOMPARE(again.total, e.total);
    }

    // Issue 15: the default terms come from the plugins' manifests ("default-on", "order") and
    // are exactly the list the engine hard-coded before, in the same order (designs unchanged).
    void defaultTermsFromThePluginsAreThePreviousList() {
        const std::vector<std::string> previous{"animal-deformation", "base-deformation", "registration", "visual-salience",
                                                "gash",               "attachment",       "coincidence",  "standing"};
        QCOMPARE(host_.defaultEnergyTermIds(), previous);
        QCOMPARE(evaluator_->termIds(), previous);
        const EnergyBreakdown e = evaluator_->evaluate(evaluator_->restConfiguration());
        for (std::size_t i = 0; i < previous.size(); ++i) {
            QCOMPARE(e.terms[i].id, previous[i]);
            QCOMPARE(e.terms[i].weight, 1.0);  // no weight given: every default term weighs 1
        }
        // The traits the engine used to find by id.
        for (const EnergyTermInfo& t : host_.energyTerms()) {
            QCOMPARE(t.normalisedBySearchDm, t.id == "animal-deformation");
            QCOMPARE(t.baseRegulariser, t.id == "base-deformation");
        }
        QCOMPARE(evaluator_->baseRegulariserIds(), std::vector<std::string>{"base-deformation"});
        for (const TermValue& t : e.terms) QCOMPARE(t.normalisedBySearchDm, t.id == "animal-deformation");
    }

    // E_vs relative to the animal alone (SDK 1.2): the host measures the horse by itself once
    // per problem, so for every configuration the relative value is Eq. (6) times the same
    // factor 1 / alone, with alone the horse's own visible fraction (its far side hidden by
    // itself: well below 1).
    void salienceIsRelativeToTheAnimalAlone() {
        const Configuration rest = evaluator_->restConfiguration();
        Configuration lifted = rest;
        const double diagonal = problem_->base().mesh.bounds().diagonal().norm();
        for (Vec3& h : lifted.animalHandles) h += Vec3(0.3, 0.4, 0.2) * diagonal;  // out from behind the chair
        EnergyEvaluator paper(*problem_, host_, {"visual-salience"}, {{"visual-salience", {{"relative-to-alone", 0}}}});
        EnergyEvaluator relative(*problem_, host_, {"visual-salience"}, {{"visual-salience", {{"range", 1}}}});
        EnergyEvaluator defaultRange(*problem_, host_, {"visual-salience"});
        std::vector<double> factors;
        for (const Configuration* c : std::initializer_list<const Configuration*>{&rest, &lifted}) {
            const double e6 = paper.evaluate(*c).term("visual-salience"), er = relative.evaluate(*c).term("visual-salience");
            QVERIFY2(e6 < 0 && er <= e6 && er >= -1, qPrintable(QStringLiteral("Eq. 6 %1, relative %2").arg(e6).arg(er)));
            factors.push_back(er / e6);
            // By default on E_r's range [-2, 0] (session 11): twice the unit-range value.
            const double byDefault = defaultRange.evaluate(*c).term("visual-salience");
            QVERIFY2(std::abs(byDefault - 2 * er) < 1e-12, qPrintable(QStringLiteral("%1 vs 2 × %2").arg(byDefault).arg(er)));
        }
        qInfo("1 / alone = %.3f at rest, %.3f lifted", factors[0], factors[1]);
        QVERIFY(factors[0] > 1.5 && factors[0] < 10);
        QVERIFY(std::abs(factors[0] - factors[1]) < 1e-9 * factors[0]);
    }

    // --param values reach the term; unknown terms, names and out-of-range values are refused.
    void termParametersAreCheckedAndApplied() {
        const Configuration rest = evaluator_->restConfiguration();
        const double before = evaluator_->evaluate(rest).term("coincidence");
        EnergyEvaluator wider(*problem_, host_, {"coincidence"}, {{"coincidence", {{"reach", 0.2}}}});
        const double after = wider.evaluate(rest).term("coincidence");
        QVERIFY2(after < before, qPrintable(QStringLiteral("%1 -> %2").arg(before).arg(after)));  // more reach, more coverage
        auto refused = [&](const TermParameters& p, const char* expected) {
            try {
                EnergyEvaluator e(*problem_, host_, {"coincidence"}, p);
                QFAIL("accepted");
            } catch (const UsageError& e) {
                QVERIFY2(QString(e.what()).contains(expected), e.what());
            }
        };
        refused({{"coincidence", {{"colour", 1}}}}, "has no parameter 'colour' (it has: reach, parts)");
        refused({{"coincidence", {{"reach", 7}}}}, "out of range");
        refused({{"gash", {{"x", 1}}}}, "not among this run's terms");
        refused({{"no-such", {{"x", 1}}}}, "no energy term 'no-such'");
    }

    void movingTheAnimalAwayWorsensRegistration() {
        Configuration phi = evaluator_->restConfiguration();
        const double before = evaluator_->evaluate(phi).term("registration");
        const double far = 5 * problem_->base().mesh.bounds().diagonal().norm();
        for (Vec3& h : phi.animalHandles) h.x() += far;
        const EnergyBreakdown e = evaluator_->evaluate(phi);
        QVERIFY(e.term("registration") > before);
        QVERIFY(std::abs(e.term("animal-deformation")) < 1e-6);  // a translation is rigid
    }

    void nonUniformBaseScalingCosts() {
        Configuration phi = evaluator_->restConfiguration();
        phi.baseScales[0] = 1.5;
        const EnergyBreakdown e = evaluator_->evaluateDeformationOnly(phi);
        QVERIFY(e.term("base-deformation") > 0);
        QCOMPARE(e.terms.size(), std::size_t(2));  // only the deformation terms
    }

    void overstretchedBoneIsInvalid() {
        Configuration phi = evaluator_->restConfiguration();
        // Pull the last joint (a leaf: a hoof, tail or head tip) far out: bone stretch » 50%.
        phi.animalHandles.back() += Vec3(0, 3 * problem_->base().mesh.bounds().diagonal().norm(), 0);
        const EnergyBreakdown e = evaluator_->evaluate(phi);
        QVERIFY(std::isinf(e.term("animal-deformation")));
        QVERIFY(!e.valid());
    }

    void weightsScaleTerms() {
        const Configuration rest = evaluator_->restConfiguration();
        const EnergyBreakdown e = evaluator_->evaluate(rest, {{"registration", 2.0}, {"gash", 0.0}});
        double expected = 0;
        for (const auto& t : e.terms) expected += t.weight * t.value;
        QCOMPARE(e.total, expected);
        QCOMPARE(e.terms[2].weight, 2.0);
    }

    void wrongHandleCountIsAUsageError() {
        Configuration phi = evaluator_->restConfiguration();
        phi.animalHandles.pop_back();
        QVERIFY_THROWS_EXCEPTION(UsageError, evaluator_->evaluate(phi));
    }
};

QTEST_APPLESS_MAIN(TestEnergyEvaluator)
#include "test_energy_evaluator.moc"
