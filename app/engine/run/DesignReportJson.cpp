// The design report as a whole (run/DesignReportJson.h). The keys before "run" are those
// `zoomorph design --report` always wrote (docs/cli.md); "run", the per-animal "pins" and
// "refinement" of further animals, and the extra removal and printability keys complete it
// so that a report read back is the report written.
#include "run/DesignReportJson.h"

#include "core/Error.h"

#include <limits>
#include <stdexcept>

namespace zm {

namespace {
using json = nlohmann::ordered_json;

json configurationJson(const Configuration& c) { return json::parse(configurationToJson(c)); }

json pinsJson(const std::map<int, Vec3>& pins) {
    json j = json::array();
    for (const auto& [h, p] : pins) j.push_back({{"handle", h}, {"position", {p.x(), p.y(), p.z()}}});
    return j;
}

std::map<int, Vec3> pinsFrom(const json& j) {
    std::map<int, Vec3> pins;
    for (const json& p : j) {
        const auto v = p.at("position").get<std::vector<double>>();
        if (v.size() != 3) throw std::invalid_argument("a pin position needs three coordinates");
        pins[p.at("handle").get<int>()] = Vec3(v[0], v[1], v[2]);
    }
    return pins;
}

std::vector<TermSetting> termsFrom(const json& j) {
    std::vector<TermSetting> terms;
    for (const json& t : j) {
        TermSetting s;
        s.id = t.at("id").get<std::string>();
        s.weight = t.at("weight").get<double>();
        for (const auto& [name, value] : t.at("parameters").items()) s.parameters[name] = value.get<double>();
        terms.push_back(std::move(s));
    }
    return terms;
}

json refinementJson(const AnimalDesignReport& a) {
    return {{"generations", a.generations}, {"evaluations", a.evaluations},
            {"infeasibleEvaluations", a.infeasibleEvaluations}, {"restarts", a.restarts}, {"history", a.history}};
}

void refinementFrom(const json& j, AnimalDesignReport& a) {
    a.generations = j.at("generations").get<int>();
    a.evaluations = j.at("evaluations").get<int>();
    a.infeasibleEvaluations = j.value("infeasibleEvaluations", 0);  // absent in reports before session 8
    a.restarts = j.value("restarts", 0);                            // absent before session 14
    a.history.clear();
    for (const json& e : j.at("history"))  // an infinite best energy is written as null
        a.history.push_back(e.is_null() ? std::numeric_limits<double>::infinity() : e.get<double>());
}

json furtherAnimalJson(const AnimalDesignReport& a) {
    json j = {{"animal", a.id}, {"configuration", configurationJson(a.refined)},
              {"energy", {{"afterSearch", energyJson(a.searchedEnergy)}, {"afterRefinement", energyJson(a.refinedEnergy)}}},
              {"correspondence", segmentPairsJson(a.correspondence)}};
    j["name"] = a.name;
    j["pins"] = pinsJson(a.pins);
    j["refinement"] = refinementJson(a);
    j["refinement"]["searchSeconds"] = a.searchSeconds;
    j["refinement"]["refineSeconds"] = a.refineSeconds;
    return j;
}

/// The parts every animal has: configuration, energies, correspondence.
AnimalDesignReport animalFrom(const json& j, const std::string& name) {
    AnimalDesignReport a;
    a.refined = parseConfigurationJson(j.at("configuration").dump(), name);
    a.searchedEnergy = energyFromJson(j.at("energy").at("afterSearch"));
    a.refinedEnergy = energyFromJson(j.at("energy").at("afterRefinement"));
    a.correspondence = segmentPairsFromJson(j.at("correspondence"));
    return a;
}

json removalJson(const RemovalReport& r) {
    const RemovalDecision& d = r.decision;
    json j = {{"baseSegment", d.baseSegment}, {"baseName", r.baseName}, {"animalSegment", d.animalSegment},
              {"removed", d.removed}, {"manyToOne", d.manyToOne}, {"functional", d.functional}, {"revealsGash", d.revealsGash},
              {"gashVoxels", d.gashVoxels}, {"adjacentNotOverlapped", d.adjacentNotOverlapped}};
    j["animal"] = d.animal;
    j["animalName"] = r.animalName;
    j["adjacentNotOverlappedNames"] = r.adjacentNotOverlappedNames;
    j["revealsBaseCut"] = d.revealsBaseCut;
    j["removesSupport"] = d.removesSupport;
    j["disconnects"] = d.disconnects;
    j["exposedCutArea"] = d.exposedCutArea;
    return j;
}

RemovalReport removalFrom(const json& j) {
    RemovalReport r;
    RemovalDecision& d = r.decision;
    d.baseSegment = j.at("baseSegment").get<int>();
    d.animalSegment = j.at("animalSegment").get<int>();
    d.removed = j.at("removed").get<bool>();
    d.manyToOne = j.at("manyToOne").get<bool>();
    d.functional = j.value("functional", false);  // reports written before session 5 lack it
    d.revealsGash = j.at("revealsGash").get<bool>();
    d.gashVoxels = j.at("gashVoxels").get<long long>();
    d.adjacentNotOverlapped = j.at("adjacentNotOverlapped").get<std::vector<int>>();
    d.animal = j.at("animal").get<int>();
    d.revealsBaseCut = j.at("revealsBaseCut").get<bool>();
    d.removesSupport = j.value("removesSupport", false);  // absent in reports before session 7
    d.disconnects = j.value("disconnects", false);        // absent in reports before session 11
    d.exposedCutArea = j.at("exposedCutArea").get<double>();
    r.baseName = j.at("baseName").get<std::string>();
    r.animalName = j.at("animalName").get<std::string>();
    r.adjacentNotOverlappedNames = j.at("adjacentNotOverlappedNames").get<std::vector<std::string>>();
    if (r.adjacentNotOverlappedNames.size() != d.adjacentNotOverlapped.size())
        throw std::invalid_argument("adjacentNotOverlappedNames must name every adjacent segment");
    return r;
}

json removalsJson(const DesignReport& r) {
    json automatic = json::array();
    for (const RemovalReport& d : r.automaticRemovals) automatic.push_back(removalJson(d));
    json j = {{"requested", r.requestedRemovals}, {"automatic", automatic}, {"removedBaseSegments", r.removedBaseSegments},
              {"restrictedAnimalVoxels", r.restrictedAnimalVoxels}, {"looseFragmentsRemoved", r.looseFragmentsRemoved},
              {"enclosedVoidsFilled", r.enclosedVoidsFilled}};
    j["requestedNames"] = r.requestedRemovalNames;
    return j;
}

void removalsFrom(const json& j, DesignReport& r) {
    r.requestedRemovals = j.at("requested").get<std::vector<int>>();
    r.requestedRemovalNames = j.at("requestedNames").get<std::vector<std::string>>();
    if (r.requestedRemovalNames.size() != r.requestedRemovals.size())
        throw std::invalid_argument("removals.requestedNames must name every requested removal");
    for (const json& d : j.at("automatic")) r.automaticRemovals.push_back(removalFrom(d));
    r.removedBaseSegments = j.at("removedBaseSegments").get<std::vector<int>>();
    r.restrictedAnimalVoxels = j.at("restrictedAnimalVoxels").get<long long>();
    r.looseFragmentsRemoved = j.at("looseFragmentsRemoved").get<std::vector<int>>();
    // Absent in reports written before session 9.
    r.enclosedVoidsFilled = j.value("enclosedVoidsFilled", std::vector<int>{});
}

json runJson(const DesignReport& r) {
    const AnimalDesignReport& a = r.animals.at(0);
    return {{"origin", r.origin}, {"startFrom", r.startFrom}, {"startNode", r.startNode}, {"baseName", r.baseName},
            {"animalName", a.name}, {"pins", pinsJson(a.pins)}, {"faceCount", r.faceCount}, {"vertexCount", r.vertexCount}};
}

void runFrom(const json& j, DesignReport& r) {
    r.origin = j.at("origin").get<std::string>();
    r.startFrom = j.at("startFrom").get<std::string>();
    r.startNode = j.at("startNode").get<int>();
    r.baseName = j.at("baseName").get<std::string>();
    r.animals.at(0).name = j.at("animalName").get<std::string>();
    r.animals.at(0).pins = pinsFrom(j.at("pins"));
    r.faceCount = j.at("faceCount").get<int>();
    r.vertexCount = j.at("vertexCount").get<int>();
}

DesignReport reportFrom(const json& j, const std::string& name) {
    DesignReport r;
    r.baseId = j.at("base").get<std::string>();
    r.seed = j.at("seed").get<std::uint64_t>();
    if (j.contains("terms")) r.terms = termsFrom(j.at("terms"));  // reports before SDK 1.1 have none
    r.animals.push_back(animalFrom(j, name));
    AnimalDesignReport& first = r.animals[0];
    first.id = j.at("animal").get<std::string>();
    refinementFrom(j.at("refinement"), first);
    if (j.contains("moreAnimals"))
        for (const json& m : j.at("moreAnimals")) {
            AnimalDesignReport a = animalFrom(m, name);
            a.id = m.at("animal").get<std::string>();
            a.name = m.at("name").get<std::string>();
            a.pins = pinsFrom(m.at("pins"));
            refinementFrom(m.at("refinement"), a);
            a.searchSeconds = m.at("refinement").at("searchSeconds").get<double>();
            a.refineSeconds = m.at("refinement").at("refineSeconds").get<double>();
            r.animals.push_back(std::move(a));
        }
    if (j.at("search").contains("nodes")) r.search = searchReportFromJson(j.at("search"));
    removalsFrom(j.at("removals"), r);
    r.printability = printabilityFromJson(j.at("printability"));
    r.quality = qualityFromJson(j.at("quality"));
    const json& t = j.at("timings");
    first.searchSeconds = t.at("searchSeconds").get<double>();
    first.refineSeconds = t.at("refineSeconds").get<double>();
    r.mergeSeconds = t.at("mergeSeconds").get<double>();
    r.totalSeconds = t.at("totalSeconds").get<double>();
    r.voxelSize = j.at("voxelSize").get<double>();
    r.smoothLevels = j.at("smoothLevels").get<int>();
    runFrom(j.at("run"), r);
    return r;
}
}  // namespace

json termSettingsJson(const std::vector<TermSetting>& terms) {
    json j = json::array();
    for (const TermSetting& t : terms) {
        json parameters = json::object();
        for (const auto& [name, value] : t.parameters) parameters[name] = value;
        j.push_back({{"id", t.id}, {"weight", t.weight}, {"parameters", parameters}});
    }
    return j;
}

json designReportJson(const DesignReport& r) {
    const AnimalDesignReport& a = r.animals.at(0);
    json j;
    j["base"] = r.baseId;
    j["animal"] = a.id;
    j["seed"] = r.seed;
    j["terms"] = termSettingsJson(r.terms);
    j["configuration"] = configurationJson(a.refined);
    j["energy"] = {{"afterSearch", energyJson(a.searchedEnergy)}, {"afterRefinement", energyJson(a.refinedEnergy)}};
    j["correspondence"] = segmentPairsJson(a.correspondence);
    if (r.animals.size() > 1) {
        j["moreAnimals"] = json::array();
        for (std::size_t k = 1; k < r.animals.size(); ++k) j["moreAnimals"].push_back(furtherAnimalJson(r.animals[k]));
    }
    j["search"] = r.search ? searchReportJson(*r.search) : json{{"method", "none: " + r.startFrom}};
    j["refinement"] = refinementJson(a);
    j["removals"] = removalsJson(r);
    j["printability"] = printabilityJson(r.printability);
    j["quality"] = qualityJson(r.quality);
    j["timings"] = {{"searchSeconds", a.searchSeconds}, {"refineSeconds", a.refineSeconds}, {"mergeSeconds", r.mergeSeconds},
                    {"totalSeconds", r.totalSeconds}};
    j["voxelSize"] = r.voxelSize;
    j["smoothLevels"] = r.smoothLevels;
    j["run"] = runJson(r);
    return j;
}

DesignReport designReportFromJson(const json& j, const std::string& nameForMessages) {
    try {
        return reportFrom(j, nameForMessages);
    } catch (const Error&) {
        throw;
    } catch (const std::exception& e) {
        throw InputError(nameForMessages, std::string("is not a design report: ") + e.what());
    }
}

}  // namespace zm
