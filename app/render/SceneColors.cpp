#include "render/SceneColors.h"

#include "raster/Palette.h"

#include <algorithm>

namespace zm::render {

namespace {
Rgba brighten(Rgba c) {
    auto up = [](std::uint8_t v) { return static_cast<std::uint8_t>(std::min(255, v + (255 - v) / 2 + 20)); };
    return Rgba{up(c.r), up(c.g), up(c.b), c.a};
}
}  // namespace

Rgba vdrLabelColor(const VdrLabel& label) {
    if (label.zone == VdrLabel::Zone::Restricted)
        return label.infinite() ? Rgba{200, 40, 40, 255} : Rgba{235, 110, 100, 255};
    return label.infinite() ? Rgba{60, 160, 70, 255} : Rgba{140, 205, 120, 255};
}

Rgba salientColor() { return Rgba{235, 85, 40, 255}; }
Rgba neutralColor() { return Rgba{190, 190, 195, 255}; }
Rgba resultColor() { return Rgba{214, 168, 112, 255}; }

std::vector<Rgba> faceColors(const Shape& shape, SceneColorMode mode, int highlightSegment) {
    const int n = shape.mesh.faceCount();
    std::vector<Rgba> colors(static_cast<std::size_t>(n), neutralColor());
    const bool segmented = shape.segmented() && static_cast<int>(shape.faceSegments.size()) == n;
    for (int f = 0; f < n; ++f) {
        Rgba c = neutralColor();
        switch (mode) {
            case SceneColorMode::Segments:
                if (segmented) c = paletteColor(shape.faceSegments[static_cast<std::size_t>(f)]);
                break;
            case SceneColorMode::VdrLabels: c = vdrLabelColor(shape.faceLabel(f)); break;
            case SceneColorMode::Salience: c = shape.faceSalient(f) ? salientColor() : neutralColor(); break;
            case SceneColorMode::Plain: break;
        }
        if (highlightSegment >= 0 && segmented && shape.faceSegments[static_cast<std::size_t>(f)] == highlightSegment)
            c = brighten(c);
        colors[static_cast<std::size_t>(f)] = c;
    }
    return colors;
}

}  // namespace zm::render
