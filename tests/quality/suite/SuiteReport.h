#pragma once
// The rows of a suite run, their medians, the pass/fail of issue 14's "Done when"
// thresholds, and the table as markdown, CSV and JSON.
//
// Thresholds (issue 14): every result closed, manifold, one piece and standing, with
// intrusion <= 0.1 %; median animalKept >= 0.6; median coincidence >= 0.2; salientKept >=
// 0.5 for >= 90 % of the pairs. A failed pair (non-zero exit) produced no object: it fails
// every per-pair criterion and counts 0 in the medians and the salient share.
#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace zm::suite {

struct PairRow {
    int index = 0;
    std::string name;  ///< "base+animal"
    std::string base, animal;
    bool real = false;   ///< from the benchmark (else the default library)
    bool ok = false;     ///< the design ran and its report was read
    std::string error;   ///< why not
    std::string correspondence;  ///< "animal part -> base part, ..."
    double animalKept = 0, salientKept = std::numeric_limits<double>::quiet_NaN(), coincidence = 0, intrusion = 0;
    bool stands = false;
    double standMargin = 0;  ///< relative to the footprint diagonal
    int pieces = 0;
    bool closed = false, manifold = false;
    double normalP90 = std::numeric_limits<double>::quiet_NaN();
    double seconds = 0;         ///< wall time of the design subprocess
    double qualitySeconds = 0;  ///< of which the quality measurement
    std::string folder;         ///< where its files are

    /// Closed, manifold, one piece, standing, intrusion <= 0.1 %.
    bool passesPerPair() const;
};

struct SuiteSummary {
    int pairs = 0, failed = 0, passingPerPair = 0;
    double medianAnimalKept = 0, medianCoincidence = 0, medianNormalP90 = std::numeric_limits<double>::quiet_NaN();
    double medianSeconds = 0;
    int salientPairs = 0, salientAtLeastHalf = 0;  ///< pairs with salient faces; of them >= 0.5
    bool everyPairPasses = false, animalKeptPasses = false, coincidencePasses = false, salientPasses = false;
    bool allPass() const { return everyPairPasses && animalKeptPasses && coincidencePasses && salientPasses; }
};

SuiteSummary summarise(const std::vector<PairRow>& rows);

std::string markdownTable(const std::vector<PairRow>& rows);
/// Medians and thresholds as markdown (for one group of rows, titled).
std::string markdownSummary(const std::string& title, const SuiteSummary& s);
std::string csvTable(const std::vector<PairRow>& rows);
nlohmann::ordered_json jsonReport(const std::vector<PairRow>& rows, const SuiteSummary& all);

}  // namespace zm::suite
