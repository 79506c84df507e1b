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
#include <string>
#include <vector>

namespace zm {

struct BatchPair {
    std::string base, animal;          ///< what `zoomorph design --base/--animal` get (absolute paths)
    std::string baseName, animalName;  ///< short names (library names, or file stems)
    std::string up = "+y";             ///< the base's up axis, for the contact sheet
    double kernelScore = std::numeric_limits<double>::quiet_NaN();  ///< NaN: not ranked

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

/// Fills in kernelScore (and up) of pairs whose base and animal names are in the index.
void scorePairs(std::vector<BatchPair>& pairs, const LibraryIndex& index);

}  // namespace zm
