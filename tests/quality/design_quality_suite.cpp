// The design-quality suite (issue 14): a timing harness, not a test. Every default base x
// every default animal (`zoomorph library list`) plus the real pairs of
// tests/quality/pairs/suite.json, each through the real `zoomorph design` CLI as a
// subprocess with --report and --render, judged by the report's "quality" section.
// Writes a table (markdown, CSV, JSON) with the medians and issue 14's thresholds, and a
// contact sheet of every result. A failing pair is reported with its message; it never
// stops the suite. `bash packaging/dev.sh quality [args]` builds and runs it.
#include "batch/ContactSheet.h"
#include "suite/RealShapes.h"
#include "batch/Subprocess.h"
#include "suite/SuiteReport.h"

#include "io/MeshIO.h"
#include "shape/AnnotationsJson.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

namespace fs = std::filesystem;
using namespace zm;
using namespace zm::suite;

namespace {

const char* kUsage =
    "usage: design_quality_suite [--out DIR] [--markdown MD] [--sheet PNG] [--only BASE+ANIMAL,...]\n"
    "                            [--defaults-only | --real-only] [--zoomorph PATH] [--data DIR] [--pairs DIR]\n"
    "                            [--cache DIR] [--timeout SECONDS] [--columns N] [-- DESIGN OPTIONS...]\n";

struct Options {
    fs::path out = "quality-suite", markdown, sheet, data = ZM_SHARED_DATA_DIR, pairs = ZM_QUALITY_PAIRS_DIR, cache;
    std::string zoomorph;
    std::set<std::string> only;
    bool defaultsOnly = false, realOnly = false;
    double timeout = 900;
    int columns = 8;
    std::vector<std::string> designOptions;  ///< passed through to every `zoomorph design`
};

struct Pair {
    std::string base, animal;  ///< what `--base` / `--animal` get
    std::string name;          ///< "base+animal" with the suite's shape names
    bool real = false;
    UpAxis up;
};

Options parseOptions(int argc, char** argv) {
    Options o;
    o.zoomorph = (fs::path(argv[0]).parent_path() / "zoomorph").string();
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) throw std::runtime_error("option " + a + " needs a value");
            return argv[++i];
        };
        if (a == "--") {
            o.designOptions.assign(argv + i + 1, argv + argc);
            break;
        } else if (a == "--out") o.out = value();
        else if (a == "--markdown") o.markdown = value();
        else if (a == "--sheet") o.sheet = value();
        else if (a == "--only") {
            std::stringstream s(value());
            for (std::string item; std::getline(s, item, ',');)
                if (!item.empty()) o.only.insert(item);
        } else if (a == "--defaults-only") o.defaultsOnly = true;
        else if (a == "--real-only") o.realOnly = true;
        else if (a == "--zoomorph") o.zoomorph = value();
        else if (a == "--data") o.data = value();
        else if (a == "--pairs") o.pairs = value();
        else if (a == "--cache") o.cache = value();
        else if (a == "--timeout") o.timeout = std::stod(value());
        else if (a == "--columns") o.columns = std::max(1, std::stoi(value()));
        else if (a == "--help" || a == "-h") {
            std::cout << kUsage;
            std::exit(0);
        } else throw std::runtime_error("unknown option " + a);
    }
    if (o.defaultsOnly && o.realOnly) throw std::runtime_error("--defaults-only and --real-only exclude each other");
    if (o.cache.empty()) o.cache = o.out / "cache";
    if (!fs::exists(o.zoomorph)) throw std::runtime_error(o.zoomorph + ": no zoomorph program there (give --zoomorph PATH)");
    return o;
}

nlohmann::json readJson(const fs::path& p) {
    std::ifstream in(p);
    if (!in) throw std::runtime_error(p.string() + ": cannot read");
    try {
        return nlohmann::json::parse(in);
    } catch (const nlohmann::json::parse_error& e) {
        throw std::runtime_error(p.string() + ": not JSON (" + e.what() + ")");
    }
}

/// Every default base x every default animal, in the library's order.
std::vector<Pair> defaultPairs(const Options& o) {
    const fs::path listing = o.out / "library.json", log = o.out / "library.log";
    const ProcessResult r = runProcess({o.zoomorph, "library", "list", "--json"}, log.string(), 300, listing.string());
    if (r.exitCode != 0) throw std::runtime_error("zoomorph library list failed: " + lastMessageLine(log.string()));
    const nlohmann::json j = readJson(listing);
    const nlohmann::json& shapes = j.is_object() && j.contains("shapes") ? j["shapes"] : j;
    std::vector<std::string> bases, animals;
    for (const auto& s : shapes) (s.at("role") == "base" ? bases : animals).push_back(s.at("name"));
    std::vector<Pair> pairs;
    for (const std::string& b : bases)
        for (const std::string& a : animals) pairs.push_back({b, a, b + "+" + a, false, UpAxis{}});
    return pairs;
}

