#include "raster/Rasterizer.h"

#include "core/Error.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

namespace zm {

namespace {

constexpr int kSubBits = 8;  // 1/256-pixel vertex snapping
constexpr std::int64_t kSub = std::int64_t(1) << kSubBits;
constexpr std::int64_t kHalf = kSub / 2;
constexpr double kGuard = 4.0;  // guard band, in viewport half-extents

// Clip planes in view space: inside when a*x + b*y + c*z + d >= 0.
struct Plane {
    double a, b, c, d;
    double eval(const Vec3& v) const { return a * v.x() + b * v.y() + c * v.z() + d; }
};

// Outcode bits. Frustum bits (near + sides) reject a triangle when all three
// vertices share one; near + guard bits send it to the clipper.
enum : unsigned {
    kNear = 1u << 0,
    kLeft = 1u << 1, kRight = 1u << 2, kTop = 1u << 3, kBottom = 1u << 4,
    kGuardLeft = 1u << 5, kGuardRight = 1u << 6, kGuardTop = 1u << 7, kGuardBottom = 1u << 8,
    kInvalid = 1u << 9,
    kFrustumBits = kNear | kLeft | kRight | kTop | kBottom,
    kClipBits = kNear | kGuardLeft | kGuardRight | kGuardTop | kGuardBottom,
};

std::int64_t floorDiv(std::int64_t a, std::int64_t b) {
    std::int64_t q = a / b;
    if ((a % b != 0) && ((a < 0) != (b < 0))) --q;
    return q;
}

}  // namespace

// Everything derived from the camera and the viewport, computed once per draw().
struct Rasterizer::Setup {
    Vec3 eye, right, up, forward;
    bool perspective = true;
    double scale = 1;  // pixels per world unit (at depth 1 for perspective)
    double cx = 0, cy = 0;
    double zNear = 0;
    std::array<Plane, 9> planes{};  // indexed by outcode bit

    Setup(const Camera& cam, int width, int height) {
        const CameraFrame f = cam.frame();
        eye = cam.eye, right = f.right, up = f.up, forward = f.forward;
        perspective = cam.projection == Projection::Perspective;
        scale = cam.pixelScale(height);
        cx = 0.5 * width, cy = 0.5 * height;
        zNear = cam.zNear;
        // Half extents of the viewport in view units (per unit depth if perspective).
        const double ex = cx / scale, ey = cy / scale;
        const double pz = perspective ? 1.0 : 0.0;
        auto side = [&](double a, double b, double e) {
            return Plane{a, b, e * pz, e * (1.0 - pz)};
        };
        planes[0] = Plane{0, 0, 1, -zNear};
        planes[1] = side(1, 0, ex);
        planes[2] = side(-1, 0, ex);
        planes[3] = side(0, -1, ey);
        planes[4] = side(0, 1, ey);
        planes[5] = side(1, 0, kGuard * ex);
        planes[6] = side(-1, 0, kGuard * ex);
        planes[7] = side(0, -1, kGuard * ey);
        planes[8] = side(0, 1, kGuard * ey);
    }

    Vec3 toView(const Vec3& p) const {
        const Vec3 d = p - eye;
        return Vec3(d.dot(right), d.dot(up), d.dot(forward));
    }

    unsigned outcode(const Vec3& v) const {
        if (!v.allFinite()) return kInvalid;
        unsigned code = 0;
        for (unsigned i = 0; i < planes.size(); ++i)
            if (planes[i].eval(v) < 0) code |= 1u << i;
        return code;
    }

