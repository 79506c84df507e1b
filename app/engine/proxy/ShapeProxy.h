#pragma once
// The proxy of a shape that the optimiser evaluates (a few thousand faces): the mesh
// decimated (MeshDecimation.h), with its segments, per-face VDR overrides and skinning
// weights carried over from the full-resolution shape (AttributeTransfer.h).
#include "shape/Shape.h"

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace zm {

/// One class per distinct (segment, VDR label) of a base's faces: the borders that the base
/// proxy keeps (MeshDecimation.h). Empty for an animal.
std::vector<int> labelBorderClasses(const Shape& full);

/// The proxy of `full` with about `targetFaces` faces (0, or a mesh already that small: the
/// shape itself). LBS weights go to *weightsOut (when given) and are dropped from the proxy's
/// annotations.
std::unique_ptr<Shape> makeProxyShape(const Shape& full, int targetFaces, Eigen::MatrixXd* weightsOut);

}  // namespace zm
