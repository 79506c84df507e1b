#pragma once
// Animal deformation models (paper Section 6.2). The configuration's animal part φ_a is
// the positions of the deformer's *handles*: skeleton joints for linear blend skinning,
// lattice control points for free-form deformation. A deformer maps handle positions to
// vertex positions of the animal (usually a decimated proxy; the full-resolution mesh is
// deformed the same way for output).
#include "zoomorph/sdk/MeshView.h"
#include "zoomorph/sdk/Parameters.h"

#include <Eigen/Core>

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace zm::sdk {

/// What a deformer is bound to. Views stay valid until the deformer is destroyed.
struct AnimalRig {
    MeshView restMesh;
    ArrayView<int> faceSegments;                  ///< per face; may be empty
    ArrayView<Eigen::Vector3d> joints;            ///< LBS: rest joint positions
    ArrayView<std::array<int, 2>> bones;          ///< LBS: (parent joint, child joint)
    const Eigen::MatrixXd* weights = nullptr;     ///< LBS: vertices × bones, rows sum to 1
    std::array<int, 3> lattice{2, 2, 2};          ///< FFD: control points per axis (≥ 2)

    // --- SDK 1.3 (appended: a plugin built against 1.0–1.2 reads only the members above).
    /// The animal's `.shape.json` "deformer" object as JSON text (e.g.
    /// `{"type":"bend","axis":"x","handles":5}`), for a deformer the host does not know
    /// (any type other than "lbs" and "ffd"): the host keeps the block verbatim and hands it
    /// to the plugin whose id() equals its "type". Empty for lbs/ffd. Parse it in bind() and
    /// throw std::runtime_error naming the key for anything wrong.
    std::string_view deformerBlock;
    /// The host places the animal into the base's frame before binding: restMesh is
    /// placementScale · p + placementOffset of the file's positions p. A block that holds
    /// positions in the file's frame maps them with these.
    double placementScale = 1;
    std::array<double, 3> placementOffset{0, 0, 0};
};

class AnimalDeformer {
public:
    virtual ~AnimalDeformer() = default;

    /// Stable identifier used in shape annotations (the "type" of a `.shape.json` "deformer"
    /// block: "lbs", "ffd", or a plugin's own, SDK 1.3) and configurations.
    virtual std::string id() const = 0;
    virtual ParameterSchema parameters() const { return {}; }

    /// Prepares the deformer for one animal. Throws std::runtime_error with a message for
    /// the user when the rig is unusable (e.g. weights that do not match the mesh).
    virtual void bind(const AnimalRig& rig, const ParameterValues& params) = 0;

    /// Handle positions of the undeformed animal; φ_a has one position per handle.
    virtual std::vector<Eigen::Vector3d> restHandles() const = 0;

    /// Deforms the bound rest mesh for the given handle positions (one per handle);
    /// `vertices` is resized to the rest mesh's vertex count.
    virtual void deform(ArrayView<Eigen::Vector3d> handles,
                        std::vector<Eigen::Vector3d>& vertices) = 0;

    /// The validity test C(φ_a) of Eq. (3): false when the deformation is invalid (for
    /// LBS: a bone stretched beyond a threshold, or a joint angle changed too much). The
    /// energy is then +∞. FFD is always valid.
    virtual bool valid(ArrayView<Eigen::Vector3d> handles) const { return true; }

    /// Optional (correspondence search, Section 7.1): handle positions that bring the
    /// given vertices to the given targets as closely as possible while deforming the
    /// rest as rigidly as possible. Handles with pinned[h] keep initial[h]. Returns
    /// false when the deformer does not support fitting.
    virtual bool fitHandles(const std::vector<int>& vertexIds,
                            const std::vector<Eigen::Vector3d>& targets,
                            const std::vector<Eigen::Vector3d>& initial,
                            const std::vector<bool>& pinned,
                            std::vector<Eigen::Vector3d>& handles) {
        return false;
    }

    // --- SDK 1.3 (appended after the 1.0 functions, so a 1.0–1.2 plugin keeps its vtable
    // layout). The host calls it only on plugins built against 1.3 or later
    // (zoomorph_plugin_sdk_minor()).

    /// How to draw the handles: pairs of handle indices joined by a line in the studio
    /// (LBS: the bones; FFD: the lattice edges). Called after bind(). Default: none (the
    /// handles are drawn as points only).
    virtual std::vector<std::array<int, 2>> handleEdges() const { return {}; }
};

}  // namespace zm::sdk
