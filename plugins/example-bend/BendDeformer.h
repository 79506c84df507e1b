#pragma once
// The "bend" animal deformer: an example deformer plugin built OUT OF TREE against the
// installed SDK (1.3). The animal hangs on a spine of n handles along one axis of its
// bounding box — a dolphin's or a snake's length — and bends and stretches with it.
//
// Annotation block (`.shape.json`):  "deformer": {"type": "bend", "axis": "x", "handles": 5}
//   axis     "x", "y", "z" or "auto" (the longest side of the bounding box; the default)
//   handles  3 to 64 spine handles (default 5)
// The rest handles lie evenly on the line through the bounding box's centre along the axis,
// from its minimum to its maximum. Every vertex keeps its spine parameter t ∈ [0, n−1]
// (segment k = ⌊t⌋, u = t − k) and its offset o from the spine point there. For deformed
// handles Q, with S_k the smallest rotation taking the axis to Q_{k+1} − Q_k and J_h the
// handle rotations (J_0 = S_0, J_{n−1} = S_{n−2}, inner ones halfway between the adjacent
// segments' — so neighbouring segments meet without a crease):
//   x = Q_k + u (Q_{k+1} − Q_k) + slerp(J_k, J_{k+1}, u) · o
// The rest handles reproduce every vertex; translating all handles, or rotating them about an
// axis across the spine, moves the animal rigidly (a twist about the spine itself leaves
// handle positions on the spine unchanged, so it cannot be asked for). valid() (C(φ_a)) refuses stretches or bends beyond the parameters below, and
// handles that are not finite. fitHandles() (the correspondence search) solves a linear
// least-squares problem, see BendDeformer.cpp.
#include <zoomorph/sdk/AnimalDeformer.h>

#include <Eigen/Geometry>

#include <array>
#include <vector>

namespace zm::example {

class BendDeformer final : public sdk::AnimalDeformer {
public:
    std::string id() const override { return "bend"; }
    sdk::ParameterSchema parameters() const override;
    void bind(const sdk::AnimalRig& rig, const sdk::ParameterValues& params) override;
    std::vector<Eigen::Vector3d> restHandles() const override { return rest_; }
    void deform(sdk::ArrayView<Eigen::Vector3d> handles, std::vector<Eigen::Vector3d>& vertices) override;
    bool valid(sdk::ArrayView<Eigen::Vector3d> handles) const override;
    bool fitHandles(const std::vector<int>& vertexIds, const std::vector<Eigen::Vector3d>& targets,
                    const std::vector<Eigen::Vector3d>& initial, const std::vector<bool>& pinned,
                    std::vector<Eigen::Vector3d>& handles) override;
    /// The spine: handle k joined to handle k + 1.
    std::vector<std::array<int, 2>> handleEdges() const override;

    int axis() const { return axis_; }

private:
    struct Binding {
        int segment = 0;   // k
        double u = 0;      // position along segment k, [0, 1]
        Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // from the spine point, rest frame
    };
    /// The smallest rotation taking the rest axis to each deformed segment.
    std::vector<Eigen::Quaterniond> segmentRotations(sdk::ArrayView<Eigen::Vector3d> handles) const;

    std::vector<Eigen::Vector3d> rest_;
    std::vector<Binding> bindings_;
    Eigen::Vector3d direction_ = Eigen::Vector3d::UnitX();
    double restSegment_ = 1;
    double maxStretch_ = 0.5, maxBendDegrees_ = 75;
    int axis_ = 0;
    bool bound_ = false;
};

}  // namespace zm::example
