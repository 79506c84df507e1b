#include "TermList.h"

#include "ArgParser.h"

#include "core/Error.h"

#include <algorithm>
#include <sstream>

namespace zm::cli {

std::vector<std::string> parseTermList(const std::string& text, const std::vector<std::string>& defaults) {
    std::vector<std::string> items;
    std::stringstream ss(text);
    for (std::string item; std::getline(ss, item, ',');) {
        if (item.empty() || item == "+" || item == "-")
            throw UsageError("", "option --terms: empty term id in '" + text + "'");
        items.push_back(item);
    }
    if (items.empty()) throw UsageError("", "option --terms: no term given");
    const auto isEdit = [](const std::string& s) { return s[0] == '+' || s[0] == '-'; };
    const auto edits = std::count_if(items.begin(), items.end(), isEdit);
    if (edits == 0) return items;
    if (edits != static_cast<long>(items.size()))
        throw UsageError("", "option --terms: either list the terms or edit the defaults with +id/-id, not both");
    std::vector<std::string> terms = defaults;
    for (const std::string& item : items) {
        const std::string id = item.substr(1);
        const auto at = std::find(terms.begin(), terms.end(), id);
        if (item[0] == '+') {
            if (at == terms.end()) terms.push_back(id);
        } else {
            if (at == terms.end()) throw UsageError("", "option --terms: '" + id + "' is not among the terms to remove it from");
            terms.erase(at);
        }
    }
    if (terms.empty()) throw UsageError("", "option --terms: no term left");
    return terms;
}

std::vector<std::string> termsOption(const ArgParser& p, const PluginHost& host) {
    const std::vector<std::string> defaults = host.defaultEnergyTermIds();
    return p.has("terms") ? parseTermList(p.value("terms"), defaults) : defaults;
}

TermParameters paramOptions(const ArgParser& p, const PluginHost& host, const std::vector<std::string>& terms) {
    TermParameters values;
    for (const std::string& assignment : p.values("param")) {
        try {
            addTermParameter(host, terms, assignment, values);
        } catch (const UsageError& e) {
            throw UsageError("", std::string("option --param: ") + e.what());
        }
    }
    return values;
}

}  // namespace zm::cli
