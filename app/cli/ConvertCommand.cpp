// `zoomorph convert IN OUT [--seg FILE] [--up AXIS] [--rotate R] [--ascii] [--mesh-only]`
// Converts a shape to another mesh format; writes the sidecars beside OUT unless
// --mesh-only. --up AXIS declares the input's current up axis and makes it upright (+y).
#include "ArgParser.h"
#include "Commands.h"
#include "ShapeArgument.h"

#include "core/Error.h"
#include "shape/Reorient.h"

#include <filesystem>
#include <iostream>

namespace zm::cli {
namespace fs = std::filesystem;

namespace {

void applyOrientationOptions(const ArgParser& p, const LoadedShape& loaded, Shape& shape) {
    for (const std::string& r : p.values("rotate")) rotateShape(shape, parseRotation(r));
    if (p.has("up")) {
        UpAxis up;
        try {
            up = UpAxis::parse(p.value("up"));
        } catch (const InputError& e) {
            throw UsageError("", std::string("option --up: ") + e.what());
        }
        makeUpright(shape, up);
    }
    if (p.has("rotate") || p.has("up"))
        if (const std::string caveat = rotationCaveat(shape); !caveat.empty())
            std::cerr << "warning: " << (loaded.annotationsPath.empty() ? loaded.meshPath : loaded.annotationsPath) << ": " << caveat << "\n";
}

int writeConverted(const ArgParser& p, Shape& shape, const std::string& out) {
    const fs::path outPath(out);
    if (!formatFromPath(out))
        throw UsageError("", "cannot tell the output format of '" + out + "' (use .obj .ply .stl .off)");
    if (p.has("mesh-only")) {
        MeshWriteOptions w;
        w.binary = !p.has("ascii");
        writeMesh(out, shape.mesh, w);
    } else {
        std::string ext = outPath.extension().string().substr(1);
        const std::string dir = outPath.parent_path().empty() ? "." : outPath.parent_path().string();
        saveShape(shape, dir, outPath.stem().string(), ext);
    }
    std::cerr << "wrote " << out << " (" << shape.mesh.vertexCount() << " vertices, "
              << shape.mesh.faceCount() << " faces)\n";
    return kExitOk;
}

}  // namespace

int runConvert(const Args& args) {
    ArgParser p;
    p.option("seg").option("annotations").option("up").option("rotate", true).flag("ascii").flag("mesh-only");
    p.parse(args);
    if (p.positionals().size() != 2)
        throw UsageError("", "usage: zoomorph convert IN OUT [--seg FILE] [--up AXIS] [--rotate AXIS:DEG] [--ascii] [--mesh-only]");
    LoadedShape loaded = resolveShapeArgument(p.positionals()[0], {p.value("seg"), p.value("annotations")});
    applyOrientationOptions(p, loaded, loaded.shape);
    return writeConverted(p, loaded.shape, p.positionals()[1]);
}

int runReorient(const Args& args) {
    ArgParser p;
    p.option("seg").option("annotations").option("up").option("rotate", true).option("output").flag("ascii").flag("mesh-only");
    p.parse(args);
    if (p.positionals().size() != 1 || (!p.has("up") && !p.has("rotate")))
        throw UsageError("", "usage: zoomorph reorient SHAPE --up AXIS|--rotate AXIS:DEG [-o OUT]");
    LoadedShape loaded = resolveShapeArgument(p.positionals()[0], {p.value("seg"), p.value("annotations")});
    applyOrientationOptions(p, loaded, loaded.shape);
    const std::string out = p.value("output", loaded.meshPath);
    if (out.rfind("default:", 0) == 0) throw UsageError("", "give -o OUT to save a default-library shape");
    return writeConverted(p, loaded.shape, out);
}

}  // namespace zm::cli
