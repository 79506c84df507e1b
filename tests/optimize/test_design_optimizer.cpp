// Search and refinement on a default-library pair: the refinement never returns a higher
// energy than its start, and a fixed seed reproduces the same configuration. On the
// octopus (91 short bones) the per-handle step bound keeps the refinement's candidates
// feasible, which one step for all handles did not.
#include "library/DefaultLibrary.h"
#include "optimize/DesignOptimizer.h"

#include <QtTest>

using namespace zm;

class TestDesignOptimizer : public QObject {
    Q_OBJECT
    PluginHost host_;
    std::unique_ptr<DesignProblem> problem_;

    OptimizerResult runOnce(std::uint64_t seed) {
        OptimizerOptions o;
        o.seed = seed;
        o.maxGenerations = 6;
        DesignOptimizer optimizer(*problem_, host_, o);
        return optimizer.run();
    }

private slots:
    void initTestCase() {
        host_.loadFrom({ZM_PLUGIN_DIR});
        ProblemOptions o;
        o.baseProxyFaces = o.animalProxyFaces = 1500;
        o.deformerParameters["warm-start"] = 0;  // history-independent evaluations
        problem_ = std::make_unique<DesignProblem>(makeDefaultShape("stool"), makeDefaultShape("dog"), o);
    }

    void refinementNeverWorsens() {
        const OptimizerResult r = runOnce(1);
        QVERIFY(r.placementsTried > 1);
        QVERIFY(r.searchedEnergy.valid());
        QVERIFY2(r.refinedEnergy.total <= r.searchedEnergy.total + 1e-12,
                 qPrintable(QString("%1 > %2").arg(r.refinedEnergy.total).arg(r.searchedEnergy.total)));
        QVERIFY(r.generations >= 1);
        QVERIFY(r.evaluations > r.placementsTried);
    }

    void handleStepsFollowTheShortestBone() {
        ProblemOptions po;
        po.baseProxyFaces = po.animalProxyFaces = 1500;
        const DesignProblem problem(makeDefaultShape("stool"), makeDefaultShape("octopus"), po);
        OptimizerOptions o;
        DesignOptimizer optimizer(problem, host_, o);
        const Configuration rest = optimizer.pool()[0].restConfiguration();
        const double global = 0.01;
        const std::vector<double> steps = optimizer.handleSteps(rest, global);
        QCOMPARE(steps.size(), rest.animalHandles.size());
        // Expected, from the rig: min(global, 0.05 × the shortest bone at the handle).
        std::vector<double> expected(steps.size(), global);
        const sdk::AnimalRig rig = problem.proxyRig();
        QVERIFY(rig.bones.size > 80);
        for (std::size_t b = 0; b < rig.bones.size; ++b) {
            const auto [i, j] = rig.bones[b];
            const double bound = o.stepPerBoneLength * (rest.animalHandles[i] - rest.animalHandles[j]).norm();
            expected[i] = std::min(expected[i], bound);
            expected[j] = std::min(expected[j], bound);
        }
        int bounded = 0;
        for (std::size_t h = 0; h < steps.size(); ++h) {
            QVERIFY(std::abs(steps[h] - expected[h]) <= 1e-12 * global);
            bounded += steps[h] < global;
        }
        QVERIFY2(bounded > 45, qPrintable(QString("%1 of %2 handles bounded").arg(bounded).arg(steps.size())));
        o.stepPerBoneLength = 0;
        const std::vector<double> unbounded = DesignOptimizer(problem, host_, o).handleSteps(rest, global);
        for (double s : unbounded) QCOMPARE(s, global);
    }

    void bestLimbAlignmentKeepsTheLowerOfBothSearches() {
        // LimbAlignment::Best (the default) runs the correspondence search with and without
        // limbs laid along the base's parts and keeps the φ̂ of lower total.
        ProblemOptions po;
        po.baseProxyFaces = po.animalProxyFaces = 1500;
        po.deformerParameters["warm-start"] = 0;
        const DesignProblem problem(makeDefaultShape("stool"), makeDefaultShape("octopus"), po);
        auto search = [&](OptimizerOptions::LimbAlignment mode) {
            OptimizerOptions o;
            o.limbAlignment = mode;
            o.searchNodeBudget = 60;
            DesignOptimizer optimizer(problem, host_, o);
            return optimizer.searchCorrespondence({}, nullptr);
        };
        const CorrespondenceSearchResult off = search(OptimizerOptions::LimbAlignment::Off);
        const CorrespondenceSearchResult on = search(OptimizerOptions::LimbAlignment::On);
        const CorrespondenceSearchResult best = search(OptimizerOptions::LimbAlignment::Best);
        QVERIFY(off.best >= 0 && on.best >= 0 && best.best >= 0);
        QVERIFY(!off.limbsAligned && on.limbsAligned);
        const double eOff = off.bestNode().total({}), eOn = on.bestNode().total({}), eBest = best.bestNode().total({});
        qInfo("stool + octopus, phi-hat total: limbs as they are %.4f, laid along %.4f, best %.4f (laid along: %d)", eOff, eOn,
              eBest, best.limbsAligned);
        QCOMPARE(eBest, std::min(eOff, eOn));
        QCOMPARE(best.limbsAligned, eOn < eOff);
        QCOMPARE(best.bestNode().pairs, (eOn < eOff ? on : off).bestNode().pairs);
    }

