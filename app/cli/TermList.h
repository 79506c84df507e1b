#pragma once
// --terms LIST of `zoomorph energy`, `design`, `search` and `refine` (docs/cli.md):
//   "registration,gash"      exactly these terms;
//   "+stability"             the default terms (the loaded plugins' default-on terms,
//                            PluginHost::defaultEnergyTermIds) and stability;
//   "-attachment,+stability" the defaults without attachment, with stability.
// Items are either all plain or all +/-; a mixture is refused. Unknown ids are refused
// later, by the EnergyEvaluator, with the list of loaded terms.
#include "pluginhost/TermParameters.h"

#include <string>
#include <vector>

namespace zm::cli {

class ArgParser;

/// Throws UsageError for an empty item, a mixture, removing a term that is not a default
/// or a list that ends up empty.
std::vector<std::string> parseTermList(const std::string& text, const std::vector<std::string>& defaults);

/// The run's terms from --terms against the host's default terms (the defaults without it).
std::vector<std::string> termsOption(const ArgParser& p, const PluginHost& host);
/// Every --param TERM.NAME=VALUE, checked against the terms' schemas (pluginhost/TermParameters.h);
/// throws UsageError "option --param: ..." naming the unknown term, parameter or bad value.
TermParameters paramOptions(const ArgParser& p, const PluginHost& host, const std::vector<std::string>& terms);

}  // namespace zm::cli
