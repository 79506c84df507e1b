// The open deformer extension point (SDK 1.3): a `.shape.json` "deformer" block of a type
// the engine does not know is kept verbatim, handed to the plugin of that id, which the
// engine chooses by the type; handle counts and handle lines come from the deformer; an
// unknown type is an input error naming the file, the type and the loaded deformers. Uses
// the example plugin plugins/example-bend, built into ZM_EXAMPLE_BEND_DIR.
#include "core/Error.h"
#include "energy/AnimalDeformerBinding.h"
#include "energy/EnergyEvaluator.h"
#include "library/DefaultLibrary.h"
#include "pluginhost/PluginHost.h"
#include "run/DesignRun.h"
#include "shape/AnnotationsJson.h"
#include "shape/ShapeIO.h"

#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <functional>

using namespace zm;

namespace {
const std::string kExampleShape = std::string(ZM_SOURCE_ROOT) + "/plugins/example-bend/shapes/dolphin-bend.ply";
const std::string kExampleAnnotations = std::string(ZM_SOURCE_ROOT) + "/plugins/example-bend/shapes/dolphin-bend.shape.json";

const char* kAnimalJson = R"({"format": "zoomorph-shape", "version": 1, "role": "animal", "up": "+y",
  "segments": {"0": {"name": "body", "vdr": {"zone": "free", "distance": "inf"}, "salient": true}},
  "deformer": {"type": "bend", "handles": 7, "axis": "x", "x-note": {"nested": [1, 2]}}})";

std::string messageOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const std::exception& e) {
        return e.what();
    }
    return {};
}

/// The example animal with its block's handle count replaced.
Shape exampleWithHandles(int handles) {
    Shape s = loadShape(kExampleShape).shape;
    s.annotations.pluginDeformer->json = R"({"type":"bend","axis":"auto","handles":)" + std::to_string(handles) + "}";
    return s;
}

ProblemOptions smallProblem() {
    ProblemOptions o;
    o.baseProxyFaces = o.animalProxyFaces = 1200;
    o.registrationSamples = 300;
    return o;
}
}  // namespace

class TestPluginDeformer : public QObject {
    Q_OBJECT
    PluginHost builtIn_, withBend_;

private slots:
    void initTestCase() {
        builtIn_.loadFrom({ZM_PLUGIN_DIR});
        withBend_.loadFrom({ZM_PLUGIN_DIR, ZM_EXAMPLE_BEND_DIR});
        if (builtIn_.energyTermIds().empty()) QSKIP("no energy-term plugins (build zm_plugins)");
        const auto ids = withBend_.deformerIds();
        QVERIFY2(std::find(ids.begin(), ids.end(), "bend") != ids.end(), "the example bend plugin did not load");
    }

    void opaqueBlockIsKeptVerbatimAndRoundTrips() {
        const ShapeAnnotations a = parseAnnotationsJson(kAnimalJson, "animal.shape.json", ".", false);
        QVERIFY(a.pluginDeformer);
        QVERIFY(!a.lbs && !a.ffd);
        QCOMPARE(a.deformerId(), std::string("bend"));
        // Keys in the file's order, nested values and extension keys included.
        QCOMPARE(a.pluginDeformer->json,
                 std::string(R"({"type":"bend","handles":7,"axis":"x","x-note":{"nested":[1,2]}})"));
        const std::string saved = annotationsToJson(a, "");
        const ShapeAnnotations again = parseAnnotationsJson(saved, "saved.shape.json", ".", false);
        QCOMPARE(again.pluginDeformer, a.pluginDeformer);
        QCOMPARE(annotationsToJson(again, ""), saved);
    }

    void opaqueBlockSurvivesSaveAndLoad() {
        QTemporaryDir dir;
        const Shape s = loadShape(kExampleShape).shape;
        const std::string mesh = saveShape(s, dir.path().toStdString(), "copy");
        const Shape back = loadShape(mesh).shape;
        QVERIFY(back.annotations.pluginDeformer);
        QCOMPARE(*back.annotations.pluginDeformer, *s.annotations.pluginDeformer);
    }

