// `zoomorph design`, `search` and `refine` end to end, as a user runs them (the real
// executable): results closed, manifold and one piece; the report and the exported parts
// reload; a searched configuration refines and resumes; bad input exits with a message.
#include "io/MeshIO.h"
#include "merge/Printability.h"
#include "shape/ShapeIO.h"
#include "../support/TestData.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

using namespace zm;

namespace {

struct Run {
    int code = -1;
    QString err;
    QString out;
};

Run zoomorph(const QStringList& args) {
    QProcess p;
    p.start(QStringLiteral(ZM_ZOOMORPH), args);
    p.waitForFinished(600000);
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2, QString::fromUtf8(p.readAllStandardError()),
            QString::fromUtf8(p.readAllStandardOutput())};
}

QJsonObject readJson(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return {};
    return QJsonDocument::fromJson(f.readAll()).object();
}

void checkPrintable(const QString& path) {
    const TriangleMesh m = readMesh(path.toStdString());
    const PrintabilityReport p = printabilityReport(m);
    QVERIFY2(p.topology.closed(), qPrintable(path));
    QVERIFY2(p.topology.manifold(), qPrintable(path));
    QCOMPARE(p.topology.components, 1);
    QVERIFY(p.volume > 0);
}

}  // namespace

class TestDesignCli : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    QString at(const QString& name) const { return dir_.filePath(name); }

