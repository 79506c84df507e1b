#pragma once
// The size of mesh Zoomorph accepts (issue 8, bounded resources). Every command works on
// proxies of a few thousand faces (DesignProblem, ProblemOptions::baseProxyFaces), but the
// full-resolution mesh is read, validated, deformed and merged, which costs up to about
// 500 bytes per face as a base and 1.6 KB per face as an animal in `zoomorph design`
// (measured, docs/reliability.md "Very large meshes"): the default keeps a design under
// about 5 GB. Larger meshes are refused while reading — from the count a header declares
// (OFF, PLY, binary STL) before anything is allocated for it, or from the faces read (OBJ,
// ASCII STL, glTF) — with an InputError naming the file and the limit, instead of
// exhausting memory later.
//
// The limit is kDefaultMaxMeshFaces, or the environment variable ZOOMORPH_MAX_FACES (a
// positive integer) for machines with more or less memory and for tests. A file larger
// than kMaxBytesPerFace × limit is refused before it is read into memory.
#include <string>

namespace zm {

inline constexpr long long kDefaultMaxMeshFaces = 3'000'000;
/// A generous bound on the bytes one face takes in any supported format (an OBJ face with
/// normals and texture coordinates, plus its share of the vertex lines).
inline constexpr long long kMaxBytesPerFace = 200;

/// The limit in effect (ZOOMORPH_MAX_FACES, else the default).
long long maxMeshFaces();

/// Throws InputError(file, "the mesh has N faces, more than Zoomorph opens (L, ...)").
void requireMeshFacesWithinLimit(long long faces, const std::string& file);

/// Throws InputError(file, ...) when a mesh file of `bytes` bytes exceeds kMaxBytesPerFace × limit.
void requireMeshFileWithinLimit(long long bytes, const std::string& file);

}  // namespace zm
