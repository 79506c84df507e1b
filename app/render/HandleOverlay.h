#pragma once
// The animal's deformation handles drawn over the design result (pose editing, Section 9):
// one glyph per handle (LBS joint or FFD lattice point) at its position in the result's
// configuration φ_a, bones as lines between joints; pinned handles red, the handle being
// dragged or hovered highlighted. Drawn in the scene's overlay layer, so the handles stay
// visible through the merged object. Coordinates are the base's frame, which is the frame
// of the design result in the scene. No VTK types here.
#include <array>
#include <memory>
#include <utility>
#include <vector>

namespace zm::render {

class ShapeScene;

class HandleOverlay {
public:
    using Point = std::array<double, 3>;
    explicit HandleOverlay(ShapeScene* scene);  ///< not owned; must outlive the overlay
    ~HandleOverlay();
    HandleOverlay(const HandleOverlay&) = delete;
    HandleOverlay& operator=(const HandleOverlay&) = delete;

    /// Replaces the handles; bones are (parent, child) joint indices; radius is the glyph
    /// radius in scene units. Empty `positions` removes everything.
    void setHandles(std::vector<Point> positions, std::vector<std::pair<int, int>> bones, double radius);
    void clear() { setHandles({}, {}, 0); }
    /// Which handles are drawn as pinned (the rest: free).
    void setPinned(const std::vector<int>& handles);
    /// Moves one handle (a drag in progress) without rebuilding the rest.
    void moveHandle(int handle, const Point& position);
    /// Highlights one handle (-1: none).
    void setHighlight(int handle);
    void setVisible(bool visible);

    bool visible() const;
    int count() const;
    /// The lines drawn between handles (the deformer's handle edges: bones, lattice lines).
    const std::vector<std::pair<int, int>>& lines() const;
    Point position(int handle) const;
    bool pinned(int handle) const;
    int highlight() const;
    double radius() const;

private:
    struct Impl;
    std::unique_ptr<Impl> d_;
};

}  // namespace zm::render
