#pragma once
// The animal's uniform scale σ (Configuration::animalScale) about its placed centre c.
// The deformers bind to the rest animal, and a skeleton cannot scale its mesh uniformly
// without stretching every bone, so σ is applied outside the deformer:
//     deformed = c + σ (deform(u) − c),   u = c + (h − c) / σ   (h: the handles of φ_a)
// and the animal deformation energy compares against the rest scaled the same way, so a
// horse shrunk to fit a stool costs no deformation energy (its shape is unchanged).
#include "energy/Configuration.h"

#include <vector>

namespace zm {

/// The handles the deformer sees: u = c + (h − c) / σ.
std::vector<Vec3> unscaledHandles(const Configuration& phi, const Vec3& centre);
/// p ↦ c + σ (p − c) on every point.
void scaleAbout(std::vector<Vec3>& points, double sigma, const Vec3& centre);

}  // namespace zm
