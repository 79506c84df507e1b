#pragma once
// Per-face colours of a shape for each SceneColorMode. Pure functions (no VTK), so the
// colouring rules are testable without an OpenGL context.
#include "render/SceneTypes.h"

#include "raster/Image.h"
#include "shape/Shape.h"

#include <vector>

namespace zm::render {

/// Colour of a VDR label: restricted zones red, free zones green; a finite distance
/// threshold β gives a lighter shade than β = ∞ so the two are told apart.
Rgba vdrLabelColor(const VdrLabel& label);
Rgba salientColor();
Rgba neutralColor();
/// The merged design result (one colour: it has no segments).
Rgba resultColor();

/// One colour per face of shape.mesh. highlightSegment >= 0 brightens that segment's
/// faces (the segment selected in the Labels table). Unsegmented shapes use the
/// neutral colour in Segments mode.
std::vector<Rgba> faceColors(const Shape& shape, SceneColorMode mode, int highlightSegment = -1);

}  // namespace zm::render
