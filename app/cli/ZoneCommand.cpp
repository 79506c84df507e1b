// `zoomorph zone --base SHAPE --points FILE [--seg FILE] [--annotations FILE] [--json]
//  [--no-repair] [--proxy-faces N]`
// The zone r(p) of Eq. (1) (Section 6.1) of each point of FILE with respect to the base
// shape's volumetric design restriction: one line per point, 1 (free) or -1
// (restricted); with --json an array of {zone, inside, distance, face}. Face indices
// refer to the mesh as loaded (after the safe repairs unless --no-repair). With
// --proxy-faces, the zones of the base's proxy of N faces, as the energy sees them
// (face indices are then the proxy's).
#include "ArgParser.h"
#include "Commands.h"
#include "ShapeArgument.h"

#include "core/Error.h"
#include "proxy/ShapeProxy.h"
#include "vdr/PointList.h"
#include "vdr/ZoneField.h"

#include <nlohmann/json.hpp>

#include <iostream>

namespace zm::cli {

namespace {

std::string describeLabel(const VdrLabel& l) {
    return std::string(l.infinite() ? "infinite " : "finite ") + (l.alpha() > 0 ? "free" : "restricted");
}

}  // namespace

int runZone(const Args& args) {
    ArgParser p;
    p.option("base").option("points").option("seg").option("annotations").flag("json").flag("no-repair").option("proxy-faces");
    p.parse(args);
    const char* usage = "usage: zoomorph zone --base SHAPE --points FILE [--seg FILE] [--proxy-faces N] [--json]";
    if (!p.positionals().empty() || !p.has("base") || !p.has("points")) throw UsageError("", usage);

    // Points first: a bad points file is reported before a possibly slow shape load.
    const std::vector<Vec3> points = readPointList(p.value("points"));
    const LoadedShape loaded = resolveShapeArgument(
        p.value("base"), {p.value("seg"), p.value("annotations"), !p.has("no-repair")});
    for (const std::string& w : loaded.warnings) std::cerr << "warning: " << w << "\n";

    std::unique_ptr<Shape> proxy;
    if (p.has("proxy-faces"))
        proxy = makeProxyShape(loaded.shape, static_cast<int>(p.number("proxy-faces", 4000, 4, 1e7)), nullptr);
    const ZoneField field(proxy ? *proxy : loaded.shape);
    ZoneQueryResult result;
    field.evaluate(points, result);

    if (p.has("json")) {
        auto j = nlohmann::ordered_json::array();
        for (std::size_t i = 0; i < result.size(); ++i)
            j.push_back({{"zone", static_cast<int>(result.zone[i])},
                         {"inside", result.inside[i] != 0},
                         {"distance", result.distance[i]},
                         {"face", result.face[i]},
                         {"faceLabel", describeLabel(field.labels()[static_cast<std::size_t>(result.face[i])])}});
        std::cout << j.dump(2) << "\n";
    } else {
        std::string out;
        out.reserve(3 * result.size());
        for (std::size_t i = 0; i < result.size(); ++i) out += result.zone[i] > 0 ? "1\n" : "-1\n";
        std::cout << out;
    }
    std::cout.flush();
    if (!std::cout) throw IoError("", "cannot write to standard output");
    return kExitOk;
}

}  // namespace zm::cli
