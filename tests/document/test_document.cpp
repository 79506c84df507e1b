// The project document (app/document), headless: every edit is undoable with a readable
// text, projects save atomically and reopen exactly, corrupt or newer files are refused
// with a clear message and leave the document alone, autosave/recovery and recent files
// work, and the background energy job reports results, failures and cancellation.
#include "document/Autosave.h"
#include "document/DesignJob.h"
#include "document/DesignSession.h"
#include "document/DesignTerms.h"
#include "document/EnergyJob.h"
#include "document/ProjectDocument.h"
#include "document/ProjectFile.h"
#include "document/RecentFiles.h"
#include "document/ShapeCatalog.h"
#include "document/TermSettingsCheck.h"

#include "core/Error.h"
#include "library/DefaultLibrary.h"
#include "optimize/DesignOptimizer.h"
#include "run/DesignRequest.h"
#include "shape/ShapeIO.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include <cmath>
#include <functional>
#include <limits>

using namespace zm;
using namespace zm::doc;

namespace {

/// Resolver that generates default shapes once per test run (they take a moment).
ShapeResolver cachedResolver() {
    static std::map<QString, Shape> cache;
    return [](const ShapeSource& s) -> Shape {
        if (!s.isLibrary()) return defaultShapeResolver()(s);
        auto it = cache.find(s.name);
        if (it == cache.end()) it = cache.emplace(s.name, makeDefaultShape(s.name.toStdString())).first;
        return it->second;
    };
}

Shape library(const char* name) { return cachedResolver()(ShapeSource::library(QString::fromLatin1(name))); }

void writeFile(const QString& path, const QByteArray& bytes) {
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(bytes);
}

QJsonObject readJson(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return {};
    return QJsonDocument::fromJson(f.readAll()).object();
}

/// design.terms.TERM of a saved project.
QJsonObject savedTerm(const QString& path, const QString& term) {
    return readJson(path).value(QStringLiteral("design")).toObject().value(QStringLiteral("terms")).toObject().value(term).toObject();
}

/// Whether the built-in term plugins are loaded (coincidence declares "reach").
bool haveTermPlugins() {
    const QList<DesignTerm> terms = designTerms();
    const DesignTerm* c = findTerm(terms, QStringLiteral("coincidence"));
    return c && findParameter(*c, QStringLiteral("reach")) && findTerm(terms, QStringLiteral("gash"));
}

/// First segment of a shape that is currently free with distance ∞.
int someSegment(const Shape& s) { return s.annotations.segments.begin()->first; }

}  // namespace

class TestDocument : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;

    /// A document with a chair base and a horse animal.
    void openPair(ProjectDocument& doc) {
        doc.openShape(ShapeSource::library(QStringLiteral("chair")), library("chair"));
        doc.openShape(ShapeSource::library(QStringLiteral("horse")), library("horse"));
    }

