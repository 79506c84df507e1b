#include "run/TermSettings.h"

#include "pluginhost/PluginHost.h"

namespace zm {

std::vector<TermSetting> termSettings(const PluginHost& host, std::vector<std::string> terms, const EnergyWeights& weights,
                                      const TermParameters& parameters) {
    if (terms.empty()) terms = host.defaultEnergyTermIds();
    std::vector<TermSetting> out;
    for (const std::string& id : terms) {
        TermSetting s;
        s.id = id;
        if (auto w = weights.find(id); w != weights.end()) s.weight = w->second;
        s.parameters = completeParameters(host, id, parameters);
        out.push_back(std::move(s));
    }
    return out;
}

}  // namespace zm
