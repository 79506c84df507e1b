// Issue 15: one design, two front ends. The same request through `zoomorph design` (the
// real executable) and through the studio's DesignJob (document layer, no display) gives
// the same mesh and the same report figures — both are adapters over the engine's
// DesignRun, with one set of defaults (the studio used to start with automatic removals
// off and 2000 proxy faces, and dropped the loose-fragment report).
#include "document/DesignJob.h"
#include "document/DesignRunAdapter.h"
#include "document/ProjectDocument.h"
#include "document/ProjectFile.h"
#include "document/ShapeSource.h"

#include "io/MeshIO.h"
#include "run/DesignReportJson.h"

#include <QCoreApplication>
#include <QFile>
#include <QProcess>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include <fstream>

using namespace zm;
using namespace zm::doc;

namespace {
using json = nlohmann::ordered_json;

/// The report without what legitimately differs: timings, the ids the front ends give the
/// shapes (a path, a project id) and the CLI's output path.
json comparable(json j) {
    for (const char* key : {"timings", "output", "base", "animal"}) j.erase(key);
    j["quality"].erase("seconds");
    if (j["search"].contains("seconds")) j["search"].erase("seconds");
    return j;
}

json readJson(const QString& path) {
    std::ifstream in(path.toStdString());
    return json::parse(in);
}

Shape library(const char* name) { return defaultShapeResolver()(ShapeSource::library(QString::fromLatin1(name))); }
}  // namespace

class TestDesignEquivalence : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;

private slots:
    void studioDefaultsAreTheDesignDefaults() {
        const doc::DesignJobRequest studio;
        const zm::DesignRequest engine;
        QCOMPARE(studio.proxyFaces, engine.proxyFaces);
        QCOMPARE(studio.automaticRemovals, engine.automaticRemovals);
        QVERIFY(studio.automaticRemovals);
        QCOMPARE(studio.generations, engine.optimizer.maxGenerations);
        QCOMPARE(studio.seed, engine.optimizer.seed);
        QCOMPARE(studio.threads, engine.optimizer.threads);
    }

    void sameRequestSameDesignThroughCliAndStudio() {
        auto plugins = std::make_shared<PluginService>();
        if (plugins->host().energyTermIds().empty()) QSKIP("no energy-term plugins beside the test (build zm_plugins)");
        const QString mesh = dir_.filePath(QStringLiteral("cli.ply")), report = dir_.filePath(QStringLiteral("cli.json"));
        QProcess cli;
        cli.start(QStringLiteral(ZM_ZOOMORPH), {"design", "--base", "chair", "--animal", "horse", "-o", mesh, "--report", report,
                                                "--proxy-faces", "1000", "--generations", "4"});
        QVERIFY(cli.waitForFinished(600000));
        QVERIFY2(cli.exitCode() == 0, cli.readAllStandardError().constData());

        DesignJob job(plugins);
        QSignalSpy finished(&job, &DesignJob::finished);
        doc::DesignJobRequest r;
        r.base = library("chair");
        r.animal = library("horse");
        r.baseId = QStringLiteral("chair-id");
        r.animalId = QStringLiteral("horse-id");
        r.proxyFaces = 1000;
        r.generations = 4;
        QVERIFY(job.start(r));
        QVERIFY(finished.wait(600000));
        const DesignJobResult out = finished.at(0).at(0).value<DesignJobResult>();
        QVERIFY2(out.status == DesignJobResult::Status::Ok, qPrintable(out.error));
        const DesignResult& d = *out.result;

        // The same mesh (the CLI's through its PLY file).
        const TriangleMesh written = readMesh(mesh.toStdString());
        QCOMPARE(written.faceCount(), d.mesh.faceCount());
        QCOMPARE(written.vertexCount(), d.mesh.vertexCount());
        QVERIFY(written.faces == d.mesh.faces);
        double deviation = 0;
        for (int v = 0; v < written.vertexCount(); ++v)
            deviation = std::max(deviation, (written.vertices[v] - d.mesh.vertices[v]).norm());
        QVERIFY2(deviation < 1e-5 * d.mesh.bounds().diagonal().norm(), qPrintable(QString::number(deviation)));

        // The same report, figure for figure.
        const json cliReport = readJson(report), studioReport = json::parse(d.reportJson);
        const std::string a = comparable(cliReport).dump(1), b = comparable(studioReport).dump(1);
        QCOMPARE(QString::fromStdString(b), QString::fromStdString(a));
        QCOMPARE(studioReport["animal"].get<std::string>(), std::string("horse-id"));
        // The document's own fields are read from that report.
        QCOMPARE(d.refinedEnergy, cliReport["energy"]["afterRefinement"]["total"].get<double>());
        QCOMPARE(d.generations, cliReport["refinement"]["generations"].get<int>());
        const DesignReport back = designReport(d);
        QCOMPARE(d.quality, QString::fromStdString(qualitySummary(back.quality)));
        QCOMPARE(d.removals.size(), qsizetype(back.automaticRemovals.size() + back.looseFragmentsRemoved.size()));

        // The project file stores that report as it is: reopened, it reads back the same.
        ProjectContents project;
        project.shapes.push_back({QStringLiteral("chair-id"), ShapeSource::library(QStringLiteral("chair")),
                                  std::make_shared<Shape>(r.base), false, false, {}});
        project.shapes.push_back({QStringLiteral("horse-id"), ShapeSource::library(QStringLiteral("horse")),
                                  std::make_shared<Shape>(r.animal), false, false, {}});
        project.baseId = r.baseId;
        project.animalId = r.animalId;
        project.result = out.result;
        const QString path = dir_.filePath(QStringLiteral("p.zoomorph"));
        saveProject(project, path);
        const ProjectContents reopened = loadProject(path);
        QVERIFY(reopened.result);
        // (Qt's JSON objects keep their keys sorted, so the order of keys, e.g. of the terms, is
        // not kept: compared as unordered JSON.)
        const nlohmann::json saved = nlohmann::json::parse(designReportJson(back).dump());
        const nlohmann::json read = nlohmann::json::parse(designReportJson(designReport(*reopened.result)).dump());
        QVERIFY(saved == read);
        QCOMPARE(designReport(*reopened.result).quality.animalKept, back.quality.animalKept);
    }

    void studioReportsLooseFragments() {
        DesignReport report;
        report.requestedRemovals = {3};
        report.requestedRemovalNames = {"leg"};
        report.looseFragmentsRemoved = {12, 7};
        const QStringList lines = removalLines(report);
        QCOMPARE(lines.size(), 3);
        QVERIFY(lines[0].contains(QStringLiteral("leg")));
        QVERIFY(lines[1].contains(QStringLiteral("12 faces")));
        QVERIFY(lines[2].contains(QStringLiteral("7 faces")));
    }
};

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);  // no display needed
    TestDesignEquivalence test;
    return QTest::qExec(&test, argc, argv);
}

#include "test_design_equivalence.moc"
