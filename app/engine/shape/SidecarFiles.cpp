#include "shape/SidecarFiles.h"

#include "core/Error.h"
#include "io/AtomicFile.h"

#include <charconv>
#include <cmath>
#include <cstring>
#include <sstream>

namespace zm {
namespace {

/// Splits text into lines, tolerating \r\n.
std::vector<std::string_view> splitLines(const std::string& text) {
    std::vector<std::string_view> lines;
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string::npos) end = text.size();
        std::string_view line(text.data() + start, end - start);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        lines.push_back(line);
        start = end + 1;
    }
    return lines;
}

std::vector<std::string_view> splitWords(std::string_view line) {
    std::vector<std::string_view> words;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
        std::size_t j = i;
        while (j < line.size() && !std::isspace(static_cast<unsigned char>(line[j]))) ++j;
        if (j > i) words.push_back(line.substr(i, j - i));
        i = j;
    }
    return words;
}

template <typename T>
bool parseNumber(std::string_view word, T& out) {
    const char* end = word.data() + word.size();
    auto [ptr, ec] = std::from_chars(word.data(), end, out);
    return ec == std::errc() && ptr == end;
}

std::string lineTag(std::size_t index) { return "line " + std::to_string(index + 1) + ": "; }

std::string shortest(double v) {
    char buf[32];
    auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, ptr);
}

}  // namespace

// ---------------------------------------------------------------- .seg
std::vector<int> parseSegmentation(const std::string& text, const std::string& name) {
    std::vector<int> segments;
    const auto lines = splitLines(text);
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const auto words = splitWords(lines[i]);
        if (words.empty()) continue;  // blank lines (e.g. a trailing newline) are ignored
        int id = 0;
        if (words.size() != 1 || !parseNumber(words[0], id))
            throw InputError(name, lineTag(i) + "expected one integer segment id, got '" +
                                       std::string(lines[i].substr(0, 40)) + "'");
        if (id < 0)
            throw InputError(name, lineTag(i) + "negative segment id " + std::to_string(id));
        segments.push_back(id);
    }
    if (segments.empty()) throw InputError(name, "segmentation file is empty");
    return segments;
}

std::vector<int> readSegmentation(const std::string& path) {
    return parseSegmentation(readFileToString(path), path);
}

void writeSegmentation(const std::string& path, const std::vector<int>& faceSegments) {
    writeFileAtomically(path, [&](std::ostream& out) {
        for (int id : faceSegments) out << id << '\n';
    });
}

// ---------------------------------------------------------------- .tgf
Skeleton parseTgf(const std::string& text, const std::string& name) {
    Skeleton skeleton;
    const auto lines = splitLines(text);
    int section = 0;  // 0 = joints, 1 = bones, 2 = ignored trailer
    std::vector<int> fileIndexOfJoint;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const auto words = splitWords(lines[i]);
        if (words.empty()) continue;
        if (words[0] == "#") {
            ++section;
            continue;
        }
        if (section == 0) {
            int index = 0;
            double x, y, z;
            if (words.size() < 4 || !parseNumber(words[0], index) || !parseNumber(words[1], x) ||
                !parseNumber(words[2], y) || !parseNumber(words[3], z))
                throw InputError(name, lineTag(i) + "expected a joint line 'index x y z'");
            if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
                throw InputError(name, lineTag(i) + "joint " + std::to_string(index) +
                                           " has a non-finite coordinate");
            skeleton.joints.emplace_back(x, y, z);
            fileIndexOfJoint.push_back(index);
        } else if (section == 1) {
            int a = 0, b = 0;
            if (words.size() < 2 || !parseNumber(words[0], a) || !parseNumber(words[1], b))
                throw InputError(name, lineTag(i) + "expected a bone line 'parent child'");
            // Bone lines use 1-based joint numbers (libigl writes them so).
            const int n = skeleton.jointCount();
            if (a < 1 || a > n || b < 1 || b > n)
                throw InputError(name, lineTag(i) + "bone " + std::to_string(a) + " " +
                                           std::to_string(b) + " refers to a joint outside 1.." +
                                           std::to_string(n));
            if (a == b) throw InputError(name, lineTag(i) + "bone joins joint " +
                                                   std::to_string(a) + " to itself");
            skeleton.bones.push_back(Bone{a - 1, b - 1});
        }
    }
    if (skeleton.joints.empty()) throw InputError(name, "skeleton has no joints");
    return skeleton;
}

