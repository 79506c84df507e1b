// The sections of the design report's JSON (run/DesignReportJson.h).
#include "run/DesignReportJson.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace zm {

namespace {
using json = nlohmann::ordered_json;

/// Non-finite values as "inf" (as the reports always wrote them).
json number(double v) { return std::isfinite(v) ? json(v) : json("inf"); }
json orNull(double v) { return std::isnan(v) ? json() : json(v); }

double numberFrom(const json& j) {
    if (j.is_null()) return std::numeric_limits<double>::quiet_NaN();
    if (j.is_string()) {
        const std::string s = j.get<std::string>();
        if (s == "inf") return std::numeric_limits<double>::infinity();
        if (s == "-inf") return -std::numeric_limits<double>::infinity();
        throw std::invalid_argument("expected a number or \"inf\", not \"" + s + "\"");
    }
    return j.get<double>();
}

json symmetryJson(const SymmetryReport& s) {
    json o;
    o["symmetric"] = s.symmetric;
    o["normalAxis"] = s.normalAxis;
    o["coverage"] = s.coverage;
    o["mirrors"] = json::array();
    for (const auto& [a, b] : s.mirrors) o["mirrors"].push_back(json::array({a, b}));
    return o;
}

SymmetryReport symmetryFrom(const json& j) {
    SymmetryReport s{j.at("symmetric").get<bool>(), j.at("normalAxis").get<int>(), j.at("coverage").get<double>(), {}};
    if (j.contains("mirrors"))  // absent in reports written before session 17
        for (const json& pair : j.at("mirrors")) s.mirrors.emplace_back(pair.at(0).get<std::string>(), pair.at(1).get<std::string>());
    return s;
}

json nodeJson(const SearchNodeReport& n) {
    json o;
    o["node"] = n.node;
    o["kind"] = n.kind;
    o["turn"] = n.turn;
    o["depth"] = n.depth;
    o["parent"] = n.parent;
    o["animalScale"] = n.animalScale;
    o["fitResidual"] = n.fitResidual;
    o["total"] = number(n.total);
    for (const auto& [id, value] : n.terms) o["terms"][id] = number(value);
    o["correspondence"] = segmentPairsJson(n.correspondence);
    return o;
}

SearchNodeReport nodeFrom(const json& j) {
    SearchNodeReport n;
    n.node = j.at("node").get<int>();
    n.kind = j.at("kind").get<std::string>();
    n.turn = j.at("turn").get<int>();
    n.depth = j.value("depth", 0);
    n.parent = j.value("parent", -1);
    n.animalScale = j.at("animalScale").get<double>();
    n.fitResidual = j.value("fitResidual", 0.0);
    n.total = numberFrom(j.at("total"));
    if (j.contains("terms"))
        for (const auto& [id, value] : j.at("terms").items()) n.terms.emplace_back(id, numberFrom(value));
    n.correspondence = segmentPairsFromJson(j.at("correspondence"));
    return n;
}
}  // namespace

json energyJson(const EnergyBreakdown& e) {
    json j;
    j["total"] = number(e.total);
    for (const TermValue& t : e.terms) j["terms"][t.id] = {{"value", number(t.value)}, {"weight", t.weight}, {"disabled", t.disabled}};
    return j;
}

EnergyBreakdown energyFromJson(const json& j) {
    EnergyBreakdown e;
    e.total = numberFrom(j.at("total"));
    if (!j.contains("terms")) return e;
    for (const auto& [id, t] : j.at("terms").items()) {
        TermValue v;
        v.id = id;
        v.value = numberFrom(t.at("value"));
        v.weight = t.at("weight").get<double>();
        v.disabled = t.at("disabled").get<bool>();
        e.terms.push_back(v);
    }
    return e;
}

json segmentPairsJson(const std::vector<SegmentPair>& pairs) {
    json j = json::array();
    for (const SegmentPair& p : pairs)
        j.push_back({{"animal", p.animal}, {"animalName", p.animalName}, {"base", p.base}, {"baseName", p.baseName}});
    return j;
}

std::vector<SegmentPair> segmentPairsFromJson(const json& j) {
    std::vector<SegmentPair> out;
    if (!j.is_array()) throw std::invalid_argument("a correspondence must be an array");
    for (const json& p : j)
        out.push_back({p.at("animal").get<int>(), p.at("base").get<int>(), p.at("animalName").get<std::string>(),
                       p.at("baseName").get<std::string>()});
    return out;
}

json searchReportJson(const SearchReport& r) {
    json j;
    j["method"] = r.method;
    j["nodes"] = r.nodes;
    j["expanded"] = r.expanded;
    j["pruned"] = r.pruned;
    j["budget"] = r.budget;
    j["budgetExhausted"] = r.budgetExhausted;
    j["seconds"] = r.seconds;
    j["deformationNormalizer"] = r.deformationNormalizer;
    j["deformationNormalizerSample"] = r.deformationNormalizerSample;
    j["turns"] = r.turns;
    j["limbsAligned"] = r.limbsAligned;
    j["reused"] = r.reused;
    j["animalSymmetry"] = symmetryJson(r.animalSymmetry);
    j["baseSymmetry"] = symmetryJson(r.baseSymmetry);
    j["best"] = json::array();
    for (const SearchNodeReport& n : r.best) j["best"].push_back(nodeJson(n));
    return j;
}

