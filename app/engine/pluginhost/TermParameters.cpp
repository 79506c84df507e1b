#include "pluginhost/TermParameters.h"

#include "core/Error.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace zm {

namespace {

std::string numberText(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

std::string joined(const std::vector<std::string>& items) {
    std::string s;
    for (const std::string& i : items) s += (s.empty() ? "" : ", ") + i;
    return s.empty() ? "none" : s;
}

const sdk::ParameterSpec* findSpec(const EnergyTermInfo& term, const std::string& name) {
    for (const sdk::ParameterSpec& p : term.parameters)
        if (p.name == name) return &p;
    return nullptr;
}

/// The term of `id` among the loaded ones and the run's; throws naming the problem.
const EnergyTermInfo& runTerm(const PluginHost& host, const std::vector<std::string>& terms, const std::string& id) {
    const EnergyTermInfo* term = host.energyTerm(id);
    if (!term) {
        std::vector<std::string> loaded;
        for (const EnergyTermInfo& t : host.energyTerms()) loaded.push_back(t.id);
        throw UsageError("", "no energy term '" + id + "' (loaded: " + joined(loaded) + ")");
    }
    if (std::find(terms.begin(), terms.end(), id) == terms.end())
        throw UsageError("", "energy term '" + id + "' is not among this run's terms (add it with --terms +" + id + ")");
    return *term;
}

const sdk::ParameterSpec& termSpec(const EnergyTermInfo& term, const std::string& name) {
    if (const sdk::ParameterSpec* spec = findSpec(term, name)) return *spec;
    std::vector<std::string> names;
    for (const sdk::ParameterSpec& p : term.parameters) names.push_back(p.name);
    throw UsageError("", "energy term '" + term.id + "' has no parameter '" + name + "' (it has: " + joined(names) + ")");
}

}  // namespace

void checkParameterValue(const sdk::ParameterSpec& spec, double value, const std::string& what) {
    using Type = sdk::ParameterSpec::Type;
    if (!std::isfinite(value)) throw UsageError("", what + ": the value must be a finite number");
    switch (spec.type) {
        case Type::Real:
        case Type::Integer:
            if (spec.type == Type::Integer && value != std::round(value))
                throw UsageError("", what + ": " + numberText(value) + " is not an integer");
            if (value < spec.minimum || value > spec.maximum)
                throw UsageError("", what + ": " + numberText(value) + " is out of range [" + numberText(spec.minimum) + ", " +
                                         numberText(spec.maximum) + "]");
            return;
        case Type::Boolean:
            if (value != 0 && value != 1) throw UsageError("", what + ": a boolean is 0 or 1, not " + numberText(value));
            return;
        case Type::Choice:
            if (value != std::round(value) || value < 0 || value >= static_cast<double>(spec.choices.size()))
                throw UsageError("", what + ": " + numberText(value) + " is not a choice (one of " + joined(spec.choices) + ")");
            return;
    }
}

double parseParameterValue(const sdk::ParameterSpec& spec, const std::string& text, const std::string& what) {
    using Type = sdk::ParameterSpec::Type;
    if (spec.type == Type::Boolean) {
        if (text == "true" || text == "on" || text == "1") return 1;
        if (text == "false" || text == "off" || text == "0") return 0;
        throw UsageError("", what + ": '" + text + "' is not a boolean (true, false, on, off, 1, 0)");
    }
    if (spec.type == Type::Choice) {
        const auto at = std::find(spec.choices.begin(), spec.choices.end(), text);
        if (at != spec.choices.end()) return static_cast<double>(at - spec.choices.begin());
    }
    double value = 0;
    try {
        std::size_t used = 0;
        value = std::stod(text, &used);
        if (used != text.size()) throw std::invalid_argument(text);
    } catch (const std::exception&) {
        if (spec.type == Type::Choice)
            throw UsageError("", what + ": '" + text + "' is not a choice (one of " + joined(spec.choices) + ")");
        throw UsageError("", what + ": '" + text + "' is not a number");
    }
    checkParameterValue(spec, value, what);
    return value;
}

void addTermParameter(const PluginHost& host, const std::vector<std::string>& terms, const std::string& assignment,
                      TermParameters& into) {
    const std::size_t eq = assignment.find('=');
    const std::size_t dot = assignment.find('.');
    if (eq == std::string::npos || dot == std::string::npos || dot > eq || dot == 0 || dot + 1 == eq || eq + 1 == assignment.size())
        throw UsageError("", "'" + assignment + "' is not TERM.NAME=VALUE");
    const std::string id = assignment.substr(0, dot), name = assignment.substr(dot + 1, eq - dot - 1);
    const EnergyTermInfo& term = runTerm(host, terms, id);
    const sdk::ParameterSpec& spec = termSpec(term, name);
    into[id][name] = parseParameterValue(spec, assignment.substr(eq + 1), id + "." + name);
}

void checkTermParameters(const PluginHost& host, const std::vector<std::string>& terms, const TermParameters& values) {
    for (const auto& [id, byName] : values) {
        const EnergyTermInfo& term = runTerm(host, terms, id);
        for (const auto& [name, value] : byName) checkParameterValue(termSpec(term, name), value, id + "." + name);
    }
}

std::map<std::string, double> completeParameters(const PluginHost& host, const std::string& termId,
                                                 const TermParameters& values) {
    std::map<std::string, double> out;
    const EnergyTermInfo* term = host.energyTerm(termId);
    if (term)
        for (const sdk::ParameterSpec& p : term->parameters) out[p.name] = p.defaultValue;
    if (auto it = values.find(termId); it != values.end())
        for (const auto& [name, value] : it->second) out[name] = value;
    return out;
}

}  // namespace zm
