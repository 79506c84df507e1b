#include "batch/BatchPair.h"

#include "core/Error.h"
#include "graph/Ranking.h"
#include "io/AtomicFile.h"

#include <cctype>
#include <filesystem>
#include <map>
#include <sstream>

namespace fs = std::filesystem;

namespace zm {

namespace {
std::string folderSafe(const std::string& s) {
    std::string out;
    for (char c : s) {
        const bool safe = std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.';
        out += safe ? c : '_';
    }
    if (out.empty() || out.front() == '.') out.insert(out.begin(), '_');
    return out;
}

std::string trimmed(const std::string& s) {
    const auto b = s.find_first_not_of(" \t\r");
    if (b == std::string::npos) return {};
    return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

/// A pairs-file side: a path relative to the file's folder when such a file exists, else as
/// written (a default-library name or an absolute path).
std::string resolved(const std::string& side, const fs::path& folder) {
    const fs::path p(side);
    if (p.is_relative() && fs::exists(folder / p)) return fs::absolute(folder / p).lexically_normal().string();
    return side;
}

std::string shortName(const std::string& side) {
    const fs::path p(side);
    return p.has_extension() ? p.stem().string() : side;
}
}  // namespace

std::string BatchPair::name() const { return folderSafe(baseName) + "+" + folderSafe(animalName); }

std::vector<BatchPair> rankedPairs(const LibraryIndex& index, int top) {
    if (top < 1) throw UsageError("", "--top must be at least 1");
    const ScoreTable table = index.scoreTable();
    std::map<std::string, IndexedShape> shapes;
    for (IndexedShape& s : index.shapes()) shapes.emplace(s.name, std::move(s));
    std::vector<BatchPair> pairs;
    for (const PairScore& ps : rankAllPairs(table)) {
        if (static_cast<int>(pairs.size()) >= top) break;
        const IndexedShape& b = shapes.at(table.names[ps.base]);
        const IndexedShape& a = shapes.at(table.names[ps.animal]);
        BatchPair p;
        p.base = fs::absolute(fs::path(index.folder()) / b.meshPath).lexically_normal().string();
        p.animal = fs::absolute(fs::path(index.folder()) / a.meshPath).lexically_normal().string();
        p.baseName = b.name;
        p.animalName = a.name;
        p.up = b.up.empty() ? "+y" : b.up;
        p.kernelScore = ps.score;
        p.baseLabels = manifestLabels(b);
        p.animalLabels = manifestLabels(a);
        pairs.push_back(std::move(p));
    }
    if (pairs.empty())
        throw InputError(index.folder(), "the index has no base/animal pair (it needs shapes of both roles)");
    return pairs;
}

std::vector<BatchPair> readPairsFile(const std::string& path) {
    std::istringstream in(readFileToString(path));
    const fs::path folder = fs::path(path).parent_path();
    std::vector<BatchPair> pairs;
    int lineNo = 0;
    for (std::string line; std::getline(in, line);) {
        ++lineNo;
        line = trimmed(line);
        if (line.empty() || line.front() == '#') continue;
        std::size_t cut = line.find(',');
        if (cut == std::string::npos) cut = line.find_first_of(" \t");
        const std::string base = cut == std::string::npos ? "" : trimmed(line.substr(0, cut));
        const std::string animal = cut == std::string::npos ? "" : trimmed(line.substr(cut + 1));
        if (base.empty() || animal.empty() || animal.find(',') != std::string::npos)
            throw InputError(path, "line " + std::to_string(lineNo) + ": expected 'BASE,ANIMAL', got '" + line + "'");
        BatchPair p;
        p.base = resolved(base, folder);
        p.animal = resolved(animal, folder);
        p.baseName = shortName(base);
        p.animalName = shortName(animal);
        pairs.push_back(std::move(p));
    }
    if (pairs.empty()) throw InputError(path, "no pairs in the file (one 'BASE,ANIMAL' per line)");
    return pairs;
}

std::optional<ManifestLabels> manifestLabels(const IndexedShape& s) {
    if (s.labelSource != "manifest") return std::nullopt;
    ManifestLabels l;
    l.shape = s.name;
    l.role = s.role;
    l.category = s.category;
    l.up = s.up.empty() ? "+y" : s.up;
    l.upKnown = s.upKnown && !s.up.empty();
    return l;
}

void scorePairs(std::vector<BatchPair>& pairs, const LibraryIndex& index) {
    const ScoreTable table = index.scoreTable();
    // A side of a pairs file is the indexed shape when it is that shape's mesh file.
    auto isMeshOf = [&](const std::string& side, const IndexedShape& s) {
        std::error_code ec;
        return fs::equivalent(fs::path(side), fs::path(index.folder()) / s.meshPath, ec);
    };
    for (BatchPair& p : pairs) {
        const int b = table.find(p.baseName), a = table.find(p.animalName);
        if (b >= 0 && a >= 0) p.kernelScore = table.scores(b, a);
        if (b >= 0)
            if (const auto s = index.shape(p.baseName)) {
                if (!s->up.empty()) p.up = s->up;
                if (isMeshOf(p.base, *s)) p.baseLabels = manifestLabels(*s);
            }
        if (a >= 0)
            if (const auto s = index.shape(p.animalName); s && isMeshOf(p.animal, *s)) p.animalLabels = manifestLabels(*s);
    }
}

}  // namespace zm
