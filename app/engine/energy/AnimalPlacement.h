#pragma once
// The animal's rigid placement outside the deformer: a uniform scale σ
// (Configuration::animalScale) and a turn θ about the base's up axis
// (Configuration::animalTurn), both about the animal's placed centre c.
//
// The deformers bind to the rest animal. A skeleton cannot scale its mesh uniformly without
// stretching every bone, and the LBS solver's shortest-arc start flips bones under a half
// turn (issue 14, point 2), so σ and θ are applied around the deformer:
//     deformed = c + σ R(θ) (deform(u) − c),   u = c + R(θ)ᵀ (h − c) / σ   (h: the handles of φ_a)
// and the animal deformation energy compares against the rest scaled the same way (ARAP is
// invariant to the turn), so a horse shrunk to fit a stool, or turned to face the chair's
// back, costs no deformation energy: its shape is unchanged.
#include "energy/Configuration.h"

#include <Eigen/Core>

#include <vector>

namespace zm {

/// R(θ): the turn of φ about the unit axis `up`.
Eigen::Matrix3d animalTurnRotation(const Configuration& phi, const Vec3& up);
/// The handles the deformer sees: u = c + R(θ)ᵀ (h − c) / σ.
std::vector<Vec3> unplacedHandles(const Configuration& phi, const Vec3& centre, const Vec3& up);
/// p ↦ c + σ R(θ) (p − c) on every point (the deformer's output into the base's frame).
void applyAnimalPlacement(std::vector<Vec3>& points, const Configuration& phi, const Vec3& centre, const Vec3& up);
/// p ↦ c + σ (p − c) on every point.
void scaleAbout(std::vector<Vec3>& points, double sigma, const Vec3& centre);

}  // namespace zm
