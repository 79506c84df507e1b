// OFF (Object File Format), ASCII only.
//   [ST][C][N]OFF [nv nf ne]      header keyword, counts on the same line or the next
//   x y z [extra values]          nv vertex lines; colours/normals/texture coords ignored
//   n i0 ... i(n-1) [colour]      nf face lines, 0-based indices; a colour is ignored
// '#' starts a comment anywhere; blank lines are skipped. The format is line based
// here (one vertex or face per line), which is what every known writer produces and
// what makes line numbers in messages exact.
#include "io/FormatCodecs.h"
#include "io/MeshBuilder.h"
#include "io/NumberText.h"
#include "io/TextScanner.h"

namespace zm::io_detail {
namespace {

// Every vertex and face takes a line of at least one character and a line break.
// (Valid lines are longer, but a bound this loose never hides the more specific
// message a short line gets; it exists to stop absurd counts before reserving.)
constexpr unsigned long long kMinLineBytes = 2;

class OffReader {
public:
    OffReader(std::string_view bytes, const std::string& name, MeshImportReport& report)
        : lines_(bytes), name_(name), report_(report), faces_(mesh_, report) {}

    TriangleMesh read() {
        report_.format = "OFF";
        LineTokens tokens = readHeader();
        readCounts(tokens);
        readVertices();
        readFaces();
        return std::move(mesh_);
    }

private:
    /// Next line with content (comments and blank lines skipped); false at the end.
    bool nextContentLine(LineTokens& tokens) {
        std::string_view line;
        while (lines_.next(line)) {
            line = trimBlanks(stripComment(line, '#'));
            if (!line.empty()) {
                tokens = LineTokens(line);
                return true;
            }
        }
        return false;
    }

    [[noreturn]] void fail(const std::string& problem) const { throwAtLine(name_, lines_.lineNumber(), problem); }

    LineTokens readHeader() {
        LineTokens tokens("");
        std::string_view keyword;
        if (!nextContentLine(tokens) || !tokens.next(keyword)) throwInput(name_, "file is empty");
        if (keyword.size() < 3 || keyword.substr(keyword.size() - 3) != "OFF")
            fail("bad header: expected 'OFF', found " + quoted(keyword));
        // Prefixes: ST (texture coordinates), C (colours), N (normals) only add values
        // after x y z, which are ignored. 4 (homogeneous) and n (any dimension) change
        // the coordinates themselves.
        std::string_view prefix = keyword.substr(0, keyword.size() - 3);
        if (prefix.find('4') != std::string_view::npos || prefix.find('n') != std::string_view::npos)
            fail("unsupported OFF variant " + quoted(keyword) + " (only 3D coordinates are supported)");
        if (prefix.substr(0, 2) == "ST") prefix.remove_prefix(2);
        if (!prefix.empty() && prefix[0] == 'C') prefix.remove_prefix(1);
        if (!prefix.empty() && prefix[0] == 'N') prefix.remove_prefix(1);
        if (!prefix.empty()) fail("bad header: expected 'OFF', found " + quoted(keyword));

        LineTokens peek = tokens;
        std::string_view next;
        if (peek.next(next) && equalsIgnoreCase(next, "BINARY")) fail("binary OFF is not supported");
        if (tokens.remainingCount() > 0) return tokens;  // counts on the header line
        if (!nextContentLine(tokens)) fail("unexpected end of file: missing the vertex and face counts");
        return tokens;
    }

    long long readCount(LineTokens& tokens, const char* what) {
        std::string_view token;
        long long value = 0;
        if (!tokens.next(token)) fail(std::string("missing the ") + what + " count");
        if (!parseInteger(token, value)) fail(std::string("bad ") + what + " count " + quoted(token));
        if (value < 0) fail(std::string("negative ") + what + " count " + std::to_string(value));
        return value;
    }

