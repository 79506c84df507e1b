#include "GashTerm.h"

namespace zm::plugins {

std::vector<char> gashVertices(sdk::EvaluationContext& context) {
    const auto zones = context.animalVertexZones();
    const auto inside = context.animalVertexInsideBase();
    const sdk::Adjacency adj = context.animalVertexNeighbours();
    std::vector<char> gash(zones.size, 0);
    for (std::size_t m = 0; m < zones.size; ++m) {
        if (zones[m] != 1 || inside[m]) continue;  // m: free and outside the base
        for (int k = adj.offsets[m]; k < adj.offsets[m + 1]; ++k) {
            const int n = adj.indices[k];
            if (zones[n] == -1 && !inside[n]) {  // n: restricted and outside
                gash[m] = 1;
                break;
            }
        }
    }
    return gash;
}

double GashTerm::evaluate(sdk::EvaluationContext& context, const sdk::ParameterValues&) {
    const std::vector<char> gash = gashVertices(context);
    const sdk::MeshView mesh = context.animalDeformed();
    const sdk::Adjacency adj = context.animalVertexNeighbours();
    double length = 0;
    for (std::size_t v = 0; v < gash.size(); ++v) {
        if (!gash[v]) continue;
        for (int k = adj.offsets[v]; k < adj.offsets[v + 1]; ++k) {
            const int w = adj.indices[k];
            if (w > static_cast<int>(v) && gash[w]) length += (mesh.vertices[v] - mesh.vertices[w]).norm();
        }
    }
    const double kg = context.animalGeodesicDiameter();
    return kg > 0 ? length / kg : length;  // Eq. (7)
}

}  // namespace zm::plugins