std::vector<Pair> realPairs(const Options& o) {
    if (!fs::exists(o.data / "README.md")) {
        std::cerr << "design_quality_suite: shared data not found at " << o.data.string() << ", skipping the real pairs\n";
        return {};
    }
    const SuiteDefinition d = readSuiteDefinition(o.pairs / "suite.json");
    std::map<std::string, std::string> prepared;
    std::vector<Pair> pairs;
    for (const auto& [b, a] : d.pairs) {
        if (!o.only.empty() && !o.only.count(b + "+" + a)) continue;
        for (const std::string& name : {b, a})
            if (!prepared.count(name)) {
                std::cerr << "[suite] preparing " << name << "\n";
                prepared[name] = prepareRealShape(d.shapes.at(name), o.data, o.pairs, o.cache, o.zoomorph);
            }
        const fs::path baseJson = fs::path(prepared[b]).replace_extension(".shape.json");
        pairs.push_back({prepared[b], prepared[a], b + "+" + a, true, readAnnotationsJson(baseJson.string()).up});
    }
    return pairs;
}

std::string correspondenceText(const nlohmann::json& report) {
    std::string s;
    if (!report.contains("correspondence")) return s;
    for (const auto& c : report["correspondence"]) {
        if (!s.empty()) s += ", ";
        s += c.value("animalName", "?") + "→" + c.value("baseName", "?");
    }
    return s.empty() ? "(none: placement)" : s;
}

double numberOr(const nlohmann::json& j, const char* key, double fallback) {
    return j.contains(key) && j[key].is_number() ? j[key].get<double>() : fallback;
}

PairRow runPair(const Options& o, const Pair& p, int index) {
    PairRow row;
    row.index = index;
    row.name = p.name;
    row.base = p.base;
    row.animal = p.animal;
    row.real = p.real;
    char prefix[16];
    std::snprintf(prefix, sizeof prefix, "%02d-", index);
    const fs::path dir = o.out / "pairs" / (prefix + p.name);
    row.folder = dir.string();
    std::error_code ec;
    fs::remove_all(dir, ec);
    fs::create_directories(dir);
    std::vector<std::string> argv = {o.zoomorph, "design", "--base", p.base, "--animal", p.animal,
                                     "-o", (dir / "result.ply").string(), "--report", (dir / "report.json").string(),
                                     "--render", (dir / "render.png").string()};
    argv.insert(argv.end(), o.designOptions.begin(), o.designOptions.end());
    const fs::path log = dir / "design.log";
    const ProcessResult r = runProcess(argv, log.string(), o.timeout);
    row.seconds = r.seconds;
    if (r.timedOut) {
        row.error = "timed out after " + std::to_string(static_cast<int>(o.timeout)) + " s";
        return row;
    }
    if (r.exitCode != 0) {
        row.error = "exit " + std::to_string(r.exitCode) + ": " + lastMessageLine(log.string());
        return row;
    }
    try {
        const nlohmann::json report = readJson(dir / "report.json");
        if (!report.contains("quality")) throw std::runtime_error("the report has no quality section");
        const nlohmann::json& q = report["quality"];
        row.correspondence = correspondenceText(report);
        row.animalKept = q.at("animalKept");
        row.salientKept = numberOr(q, "salientKept", std::numeric_limits<double>::quiet_NaN());
        row.coincidence = q.at("coincidence");
        row.intrusion = q.at("intrusion");
        row.stands = q.at("stands");
        row.standMargin = numberOr(q, "standMarginRelative", 0);
        row.pieces = q.at("pieces");
        row.closed = q.at("closed");
        row.manifold = q.at("manifold");
        row.normalP90 = numberOr(q, "normalDeviationP90Degrees", std::numeric_limits<double>::quiet_NaN());
        row.qualitySeconds = numberOr(q, "seconds", 0);
        row.ok = true;
    } catch (const std::exception& e) {
        row.error = std::string("report: ") + e.what();
    }
    return row;
}

std::string upper(std::string s) {
    for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return s;
}

SheetTile tileFor(const PairRow& row, const Pair& p) {
    SheetTile t;
    t.title = std::to_string(row.index) + " " + upper(p.name);
    t.passes = row.passesPerPair();
    if (!row.ok) {
        t.message = upper(row.error);
        return t;
    }
    char figures[96];
    std::snprintf(figures, sizeof figures, "K%.2f S%s C%.2f%s%s", row.animalKept,
                  std::isnan(row.salientKept) ? "-" : (std::to_string(row.salientKept).substr(0, 4)).c_str(), row.coincidence,
                  row.stands ? "" : " TIPS", row.pieces == 1 ? "" : (" P" + std::to_string(row.pieces)).c_str());
    t.figures = figures;
    try {
        t.picture = renderTilePicture(readMesh((fs::path(row.folder) / "result.ply").string()), p.up, 320, 240);
    } catch (const std::exception& e) {
        t.message = upper(std::string("no picture: ") + e.what());
    }
    return t;
}

