#include "energy/Configuration.h"

#include "core/Error.h"
#include "core/Quoted.h"
#include "io/AtomicFile.h"

#include <nlohmann/json.hpp>

#include <climits>
#include <cmath>
#include <cstdint>
#include <set>
#include <sstream>

namespace zm {
namespace {

/// A JSON integer in [0, INT32_MAX]; nlohmann's get<int>() would silently wrap 4294967296 to 0.
bool isIndex(const nlohmann::json& v) {
    if (v.is_number_unsigned()) return v.get<std::uint64_t>() <= static_cast<std::uint64_t>(INT32_MAX);
    if (v.is_number_integer()) return v.get<std::int64_t>() >= 0 && v.get<std::int64_t>() <= INT32_MAX;
    return false;
}

}  // namespace

std::string configurationToJson(const Configuration& c) {
    nlohmann::ordered_json j;
    j["format"] = "zoomorph-configuration";
    j["version"] = Configuration::kFormatVersion;
    if (!c.baseName.empty()) j["base"] = c.baseName;
    if (!c.animalName.empty()) j["animal"] = c.animalName;
    if (!c.deformer.empty()) j["deformer"] = c.deformer;
    auto& handles = j["animalHandles"] = nlohmann::ordered_json::array();
    for (const Vec3& h : c.animalHandles) handles.push_back({h.x(), h.y(), h.z()});
    if (c.animalScale != 1.0) j["animalScale"] = c.animalScale;
    if (c.animalTurn != 0.0) j["animalTurn"] = c.animalTurn;
    j["baseScales"] = c.baseScales;
    auto& corr = j["correspondence"] = nlohmann::ordered_json::array();
    for (const auto& [a, b] : c.correspondence) corr.push_back({{"animal", a}, {"base", b}});
    j["pinnedHandles"] = c.pinnedHandles;
    if (c.deformationNormalizer > 0) j["deformationNormalizer"] = c.deformationNormalizer;
    return j.dump(2) + "\n";
}

Configuration parseConfigurationJson(const std::string& text, const std::string& name) {
    using nlohmann::json;
    json j;
    try {
        j = json::parse(text);
    } catch (const json::exception& e) {  // parse_error, and out_of_range for numbers like 1e999
        throw InputError(name, std::string("invalid JSON (") + e.what() + ")");
    }
    auto fail = [&](const std::string& path, const std::string& problem) -> void {
        throw InputError(name, path + ": " + problem);
    };
    if (!j.is_object()) throw InputError(name, "a configuration must be a JSON object");
    static const std::set<std::string> known{"format", "version", "base", "animal", "deformer", "animalHandles",
                                             "baseScales", "correspondence", "pinnedHandles",
                                             "deformationNormalizer", "animalScale", "animalTurn"};
    for (auto it = j.begin(); it != j.end(); ++it)
        if (!known.count(it.key()) && it.key().rfind("x-", 0) != 0)
            fail(quote(it.key()), "unknown key");
    if (j.contains("format") && j["format"] != "zoomorph-configuration") fail("format", "expected \"zoomorph-configuration\"");
    if (j.contains("version") && (!isIndex(j["version"]) || j["version"].get<int>() > Configuration::kFormatVersion))
        fail("version", "unsupported configuration version");
    Configuration c;
    for (const char* key : {"base", "animal", "deformer"})
        if (j.contains(key)) {
            if (!j[key].is_string()) fail(key, "expected a string");
            (std::string(key) == "base" ? c.baseName : std::string(key) == "animal" ? c.animalName : c.deformer) =
                j[key].get<std::string>();
        }
    if (j.contains("animalHandles")) {
        const json& h = j["animalHandles"];
        if (!h.is_array()) fail("animalHandles", "expected an array of [x, y, z]");
        for (std::size_t i = 0; i < h.size(); ++i) {
            const json& p = h[i];
            if (!p.is_array() || p.size() != 3 || !p[0].is_number() || !p[1].is_number() || !p[2].is_number())
                fail("animalHandles[" + std::to_string(i) + "]", "expected [x, y, z]");
            Vec3 v(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
            if (!v.allFinite()) fail("animalHandles[" + std::to_string(i) + "]", "non-finite coordinate");
            c.animalHandles.push_back(v);
        }
    }
    if (j.contains("baseScales")) {
        const json& s = j["baseScales"];
        if (!s.is_array()) fail("baseScales", "expected an array of numbers");
        for (std::size_t i = 0; i < s.size(); ++i) {
            if (!s[i].is_number() || !std::isfinite(s[i].get<double>()) || s[i].get<double>() <= 0)
                fail("baseScales[" + std::to_string(i) + "]", "expected a positive number");
            c.baseScales.push_back(s[i].get<double>());
        }
    }
    if (j.contains("correspondence")) {
        const json& s = j["correspondence"];
        if (!s.is_array()) fail("correspondence", "expected an array of {animal, base}");
        for (std::size_t i = 0; i < s.size(); ++i) {
            const json& p = s[i];
            if (!p.is_object() || !p.contains("animal") || !p.contains("base") || !isIndex(p["animal"]) ||
                !isIndex(p["base"]))
                fail("correspondence[" + std::to_string(i) + "]", "expected {\"animal\": id, \"base\": id}");
            c.correspondence.emplace_back(p["animal"].get<int>(), p["base"].get<int>());
        }
    }
    if (j.contains("pinnedHandles")) {
        const json& s = j["pinnedHandles"];
        if (!s.is_array()) fail("pinnedHandles", "expected an array of handle indices");
        for (const json& v : s) {
            if (!isIndex(v)) fail("pinnedHandles", "expected non-negative integers below 2^31");
            c.pinnedHandles.push_back(v.get<int>());
        }
    }
    if (j.contains("animalScale")) {
        const json& d = j["animalScale"];
        if (!d.is_number() || !(d.get<double>() > 0) || !std::isfinite(d.get<double>()))
            fail("animalScale", "expected a positive number");
        c.animalScale = d.get<double>();
    }
    if (j.contains("animalTurn")) {
        const json& d = j["animalTurn"];
        if (!d.is_number() || !std::isfinite(d.get<double>()) || std::abs(d.get<double>()) > 64)
            fail("animalTurn", "expected an angle in radians");
        c.animalTurn = d.get<double>();
    }
    if (j.contains("deformationNormalizer")) {
        const json& d = j["deformationNormalizer"];
        if (!d.is_number() || !(d.get<double>() > 0) || !std::isfinite(d.get<double>()))
            fail("deformationNormalizer", "expected a positive number");
        c.deformationNormalizer = d.get<double>();
    }
    return c;
}

Configuration readConfiguration(const std::string& path) {
    return parseConfigurationJson(readFileToString(path), path);
}

void writeConfiguration(const std::string& path, const Configuration& c) {
    const std::string text = configurationToJson(c);
    writeFileAtomically(path, [&](std::ostream& out) { out << text; });
}

EnergyWeights parseWeights(const std::string& text) {
    EnergyWeights w;
    std::stringstream ss(text);
    for (std::string item; std::getline(ss, item, ',');) {
        const auto eq = item.find('=');
        if (eq == std::string::npos || eq == 0)
            throw UsageError("", "option --weights: '" + item + "' is not TERM=WEIGHT");
        const std::string id = item.substr(0, eq), value = item.substr(eq + 1);
        double v = 0;
        try {
            std::size_t used = 0;
            v = std::stod(value, &used);
            if (used != value.size()) throw std::invalid_argument(value);
        } catch (const std::exception&) {
            throw UsageError("", "option --weights: weight '" + value + "' of " + id + " is not a number");
        }
        if (!std::isfinite(v) || v < 0) throw UsageError("", "option --weights: weight of " + id + " must be a finite number >= 0");
        w[id] = v;
    }
    return w;
}

}  // namespace zm