private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("ZoomorphTest"));
        QCoreApplication::setApplicationName(QStringLiteral("test_document"));
        QVERIFY(tmp_.isValid());
    }

    void openingShapesSelectsByRoleAndUndoes() {
        ProjectDocument doc;
        QSignalSpy base(&doc, &ProjectDocument::baseChanged);
        openPair(doc);
        QCOMPARE(static_cast<int>(doc.shapes().size()), 2);
        QVERIFY(doc.base() && doc.base()->name == "chair");
        QVERIFY(doc.animal() && doc.animal()->name == "horse");
        QCOMPARE(base.count(), 1);
        QCOMPARE(doc.undoStack()->count(), 2);
        QCOMPARE(doc.undoStack()->text(0), QStringLiteral("Choose chair as the base"));
        QCOMPARE(doc.undoStack()->text(1), QStringLiteral("Choose horse as the animal"));
        QVERIFY(doc.isModified());
        // Opening the same source again only re-selects it: no duplicate.
        doc.openShape(ShapeSource::library(QStringLiteral("chair")), library("chair"));
        QCOMPARE(static_cast<int>(doc.shapes().size()), 2);
        doc.undoStack()->undo();
        QVERIFY(!doc.animal());
        QCOMPARE(static_cast<int>(doc.shapes().size()), 1);
        doc.undoStack()->undo();
        QVERIFY(!doc.base());
        QVERIFY(doc.shapes().empty());
        QVERIFY(!doc.isModified());
        doc.undoStack()->redo();
        doc.undoStack()->redo();
        QVERIFY(doc.base() && doc.animal());
        // Removing the base clears the selection; undo restores both.
        const QString id = doc.baseId();
        QVERIFY(doc.removeShape(id));
        QVERIFY(!doc.base());
        doc.undoStack()->undo();
        QCOMPARE(doc.baseId(), id);
    }

    void sessionReselectsFromCachedEnergies() {
        // Two cached nodes: one that deforms the animal little but registers badly, one
        // the other way round. New weights pick the other node without any evaluation.
        auto search = std::make_shared<CorrespondenceSearchResult>();
        auto term = [](const char* id, double v) {
            TermValue t;
            t.id = id;
            t.value = v;
            return t;
        };
        CorrespondenceNode a, b, invalid;
        a.terms = {term("animal-deformation", 0.1), term("registration", 2.0)};
        b.terms = {term("animal-deformation", 1.5), term("registration", 0.2)};
        invalid.terms = {term("animal-deformation", std::numeric_limits<double>::infinity()), term("registration", 0)};
        search->nodes = {a, b, invalid};
        search->best = 0;
        DesignSession session;
        session.search = search;
        QCOMPARE(session.selectedNode({}), 1);                           // 2.1 vs 1.7
        QCOMPARE(session.selectedNode({{"registration", 0.1}}), 0);      // 0.3 vs 1.52
        QCOMPARE(session.selectedNode({{"animal-deformation", 10}}), 0); // 3.0 vs 15.2
        QCOMPARE(session.selectedNode({{"registration", 5.0}}), 1);      // 10.1 vs 2.5
        // The node with an infinite (weighted) term is not selected, however good the rest.
        QVERIFY(session.selectedNode({{"animal-deformation", 0.01}, {"registration", 100}}) != 2);
        // Without a problem there are no names to show.
        QVERIFY(session.correspondenceText(0).isEmpty());
    }

    void weightsUndoRedoAndMerge() {
        ProjectDocument doc;
        const QString term = QStringLiteral("registration");
        QCOMPARE(doc.weight(term), kDefaultWeight);
        QSignalSpy changed(&doc, &ProjectDocument::weightChanged);
        QVERIFY(doc.setWeight(term, 2.5));
        QCOMPARE(doc.weight(term), 2.5);
        QCOMPARE(doc.undoStack()->text(0), QStringLiteral("Set weight of Registration to 2.5"));
        QVERIFY(!doc.setWeight(term, 2.5));   // no change, no command
        QVERIFY(!doc.setWeight(term, -1));    // invalid
        QVERIFY(!doc.setWeight(term, std::numeric_limits<double>::quiet_NaN()));
        doc.undoStack()->undo();
        QCOMPARE(doc.weight(term), kDefaultWeight);
        doc.undoStack()->redo();
        QCOMPARE(doc.weight(term), 2.5);
        QCOMPARE(changed.count(), 3);
        // A slider drag: the first step is a new command, the rest merge into it.
        QVERIFY(doc.setWeight(term, 3.0, false));
        QVERIFY(doc.setWeight(term, 3.5, true));
        QVERIFY(doc.setWeight(term, 4.0, true));
        QCOMPARE(doc.undoStack()->count(), 2);
        QCOMPARE(doc.undoStack()->text(1), QStringLiteral("Set weight of Registration to 4"));
        doc.undoStack()->undo();
        QCOMPARE(doc.weight(term), 2.5);
        // All design terms (the paper's five + attachment + coincidence + standing) are reported with defaults.
        const auto w = doc.weights();
        for (const DesignTerm& t : designTerms()) QVERIFY2(w.contains(t.id), qPrintable(t.id));
        QCOMPARE(designTerms().size(), 8);
        QCOMPARE(designTerms().last().id, QStringLiteral("standing"));
        QCOMPARE(designTerms().last().label, QStringLiteral("Standing"));
        // Built from the built-in plugins' manifests (issue 15): all eight on by default, in order.
        QCOMPARE(defaultTermIds(), (QStringList{"animal-deformation", "base-deformation", "registration", "visual-salience",
                                                "gash", "attachment", "coincidence", "standing"}));
        QCOMPARE(designTerms().first().equation, QStringLiteral("E_df^a, Eq. 3"));
        QVERIFY(designTerms().at(1).baseRegulariser);
    }

    // ---- the energy-term settings (enabled terms, weights, parameters): session 11

    void termToggleUndoRedo() {
        if (!haveTermPlugins()) QSKIP("the energy-term plugins are not built");
        ProjectDocument doc;
        const QString gash = QStringLiteral("gash");
        QVERIFY(doc.termEnabled(gash));  // default-on
        QVERIFY(!doc.termEnabled(QStringLiteral("unicorn")));
        QSignalSpy changed(&doc, &ProjectDocument::termEnabledChanged);
        QVERIFY(doc.setTermEnabled(gash, false));
        QVERIFY(!doc.setTermEnabled(gash, false));  // no change, no command
        QCOMPARE(doc.undoStack()->count(), 1);
        QCOMPARE(doc.undoStack()->text(0), QStringLiteral("Leave Gash out of the design"));
        QVERIFY(!doc.termEnabled(gash));
        const auto ids = doc.enabledTermIds();
        QVERIFY(std::find(ids.begin(), ids.end(), "gash") == ids.end());
        QCOMPARE(ids.size(), std::size_t(designTerms().size() - 1));
        QCOMPARE(doc.contents().termsEnabled.value(gash, true), false);
        doc.undoStack()->undo();
        QVERIFY(doc.termEnabled(gash));
        QCOMPARE(doc.enabledTermIds().size(), std::size_t(designTerms().size()));
        QVERIFY(!doc.isModified());
        doc.undoStack()->redo();
        QVERIFY(!doc.termEnabled(gash));
        QCOMPARE(changed.count(), 3);
        QCOMPARE(changed.at(1).at(0).toString(), gash);
        QCOMPARE(changed.at(1).at(1).toBool(), true);  // the undo
        QCOMPARE(changed.at(2).at(1).toBool(), false);
    }

    void termParameterUndoRedo() {
        if (!haveTermPlugins()) QSKIP("the energy-term plugins are not built");
        ProjectDocument doc;
        const QString term = QStringLiteral("coincidence"), reach = QStringLiteral("reach");
        const double declared = doc.termParameter(term, reach);
        QCOMPARE(declared, 0.03);
        QVERIFY(std::isnan(doc.termParameter(term, QStringLiteral("nonsense"))));
        QVERIFY(!doc.setTermParameter(term, reach, 0.9));                          // above the declared 0.5
        QVERIFY(!doc.setTermParameter(term, QStringLiteral("nonsense"), 0.1));     // not declared
        QVERIFY(!doc.setTermParameter(QStringLiteral("unicorn"), reach, 0.1));     // no such term
        QVERIFY(!doc.setTermParameter(term, reach, declared));                     // no change
        QCOMPARE(doc.undoStack()->count(), 0);
        QSignalSpy changed(&doc, &ProjectDocument::termParameterChanged);
        QVERIFY(doc.setTermParameter(term, reach, 0.125));
        QCOMPARE(doc.termParameter(term, reach), 0.125);
        QVERIFY(doc.undoStack()->text(0).startsWith(QStringLiteral("Set Reach of ")));
        QVERIFY(doc.undoStack()->text(0).endsWith(QStringLiteral(" to 0.125")));
        QVERIFY(doc.setTermParameter(term, reach, 1.0 / 3.0));
        QCOMPARE(doc.runParameters({"coincidence", "gash"}),
                 (std::map<std::string, std::map<std::string, double>>{{"coincidence", {{"reach", 1.0 / 3.0}}}}));
        QVERIFY(doc.runParameters({"gash"}).empty());  // only the run's terms
        doc.undoStack()->undo();
        QCOMPARE(doc.termParameter(term, reach), 0.125);
        doc.undoStack()->undo();
        // Back to the declared default itself, not a copy of it: nothing is handed to a run.
        QCOMPARE(doc.termParameter(term, reach), declared);
        QVERIFY(doc.termParameterValues().isEmpty());
        QVERIFY(doc.runParameters({"coincidence"}).empty());
        doc.undoStack()->redo();
        doc.undoStack()->redo();
        QCOMPARE(doc.termParameter(term, reach), 1.0 / 3.0);
        QCOMPARE(changed.count(), 6);
        QCOMPARE(changed.last().at(1).toString(), reach);
        // Weights keep to the sliders' range.
        QVERIFY(!doc.setWeight(QStringLiteral("gash"), kMaxWeight + 0.5));
        QVERIFY(doc.setWeight(QStringLiteral("gash"), kMaxWeight));
    }

    void termSettingsRoundTrip() {
        if (!haveTermPlugins()) QSKIP("the energy-term plugins are not built");
        ProjectDocument doc;
        openPair(doc);
        QVERIFY(doc.setTermEnabled(QStringLiteral("gash"), false));
        QVERIFY(doc.setTermEnabled(QStringLiteral("registration"), false));
        QVERIFY(doc.setWeight(QStringLiteral("coincidence"), 2.75));
        QVERIFY(doc.setTermParameter(QStringLiteral("coincidence"), QStringLiteral("reach"), 0.0625));
        QVERIFY(doc.setTermParameter(QStringLiteral("coincidence"), QStringLiteral("reach"), 0.1 + 0.2));  // exact round trip
        const QString path = tmp_.filePath(QStringLiteral("terms.zoomorph"));
        saveProject(doc.contents(), path);
        // In the file: every loaded term's on/off, the changed parameter.
        QCOMPARE(savedTerm(path, QStringLiteral("gash")).value(QStringLiteral("enabled")), QJsonValue(false));
        QCOMPARE(savedTerm(path, QStringLiteral("attachment")).value(QStringLiteral("enabled")), QJsonValue(true));
        QCOMPARE(savedTerm(path, QStringLiteral("coincidence")).value(QStringLiteral("parameters")).toObject().value(QStringLiteral("reach")).toDouble(),
                 0.1 + 0.2);
        QStringList warnings;
        ProjectContents c = loadProject(path, cachedResolver(), nullptr, &warnings);
        QVERIFY2(warnings.isEmpty(), qPrintable(warnings.join('\n')));
        warnings = checkTermSettings(c, designTerms(), path);
        QVERIFY2(warnings.isEmpty(), qPrintable(warnings.join('\n')));
        ProjectDocument again;
        again.setContents(std::move(c), path);
        QVERIFY(!again.termEnabled(QStringLiteral("gash")));
        QVERIFY(!again.termEnabled(QStringLiteral("registration")));
        QVERIFY(again.termEnabled(QStringLiteral("coincidence")));
        QCOMPARE(again.enabledTermIds(), doc.enabledTermIds());
        QCOMPARE(again.termsEnabled(), doc.termsEnabled());
        QCOMPARE(again.weight(QStringLiteral("coincidence")), 2.75);
        QCOMPARE(again.termParameter(QStringLiteral("coincidence"), QStringLiteral("reach")), 0.1 + 0.2);
        QCOMPARE(again.termParameterValues(), doc.termParameterValues());
        QCOMPARE(serializeProject(again.contents(), path), serializeProject(doc.contents(), path));
    }

    void oldProjectOpensWithDefaultTerms() {
        if (!haveTermPlugins()) QSKIP("the energy-term plugins are not built");
        // A file from before session 11: weights only, no design.terms; and one without design.
        const QString path = tmp_.filePath(QStringLiteral("old.zoomorph"));
        for (const QByteArray& design : {QByteArray(R"(, "design": {"weights": {"gash": 2.5}})"), QByteArray()}) {
            writeFile(path, R"({"format": "zoomorph-project", "version": 1, "generator": "Zoomorph 0.1.0",
                "shapes": [{"id": "s1", "source": {"library": "mug"}, "name": "mug", "role": "base", "up": "+y"}],
                "base": "s1", "animal": null)" + design + "}");
            QStringList warnings;
            ProjectContents c = loadProject(path, cachedResolver(), nullptr, &warnings);
            warnings += checkTermSettings(c, designTerms(), path);
            QVERIFY2(warnings.isEmpty(), qPrintable(warnings.join('\n')));
            ProjectDocument doc;
            doc.setTermEnabled(QStringLiteral("gash"), false);  // replaced by the opened project
            doc.setContents(std::move(c), path);
            QCOMPARE(doc.base()->name, std::string("mug"));
            for (const DesignTerm& t : designTerms()) QCOMPARE(doc.termEnabled(t.id), t.defaultOn);
            QCOMPARE(doc.enabledTermIds().size(), std::size_t(defaultTermIds().size()));
            QVERIFY(doc.termParameterValues().isEmpty());
            QCOMPARE(doc.termParameter(QStringLiteral("coincidence"), QStringLiteral("reach")), 0.03);
            QCOMPARE(doc.weight(QStringLiteral("gash")), design.isEmpty() ? kDefaultWeight : 2.5);
        }
    }

    void termSettingsAreLenient() {
        if (!haveTermPlugins()) QSKIP("the energy-term plugins are not built");
        // Damaged term settings beside good ones: each problem is one line naming the file and
        // the JSON path; the bad entries take their defaults; everything else opens.
        const QString path = tmp_.filePath(QStringLiteral("damaged.zoomorph"));
        const QString absolute = QFileInfo(path).absoluteFilePath();
        writeFile(path, R"({"format": "zoomorph-project", "version": 1,
            "shapes": [{"id": "s1", "source": {"library": "chair"}, "name": "my chair", "role": "base", "up": "+y"},
                       {"id": "s2", "source": {"library": "horse"}, "name": "horse", "role": "animal", "up": "+y"}],
            "base": "s1", "animal": "s2",
            "design": {"weights": {"gash": -2, "registration": 2.5, "visual-salience": "heavy", "attachment": 11},
                       "terms": {"coincidence": {"enabled": "yes", "parameters": {"reach": 7}},
                                 "standing": 5,
                                 "gash": {"enabled": false, "parameters": {"nonsense": 1, "width": [1]}},
                                 "attachment": {"enabled": false}},
                       "moreAnimals": ["s2"]}})");
        QStringList warnings;
        ProjectContents c = loadProject(path, cachedResolver(), nullptr, &warnings);
        warnings += checkTermSettings(c, designTerms(), absolute);
        const QString all = warnings.join('\n');
        const QStringList expected{
            "design.weights.gash: a weight must lie between 0 and 10, not -2 (ignored",
            "design.weights.visual-salience: expected a number (ignored",
            "design.weights.attachment: a weight must lie between 0 and 10, not 11 (ignored",
            "design.terms.coincidence.enabled: expected true or false (ignored",
            "design.terms.standing: expected an object (ignored",
            "design.terms.gash.parameters.width: expected a number (ignored",
            "design.terms.coincidence.parameters.reach: 7 is out of range [0.0001, 0.5] (ignored: the default 0.03 is used)",
            "design.terms.gash.parameters.nonsense: the energy term \"gash\" has no parameter \"nonsense\"",
        };
        QCOMPARE(warnings.size(), expected.size());
        for (const QString& e : expected) QVERIFY2(all.contains(e), qPrintable(e + QStringLiteral("\nnot in:\n") + all));
        for (const QString& w : warnings) QVERIFY2(w.startsWith(absolute + QStringLiteral(": design.")), qPrintable(w));
        ProjectDocument doc;
        doc.setContents(std::move(c), path);
        // The rest is intact...
        QCOMPARE(static_cast<int>(doc.shapes().size()), 2);
        QCOMPARE(doc.base()->name, std::string("my chair"));
        QCOMPARE(doc.animal()->name, std::string("horse"));
        QCOMPARE(doc.designSetup().moreAnimals, QStringList{QStringLiteral("s2")});
        QCOMPARE(doc.weight(QStringLiteral("registration")), 2.5);
        QVERIFY(!doc.termEnabled(QStringLiteral("gash")));
        QVERIFY(!doc.termEnabled(QStringLiteral("attachment")));
        // ...and the damaged entries are at their defaults.
        QCOMPARE(doc.weight(QStringLiteral("gash")), kDefaultWeight);
        QCOMPARE(doc.weight(QStringLiteral("visual-salience")), kDefaultWeight);
        QCOMPARE(doc.weight(QStringLiteral("attachment")), kDefaultWeight);
        QVERIFY(doc.termEnabled(QStringLiteral("coincidence")));
        QVERIFY(doc.termEnabled(QStringLiteral("standing")));
        QCOMPARE(doc.termParameter(QStringLiteral("coincidence"), QStringLiteral("reach")), 0.03);
        // The undeclared parameter is kept (a newer plugin may know it) but not handed to a run.
        QCOMPARE(doc.termParameterValues().value(QStringLiteral("gash")).value(QStringLiteral("nonsense")), 1.0);
        QVERIFY(doc.runParameters({"gash", "coincidence"}).empty());

        // A design section whose term settings are no objects at all: the rest still opens.
        writeFile(path, R"({"format": "zoomorph-project", "version": 1,
            "shapes": [{"id": "s1", "source": {"library": "mug"}}], "base": "s1",
            "design": {"weights": [1, 2], "terms": "all of them"}})");
        warnings.clear();
        c = loadProject(path, cachedResolver(), nullptr, &warnings);
        QCOMPARE(warnings.size(), 2);
        QVERIFY2(warnings.at(0).contains(QStringLiteral("design.weights: expected an object")), qPrintable(warnings.at(0)));
        QVERIFY2(warnings.at(1).contains(QStringLiteral("design.terms: expected an object")), qPrintable(warnings.at(1)));
        QCOMPARE(c.baseId, QStringLiteral("s1"));
        QVERIFY(c.weights.isEmpty() && c.termsEnabled.isEmpty() && c.termParameters.isEmpty());
    }

    // ---- the run settings (proxy faces, generations, seed, placements, removals): session 12

    void runSettingsDefaultsAreTheEngines() {
        // The document's defaults are the engine's, as `zoomorph design` uses them.
        const RunSettings d;
        const OptimizerOptions engine;
        QCOMPARE(d.proxyFaces, DesignDefaults::kProxyFaces);
        QCOMPARE(d.automaticRemovals, DesignDefaults::kAutomaticRemovals);
        QCOMPARE(d.generations, engine.maxGenerations);
        QCOMPARE(static_cast<std::uint64_t>(d.seed), engine.seed);
        QCOMPARE(d.placementsCompete, engine.placementsCompete);
        QCOMPARE(d.limbAlignment, QStringLiteral("best"));
        QVERIFY(engine.limbAlignment == OptimizerOptions::LimbAlignment::Best);
        QVERIFY(d.removeBaseSegments.isEmpty());
        const DesignJobRequest job;
        QCOMPARE(job.proxyFaces, d.proxyFaces);
        QCOMPARE(job.generations, d.generations);
        QCOMPARE(job.seed, static_cast<std::uint64_t>(d.seed));
        QCOMPARE(job.placementsCompete, d.placementsCompete);
        QVERIFY(job.limbAlignment == engine.limbAlignment);
        QCOMPARE(job.automaticRemovals, d.automaticRemovals);
        ProjectDocument doc;
        QCOMPARE(doc.runSettings(), d);
    }

    void runSettingsUndoRedoAndRoundTrip() {
        ProjectDocument doc;
        openPair(doc);
        const std::vector<int> segments = doc.base()->segmentIds();
        QVERIFY(segments.size() >= 3);
        const int a = segments.at(0), b = segments.at(2);
        QUndoStack* stack = doc.undoStack();
        QSignalSpy changed(&doc, &ProjectDocument::runSettingChanged);
        const RunSettings defaults;
        // Each setting: set (one command, its text, its signal), undo (the default), redo.
        struct Step {
            RunSetting which;
            std::function<bool()> set;
            QString text;
        };
        const std::vector<Step> steps{
            {RunSetting::ProxyFaces, [&] { return doc.setProxyFaces(1800); }, QStringLiteral("Set proxy faces to 1800")},
            {RunSetting::Generations, [&] { return doc.setGenerations(42); }, QStringLiteral("Set generations to 42")},
            {RunSetting::Seed, [&] { return doc.setSeed(12345); }, QStringLiteral("Set seed to 12345")},
            {RunSetting::PlacementsCompete, [&] { return doc.setPlacementsCompete(true); }, QStringLiteral("Let placements compete")},
            {RunSetting::LimbAlignment, [&] { return doc.setLimbAlignment(QStringLiteral("off")); }, QStringLiteral("Set limb alignment to off")},
            {RunSetting::AutomaticRemovals, [&] { return doc.setAutomaticRemovals(false); }, QStringLiteral("Keep covered base segments")},
            {RunSetting::RemoveBaseSegments, [&] { return doc.setBaseSegmentRemoved(b, true); },
             QStringLiteral("Remove base segment %1").arg(b)},
            {RunSetting::RemoveBaseSegments, [&] { return doc.setBaseSegmentRemoved(a, true); },
             QStringLiteral("Remove base segment %1").arg(a)},
        };
        for (const Step& s : steps) {
            const RunSettings before = doc.runSettings();
            const int index = stack->index();
            changed.clear();
            QVERIFY(s.set());
            QCOMPARE(stack->index(), index + 1);
            QCOMPARE(stack->undoText(), s.text);
            QCOMPARE(changed.count(), 1);
            QCOMPARE(changed.at(0).at(0).value<RunSetting>(), s.which);
            const RunSettings after = doc.runSettings();
            QVERIFY(after != before);
            QVERIFY(!s.set());  // no change, no command
            QCOMPARE(stack->index(), index + 1);
            stack->undo();
            QCOMPARE(doc.runSettings(), before);
            stack->redo();
            QCOMPARE(doc.runSettings(), after);
        }
        const RunSettings set = doc.runSettings();
        QCOMPARE(set.proxyFaces, 1800);
        QCOMPARE(set.generations, 42);
        QCOMPARE(set.seed, 12345);
        QVERIFY(set.placementsCompete);
        QCOMPARE(set.limbAlignment, QStringLiteral("off"));
        QVERIFY(!set.automaticRemovals);
        QCOMPARE(set.removeBaseSegments, (QList<int>{a, b}));  // sorted
        QCOMPARE(doc.baseSegmentRemovals(doc.baseId()), (std::vector<int>{a, b}));
        // Out of range: refused, nothing pushed.
        const int count = stack->count();
        QVERIFY(!doc.setProxyFaces(RunSettings::kMinProxyFaces - 1));
        QVERIFY(!doc.setProxyFaces(RunSettings::kMaxProxyFaces + 1));
        QVERIFY(!doc.setGenerations(-1));
        QVERIFY(!doc.setGenerations(RunSettings::kMaxGenerations + 1));
        QVERIFY(!doc.setSeed(-5));
        QVERIFY(!doc.setLimbAlignment(QStringLiteral("sideways")));
        QVERIFY(!doc.setBaseSegmentRemoved(12345, false));
        QCOMPARE(stack->count(), count);
        // Undo everything: the defaults; redo everything: the values.
        while (stack->canUndo()) stack->undo();
        QCOMPARE(doc.runSettings().proxyFaces, defaults.proxyFaces);
        QCOMPARE(doc.runSettings(), defaults);
        while (stack->canRedo()) stack->redo();
        QCOMPARE(doc.runSettings(), set);

        // Save and open: the same values, the file names them under design.
        const QString path = tmp_.filePath(QStringLiteral("run.zoomorph"));
        saveProject(doc.contents(), path);
        const QJsonObject design = readJson(path).value(QStringLiteral("design")).toObject();
        QCOMPARE(design.value(QStringLiteral("proxyFaces")).toInt(), 1800);
        QCOMPARE(design.value(QStringLiteral("generations")).toInt(), 42);
        QCOMPARE(design.value(QStringLiteral("seed")).toInt(), 12345);
        QCOMPARE(design.value(QStringLiteral("placementsCompete")), QJsonValue(true));
        QCOMPARE(design.value(QStringLiteral("limbAlignment")), QJsonValue(QStringLiteral("off")));
        QCOMPARE(design.value(QStringLiteral("automaticRemovals")), QJsonValue(false));
        QCOMPARE(design.value(QStringLiteral("removeBaseSegments")).toArray(), (QJsonArray{a, b}));
        QStringList warnings;
        ProjectContents c = loadProject(path, cachedResolver(), nullptr, &warnings);
        QVERIFY2(warnings.isEmpty(), qPrintable(warnings.join('\n')));
        ProjectDocument again;
        changed.clear();
        QSignalSpy reopened(&again, &ProjectDocument::runSettingChanged);
        again.setContents(std::move(c), path);
        QCOMPARE(again.runSettings(), set);
        QCOMPARE(reopened.count(), 7);  // every setting announced once
        QCOMPARE(again.undoStack()->count(), 0);
        QCOMPARE(serializeProject(again.contents(), path), serializeProject(doc.contents(), path));
        // A run on another shape uses only the segments it has.
        const QString horse = doc.animalId();
        std::vector<int> horseIds = doc.animal()->segmentIds();
        const std::vector<int> expected = [&] {
            std::vector<int> v;
            for (int s : {a, b})
                if (std::find(horseIds.begin(), horseIds.end(), s) != horseIds.end()) v.push_back(s);
            return v;
        }();
        QCOMPARE(doc.baseSegmentRemovals(horse), expected);
        QCOMPARE(doc.baseSegmentRemovals(QStringLiteral("no-such-shape")), (std::vector<int>{a, b}));
    }

    void spinEditsMergeIntoOneStep() {
        ProjectDocument doc;
        QUndoStack* stack = doc.undoStack();
        // Three changes of one spin box (the first a new step, the rest continuing it): one step.
        QVERIFY(doc.setSeed(5));
        QVERIFY(doc.setSeed(6, true));
        QVERIFY(doc.setSeed(7, true));
        QCOMPARE(stack->count(), 1);
        QCOMPARE(stack->undoText(), QStringLiteral("Set seed to 7"));
        // Another setting is a new step, even when asked to merge.
        QVERIFY(doc.setGenerations(30, true));
        QCOMPARE(stack->count(), 2);
        QVERIFY(doc.setGenerations(31, true));
        QCOMPARE(stack->count(), 2);
        // ... and so is the first setting again after it.
        QVERIFY(doc.setSeed(8, true));
        QCOMPARE(stack->count(), 3);
        stack->undo();
        QCOMPARE(doc.runSettings().seed, 7);
        stack->undo();
        QCOMPARE(doc.runSettings().generations, RunSettings{}.generations);
        stack->undo();
        QCOMPARE(doc.runSettings().seed, 1);
        stack->redo();
        QCOMPARE(doc.runSettings().seed, 7);
        // An edit that returns to where it started leaves no step behind.
        while (stack->canRedo()) stack->redo();
        const int count = stack->count();
        QVERIFY(doc.setProxyFaces(2500));
        QVERIFY(doc.setProxyFaces(3000, true));
        QCOMPARE(stack->count(), count);
        QCOMPARE(doc.runSettings().proxyFaces, 3000);
        // Term parameters merge the same way (per parameter).
        if (!haveTermPlugins()) return;
        const QString term = QStringLiteral("coincidence"), reach = QStringLiteral("reach");
        const int before = stack->count();
        QVERIFY(doc.setTermParameter(term, reach, 0.05));
        QVERIFY(doc.setTermParameter(term, reach, 0.06, true));
        QVERIFY(doc.setTermParameter(term, reach, 0.07, true));
        QCOMPARE(stack->count(), before + 1);
        QVERIFY(stack->undoText().endsWith(QStringLiteral(" to 0.07")));
        QVERIFY(doc.setWeight(term, 2.0, true));  // another control: a new step
        QCOMPARE(stack->count(), before + 2);
        stack->undo();
        stack->undo();
        QCOMPARE(doc.termParameter(term, reach), 0.03);
        QVERIFY(doc.termParameterValues().isEmpty());
    }

    void runSettingsAreLenient() {
        // Damaged run settings: one line each naming the file and the key; their defaults
        // apply; the good ones and the rest of the project load.
        const QString path = tmp_.filePath(QStringLiteral("damaged-run.zoomorph"));
        const QString absolute = QFileInfo(path).absoluteFilePath();
        writeFile(path, R"({"format": "zoomorph-project", "version": 1,
            "shapes": [{"id": "s1", "source": {"library": "chair"}, "name": "my chair", "role": "base", "up": "+y"}],
            "base": "s1",
            "design": {"weights": {"registration": 2.5}, "proxyFaces": "many", "generations": 12, "seed": 2.5,
                       "placementsCompete": 1, "limbAlignment": "sideways", "automaticRemovals": false, "removeBaseSegments": [1, "x"]}})");
        QStringList warnings;
        ProjectContents c = loadProject(path, cachedResolver(), nullptr, &warnings);
        const QString all = warnings.join('\n');
        const QStringList expected{
            absolute + ": design.proxyFaces: expected a number (ignored: the default is used)",
            absolute + ": design.seed: expected an integer (ignored: the default is used)",
            absolute + ": design.placementsCompete: expected true or false (ignored: the default is used)",
            absolute + ": design.limbAlignment: must be best, on or off, not sideways (ignored: the default is used)",
            absolute + ": design.removeBaseSegments[1]: expected a number (ignored: the default is used)",
        };
        QCOMPARE(warnings.size(), expected.size());
        for (const QString& e : expected) QVERIFY2(all.contains(e), qPrintable(e + QStringLiteral("\nnot in:\n") + all));
        ProjectDocument doc;
        doc.setContents(std::move(c), path);
        QCOMPARE(doc.base()->name, std::string("my chair"));
        QCOMPARE(doc.weight(QStringLiteral("registration")), 2.5);
        const RunSettings defaults;
        QCOMPARE(doc.runSettings().generations, 12);
        QCOMPARE(doc.runSettings().automaticRemovals, false);
        QCOMPARE(doc.runSettings().proxyFaces, defaults.proxyFaces);
        QCOMPARE(doc.runSettings().seed, defaults.seed);
        QCOMPARE(doc.runSettings().placementsCompete, defaults.placementsCompete);
        QCOMPARE(doc.runSettings().limbAlignment, defaults.limbAlignment);
        QVERIFY(doc.runSettings().removeBaseSegments.isEmpty());
        // Out of range is damaged too; missing keys are the defaults (a project from before session 12).
        writeFile(path, R"({"format": "zoomorph-project", "version": 1, "shapes": [],
            "design": {"proxyFaces": 10, "generations": -3, "seed": 7}})");
        warnings.clear();
        c = loadProject(path, cachedResolver(), nullptr, &warnings);
        QCOMPARE(warnings.size(), 2);
        QVERIFY2(warnings.at(0).contains(QStringLiteral("design.proxyFaces: must lie between 200 and 50000, not 10")),
                 qPrintable(warnings.at(0)));
        QVERIFY2(warnings.at(1).contains(QStringLiteral("design.generations: must lie between 0 and 100000, not -3")),
                 qPrintable(warnings.at(1)));
        RunSettings seven;
        seven.seed = 7;
        QCOMPARE(c.run, seven);
        writeFile(path, R"({"format": "zoomorph-project", "version": 1, "shapes": []})");
        warnings.clear();
        c = loadProject(path, cachedResolver(), nullptr, &warnings);
        QVERIFY(warnings.isEmpty());
        QCOMPARE(c.run, defaults);
    }

    void unknownTermSurvivesOpenAndSave() {
        if (!haveTermPlugins()) QSKIP("the energy-term plugins are not built");
        // Saved where a "unicorn" plugin was loaded, opened where it is not.
        const QString path = tmp_.filePath(QStringLiteral("unicorn.zoomorph"));
        const QString absolute = QFileInfo(path).absoluteFilePath();
        writeFile(path, R"({"format": "zoomorph-project", "version": 1,
            "shapes": [{"id": "s1", "source": {"library": "mug"}}], "base": "s1",
            "design": {"weights": {"unicorn": 3.5, "gash": 2},
                       "terms": {"unicorn": {"enabled": true, "parameters": {"horn-length": 0.5}}}}})");
        QStringList warnings;
        ProjectContents c = loadProject(path, cachedResolver(), nullptr, &warnings);
        QVERIFY(warnings.isEmpty());
        warnings = checkTermSettings(c, designTerms(), absolute);
        QCOMPARE(warnings.size(), 1);
        QVERIFY2(warnings.at(0).startsWith(absolute + QStringLiteral(": design.terms.unicorn: no loaded plugin provides the "
                                                                      "energy term \"unicorn\"")),
                 qPrintable(warnings.at(0)));
        ProjectDocument doc;
        doc.setContents(std::move(c), path);
        QVERIFY(doc.termIds().contains(QStringLiteral("unicorn")));
        QVERIFY(doc.termEnabled(QStringLiteral("unicorn")));  // as saved, but...
        const auto ids = doc.enabledTermIds();                 // ...not used
        QVERIFY(std::find(ids.begin(), ids.end(), "unicorn") == ids.end());
        QCOMPARE(ids.size(), std::size_t(defaultTermIds().size()));
        QVERIFY(doc.runParameters({"unicorn"}).empty());
        // An edit elsewhere, then saved again: the unicorn's settings are all still there.
        QVERIFY(doc.setWeight(QStringLiteral("gash"), 4));
        const QString again = tmp_.filePath(QStringLiteral("unicorn-again.zoomorph"));
        saveProject(doc.contents(), again);
        const QJsonObject unicorn = savedTerm(again, QStringLiteral("unicorn"));
        QCOMPARE(unicorn.value(QStringLiteral("enabled")), QJsonValue(true));
        QCOMPARE(unicorn.value(QStringLiteral("parameters")).toObject().value(QStringLiteral("horn-length")).toDouble(), 0.5);
        const QJsonObject weights = readJson(again).value(QStringLiteral("design")).toObject().value(QStringLiteral("weights")).toObject();
        QCOMPARE(weights.value(QStringLiteral("unicorn")).toDouble(), 3.5);
        QCOMPARE(weights.value(QStringLiteral("gash")).toDouble(), 4.0);
        ProjectContents reread = loadProject(again, cachedResolver());
        QCOMPARE(reread.termsEnabled.value(QStringLiteral("unicorn")), true);
        QCOMPARE(reread.termParameters.value(QStringLiteral("unicorn")).value(QStringLiteral("horn-length")), 0.5);
        QCOMPARE(reread.weights.value(QStringLiteral("unicorn")), 3.5);
    }

    void segmentLabelEditsUndo() {
        ProjectDocument doc;
        openPair(doc);
        const QString id = doc.baseId();
        const int seg = someSegment(*doc.base());
        const SegmentInfo before = doc.base()->annotations.segments.at(seg);
        QSignalSpy edited(&doc, &ProjectDocument::shapeEdited);
        VdrLabel l{VdrLabel::Zone::Restricted, 0.125};
        if (before.vdr == l) l.distance = 0.25;
        QVERIFY(doc.setSegmentVdr(id, seg, l));
        QCOMPARE(doc.base()->annotations.segments.at(seg).vdr, l);
        QVERIFY(doc.undoStack()->undoText().contains(QStringLiteral("restricted")));
        QCOMPARE(edited.count(), 1);
        QVERIFY(doc.setSegmentSalient(id, seg, !before.salient));
        QVERIFY(doc.setSegmentName(id, seg, QStringLiteral("throne")));
        QCOMPARE(doc.base()->annotations.segments.at(seg).name, std::string("throne"));
        QVERIFY(doc.setUpAxis(id, UpAxis{2, 1}));
        QCOMPARE(doc.base()->annotations.up.toString(), std::string("+z"));
        for (int i = 0; i < 4; ++i) doc.undoStack()->undo();
        QCOMPARE(doc.base()->annotations.segments.at(seg), before);
        QCOMPARE(doc.base()->annotations.up.toString(), std::string("+y"));
        QVERIFY(!doc.setSegmentVdr(id, seg, VdrLabel{VdrLabel::Zone::Free, -1}));  // negative β refused
        QVERIFY(!doc.setSegmentVdr(QStringLiteral("nope"), seg, l));
    }

    void paintingFacesUndoes() {
        ProjectDocument doc;
        openPair(doc);
        const QString id = doc.baseId();
        const std::vector<int> before = doc.base()->faceSegments;
        const int newSeg = doc.base()->annotations.segments.rbegin()->first + 1;
        QSignalSpy painted(&doc, &ProjectDocument::segmentationEdited);
        QVERIFY(doc.paintFaces(id, {0, 1, 2, 3, 99999}, newSeg));
        QCOMPARE(painted.count(), 1);
        for (int f = 0; f < 4; ++f) QCOMPARE(doc.base()->faceSegments[static_cast<std::size_t>(f)], newSeg);
        QVERIFY(doc.base()->annotations.segments.count(newSeg));
        QVERIFY(doc.findShape(id)->segmentationEdited);
        QVERIFY(doc.undoStack()->undoText().startsWith(QStringLiteral("Paint 4 faces")));
        QVERIFY(!doc.paintFaces(id, {0, 1}, newSeg));  // already painted
        doc.undoStack()->undo();
        QCOMPARE(doc.base()->faceSegments, before);
        QVERIFY(!doc.base()->annotations.segments.count(newSeg));
        QVERIFY(!doc.findShape(id)->segmentationEdited);
    }

    void saveAndReopenExactly() {
        ProjectDocument doc;
        openPair(doc);
        const QString base = doc.baseId(), animal = doc.animalId();
        const int seg = someSegment(*doc.base());
        doc.setWeight(QStringLiteral("gash"), 0.375);
        doc.setWeight(QStringLiteral("registration"), 1.0 / 3.0);  // needs a full round trip
        doc.setSegmentVdr(base, seg, VdrLabel{VdrLabel::Zone::Restricted, 0.1 + 0.2});
        doc.setSegmentSalient(animal, someSegment(*doc.animal()), true);
        doc.setSegmentName(animal, someSegment(*doc.animal()), QStringLiteral("nose \"quoted\" ✓"));
        doc.paintFaces(animal, {5, 6, 7}, 42);
        const QString path = tmp_.filePath(QStringLiteral("pair.zoomorph"));
        saveProject(doc.contents(), path);
        doc.markSaved(path);
        QVERIFY(!doc.isModified());
        QVERIFY(!QFileInfo::exists(path + QStringLiteral(".tmp")));

        RecoveryInfo info;
        ProjectContents c = loadProject(path, cachedResolver(), &info);
        QVERIFY(info.originalPath.isEmpty());  // not a recovery file
        QCOMPARE(c.baseId, base);
        QCOMPARE(c.animalId, animal);
        QCOMPARE(c.weights, doc.weights());
        QCOMPARE(c.shapes.size(), doc.shapes().size());
        for (std::size_t i = 0; i < c.shapes.size(); ++i) {
            const ProjectShape& a = doc.shapes()[i];
            const ProjectShape& b = c.shapes[i];
            QCOMPARE(b.id, a.id);
            QCOMPARE(b.source, a.source);
            QCOMPARE(b.shape->name, a.shape->name);
            QVERIFY(b.shape->annotations.segments == a.shape->annotations.segments);
            QVERIFY(b.shape->annotations.faceOverrides == a.shape->annotations.faceOverrides);
            QVERIFY(b.shape->annotations.up == a.shape->annotations.up);
            QVERIFY(b.shape->annotations.role == a.shape->annotations.role);
            QCOMPARE(b.shape->faceSegments, a.shape->faceSegments);
            QCOMPARE(b.shape->mesh.faceCount(), a.shape->mesh.faceCount());
        }
        // Into a new document: the same state, clean, no history; and saving again gives
        // the same bytes.
        ProjectDocument again;
        again.setContents(std::move(c), path);
        QVERIFY(!again.isModified());
        QCOMPARE(again.undoStack()->count(), 0);
        QCOMPARE(serializeProject(again.contents(), path), serializeProject(doc.contents(), path));
        // New ids continue after the loaded ones.
        const QString id = again.addShape(ShapeSource::library(QStringLiteral("mug")), library("mug"));
        QVERIFY(id != base && id != animal);
    }

    void aPendingSuggestionIsSavedAndReopened() {
        // Issue 16: an automatic annotation (minutes on a large mesh) waits as a suggestion
        // until accepted; it is saved with the project, makes the project modified, and comes
        // back as a suggestion (not applied) when the project is opened.
        ProjectDocument doc;
        openPair(doc);
        const QString animal = doc.animalId();
        const zm::Shape& horse = *doc.animal();
        AnnotationSuggestion s;
        s.faceSegments.assign(static_cast<std::size_t>(horse.mesh.faceCount()), 0);
        for (std::size_t f = 0; f < s.faceSegments.size(); f += 3) s.faceSegments[f] = 1;
        s.annotations = horse.annotations;
        s.annotations.segments = {{0, SegmentInfo{"torso", {}, false}}, {1, SegmentInfo{"head", {}, true}}};
        s.annotations.up = UpAxis::parse("-z");
        s.upEstimated = true;
        s.upConfidence = 0.625;
        s.namingMethod = QStringLiteral("skeleton");
        s.salient = {QStringLiteral("head")};
        s.saliency = {{0, 0.25}, {1, 0.75}};
        s.rigged = horse.annotations.lbs.has_value();
        s.messages = {QStringLiteral("the up axis is uncertain")};
        s.seconds = 12.5;
        const QString path = tmp_.filePath(QStringLiteral("suggested.zoomorph"));
        saveProject(doc.contents(), path);
        doc.markSaved(path);
        QVERIFY(!doc.isModified());
        QVERIFY(doc.setSuggestion(animal, s));
        QVERIFY(doc.isModified());  // closing now must ask: the suggestion is not saved yet
        saveProject(doc.contents(), path);
        doc.markSaved(path);
        QVERIFY(!doc.isModified());

        QStringList warnings;
        ProjectContents c = loadProject(path, cachedResolver(), nullptr, &warnings);
        QVERIFY2(warnings.isEmpty(), qPrintable(warnings.join(QLatin1Char('\n'))));
        ProjectDocument again;
        again.setContents(std::move(c), path);
        QVERIFY(!again.isModified());
        const AnnotationSuggestion* back = again.suggestion(animal);
        QVERIFY(back);
        QCOMPARE(back->faceSegments, s.faceSegments);
        QVERIFY(back->annotations.segments == s.annotations.segments);
        QVERIFY(back->annotations.up == s.annotations.up);
        QCOMPARE(back->annotations.lbs.has_value(), s.annotations.lbs.has_value());
        QCOMPARE(back->upConfidence, 0.625);
        QCOMPARE(back->namingMethod, s.namingMethod);
        QCOMPARE(back->salient, s.salient);
        QCOMPARE(back->saliency, s.saliency);
        QCOMPARE(back->messages, s.messages);
        QCOMPARE(back->seconds, 12.5);
        // Not applied: the shape keeps its own annotations until the suggestion is accepted.
        QVERIFY(again.animal()->annotations.segments == horse.annotations.segments);
        QVERIFY(again.acceptSuggestion(animal));
        QVERIFY(again.animal()->annotations.segments == s.annotations.segments);
        QCOMPARE(again.animal()->faceSegments, s.faceSegments);

        // A damaged suggestion costs only itself: the project opens, with a warning naming
        // the file and the JSON path.
        QJsonObject root = readJson(path);
        QJsonArray shapes = root.value(QStringLiteral("shapes")).toArray();
        int withSuggestion = -1;
        for (qsizetype i = 0; i < shapes.size(); ++i)
            if (shapes.at(i).toObject().contains(QStringLiteral("suggestion"))) withSuggestion = static_cast<int>(i);
        QVERIFY(withSuggestion >= 0);
        QJsonObject shape = shapes.at(withSuggestion).toObject();
        QJsonObject broken = shape.value(QStringLiteral("suggestion")).toObject();
        broken.insert(QStringLiteral("faceSegments"), QJsonArray{0, 1, 0});  // written for another mesh
        shape.insert(QStringLiteral("suggestion"), broken);
        shapes.replace(withSuggestion, shape);
        root.insert(QStringLiteral("shapes"), shapes);
        const QString damaged = tmp_.filePath(QStringLiteral("damaged-suggestion.zoomorph"));
        writeFile(damaged, QJsonDocument(root).toJson());
        warnings.clear();
        ProjectContents d = loadProject(damaged, cachedResolver(), nullptr, &warnings);
        QCOMPARE(warnings.size(), 1);
        QVERIFY2(warnings[0].contains(QStringLiteral("damaged-suggestion.zoomorph")) &&
                     warnings[0].contains(QStringLiteral("shapes[%1].suggestion.faceSegments").arg(withSuggestion)),
                 qPrintable(warnings[0]));
        QCOMPARE(d.shapes.size(), doc.shapes().size());
        ProjectDocument third;
        third.setContents(std::move(d), damaged);
        QVERIFY(!third.suggestion(animal));
        QVERIFY(third.animal()->annotations.segments == horse.annotations.segments);

        // Autosave writes a suggestion that arrived in a saved project (a crash keeps it).
        QTemporaryDir dir;
        ProjectDocument fourth;
        Autosave autosave(&fourth, dir.path());
        autosave.setIntervalMs(0);
        openPair(fourth);
        fourth.markSaved(path);
        QVERIFY(autosave.saveNow());
        QVERIFY(!QFileInfo::exists(autosave.recoveryFile()));  // nothing unsaved
        QVERIFY(fourth.setSuggestion(fourth.animalId(), s));
        QVERIFY(autosave.saveNow());
        QVERIFY(QFileInfo::exists(autosave.recoveryFile()));
        ProjectDocument recovered;
        recovered.setContents(loadProject(autosave.recoveryFile(), cachedResolver()), path);
        QVERIFY(recovered.suggestion(recovered.animalId()));
        autosave.discard();
    }

    void designResultIsUndoableAndSavedExactly() {
        ProjectDocument doc;
        openPair(doc);
        QSignalSpy changed(&doc, &ProjectDocument::resultChanged);
        auto r = std::make_shared<DesignResult>();
        r->baseId = doc.baseId();
        r->animalId = doc.animalId();
        r->baseName = QStringLiteral("chair");
        r->animalName = QStringLiteral("horse");
        r->mesh = library("stool").mesh;  // any closed mesh will do
        r->mesh.vertices[0] += Vec3(1.0 / 3.0, 1e-17, -0.1);  // needs an exact round trip
        r->searchedEnergy = std::numeric_limits<double>::infinity();
        r->refinedEnergy = 0.125;
        r->generations = 3;
        r->evaluations = 99;
        r->history = {2.0, 1.5, 0.125};
        r->configuration = QStringLiteral(R"({"animalHandles": [0.5, 1], "baseScales": []})");
        r->seed = 18446744073709551615ull;  // does not fit a double
        r->voxelSize = 0.01;
        r->problems = {QStringLiteral("has 2 pieces")};
        r->handleEdges = {{0, 1}, {1, 2}};  // the pose view's lines (SDK 1.3)
        const int steps = doc.undoStack()->index();
        QVERIFY(doc.setResult(r));
        QVERIFY(!doc.setResult(r));  // no change, no step
        QCOMPARE(doc.undoStack()->index(), steps + 1);
        QCOMPARE(doc.undoStack()->undoText(), QStringLiteral("Design chair + horse"));
        QCOMPARE(changed.count(), 1);
        QVERIFY(doc.result() == r.get());
        doc.undoStack()->undo();
        QVERIFY(!doc.result());
        doc.undoStack()->redo();
        QVERIFY(doc.result() == r.get());
        QCOMPARE(changed.count(), 3);

        const QString path = tmp_.filePath(QStringLiteral("result.zoomorph"));
        saveProject(doc.contents(), path);
        const ProjectContents c = loadProject(path, cachedResolver());
        QVERIFY(c.result);
        const DesignResult& b = *c.result;
        QCOMPARE(b.baseId, r->baseId);
        QCOMPARE(b.animalId, r->animalId);
        QCOMPARE(b.animalName, r->animalName);
        QVERIFY(b.mesh.vertices == r->mesh.vertices);
        QVERIFY(b.mesh.faces == r->mesh.faces);
        QVERIFY(std::isinf(b.searchedEnergy));
        QCOMPARE(b.refinedEnergy, 0.125);
        QCOMPARE(b.history, r->history);
        QCOMPARE(b.seed, r->seed);
        QCOMPARE(b.generations, 3);
        QCOMPARE(b.evaluations, 99);
        QCOMPARE(b.problems, r->problems);
        QCOMPARE(b.handleEdges, r->handleEdges);
        QVERIFY(b.configuration.contains(QStringLiteral("animalHandles")));
        ProjectDocument again;
        again.setContents(loadProject(path, cachedResolver()), path);
        QCOMPARE(serializeProject(again.contents(), path), serializeProject(doc.contents(), path));
        // Removing the result is a step too.
        QVERIFY(doc.setResult(nullptr));
        QCOMPARE(doc.undoStack()->undoText(), QStringLiteral("Remove the design result"));
        QVERIFY(!serializeProject(doc.contents(), {}).contains("\"result\""));
    }

    // A plugin deformer's block (SDK 1.3) stored in the project comes back byte for byte, and
    // the pose view's handle lines of a result are kept.
    void pluginDeformerBlockIsStoredAndRestored() {
        ProjectDocument doc;
        openPair(doc);
        ProjectContents c = doc.contents();
        const QString block = QStringLiteral(R"({"type":"bend","handles":7,"axis":"x","x-note":{"b":[1,2]}})");
        for (ProjectShape& s : c.shapes)
            if (s.id == c.animalId) {
                s.shape = std::make_shared<Shape>(*s.shape);
                s.shape->annotations.clearDeformer();
                s.shape->annotations.pluginDeformer = PluginDeformerSpec{"bend", block.toStdString()};
                s.deformerEdited = true;
            }
        const QString path = tmp_.filePath(QStringLiteral("bend.zoomorph"));
        const QByteArray bytes = serializeProject(c, path);
        const ProjectContents back = parseProject(bytes, path, cachedResolver());
        bool found = false;
        for (const ProjectShape& s : back.shapes)
            if (s.id == c.animalId) {
                found = true;
                QVERIFY(s.deformerEdited);
                QVERIFY(!s.shape->annotations.lbs && !s.shape->annotations.ffd);
                QVERIFY(s.shape->annotations.pluginDeformer);
                QCOMPARE(s.shape->annotations.pluginDeformer->type, std::string("bend"));
                QCOMPARE(QString::fromStdString(s.shape->annotations.pluginDeformer->json), block);
            }
        QVERIFY(found);
        QCOMPARE(serializeProject(back, path), bytes);
    }

    void meshFilesAreReferencedRelativeAndAbsolute() {
        // A project referring to a mesh file: moved together, the relative path wins.
        QTemporaryDir dir;
        const std::string meshPath = saveShape(library("stool"), dir.filePath(QStringLiteral("meshes")).toStdString(), "stool");
        ProjectDocument doc;
        const QString mesh = QString::fromStdString(meshPath);
        doc.openShape(ShapeSource::file(mesh), loadShape(meshPath).shape);
        const QString path = dir.filePath(QStringLiteral("p.zoomorph"));
        saveProject(doc.contents(), path);
        // Move the folder.
        QTemporaryDir moved;
        QVERIFY(QDir().rename(dir.path(), moved.path() + QStringLiteral("/moved")));
        const QString newPath = moved.path() + QStringLiteral("/moved/p.zoomorph");
        ProjectContents c = loadProject(newPath);
        QCOMPARE(c.shapes.size(), std::size_t(1));
        QCOMPARE(c.shapes[0].source.path, moved.path() + QStringLiteral("/moved/meshes/stool.ply"));
        QCOMPARE(c.shapes[0].shape->mesh.faceCount(), doc.base()->mesh.faceCount());
        QVERIFY(QDir().rename(moved.path() + QStringLiteral("/moved"), dir.path()));
    }

    void corruptOrNewerProjectsAreRefused_data() {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<QString>("expected");
        QTest::newRow("empty") << QByteArray() << "not a Zoomorph project";
        QTest::newRow("garbage") << QByteArray("\x89PNG\r\n\x1a\n garbage", 16) << "invalid JSON";
        QTest::newRow("truncated") << QByteArray(R"({"format": "zoomorph-project", "version": 1, "shapes": [)") << "invalid JSON";
        QTest::newRow("array") << QByteArray("[1, 2]") << "not an object";
        QTest::newRow("other format") << QByteArray(R"({"format": "something", "version": 1})") << "not a Zoomorph project";
        QTest::newRow("newer") << QByteArray(R"({"format": "zoomorph-project", "version": 7, "shapes": []})")
                               << "written by a newer Zoomorph (project format version 7";
        QTest::newRow("version type") << QByteArray(R"({"format": "zoomorph-project", "version": "1", "shapes": []})")
                                      << "version: expected a number";
        QTest::newRow("shapes type") << QByteArray(R"({"format": "zoomorph-project", "version": 1, "shapes": {}})")
                                     << "shapes: expected an array";
        QTest::newRow("unknown library shape")
            << QByteArray(R"({"format": "zoomorph-project", "version": 1, "shapes": [{"id": "s1", "source": {"library": "unicorn"}}]})")
            << "shapes[0].source: cannot load unicorn";
        QTest::newRow("missing file")
            << QByteArray(R"({"format": "zoomorph-project", "version": 1, "shapes": [{"id": "s1", "source": {"file": "/nonexistent/x.off"}}]})")
            << "shapes[0].source: cannot load /nonexistent/x.off";
        QTest::newRow("bad distance")
            << QByteArray(R"({"format": "zoomorph-project", "version": 1, "shapes": [{"id": "s1", "source": {"library": "chair"},
                  "segments": [{"id": 0, "distance": "far"}]}]})")
            << "shapes[0].segments[0].distance: expected a non-negative number or \"inf\"";
        QTest::newRow("bad zone")
            << QByteArray(R"({"format": "zoomorph-project", "version": 1, "shapes": [{"id": "s1", "source": {"library": "chair"},
                  "segments": [{"id": 0, "zone": "forbidden"}]}]})")
            << "shapes[0].segments[0].zone: expected \"free\" or \"restricted\"";
        QTest::newRow("face count")
            << QByteArray(R"({"format": "zoomorph-project", "version": 1, "shapes": [{"id": "s1", "source": {"library": "chair"},
                  "faceSegments": [0, 1, 2]}]})")
            << "did the mesh file change?";
        QTest::newRow("dangling base")
            << QByteArray(R"({"format": "zoomorph-project", "version": 1, "shapes": [], "base": "s9"})")
            << "base: refers to shape \"s9\"";
        // (A bad weight or term setting no longer refuses the project: termSettingsAreLenient.)
        const QByteArray result = R"({"format": "zoomorph-project", "version": 1, "shapes": [{"id": "s1", "source": {"library": "mug"}}],
            "result": {"base": "s1", "animal": "s1", "baseName": "mug", "animalName": "mug", "seed": "1", "generations": 0,
                       "evaluations": 0, "energy": {"afterSearch": 1, "afterRefinement": 1}, "history": [], "voxelSize": 0.1,
                       "seconds": 1, "problems": [], "configuration": null, "mesh": MESH}})";
        QTest::newRow("result mesh size")
            << QByteArray(result).replace("MESH", R"({"vertexCount": 3, "faceCount": 1, "vertices": "AAAA", "faces": "AAAA"})")
            << "result.mesh.vertices: holds 3 bytes, expected 72";
        QTest::newRow("result mesh base64")
            << QByteArray(result).replace("MESH", R"({"vertexCount": 0, "faceCount": 0, "vertices": "*not base64*", "faces": ""})")
            << "result.mesh.vertices: is not valid base64";
        QTest::newRow("result face index")  // one face (0, 0, 7) on no vertices
            << QByteArray(result).replace("MESH", R"({"vertexCount": 0, "faceCount": 1, "vertices": "", "faces": "AAAAAAAAAAAHAAAA"})")
            << "result.mesh.faces: face 0 refers to vertex 0 (the mesh has 0)";
        QTest::newRow("result dangling shape")
            << QByteArray(result).replace("\"animal\": \"s1\"", "\"animal\": \"s7\"").replace("MESH", "{}")
            << "result.animal: refers to shape \"s7\"";
        // A stored deformer (an accepted suggestion's, or a plugin deformer's block, SDK 1.3).
        const QByteArray deformer = R"({"format": "zoomorph-project", "version": 1, "shapes": [{"id": "s1",
            "source": {"library": "horse"}, "deformer": DEFORMER}]})";
        QTest::newRow("deformer kind")
            << QByteArray(deformer).replace("DEFORMER", R"({"kind": "spline"})")
            << "shapes[0].deformer.kind: expected \"lbs\", \"ffd\" or \"plugin\", got \"spline\"";
        // (Plain literals: moc misreads backslashes inside raw strings and drops the slots after them.)
        QTest::newRow("plugin deformer block")
            << QByteArray(deformer).replace("DEFORMER", "{\"kind\": \"plugin\", \"type\": \"bend\", \"block\": \"{\\\"type\\\": \\\"bend\\\",\"}")
            << "shapes[0].deformer.block: is not the JSON text of an object";
        QTest::newRow("plugin deformer type")
            << QByteArray(deformer).replace("DEFORMER", "{\"kind\": \"plugin\", \"type\": \"bend\", \"block\": \"{\\\"type\\\": \\\"twist\\\"}\"}")
            << "shapes[0].deformer.block: has a \"type\" other than \"bend\"";
        QTest::newRow("plugin deformer id")
            << QByteArray(deformer).replace("DEFORMER", "{\"kind\": \"plugin\", \"type\": \"lbs\", \"block\": \"{\\\"type\\\": \\\"lbs\\\"}\"}")
            << "shapes[0].deformer.type: expected a plugin deformer's id";
        QTest::newRow("duplicate id")
            << QByteArray(R"({"format": "zoomorph-project", "version": 1, "shapes": [{"id": "s1", "source": {"library": "mug"}},
                  {"id": "s1", "source": {"library": "mug"}}]})")
            << "id \"s1\" appears twice";
    }

    void corruptOrNewerProjectsAreRefused() {
        QFETCH(QByteArray, json);
        QFETCH(QString, expected);
        ProjectDocument doc;
        openPair(doc);
        const QByteArray before = serializeProject(doc.contents(), {});
        const QString path = tmp_.filePath(QStringLiteral("bad.zoomorph"));
        writeFile(path, json);
        try {
            doc.setContents(loadProject(path, cachedResolver()), path);
            QFAIL("loading should have failed");
        } catch (const InputError& e) {
            const QString msg = QString::fromUtf8(e.what());
            QVERIFY2(msg.startsWith(QFileInfo(path).absoluteFilePath() + QStringLiteral(": ")), qPrintable(msg));
            QVERIFY2(msg.contains(expected), qPrintable(msg));
            QVERIFY2(!msg.contains(QLatin1Char('\n')), qPrintable(msg));
        }
        QCOMPARE(serializeProject(doc.contents(), {}), before);  // untouched
    }

    void missingAndUnwritableFiles() {
        try {
            loadProject(tmp_.filePath(QStringLiteral("nope.zoomorph")));
            QFAIL("expected IoError");
        } catch (const IoError& e) {
            QVERIFY(QString::fromUtf8(e.what()).contains(QStringLiteral("no such file")));
        }
        ProjectDocument doc;
        try {
            saveProject(doc.contents(), QStringLiteral("/nonexistent-folder/p.zoomorph"));
            QFAIL("expected IoError");
        } catch (const IoError&) {
        }
    }

    void autosaveAndRecovery() {
        QTemporaryDir dir;
        QString recoveryFile;
        {
            ProjectDocument doc;
            Autosave autosave(&doc, dir.path());
            autosave.setIntervalMs(50);
            recoveryFile = autosave.recoveryFile();
            QVERIFY(autosave.saveNow());          // nothing changed: nothing written
            QVERIFY(!QFileInfo::exists(recoveryFile));
            openPair(doc);
            doc.setWeight(QStringLiteral("gash"), 4);
            QSignalSpy saved(&autosave, &Autosave::autosaved);
            QVERIFY(saved.wait(5000));            // the timer fires
            QVERIFY(QFileInfo::exists(recoveryFile));
            // While this session runs, its file is not an orphan.
            QVERIFY(!Autosave::orphanedRecoveryFiles(dir.path()).contains(recoveryFile));
            // "Crash": the session ends without discard().
        }
        const QStringList orphans = Autosave::orphanedRecoveryFiles(dir.path());
        QCOMPARE(orphans, QStringList{recoveryFile});
        RecoveryInfo info;
        ProjectContents c = loadProject(orphans.first(), cachedResolver(), &info);
        QVERIFY(info.savedAt.isValid());
        QCOMPARE(c.weights.value(QStringLiteral("gash")), 4.0);
        QCOMPARE(c.shapes.size(), std::size_t(2));
        ProjectDocument recovered;
        recovered.setContents(std::move(c), info.originalPath);
        recovered.markRecovered();
        QVERIFY(recovered.isModified());
        Autosave::removeRecoveryFile(orphans.first());
        QVERIFY(Autosave::orphanedRecoveryFiles(dir.path()).isEmpty());

        // A clean exit discards the file.
        ProjectDocument doc;
        Autosave autosave(&doc, dir.path());
        openPair(doc);
        QVERIFY(autosave.saveNow());
        QVERIFY(QFileInfo::exists(autosave.recoveryFile()));
        autosave.discard();
        QVERIFY(!QFileInfo::exists(autosave.recoveryFile()));
    }

    void recentFiles() {
        QSettings().remove(QStringLiteral("recentFiles"));
        RecentFiles recent(nullptr, 3);
        QSignalSpy changed(&recent, &RecentFiles::changed);
        recent.add(QStringLiteral("/a.zoomorph"));
        recent.add(QStringLiteral("/b.zoomorph"));
        recent.add(QStringLiteral("/a.zoomorph"));
        QCOMPARE(recent.files(), (QStringList{"/a.zoomorph", "/b.zoomorph"}));
        recent.add(QStringLiteral("/c.zoomorph"));
        recent.add(QStringLiteral("/d.zoomorph"));
        QCOMPARE(recent.files(), (QStringList{"/d.zoomorph", "/c.zoomorph", "/a.zoomorph"}));
        recent.remove(QStringLiteral("/c.zoomorph"));
        QCOMPARE(recent.files(), (QStringList{"/d.zoomorph", "/a.zoomorph"}));
        RecentFiles other;  // the same settings
        QCOMPARE(other.files(), recent.files());
        recent.clear();
        QVERIFY(recent.files().isEmpty());
        QCOMPARE(changed.count(), 7);  // five adds, one remove, one clear
    }

    void catalogueLoadsTheDefaultLibrary() {
        ShapeCatalog catalog;
        QSignalSpy done(&catalog, &ShapeCatalog::loadingFinished);
        catalog.loadDefaultLibrary();
        QVERIFY(catalog.isLoading());
        QVERIFY(done.wait(120000));
        QCOMPARE(catalog.count(), static_cast<int>(defaultLibraryNames().size()));
        const int chair = catalog.indexOf(ShapeSource::library(QStringLiteral("chair")));
        QVERIFY(chair >= 0);
        QVERIFY(catalog.entry(chair).role == ShapeRole::Base);
        QVERIFY(!catalog.entry(chair).thumbnail.isNull());
        QCOMPARE(catalog.entry(chair).thumbnail.size(), QSize(128, 96));
        const int horse = catalog.indexOf(ShapeSource::library(QStringLiteral("horse")));
        QVERIFY(catalog.entry(horse).role == ShapeRole::Animal);
    }

    void energyJobEvaluatesChairAndHorse() {
        ProjectDocument doc;
        openPair(doc);
        auto plugins = std::make_shared<PluginService>();
        if (plugins->host().energyTermIds().empty()) QSKIP("no energy-term plugins beside the test (build zm_plugins)");
        EnergyJob job(plugins);
        QSignalSpy finished(&job, &EnergyJob::finished);
        QSignalSpy progress(&job, &EnergyJob::progress);
        EnergyRequest r{*doc.base(), *doc.animal(), {{"gash", 2.0}}, 1000, {}, {}};
        QVERIFY(job.start(r));
        QVERIFY(!job.start(r));  // one at a time
        QVERIFY(finished.wait(300000));
        const EnergyResult result = finished.at(0).at(0).value<EnergyResult>();
        QVERIFY2(result.status == EnergyResult::Status::Ok, qPrintable(result.error));
        // One value per energy-term plugin loaded: the paper's five at least.
        QCOMPARE(result.breakdown.terms.size(), plugins->host().energyTermIds().size());
        QVERIFY(result.breakdown.terms.size() >= 5);
        QVERIFY(progress.count() >= 2);
        for (const TermValue& t : result.breakdown.terms) {
            qInfo("%-22s %12g  x %g%s", t.id.c_str(), t.value, t.weight, t.disabled ? " (disabled)" : "");
            QVERIFY(!std::isnan(t.value));
        }
        qInfo("evaluated in %.2f s", result.seconds);
        QVERIFY(!job.isRunning());
    }

    void designJobRunsChairAndHorseAndCancels() {
        ProjectDocument doc;
        openPair(doc);
        auto plugins = std::make_shared<PluginService>();
        if (plugins->host().energyTermIds().empty()) QSKIP("no energy-term plugins beside the test (build zm_plugins)");
        DesignJob job(plugins);
        QSignalSpy finished(&job, &DesignJob::finished);
        QSignalSpy progress(&job, &DesignJob::progress);
        DesignJobRequest r;
        r.base = *doc.base();
        r.animal = *doc.animal();
        r.baseId = doc.baseId();
        r.animalId = doc.animalId();
        r.proxyFaces = 1000;
        r.generations = 4;
        QVERIFY(job.start(r));
        QVERIFY(!job.start(r));  // one at a time
        QVERIFY(finished.wait(300000));
        const DesignJobResult out = finished.at(0).at(0).value<DesignJobResult>();
        QVERIFY2(out.status == DesignJobResult::Status::Ok, qPrintable(out.error));
        QVERIFY(out.result);
        const DesignResult& d = *out.result;
        qInfo("design: %d faces, E %g -> %g in %d generations, %.1f s, problems: %s", d.mesh.faceCount(), d.searchedEnergy,
              d.refinedEnergy, d.generations, d.seconds, qPrintable(d.problems.join(QStringLiteral("; "))));
        QVERIFY(d.mesh.faceCount() > 1000);
        QCOMPARE(d.baseId, doc.baseId());
        QCOMPARE(d.animalName, QStringLiteral("horse"));
        QVERIFY(d.generations >= 1 && d.generations <= 4);
        QCOMPARE(static_cast<int>(d.history.size()), d.generations);
        QCOMPARE(static_cast<int>(job.history().size()), d.generations);
        QVERIFY(std::isfinite(d.refinedEnergy));
        QVERIFY(d.refinedEnergy <= d.searchedEnergy);  // refinement never makes it worse
        QVERIFY(d.configuration.contains(QStringLiteral("animal")));
        QVERIFY(d.voxelSize > 0);
        // The merged object spans (about) the base: its box holds most of the chair's.
        const auto box = d.mesh.bounds(), chair = doc.base()->mesh.bounds();
        QVERIFY(box.diagonal().norm() > 0.5 * chair.diagonal().norm());
        QVERIFY(progress.count() >= 4);
        QVERIFY(!job.isRunning());
        // The search ran with the studio's default rule (Section 7.1: φ̂ has a correspondence),
        // which the session's re-selection keeps.
        QVERIFY(d.session && d.session->search);
        QVERIFY(!d.session->search->placementsCompete);
        QVERIFY(!d.session->search->nodes.at(d.session->startNode).pairs.empty());

        // Cancel: reported at once, the late result dropped, the worker stops early.
        finished.clear();
        QVERIFY(job.start(r));
        QTest::qWait(50);
        job.cancel();
        QCOMPARE(finished.count(), 1);
        QCOMPARE(finished.at(0).at(0).value<DesignJobResult>().status, DesignJobResult::Status::Cancelled);
        QVERIFY(!job.isRunning());
        QTest::qWait(200);
        QCOMPARE(finished.count(), 1);

        // The Design dock's "Let placements without a correspondence compete" reaches the
        // search, and the session's re-selection keeps that rule; so does its "Limbs: fitted to
        // the parts" (one search, limbs laid along or wrapped: OptimizerOptions::limbAlignment).
        finished.clear();
        r.placementsCompete = true;
        r.limbAlignment = OptimizerOptions::LimbAlignment::On;
        r.generations = 1;
        QVERIFY(job.start(r));
        QVERIFY(finished.wait(300000));
        const DesignJobResult competing = finished.at(0).at(0).value<DesignJobResult>();
        QVERIFY2(competing.status == DesignJobResult::Status::Ok, qPrintable(competing.error));
        QVERIFY(competing.result->session->search->placementsCompete);
        QVERIFY(competing.result->session->search->limbsAligned);
        QCOMPARE(competing.result->session->selectedNode({}), selectBestNode(*competing.result->session->search, {}));
    }

    void energyJobReportsFailuresAndCancels() {
        auto plugins = std::make_shared<PluginService>();
        EnergyJob job(plugins);
        QSignalSpy finished(&job, &EnergyJob::finished);
        // An unsegmented base cannot be used: the engine's error comes back as Failed.
        Shape base = library("mug");
        base.faceSegments.clear();
        QVERIFY(job.start(EnergyRequest{base, library("horse"), {}, 500, {}, {}}));
        QVERIFY(finished.wait(120000));
        const EnergyResult failed = finished.at(0).at(0).value<EnergyResult>();
        QCOMPARE(failed.status, EnergyResult::Status::Failed);
        QVERIFY(!failed.error.isEmpty());
        qInfo("failure message: %s", qPrintable(failed.error));

        // Cancel: reported at once, the late result is dropped.
        finished.clear();
        QVERIFY(job.start(EnergyRequest{library("chair"), library("horse"), {}, 1000, {}, {}}));
        job.cancel();
        QCOMPARE(finished.count(), 1);
        QCOMPARE(finished.at(0).at(0).value<EnergyResult>().status, EnergyResult::Status::Cancelled);
        QVERIFY(!job.isRunning());
        QTest::qWait(200);
        QCOMPARE(finished.count(), 1);
    }
};

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);  // no display needed
    TestDocument test;
    return QTest::qExec(&test, argc, argv);
}

#include "test_document.moc"
