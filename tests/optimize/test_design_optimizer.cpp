// Search and refinement on a default-library pair: the refinement never returns a higher
// energy than its start, and a fixed seed reproduces the same configuration. On the
// octopus (91 short bones) the per-handle step bound keeps the refinement's candidates
// feasible, which one step for all handles did not.
#include "library/DefaultLibrary.h"
#include "optimize/DesignOptimizer.h"
#include "optimize/SearchNormalizer.h"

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
        // limbs laid along the base's parts, normalises both by one D_m (the median over
        // both, SearchNormalizer.h) and keeps the φ̂ of lower total.
        ProblemOptions po;
        po.baseProxyFaces = po.animalProxyFaces = 1500;
        po.deformerParameters["warm-start"] = 0;
        const DesignProblem problem(makeDefaultShape("stool"), makeDefaultShape("octopus"), po);
        std::vector<OptimizerProgress> reported;
        auto search = [&](OptimizerOptions::LimbAlignment mode) {
            OptimizerOptions o;
            o.limbAlignment = mode;
            o.searchNodeBudget = 60;
            DesignOptimizer optimizer(problem, host_, o);
            reported.clear();
            return optimizer.searchCorrespondence([&](const OptimizerProgress& p) { reported.push_back(p); }, nullptr);
        };
        CorrespondenceSearchResult off = search(OptimizerOptions::LimbAlignment::Off);
        CorrespondenceSearchResult on = search(OptimizerOptions::LimbAlignment::On);
        const CorrespondenceSearchResult best = search(OptimizerOptions::LimbAlignment::Best);
        QVERIFY(off.best >= 0 && on.best >= 0 && best.best >= 0);
        // Both runs count as one search in the progress: one rising count to twice the budget.
        QVERIFY(!reported.empty());
        for (std::size_t k = 1; k < reported.size(); ++k) {
            QVERIFY2(reported[k].step >= reported[k - 1].step, qPrintable(QString("step %1 after %2").arg(reported[k].step).arg(reported[k - 1].step)));
            QCOMPARE(reported[k].steps, 2 * off.budget);
        }
        QCOMPARE(reported.back().step, 2 * off.budget);
        QVERIFY(!off.limbsAligned && on.limbsAligned);
        const double joint = jointDeformationNormalizer({&off, &on});
        qInfo("stool + octopus, D_m: limbs as they are %.4f, laid along %.4f, joint %.4f", off.deformationNormalizer,
              on.deformationNormalizer, joint);
        QVERIFY(joint > 0);
        QCOMPARE(best.deformationNormalizer, joint);
        renormalizeSearch(off, joint, {});
        renormalizeSearch(on, joint, {});
        const double eOff = off.bestNode().total({}), eOn = on.bestNode().total({}), eBest = best.bestNode().total({});
        qInfo("stool + octopus, phi-hat total on the joint D_m: limbs as they are %.4f, laid along %.4f, best %.4f (laid along: %d)",
              eOff, eOn, eBest, best.limbsAligned);
        QCOMPARE(eBest, std::min(eOff, eOn));
        QCOMPARE(best.limbsAligned, eOn < eOff);
        QCOMPARE(best.bestNode().pairs, (eOn < eOff ? on : off).bestNode().pairs);
        QCOMPARE(best.bestNode().phi.deformationNormalizer, joint);
    }

    void theLaidAlongRunReusesTheNodesItSharesWithTheOther() {
        // Nodes of the laid-along run with no limb laid along have the same φ(c) as in the
        // run without: taken from it (CorrespondenceSearchOptions::reuse), the search must
        // come out exactly as when it fits and evaluates them itself (warm start off: every
        // evaluation is independent of the evaluator's history).
        ProblemOptions po;
        po.baseProxyFaces = po.animalProxyFaces = 1500;
        po.deformerParameters["warm-start"] = 0;
        const DesignProblem problem(makeDefaultShape("stool"), makeDefaultShape("octopus"), po);
        EvaluatorPool pool(problem, host_, 2);
        CorrespondenceSearchOptions o;
        o.nodeBudget = 60;
        o.alignment.rotateLimbs = false;
        const CorrespondenceSearchResult plain = CorrespondenceSearch(problem, pool, o).run();
        o.alignment.rotateLimbs = true;
        const CorrespondenceSearchResult fresh = CorrespondenceSearch(problem, pool, o).run();
        o.reuse = &plain;
        const CorrespondenceSearchResult reusing = CorrespondenceSearch(problem, pool, o).run();
        qInfo("stool + octopus: %d of %d laid-along nodes taken from the other run", reusing.reused,
              static_cast<int>(reusing.nodes.size()));
        QCOMPARE(fresh.reused, 0);
        QVERIFY(reusing.reused > 0);
        QVERIFY(reusing.reused < static_cast<int>(reusing.nodes.size()));  // the laid-along limbs are fitted
        QCOMPARE(reusing.nodes.size(), fresh.nodes.size());
        QCOMPARE(reusing.deformationNormalizer, fresh.deformationNormalizer);
        QCOMPARE(reusing.best, fresh.best);
        for (std::size_t i = 0; i < fresh.nodes.size(); ++i) {
            QCOMPARE(reusing.nodes[i].pairs, fresh.nodes[i].pairs);
            QCOMPARE(reusing.nodes[i].feasible(), fresh.nodes[i].feasible());
            if (fresh.nodes[i].feasible())
                QVERIFY2(std::abs(reusing.nodes[i].total({}) - fresh.nodes[i].total({})) < 1e-9,
                         qPrintable(QString("node %1: %2 against %3").arg(i).arg(reusing.nodes[i].total({})).arg(fresh.nodes[i].total({}))));
        }
        // A run that laid limbs along is never reused.
        o.reuse = &fresh;
        QCOMPARE(CorrespondenceSearch(problem, pool, o).run().reused, 0);
    }

    void jointNormalizerIsTheMedianOverBothSearches() {
        // Hand-built runs: raw deformations (value × own D_m) 2·1, 4·1 | 3·2, 5·2, 7·2 →
        // {2, 4, 6, 10, 14}, median 6. Placements and roots do not count.
        auto node = [](double value, int depth, bool placement) {
            CorrespondenceNode n;
            n.depth = depth;
            n.placement = placement;
            n.pairs = depth > 0 ? std::vector<std::pair<int, int>>{{1, 1}} : std::vector<std::pair<int, int>>{};
            TermValue d;
            d.id = "animal-deformation";
            d.value = value;
            d.normalisedBySearchDm = true;
            TermValue g;
            g.id = "gash";
            g.value = 0.5;
            n.terms = {d, g};
            return n;
        };
        CorrespondenceSearchResult a, b;
        a.deformationNormalizer = 1;
        a.nodes = {node(0, 0, false), node(2, 1, false), node(4, 2, false), node(100, 0, true)};
        b.deformationNormalizer = 2;
        b.nodes = {node(3, 1, false), node(5, 1, false), node(7, 2, false)};
        QCOMPARE(rawSearchDeformations(a), (std::vector<double>{2, 4}));
        QCOMPARE(jointDeformationNormalizer({&a, &b}), 6.0);
        renormalizeSearch(b, 6.0, {});
        QCOMPARE(b.deformationNormalizer, 6.0);
        QCOMPARE(b.nodes[0].terms[0].value, 1.0);  // 3·2/6
        QCOMPARE(b.nodes[0].terms[1].value, 0.5);  // not normalised by D_m: unchanged
        QCOMPARE(b.nodes[0].phi.deformationNormalizer, 6.0);
        QCOMPARE(b.best, 0);  // the lowest total, 1.5
        // A run that sampled its D_m counts only its samples.
        b.normalizerSample = {2};
        QCOMPARE(rawSearchDeformations(b).size(), std::size_t(1));
        QCOMPARE(rawSearchDeformations(b)[0], 14.0);
        QCOMPARE(jointDeformationNormalizer({}), 0.0);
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
