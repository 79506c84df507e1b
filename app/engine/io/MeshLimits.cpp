#include "io/MeshLimits.h"

#include "core/Error.h"

#include <cstdlib>

namespace zm {
namespace {

std::string howToChange() {
    return "set ZOOMORPH_MAX_FACES to raise the limit on a machine with more memory, or simplify the mesh first";
}

}  // namespace

long long maxMeshFaces() {
    if (const char* text = std::getenv("ZOOMORPH_MAX_FACES")) {
        char* end = nullptr;
        const long long v = std::strtoll(text, &end, 10);
        if (end != text && *end == '\0' && v > 0) return v;
    }
    return kDefaultMaxMeshFaces;
}

void requireMeshFacesWithinLimit(long long faces, const std::string& file) {
    const long long limit = maxMeshFaces();
    if (faces > limit)
        throw InputError(file, "the mesh has " + std::to_string(faces) + " faces, more than Zoomorph opens (" +
                                   std::to_string(limit) + " faces; " + howToChange() + ")");
}

void requireMeshFileWithinLimit(long long bytes, const std::string& file) {
    const long long limit = maxMeshFaces();
    if (bytes / kMaxBytesPerFace > limit)
        throw InputError(file, "the file has " + std::to_string(bytes) + " bytes, more than a mesh of at most " +
                                   std::to_string(limit) + " faces takes (" + std::to_string(kMaxBytesPerFace) +
                                   " bytes per face; " + howToChange() + ")");
}

}  // namespace zm
