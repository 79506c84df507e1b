#include "SuiteReport.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace zm::suite {
namespace {

double median(std::vector<double> v) {
    if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string fixed(double v, int digits) {
    if (std::isnan(v)) return "n/a";
    char b[32];
    std::snprintf(b, sizeof b, "%.*f", digits, v);
    return b;
}

std::string yesNo(bool b) { return b ? "yes" : "**no**"; }
std::string passFail(bool b) { return b ? "PASS" : "**FAIL**"; }

/// Markdown and CSV cells must not break the table.
std::string cell(std::string s) {
    for (char& c : s)
        if (c == '|' || c == '\n' || c == '\r') c = ' ';
    return s;
}

std::string csvCell(const std::string& s) {
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

nlohmann::ordered_json orNull(double v) { return std::isnan(v) ? nlohmann::ordered_json() : nlohmann::ordered_json(v); }

}  // namespace

bool PairRow::passesPerPair() const { return ok && closed && manifold && pieces == 1 && stands && intrusion <= 0.001; }

SuiteSummary summarise(const std::vector<PairRow>& rows) {
    SuiteSummary s;
    s.pairs = static_cast<int>(rows.size());
    std::vector<double> kept, coincidence, normal, seconds;
    for (const PairRow& r : rows) {
        if (!r.ok) ++s.failed;
        if (r.passesPerPair()) ++s.passingPerPair;
        kept.push_back(r.ok ? r.animalKept : 0.0);
        coincidence.push_back(r.ok ? r.coincidence : 0.0);
        if (r.ok && !std::isnan(r.normalP90)) normal.push_back(r.normalP90);
        seconds.push_back(r.seconds);
        // A pair whose animal has salient faces (known once it ran); a failed pair counts.
        if (!r.ok || !std::isnan(r.salientKept)) {
            ++s.salientPairs;
            if (r.ok && r.salientKept >= 0.5) ++s.salientAtLeastHalf;
        }
    }
    s.medianAnimalKept = median(kept);
    s.medianCoincidence = median(coincidence);
    s.medianNormalP90 = median(normal);
    s.medianSeconds = median(seconds);
    s.everyPairPasses = s.pairs > 0 && s.passingPerPair == s.pairs;
    s.animalKeptPasses = s.pairs > 0 && s.medianAnimalKept >= 0.6;
    s.coincidencePasses = s.pairs > 0 && s.medianCoincidence >= 0.2;
    s.salientPasses = s.salientPairs > 0 && s.salientAtLeastHalf >= 0.9 * s.salientPairs;
    return s;
}

std::string markdownTable(const std::vector<PairRow>& rows) {
    std::ostringstream o;
    o << "| # | pair | correspondence | animal kept | salient kept | coincidence | intrusion | stands (margin) | pieces | closed | manifold | normal dev. p90 | seconds |\n"
      << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const PairRow& r : rows) {
        o << "| " << r.index << " | " << cell(r.name) << (r.real ? " (real)" : "") << " | ";
        if (!r.ok) {
            o << "**failed:** " << cell(r.error) << " | | | | | | | | | | " << fixed(r.seconds, 1) << " |\n";
            continue;
        }
        o << cell(r.correspondence) << " | " << fixed(r.animalKept, 2) << " | " << fixed(r.salientKept, 2) << " | "
          << fixed(r.coincidence, 2) << " | " << fixed(100 * r.intrusion, 2) << " % | " << (r.stands ? "yes" : "**no**") << " ("
          << fixed(r.standMargin, 3) << ") | " << (r.pieces == 1 ? "1" : "**" + std::to_string(r.pieces) + "**") << " | "
          << yesNo(r.closed) << " | " << yesNo(r.manifold) << " | " << fixed(r.normalP90, 1) << "° | " << fixed(r.seconds, 1)
          << " |\n";
    }
    return o.str();
}

std::string markdownSummary(const std::string& title, const SuiteSummary& s) {
    std::ostringstream o;
    o << "**" << title << "** — " << s.pairs << " pairs, " << s.failed << " failed; medians: animal kept "
      << fixed(s.medianAnimalKept, 2) << ", coincidence " << fixed(s.medianCoincidence, 2) << ", normal deviation p90 "
      << fixed(s.medianNormalP90, 1) << "°, " << fixed(s.medianSeconds, 1) << " s per pair.\n\n"
      << "| threshold (issue 14) | measured | |\n|---|---|---|\n"
      << "| every result closed, manifold, one piece, standing, intrusion ≤ 0.1 % | " << s.passingPerPair << " of " << s.pairs
      << " | " << passFail(s.everyPairPasses) << " |\n"
      << "| median animal kept ≥ 0.6 | " << fixed(s.medianAnimalKept, 2) << " | " << passFail(s.animalKeptPasses) << " |\n"
      << "| median coincidence ≥ 0.2 | " << fixed(s.medianCoincidence, 2) << " | " << passFail(s.coincidencePasses) << " |\n"
      << "| salient kept ≥ 0.5 for ≥ 90 % of pairs | " << s.salientAtLeastHalf << " of " << s.salientPairs << " | "
      << passFail(s.salientPasses) << " |\n";
    return o.str();
}

std::string csvTable(const std::vector<PairRow>& rows) {
    std::ostringstream o;
    o << "index,pair,base,animal,real,ok,error,correspondence,animalKept,salientKept,coincidence,intrusion,stands,standMargin,"
         "pieces,closed,manifold,normalDeviationP90Degrees,seconds,qualitySeconds,passesPerPair\n";
    auto num = [](double v) { return std::isnan(v) ? std::string() : fixed(v, 6); };
    for (const PairRow& r : rows)
        o << r.index << ',' << csvCell(r.name) << ',' << csvCell(r.base) << ',' << csvCell(r.animal) << ',' << r.real << ','
          << r.ok << ',' << csvCell(r.error) << ',' << csvCell(r.correspondence) << ',' << num(r.animalKept) << ','
          << num(r.salientKept) << ',' << num(r.coincidence) << ',' << num(r.intrusion) << ',' << r.stands << ','
          << num(r.standMargin) << ',' << r.pieces << ',' << r.closed << ',' << r.manifold << ',' << num(r.normalP90) << ','
          << fixed(r.seconds, 2) << ',' << fixed(r.qualitySeconds, 2) << ',' << r.passesPerPair() << '\n';
    return o.str();
}

nlohmann::ordered_json jsonReport(const std::vector<PairRow>& rows, const SuiteSummary& s) {
    nlohmann::ordered_json j;
    j["format"] = "zoomorph-quality-suite-result";
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const PairRow& r : rows)
        list.push_back({{"index", r.index}, {"pair", r.name}, {"base", r.base}, {"animal", r.animal}, {"real", r.real},
                        {"ok", r.ok}, {"error", r.error}, {"correspondence", r.correspondence},
                        {"animalKept", r.animalKept}, {"salientKept", orNull(r.salientKept)},
                        {"coincidence", r.coincidence}, {"intrusion", r.intrusion}, {"stands", r.stands},
                        {"standMargin", r.standMargin}, {"pieces", r.pieces}, {"closed", r.closed},
                        {"manifold", r.manifold}, {"normalDeviationP90Degrees", orNull(r.normalP90)},
                        {"seconds", r.seconds}, {"qualitySeconds", r.qualitySeconds},
                        {"passesPerPair", r.passesPerPair()}, {"folder", r.folder}});
    j["pairs"] = list;
    j["summary"] = {{"pairs", s.pairs},
                    {"failed", s.failed},
                    {"passingPerPair", s.passingPerPair},
                    {"medianAnimalKept", s.medianAnimalKept},
                    {"medianCoincidence", s.medianCoincidence},
                    {"medianNormalDeviationP90Degrees", orNull(s.medianNormalP90)},
                    {"medianSeconds", s.medianSeconds},
                    {"salientPairs", s.salientPairs},
                    {"salientAtLeastHalf", s.salientAtLeastHalf},
                    {"thresholds",
                     {{"everyPairClosedManifoldOnePieceStandingIntrusionAtMost0.1%", s.everyPairPasses},
                      {"medianAnimalKeptAtLeast0.6", s.animalKeptPasses},
                      {"medianCoincidenceAtLeast0.2", s.coincidencePasses},
                      {"salientKeptAtLeast0.5For90%OfPairs", s.salientPasses}}},
                    {"allPass", s.allPass()}};
    return j;
}

}  // namespace zm::suite
