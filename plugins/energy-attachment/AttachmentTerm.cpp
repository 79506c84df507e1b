#include "AttachmentTerm.h"

#include <vector>

namespace zm::plugins {

sdk::ParameterSchema AttachmentTerm::parameters() const {
    using Type = sdk::ParameterSpec::Type;
    return {
        {"penalty", "Penalty", "Value of the term when the whole animal is detached or has vanished.",
         Type::Real, 5.0, 0.0, 1000.0, {}},
        {"contact-distance", "Contact distance",
         "A free animal part within this fraction of the scene diagonal of the base counts as attached.",
         Type::Real, 0.005, 0.0, 0.5, {}},
        {"min-kept", "Minimum kept fraction",
         "Below this fraction of the animal's vertices in free zones, the animal counts as vanished.",
         Type::Real, 0.1, 0.0, 1.0, {}},
        {"buried-depth", "Buried depth",
         "An animal vertex inside the base counts as buried (not shown) when it is deeper than this fraction "
         "of the scene diagonal: a surface lying on the base's surface is shown.",
         Type::Real, 0.01, 0.0, 0.5, {}},
        {"hidden-weight", "Hidden animal weight",
         "Weight of the fraction of the animal's surface that the result will not show: carved away by "
         "a restricted zone or buried inside the base.",
         Type::Real, 1.0, 0.0, 100.0, {}},
    };
}

double AttachmentTerm::evaluate(sdk::EvaluationContext& context, const sdk::ParameterValues& params) {
    const auto zones = context.animalVertexZones();
    const auto inside = context.animalVertexInsideBase();
    const auto distance = context.animalDistanceToBase();
    const sdk::Adjacency adjacency = context.animalVertexNeighbours();
    const double penalty = params.get("penalty", 5.0);
    const double contact = params.get("contact-distance", 0.005) * context.sceneDiagonal();
    const std::size_t n = zones.size;
    if (n == 0) return 0;
    std::vector<int> component(n, -1);
    std::vector<int> stack;
    const double buried = params.get("buried-depth", 0.01) * context.sceneDiagonal();
    std::size_t freeCount = 0, detached = 0, shown = 0;
    for (std::size_t v = 0; v < n; ++v) shown += zones[v] >= 0 && (!inside[v] || distance[v] <= buried);
    for (std::size_t seed = 0; seed < n; ++seed) {
        if (zones[seed] < 0 || component[seed] >= 0) continue;
        // Flood fill one free component, noting whether it touches the base.
        bool attached = false;
        std::size_t size = 0;
        stack.assign(1, static_cast<int>(seed));
        component[seed] = static_cast<int>(seed);
        while (!stack.empty()) {
            const int v = stack.back();
            stack.pop_back();
            ++size;
            attached = attached || inside[v] || distance[v] <= contact;
            for (int k = adjacency.offsets[v]; k < adjacency.offsets[v + 1]; ++k) {
                const int w = adjacency.indices[k];
                if (zones[w] >= 0 && component[w] < 0) {
                    component[w] = static_cast<int>(seed);
                    stack.push_back(w);
                }
            }
        }
        freeCount += size;
        if (!attached) detached += size;
    }
    const double hidden = params.get("hidden-weight", 1.0) * (1.0 - static_cast<double>(shown) / static_cast<double>(n));
    if (static_cast<double>(freeCount) < params.get("min-kept", 0.1) * static_cast<double>(n)) return penalty + hidden;
    return penalty * static_cast<double>(detached) / static_cast<double>(n) + hidden;
}

}  // namespace zm::plugins