    void readCounts(LineTokens& tokens) {
        vertexCount_ = readCount(tokens, "vertex");
        faceCount_ = readCount(tokens, "face");
        // The edge count (third number) is informative only and often wrong or absent.
        if (vertexCount_ > kMaxVertices) fail("too many vertices (" + std::to_string(vertexCount_) + ")");
        // Reject counts the rest of the file cannot hold before reserving anything.
        const unsigned long long room = lines_.remainingBytes() + 1;
        const auto nv = static_cast<unsigned long long>(vertexCount_);
        const auto nf = static_cast<unsigned long long>(faceCount_);
        if (nv > room / kMinLineBytes || nf > room / kMinLineBytes || (nv + nf) * kMinLineBytes > room)
            fail("header declares " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
                 " faces, which cannot fit in the remaining " + std::to_string(room - 1) + " bytes");
        requireMeshFacesWithinLimit(faceCount_, name_);
        // Valid lines are at least "0 0 0\n" and "3 0 1 2\n": reserve no more than fits.
        mesh_.vertices.reserve(cappedReserve(nv, static_cast<std::size_t>(room), 6));
        mesh_.faces.reserve(cappedReserve(nf, static_cast<std::size_t>(room), 8));
    }

    void readVertices() {
        LineTokens tokens("");
        for (long long i = 0; i < vertexCount_; ++i) {
            if (!nextContentLine(tokens))
                fail("unexpected end of file after " + std::to_string(i) + " of " +
                     std::to_string(vertexCount_) + " vertices");
            double xyz[3];
            for (double& c : xyz) {
                std::string_view token;
                if (!tokens.next(token))
                    fail("vertex " + std::to_string(i) + " has fewer than 3 coordinates");
                if (!parseDouble(token, c))
                    fail("vertex " + std::to_string(i) + ": bad coordinate " + quoted(token));
            }
            if (!isFinitePoint(xyz[0], xyz[1], xyz[2]))
                fail("vertex " + std::to_string(i) + " has a non-finite coordinate (NaN or infinity)");
            mesh_.vertices.emplace_back(xyz[0], xyz[1], xyz[2]);
        }
    }

    void readFaces() {
        LineTokens tokens("");
        std::vector<int> corners;
        for (long long f = 0; f < faceCount_; ++f) {
            if (!nextContentLine(tokens))
                fail("unexpected end of file after " + std::to_string(f) + " of " +
                     std::to_string(faceCount_) + " faces");
            std::string_view token;
            long long n = 0;
            tokens.next(token);  // content lines have at least one token
            if (!parseInteger(token, n)) fail("face " + std::to_string(f) + ": bad corner count " + quoted(token));
            if (n < 3) fail("face " + std::to_string(f) + " has " + std::to_string(n) + " corners (need at least 3)");
            if (n > tokens.remainingCount())
                fail("face " + std::to_string(f) + " declares " + std::to_string(n) +
                     " corners but the line has only " + std::to_string(tokens.remainingCount()) + " values");
            corners.clear();
            for (long long k = 0; k < n; ++k) {
                tokens.next(token);
                long long index = 0;
                if (!parseInteger(token, index))
                    fail("face " + std::to_string(f) + ": bad vertex index " + quoted(token));
                if (index < 0 || index >= vertexCount_)
                    fail("vertex index " + std::to_string(index) + " out of range (mesh has " +
                         std::to_string(vertexCount_) + " vertices)");
                corners.push_back(static_cast<int>(index));
            }
            // Anything after the indices is a face colour: ignored.
            faces_.addPolygon(corners);
        }
    }

    LineReader lines_;
    const std::string& name_;
    MeshImportReport& report_;
    TriangleMesh mesh_;
    FaceCollector faces_;
    long long vertexCount_ = 0;
    long long faceCount_ = 0;
};

}  // namespace

TriangleMesh readOff(std::string_view bytes, const std::string& name, MeshImportReport& report) {
    return OffReader(bytes, name, report).read();
}

void writeOff(std::ostream& out, const TriangleMesh& mesh) {
    std::string line = "OFF\n";
    appendInteger(line, mesh.vertexCount());
    line += ' ';
    appendInteger(line, mesh.faceCount());
    line += " 0\n";
    out.write(line.data(), static_cast<std::streamsize>(line.size()));
    for (const Vec3& v : mesh.vertices) {
        line.clear();
        appendShortest(line, v.x());
        line += ' ';
        appendShortest(line, v.y());
        line += ' ';
        appendShortest(line, v.z());
        line += '\n';
        out.write(line.data(), static_cast<std::streamsize>(line.size()));
    }
    for (const Tri& t : mesh.faces) {
        line = "3";
        for (int k = 0; k < 3; ++k) {
            line += ' ';
            appendInteger(line, t[k]);
        }
        line += '\n';
        out.write(line.data(), static_cast<std::streamsize>(line.size()));
    }
}

}  // namespace zm::io_detail
