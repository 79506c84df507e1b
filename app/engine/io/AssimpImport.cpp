// glTF 2.0 (.gltf, .glb) import through assimp — the only file that includes assimp,
// so the dependency stays private to zm_io. Assimp triangulates polygons and joins
// identical vertices; here all meshes of the scene are merged into one, each placed
// by the accumulated transform of every node that references it. Points and lines are
// dropped. Assimp is not hardened against hostile input the way the own parsers are.
#include "io/FormatCodecs.h"
#include "io/MeshBuilder.h"

#include <assimp/BaseImporter.h>
#include <assimp/Importer.hpp>
#include <assimp/MemoryIOWrapper.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cmath>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

namespace zm::io_detail {
namespace {

constexpr unsigned kFlags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_ValidateDataStructure;

const char* formatName(MeshFormat format) { return format == MeshFormat::Glb ? "GLB" : "glTF"; }

/// Assimp's messages can span lines; ours are one line.
std::string oneLine(std::string text) {
    for (char& c : text)
        if (c == '\n' || c == '\r' || c == '\t') c = ' ';
    while (!text.empty() && text.back() == ' ') text.pop_back();
    return text.empty() ? std::string("unknown error") : text;
}

/// True when one of assimp's glTF importers accepts the file. Without this check assimp,
/// when its glTF reader declines a file, tries every other importer by content
/// signature (3DS, ASE, X, MD5, ...), so a malformed .gltf reached some forty parsers
/// never meant to be exposed (found by tests/fuzz/fuzz_gltf).
bool gltfImporterAccepts(const Assimp::Importer& importer, const std::string& file, Assimp::IOSystem* io) {
    for (std::size_t i = 0; i < importer.GetImporterCount(); ++i) {
        const aiImporterDesc* desc = importer.GetImporterInfo(i);
        if (!desc || !desc->mFileExtensions) continue;
        std::istringstream extensions(desc->mFileExtensions);
        bool gltf = false;
        for (std::string e; extensions >> e;) gltf = gltf || e == "gltf" || e == "glb";
        Assimp::BaseImporter* reader = importer.GetImporter(i);
        if (gltf && reader && reader->CanRead(file, io, /*checkSig=*/false)) return true;
    }
    return false;
}

[[noreturn]] void throwNotGltf(const std::string& name, MeshFormat format) {
    throwInput(name, std::string("cannot import ") + formatName(format) + ": not a valid glTF 2.0 file");
}

/// GLB: the header (magic, version, total length) and the length of the first chunk
/// (glTF 2; the content length in glTF 1) must fit in the file. assimp allocates the
/// declared chunk length before comparing it with the file: a 600-byte GLB declaring a
/// 4 GB chunk made it allocate 4 GB (found by tests/fuzz/fuzz_gltf).
void checkGlbHeader(std::string_view head, std::uint64_t fileSize, const std::string& name) {
    auto u32 = [&](std::size_t at) {
        std::uint32_t v = 0;
        for (int b = 3; b >= 0; --b) v = (v << 8) | static_cast<unsigned char>(head[at + b]);
        return static_cast<std::uint64_t>(v);
    };
    if (head.size() < 20 || head.substr(0, 4) != "glTF") throwNotGltf(name, MeshFormat::Glb);
    const std::uint64_t total = u32(8), chunk = u32(12);
    if (total > fileSize || chunk + 20 > total)
        throwInput(name, "cannot import GLB: the header declares " + std::to_string(total) + " bytes with a first chunk of " +
                             std::to_string(chunk) + ", but the file has " + std::to_string(fileSize) + " bytes");
}

/// One assimp mesh as a TriangleMesh (triangles only), in the mesh's own frame.
TriangleMesh convertMesh(const aiMesh& in, const std::string& name) {
    TriangleMesh out;
    out.vertices.reserve(in.mNumVertices);
    for (unsigned v = 0; v < in.mNumVertices; ++v) {
        const aiVector3D& p = in.mVertices[v];
        if (!isFinitePoint(p.x, p.y, p.z)) throwInput(name, "mesh has a non-finite vertex coordinate (NaN or infinity)");
        out.vertices.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < in.mNumFaces; ++f) {
        const aiFace& face = in.mFaces[f];
        if (face.mNumIndices != 3) continue;  // points and lines
        for (unsigned k = 0; k < 3; ++k)
            if (face.mIndices[k] >= in.mNumVertices) throwInput(name, "face index out of range in the scene");
        out.faces.emplace_back(static_cast<int>(face.mIndices[0]), static_cast<int>(face.mIndices[1]),
                               static_cast<int>(face.mIndices[2]));
    }
    return out;
}

TriangleMesh mergeScene(const aiScene& scene, const std::string& name) {
    TriangleMesh merged;
    if (!scene.mRootNode) return merged;
    // Iterative depth-first walk (no recursion: the depth is input controlled).
    std::vector<std::pair<const aiNode*, aiMatrix4x4>> stack{{scene.mRootNode, scene.mRootNode->mTransformation}};
    while (!stack.empty()) {
        const auto [node, toWorld] = stack.back();
        stack.pop_back();
        if (node->mNumMeshes > 0) {
            Eigen::Matrix3d A;
            A << toWorld.a1, toWorld.a2, toWorld.a3, toWorld.b1, toWorld.b2, toWorld.b3, toWorld.c1, toWorld.c2, toWorld.c3;
            const Vec3 t(toWorld.a4, toWorld.b4, toWorld.c4);
            if (!A.allFinite() || !t.allFinite()) throwInput(name, "node transform is not finite");
            for (unsigned i = 0; i < node->mNumMeshes; ++i) {
                const unsigned m = node->mMeshes[i];
                if (m >= scene.mNumMeshes || !scene.mMeshes[m]) throwInput(name, "node references a missing mesh");
                TriangleMesh part = convertMesh(*scene.mMeshes[m], name);
                part.transform(A, t);  // also flips the winding of mirrored instances
                merged.append(part);
            }
        }
        for (unsigned c = 0; c < node->mNumChildren; ++c)
            if (node->mChildren[c]) stack.emplace_back(node->mChildren[c], toWorld * node->mChildren[c]->mTransformation);
    }
    for (const Vec3& v : merged.vertices)
        if (!v.allFinite()) throwInput(name, "transformed vertex coordinate is not finite");
    return merged;
}

TriangleMesh sceneOrThrow(Assimp::Importer& importer, const aiScene* scene, MeshFormat format, const std::string& name,
                          MeshImportReport& report) {
    report.format = formatName(format);
    if (!scene) {
        std::string why = oneLine(importer.GetErrorString());
        // Assimp's glTF reader declines files it cannot parse; say what that means.
        if (why.rfind("No suitable reader found", 0) == 0) why = "not a valid glTF 2.0 file";
        throwInput(name, std::string("cannot import ") + formatName(format) + ": " + why);
    }
    if (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)
        throwInput(name, std::string("cannot import ") + formatName(format) + ": the scene is incomplete");
    return mergeScene(*scene, name);
}

}  // namespace

TriangleMesh readAssimpFile(const std::string& path, MeshFormat format, MeshImportReport& report) {
    try {
        if (format == MeshFormat::Glb) {
            char head[20] = {};
            std::ifstream in(path, std::ios::binary);
            in.read(head, sizeof head);
            std::error_code ec;
            const auto size = std::filesystem::file_size(path, ec);
            if (!ec) checkGlbHeader(std::string_view(head, static_cast<std::size_t>(in.gcount())), size, path);
        }
        Assimp::Importer importer;
        if (!gltfImporterAccepts(importer, path, importer.GetIOHandler())) throwNotGltf(path, format);
        const aiScene* scene = importer.ReadFile(path, kFlags);
        return sceneOrThrow(importer, scene, format, path, report);
    } catch (const Error&) {
        throw;
    } catch (const std::exception& e) {
        throwInput(path, std::string("cannot import ") + formatName(format) + ": " + oneLine(e.what()));
    }
}

TriangleMesh readAssimpMemory(std::string_view bytes, MeshFormat format, const std::string& name,
                              MeshImportReport& report) {
    try {
        if (format == MeshFormat::Glb) checkGlbHeader(bytes.substr(0, 20), bytes.size(), name);
        Assimp::Importer importer;
        const char* hint = format == MeshFormat::Glb ? "glb" : "gltf";
        // The name ReadFileFromMemory gives the buffer, so that CanRead sees the same file.
        Assimp::MemoryIOSystem memory(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(), nullptr);
        if (!gltfImporterAccepts(importer, std::string(AI_MEMORYIO_MAGIC_FILENAME) + "." + hint, &memory))
            throwNotGltf(name, format);
        const aiScene* scene = importer.ReadFileFromMemory(bytes.data(), bytes.size(), kFlags, hint);
        return sceneOrThrow(importer, scene, format, name, report);
    } catch (const Error&) {
        throw;
    } catch (const std::exception& e) {
        throwInput(name, std::string("cannot import ") + formatName(format) + ": " + oneLine(e.what()));
    }
}

}  // namespace zm::io_detail