    void boundedStepsKeepTheOctopusFeasible() {
        ProblemOptions po;
        po.baseProxyFaces = po.animalProxyFaces = 1500;
        po.deformerParameters["warm-start"] = 0;
        const DesignProblem problem(makeDefaultShape("stool"), makeDefaultShape("octopus"), po);
        auto infeasibleFraction = [&](double perBone) {
            OptimizerOptions o;
            o.stepPerBoneLength = perBone;
            o.maxGenerations = 4;
            o.stallWindow = 100;
            DesignOptimizer optimizer(problem, host_, o);
            const Configuration start = optimizer.pool()[0].restConfiguration();
            OptimizerResult r;
            optimizer.refine(start, r, {}, nullptr);
            return double(r.infeasibleEvaluations) / std::max(r.evaluations, 1);
        };
        const double bounded = infeasibleFraction(0.05), unbounded = infeasibleFraction(0);
        qInfo("octopus refinement candidates with C(phi_a) = inf: %.2f with the bone bound, %.2f without", bounded,
              unbounded);
        QVERIFY(bounded < 0.1);
        QVERIFY(unbounded > 2 * bounded + 0.1);
    }

    void restartsWhenTheFirstWindowStalls() {
        // A stall fraction no run can meet (1000 % in 3 generations) makes every CMA-ES run
        // stall in its first window: the refinement restarts at a quarter step from the best
        // point so far, refineRestarts times, and then stops; it never ends above its start.
        // Before session 14 it stopped after the first window.
        struct Run {
            OptimizerResult result;
            double startEnergy, refinedEnergy;
        };
        auto refineWith = [&](int restarts) {
            OptimizerOptions o;
            o.stallWindow = 3;
            o.stallFraction = 10.0;
            o.maxGenerations = 40;
            o.refineRestarts = restarts;
            DesignOptimizer optimizer(*problem_, host_, o);
            const Configuration start = optimizer.pool()[0].restConfiguration();
            OptimizerResult r;
            const Configuration refined = optimizer.refine(start, r, {}, nullptr);
            const double e0 = optimizer.pool()[0].evaluate(start, o.weights).total;
            const double e1 = optimizer.pool()[0].evaluate(refined, o.weights).total;
            return Run{r, e0, e1};
        };
        const Run a = refineWith(0), b = refineWith(2);
        for (const Run& run : {a, b})
            QVERIFY2(run.refinedEnergy <= run.startEnergy + 1e-12,
                     qPrintable(QString("%1 > %2").arg(run.refinedEnergy).arg(run.startEnergy)));
        const OptimizerResult& none = a.result;
        const OptimizerResult& two = b.result;
        QCOMPARE(none.restarts, 0);
        QCOMPARE(none.generations, 4);  // generations 0..3: the first window
        QCOMPARE(two.restarts, 2);
        QCOMPARE(two.generations, 12);  // three runs of one window each
        QCOMPARE(int(two.history.size()), 12);
        for (std::size_t g = 1; g < two.history.size(); ++g) QVERIFY(two.history[g] <= two.history[g - 1]);
        // The first run is the same in both (same seed, same steps).
        for (int g = 0; g < 4; ++g) QCOMPARE(two.history[g], none.history[g]);
    }

    void fixedSeedReproduces() {
        const OptimizerResult a = runOnce(9), b = runOnce(9);
        QCOMPARE(a.refined.animalHandles.size(), b.refined.animalHandles.size());
        for (std::size_t i = 0; i < a.refined.animalHandles.size(); ++i)
            QCOMPARE(a.refined.animalHandles[i], b.refined.animalHandles[i]);
        QCOMPARE(a.refined.baseScales, b.refined.baseScales);
        QCOMPARE(a.refinedEnergy.total, b.refinedEnergy.total);
    }
};

QTEST_APPLESS_MAIN(TestDesignOptimizer)
#include "test_design_optimizer.moc"
