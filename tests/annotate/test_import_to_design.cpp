// Issue 16's "done when": a raw, unlabelled chair and horse from the shared benchmark go
// from import to a one-piece design with no hand edits. Each mesh is annotated as
// `zoomorph annotate MESH -o DIR --role R [--category C]` does it (its human segmentation
// sidecar N_0.seg is ignored: the SDF segmentation, names, upright, rig and suggested
// labels are all automatic), written to a folder, loaded back from the files as
// `zoomorph design --base DIR/101.off --animal DIR/382.off` loads them, and designed with the
// engine's DesignRun. The report's quality section must say one closed, manifold piece.
#include "annotate/AutoAnnotate.h"
#include "annotate/DefaultLabelReferences.h"
#include "pluginhost/PluginHost.h"
#include "run/DesignReportJson.h"
#include "run/DesignRun.h"
#include "shape/ShapeIO.h"

#include "TestData.h"

#include <QTemporaryDir>
#include <QtTest>

using namespace zm;

namespace {
/// Annotates a raw benchmark mesh into `dir` and returns the written mesh's path.
std::string annotateInto(const QString& rel, ShapeRole role, const std::string& category, const QTemporaryDir& dir) {
    LoadedShape l = loadShape(zmtest::sharedPath(rel));
    l.shape.faceSegments.clear();  // raw: not the annotators' segmentation
    l.shape.annotations = ShapeAnnotations{};
    l.shape.annotations.name = l.shape.name;
    l.shape.annotations.category = category;
    AnnotateOptions o;
    o.role = role;
    const std::vector<Shape> references = defaultLabelReferences(category);
    o.labelReferences = shapePointers(references);
    const AnnotateReport r = annotateShape(l.shape, o);
    std::string names;
    for (const auto& [id, info] : l.shape.annotations.segments) names += info.name + (info.salient ? "* " : " ");
    qInfo("%s: up %s (confidence %.2f), %d segments, rigged %d, labels from %d: %s", qPrintable(rel),
          r.up.toString().c_str(), r.upright.confidence, r.segments, int(r.rigged), r.labels.references, names.c_str());
    return saveShape(l.shape, dir.path().toStdString(), l.shape.name, "off");
}
}  // namespace

class TestImportToDesign : public QObject {
    Q_OBJECT
    PluginHost host_;

private slots:
    void initTestCase() {
        host_.loadFrom({ZM_PLUGIN_DIR});
        if (host_.energyTermIds().empty()) QSKIP("no energy-term plugins (build zm_plugins)");
    }

    void rawChairAndHorseBecomeAOnePieceDesign() {
        ZM_REQUIRE_SHARED_DATA();
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const std::string chairPath = annotateInto(QStringLiteral("benchmark/101.off"), ShapeRole::Base, "chair", dir);
        const std::string horsePath = annotateInto(QStringLiteral("benchmark/382.off"), ShapeRole::Animal, "", dir);

        // Loaded back from the written files only (no sidecar of the benchmark folder).
        const LoadedShape chair = loadShape(chairPath), horse = loadShape(horsePath);
        for (const LoadedShape* l : {&chair, &horse})
            for (const std::string& w : l->warnings) qInfo("%s: %s", l->meshPath.c_str(), w.c_str());
        QVERIFY(chair.shape.annotations.role == ShapeRole::Base);
        QVERIFY(horse.shape.annotations.role == ShapeRole::Animal);
        QVERIFY2(horse.shape.annotations.lbs.has_value(), "the horse was not rigged");

        DesignRequest request;
        request.base = chair.shape;
        request.baseId = chairPath;
        request.animals.push_back({horse.shape, horsePath, {}, horsePath});
        // A short search and refinement, as in docs/library-and-kernel.md (--generations 3
        // --search-seconds 20): enough for a design, which is all this test asks for.
        request.optimizer.maxGenerations = 3;
        request.optimizer.searchSeconds = 20;
        RunControl control;
        const DesignOutcome out = runDesign(request, host_, control);

        // The report as `zoomorph design --report` writes it.
        const nlohmann::ordered_json q = designReportJson(out.report).at("quality");
        qInfo("design: %d faces, quality %s", out.mesh.faceCount(), q.dump().c_str());
        QVERIFY(out.mesh.faceCount() > 0);
        QCOMPARE(q.at("pieces").get<int>(), 1);
        QVERIFY(q.at("closed").get<bool>());
        QVERIFY(q.at("manifold").get<bool>());
    }
};

QTEST_APPLESS_MAIN(TestImportToDesign)
#include "test_import_to_design.moc"
