#pragma once
// One base/animal pair of a batch (`zoomorph batch`, docs/batch.md) and where the pairs
// come from: the K best by the graph-kernel ranking of an indexed library (Section 5), or
// an explicit list.
//
// Pairs file (--pairs FILE): one pair per line, "BASE,ANIMAL" (a comma, or else white
// space, between them); blank lines and lines starting with '#' are skipped. Each side is
// what `zoomorph design --base/--animal` accepts: a mesh path (relative paths are taken
// from the file's folder) or a default-library name.
#include "catalog/LibraryIndex.h"

#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace zm {

/// What the library index knows of a shape that has no NAME.shape.json: the role,
/// category and up axis manifest.csv gives it (catalog/Manifest.h). The batch annotates
/// such a shape itself before designing it (batch/AutoAnnotation.h).
struct ManifestLabels {
    std::string shape;   ///< the index's name of the shape ("381", "sub/cow")
    ShapeRole role = ShapeRole::Base;
    std::string category;
    std::string up = "+y";
    bool upKnown = true;  ///< false: '?' in manifest.csv (the annotation suggests an axis)
};

struct BatchPair {
    std::string base, animal;          ///< what `zoomorph design --base/--animal` get (absolute paths)
    std::string baseName, animalName;  ///< short names (library names, or file stems)
    std::string up = "+y";             ///< the base's up axis, for the contact sheet
    double kernelScore = std::numeric_limits<double>::quiet_NaN();  ///< NaN: not ranked
    /// Set for a side labelled by manifest.csv only (from the index; not in the manifest).
    std::optional<ManifestLabels> baseLabels, animalLabels;
    /// The annotation files the batch made for such a side (OUT/.annotations/...), passed to
    /// `zoomorph design` as --base-seg/--base-annotations (--animal-...); empty: the mesh's own.
    std::string baseSegmentation, baseAnnotations, animalSegmentation, animalAnnotations;

    /// "BASE+ANIMAL" with '/' and other characters unsafe in a folder name as '_': the
    /// pair's key in the manifest and its output folder OUT/<name>/.
    std::string name() const;
};

/// The `top` best base/animal pairs of the indexed library by kernel score (ties by name);
/// bases and animals refer to the library's mesh files. Throws IoError when the folder has
/// no index (saying to run `zoomorph library index DIR`), UsageError for top < 1.
std::vector<BatchPair> rankedPairs(const LibraryIndex& index, int top);

/// Reads a pairs file (above). Throws IoError when unreadable, InputError naming the file
/// and line for a malformed line or a file without pairs.
std::vector<BatchPair> readPairsFile(const std::string& path);

/// The labels of an indexed shape that has them from manifest.csv only; nothing otherwise.
std::optional<ManifestLabels> manifestLabels(const IndexedShape& shape);

/// Fills in kernelScore (and up) of pairs whose base and animal names are in the index, and
/// the manifest labels of sides that are the index's mesh files.
void scorePairs(std::vector<BatchPair>& pairs, const LibraryIndex& index);

}  // namespace zm
