#pragma once
// As-rigid-as-possible skinning transformations from joint positions: the reduced ARAP solve of
// Jacobson, Baran, Kavan, Popović, Sorkine 2012 ("Fast Automatic Skinning Transformations"),
// with the joint positions as hard constraints.
//
// Unknowns: one affine transform T_b = [L_b | t_b] (3×4) per bone, stacked as T (4B × 3,
// row-major) with rows 4b..4b+3 = [L_bᵀ; t_bᵀ]. Skinning: v'_i = Σ_b w_ib T_b [v_i; 1], i.e.
// V' = M T with M the #V × 4B LBS matrix (row i: w_ib [v_iᵀ 1] in columns 4b..4b+3).
//
// Energy, for rotations R (fixed during a global step):
//   f(T) = Σ_i Σ_{j∈N(i)} c_ij ‖(v'_i − v'_j) − R_{k(i)} (v_i − v_j)‖²    ARAP, cotangent |c_ij|
//        + ρ Σ_b ‖L_b − R_b‖²_F                                            bone rigidity
// k(i) is vertex i's rotation cluster (k-means in weight space, RotationClusters.h). The bone
// term gives every bone's linear part a small pull towards a rotation; without it a bone that
// influences no vertex off its axis leaves the system singular. ρ = boneRigidity × (mean
// diagonal of the ARAP Hessian over linear dofs) / 2, so boneRigidity is relative.
//
// Hard constraints (KKT): each bone maps its rest joints to the given positions,
//   T_b [j_parent; 1] = φ_parent,   T_b [j_child; 1] = φ_child        (6 equations per bone).
//
// Local–global iterations:
//   local  : R_k = bestFitRotation(S_k), S_k = G_k T (cluster covariances, linear in T);
//            R_b = bestFitRotation(L_bᵀ)
//   global : [K  Cᵀ; C  0] [T; Λ] = [b(R); Φ],  K = 4A + 2ρ D,  A = Mᵀ L M
//            (L the cotangent graph Laplacian, D selecting the linear rows of T),
//            b(R) = 2 (Gᵀ R_clusters + ρ Dᵀ R_bones).
// Everything that does not depend on the joint positions is precomputed in bind(): G, the KKT
// inverse's blocks, so that a global step is T = P R + Q Φ (P: 4B × 3(k+B), Q: 4B × 2B) and a
// local step is one (3(k+B) × 4B)·(4B × 3) product plus k + B rotation fits: the cost of an
// iteration is independent of #V. Skinning the vertices is one sparse product M T.
//
// fit(): joint positions J for which the constrained solution brings given vertices to given
// targets, ARAP elsewhere (see fit() below).
#include "zoomorph/sdk/MeshView.h"

#include <Eigen/Core>
#include <Eigen/Sparse>

#include <array>
#include <vector>

namespace zm::plugins::lbs {

class SkinningArapSolver {
public:
    /// 4B × 3, in the solver's internal frame x̂ = (x − center) / scale (the transforms act
    /// on normalised coordinates; skin() maps back).
    using Transforms = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

    struct Options {
        int rotationClusters = 100;  ///< k; >= #V means one rotation per vertex
        double boneRigidity = 1e-2;  ///< relative weight of ρ Σ‖L_b − R_b‖²
        double fitTargetWeight = 1e4;  ///< fit(): weight of the targets relative to the energy
        double fitBoneWeight = 0;      ///< fit(): weight of the bones' rest lengths relative to the energy
        int fitIterations = 60;        ///< fit(): local–global iterations (at most)
    };

    /// Throws std::runtime_error for an unusable rig (sizes, NaN weights, bad bones, a vertex
    /// without weights). Weights below 1e-6 are dropped and each row renormalised to sum 1.
    void bind(sdk::MeshView rest, const std::vector<Eigen::Vector3d>& joints,
              const std::vector<std::array<int, 2>>& bones, const Eigen::MatrixXd& weights,
              const Options& options);

    int vertexCount() const { return static_cast<int>(M_.rows()); }
    int boneCount() const { return static_cast<int>(bones_.size()); }
    int jointCount() const { return static_cast<int>(joints_.size()); }
    int clusterCount() const { return clusters_; }
    const std::vector<Eigen::Vector3d>& restJoints() const { return joints_; }

    /// Identity transforms.
    Transforms restTransforms() const;
    /// Per bone: the rotation taking the rest bone direction to the new one (shortest arc),
    /// times a stretch along the bone, placed so both joints map exactly. Satisfies the
    /// constraints; the deterministic starting point when there is no previous solution.
    Transforms initialGuess(sdk::ArrayView<Eigen::Vector3d> joints) const;

