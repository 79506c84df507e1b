#pragma once
// The contact sheet of a batch or a quality-suite run: every result in a labelled grid, so
// that a designer sees the whole run at a glance. Each tile is the result mesh rendered
// by the engine's rasteriser (upright along the base's up axis) under a title line and a
// line of figures; the frame is green when the pair meets the per-pair criteria, red
// when not, and a failed pair is a grey tile with its message.
#include "geometry/TriangleMesh.h"
#include "raster/Image.h"
#include "shape/Annotations.h"

#include <optional>
#include <string>
#include <vector>

namespace zm {

struct SheetTile {
    std::string title;             ///< e.g. "12 CHAIR+HORSE"
    std::string figures;           ///< e.g. "KEPT 0.62 COIN 0.20"
    std::optional<Image> picture;  ///< the render; unset for a failed pair
    std::string message;           ///< shown instead of the picture when it is unset
    bool passes = false;           ///< frame colour
};

/// The result mesh as a tile picture (plain grey, three-quarter view, upright along up).
Image renderTilePicture(const TriangleMesh& mesh, const UpAxis& up, int width, int height);

/// Tiles in rows of `columns`, each tileWidth wide and tileHeight + two label lines high,
/// under a heading line. Throws std::invalid_argument for non-positive sizes.
Image composeContactSheet(const std::vector<SheetTile>& tiles, const std::string& heading, int columns, int tileWidth,
                          int tileHeight);

}  // namespace zm
