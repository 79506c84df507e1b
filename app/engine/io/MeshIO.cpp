// Dispatch by format plus the rules shared by all formats: the extension table, the
// "no faces" rule for reading and the preconditions for writing.
#include "io/MeshIO.h"

#include "core/Error.h"
#include "io/AtomicFile.h"
#include "io/FormatCodecs.h"
#include "io/MeshLimits.h"

#include <cmath>
#include <filesystem>

namespace zm {
namespace {

struct ExtensionEntry {
    const char* extension;
    MeshFormat format;
    bool exportable;
};

constexpr ExtensionEntry kExtensions[] = {
    {"off", MeshFormat::Off, true}, {"obj", MeshFormat::Obj, true},    {"ply", MeshFormat::Ply, true},
    {"stl", MeshFormat::Stl, true}, {"gltf", MeshFormat::Gltf, false}, {"glb", MeshFormat::Glb, false},
};

std::string lowerExtension(const std::string& path) {
    const std::size_t slash = path.find_last_of('/');
    const std::size_t dot = path.find_last_of('.');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return {};
    std::string ext = path.substr(dot + 1);
    for (char& c : ext)
        if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    return ext;
}

std::string extensionList(bool exportOnly) {
    std::string list;
    for (const ExtensionEntry& e : kExtensions) {
        if (exportOnly && !e.exportable) continue;
        if (!list.empty()) list += ", ";
        list += e.extension;
    }
    return list;
}

void requireFaces(const TriangleMesh& mesh, const std::string& name) {
    if (mesh.faces.empty()) throw InputError(name, "file contains no faces");
    // Formats without a declared count (OBJ, ASCII STL, glTF) and triangulated polygons.
    requireMeshFacesWithinLimit(static_cast<long long>(mesh.faces.size()), name);
}

void checkWritable(const TriangleMesh& mesh, const std::string& path) {
    if (mesh.faces.empty()) throw UsageError(path, "cannot write a mesh without faces");
    for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
        if (!mesh.vertices[v].allFinite())
            throw UsageError(path, "cannot write: vertex " + std::to_string(v) + " has a non-finite coordinate");
    const int n = mesh.vertexCount();
    for (std::size_t f = 0; f < mesh.faces.size(); ++f)
        for (int k = 0; k < 3; ++k)
            if (mesh.faces[f][k] < 0 || mesh.faces[f][k] >= n)
                throw UsageError(path, "cannot write: face " + std::to_string(f) + " uses vertex " +
                                           std::to_string(mesh.faces[f][k]) + " but the mesh has " +
                                           std::to_string(n) + " vertices");
}

}  // namespace

std::optional<MeshFormat> formatFromPath(const std::string& path) {
    const std::string ext = lowerExtension(path);
    for (const ExtensionEntry& e : kExtensions)
        if (ext == e.extension) return e.format;
    return std::nullopt;
}

TriangleMesh readMesh(const std::string& path, MeshImportReport* report) {
    // File problems come before extension problems: "missing" is the better message.
    requireReadableFile(path);
    std::error_code sizeError;
    const auto bytes = std::filesystem::file_size(path, sizeError);
    if (!sizeError) requireMeshFileWithinLimit(static_cast<long long>(bytes), path);
    const std::optional<MeshFormat> format = formatFromPath(path);
    if (!format)
        throw UsageError(path, "unsupported mesh file extension (supported: " + extensionList(false) + ")");
    if (*format == MeshFormat::Gltf || *format == MeshFormat::Glb) {
        // From the file, so that a .gltf's external buffers and images resolve.
        MeshImportReport local;
        TriangleMesh mesh = io_detail::readAssimpFile(path, *format, local);
        requireFaces(mesh, path);
        if (report) *report = local;
        return mesh;
    }
    return readMeshFromMemory(readFileToString(path), *format, path, report);
}

TriangleMesh readMeshFromMemory(const std::string& bytes, MeshFormat format, const std::string& nameForMessages,
                                MeshImportReport* report) {
    if (bytes.empty()) throw InputError(nameForMessages, "file is empty");
    MeshImportReport local;
    TriangleMesh mesh;
    const std::string_view view(bytes);
    switch (format) {
        case MeshFormat::Off: mesh = io_detail::readOff(view, nameForMessages, local); break;
        case MeshFormat::Obj: mesh = io_detail::readObj(view, nameForMessages, local); break;
        case MeshFormat::Ply: mesh = io_detail::readPly(view, nameForMessages, local); break;
        case MeshFormat::Stl: mesh = io_detail::readStl(view, nameForMessages, local); break;
        case MeshFormat::Gltf:
        case MeshFormat::Glb: mesh = io_detail::readAssimpMemory(view, format, nameForMessages, local); break;
    }
    requireFaces(mesh, nameForMessages);
    if (report) *report = local;
    return mesh;
}

void writeMesh(const std::string& path, const TriangleMesh& mesh, const MeshWriteOptions& options) {
    const std::optional<MeshFormat> format = formatFromPath(path);
    if (!format || *format == MeshFormat::Gltf || *format == MeshFormat::Glb)
        throw UsageError(path, "cannot export to this file extension (supported: " + extensionList(true) + ")");
    checkWritable(mesh, path);
    writeFileAtomically(path, [&](std::ostream& out) {
        switch (*format) {
            case MeshFormat::Off: io_detail::writeOff(out, mesh); break;
            case MeshFormat::Obj: io_detail::writeObj(out, mesh); break;
            case MeshFormat::Ply: io_detail::writePly(out, mesh, options.binary); break;
            case MeshFormat::Stl: io_detail::writeStl(out, mesh, options.binary); break;
            case MeshFormat::Gltf:
            case MeshFormat::Glb: break;  // excluded above
        }
    });
}

std::vector<std::string> supportedImportExtensions() {
    std::vector<std::string> list;
    for (const ExtensionEntry& e : kExtensions) list.emplace_back(e.extension);
    return list;
}

std::vector<std::string> supportedExportExtensions() {
    std::vector<std::string> list;
    for (const ExtensionEntry& e : kExtensions)
        if (e.exportable) list.emplace_back(e.extension);
    return list;
}

}  // namespace zm