    void badTypeIsRefusedWithTheKey() {
        std::string text = kAnimalJson;
        text.replace(text.find("\"bend\""), 6, "\"no such\"");
        const std::string m = messageOf([&] { parseAnnotationsJson(text, "odd.shape.json", ".", false); });
        QVERIFY2(m.find("odd.shape.json") != std::string::npos && m.find("deformer.type") != std::string::npos, m.c_str());
    }

    void unknownTypeNamesTheFileTheTypeAndTheLoadedDeformers() {
        const LoadedShape animal = loadShape(kExampleShape);
        const std::string m = messageOf([&] { requireDeformer(builtIn_, animal.shape.annotations, animal.annotationsPath); });
        QVERIFY2(m.find(kExampleAnnotations) != std::string::npos, m.c_str());
        QVERIFY2(m.find("\"bend\"") != std::string::npos, m.c_str());
        QVERIFY2(m.find("lbs") != std::string::npos && m.find("ffd") != std::string::npos, m.c_str());
        // The engine's design run says the same before any work, as an input error naming
        // the animal's file (the studio passes it as the source; its id is a project id).
        DesignRequest r;
        r.base = makeDefaultShape("mug");
        r.animals.push_back({animal.shape, "s2", {}, animal.annotationsPath});
        RunControl control;
        QVERIFY_THROWS_EXCEPTION(InputError, runDesign(r, builtIn_, control));
        const std::string run = messageOf([&] { runDesign(r, builtIn_, control); });
        QVERIFY2(run.find(kExampleAnnotations) != std::string::npos && run.find("\"bend\"") != std::string::npos, run.c_str());
        // Without a source (a library shape) the message names the shape and its id.
        r.animals[0].source.clear();
        const std::string named = messageOf([&] { runDesign(r, builtIn_, control); });
        QVERIFY2(named.find(animal.shape.name + " (s2)") != std::string::npos, named.c_str());
    }

    void unknownTypeFailsTheCommandLine() {
        QProcess p;
        p.start(ZM_ZOOMORPH, {"design", "--base", "mug", "--animal", QString::fromStdString(kExampleShape), "-o",
                              QDir::temp().filePath("zm-unknown-deformer.ply")});
        QVERIFY(p.waitForFinished(120000));
        const QString err = QString::fromUtf8(p.readAllStandardError());
        QCOMPARE(p.exitCode(), 1);  // malformed or inconsistent input file
        QVERIFY2(err.contains(QString::fromStdString(kExampleAnnotations)) && err.contains("\"bend\"") &&
                     err.contains("lbs") && err.contains("ffd"),
                 qPrintable(err));
    }

    void reorientNamesThePluginBlockItCannotRotate() {
        // `zoomorph reorient` rotates the mesh and any skeleton; an opaque plugin block (its
        // axes, positions) it cannot rotate: it is written back unchanged and named in a
        // warning on the annotation file, the command still succeeding.
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        for (const char* ext : {".ply", ".seg", ".shape.json"})
            QVERIFY(QFile::copy(QString::fromStdString(std::string(ZM_SOURCE_ROOT) + "/plugins/example-bend/shapes/dolphin-bend" + ext),
                                dir.filePath(QString("dolphin-bend") + ext)));
        QProcess p;
        p.start(ZM_ZOOMORPH, {"reorient", dir.filePath("dolphin-bend.ply"), "--rotate", "y:90", "-o", dir.filePath("turned.ply")});
        QVERIFY(p.waitForFinished(60000));
        const QString err = QString::fromUtf8(p.readAllStandardError());
        QVERIFY2(p.exitCode() == 0, qPrintable(err));
        QVERIFY2(err.contains("warning: ") && err.contains(dir.filePath("dolphin-bend.shape.json")) && err.contains("\"bend\" deformer block"),
                 qPrintable(err));
        const Shape before = loadShape(dir.filePath("dolphin-bend.ply").toStdString()).shape;
        const Shape after = loadShape(dir.filePath("turned.ply").toStdString()).shape;
        QVERIFY(after.annotations.pluginDeformer.has_value());
        QCOMPARE(after.annotations.pluginDeformer->json, before.annotations.pluginDeformer->json);
        QVERIFY((after.mesh.vertices[0] - before.mesh.vertices[0]).norm() > 1e-6);  // the mesh did turn
        // A shape without a plugin block gets no warning.
        QProcess q;
        q.start(ZM_ZOOMORPH, {"reorient", "horse", "--rotate", "y:90", "-o", dir.filePath("horse.ply")});
        QVERIFY(q.waitForFinished(60000));
        const QString qerr = QString::fromUtf8(q.readAllStandardError());
        QVERIFY2(q.exitCode() == 0 && !qerr.contains("warning"), qPrintable(qerr));
    }

