#pragma once
// The parameter values of a run's energy terms (sdk/Parameters.h), checked against the
// schema each term declares: `zoomorph ... --param TERM.NAME=VALUE` (docs/cli.md) and the
// studio's generated term controls both end here, and the design report records them.
#include "pluginhost/PluginHost.h"

#include <map>
#include <string>
#include <vector>

namespace zm {

/// term id → parameter name → value (Choice: the index into its choices; Boolean: 0 or 1).
using TermParameters = std::map<std::string, std::map<std::string, double>>;

/// A value of `spec` written as text: a number (Real), an integer (Integer), true/false/on/off/
/// 1/0 (Boolean), a choice's name or index (Choice). Throws UsageError naming `what` (e.g.
/// "gash.reach") when the text is not such a value or lies outside [minimum, maximum].
double parseParameterValue(const sdk::ParameterSpec& spec, const std::string& text, const std::string& what);
/// Throws UsageError naming `what` when `value` is not a valid value of `spec` (range,
/// integrality, a choice index).
void checkParameterValue(const sdk::ParameterSpec& spec, double value, const std::string& what);

/// Reads one "TERM.NAME=VALUE" into `into`. Throws UsageError naming the problem: no such
/// term among the loaded plugins, a term that is not among `terms` (the run's terms), no such
/// parameter of the term (the known ones listed), or a bad value.
void addTermParameter(const PluginHost& host, const std::vector<std::string>& terms, const std::string& assignment,
                      TermParameters& into);
/// Checks every value against the loaded terms' schemas (as addTermParameter does).
void checkTermParameters(const PluginHost& host, const std::vector<std::string>& terms, const TermParameters& values);

/// Every declared parameter of `termId` with its value in the run: `values`' or the default.
std::map<std::string, double> completeParameters(const PluginHost& host, const std::string& termId,
                                                 const TermParameters& values);

}  // namespace zm
