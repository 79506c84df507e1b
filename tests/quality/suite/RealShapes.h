#pragma once
// The real pairs of the suite (tests/quality/pairs/suite.json): benchmark meshes from
// ../shared/data with annotations written for the project (NAME.shape.json beside
// suite.json), made ready for `zoomorph design` in a cache folder at suite time, so that
// nothing derived from ../shared is committed:
//
//   cache/NAME/NAME.off        a copy of the benchmark mesh, or with "up" (the mesh's
//                              up axis as stored) the mesh made upright (+y) by
//                              `zoomorph reorient --up` (NAME.ply then)
//   cache/NAME/NAME.seg        the chosen annotator's segmentation (copied or reoriented)
//   cache/NAME/NAME.shape.json the project's annotations; for animals with the LBS rig
//                              (skeleton + bone-heat weights) `zoomorph annotate
//                              --keep-segmentation` adds (.tgf, -weights.dmat)
//   cache/NAME/stamp.json      what it was made from; a change remakes the folder
//
// suite.json:
//   {"format": "zoomorph-quality-suite", "version": 1,
//    "shapes": {"NAME": {"mesh": "benchmark/101.off", "seg": "benchmark/101_0.seg",
//                        "role": "base"|"animal", "up": "+z" (optional)}, ...},
//    "pairs": [["BASE", "ANIMAL"], ...]}
// with mesh and seg relative to the shared data folder and NAME.shape.json next to
// suite.json.
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace zm::suite {

struct RealShape {
    std::string name, mesh, seg, role, up;  ///< up: empty = already +y
};

struct SuiteDefinition {
    std::map<std::string, RealShape> shapes;
    std::vector<std::pair<std::string, std::string>> pairs;  ///< (base, animal) names
};

/// Throws std::runtime_error naming the file and the key for malformed input, unknown
/// shape names in pairs, or a pair whose roles are not base + animal.
SuiteDefinition readSuiteDefinition(const std::filesystem::path& suiteJson);

/// Makes cache/NAME ready (see above) and returns the mesh path to give `zoomorph design`.
/// Commands run through `zoomorph` with their output in cache/NAME/prepare.log. Throws
/// std::runtime_error naming the shape and the log when a step fails.
std::string prepareRealShape(const RealShape& shape, const std::filesystem::path& dataDir,
                             const std::filesystem::path& pairsDir, const std::filesystem::path& cacheDir,
                             const std::string& zoomorph);

}  // namespace zm::suite
