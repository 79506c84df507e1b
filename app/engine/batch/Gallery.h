#pragma once
// The gallery of a batch: OUT/index.html, a static page (no server, no external assets:
// one file with inline CSS and JS, the pictures by relative path) with a grid of the
// pairs' pictures, sortable by kernel score, energy and each quality figure, each card
// linking to the pair's mesh, report and log; failed pairs show their message.
//
// The sort can be chosen in the page or given in the address: index.html#sort=energy&dir=asc
// (keys: see galleryKeys()). Once every picture has loaded or failed, <body> carries
// data-images-loaded and data-images-failed (counts) and data-sorted (the key), for a
// headless-browser test (tests/batch/test_batch_gallery).
#include "batch/BatchManifest.h"

#include <string>
#include <vector>

namespace zm {

struct GalleryKey {
    std::string id, label;
    bool ascending;  ///< the better end first: true for energy, intrusion, ...
};
/// name, kernelScore, energy, animalKept, salientKept, coincidence, intrusion,
/// standMarginRelative, normalDeviationP90Degrees, newSurfaceFraction, pieces, seconds.
const std::vector<GalleryKey>& galleryKeys();

/// The figure of key `id` of a record (NaN when the record has none, e.g. a failed pair's
/// energy, and for "name"): what the gallery and the studio's Batch dock sort by.
double galleryFigure(const PairRecord& r, const std::string& id);

std::string galleryHtml(const BatchManifest& m, const std::string& title);
/// Writes OUT/index.html atomically. Throws IoError naming the file.
void writeGallery(const std::string& outDir, const BatchManifest& m, const std::string& title = "Zoomorph batch");

}  // namespace zm
