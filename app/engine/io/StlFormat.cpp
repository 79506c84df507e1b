// STL, ascii and binary.
//   binary: 80-byte header, uint32 triangle count n, then n × 50 bytes (normal and
//           three corners as float32 little endian, uint16 attribute)
//   ascii:  solid NAME / facet normal nx ny nz / outer loop / vertex x y z (×3) /
//           endloop / endfacet ... / endsolid NAME
// Many binary exporters start the header with "solid", so a file whose size is
// exactly 84 + 50 n is binary whatever its first bytes. The stored normal is ignored:
// orientation comes from the corner order (right-hand rule), as for every format.
// Corners with exactly equal coordinates are welded into shared vertices.
#include "io/ByteOrder.h"
#include "io/FormatCodecs.h"
#include "io/MeshBuilder.h"
#include "io/NumberText.h"
#include "io/TextScanner.h"
#include "io/VertexWelder.h"

#include <bit>

namespace zm::io_detail {
namespace {

constexpr std::size_t kHeaderBytes = 80;
constexpr std::size_t kPrefixBytes = kHeaderBytes + 4;
constexpr std::size_t kTriangleBytes = 50;

std::uint64_t declaredTriangles(std::string_view bytes) {
    return loadUnsigned(reinterpret_cast<const unsigned char*>(bytes.data()) + kHeaderBytes, 4, false);
}

// Text cannot be mistaken for binary by size: printable count bytes mean at least
// 0x09090909 triangles, a file of more than 7 GB.
bool looksBinary(std::string_view bytes) {
    return bytes.size() >= kPrefixBytes && bytes.size() == kPrefixBytes + kTriangleBytes * declaredTriangles(bytes);
}

bool startsWithSolid(std::string_view bytes) {
    std::size_t i = 0;
    while (i < bytes.size() && (isBlank(bytes[i]) || bytes[i] == '\n')) ++i;
    return equalsIgnoreCase(bytes.substr(i, 5), "solid");
}

TriangleMesh readBinary(std::string_view bytes, const std::string& name, MeshImportReport& report) {
    report.format = "STL (binary)";
    const std::uint64_t n = declaredTriangles(bytes);
    if (n * 3 > static_cast<std::uint64_t>(kMaxVertices)) throwInput(name, "too many triangles (" + std::to_string(n) + ")");
    requireMeshFacesWithinLimit(static_cast<long long>(n), name);
    TriangleMesh mesh;
    mesh.faces.reserve(static_cast<std::size_t>(n));
    VertexWelder welder(mesh, static_cast<std::size_t>(3 * n));
    const auto* data = reinterpret_cast<const unsigned char*>(bytes.data()) + kPrefixBytes;
    for (std::uint64_t t = 0; t < n; ++t) {
        const unsigned char* record = data + t * kTriangleBytes + 12;  // skip the normal
        int corner[3];
        for (int c = 0; c < 3; ++c) {
            float xyz[3];
            for (int k = 0; k < 3; ++k)
                xyz[k] = std::bit_cast<float>(static_cast<std::uint32_t>(loadUnsigned(record + 12 * c + 4 * k, 4, false)));
            if (!isFinitePoint(xyz[0], xyz[1], xyz[2]))
                throwInput(name, "triangle " + std::to_string(t) + " has a non-finite coordinate (NaN or infinity)");
            corner[c] = welder.add(Vec3(xyz[0], xyz[1], xyz[2]));
        }
        mesh.faces.emplace_back(corner[0], corner[1], corner[2]);
    }
    report.verticesWelded = welder.welded();
    return mesh;
}

class AsciiStlReader {
public:
    AsciiStlReader(std::string_view bytes, const std::string& name, MeshImportReport& report)
        : tokens_(bytes), name_(name), report_(report), faces_(mesh_, report), welder_(mesh_, bytes.size() / 64) {
        report.format = "STL (ascii)";
    }

    TriangleMesh read() {
        std::string_view token;
        if (!tokens_.next(token) || !equalsIgnoreCase(token, "solid")) fail("expected 'solid'");
        tokens_.skipRestOfLine();  // the solid's name
        // Several solids may follow each other; a missing final 'endsolid' is tolerated
        // because many writers omit it and nothing is lost.
        while (tokens_.next(token)) {
            if (equalsIgnoreCase(token, "facet")) {
                readFacet();
            } else if (equalsIgnoreCase(token, "endsolid")) {
                tokens_.skipRestOfLine();
                if (!tokens_.next(token)) break;
                if (!equalsIgnoreCase(token, "solid")) fail("expected 'solid' after 'endsolid', found " + quoted(token));
                tokens_.skipRestOfLine();
            } else {
                fail("expected 'facet' or 'endsolid', found " + quoted(token));
            }
        }
        report_.verticesWelded = welder_.welded();
        return std::move(mesh_);
    }

private:
    [[noreturn]] void fail(const std::string& problem) const { throwAtLine(name_, tokens_.lineNumber(), problem); }

