#include "batch/BatchSheet.h"

#include "batch/ContactSheet.h"
#include "io/MeshIO.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace fs = std::filesystem;

namespace zm {

namespace {
constexpr int kTileW = 240, kTileH = 180;

std::string upper(std::string s) {
    for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return s;
}

bool passes(const DesignQuality& q) { return q.closed && q.manifold && q.pieces == 1 && q.stands && q.intrusion <= 0.001; }

SheetTile tileFor(const PairRecord& r, int number, const std::string& outDir) {
    SheetTile t;
    t.title = std::to_string(number) + " " + upper(r.pair.name());
    if (r.status != PairRecord::Status::Done) {
        t.message = upper(r.status == PairRecord::Status::Pending ? std::string("not run yet") : r.error);
        return t;
    }
    const DesignQuality& q = r.quality;
    t.passes = passes(q);
    char figures[96];
    std::snprintf(figures, sizeof figures, "K%.2f C%.2f E%.3g%s%s", q.animalKept, q.coincidence, r.energy,
                  q.stands ? "" : " TIPS", q.pieces == 1 ? "" : (" P" + std::to_string(q.pieces)).c_str());
    t.figures = figures;
    try {
        t.picture = renderTilePicture(readMesh((fs::path(outDir) / r.mesh).string()), UpAxis::parse(r.pair.up), kTileW, kTileH);
    } catch (const std::exception& e) {
        t.message = upper(std::string("no picture: ") + e.what());
    }
    return t;
}
}  // namespace

Image batchContactSheet(const BatchManifest& m, const std::string& outDir, int maxTiles) {
    std::vector<SheetTile> tiles;
    const int n = std::min<int>(maxTiles, static_cast<int>(m.records.size()));
    for (int i = 0; i < n; ++i) tiles.push_back(tileFor(m.records[static_cast<std::size_t>(i)], i + 1, outDir));
    std::string heading = "ZOOMORPH BATCH: " + std::to_string(m.count(PairRecord::Status::Done)) + " DONE, " +
                          std::to_string(m.count(PairRecord::Status::Failed)) + " FAILED";
    if (n < static_cast<int>(m.records.size()))
        heading += " (FIRST " + std::to_string(n) + " OF " + std::to_string(m.records.size()) + ")";
    const int columns = std::clamp(static_cast<int>(std::ceil(std::sqrt(std::max(1, n)))), 1, 10);
    return composeContactSheet(tiles, heading, columns, kTileW, kTileH);
}

std::string writeContactSheet(const std::string& outDir, const BatchManifest& m, int maxTiles) {
    const std::string path = (fs::path(outDir) / "contact-sheet.png").string();
    batchContactSheet(m, outDir, maxTiles).writePng(path);
    return path;
}

}  // namespace zm
