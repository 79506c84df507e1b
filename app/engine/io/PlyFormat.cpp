// PLY (Stanford polygon format): ascii, binary_little_endian, binary_big_endian.
// The header (PlyHeader.cpp) is validated first; then every element is read in file
// order. Only vertex x/y/z and the face index list are kept; every other property —
// scalar or list, on any element — is skipped by its declared type, so unknown
// elements before, between or after vertex and face are fine.
#include "io/ByteOrder.h"
#include "io/FormatCodecs.h"
#include "io/MeshBuilder.h"
#include "io/NumberText.h"
#include "io/PlyHeader.h"
#include "io/TextScanner.h"

#include <algorithm>
#include <bit>
#include <cmath>

namespace zm::io_detail {
namespace {

/// A problem inside the data section; readBody() adds element, record and position.
struct PlyDataError {
    std::string problem;
};

/// Binary values, bounds checked.
class BinarySource {
public:
    BinarySource(std::string_view data, std::size_t baseOffset, bool bigEndian)
        : data_(data), base_(baseOffset), bigEndian_(bigEndian) {}

    double readReal(PlyScalar type) {
        const std::size_t n = plyScalarSize(type);
        const std::uint64_t bits = loadUnsigned(take(n), n, bigEndian_);
        switch (type) {
            case PlyScalar::Int8: return static_cast<std::int8_t>(bits);
            case PlyScalar::UInt8: return static_cast<std::uint8_t>(bits);
            case PlyScalar::Int16: return static_cast<std::int16_t>(bits);
            case PlyScalar::UInt16: return static_cast<std::uint16_t>(bits);
            case PlyScalar::Int32: return static_cast<std::int32_t>(bits);
            case PlyScalar::UInt32: return static_cast<std::uint32_t>(bits);
            case PlyScalar::Float32: return std::bit_cast<float>(static_cast<std::uint32_t>(bits));
            case PlyScalar::Float64: return std::bit_cast<double>(bits);
        }
        return 0;
    }

    /// Precondition: `type` is an integer type (the header guarantees it).
    long long readInteger(PlyScalar type) { return static_cast<long long>(readReal(type)); }

    void skip(PlyScalar type) { take(plyScalarSize(type)); }

    void skipList(PlyScalar countType, PlyScalar valueType) {
        const long long n = readInteger(countType);
        if (n < 0) throw PlyDataError{"negative list length " + std::to_string(n)};
        const std::uint64_t bytes = static_cast<std::uint64_t>(n) * plyScalarSize(valueType);  // n < 2^32
        if (bytes > data_.size() - pos_) throw PlyDataError{"unexpected end of data"};
        pos_ += static_cast<std::size_t>(bytes);
    }

    std::string where() const { return "byte " + std::to_string(base_ + pos_) + ": "; }

private:
    const unsigned char* take(std::size_t n) {
        if (n > data_.size() - pos_) throw PlyDataError{"unexpected end of data"};
        const auto* p = reinterpret_cast<const unsigned char*>(data_.data()) + pos_;
        pos_ += n;
        return p;
    }

    std::string_view data_;
    std::size_t base_;
    std::size_t pos_ = 0;
    bool bigEndian_;
};

/// ASCII values: whitespace-separated tokens (line breaks are not significant).
class AsciiSource {
public:
    AsciiSource(std::string_view data, int firstLine) : tokens_(data, firstLine) {}

    double readReal(PlyScalar) {
        const std::string_view t = token();
        double v = 0;
        if (!parseDouble(t, v)) throw PlyDataError{"bad number " + quoted(t)};
        return v;
    }

    long long readInteger(PlyScalar) {
        const std::string_view t = token();
        long long v = 0;
        if (!parseInteger(t, v)) throw PlyDataError{"bad integer " + quoted(t)};
        return v;
    }

    void skip(PlyScalar) { token(); }

    void skipList(PlyScalar countType, PlyScalar) {
        const long long n = readInteger(countType);
        if (n < 0) throw PlyDataError{"negative list length " + std::to_string(n)};
        for (long long i = 0; i < n; ++i) token();  // each step consumes input or fails
    }

    std::string where() const { return "line " + std::to_string(tokens_.lineNumber()) + ": "; }

private:
    std::string_view token() {
        std::string_view t;
        if (!tokens_.next(t)) throw PlyDataError{"unexpected end of file"};
        return t;
    }

