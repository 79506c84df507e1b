#pragma once
// The 3D scene of the workstation: the base shape at the origin and the animal beside it,
// coloured by segment, VDR label or salience, with the animal's skeleton drawn on top
// (joints as spheres, bones as lines). Owns its VTK renderers; a VtkOpenGLWidget shows
// it. No VTK types here (pimpl): include this header anywhere.
//
// The scene copies what it draws from the Shape it is given, so the caller may change or
// destroy the Shape afterwards; call updateColors() after annotation edits and setShape()
// again after edits to the mesh or segmentation.
#include "render/SceneTypes.h"

#include <QColor>
#include <QString>

#include <array>

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

namespace zm {
struct Shape;
struct TriangleMesh;
}  // namespace zm

namespace zm::render {

class ShapeScene {
public:
    ShapeScene();
    ~ShapeScene();
    ShapeScene(const ShapeScene&) = delete;
    ShapeScene& operator=(const ShapeScene&) = delete;

    /// Shows `shape` in `slot` (BaseSlot / AnimalSlot); nullptr clears the slot.
    /// Re-frames the camera when the slot was empty before.
    void setShape(int slot, const Shape* shape);
    /// Recolours a slot after annotation or segmentation edits (same mesh).
    void updateColors(int slot, const Shape& shape);
    bool hasShape(int slot) const;
    bool empty() const;

    void setColorMode(SceneColorMode mode);
    SceneColorMode colorMode() const;
    void setSkeletonVisible(bool visible);
    bool skeletonVisible() const;
    /// The evaluated placement: the animal (a proxy mesh) where the design problem puts
    /// it, in the base's frame, each vertex coloured by its VDR zone (vertexZones: +1 free,
    /// -1 restricted = intrusion, drawn magenta; empty = no zone colours). While shown, the
    /// animal slot (beside the base) is hidden. nullptr clears it.
    void setPlacement(const TriangleMesh* animalInBaseFrame, const std::vector<std::int8_t>& vertexZones = {});
    bool hasPlacement() const;
    void setPlacementVisible(bool visible);
    bool placementVisible() const;
    /// The design result (the merged object, in the base's frame). While shown, the base,
    /// the animal and any placement are hidden. nullptr clears it.
    void setResult(const TriangleMesh* merged);
    bool hasResult() const;
    void setResultVisible(bool visible);
    bool resultVisible() const;

    /// Gash curves (Section 6.3): line segments, two endpoints each, in the design
    /// result's frame, drawn in red on top of everything while the result is shown and
    /// the curves are visible. An empty list clears them.
    void setGashCurves(const std::vector<std::array<double, 3>>& segmentEnds);
    bool hasGashCurves() const;
    /// Segments of the curves currently set.
    int gashSegmentCount() const;
    void setGashCurvesVisible(bool visible);
    bool gashCurvesVisible() const;
    /// True when the curves are actually drawn (set, visible, result shown).
    bool gashCurvesShown() const;

    /// Brightens one segment of one slot (segment < 0: none).
    void setHighlight(int slot, int segment);

    /// Solid background when `bottom` is invalid, else a vertical gradient.
    void setBackground(const QColor& top, const QColor& bottom = QColor());

    void setStandardView(StandardView view);
    void resetCamera();

    /// Pick at display coordinates in device pixels, origin at the bottom left.
    PickResult pick(double x, double y) const;

    /// World-space bounding-box diagonal of everything shown (0 when empty).
    double sceneSize() const;
    /// Placement of a slot's mesh in the scene: scene = scale · mesh + offset. With both
    /// shapes shown, the animal is scaled to the base's size (as the design problem places
    /// it) and stands beside the base.
    std::array<double, 3> slotOffset(int slot) const;
    double slotScale(int slot) const;
    /// A scene point (e.g. PickResult::position) in the slot's mesh coordinates.
    std::array<double, 3> toShapeCoordinates(int slot, const std::array<double, 3>& scenePoint) const;

    /// Called whenever the scene changed and should be redrawn (set by the widget).
    void setChangedCallback(std::function<void()> callback);

    struct Impl;
    Impl& impl() { return *impl_; }

private:
    std::unique_ptr<Impl> impl_;
};

}  // namespace zm::render
