#include "RealShapes.h"

#include "batch/Subprocess.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace zm::suite {
namespace fs = std::filesystem;
namespace {

std::string readText(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    if (!in) throw std::runtime_error(p.string() + ": cannot read");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void writeText(const fs::path& p, const std::string& text) {
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    if (!out || !(out << text)) throw std::runtime_error(p.string() + ": cannot write");
}

std::string stringAt(const nlohmann::json& o, const std::string& key, const std::string& where, bool required = true) {
    if (!o.contains(key)) {
        if (required) throw std::runtime_error(where + "." + key + ": missing");
        return {};
    }
    if (!o[key].is_string()) throw std::runtime_error(where + "." + key + ": expected a string");
    return o[key].get<std::string>();
}

void run(const std::vector<std::string>& argv, const fs::path& log, const std::string& shape) {
    const ProcessResult r = runProcess(argv, log.string(), 900);
    if (r.exitCode != 0)
        throw std::runtime_error("preparing " + shape + ": `" + argv[1] + "` failed (exit " + std::to_string(r.exitCode) +
                                 "): " + lastMessageLine(log.string()) + " (see " + log.string() + ")");
}

/// A copy, not a link: the commands that write sidecars in place must never write
/// through a link into ../shared.
void copyFile(const fs::path& from, const fs::path& to) {
    std::error_code ec;
    fs::copy_file(from, to, fs::copy_options::overwrite_existing, ec);
    if (ec) throw std::runtime_error(to.string() + ": cannot copy " + from.string() + " (" + ec.message() + ")");
}

}  // namespace

SuiteDefinition readSuiteDefinition(const fs::path& file) {
    const std::string where = file.string();
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(readText(file));
    } catch (const nlohmann::json::parse_error& e) {
        throw std::runtime_error(where + ": not JSON (" + e.what() + ")");
    }
    if (!j.is_object() || j.value("format", "") != "zoomorph-quality-suite")
        throw std::runtime_error(where + ": expected an object with \"format\": \"zoomorph-quality-suite\"");
    if (!j.contains("shapes") || !j["shapes"].is_object()) throw std::runtime_error(where + ": shapes: expected an object");
    SuiteDefinition d;
    for (const auto& [name, o] : j["shapes"].items()) {
        const std::string at = where + ": shapes." + name;
        if (!o.is_object()) throw std::runtime_error(at + ": expected an object");
        RealShape s;
        s.name = name;
        s.mesh = stringAt(o, "mesh", at);
        s.seg = stringAt(o, "seg", at);
        s.role = stringAt(o, "role", at);
        s.up = stringAt(o, "up", at, false);
        if (s.role != "base" && s.role != "animal") throw std::runtime_error(at + ".role: expected \"base\" or \"animal\"");
        for (const auto& [key, v] : o.items())
            if (key != "mesh" && key != "seg" && key != "role" && key != "up" && key.rfind("x-", 0) != 0)
                throw std::runtime_error(at + ": unknown key \"" + key + "\"");
        d.shapes[name] = s;
    }
    if (!j.contains("pairs") || !j["pairs"].is_array()) throw std::runtime_error(where + ": pairs: expected an array");
    for (std::size_t i = 0; i < j["pairs"].size(); ++i) {
        const auto& p = j["pairs"][i];
        const std::string at = where + ": pairs[" + std::to_string(i) + "]";
        if (!p.is_array() || p.size() != 2 || !p[0].is_string() || !p[1].is_string())
            throw std::runtime_error(at + ": expected [\"BASE\", \"ANIMAL\"]");
        const std::string b = p[0], a = p[1];
        for (const auto& [name, role] : {std::pair{b, "base"}, std::pair{a, "animal"}}) {
            if (!d.shapes.count(name)) throw std::runtime_error(at + ": unknown shape \"" + name + "\"");
            if (d.shapes[name].role != role) throw std::runtime_error(at + ": \"" + name + "\" is not a " + role);
        }
        d.pairs.emplace_back(b, a);
    }
    return d;
}

std::string prepareRealShape(const RealShape& s, const fs::path& dataDir, const fs::path& pairsDir, const fs::path& cacheDir,
                             const std::string& zoomorph) {
    const fs::path mesh = dataDir / s.mesh, seg = dataDir / s.seg, annotations = pairsDir / (s.name + ".shape.json");
    for (const fs::path& p : {mesh, seg, annotations})
        if (!fs::exists(p)) throw std::runtime_error("preparing " + s.name + ": " + p.string() + " does not exist");
    const fs::path dir = cacheDir / s.name;
    const bool reorient = !s.up.empty() && s.up != "+y";
    const std::string ext = reorient ? ".ply" : mesh.extension().string();
    const fs::path out = dir / (s.name + ext);
    // The stamp: everything the folder is made from (the annotations by content).
    nlohmann::ordered_json stamp = {{"mesh", fs::absolute(mesh).string()}, {"seg", fs::absolute(seg).string()},
                                    {"up", s.up}, {"role", s.role}, {"annotations", readText(annotations)},
                                    {"zoomorph", fs::last_write_time(zoomorph).time_since_epoch().count()}};
    const fs::path stampFile = dir / "stamp.json";
    if (fs::exists(stampFile) && fs::exists(out) && readText(stampFile) == stamp.dump(1)) return out.string();

    std::error_code ec;
    fs::remove_all(dir, ec);
    fs::create_directories(dir, ec);
    if (ec) throw std::runtime_error(dir.string() + ": cannot create (" + ec.message() + ")");
    const fs::path log = dir / "prepare.log";
    if (!reorient) {
        copyFile(mesh, out);
        copyFile(seg, dir / (s.name + ".seg"));
        writeText(dir / (s.name + ".shape.json"), readText(annotations));
    } else {
        run({zoomorph, "reorient", mesh.string(), "--seg", seg.string(), "--annotations", annotations.string(), "--up", s.up,
             "-o", out.string()},
            log, s.name);
    }
    if (s.role == "animal")
        run({zoomorph, "annotate", out.string(), "--role", "animal", "--up", "+y", "--keep-segmentation", "--force"}, log,
            s.name);
    writeText(stampFile, stamp.dump(1));
    return out.string();
}

}  // namespace zm::suite
