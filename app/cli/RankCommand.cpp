// `zoomorph rank --library DIR [--base NAME | --animal NAME] [--top K] [--json] [--index FILE]`
// Suggests base/animal pairs by the stored graph-kernel scores of an indexed library
// (paper Section 5): for one base its best animals, for one animal its best bases, or,
// with neither option, every base against every animal and the reverse.
#include "ArgParser.h"
#include "Commands.h"

#include "catalog/LibraryIndex.h"
#include "core/Error.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

namespace zm::cli {
namespace {

std::string scoreText(double s) {
    if (std::isnan(s)) return "(not scored)";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4f", s);
    return buf;
}

nlohmann::ordered_json matchesJson(const std::vector<RankEntry>& r) {
    nlohmann::ordered_json a = nlohmann::ordered_json::array();
    for (const RankEntry& e : r) {
        nlohmann::ordered_json m = {{"name", e.name}, {"score", nullptr}};
        if (!std::isnan(e.score)) m["score"] = e.score;
        a.push_back(m);
    }
    return a;
}

void printRanking(const std::string& query, const std::vector<RankEntry>& r) {
    std::cout << query << ":\n";
    std::size_t width = 0;
    for (const RankEntry& e : r) width = std::max(width, e.name.size());
    int rank = 0;
    for (const RankEntry& e : r) {
        const std::string n = std::to_string(++rank) + ".";
        std::cout << "  " << n << std::string(n.size() < 4 ? 4 - n.size() : 0, ' ') << e.name
                  << std::string(width - e.name.size() + 2, ' ') << scoreText(e.score) << "\n";
    }
    if (r.empty()) std::cout << "  (no candidates)\n";
}

}  // namespace

int runRank(const Args& args) {
    ArgParser p;
    p.option("library").option("base").option("animal").option("top").option("index").flag("json");
    p.parse(args);
    if (!p.has("library") || !p.positionals().empty())
        throw UsageError("", "usage: zoomorph rank --library DIR [--base NAME | --animal NAME] [--top K] [--json] [--index FILE]");
    if (p.has("base") && p.has("animal")) throw UsageError("", "give --base or --animal, not both");
    const std::string dir = p.value("library");
    const bool single = p.has("base") || p.has("animal");
    const int top = static_cast<int>(p.number("top", single ? 0 : 5, 0, 1e9));

    const LibraryIndex index(dir, LibraryIndex::Mode::ReadOnly, p.value("index"));
    const std::vector<std::string> stale = index.staleShapes();
    if (!stale.empty())
        std::cerr << "zoomorph rank: warning: the index of " << dir << " is out of date for " << stale.size()
                  << " shape(s) (first: " << stale.front() << "); run `zoomorph library index " << dir << "`\n";
    const ScoreTable table = index.scoreTable();
    bool missing = false;
    for (int i = 0; i < table.size() && !missing; ++i)
        for (int j = 0; j < table.size(); ++j)
            if (std::isnan(table.scores(i, j))) { missing = true; break; }
    if (missing)
        std::cerr << "zoomorph rank: warning: some pairs are not scored yet (indexing was interrupted); run `zoomorph library index " << dir << "`\n";

    nlohmann::ordered_json out = {{"library", dir}, {"kernel", nlohmann::json::parse(index.kernelParameters().toJson())}};
    if (single) {
        const bool isBase = p.has("base");
        const std::string name = p.value(isBase ? "base" : "animal");
        const int q = table.find(name);
        if (q < 0) throw UsageError("", "no shape named '" + name + "' in the index of " + dir + " (see `zoomorph library index " + dir + " --json`)");
        const ShapeRole want = isBase ? ShapeRole::Base : ShapeRole::Animal;
        if (table.roles[q] != want)
            throw UsageError("", "'" + name + "' is " + (want == ShapeRole::Base ? "an animal: use --animal" : "a base: use --base"));
        const auto r = rankAgainst(table, q, isBase ? ShapeRole::Animal : ShapeRole::Base, top);
        if (p.has("json")) {
            out["query"] = {{"name", name}, {"role", toString(want)}};
            out["matches"] = matchesJson(r);
            std::cout << out.dump(2) << "\n";
        } else {
            printRanking(name + (isBase ? " (base) — best animals" : " (animal) — best bases"), r);
        }
        return kExitOk;
    }

    nlohmann::ordered_json bases = nlohmann::ordered_json::array(), animals = nlohmann::ordered_json::array();
    if (!p.has("json")) std::cout << "bases → animals\n";
    for (int q = 0; q < table.size(); ++q)
        if (table.roles[q] == ShapeRole::Base) {
            const auto r = rankAgainst(table, q, ShapeRole::Animal, top);
            if (p.has("json")) bases.push_back({{"name", table.names[q]}, {"matches", matchesJson(r)}});
            else printRanking(table.names[q], r);
        }
    if (!p.has("json")) std::cout << "\nanimals → bases\n";
    for (int q = 0; q < table.size(); ++q)
        if (table.roles[q] == ShapeRole::Animal) {
            const auto r = rankAgainst(table, q, ShapeRole::Base, top);
            if (p.has("json")) animals.push_back({{"name", table.names[q]}, {"matches", matchesJson(r)}});
            else printRanking(table.names[q], r);
        }
    if (p.has("json")) {
        out["bases"] = bases;
        out["animals"] = animals;
        std::cout << out.dump(2) << "\n";
    }
    return kExitOk;
}

}  // namespace zm::cli
