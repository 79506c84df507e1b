#include "energy/SalienceViews.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace zm {

SalienceViews::SalienceViews(int resolution, int views, int upAxis)
    : views_(views), upAxis_(upAxis), rasterizer_(resolution, resolution, /*withColor=*/false) {}

void SalienceViews::measure(const TriangleMesh& base, const TriangleMesh& animal,
                            const std::vector<std::uint8_t>& faceDrawn, const std::vector<std::uint8_t>& faceSalient,
                            sdk::SalientVisibility& out) {
    out.salientArea = 0;
    out.visibleAreaPerView.assign(views_, 0.0);
    for (int f = 0; f < animal.faceCount(); ++f)
        if (faceSalient[f]) out.salientArea += animal.faceArea(f);
    if (out.salientArea <= 0) return;

    // Only drawn animal faces go to the rasteriser; ids map back to animal faces.
    drawnAnimal_.vertices = animal.vertices;
    drawnAnimal_.faces.clear();
    animalIds_.clear();
    salientVertices_.clear();
    for (int f = 0; f < animal.faceCount(); ++f) {
        if (!faceDrawn[f]) continue;
        drawnAnimal_.faces.push_back(animal.faces[f]);
        animalIds_.push_back(faceSalient[f] ? f : -1);
        if (faceSalient[f])
            for (int k = 0; k < 3; ++k) salientVertices_.push_back(animal.faces[f][k]);
    }
    if (salientVertices_.empty()) return;  // every salient face is cut away: none is seen
    baseIds_.assign(base.faceCount(), -1);  // occluders only

    Eigen::AlignedBox3d box = base.bounds();
    box.extend(drawnAnimal_.bounds());
    Vec3 up = Vec3::Zero();
    up[upAxis_] = 1;
    const int a = (upAxis_ + 1) % 3, b = (upAxis_ + 2) % 3;  // the horizontal plane
    for (int view = 0; view < views_; ++view) {
        const double angle = 2.0 * std::numbers::pi * view / views_;
        Vec3 dir = Vec3::Zero();
        dir[a] = std::cos(angle);
        dir[b] = std::sin(angle);
        const Camera camera = Camera::fitting(box, -dir, up, 1.0);
        rasterizer_.setCamera(camera);
        rasterizer_.clear();
        DrawSettings baseSettings, animalSettings;
        baseSettings.faceIds = baseIds_;
        animalSettings.faceIds = animalIds_;
        // Only the pixels a salient face can cover decide what is seen: triangles outside
        // them are skipped (Rasterizer's scissor; the same faces are seen, issue 18).
        baseSettings.scissor = animalSettings.scissor = salientPixels(camera, animal);
        rasterizer_.draw(base, baseSettings);
        if (!drawnAnimal_.faces.empty()) rasterizer_.draw(drawnAnimal_, animalSettings);
        seen_.assign(animal.faceCount(), 0);
        for (std::int32_t id : rasterizer_.frame().ids)
            if (id >= 0) seen_[id] = 1;
        double visible = 0;
        for (int f = 0; f < animal.faceCount(); ++f)
            if (seen_[f]) visible += animal.faceArea(f);
        out.visibleAreaPerView[view] = visible;
    }
}

std::optional<PixelRect> SalienceViews::salientPixels(const Camera& camera, const TriangleMesh& animal) const {
    const FrameBuffer& frame = rasterizer_.frame();
    double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
    // Camera::worldToScreen, with the camera's frame and scale taken once.
    const CameraFrame axes = camera.frame();
    const double scale = camera.pixelScale(frame.height);
    const bool perspective = camera.projection == Projection::Perspective;
    for (int v : salientVertices_) {
        const Vec3 d = animal.vertices[v] - camera.eye;
        const double depth = d.dot(axes.forward);
        // A vertex behind the near plane (never with a fitting camera) or not finite: no
        // rectangle, the whole frame is drawn.
        if (!std::isfinite(depth) || !(depth > camera.zNear)) return std::nullopt;
        const double k = perspective ? scale / depth : scale;
        const double p[2] = {0.5 * frame.width + k * d.dot(axes.right), 0.5 * frame.height - k * d.dot(axes.up)};
        for (int c = 0; c < 2; ++c) lo[c] = std::min(lo[c], p[c]), hi[c] = std::max(hi[c], p[c]);
    }
    if (!std::isfinite(lo[0] + lo[1] + hi[0] + hi[1])) return std::nullopt;
    // Two pixels of slack cover the rasteriser's own 1/256-pixel snapping of the vertices.
    constexpr int kSlack = 2;
    auto clampTo = [](double value, int size) {
        return static_cast<int>(std::clamp(value, -1.0, static_cast<double>(size)));
    };
    PixelRect r;
    r.x0 = clampTo(std::floor(lo[0]) - kSlack, frame.width);
    r.y0 = clampTo(std::floor(lo[1]) - kSlack, frame.height);
    r.x1 = clampTo(std::ceil(hi[0]) + kSlack, frame.width);
    r.y1 = clampTo(std::ceil(hi[1]) + kSlack, frame.height);
    return r;
}

}  // namespace zm