    /// A warm start for new joint positions from a solution T for joints `from`: each bone's
    /// previous linear part is turned by the shortest-arc rotation from its previous to its new
    /// direction and stretched along the new direction, then placed so that its joints map
    /// exactly (keeps the previous twist and cross-section, satisfies the new constraints).
    Transforms transport(const Transforms& T, sdk::ArrayView<Eigen::Vector3d> from,
                         sdk::ArrayView<Eigen::Vector3d> to) const;

    /// Up to `iterations` local–global iterations starting from T (in/out); stops early when
    /// no entry of T changes by more than `tolerance` (internal frame). Returns the iterations
    /// done. With 0 iterations T is left as it is. With `alternative` (another start that
    /// satisfies the same constraints, e.g. the initial guess next to a warm start), the
    /// start with the lower energy is used; its local step is reused, so choosing costs one
    /// extra local step.
    int solve(sdk::ArrayView<Eigen::Vector3d> joints, Transforms& T, int iterations,
              double tolerance = 1e-10, const Transforms* alternative = nullptr);

    /// V' = M T.
    void skin(const Transforms& T, std::vector<Eigen::Vector3d>& vertices) const;

    /// The reduced energy f(T) with the rotations of one local step at T (for tests/diagnostics).
    double energy(const Transforms& T);

    /// Fit. Minimises over the free joints J
    ///     F(J) = f(T(J)) + β/2 Σ_k ‖v'_{id_k}(T(J)) − y_k‖² + γ Σ_b ‖J_c − J_p − ℓ_b d_b‖²
    ///            (+ a 1e-10 relative Tikhonov term)
    /// where T(J) is the constrained global-step solution for joints J (so the result is what
    /// solve() produces for the returned joints) and β = fitTargetWeight · tr(∂²f/∂J²) /
    /// tr(∂²data/∂J²). The bone term keeps each bone b (joints p → c) near its rest length
    /// ℓ_b along its current direction d_b; γ = fitBoneWeight · tr(∂²f/∂J²) / tr(BᵀB).
    /// Alternates: local step (rotations at T, bone directions at J) → linear solve for J
    /// with them fixed → T = T(J). Pinned joints keep initial[j]. `T` receives the final
    /// transforms. Returns false when the problem is underdetermined (no targets and no pinned
    /// joint) or a size is wrong.
    bool fit(const std::vector<int>& vertexIds, const std::vector<Eigen::Vector3d>& targets,
             const std::vector<Eigen::Vector3d>& initial, const std::vector<bool>& pinned,
             std::vector<Eigen::Vector3d>& joints, Transforms& T);

private:
    void localStep(const Transforms& T);  // fills cov_ and rot_
    double energyAfterLocalStep(const Transforms& T) const;  // f(T) with the rotations in rot_
    Eigen::Matrix<double, Eigen::Dynamic, 3> constraintValues(sdk::ArrayView<Eigen::Vector3d> joints) const;

    Options options_;
    std::vector<Eigen::Vector3d> joints_;
    std::vector<std::array<int, 2>> bones_;
    int clusters_ = 0;
    double rho_ = 0;
    Eigen::Vector3d center_ = Eigen::Vector3d::Zero();  // internal frame: (x − center) / scale
    double scale_ = 1;                                  // bounding-box diagonal of mesh + joints
    double energyConstant_ = 0;

    Eigen::SparseMatrix<double, Eigen::RowMajor> M_;  // #V × 4B
    Eigen::MatrixXd Gall_;   // 3(k+B) × 4B: [G; D]  (covariances S = Gall T)
    Eigen::MatrixXd W2t_;    // 4B × 3(k+B): 2 [G; ρD]ᵀ  (b = W2t R)
    Eigen::MatrixXd K_;      // 4B × 4B
    Eigen::MatrixXd P_;      // 4B × 3(k+B)
    Eigen::MatrixXd Q_;      // 4B × 2B
    Eigen::MatrixXd Z_;      // 4B × #J   (T = P R + Z J)
    Eigen::MatrixXd ZtK_;    // #J × 4B
    Eigen::MatrixXd ZtKZ_;   // #J × #J

    // scratch
    Eigen::Matrix<double, Eigen::Dynamic, 3> cov_, rot_;
};

}  // namespace zm::plugins::lbs
