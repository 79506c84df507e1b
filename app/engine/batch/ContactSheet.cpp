#include "batch/ContactSheet.h"

#include "batch/BitmapFont.h"
#include "raster/ShapeRenderer.h"

#include <algorithm>
#include <stdexcept>

namespace zm {
namespace {

constexpr int kScale = 2;                                  // label font scale
constexpr int kLine = (kGlyphHeight + 3) * kScale;         // one label line
constexpr int kFrame = 3, kGap = 6;
constexpr Rgba kInk{25, 25, 25, 255}, kPass{60, 160, 75, 255}, kFail{205, 55, 45, 255}, kPaper{255, 255, 255, 255},
    kFailedTile{215, 215, 215, 255};

void fillRect(Image& img, int x0, int y0, int w, int h, Rgba c) {
    for (int y = std::max(0, y0); y < std::min(img.height(), y0 + h); ++y)
        for (int x = std::max(0, x0); x < std::min(img.width(), x0 + w); ++x) img.setPixel(x, y, c);
}

/// Cuts text to what fits in `width` pixels at kScale.
std::string fitted(const std::string& text, int width) {
    const std::size_t n = static_cast<std::size_t>(std::max(0, width / (kGlyphAdvance * kScale)));
    return text.size() <= n ? text : text.substr(0, n);
}

/// Wraps a message into lines that fit `width`.
std::vector<std::string> wrapped(const std::string& text, int width) {
    const std::size_t n = static_cast<std::size_t>(std::max(1, width / (kGlyphAdvance * kScale)));
    std::vector<std::string> lines;
    for (std::size_t i = 0; i < text.size(); i += n) lines.push_back(text.substr(i, n));
    return lines;
}

}  // namespace

Image renderTilePicture(const TriangleMesh& mesh, const UpAxis& up, int width, int height) {
    RenderOptions o;
    o.width = width;
    o.height = height;
    o.up = up;
    o.colorMode = ColorMode::Single;
    o.baseColor = Rgba{205, 200, 190, 255};
    return renderMeshes({RenderItem{&mesh, o.baseColor, {}}}, o);
}

Image composeContactSheet(const std::vector<SheetTile>& tiles, const std::string& heading, int columns, int tileWidth,
                          int tileHeight) {
    if (columns <= 0 || tileWidth <= 0 || tileHeight <= 0) throw std::invalid_argument("contact sheet: sizes must be positive");
    const int rows = std::max(1, (static_cast<int>(tiles.size()) + columns - 1) / columns);
    const int cellW = tileWidth + 2 * kFrame + kGap, cellH = tileHeight + 2 * kLine + 2 * kFrame + kGap;
    Image sheet(kGap + columns * cellW, kLine + kGap + rows * cellH, kPaper);
    drawText(sheet, kGap, kGap / 2, fitted(heading, sheet.width() - 2 * kGap), kInk, kScale);
    for (std::size_t i = 0; i < tiles.size(); ++i) {
        const SheetTile& t = tiles[i];
        const int x0 = kGap + static_cast<int>(i % columns) * cellW;
        const int y0 = kLine + kGap + static_cast<int>(i / columns) * cellH;
        fillRect(sheet, x0, y0, tileWidth + 2 * kFrame, tileHeight + 2 * kLine + 2 * kFrame, t.passes ? kPass : kFail);
        fillRect(sheet, x0 + kFrame, y0 + kFrame, tileWidth, tileHeight + 2 * kLine, kPaper);
        drawText(sheet, x0 + kFrame + 2, y0 + kFrame + 2, fitted(t.title, tileWidth - 4), kInk, kScale);
        drawText(sheet, x0 + kFrame + 2, y0 + kFrame + 2 + kLine, fitted(t.figures, tileWidth - 4), kInk, kScale);
        const int px = x0 + kFrame, py = y0 + kFrame + 2 * kLine;
        if (t.picture && !t.picture->empty()) {
            const Image& p = *t.picture;
            for (int y = 0; y < std::min(tileHeight, p.height()); ++y)
                for (int x = 0; x < std::min(tileWidth, p.width()); ++x) sheet.setPixel(px + x, py + y, p.pixel(x, y));
        } else {
            fillRect(sheet, px, py, tileWidth, tileHeight, kFailedTile);
            int y = py + 6;
            for (const std::string& line : wrapped("FAILED: " + t.message, tileWidth - 8)) {
                if (y + kLine > py + tileHeight) break;
                drawText(sheet, px + 4, y, line, kFail, kScale);
                y += kLine;
            }
        }
    }
    return sheet;
}

}  // namespace zm
