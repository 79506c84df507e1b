#include "document/DesignRunAdapter.h"

#include "document/DesignSession.h"

#include "core/Error.h"
#include "run/DesignReportJson.h"

#include <QCoreApplication>

namespace zm::doc {

namespace {
QString tr(const char* text) { return QCoreApplication::translate("zm::doc::DesignJob", text); }

/// A segment as the studio names it: its name, or its number when it has none.
QString label(const std::string& name, int id) {
    return name == "segment " + std::to_string(id) ? QString::number(id) : QString::fromStdString(name);
}

QString pairsText(const std::vector<SegmentPair>& pairs) {
    if (pairs.empty()) return QCoreApplication::translate("zm::doc::DesignSession", "rigid placement (no segment pairs)");
    QStringList parts;
    for (const SegmentPair& p : pairs) parts << QStringLiteral("%1→%2").arg(label(p.animalName, p.animal), label(p.baseName, p.base));
    return parts.join(QStringLiteral(", "));
}

QString decisionLine(const RemovalReport& r) {
    const RemovalDecision& d = r.decision;
    const QString name = label(r.baseName, d.baseSegment);
    if (d.removed)
        return tr("base segment %1: removed automatically (covered by animal segment %2, no gash, neighbours overlapped)")
            .arg(name, label(r.animalName, d.animalSegment));
    QStringList why;
    if (d.animalSegment < 0) why << tr("no corresponding animal segment");
    if (d.revealsGash) why << tr("removing it would reveal a gash (%1 voxels)").arg(d.gashVoxels);
    if (!d.adjacentNotOverlapped.empty()) {
        QStringList adj;
        for (std::size_t k = 0; k < d.adjacentNotOverlapped.size(); ++k)
            adj << label(r.adjacentNotOverlappedNames.at(k), d.adjacentNotOverlapped[k]);
        why << tr("adjacent segments not overlapped: %1").arg(adj.join(QStringLiteral(", ")));
    }
    return tr("base segment %1: kept (%2)").arg(name, why.isEmpty() ? tr("conditions not met") : why.join(QStringLiteral("; ")));
}

AnimalReport animalReportOf(const AnimalDesignReport& a) {
    AnimalReport out;
    out.id = QString::fromStdString(a.id);
    out.name = QString::fromStdString(a.name);
    out.searchedEnergy = a.searchedEnergy.total;
    out.refinedEnergy = a.refinedEnergy.total;
    out.generations = a.generations;
    out.correspondence = pairsText(a.correspondence);
    out.configuration = QString::fromStdString(configurationToJson(a.refined));
    return out;
}

/// The first animal's start when the request continues a session.
void continueSession(const DesignJobRequest& request, zm::DesignRequest& r) {
    const DesignSession& s = *request.session;
    if (!s.problem || !s.search) throw UsageError("the design session has no problem or search");
    r.problem = s.problem;
    r.search = s.search;
    r.startNode = s.startNode;
    if (request.mergeOnly) {
        r.start = DesignStart::Merge;
        r.startConfiguration = *request.mergeOnly;
        r.before = s.configuration;
        r.animals[0].pins.clear();  // a controlled configuration is merged as it is: no pins held
        r.origin = "control";
        r.startFrom = "merged from base-shape control";
    } else if (request.fromPose) {
        r.start = DesignStart::Refine;
        r.startConfiguration = s.configuration;  // the result's configuration with the pins moved
        r.origin = "pose";
        r.startFrom = "refined from the pose";
    } else {
        if (request.startNode < 0 || request.startNode >= static_cast<int>(s.search->nodes.size()))
            throw UsageError("no such node of the cached search");
        r.start = DesignStart::Refine;
        r.startConfiguration = s.search->nodes[request.startNode].phi;
        r.startNode = request.startNode;
        r.origin = "refine";
        r.startFrom = "refined from search node " + std::to_string(request.startNode);
    }
}
}  // namespace

zm::DesignRequest engineRequest(const DesignJobRequest& request) {
    zm::DesignRequest r;
    r.base = request.base;
    r.baseId = request.baseId.toStdString();
    r.animals.push_back({request.animal, request.animalId.toStdString(), request.pinnedHandles,
                         request.animalSource.toStdString()});
    for (const DesignJobAnimal& a : request.moreAnimals)
        r.animals.push_back({a.shape, a.id.toStdString(), {}, a.source.toStdString()});
    r.proxyFaces = request.proxyFaces;
    r.optimizer.seed = request.seed;
    r.optimizer.placementsCompete = request.placementsCompete;
    r.optimizer.limbAlignment = request.limbAlignment;
    r.optimizer.threads = request.threads;
    r.optimizer.maxGenerations = request.generations;
    r.optimizer.weights = request.weights;
    r.optimizer.terms = request.terms;
    r.optimizer.termParameters = request.termParameters;
    r.removeBaseSegments = request.removeBaseSegments;
    r.automaticRemovals = request.automaticRemovals;
    r.merge.voxelSize = request.voxelSize;
    if (request.session) continueSession(request, r);
    return r;
}

QStringList removalLines(const zm::DesignReport& report) {
    QStringList out;
    for (std::size_t k = 0; k < report.requestedRemovals.size(); ++k)
        out << tr("base segment %1: removed by the user")
                   .arg(label(report.requestedRemovalNames.at(k), report.requestedRemovals[k]));
    for (const RemovalReport& r : report.automaticRemovals) out << decisionLine(r);
    for (int faces : report.looseFragmentsRemoved) out << tr("a loose fragment of %1 faces: removed after the merge").arg(faces);
    for (int faces : report.enclosedVoidsFilled)
        out << tr("an air pocket sealed inside the result (its wall: %1 faces): filled").arg(faces);
    return out;
}

std::shared_ptr<DesignResult> designResultFrom(const zm::DesignOutcome& outcome, const DesignJobRequest& request) {
    const zm::DesignReport& report = outcome.report;
    auto result = std::make_shared<DesignResult>();
    result->baseId = request.baseId;
    result->animalId = request.animalId;
    result->baseName = QString::fromStdString(report.baseName);
    result->animalName = QString::fromStdString(report.animals.at(0).name);
    result->mesh = outcome.mesh;
    const AnimalDesignReport& first = report.animals[0];
    result->searchedEnergy = first.searchedEnergy.total;
    result->refinedEnergy = first.refinedEnergy.total;
    result->generations = first.generations;
    for (const AnimalDesignReport& a : report.animals) result->evaluations += a.evaluations;
    result->history = first.history;
    result->configuration = QString::fromStdString(configurationToJson(outcome.configuration));
    result->seed = request.seed;
    result->voxelSize = report.voxelSize;
    result->origin = report.origin == "search" ? QString() : QString::fromStdString(report.origin);
    for (const std::string& p : report.printability.problems()) result->problems << QString::fromStdString(p);
    result->removals = removalLines(report);
    result->quality = QString::fromStdString(qualitySummary(report.quality));
    for (const AnimalDesignReport& a : report.animals) result->animals.push_back(animalReportOf(a));
    for (const auto& [h, position] : first.pins) result->pins.emplace_back(h, position);
    result->handleEdges = outcome.handleEdges;
    result->reportJson = designReportJson(report).dump();
    return result;
}

zm::DesignReport designReport(const DesignResult& result) {
    const std::string name = result.animalName.toStdString();
    if (result.reportJson.empty()) throw InputError(name, "this design result has no report (saved before reports existed)");
    nlohmann::ordered_json j;
    try {
        j = nlohmann::ordered_json::parse(result.reportJson);
    } catch (const std::exception& e) {
        throw InputError(name, std::string("its design report is not JSON: ") + e.what());
    }
    return designReportFromJson(j, name);
}

}  // namespace zm::doc
