#pragma once
// --terms LIST of `zoomorph energy`, `design`, `search` and `refine` (docs/cli.md):
//   "registration,gash"      exactly these terms;
//   "+stability"             the default terms (designEnergyTerms()) and stability;
//   "-attachment,+stability" the defaults without attachment, with stability.
// Items are either all plain or all +/-; a mixture is refused. Unknown ids are refused
// later, by the EnergyEvaluator, with the list of loaded terms.
#include <string>
#include <vector>

namespace zm::cli {

/// Throws UsageError for an empty item, a mixture, removing a term that is not a default
/// or a list that ends up empty.
std::vector<std::string> parseTermList(const std::string& text, const std::vector<std::string>& defaults);

}  // namespace zm::cli
