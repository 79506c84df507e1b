#pragma once
// A 5 x 7 pixel font for the labels of the contact sheet (the engine's rasteriser draws
// meshes, not text). Upper-case letters, digits and + - . : / ( ) % _ = # < > ; lower case
// is drawn as upper case and anything else as a blank.
#include "raster/Image.h"

#include <string>

namespace zm {

inline constexpr int kGlyphWidth = 5, kGlyphHeight = 7, kGlyphAdvance = 6;

/// Draws text with its top-left corner at (x, y), each font pixel scale x scale; clipped
/// to the image. Returns the x after the last glyph.
int drawText(Image& image, int x, int y, const std::string& text, Rgba colour, int scale = 1);

/// Width in pixels of text drawn at scale.
inline int textWidth(const std::string& text, int scale = 1) { return static_cast<int>(text.size()) * kGlyphAdvance * scale; }

}  // namespace zm
