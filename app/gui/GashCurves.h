#pragma once
// The gash curves of a design (Section 6.3, Eq. 7): where the surface of the (deformed)
// base cuts the surface of the (deformed, placed) animal. Along these curves the merge
// joins the two; where the animal's restricted geometry is removed beyond them, a cut
// shows (a gash). The viewport draws them in red over the design result.
//
// Geometry: the design session's problem and configuration are evaluated once more to
// get the deformed proxies of both shapes (the meshes the energy terms saw); every
// animal triangle that crosses the plane of a base triangle gives the part of that
// crossing line inside the base triangle. Each segment therefore lies exactly on the
// base surface (up to rounding). Brute force over triangle pairs with bounding-box
// rejection: ~4000 × 4000 proxy faces, tens of milliseconds.
#include "geometry/TriangleMesh.h"

#include <array>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace zm {
class PluginHost;
}
namespace zm::doc {
struct DesignSession;
}

namespace zm::gui {

struct CurveSegment {
    Vec3 a, b;
};

/// The segments where `cutter` crosses `surface` (each on a triangle of `surface`).
std::vector<CurveSegment> surfaceCrossings(const TriangleMesh& surface, const TriangleMesh& cutter);

struct GashCurves {
    std::vector<CurveSegment> segments;  ///< in the base's frame (the design result's)
    TriangleMesh deformedBase;           ///< the surface they lie on (deformed base proxy)
    TriangleMesh deformedAnimal;         ///< the placed, deformed animal proxy
    double length() const;
};

/// Evaluates the session's configuration and intersects the deformed proxies. Locks
/// `pluginMutex` while the plugins run. Throws what the engine throws (zm::Error).
GashCurves computeGashCurves(const doc::DesignSession& session, PluginHost& host, std::mutex& pluginMutex);

}  // namespace zm::gui
