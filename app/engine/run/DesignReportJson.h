#pragma once
// The design report as JSON (docs/cli.md, "design report"): written by `zoomorph design
// --report` and stored in the studio's project file, read back from the project file.
// Infinite energies are written as "inf", NaN figures as null.
#include "run/DesignReport.h"

#include <nlohmann/json.hpp>

#include <string>

namespace zm {

nlohmann::ordered_json designReportJson(const DesignReport& report);
/// Throws InputError naming `nameForMessages` when `j` is not a design report.
DesignReport designReportFromJson(const nlohmann::ordered_json& j, const std::string& nameForMessages);

// The pieces, also used by `zoomorph search` and `refine`.
nlohmann::ordered_json energyJson(const EnergyBreakdown& e);
EnergyBreakdown energyFromJson(const nlohmann::ordered_json& j);
nlohmann::ordered_json segmentPairsJson(const std::vector<SegmentPair>& pairs);
std::vector<SegmentPair> segmentPairsFromJson(const nlohmann::ordered_json& j);
nlohmann::ordered_json searchReportJson(const SearchReport& s);
SearchReport searchReportFromJson(const nlohmann::ordered_json& j);
/// The "quality" section (NaN figures, e.g. salientKept without salient faces, as null).
nlohmann::ordered_json qualityJson(const DesignQuality& q);
DesignQuality qualityFromJson(const nlohmann::ordered_json& j);
nlohmann::ordered_json printabilityJson(const PrintabilityReport& p);
/// The "terms" section: each term of the run with its weight and parameter values.
nlohmann::ordered_json termSettingsJson(const std::vector<TermSetting>& terms);
PrintabilityReport printabilityFromJson(const nlohmann::ordered_json& j);

}  // namespace zm
