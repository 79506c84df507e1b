#pragma once
// Internal to zm_io: the pieces every reader shares — error messages with line
// numbers, the finite-coordinate check, polygon fan triangulation and the rule that
// reservations from a declared count are capped by what the input can hold.
#include "core/Error.h"
#include "geometry/TriangleMesh.h"
#include "io/MeshIO.h"
#include "io/MeshLimits.h"

#include <cstddef>
#include <string>
#include <vector>

namespace zm::io_detail {

/// Throws InputError(file, "line N: problem").
[[noreturn]] void throwAtLine(const std::string& file, int line, const std::string& problem);
/// Throws InputError(file, problem).
[[noreturn]] void throwInput(const std::string& file, const std::string& problem);

/// Largest vertex count a TriangleMesh can index (Tri holds int).
constexpr long long kMaxVertices = 0x7fffffffLL;

/// A declared count that is plausible for the input may still be too large to
/// reserve at once; growth past this happens naturally while reading.
inline std::size_t cappedReserve(unsigned long long declared, std::size_t inputBytes,
                                 std::size_t minBytesPerItem) {
    const std::size_t fit = inputBytes / (minBytesPerItem ? minBytesPerItem : 1) + 1;
    return static_cast<std::size_t>(declared < fit ? declared : fit);
}

/// Collects faces of any size and fan-triangulates them: (p0, pk, pk+1).
/// Preconditions: every index given to addPolygon() is a valid vertex index and the
/// polygon has at least 3 corners (callers check, because they know the line).
/// Polygons are assumed planar and convex; a fan keeps the winding, hence the orientation.
class FaceCollector {
public:
    FaceCollector(TriangleMesh& mesh, MeshImportReport& report) : mesh_(mesh), report_(report) {}
    void addPolygon(const std::vector<int>& corners);
    void addTriangle(int a, int b, int c) { mesh_.faces.emplace_back(a, b, c); }

private:
    TriangleMesh& mesh_;
    MeshImportReport& report_;
};

/// True when all three coordinates are finite numbers.
bool isFinitePoint(double x, double y, double z);

}  // namespace zm::io_detail
