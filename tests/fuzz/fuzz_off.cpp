// libFuzzer target: the own OFF reader (app/engine/io/OffFormat.cpp) via readMeshFromMemory.
#include "FuzzMesh.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return zm::fuzz::fuzzMesh(data, size, zm::MeshFormat::Off);
}
