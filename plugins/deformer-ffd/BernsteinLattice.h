#pragma once
// Trivariate Bernstein lattice of Sederberg & Parry 1986 (free-form deformation).
//
//   LatticeGrid grid = enclosingLattice(mesh, {nx, ny, nz}, margin);
//   Eigen::MatrixXd B = basisMatrix(grid, points);     // #points × (nx·ny·nz)
//   deformed = B · P                                    // P: (nx·ny·nz) × 3 control points
//
// The lattice is the axis-aligned box [origin, origin + extent] with nx × ny × nz control
// points, control (i, j, k) at origin + (i/(nx−1), j/(ny−1), k/(nz−1)) ⊙ extent and with
// index i + nx·(j + ny·k) (x fastest). For a point with local coordinates
// (s, t, u) = (x − origin) ⊘ extent,
//   x' = Σ_ijk b_i^{nx−1}(s) b_j^{ny−1}(t) b_k^{nz−1}(u) P_ijk,   b_i^n(s) = C(n,i) sⁱ (1−s)ⁿ⁻ⁱ.
// Bernstein polynomials sum to one and reproduce linear functions (Σ_i b_i^n(s) i/n = s), so
// the rest lattice reproduces every point, and an affine map of the control points maps the
// deformed points by the same affine map.
//
// enclosingLattice inputs: mesh (non-empty), dims (each >= 2), margin: the box is the mesh's
// bounding box grown on every side by margin × its diagonal (so the mesh lies strictly inside
// and a flat mesh still gets a box). Throws std::runtime_error for dims < 2 or an empty mesh.
// Points outside the box extrapolate the polynomials (still exact for the rest lattice).
#include "zoomorph/sdk/MeshView.h"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace zm::plugins::ffd {

struct LatticeGrid {
    std::array<int, 3> dims{2, 2, 2};
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    Eigen::Vector3d extent = Eigen::Vector3d::Ones();

    int controlCount() const { return dims[0] * dims[1] * dims[2]; }
    int index(int i, int j, int k) const { return i + dims[0] * (j + dims[1] * k); }
    Eigen::Vector3d point(int i, int j, int k) const;
    /// All control points of the undeformed lattice, in index order.
    std::vector<Eigen::Vector3d> points() const;
    /// Index pairs of neighbouring control points along x, y and z (the lattice's lines).
    std::vector<std::array<int, 2>> edges() const;
};

LatticeGrid enclosingLattice(sdk::MeshView mesh, std::array<int, 3> dims, double margin);

/// b_0^n(t) .. b_n^n(t) into out[0..n].
void bernsteinBasis(int n, double t, double* out);

/// Dense #points × controlCount() basis matrix.
Eigen::MatrixXd basisMatrix(const LatticeGrid& grid, sdk::ArrayView<Eigen::Vector3d> points);

}  // namespace zm::plugins::ffd
