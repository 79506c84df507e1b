#include "pluginhost/PluginManifest.h"

#include "core/Error.h"
#include "core/Quoted.h"
#include "io/AtomicFile.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <set>

namespace zm {

SdkVersion SdkVersion::parse(const std::string& text) {
    SdkVersion v;
    std::size_t dot = text.find('.');
    try {
        std::size_t used = 0;
        v.major = std::stoi(text.substr(0, dot), &used);
        if (used != (dot == std::string::npos ? text.size() : dot)) throw std::invalid_argument(text);
        if (dot != std::string::npos) {
            const std::string rest = text.substr(dot + 1);
            v.minor = std::stoi(rest, &used);
            if (used != rest.size()) throw std::invalid_argument(text);
        }
    } catch (const std::exception&) {
        throw InputError("", "invalid SDK version '" + text + "' (expected MAJOR.MINOR)");
    }
    if (v.major < 0 || v.minor < 0) throw InputError("", "invalid SDK version '" + text + "'");
    return v;
}

std::string PluginManifest::libraryPath() const {
    return (std::filesystem::path(path).parent_path() / library).string();
}

std::string PluginManifest::incompatibility(const SdkVersion& host) const {
    if (host < sdkMin || host > sdkMax)
        return "needs SDK " + sdkMin.toString() + " to " + sdkMax.toString() + ", this Zoomorph has SDK " +
               host.toString();
    if (sdkMin.major != host.major)
        return "built for SDK major version " + std::to_string(sdkMin.major) + ", this Zoomorph has " +
               std::to_string(host.major);
    return "";
}

namespace {

/// The SDK 1.1 keys of a "provides" entry (TermDescription); only energy terms take them.
TermDescription parseTermDescription(const nlohmann::json& p, const PluginProvides& pr, const std::string& path) {
    static const std::set<std::string> termKeys{"label", "equation", "description", "default-on", "order"};
    const std::string where = "provides: " + pr.kind + " " + quote(pr.id) + ": ";
    for (auto it = p.begin(); it != p.end(); ++it) {
        const std::string& key = it.key();
        if (key == "kind" || key == "id" || key.rfind("x-", 0) == 0) continue;
        if (!termKeys.count(key))
            throw InputError(path, where + "unknown key " + quote(key) +
                                       " (an energy term takes label, equation, description, default-on, order)");
        if (pr.kind != "energy-term")
            throw InputError(path, where + quote(key) + " describes energy terms only");
    }
    TermDescription d;
    auto text = [&](const char* key, std::string& out) {
        auto it = p.find(key);
        if (it == p.end()) return;
        if (!it->is_string()) throw InputError(path, where + "\"" + key + "\" must be a string");
        out = it->get<std::string>();
    };
    text("label", d.label);
    text("equation", d.equation);
    text("description", d.description);
    if (auto it = p.find("default-on"); it != p.end()) {
        if (!it->is_boolean()) throw InputError(path, where + "\"default-on\" must be true or false");
        d.defaultOn = it->get<bool>();
    }
    if (auto it = p.find("order"); it != p.end()) {
        if (!it->is_number_integer())
            throw InputError(path, where + "\"order\" must be an integer (got " + it->dump() + ")");
        const double order = it->get<double>();  // exact within the limit; beyond it, only compared
        if (order < -TermDescription::kOrderLimit || order > TermDescription::kOrderLimit)
            throw InputError(path, where + "\"order\" must lie in [-" + std::to_string(TermDescription::kOrderLimit) +
                                       ", " + std::to_string(TermDescription::kOrderLimit) + "] (got " +
                                       it->dump() + ")");
        d.order = static_cast<int>(order);
    }
    return d;
}

}  // namespace

PluginManifest parsePluginManifest(const std::string& text, const std::string& path) {
    using nlohmann::json;
    json j;
    try {
        j = json::parse(text);
    } catch (const json::exception& e) {  // parse_error, and out_of_range for numbers like 1e999
        throw InputError(path, std::string("invalid JSON in plugin manifest (") + e.what() + ")");
    }
    if (!j.is_object()) throw InputError(path, "plugin manifest must be a JSON object");
    static const std::set<std::string> known{"id", "name", "version", "description", "library", "sdk", "provides"};
    for (auto it = j.begin(); it != j.end(); ++it)
        if (!known.count(it.key()) && it.key().rfind("x-", 0) != 0)
            throw InputError(path, "unknown key " + quote(it.key()) + " in plugin manifest");
    auto str = [&](const json& o, const char* key, bool required, const std::string& where) {
        auto it = o.find(key);
        if (it == o.end()) {
            if (required) throw InputError(path, where + "missing required key \"" + key + "\"");
            return std::string();
        }
        if (!it->is_string()) throw InputError(path, where + "\"" + key + "\" must be a string");
        return it->get<std::string>();
    };
    PluginManifest m;
    m.path = path;
    m.id = str(j, "id", true, "");
    m.name = str(j, "name", false, "");
    if (m.name.empty()) m.name = m.id;
    m.version = str(j, "version", true, "");
    m.description = str(j, "description", false, "");
    m.library = str(j, "library", true, "");
    if (m.library.find('/') != std::string::npos || m.library.find('\\') != std::string::npos)
        throw InputError(path, "\"library\" must be a file name beside the manifest, not a path");
    auto sdk = j.find("sdk");
    if (sdk == j.end() || !sdk->is_object()) throw InputError(path, "missing \"sdk\": {\"min\": ..., \"max\": ...}");
    try {
        m.sdkMin = SdkVersion::parse(str(*sdk, "min", true, "sdk: "));
        m.sdkMax = SdkVersion::parse(str(*sdk, "max", true, "sdk: "));
    } catch (const InputError& e) {
        if (!e.file().empty()) throw;
        throw InputError(path, std::string("sdk: ") + e.what());
    }
    if (m.sdkMax < m.sdkMin) throw InputError(path, "sdk: max is lower than min");
    auto provides = j.find("provides");
    if (provides == j.end() || !provides->is_array() || provides->empty())
        throw InputError(path, "\"provides\" must list what the plugin provides");
    for (const json& p : *provides) {
        if (!p.is_object()) throw InputError(path, "provides: entries must be objects");
        PluginProvides pr{str(p, "kind", true, "provides: "), str(p, "id", true, "provides: "), {}};
        if (pr.kind != "energy-term" && pr.kind != "animal-deformer")
            throw InputError(path, "provides: unknown kind " + quote(pr.kind) + " (expected energy-term or animal-deformer)");
        if (pr.id.empty()) throw InputError(path, "provides: \"id\" must not be empty");
        pr.term = parseTermDescription(p, pr, path);
        m.provides.push_back(pr);
    }
    return m;
}

PluginManifest readPluginManifest(const std::string& path) {
    return parsePluginManifest(readFileToString(path), path);
}

}  // namespace zm
