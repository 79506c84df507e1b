#pragma once
// The "lbs" animal deformer (paper Section 6.2): linear blend skinning whose handles are the
// skeleton's joint positions. The configuration gives only the joint positions (the
// translations of the LBS handles); the bones' full affine transforms follow from the
// reduced ARAP solve of Jacobson et al. 2012 (SkinningArapSolver.h) with the joints as hard
// constraints. Validity C(φ_a) is BoneValidity.h.
//
// State: deform() warm-starts from the previous solution ("warm-start" = 1, the default):
// the previous transforms carried over to the new joint positions
// (SkinningArapSolver::transport) or the per-bone initial guess, whichever has the lower
// energy (small optimiser steps: the warm start, ~1e-7 relative excess energy after 4
// iterations; jumps to unrelated poses: usually the initial guess). With a small "iterations"
// budget the result therefore depends slightly on the previous call; "warm-start" = 0 makes
// deform() a pure function of the handles. Not thread-safe: use one instance per thread.
#include "BoneValidity.h"
#include "SkinningArapSolver.h"

#include "zoomorph/sdk/AnimalDeformer.h"

namespace zm::plugins::lbs {

class LbsDeformer final : public sdk::AnimalDeformer {
public:
    std::string id() const override { return "lbs"; }
    sdk::ParameterSchema parameters() const override;
    void bind(const sdk::AnimalRig& rig, const sdk::ParameterValues& params) override;
    std::vector<Eigen::Vector3d> restHandles() const override { return restJoints_; }
    void deform(sdk::ArrayView<Eigen::Vector3d> handles, std::vector<Eigen::Vector3d>& vertices) override;
    bool valid(sdk::ArrayView<Eigen::Vector3d> handles) const override;
    bool fitHandles(const std::vector<int>& vertexIds, const std::vector<Eigen::Vector3d>& targets,
                    const std::vector<Eigen::Vector3d>& initial, const std::vector<bool>& pinned,
                    std::vector<Eigen::Vector3d>& handles) override;
    /// SDK 1.3: the bones (parent joint, child joint) are drawn between the joint handles.
    std::vector<std::array<int, 2>> handleEdges() const override { return bones_; }

    // For tests and diagnostics.
    const SkinningArapSolver& solver() const { return solver_; }
    const BoneValidity& validity() const { return validity_; }
    /// Local–global iterations done by the last deform().
    int lastIterations() const { return lastIterations_; }

private:
    SkinningArapSolver solver_;
    BoneValidity validity_;
    std::vector<Eigen::Vector3d> restJoints_;
    std::vector<std::array<int, 2>> bones_;
    SkinningArapSolver::Transforms previous_;         // last solution (0 rows: none)
    std::vector<Eigen::Vector3d> previousHandles_;    // its joint positions
    bool bound_ = false;
    bool warmStart_ = true;
    int iterations_ = 4;
    int lastIterations_ = 0;
};

}  // namespace zm::plugins::lbs