private slots:
    void designsADefaultLibraryPairAndExportsReload() {
        // (chair + cow: since issue 14's search changes stool + dog comes out in three pieces,
        // and since E_vs is relative to the animal alone (session 8) table + cow in two, with
        // its tail cut off by the table top's restricted zone: design-quality failures the
        // suite reports, docs/results.md; this test is about the pipeline and its exports.)
        const Run r = zoomorph({"design", "--base", "chair", "--animal", "cow", "-o", at("chair-cow.ply"), "--report",
                                at("report.json"), "--export-parts", at("parts"), "--render", at("chair-cow.png"),
                                "--generations", "15"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        checkPrintable(at("chair-cow.ply"));
        QVERIFY(QFileInfo(at("chair-cow.png")).size() > 1000);
        const QJsonObject report = readJson(at("report.json"));
        QVERIFY(report["printability"].toObject()["printable"].toBool());
        QVERIFY(report["search"].toObject()["nodes"].toInt() > 0);
        QVERIFY(report["energy"].toObject()["afterRefinement"].toObject()["total"].toDouble() <=
                report["energy"].toObject()["afterSearch"].toObject()["total"].toDouble() + 1e-9);
        QVERIFY(report["removals"].toObject().contains("automatic"));
        // The parts reload: the deformed base keeps its segmentation and labels.
        const LoadedShape base = loadShape(at("parts/deformed-base.ply").toStdString());
        QVERIFY(base.shape.segmented());
        QVERIFY(!base.shape.annotations.segments.empty());
        QVERIFY(readMesh(at("parts/deformed-animal.ply").toStdString()).faceCount() > 0);
        QVERIFY(QFile::exists(at("parts/configuration.json")));
    }

    void searchRefineAndResume() {
        Run r = zoomorph({"search", "--base", "stool", "--animal", "dog", "-o", at("phi.json"), "--report", at("search.json"),
                          "--search-nodes", "80"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonObject search = readJson(at("search.json"))["search"].toObject();
        // The budget asked for, or level 1 in full plus the deeper levels' 80 when larger.
        QVERIFY(search["budget"].toInt() >= 80);
        QVERIFY(search["nodes"].toInt() <= search["budget"].toInt());
        QVERIFY(!search["best"].toArray().isEmpty());
        // `energy --config` evaluates the searched configuration as the search did: with the
        // search's D_m (Eq. 3), so its total is the best node's.
        r = zoomorph({"energy", "--base", "stool", "--animal", "dog", "--config", at("phi.json"), "--json"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonObject energy = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QCOMPARE(energy["deformationNormalizer"].toDouble(), search["deformationNormalizer"].toDouble());
        const double bestTotal = search["best"].toArray()[0].toObject()["total"].toDouble();
        QVERIFY2(std::abs(energy["total"].toDouble() - bestTotal) <= 1e-6 * std::max(1.0, std::abs(bestTotal)),
                 qPrintable(QString("energy %1, search %2").arg(energy["total"].toDouble()).arg(bestTotal)));
        r = zoomorph({"refine", "--base", "stool", "--animal", "dog", "--configuration", at("phi.json"), "-o",
                      at("refined.json"), "--report", at("refine.json"), "--generations", "10"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonObject e = readJson(at("refine.json"))["energy"].toObject();
        QVERIFY(e["refined"].toObject()["total"].toDouble() <= e["start"].toObject()["total"].toDouble() + 1e-9);
        r = zoomorph({"refine", "--base", "stool", "--animal", "dog", "--configuration", at("refined.json"), "-o",
                      at("stiff.json"), "--base-weight", "10"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        r = zoomorph({"design", "--base", "stool", "--animal", "dog", "--start", at("stiff.json"), "-o", at("resumed.ply"),
                      "--generations", "5"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        checkPrintable(at("resumed.ply"));
    }

    void designsSeveralAnimalsOnOneBase() {  // Fig. 19a
        const Run r = zoomorph({"design", "--base", "table", "--animal", "dog", "--animal", "cow", "-o", at("two.ply"),
                                "--report", at("two.json"), "--export-parts", at("two-parts"), "--generations", "5",
                                "--search-nodes", "60"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonObject report = readJson(at("two.json"));
        QCOMPARE(report["moreAnimals"].toArray().size(), 1);
        // The second animal is not paired with a base segment the first one took.
        QSet<int> first;
        for (const auto& v : report["correspondence"].toArray()) first.insert(v.toObject()["base"].toInt());
        for (const auto& v : report["moreAnimals"].toArray()[0].toObject()["correspondence"].toArray())
            QVERIFY(!first.contains(v.toObject()["base"].toInt()));
        const TriangleMesh m = readMesh(at("two.ply").toStdString());
        QVERIFY(printabilityReport(m).topology.watertight());
        QVERIFY(readMesh(at("two-parts/deformed-animal-2.ply").toStdString()).faceCount() > 0);
    }

    void designsABenchmarkChairWithTheDefaultHorse() {
        ZM_REQUIRE_SHARED_DATA();
        const QString chair = QString::fromStdString(zmtest::sharedPath("benchmark/101.off"));
        const Run r = zoomorph({"design", "--base", chair, "--animal", "horse", "-o", at("b101.ply"), "--generations", "10"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        checkPrintable(at("b101.ply"));
    }

    // --terms chooses the energy of the optimisation (the report's per-node energies show it).
    void termsOptionChoosesTheEnergy() {
        Run r = zoomorph({"search", "--base", "stool", "--animal", "dog", "-o", at("phi-terms.json"), "--report",
                          at("search-terms.json"), "--search-nodes", "20", "--terms", "-attachment,-gash"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonArray best = readJson(at("search-terms.json"))["search"].toObject()["best"].toArray();
        QVERIFY(!best.isEmpty());
        const QJsonObject terms = best[0].toObject()["terms"].toObject();
        QVERIFY2(!terms.contains("attachment") && !terms.contains("gash"), qPrintable(QJsonDocument(terms).toJson()));
        QVERIFY(terms.contains("registration") && terms.contains("animal-deformation"));
        const QJsonArray used = readJson(at("search-terms.json"))["terms"].toArray();  // the run's terms, recorded
        QCOMPARE(used.size(), 6);
        QCOMPARE(used[0].toObject()["id"].toString(), QStringLiteral("animal-deformation"));
        r = zoomorph({"search", "--base", "stool", "--animal", "dog", "-o", at("never.json"), "--terms", "+no-such-term"});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("no-such-term"), qPrintable(r.err));
        r = zoomorph({"design", "--base", "stool", "--animal", "dog", "-o", at("never.ply"), "--terms", "gash,+x"});
        QCOMPARE(r.code, 2);
        QVERIFY(!QFile::exists(at("never.json")) && !QFile::exists(at("never.ply")));
    }

    // --param TERM.NAME=VALUE (issue 15): checked against the schema the term declares, applied
    // to the energy, and recorded with every term's weight and parameters in the design report.
    void paramOptionIsCheckedAndRecorded() {
        auto energy = [&](const QStringList& extra) {
            QProcess p;
            p.start(QStringLiteral(ZM_ZOOMORPH), QStringList{"energy", "--base", "stool", "--animal", "dog", "--json"} + extra);
            p.waitForFinished(600000);
            const QJsonObject j = QJsonDocument::fromJson(p.readAllStandardOutput()).object();
            for (const QJsonValue& t : j["terms"].toArray())
                if (t.toObject()["id"].toString() == "coincidence") return t.toObject()["value"].toDouble();
            return -1.0;
        };
        const double before = energy({}), after = energy({"--param", "coincidence.reach=0.2"});
        QVERIFY2(before >= 0 && after >= 0 && after < before, qPrintable(QStringLiteral("%1 -> %2").arg(before).arg(after)));
        const std::pair<QStringList, const char*> refused[] = {
            {{"--param", "nosuch.x=1"}, "no energy term 'nosuch'"},
            {{"--param", "coincidence.colour=1"}, "has no parameter 'colour' (it has: reach, parts)"},
            {{"--param", "coincidence.reach=7"}, "out of range"},
            {{"--param", "coincidence.reach=far"}, "'far' is not a number"},
            {{"--param", "coincidence=1"}, "is not TERM.NAME=VALUE"},
            {{"--terms", "-coincidence", "--param", "coincidence.reach=0.1"}, "not among this run's terms"},
        };
        for (const auto& [extra, expected] : refused) {
            const Run r = zoomorph(QStringList{"energy", "--base", "stool", "--animal", "dog"} + extra);
            QCOMPARE(r.code, 2);
            QVERIFY2(r.err.contains("option --param: ") && r.err.contains(expected), qPrintable(r.err));
        }
        Run r = zoomorph({"design", "--base", "stool", "--animal", "dog", "-o", at("never-param.ply"), "--param", "gash.x=1"});
        QCOMPARE(r.code, 2);
        QVERIFY(!QFile::exists(at("never-param.ply")));
        r = zoomorph({"design", "--base", "stool", "--animal", "dog", "-o", at("param.ply"), "--report", at("param.json"),
                      "--search-nodes", "6", "--generations", "2", "--param", "coincidence.reach=0.05",
                      "--param", "animal-deformation.edge-weights=uniform"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonArray terms = readJson(at("param.json"))["terms"].toArray();
        QCOMPARE(terms.size(), 8);
        QCOMPARE(terms[0].toObject()["id"].toString(), QStringLiteral("animal-deformation"));
        QCOMPARE(terms[0].toObject()["parameters"].toObject()["edge-weights"].toDouble(), 2.0);  // "uniform" is choice 2
        QCOMPARE(terms[6].toObject()["id"].toString(), QStringLiteral("coincidence"));
        QCOMPARE(terms[6].toObject()["parameters"].toObject()["reach"].toDouble(), 0.05);
        QCOMPARE(terms[6].toObject()["weight"].toDouble(), 1.0);
        QCOMPARE(terms[5].toObject()["parameters"].toObject()["penalty"].toDouble(), 5.0);  // attachment's default
    }

    void badInputExitsWithAMessageAndWritesNothing() {
        Run r = zoomorph({"design", "--base", at("missing.off"), "--animal", "dog", "-o", at("x.ply")});
        QVERIFY(r.code == 1 || r.code == 3);
        QVERIFY2(r.err.contains("missing.off"), qPrintable(r.err));
        r = zoomorph({"design", "--base", "stool", "--animal", "dog", "-o", at("x.ply"), "--voxel", "1e-7", "--generations", "1"});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("voxel"), qPrintable(r.err));
        QFile bad(at("bad.json"));
        QVERIFY(bad.open(QIODevice::WriteOnly));
        bad.write("{\"format\": \"zoomorph-configuration\", \"animalHandles\": [[0,0]]}");
        bad.close();
        r = zoomorph({"refine", "--base", "stool", "--animal", "dog", "--configuration", at("bad.json"), "-o", at("y.json")});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains("bad.json"), qPrintable(r.err));
        QVERIFY(!QFile::exists(at("x.ply")));
        QVERIFY(!QFile::exists(at("y.json")));
    }
};

QTEST_GUILESS_MAIN(TestDesignCli)
#include "test_design_cli.moc"
