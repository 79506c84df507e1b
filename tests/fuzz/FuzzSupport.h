#pragma once
// Shared checks of the libFuzzer targets in tests/fuzz/. The contract of every parser:
// any byte sequence either parses into a value that satisfies its invariants or throws
// zm::InputError. Anything else — a crash, a sanitizer report, a hang, an out-of-memory,
// another exception type, a result that breaks an invariant — is a bug, reported here
// by abort() so that libFuzzer records the input.
#include "core/Error.h"
#include "geometry/TriangleMesh.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

namespace zm::fuzz {

inline std::string bytesOf(const std::uint8_t* data, std::size_t size) {
    return std::string(reinterpret_cast<const char*>(data), size);
}

[[noreturn]] inline void fail(const char* what) {
    std::fprintf(stderr, "fuzz: invariant broken: %s\n", what);
    std::abort();
}

/// Runs `parse`; returns true when it succeeded, false on an InputError (also IoError
/// when `ioAllowed`). Every other exception is a finding.
template <typename F>
bool expectParsedOrInputError(F&& parse, bool ioAllowed = false) {
    try {
        parse();
        return true;
    } catch (const InputError& e) {
        if (std::string(e.what()).find('\n') != std::string::npos) fail("error message spans lines");
        return false;
    } catch (const IoError& e) {
        if (!ioAllowed) {
            std::fprintf(stderr, "fuzz: unexpected IoError: %s\n", e.what());
            std::abort();
        }
        return false;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "fuzz: unexpected exception (not zm::InputError): %s\n", e.what());
        std::abort();
    }
}

/// A mesh returned by a reader: at least one face, finite coordinates, indices in range.
inline void checkMesh(const TriangleMesh& mesh) {
    if (mesh.faces.empty()) fail("mesh without faces returned");
    for (const Vec3& v : mesh.vertices)
        if (!v.allFinite()) fail("non-finite vertex returned");
    for (const Tri& t : mesh.faces)
        for (int k = 0; k < 3; ++k)
            if (t[k] < 0 || t[k] >= mesh.vertexCount()) fail("face index out of range returned");
}

}  // namespace zm::fuzz
