#pragma once
// The "ffd" animal deformer (paper Section 6.2): a trivariate Bernstein lattice
// (BernsteinLattice.h) of rig.lattice = {nx, ny, nz} control points around the rest mesh's
// bounding box (grown by "lattice-margin" × its diagonal on every side). Handles φ_a are the
// control points, index i + nx·(j + ny·k). The basis matrix B (#V × #controls, dense: the
// Bernstein basis has global support) is computed once in bind(); deform() is V' = B·P.
// Always valid (C(φ_a) = 0). fitHandles(): see FfdDeformer.cpp.
#include "BernsteinLattice.h"

#include "zoomorph/sdk/AnimalDeformer.h"

namespace zm::plugins::ffd {

class FfdDeformer final : public sdk::AnimalDeformer {
public:
    std::string id() const override { return "ffd"; }
    sdk::ParameterSchema parameters() const override;
    void bind(const sdk::AnimalRig& rig, const sdk::ParameterValues& params) override;
    std::vector<Eigen::Vector3d> restHandles() const override { return grid_.points(); }
    void deform(sdk::ArrayView<Eigen::Vector3d> handles, std::vector<Eigen::Vector3d>& vertices) override;
    bool valid(sdk::ArrayView<Eigen::Vector3d>) const override { return true; }
    /// Least squares: minimises over the free control points P
    ///   Σ_k ‖(B P)_{id_k} − y_k‖² + λ ‖P − P₀‖² + μ Σ ‖Δ²_axis (P − P₀)‖²
    /// with P₀ = initial, Δ² the second difference of the displacement along each lattice
    /// axis (zero for affine displacements, so the smoothness term does not resist an affine
    /// fit) and λ = "fit-regularisation", μ = "fit-smoothness", both relative to the mean
    /// diagonal of the data term's normal matrix. Pinned controls keep initial[h].
    bool fitHandles(const std::vector<int>& vertexIds, const std::vector<Eigen::Vector3d>& targets,
                    const std::vector<Eigen::Vector3d>& initial, const std::vector<bool>& pinned,
                    std::vector<Eigen::Vector3d>& handles) override;
    /// SDK 1.3: the lattice edges (neighbouring control points along each axis).
    std::vector<std::array<int, 2>> handleEdges() const override { return grid_.edges(); }

    const LatticeGrid& grid() const { return grid_; }
    const Eigen::MatrixXd& basis() const { return basis_; }

private:
    LatticeGrid grid_;
    Eigen::MatrixXd basis_;  // #V × #controls
    double regularisation_ = 1e-6;
    double smoothness_ = 1e-3;
    bool bound_ = false;
};

}  // namespace zm::plugins::ffd
