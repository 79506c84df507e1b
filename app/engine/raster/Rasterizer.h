#pragma once
// A z-buffered software triangle rasterizer: no display, no GPU, deterministic.
//
// Sampling: one sample per pixel, at the pixel centre. Vertices are snapped to 1/256
// pixel and coverage is decided with exact integer edge functions and the top-left
// fill rule, so triangles sharing an edge cover every pixel along it exactly once
// (no cracks, no double hits). Depth is the view depth interpolated perspective-
// correctly (1/z is linear in screen space; orthographic: z itself). The depth test
// is "strictly nearer wins": on exact ties the triangle drawn first stays.
// Triangles are clipped against the near plane (and a guard band 4x the viewport
// for numerical safety), so geometry crossing or behind the eye is handled.
//
// Usage
//   Rasterizer r(256, 256, /*withColor=*/false);
//   r.setCamera(cam);
//   r.clear();
//   r.draw(meshA, {.idOffset = 0});
//   r.draw(meshB, {.idOffset = meshA.faceCount()});
//   r.frame().ids ... r.frame().depth ...
#include "raster/Camera.h"
#include "raster/FrameBuffer.h"

#include "geometry/TriangleMesh.h"

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <vector>

namespace zm {

/// A rectangle of pixels, bounds inclusive.
struct PixelRect {
    int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
};

struct DrawSettings {
    /// Id written for face f: faceIds[f] when faceIds is not empty, else idOffset + f.
    /// An id of kBackgroundId (-1) still occludes (writes depth) but is not visible
    /// in the id buffer. faceIds must then have exactly mesh.faceCount() entries.
    int idOffset = 0;
    std::span<const std::int32_t> faceIds;
    /// Colour of face f (flat). Empty: the colour buffer is left untouched. Called
    /// once per face that is not rejected outright or culled, in face order.
    std::function<Rgba(int face)> faceColor;
    /// Skip faces whose front side (counter-clockwise, see TriangleMesh.h) faces away
    /// from the camera.
    bool cullBackFaces = false;
    /// Only these pixels matter to the caller (the salience views read the pixels where a
    /// salient face can land): a triangle whose pixel bounding box misses the rectangle is
    /// skipped (stats().scissored), one that meets it is drawn whole. Every pixel inside the
    /// rectangle is therefore exactly what a draw without it gives; pixels outside it may
    /// lack triangles. Unset: the whole frame.
    std::optional<PixelRect> scissor;
};

/// Counters accumulated since the last clear() (for tests and tuning).
struct RasterStats {
    long long faces = 0;       ///< faces submitted
    long long rejected = 0;    ///< entirely outside the view or behind the near plane
    long long culled = 0;      ///< back faces skipped
    long long degenerate = 0;  ///< zero area on screen (after snapping) or non-finite
    long long clipped = 0;     ///< faces that needed polygon clipping
    long long fragments = 0;   ///< pixels written (passed the depth test)
    long long scissored = 0;   ///< triangles skipped outside DrawSettings::scissor
};

class Rasterizer {
public:
    static constexpr int kMaxSize = 16384;  ///< largest width/height (fixed-point range)

    /// Inputs: 0 <= width, height <= kMaxSize (throws UsageError otherwise); withColor
    /// allocates the colour buffer (not needed for id/depth-only passes).
    /// Starts cleared, with a default Camera.
    Rasterizer(int width, int height, bool withColor = true);

    void setCamera(const Camera& camera);
    const Camera& camera() const { return camera_; }

    /// Depth = +inf, ids = -1, colour = background; resets stats().
    void clear(Rgba background = Rgba{0, 0, 0, 0});

    /// Draw every face of mesh. Throws InputError when a face references a vertex
    /// that does not exist, UsageError when faceIds has the wrong size. Faces with
    /// non-finite vertices are skipped (counted as degenerate).
    void draw(const TriangleMesh& mesh, const DrawSettings& settings = {});

    const FrameBuffer& frame() const { return frame_; }
    FrameBuffer& frame() { return frame_; }
    const RasterStats& stats() const { return stats_; }

private:
    struct Setup;  // per-camera constants (Rasterizer.cpp)
    struct ScreenVertex {
        std::int64_t x = 0, y = 0;  // fixed point (1/256 pixel)
        double q = 0;               // 1/depth (perspective) or depth (orthographic)
    };
    void rasterTriangle(const ScreenVertex& a, ScreenVertex b, ScreenVertex c,
                        std::int32_t id, const std::uint8_t* rgba);

    Camera camera_;
    std::optional<PixelRect> scissor_;  ///< of the draw() in progress
    FrameBuffer frame_;
    RasterStats stats_;
    // Per-vertex scratch of draw(), kept to avoid reallocating (and page-faulting)
    // for every mesh: the salience term draws thousands of small frames.
    std::vector<Vec3> view_;
    std::vector<unsigned> code_;
    std::vector<ScreenVertex> screen_;
};

}  // namespace zm
