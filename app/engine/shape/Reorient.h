#pragma once
// Reorientation of shapes. Many benchmark models lie on their side (manifest.csv marks
// them); the pipeline assumes upright shapes (paper Section 4), so a shape is rotated
// until its up axis is +y, skeleton joints included.
#include "shape/Shape.h"

#include <Eigen/Geometry>

namespace zm {

/// The proper rotation (det = +1) taking `from` onto `to` (both unit axes).
Eigen::Matrix3d rotationBetweenAxes(const UpAxis& from, const UpAxis& to);

/// Rotates mesh and skeleton about the bounding-box centre; keeps the mesh's winding
/// outward (rotations never flip it).
void rotateShape(Shape& shape, const Eigen::Matrix3d& rotation);

/// Rotates so that the axis `currentUp` becomes +y, and records "+y" as the up axis.
void makeUpright(Shape& shape, const UpAxis& currentUp);

/// What a rotation of `shape` leaves as it was and the user should check, or empty. A plugin
/// deformer's block (PluginDeformerSpec) is opaque to the engine: an axis or a position in it
/// is not rotated with the mesh (SDK 1.3 has no hook for that), so it is named here.
std::string rotationCaveat(const Shape& shape);

/// Parses a rotation given as "AXIS:DEGREES" (e.g. "x:90") or "FROM>TO" (e.g. "+z>+y").
Eigen::Matrix3d parseRotation(const std::string& text);

}  // namespace zm
