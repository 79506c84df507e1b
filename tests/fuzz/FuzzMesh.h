#pragma once
// One mesh format's reader through the import layer (readMeshFromMemory).
#include "FuzzSupport.h"
#include "io/MeshIO.h"

namespace zm::fuzz {
inline int fuzzMesh(const std::uint8_t* data, std::size_t size, MeshFormat format, bool ioAllowed = false) {
    const std::string bytes = bytesOf(data, size);
    expectParsedOrInputError([&] { checkMesh(readMeshFromMemory(bytes, format, "fuzz")); }, ioAllowed);
    return 0;
}
}  // namespace zm::fuzz
