// The engine's DesignRun (app/engine/run): one set of defaults; pins that hold for their own
// animal only (issue 15: `--pose` with two animals pinned the second animal's handles with
// the first one's indices); a report that reads back as written; loose fragments in the
// report; cancel and pause at the checkpoints.
#include "core/Error.h"
#include "library/DefaultLibrary.h"
#include "pluginhost/PluginHost.h"
#include "run/DesignReportJson.h"
#include "run/DesignRun.h"

#include <QtTest>

#include <algorithm>
#include <thread>

using namespace zm;

namespace {
/// A small, quick request: two default shapes, small proxies, a short search and refinement.
DesignRequest smallRequest(const char* base, std::vector<const char*> animals) {
    DesignRequest r;
    r.base = makeDefaultShape(base);
    r.baseId = base;
    for (const char* a : animals) r.animals.push_back({makeDefaultShape(a), a, {}, {}});
    r.proxyFaces = 800;
    r.optimizer.maxGenerations = 3;
    r.optimizer.searchNodeBudget = 30;
    return r;
}

bool pinsHandle(const Configuration& c, int h) {
    return std::find(c.pinnedHandles.begin(), c.pinnedHandles.end(), h) != c.pinnedHandles.end();
}
}  // namespace

class TestDesignRun : public QObject {
    Q_OBJECT
    PluginHost host_;

private slots:
    void initTestCase() {
        host_.loadFrom({ZM_PLUGIN_DIR});
        if (host_.energyTermIds().empty()) QSKIP("no energy-term plugins (build zm_plugins)");
    }

    void oneSetOfDefaults() {
        const DesignRequest r;
        QCOMPARE(r.proxyFaces, 3000);  // `zoomorph design` always used 3000
        QVERIFY(r.automaticRemovals);  // on, as `zoomorph design` always had them
        QCOMPARE(r.looseFragmentFraction, 0.005);
        QCOMPARE(r.start, DesignStart::Search);
        const ProblemOptions o = designProblemOptions(r);
        QCOMPARE(o.baseProxyFaces, 3000);
        QCOMPARE(o.animalProxyFaces, 3000);
        QCOMPARE(o.deformerParameters.at("warm-start"), 0.0);
    }

    void pinsHoldForTheirOwnAnimalOnly() {
        // A first run gives a handle position that is feasible for the first animal.
        RunControl control;
        const DesignOutcome free = runDesign(smallRequest("table", {"dog"}), host_, control);
        const Vec3 position = free.configuration.animalHandles.at(1);
        DesignRequest r = smallRequest("table", {"dog", "cow"});
        r.animals[0].pins = {{1, position}};
        const DesignOutcome two = runDesign(r, host_, control);
        QCOMPARE(two.report.animals.size(), std::size_t(2));
        const AnimalDesignReport& dog = two.report.animals[0];
        const AnimalDesignReport& cow = two.report.animals[1];
        QVERIFY(pinsHandle(dog.refined, 1));
        QVERIFY((dog.refined.animalHandles.at(1) - position).norm() < 1e-9);  // held where pinned
        QCOMPARE(dog.pins.size(), std::size_t(1));
        // The cow was not pinned with the dog's handle index (before issue 15 it was).
        QVERIFY(cow.pins.empty());
        QVERIFY2(cow.refined.pinnedHandles.empty(), "the second animal inherited the first one's pins");
        QCOMPARE(two.deformedAnimals.size(), std::size_t(2));
        QVERIFY(two.mesh.faceCount() > 0);
    }

    void aPinBeyondTheAnimalsHandlesIsRefused() {
        DesignRequest r = smallRequest("table", {"dog"});
        r.animals[0].pins = {{100000, Vec3::Zero()}};
        RunControl control;
        QVERIFY_THROWS_EXCEPTION(UsageError, runDesign(r, host_, control));
        r = smallRequest("table", {"dog"});
        r.removeBaseSegments = {424242};
        QVERIFY_THROWS_EXCEPTION(UsageError, runDesign(r, host_, control));
    }

    void reportReadsBackAsWritten() {
        RunControl control;
        const DesignOutcome d = runDesign(smallRequest("stool", {"dog"}), host_, control);
        const nlohmann::ordered_json j = designReportJson(d.report);
        const DesignReport back = designReportFromJson(j, "test");
        QCOMPARE(QString::fromStdString(designReportJson(back).dump()), QString::fromStdString(j.dump()));
        QVERIFY(j["search"].contains("nodes"));
        QVERIFY(j["removals"].contains("looseFragmentsRemoved"));
        QCOMPARE(j["run"]["faceCount"].get<int>(), d.mesh.faceCount());
        QCOMPARE(d.report.printability.problems(), back.printability.problems());
        // Not a report: refused with the name.
        QVERIFY_THROWS_EXCEPTION(InputError, designReportFromJson(nlohmann::ordered_json::object(), "x"));
        nlohmann::ordered_json bad = j;
        bad["quality"]["animalKept"] = "lots";
        QVERIFY_THROWS_EXCEPTION(InputError, designReportFromJson(bad, "x"));
    }

    void mergeStartEvaluatesAndMergesAsGiven() {
        RunControl control;
        const DesignOutcome first = runDesign(smallRequest("stool", {"dog"}), host_, control);
        DesignRequest r = smallRequest("stool", {"dog"});
        r.problem = first.problem;
        r.search = first.search;
        r.start = DesignStart::Merge;
        r.startConfiguration = first.configuration;
        r.origin = "control";
        const DesignOutcome again = runDesign(r, host_, control);
        QCOMPARE(again.report.animals[0].generations, 0);
        QCOMPARE(again.report.animals[0].refinedEnergy.total, first.report.animals[0].refinedEnergy.total);
        QCOMPARE(again.mesh.faceCount(), first.mesh.faceCount());  // the same configuration, the same merge
        QCOMPARE(again.report.origin, std::string("control"));
        QVERIFY(!again.report.search);
    }

    void cancelAndPauseAtCheckpoints() {
        RunControl control;
        control.cancel();
        QVERIFY_THROWS_EXCEPTION(CancelledError, runDesign(smallRequest("stool", {"dog"}), host_, control));

        RunControl paused;
        paused.setPaused(true);
        std::thread worker([&] {
            try {
                paused.checkpoint();
            } catch (const CancelledError&) {
            }
        });
        for (int i = 0; i < 200 && !paused.waiting(); ++i) QTest::qSleep(5);
        QVERIFY(paused.waiting());
        QCOMPARE(paused.steps(), 1LL);
        paused.setPaused(false);
        worker.join();
        QVERIFY(!paused.waiting());
        QVERIFY(!paused.cancelled());
    }
};

QTEST_APPLESS_MAIN(TestDesignRun)
#include "test_design_run.moc"
