#pragma once
// The configuration φ = (φ_a, φ_b) of Section 6.2: how the animal and the base deform
// and sit relative to each other. Serialised as JSON (docs/formats.md, "configuration").
#include "geometry/TriangleMesh.h"

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace zm {

struct Configuration {
    static constexpr int kFormatVersion = 1;
    /// φ_a: positions of the animal deformer's handles (LBS: joints; FFD: lattice points),
    /// in the base's coordinate frame.
    std::vector<Vec3> animalHandles;
    /// Uniform scale σ of the animal about its placed centre (energy/AnimalPlacement.h).
    double animalScale = 1;
    /// Turn θ (radians) of the animal about the base's up axis through its placed centre,
    /// applied outside the deformer like σ (energy/AnimalPlacement.h).
    double animalTurn = 0;
    /// φ_b: the base deformation model's free scale variables (all 1 = undeformed).
    std::vector<double> baseScales;
    /// The correspondence c of Section 7.1: (animal segment id, base segment id) pairs.
    std::vector<std::pair<int, int>> correspondence;
    /// Handles the user pinned (pose constraints, Section 9): their positions are fixed.
    std::vector<int> pinnedHandles;
    /// D_m of Eq. (3) found by the correspondence search (0: unknown), so that a later
    /// refinement of this configuration measures deformation on the same scale.
    double deformationNormalizer = 0;
    /// Informational: which shapes and deformer this configuration belongs to.
    std::string baseName, animalName, deformer;
};

/// Weights w of Eq. (2), by energy-term id; a term without an entry has weight 1.
using EnergyWeights = std::map<std::string, double>;

std::string configurationToJson(const Configuration& c);
/// Throws InputError naming `nameForMessages` and the JSON path.
Configuration parseConfigurationJson(const std::string& text, const std::string& nameForMessages);
Configuration readConfiguration(const std::string& path);
void writeConfiguration(const std::string& path, const Configuration& c);

/// Parses "registration=2,gash=0.5" (CLI --weights). Throws UsageError.
EnergyWeights parseWeights(const std::string& text);

}  // namespace zm