void writeFile(const fs::path& p, const std::string& text) {
    if (p.has_parent_path()) fs::create_directories(p.parent_path());
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    if (!out || !(out << text)) throw std::runtime_error(p.string() + ": cannot write");
}

std::string today() {
    const std::time_t t = std::time(nullptr);
    char b[32];
    std::strftime(b, sizeof b, "%Y-%m-%d %H:%M", std::localtime(&t));
    return b;
}

std::string markdownReport(const std::vector<PairRow>& rows, const std::string& command, const fs::path& sheet) {
    std::vector<PairRow> defaults, real;
    for (const PairRow& r : rows) (r.real ? real : defaults).push_back(r);
    std::ostringstream o;
    o << "# Design-quality suite\n\n"
      << "Run " << today() << " with `" << command << "`. Figures: the `quality` section of each\n"
      << "`zoomorph design --report` (definitions in app/engine/quality/DesignQuality.h, docs/cli.md).\n"
      << "Failed pairs count 0 in the medians. Contact sheet: tiles numbered as the # column\n"
      << "(K animal kept, S salient kept, C coincidence; green frame = closed, manifold, one piece,\n"
      << "standing, intrusion ≤ 0.1 %).\n\n";
    if (!sheet.empty()) o << "![contact sheet](" << sheet.string() << ")\n\n";
    o << markdownSummary("All pairs", summarise(rows)) << "\n";
    if (!defaults.empty() && !real.empty())
        o << markdownSummary("Default library pairs", summarise(defaults)) << "\n"
          << markdownSummary("Real pairs (benchmark)", summarise(real)) << "\n";
    o << markdownTable(rows);
    return o.str();
}

}  // namespace

int main(int argc, char** argv) {
    try {
        const Options o = parseOptions(argc, argv);
        fs::create_directories(o.out);
        std::vector<Pair> pairs;
        if (!o.realOnly)
            for (Pair& p : defaultPairs(o))
                if (o.only.empty() || o.only.count(p.name)) pairs.push_back(std::move(p));
        if (!o.defaultsOnly)
            for (Pair& p : realPairs(o)) pairs.push_back(std::move(p));
        if (pairs.empty()) throw std::runtime_error("no pairs to run (check --only)");

        std::cout << "design_quality_suite: " << pairs.size() << " pairs into " << o.out.string() << "\n";
        std::vector<PairRow> rows;
        std::vector<SheetTile> tiles;
        for (std::size_t i = 0; i < pairs.size(); ++i) {
            PairRow row = runPair(o, pairs[i], static_cast<int>(i + 1));
            std::printf("%3d %-34s %s\n", row.index, row.name.c_str(),
                        row.ok ? (("kept " + std::to_string(row.animalKept).substr(0, 4) + " coincidence " +
                                   std::to_string(row.coincidence).substr(0, 4) + (row.passesPerPair() ? " ok" : " FAILS") +
                                   " " + std::to_string(static_cast<int>(row.seconds)) + " s")
                                      .c_str())
                               : ("FAILED " + row.error).c_str());
            std::fflush(stdout);
            tiles.push_back(tileFor(row, pairs[i]));
            rows.push_back(std::move(row));
        }

        // The command as run, with paths inside the source tree relative to it.
        std::string command = "design_quality_suite";
        for (int i = 1; i < argc; ++i) command += std::string(" ") + argv[i];
        const std::string root = fs::weakly_canonical(ZM_SOURCE_ROOT).string() + "/";
        for (std::size_t at; (at = command.find(root)) != std::string::npos;) command.erase(at, root.size());
        const SuiteSummary all = summarise(rows);
        const Image sheet = composeContactSheet(tiles, "ZOOMORPH DESIGN-QUALITY SUITE " + today(),
                                                std::min<int>(o.columns, static_cast<int>(tiles.size())), 320, 240);
        const fs::path sheetPath = o.sheet.empty() ? o.out / "contact-sheet.png" : o.sheet;
        if (sheetPath.has_parent_path()) fs::create_directories(sheetPath.parent_path());
        sheet.writePng(sheetPath.string());
        const fs::path md = o.markdown.empty() ? o.out / "quality-suite.md" : o.markdown;
        const fs::path sheetLink = fs::relative(fs::absolute(sheetPath), fs::absolute(md).parent_path());
        writeFile(md, markdownReport(rows, command, sheetLink));
        writeFile(o.out / "quality-suite.csv", csvTable(rows));
        writeFile(o.out / "quality-suite.json", jsonReport(rows, all).dump(2) + "\n");

        std::cout << "\n" << markdownTable(rows) << "\n" << markdownSummary("All pairs", all) << "\n";
        std::cout << "wrote " << md.string() << ", " << sheetPath.string() << ", " << (o.out / "quality-suite.csv").string()
                  << ", " << (o.out / "quality-suite.json").string() << "\n";
        return 0;  // a harness: the thresholds are reported, not an exit status
    } catch (const std::exception& e) {
        std::cerr << "design_quality_suite: " << e.what() << "\n" << kUsage;
        return 2;
    }
}