Skeleton readTgf(const std::string& path) { return parseTgf(readFileToString(path), path); }

void writeTgf(const std::string& path, const Skeleton& skeleton) {
    writeFileAtomically(path, [&](std::ostream& out) {
        for (int j = 0; j < skeleton.jointCount(); ++j) {
            const Vec3& p = skeleton.joints[j];
            out << (j + 1) << ' ' << shortest(p.x()) << ' ' << shortest(p.y()) << ' '
                << shortest(p.z()) << '\n';
        }
        out << "#\n";
        for (const Bone& b : skeleton.bones) out << (b.parent + 1) << ' ' << (b.child + 1) << '\n';
        out << "#\n";
    });
}

// ---------------------------------------------------------------- .dmat
Eigen::MatrixXd parseDmat(const std::string& bytes, const std::string& name) {
    // Header line: "cols rows".
    auto readHeader = [&](std::size_t& pos, long& cols, long& rows) {
        std::size_t end = bytes.find('\n', pos);
        if (end == std::string::npos)
            throw InputError(name, "missing 'cols rows' header line");
        const auto words = splitWords(std::string_view(bytes).substr(pos, end - pos));
        if (words.size() != 2 || !parseNumber(words[0], cols) || !parseNumber(words[1], rows) ||
            cols < 0 || rows < 0)
            throw InputError(name, "header must be two non-negative integers 'cols rows'");
        pos = end + 1;
    };
    std::size_t pos = 0;
    long cols = 0, rows = 0;
    readHeader(pos, cols, rows);
    const bool binary = cols == 0 && rows == 0 && pos < bytes.size();
    if (binary) readHeader(pos, cols, rows);
    const std::size_t available = bytes.size() - pos;
    // Reject impossible sizes before allocating. A dimension is bounded by the file size
    // even when the other is 0: Eigen loops over the columns of a 0 x N matrix (a header
    // "12099999090 0" hung in allFinite(); found by fuzz_dmat).
    const double needed = static_cast<double>(cols) * static_cast<double>(rows);
    const auto fileSize = static_cast<long>(bytes.size());
    if (needed > static_cast<double>(available) / (binary ? 8.0 : 1.0) || cols > fileSize || rows > fileSize)
        throw InputError(name, "header announces " + std::to_string(rows) + "x" +
                                   std::to_string(cols) + " values but the file is too short");
    Eigen::MatrixXd m(rows, cols);
    if (binary) {
        if (available != static_cast<std::size_t>(needed) * 8)
            throw InputError(name, "binary matrix size does not match its header");
        for (long c = 0, k = 0; c < cols; ++c)
            for (long r = 0; r < rows; ++r, ++k) {
                double v;
                std::memcpy(&v, bytes.data() + pos + 8 * k, 8);
                m(r, c) = v;
            }
    } else {
        std::string_view rest(bytes.data() + pos, available);
        const auto words = splitWords(rest);
        if (static_cast<double>(words.size()) != needed)
            throw InputError(name, "expected " + std::to_string(static_cast<long>(needed)) +
                                       " values after the header, found " +
                                       std::to_string(words.size()));
        for (long c = 0, k = 0; c < cols; ++c)
            for (long r = 0; r < rows; ++r, ++k)
                if (!parseNumber(words[k], m(r, c)))
                    throw InputError(name, "value " + std::to_string(k + 1) + " ('" +
                                               std::string(words[k].substr(0, 30)) +
                                               "') is not a number");
    }
    if (!m.allFinite()) throw InputError(name, "matrix contains NaN or infinite values");
    return m;
}

Eigen::MatrixXd readDmat(const std::string& path) {
    return parseDmat(readFileToString(path), path);
}

void writeDmat(const std::string& path, const Eigen::MatrixXd& m) {
    writeFileAtomically(path, [&](std::ostream& out) {
        out << m.cols() << ' ' << m.rows() << '\n';
        for (long c = 0; c < m.cols(); ++c)
            for (long r = 0; r < m.rows(); ++r) out << shortest(m(r, c)) << '\n';
    });
}

}  // namespace zm