    // The one projection used by every path, so that a vertex shared by two
    // triangles snaps to the same fixed-point position whichever path draws them.
    ScreenVertex project(const Vec3& v) const {
        const double k = perspective ? scale / v.z() : scale;
        ScreenVertex s;
        s.x = std::llround((cx + k * v.x()) * double(kSub));
        s.y = std::llround((cy - k * v.y()) * double(kSub));
        s.q = perspective ? 1.0 / v.z() : v.z();
        return s;
    }
};

Rasterizer::Rasterizer(int width, int height, bool withColor) {
    if (width < 0 || height < 0 || width > kMaxSize || height > kMaxSize)
        throw UsageError("", "render size " + std::to_string(width) + "x" +
                                 std::to_string(height) + " is outside 0.." +
                                 std::to_string(kMaxSize));
    frame_ = FrameBuffer(width, height, withColor);
}

void Rasterizer::setCamera(const Camera& camera) { camera_ = camera; }

void Rasterizer::clear(Rgba background) {
    frame_.clear(background);
    stats_ = RasterStats{};
}

void Rasterizer::draw(const TriangleMesh& mesh, const DrawSettings& settings) {
    const int nf = mesh.faceCount();
    const int nv = mesh.vertexCount();
    if (!settings.faceIds.empty() && settings.faceIds.size() != static_cast<std::size_t>(nf))
        throw UsageError("", "draw: " + std::to_string(settings.faceIds.size()) +
                                 " face ids for " + std::to_string(nf) + " faces");
    for (int f = 0; f < nf; ++f)
        for (int k = 0; k < 3; ++k)
            if (mesh.faces[f][k] < 0 || mesh.faces[f][k] >= nv)
                throw InputError("", "face " + std::to_string(f) + " references vertex " +
                                         std::to_string(mesh.faces[f][k]) + " of " +
                                         std::to_string(nv));
    stats_.faces += nf;
    if (frame_.width == 0 || frame_.height == 0 || nf == 0) return;
    if (!(camera_.zNear > 0)) throw UsageError("", "camera zNear must be positive");

    const Setup s(camera_, frame_.width, frame_.height);
    scissor_ = settings.scissor;

    // Per-vertex work once: view position, outcode, snapped screen position.
    view_.resize(static_cast<std::size_t>(nv));
    code_.resize(static_cast<std::size_t>(nv));
    screen_.resize(static_cast<std::size_t>(nv));
    std::vector<Vec3>& view = view_;
    std::vector<unsigned>& code = code_;
    std::vector<ScreenVertex>& screen = screen_;
    for (int i = 0; i < nv; ++i) {
        view[i] = s.toView(mesh.vertices[i]);
        code[i] = s.outcode(view[i]);
        if ((code[i] & (kClipBits | kInvalid)) == 0) screen[i] = s.project(view[i]);
    }

    const bool wantColor = settings.faceColor && !frame_.color.empty();
    for (int f = 0; f < nf; ++f) {
        const Tri& t = mesh.faces[f];
        const unsigned c0 = code[t[0]], c1 = code[t[1]], c2 = code[t[2]];
        if ((c0 | c1 | c2) & kInvalid) {
            ++stats_.degenerate;
            continue;
        }
        if (c0 & c1 & c2 & kFrustumBits) {
            ++stats_.rejected;
            continue;
        }
        const Vec3& p0 = mesh.vertices[t[0]];
        const Vec3 n = (mesh.vertices[t[1]] - p0).cross(mesh.vertices[t[2]] - p0);
        if (settings.cullBackFaces) {
            // Decided in world space, so clipped pieces agree with the whole face.
            const double facing = s.perspective ? n.dot(s.eye - p0) : -n.dot(s.forward);
            if (!(facing > 0)) {
                ++stats_.culled;
                continue;
            }
        }
        const std::int32_t id = settings.faceIds.empty()
                                    ? static_cast<std::int32_t>(settings.idOffset + f)
                                    : settings.faceIds[static_cast<std::size_t>(f)];
        std::uint8_t rgba[4];
        if (wantColor) {
            const Rgba col = settings.faceColor(f);
            rgba[0] = col.r, rgba[1] = col.g, rgba[2] = col.b, rgba[3] = col.a;
        }
        const std::uint8_t* colorPtr = wantColor ? rgba : nullptr;

        const unsigned clipMask = (c0 | c1 | c2) & kClipBits;
        if (clipMask == 0) {
            rasterTriangle(screen[t[0]], screen[t[1]], screen[t[2]], id, colorPtr);
            continue;
        }

        // Sutherland-Hodgman against the planes some vertex is outside of. An
        // intersection is always computed from the inside end toward the outside
        // end, so neighbours clipping a shared edge get bit-identical points.
        ++stats_.clipped;
        std::array<Vec3, 16> poly{view[t[0]], view[t[1]], view[t[2]]};
        std::array<Vec3, 16> next{};
        int count = 3;
        for (unsigned bit = 0; bit < s.planes.size() && count >= 3; ++bit) {
            if (!(clipMask & (1u << bit))) continue;
            const Plane& pl = s.planes[bit];
            int out = 0;
            for (int i = 0; i < count; ++i) {
                const Vec3& a = poly[i];
                const Vec3& b = poly[(i + 1) % count];
                const double da = pl.eval(a), db = pl.eval(b);
                const bool ina = da >= 0, inb = db >= 0;
                if (ina) next[out++] = a;
                if (ina != inb) {
                    const Vec3& in = ina ? a : b;
                    const Vec3& ou = ina ? b : a;
                    const double di = ina ? da : db, dout = ina ? db : da;
                    const double u = di / (di - dout);
                    Vec3 p = in + u * (ou - in);
                    if (bit == 0) p.z() = s.zNear;  // exactly on the near plane
                    next[out++] = p;
                }
            }
            count = out;
            std::swap(poly, next);
        }
        if (count < 3) {
            ++stats_.rejected;
            continue;
        }
        std::array<ScreenVertex, 16> sv;
        for (int i = 0; i < count; ++i) sv[i] = s.project(poly[i]);
        for (int i = 1; i + 1 < count; ++i) rasterTriangle(sv[0], sv[i], sv[i + 1], id, colorPtr);
    }
}

void Rasterizer::rasterTriangle(const ScreenVertex& a, ScreenVertex b, ScreenVertex c,
                                std::int32_t id, const std::uint8_t* rgba) {
    std::int64_t area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    if (area == 0) {
        ++stats_.degenerate;
        return;
    }
    // Make the edge functions positive inside (screen y points down).
    if (area < 0) {
        std::swap(b, c);
        area = -area;
    }

    const int w = frame_.width, h = frame_.height;
    const std::int64_t minX = std::min({a.x, b.x, c.x}), maxX = std::max({a.x, b.x, c.x});
    const std::int64_t minY = std::min({a.y, b.y, c.y}), maxY = std::max({a.y, b.y, c.y});
    // Pixels whose centre (i + 1/2) can lie inside the bounding box.
    const std::int64_t x0 = std::max<std::int64_t>(0, floorDiv(minX - kHalf + kSub - 1, kSub));
    const std::int64_t x1 = std::min<std::int64_t>(w - 1, floorDiv(maxX - kHalf, kSub));
    const std::int64_t y0 = std::max<std::int64_t>(0, floorDiv(minY - kHalf + kSub - 1, kSub));
    const std::int64_t y1 = std::min<std::int64_t>(h - 1, floorDiv(maxY - kHalf, kSub));
    if (x0 > x1 || y0 > y1) return;
    if (scissor_ && (x1 < scissor_->x0 || x0 > scissor_->x1 || y1 < scissor_->y0 || y0 > scissor_->y1)) {
        ++stats_.scissored;
        return;
    }

    // Edge i is opposite vertex i: E_i(p) = cross(v_k - v_j, p - v_j).
    struct Edge {
        std::int64_t stepX, stepY, row;  // per-pixel steps, value at (x0, y) incl. bias
    };
    const ScreenVertex* v[3] = {&a, &b, &c};
    const std::int64_t px = x0 * kSub + kHalf, py = y0 * kSub + kHalf;
    Edge e[3];
    for (int i = 0; i < 3; ++i) {
        const ScreenVertex& p = *v[(i + 1) % 3];
        const ScreenVertex& q = *v[(i + 2) % 3];
        const std::int64_t dx = q.x - p.x, dy = q.y - p.y;
        // Top-left rule: pixels exactly on a top or left edge belong to the triangle,
        // on other edges they do not (E > 0 <=> E - 1 >= 0 in integers).
        const bool topLeft = dy < 0 || (dy == 0 && dx > 0);
        e[i].stepX = -dy * kSub;
        e[i].stepY = dx * kSub;
        e[i].row = dx * (py - p.y) - dy * (px - p.x) - (topLeft ? 0 : 1);
    }

    // q is affine in screen space: q = q_a + dqdx (x - a.x) + dqdy (y - a.y).
    const double inv = 1.0 / static_cast<double>(area);
    const double qb = b.q - a.q, qc = c.q - a.q;
    const double bx = double(b.x - a.x), by = double(b.y - a.y);
    const double cxd = double(c.x - a.x), cyd = double(c.y - a.y);
    const double dqdx = (qb * cyd - qc * by) * inv * double(kSub);
    const double dqdy = (qc * bx - qb * cxd) * inv * double(kSub);
    const double qAt0 = a.q + (qb * cyd - qc * by) * inv * double(px - a.x) +
                        (qc * bx - qb * cxd) * inv * double(py - a.y);
    // Snapping can put a centre a hair outside the exact triangle: clamp q.
    const double qMin = std::min({a.q, b.q, c.q}), qMax = std::max({a.q, b.q, c.q});
    const bool perspective = camera_.projection == Projection::Perspective;

    float* depth = frame_.depth.data();
    std::int32_t* ids = frame_.ids.data();
    std::uint8_t* color = rgba ? frame_.color.data() : nullptr;
    long long written = 0;
    for (std::int64_t y = y0; y <= y1; ++y) {
        std::int64_t w0 = e[0].row, w1 = e[1].row, w2 = e[2].row;
        double q = qAt0 + dqdy * double(y - y0);
        const std::size_t rowIndex = static_cast<std::size_t>(y) * static_cast<std::size_t>(w);
        bool seen = false;
        for (std::int64_t x = x0; x <= x1; ++x) {
            if ((w0 | w1 | w2) >= 0) {
                seen = true;
                const double qc2 = std::clamp(q, qMin, qMax);
                const float z = static_cast<float>(perspective ? 1.0 / qc2 : qc2);
                const std::size_t i = rowIndex + static_cast<std::size_t>(x);
                if (z < depth[i]) {
                    depth[i] = z;
                    ids[i] = id;
                    if (color) std::memcpy(color + 4 * i, rgba, 4);
                    ++written;
                }
            } else if (seen) {
                break;  // a triangle is convex: past its right end the row is done
            }
            w0 += e[0].stepX, w1 += e[1].stepX, w2 += e[2].stepX;
            q += dqdx;
        }
        e[0].row += e[0].stepY, e[1].row += e[1].stepY, e[2].row += e[2].stepY;
    }
    stats_.fragments += written;
}

}  // namespace zm