SearchReport searchReportFromJson(const json& j) {
    SearchReport r;
    r.method = j.at("method").get<std::string>();
    r.nodes = j.at("nodes").get<std::size_t>();
    r.expanded = j.at("expanded").get<int>();
    r.pruned = j.at("pruned").get<int>();
    r.budgetExhausted = j.at("budgetExhausted").get<bool>();
    r.budget = j.value("budget", 0);  // absent before session 13
    r.seconds = j.at("seconds").get<double>();
    r.deformationNormalizer = j.at("deformationNormalizer").get<double>();
    r.deformationNormalizerSample = j.value("deformationNormalizerSample", 0);  // absent before session 13
    r.turns = j.at("turns").get<std::vector<int>>();
    r.limbsAligned = j.value("limbsAligned", false);  // absent before session 17
    r.reused = j.value("reused", 0);                   // absent before session 18
    r.animalSymmetry = symmetryFrom(j.at("animalSymmetry"));
    r.baseSymmetry = symmetryFrom(j.at("baseSymmetry"));
    for (const json& n : j.at("best")) r.best.push_back(nodeFrom(n));
    return r;
}

json qualityJson(const DesignQuality& q) {
    json j;
    j["animalKept"] = q.animalKept;
    j["salientKept"] = orNull(q.salientKept);
    j["coincidence"] = q.coincidence;
    j["intrusion"] = q.intrusion;
    j["stands"] = q.stands;
    j["standMargin"] = number(q.standMargin);
    j["standMarginRelative"] = number(q.standMarginRelative);
    j["supportPoints"] = q.supportPoints;
    j["pieces"] = q.pieces;
    j["closed"] = q.closed;
    j["manifold"] = q.manifold;
    j["normalDeviationP90Degrees"] = orNull(q.normalDeviationP90Degrees);
    j["normalDeviationFaces"] = q.normalDeviationFaces;
    j["newSurfaceFraction"] = q.newSurfaceFraction;
    j["voxelSize"] = q.voxelSize;
    j["seconds"] = q.seconds;
    return j;
}

DesignQuality qualityFromJson(const json& j) {
    DesignQuality q;
    q.animalKept = j.at("animalKept").get<double>();
    q.salientKept = numberFrom(j.at("salientKept"));
    q.coincidence = j.at("coincidence").get<double>();
    q.intrusion = j.at("intrusion").get<double>();
    q.stands = j.at("stands").get<bool>();
    q.standMargin = numberFrom(j.at("standMargin"));
    q.standMarginRelative = numberFrom(j.at("standMarginRelative"));
    q.supportPoints = j.at("supportPoints").get<int>();
    q.pieces = j.at("pieces").get<int>();
    q.closed = j.at("closed").get<bool>();
    q.manifold = j.at("manifold").get<bool>();
    q.normalDeviationP90Degrees = numberFrom(j.at("normalDeviationP90Degrees"));
    q.normalDeviationFaces = j.at("normalDeviationFaces").get<int>();
    q.newSurfaceFraction = j.at("newSurfaceFraction").get<double>();
    q.voxelSize = j.at("voxelSize").get<double>();
    q.seconds = j.at("seconds").get<double>();
    return q;
}

json printabilityJson(const PrintabilityReport& pr) {
    const TopologyReport& t = pr.topology;
    json j = {{"printable", pr.printable()}, {"closed", t.closed()}, {"manifold", t.manifold()}, {"components", t.components},
              {"componentFaces", pr.componentFaces}, {"volume", pr.volume}, {"thinnest", pr.thinnest}, {"problems", pr.problems()},
              {"bounds", {{"min", {pr.bounds.min().x(), pr.bounds.min().y(), pr.bounds.min().z()}},
                          {"max", {pr.bounds.max().x(), pr.bounds.max().y(), pr.bounds.max().z()}}}}};
    // What problems() is made from, so that a report read back says the same.
    j["surfaceArea"] = pr.surfaceArea;
    j["topology"] = {{"boundaryEdges", t.boundaryEdges}, {"nonManifoldEdges", t.nonManifoldEdges},
                     {"nonManifoldVertices", t.nonManifoldVertices}, {"inconsistentEdges", t.inconsistentEdges},
                     {"unreferencedVertices", t.unreferencedVertices}};
    return j;
}

PrintabilityReport printabilityFromJson(const json& j) {
    PrintabilityReport pr;
    const json& t = j.at("topology");
    pr.topology.boundaryEdges = t.at("boundaryEdges").get<int>();
    pr.topology.nonManifoldEdges = t.at("nonManifoldEdges").get<int>();
    pr.topology.nonManifoldVertices = t.at("nonManifoldVertices").get<int>();
    pr.topology.inconsistentEdges = t.at("inconsistentEdges").get<int>();
    pr.topology.unreferencedVertices = t.at("unreferencedVertices").get<int>();
    pr.topology.components = j.at("components").get<int>();
    pr.componentFaces = j.at("componentFaces").get<std::vector<int>>();
    pr.volume = j.at("volume").get<double>();
    pr.surfaceArea = j.at("surfaceArea").get<double>();
    pr.thinnest = j.at("thinnest").get<double>();
    const auto lo = j.at("bounds").at("min").get<std::vector<double>>(), hi = j.at("bounds").at("max").get<std::vector<double>>();
    if (lo.size() != 3 || hi.size() != 3) throw std::invalid_argument("bounds need three coordinates");
    pr.bounds = Eigen::AlignedBox3d(Vec3(lo[0], lo[1], lo[2]), Vec3(hi[0], hi[1], hi[2]));
    return pr;
}

}  // namespace zm
