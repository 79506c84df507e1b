// `zoomorph plugins [--json] [--path DIR ...]`
// Lists every plugin manifest found on the search paths with its status: loaded, refused
// (incompatible, checked before loading), failed (could not load/register) or disabled;
// then the energy terms as their manifests describe them, with the parameters each declares
// (what --param TERM.NAME=VALUE accepts).
#include "ArgParser.h"
#include "Commands.h"

#include "core/Error.h"
#include "pluginhost/PluginHost.h"

#include <nlohmann/json.hpp>

#include <iostream>

namespace zm::cli {

namespace {
const char* typeName(sdk::ParameterSpec::Type t) {
    switch (t) {
        case sdk::ParameterSpec::Type::Real: return "real";
        case sdk::ParameterSpec::Type::Integer: return "integer";
        case sdk::ParameterSpec::Type::Boolean: return "boolean";
        case sdk::ParameterSpec::Type::Choice: return "choice";
    }
    return "?";
}

nlohmann::ordered_json termsJson(const PluginHost& host) {
    auto list = nlohmann::ordered_json::array();
    for (const EnergyTermInfo& t : host.energyTerms()) {
        auto parameters = nlohmann::ordered_json::array();
        for (const sdk::ParameterSpec& s : t.parameters)
            parameters.push_back({{"name", s.name}, {"label", s.label}, {"type", typeName(s.type)}, {"default", s.defaultValue},
                                  {"minimum", s.minimum}, {"maximum", s.maximum}, {"choices", s.choices}, {"help", s.help}});
        list.push_back({{"id", t.id}, {"plugin", t.pluginId}, {"label", t.label}, {"equation", t.description.equation},
                        {"description", t.description.description}, {"defaultOn", t.description.defaultOn},
                        {"order", t.description.order}, {"parameters", parameters}});
    }
    return list;
}

void printTerms(const PluginHost& host) {
    std::cout << "energy terms (* = on by default):\n";
    for (const EnergyTermInfo& t : host.energyTerms()) {
        std::cout << (t.description.defaultOn ? "  * " : "    ") << t.id << "\t" << t.label;
        if (!t.description.equation.empty()) std::cout << " (" << t.description.equation << ")";
        std::cout << "\n";
        for (const sdk::ParameterSpec& s : t.parameters) {
            std::cout << "        --param " << t.id << "." << s.name << "=" << typeName(s.type) << " (default " << s.defaultValue;
            if (s.type == sdk::ParameterSpec::Type::Choice) {
                std::cout << "; choices";
                for (const std::string& c : s.choices) std::cout << " " << c;
            } else if (s.type != sdk::ParameterSpec::Type::Boolean) {
                std::cout << ", range [" << s.minimum << ", " << s.maximum << "]";
            }
            std::cout << ")\n";
        }
    }
}
}  // namespace

int runPlugins(const Args& args) {
    ArgParser p;
    p.flag("json").option("path", true);
    p.parse(args);
    if (!p.positionals().empty()) throw UsageError("", "usage: zoomorph plugins [--json] [--path DIR]...");
    std::vector<std::string> paths = PluginHost::defaultSearchPaths(PluginHost::executableDir());
    for (const std::string& extra : p.values("path")) paths.push_back(extra);
    PluginHost host;
    host.loadFrom(paths);
    if (p.has("json")) {
        nlohmann::ordered_json j;
        j["searchPaths"] = paths;
        auto& list = j["plugins"] = nlohmann::ordered_json::array();
        for (const PluginRecord& r : host.plugins())
            list.push_back({{"id", r.manifest.id}, {"name", r.manifest.name}, {"version", r.manifest.version},
                            {"manifest", r.manifest.path}, {"status", toString(r.status)}, {"message", r.message},
                            {"energyTerms", r.energyTerms}, {"deformers", r.deformers}});
        j["terms"] = termsJson(host);
        std::cout << j.dump(2) << "\n";
        return kExitOk;
    }
    std::cout << "search paths:\n";
    for (const auto& path : paths) std::cout << "  " << path << "\n";
    if (host.plugins().empty()) std::cout << "no plugins found\n";
    for (const PluginRecord& r : host.plugins()) {
        std::cout << toString(r.status) << "\t" << (r.manifest.id.empty() ? r.manifest.path : r.manifest.id);
        if (!r.manifest.version.empty()) std::cout << " " << r.manifest.version;
        for (const auto& t : r.energyTerms) std::cout << "  [energy-term " << t << "]";
        for (const auto& d : r.deformers) std::cout << "  [deformer " << d << "]";
        if (!r.message.empty()) std::cout << "\n\t" << r.message;
        std::cout << "\n";
    }
    printTerms(host);
    return kExitOk;
}

}  // namespace zm::cli
