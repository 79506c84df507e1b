#pragma once
// The energy terms a run used, as the design report records them: every term in order with
// its weight w_t (Eq. 2) and the value of each parameter it declares (defaults filled in), so
// a report says exactly which energy a design minimised.
#include "energy/Configuration.h"
#include "pluginhost/TermParameters.h"

#include <map>
#include <string>
#include <vector>

namespace zm {

class PluginHost;

struct TermSetting {
    std::string id;
    double weight = 1;
    std::map<std::string, double> parameters;  ///< every declared parameter, by name
    bool operator==(const TermSetting&) const = default;
};

/// The settings of `terms` (empty: the host's default terms) under `weights` (a term not
/// listed weighs 1, as in EnergyEvaluator) and `parameters` (the rest at their defaults).
std::vector<TermSetting> termSettings(const PluginHost& host, std::vector<std::string> terms, const EnergyWeights& weights,
                                      const TermParameters& parameters);

}  // namespace zm