    TokenStream tokens_;
};

template <class Source>
void readBody(Source& source, const PlyHeader& header, TriangleMesh& mesh, FaceCollector& faces,
              const std::string& name) {
    const auto vertexCount = static_cast<long long>(header.elements[static_cast<std::size_t>(header.vertexElement)].count);
    std::vector<int> corners;
    const PlyElement* element = nullptr;
    std::uint64_t record = 0;
    try {
        for (std::size_t e = 0; e < header.elements.size(); ++e) {
            element = &header.elements[e];
            const bool isVertex = static_cast<int>(e) == header.vertexElement;
            const bool isFace = static_cast<int>(e) == header.faceElement;
            if (element->properties.empty()) continue;
            for (record = 0; record < element->count; ++record) {
                double xyz[3] = {0, 0, 0};
                for (std::size_t p = 0; p < element->properties.size(); ++p) {
                    const PlyProperty& prop = element->properties[p];
                    const int pi = static_cast<int>(p);
                    if (isVertex && (pi == header.x || pi == header.y || pi == header.z)) {
                        xyz[pi == header.x ? 0 : pi == header.y ? 1 : 2] = source.readReal(prop.valueType);
                    } else if (isFace && pi == header.faceIndices) {
                        const long long n = source.readInteger(prop.countType);
                        if (n < 3) throw PlyDataError{"face has " + std::to_string(n) + " corners (need at least 3)"};
                        corners.clear();
                        for (long long k = 0; k < n; ++k) {
                            const long long index = source.readInteger(prop.valueType);
                            if (index < 0 || index >= vertexCount)
                                throw PlyDataError{"vertex index " + std::to_string(index) + " out of range (mesh has " +
                                                   std::to_string(vertexCount) + " vertices)"};
                            corners.push_back(static_cast<int>(index));
                        }
                        faces.addPolygon(corners);
                    } else if (prop.isList) {
                        source.skipList(prop.countType, prop.valueType);
                    } else {
                        source.skip(prop.valueType);
                    }
                }
                if (isVertex) {
                    if (!isFinitePoint(xyz[0], xyz[1], xyz[2]))
                        throw PlyDataError{"non-finite coordinate (NaN or infinity)"};
                    mesh.vertices.emplace_back(xyz[0], xyz[1], xyz[2]);
                }
            }
        }
    } catch (const PlyDataError& error) {
        throwInput(name, source.where() + element->name + " " + std::to_string(record) + " of " +
                             std::to_string(element->count) + ": " + error.problem);
    }
}

const char* encodingName(PlyEncoding encoding) {
    switch (encoding) {
        case PlyEncoding::Ascii: return "PLY (ascii)";
        case PlyEncoding::BinaryLittleEndian: return "PLY (binary little endian)";
        case PlyEncoding::BinaryBigEndian: return "PLY (binary big endian)";
    }
    return "PLY";
}

}  // namespace

TriangleMesh readPly(std::string_view bytes, const std::string& name, MeshImportReport& report) {
    const PlyHeader header = parsePlyHeader(bytes, name);
    requireMeshFacesWithinLimit(static_cast<long long>(std::min<std::uint64_t>(
        header.elements[static_cast<std::size_t>(header.faceElement)].count, 1ULL << 62)), name);
    report.format = encodingName(header.encoding);
    TriangleMesh mesh;
    FaceCollector faces(mesh, report);
    // parsePlyHeader() has checked that the counts fit in the data, so these are bounded.
    mesh.vertices.reserve(static_cast<std::size_t>(header.elements[static_cast<std::size_t>(header.vertexElement)].count));
    mesh.faces.reserve(static_cast<std::size_t>(header.elements[static_cast<std::size_t>(header.faceElement)].count));
    const std::string_view data = bytes.substr(header.dataOffset);
    if (header.encoding == PlyEncoding::Ascii) {
        AsciiSource source(data, header.dataLine);
        readBody(source, header, mesh, faces, name);
    } else {
        BinarySource source(data, header.dataOffset, header.encoding == PlyEncoding::BinaryBigEndian);
        readBody(source, header, mesh, faces, name);
    }
    return mesh;
}

void writePly(std::ostream& out, const TriangleMesh& mesh, bool binary) {
    std::string text = "ply\nformat ";
    text += binary ? "binary_little_endian" : "ascii";
    text += " 1.0\ncomment written by Zoomorph\nelement vertex ";
    appendInteger(text, mesh.vertexCount());
    text += "\nproperty double x\nproperty double y\nproperty double z\nelement face ";
    appendInteger(text, mesh.faceCount());
    text += "\nproperty list uchar int vertex_indices\nend_header\n";

    // Written in chunks: bounded memory, few stream calls.
    constexpr std::size_t kChunk = 1 << 16;
    auto flushIfFull = [&](bool force) {
        if (force || text.size() >= kChunk) {
            out.write(text.data(), static_cast<std::streamsize>(text.size()));
            text.clear();
        }
    };
    for (const Vec3& v : mesh.vertices) {
        for (int k = 0; k < 3; ++k) {
            if (binary) {
                appendFloat64LE(text, v[k]);
            } else {
                if (k) text += ' ';
                appendShortest(text, v[k]);
            }
        }
        if (!binary) text += '\n';
        flushIfFull(false);
    }
    for (const Tri& t : mesh.faces) {
        if (binary) {
            text += static_cast<char>(3);
            for (int k = 0; k < 3; ++k) appendLittleEndian(text, static_cast<std::uint32_t>(t[k]), 4);
        } else {
            text += '3';
            for (int k = 0; k < 3; ++k) {
                text += ' ';
                appendInteger(text, t[k]);
            }
            text += '\n';
        }
        flushIfFull(false);
    }
    flushIfFull(true);
}

}  // namespace zm::io_detail