    void expect(const char* keyword) {
        std::string_view token;
        if (!tokens_.next(token)) fail(std::string("unexpected end of file, expected '") + keyword + "'");
        if (!equalsIgnoreCase(token, keyword))
            fail(std::string("expected '") + keyword + "', found " + quoted(token));
    }

    double number(const char* what) {
        std::string_view token;
        double v = 0;
        if (!tokens_.next(token)) fail(std::string("unexpected end of file in a ") + what);
        if (!parseDouble(token, v)) fail(std::string("bad ") + what + " value " + quoted(token));
        return v;
    }

    void readFacet() {
        const int facet = mesh_.faceCount();
        expect("normal");
        for (int k = 0; k < 3; ++k) number("normal");  // ignored, may even be NaN
        expect("outer");
        expect("loop");
        // Three corners in standard STL; more are accepted and fan triangulated.
        corners_.clear();
        std::string_view token;
        for (;;) {
            if (!tokens_.next(token)) fail("unexpected end of file, expected 'vertex' or 'endloop'");
            if (equalsIgnoreCase(token, "endloop")) break;
            if (!equalsIgnoreCase(token, "vertex")) fail("expected 'vertex' or 'endloop', found " + quoted(token));
            const double x = number("vertex"), y = number("vertex"), z = number("vertex");
            if (!isFinitePoint(x, y, z))
                fail("facet " + std::to_string(facet) + " has a non-finite coordinate (NaN or infinity)");
            if (static_cast<long long>(mesh_.vertices.size()) >= kMaxVertices) fail("too many vertices");
            corners_.push_back(welder_.add(Vec3(x, y, z)));
        }
        if (corners_.size() < 3)
            fail("facet " + std::to_string(facet) + " has " + std::to_string(corners_.size()) + " vertices (need at least 3)");
        expect("endfacet");
        faces_.addPolygon(corners_);
    }

    TokenStream tokens_;
    const std::string& name_;
    MeshImportReport& report_;
    TriangleMesh mesh_;
    FaceCollector faces_;
    VertexWelder welder_;
    std::vector<int> corners_;
};

}  // namespace

TriangleMesh readStl(std::string_view bytes, const std::string& name, MeshImportReport& report) {
    if (looksBinary(bytes)) return readBinary(bytes, name, report);
    // Text never contains NUL bytes: a "solid" file with them is a damaged binary STL,
    // and the size mismatch is the useful message for it.
    if (startsWithSolid(bytes) && bytes.find('\0') == std::string_view::npos)
        return AsciiStlReader(bytes, name, report).read();
    if (bytes.size() < kPrefixBytes)
        throwInput(name, "file is too small for a binary STL (" + std::to_string(bytes.size()) +
                             " bytes) and does not start with 'solid'");
    const std::uint64_t n = declaredTriangles(bytes);
    throwInput(name, "binary STL declares " + std::to_string(n) + " triangles, which need " +
                         std::to_string(kPrefixBytes + kTriangleBytes * n) + " bytes, but the file has " +
                         std::to_string(bytes.size()) + " bytes");
}

void writeStl(std::ostream& out, const TriangleMesh& mesh, bool binary) {
    std::string buffer;
    constexpr std::size_t kChunk = 1 << 16;
    auto flush = [&](bool force) {
        if (force || buffer.size() >= kChunk) {
            out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
            buffer.clear();
        }
    };
    if (binary) {
        // The header must not start with "solid", or naive readers take it for ascii.
        buffer = "binary STL written by Zoomorph";
        buffer.resize(kHeaderBytes, ' ');
        appendLittleEndian(buffer, static_cast<std::uint32_t>(mesh.faceCount()), 4);
    } else {
        buffer = "solid zoomorph\n";
    }
    for (int f = 0; f < mesh.faceCount(); ++f) {
        const Vec3 normal = mesh.faceNormal(f);
        const Tri& t = mesh.faces[static_cast<std::size_t>(f)];
        if (binary) {
            for (int k = 0; k < 3; ++k) appendFloat32LE(buffer, static_cast<float>(normal[k]));
            for (int c = 0; c < 3; ++c)
                for (int k = 0; k < 3; ++k) appendFloat32LE(buffer, static_cast<float>(mesh.vertices[static_cast<std::size_t>(t[c])][k]));
            buffer += '\0';
            buffer += '\0';
        } else {
            // Full double precision: ascii STL then round-trips exactly.
            auto appendPoint = [&](const Vec3& p) {
                for (int k = 0; k < 3; ++k) {
                    buffer += ' ';
                    appendShortest(buffer, p[k]);
                }
                buffer += '\n';
            };
            buffer += "facet normal";
            appendPoint(normal);
            buffer += "  outer loop\n";
            for (int c = 0; c < 3; ++c) {
                buffer += "    vertex";
                appendPoint(mesh.vertices[static_cast<std::size_t>(t[c])]);
            }
            buffer += "  endloop\nendfacet\n";
        }
        flush(false);
    }
    if (!binary) buffer += "endsolid zoomorph\n";
    flush(true);
}

}  // namespace zm::io_detail
