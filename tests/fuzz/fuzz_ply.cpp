// libFuzzer target: the own PLY reader (app/engine/io/PlyFormat.cpp) via readMeshFromMemory.
#include "FuzzMesh.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return zm::fuzz::fuzzMesh(data, size, zm::MeshFormat::Ply);
}
