#pragma once
// The contact sheet of a batch, OUT/contact-sheet.png: every pair's result in one labelled
// grid (batch/ContactSheet.h, the same sheet as the design-quality suite's), in manifest
// order, at most `maxTiles` of them (the rest are named in the heading). A tile's frame is
// green when the design is closed, manifold, one piece, standing and intrudes at most
// 0.1 %; failed pairs are grey tiles with their message.
#include "batch/BatchManifest.h"
#include "raster/Image.h"

#include <string>

namespace zm {

inline constexpr int kSheetMaxTiles = 240;

Image batchContactSheet(const BatchManifest& m, const std::string& outDir, int maxTiles = kSheetMaxTiles);
/// Writes OUT/contact-sheet.png atomically; returns its path. Throws IoError naming it.
std::string writeContactSheet(const std::string& outDir, const BatchManifest& m, int maxTiles = kSheetMaxTiles);

}  // namespace zm
