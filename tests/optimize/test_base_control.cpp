// Base-shape control (Section 8, optimize/BaseShapeControl.h): gradient descent on the
// base scales only, the animal following its corresponding base segments.
#include "library/DefaultLibrary.h"
#include "optimize/BaseShapeControl.h"
#include "optimize/DesignOptimizer.h"

#include <QtTest>

#include "core/Error.h"

#include <cmath>

using namespace zm;

class TestBaseControl : public QObject {
    Q_OBJECT
    PluginHost host_;
    std::unique_ptr<DesignProblem> problem_;
    Configuration searched_;
    double dm_ = 1;

private slots:
    void initTestCase() {
        host_.loadFrom({ZM_PLUGIN_DIR});
        ProblemOptions o;
        o.baseProxyFaces = o.animalProxyFaces = 1500;
        o.deformerParameters["warm-start"] = 0;
        problem_ = std::make_unique<DesignProblem>(makeDefaultShape("stool"), makeDefaultShape("dog"), o);
        OptimizerOptions oo;
        oo.searchNodeBudget = 80;
        DesignOptimizer optimizer(*problem_, host_, oo);
        const CorrespondenceSearchResult r = optimizer.searchCorrespondence({}, nullptr);
        QVERIFY(r.best >= 0);
        searched_ = r.bestNode().phi;
        dm_ = r.deformationNormalizer;
        QVERIFY2(!searched_.correspondence.empty(), "the stool/dog search should pair at least one segment");
    }

    void unchangedScalesLeaveTheAnimalWhereItWas() {
        EnergyEvaluator e(*problem_, host_);
        BaseShapeControl control(*problem_, e, searched_);
        const Configuration same = control.follow(searched_.baseScales);
        for (std::size_t h = 0; h < same.animalHandles.size(); ++h)
            QVERIFY((same.animalHandles[h] - searched_.animalHandles[h]).norm() < 1e-12);
        int carried = 0;
        for (int c : control.handleCarriers()) carried += c >= 0;
        QVERIFY(carried == static_cast<int>(searched_.animalHandles.size()));  // all follow a paired part
    }

    void theWeightTradesBaseAgainstAnimalDeformation() {
        // From a base stretched unevenly (Eq. 4 charges differences between a part's axis
        // scales, not a uniform scale), a heavy base weight must pull the
        // base back towards rest (lower E_df^b) further than a light one, and every update
        // must lower the energy it minimises.
        Configuration stretched = searched_;
        for (std::size_t i = 0; i < stretched.baseScales.size(); ++i) stretched.baseScales[i] *= i % 2 ? 0.75 : 1.4;
        double baseEnergy[2];
        const double weights[2] = {0.05, 20.0};
        for (int k = 0; k < 2; ++k) {
            EnergyEvaluator e(*problem_, host_);
            e.setDeformationNormalizer(dm_);
            BaseShapeControl control(*problem_, e, stretched);
            const EnergyWeights w{{"base-deformation", weights[k]}};
            const double before = e.evaluateDeformationOnly(control.follow(stretched.baseScales), w).total;
            const BaseControlUpdate u = control.update(weights[k], {}, 40);
            qInfo("w = %.2f: E %.5f -> %.5f in %d steps (%d evaluations, %.1f ms)", weights[k], before, u.energy.total,
                  u.iterations, u.evaluations, 1000 * u.seconds);
            QVERIFY(u.energy.total <= before);
            QVERIFY(u.energy.total < before - 1e-6);
            baseEnergy[k] = u.energy.term("base-deformation");
        }
        QVERIFY2(baseEnergy[1] < baseEnergy[0], qPrintable(QString("%1 vs %2").arg(baseEnergy[1]).arg(baseEnergy[0])));
        EnergyEvaluator e(*problem_, host_);
        BaseShapeControl control(*problem_, e, searched_);
        QVERIFY_THROWS_EXCEPTION(UsageError, control.update(-1));
    }
};

QTEST_GUILESS_MAIN(TestBaseControl)
#include "test_base_control.moc"