    void deformerIsChosenByTypeAndCountsItsHandles() {
        const Shape mug = makeDefaultShape("mug");
        for (int handles : {5, 7}) {
            const DesignProblem problem(mug, exampleWithHandles(handles), smallProblem());
            QCOMPARE(problem.deformerId(), std::string("bend"));
            EnergyEvaluator evaluator(problem, withBend_);
            QCOMPARE(evaluator.restConfiguration().deformer, std::string("bend"));
            QCOMPARE(evaluator.handleCount(), handles);  // the deformer's count, from its block
            const HandleDisplay display = handleDisplay(problem, withBend_);
            QCOMPARE(display.handles.size(), std::size_t(handles));
            QCOMPARE(display.edges.size(), std::size_t(handles - 1));
        }
        // The built-ins are chosen by their types too, and draw their bones / lattice lines.
        const DesignProblem horse(makeDefaultShape("chair"), makeDefaultShape("horse"), smallProblem());
        QCOMPARE(horse.deformerId(), std::string("lbs"));
        const HandleDisplay bones = handleDisplay(horse, withBend_);
        QCOMPARE(bones.handles.size(), horse.animal().annotations.lbs->skeleton.joints.size());
        QCOMPARE(bones.edges.size(), horse.animal().annotations.lbs->skeleton.bones.size());
        Shape lattice = makeDefaultShape("horse");
        lattice.annotations.clearDeformer();
        lattice.annotations.ffd = FfdDeformerSpec{3, 2, 2};
        const DesignProblem ffd(makeDefaultShape("chair"), lattice, smallProblem());
        const HandleDisplay lines = handleDisplay(ffd, withBend_);
        QCOMPARE(lines.handles.size(), std::size_t(12));
        QCOMPARE(lines.edges.size(), std::size_t(2 * 2 * 2 + 3 * 1 * 2 + 3 * 2 * 1));  // along x, y, z
    }

    void aDesignRunsWithTheExampleDeformer() {
        DesignRequest r;
        r.base = makeDefaultShape("mug");
        r.baseId = "mug";
        r.animals.push_back({loadShape(kExampleShape).shape, kExampleShape, {}, kExampleShape});
        r.proxyFaces = 800;
        r.optimizer.maxGenerations = 3;
        r.optimizer.searchNodeBudget = 20;
        RunControl control;
        const DesignOutcome d = runDesign(r, withBend_, control);
        QCOMPARE(d.configuration.deformer, std::string("bend"));
        QCOMPARE(d.configuration.animalHandles.size(), std::size_t(5));
        QCOMPARE(d.handleEdges.size(), std::size_t(4));
        QVERIFY(d.report.quality.closed);
        QVERIFY(d.mesh.faceCount() > 0);
    }
};

QTEST_GUILESS_MAIN(TestPluginDeformer)
#include "test_plugin_deformer.moc"
