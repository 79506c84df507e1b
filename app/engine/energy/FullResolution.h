#pragma once
// The full-resolution shapes of a configuration φ (the optimisation works on proxies):
// what the merge, the exports and the pictures use.
#include "energy/Configuration.h"
#include "energy/DesignProblem.h"
#include "pluginhost/PluginHost.h"

namespace zm {

/// The placed full-resolution animal deformed by φ_a (handles and scale, AnimalPlacement.h).
/// Throws PluginError when the deformer fails.
TriangleMesh deformedFullAnimal(const DesignProblem& problem, PluginHost& host, const Configuration& phi);
/// The full-resolution base deformed by φ_b, with its segmentation and annotations.
Shape deformedFullBase(const DesignProblem& problem, const Configuration& phi);

}  // namespace zm
