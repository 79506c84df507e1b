// libFuzzer target: glTF 2.0 / GLB through the import layer (io/AssimpImport.cpp, assimp).
// Inputs starting with the GLB magic "glTF" are read as GLB, all others as .gltf JSON.
// IoError is accepted: a .gltf may name external buffers, looked up relative to the
// working directory (fuzz.sh runs the targets in an empty folder).
#include "FuzzMesh.h"

#include <cstring>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const bool glb = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
    return zm::fuzz::fuzzMesh(data, size, glb ? zm::MeshFormat::Glb : zm::MeshFormat::Gltf, /*ioAllowed=*/true);
}
