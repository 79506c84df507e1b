#include "RegistrationTerm.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace zm::plugins {

sdk::ParameterSchema RegistrationTerm::parameters() const {
    using Type = sdk::ParameterSpec::Type;
    return {
        {"sigma-distance", "Distance falloff",
         "σ_v as a fraction of the diagonal of the box enclosing both shapes (paper: 0.25).", Type::Real, 0.25, 0.01,
         2.0, {}},
        {"sigma-normal", "Normal falloff (degrees)",
         "σ_n, the angular falloff between animal normals and the distance gradient (paper: 45°).", Type::Real, 45.0,
         1.0, 180.0, {}},
    };
}

double RegistrationTerm::evaluate(sdk::EvaluationContext& context, const sdk::ParameterValues& params) {
    const auto samples = context.registrationSamples();
    if (samples.empty()) return 0;
    const auto distance = context.animalDistanceToBase();
    const auto gradient = context.animalDistanceGradient();
    const auto normals = context.animalVertexNormals();
    const double sigmaV = params.get("sigma-distance", 0.25) * context.sceneDiagonal();
    const double sigmaN = params.get("sigma-normal", 45.0) * std::numbers::pi / 180.0;
    double closeness = 0, alignment = 0;
    for (int v : samples) {
        const double d = distance[v];
        closeness += std::exp(-(d * d) / (sigmaV * sigmaV));
        const double c = std::clamp(normals[v].dot(gradient[v]), -1.0, 1.0);
        const double angle = std::acos(c);
        alignment += std::exp(-(angle * angle) / (sigmaN * sigmaN));
    }
    const double n = static_cast<double>(samples.size);
    return 2.0 - closeness / n - alignment / n;  // Eq. (5)
}

}  // namespace zm::plugins
