#include "LbsDeformer.h"

#include <cmath>
#include <stdexcept>

namespace zm::plugins::lbs {

using sdk::ParameterSpec;

sdk::ParameterSchema LbsDeformer::parameters() const {
    return {
        {"max-bone-stretch", "Max bone stretch",
         "A pose is invalid (infinite energy) when a bone's length changes by more than this fraction "
         "of its rest length (0.5 = ±50%).",
         ParameterSpec::Type::Real, 0.5, 0.0, 10.0, {}},
        {"max-joint-angle-change", "Max joint angle change (°)",
         "A pose is invalid when the angle between two bones sharing a joint differs from its rest "
         "angle by more than this many degrees.",
         ParameterSpec::Type::Real, 100.0, 0.0, 180.0, {}},
        {"iterations", "ARAP iterations",
         "Local–global iterations of the skinning-space ARAP solve per deformation (at most; it stops "
         "early once converged).",
         ParameterSpec::Type::Integer, 4, 0, 200, {}},
        {"rotation-clusters", "Rotation clusters",
         "Vertices with similar skinning weights share one ARAP rotation; more clusters are more "
         "accurate and slower (the cost does not depend on the vertex count).",
         ParameterSpec::Type::Integer, 100, 1, 100000, {}},
        {"bone-rigidity", "Bone rigidity",
         "Relative weight of a term keeping each bone's transform close to a rotation; it regularises "
         "bones that influence few vertices.",
         ParameterSpec::Type::Real, 0.01, 1e-6, 10.0, {}},
        {"warm-start", "Warm start",
         "Start each solve from the previous deformation's transforms carried over to the new handles, "
         "or from the per-bone initial guess when that has the lower energy (faster convergence for "
         "small steps). Off: always the initial guess, so the result depends on the handles only.",
         ParameterSpec::Type::Boolean, 1, 0, 1, {}},
        {"fit-target-weight", "Fit target weight",
         "Handle fitting: weight of matching the target vertices relative to the deformation energy "
         "(high: the targeted segment is placed as closely as the handles allow).",
         ParameterSpec::Type::Real, 1e3, 1e-3, 1e8, {}},
        {"fit-bone-weight", "Fit bone-length weight",
         "Handle fitting: weight of keeping every bone at its rest length relative to the deformation "
         "energy (high: targets that would need stretched bones are met by bending instead).",
         ParameterSpec::Type::Real, 1e5, 0.0, 1e8, {}},
        {"fit-iterations", "Fit iterations", "Handle fitting: local–global iterations (at most).",
         ParameterSpec::Type::Integer, 20, 1, 1000, {}},
    };
}

void LbsDeformer::bind(const sdk::AnimalRig& rig, const sdk::ParameterValues& params) {
    bound_ = false;
    if (rig.joints.empty() || rig.bones.empty())
        throw std::runtime_error("LBS: the skeleton is empty (" + std::to_string(rig.joints.size) + " joints, " +
                                 std::to_string(rig.bones.size) + " bones)");
    if (!rig.weights) throw std::runtime_error("LBS: the rig has no skinning weights");
    const Eigen::MatrixXd& W = *rig.weights;
    if (W.rows() != static_cast<Eigen::Index>(rig.restMesh.vertices.size))
        throw std::runtime_error("LBS: the skinning weights have " + std::to_string(W.rows()) +
                                 " rows but the mesh has " + std::to_string(rig.restMesh.vertices.size) +
                                 " vertices");
    if (W.cols() != static_cast<Eigen::Index>(rig.bones.size))
        throw std::runtime_error("LBS: the skinning weights have " + std::to_string(W.cols()) +
                                 " columns but the skeleton has " + std::to_string(rig.bones.size) + " bones");
    if (W.hasNaN()) throw std::runtime_error("LBS: the skinning weights contain NaN");

    const sdk::ParameterValues defaults = sdk::defaultsOf(parameters());
    auto get = [&](const char* name) { return params.get(name, defaults.get(name)); };

    std::vector<Eigen::Vector3d> joints(rig.joints.begin(), rig.joints.end());
    std::vector<std::array<int, 2>> bones(rig.bones.begin(), rig.bones.end());
    bones_ = bones;
    validity_.bind(joints, bones, get("max-bone-stretch"), get("max-joint-angle-change"));

    SkinningArapSolver::Options o;
    o.rotationClusters = static_cast<int>(std::lround(get("rotation-clusters")));
    o.boneRigidity = get("bone-rigidity");
    o.fitTargetWeight = get("fit-target-weight");
    o.fitBoneWeight = get("fit-bone-weight");
    o.fitIterations = static_cast<int>(std::lround(get("fit-iterations")));
    solver_.bind(rig.restMesh, joints, bones, W, o);

    iterations_ = static_cast<int>(std::lround(get("iterations")));
    warmStart_ = get("warm-start") != 0;
    restJoints_ = std::move(joints);
    previous_.resize(0, 3);
    previousHandles_.clear();
    lastIterations_ = 0;
    bound_ = true;
}

void LbsDeformer::deform(sdk::ArrayView<Eigen::Vector3d> handles, std::vector<Eigen::Vector3d>& vertices) {
    if (!bound_) throw std::logic_error("LBS: deform() before bind()");
    if (handles.size != restJoints_.size())
        throw std::invalid_argument("LBS: " + std::to_string(handles.size) + " handles for a skeleton of " +
                                    std::to_string(restJoints_.size()) + " joints");
    SkinningArapSolver::Transforms T = solver_.initialGuess(handles);
    if (warmStart_ && iterations_ > 0 && previous_.rows() > 0) {
        const SkinningArapSolver::Transforms guess = T;
        T = solver_.transport(previous_, {previousHandles_.data(), previousHandles_.size()}, handles);
        lastIterations_ = solver_.solve(handles, T, iterations_, 1e-10, &guess);
    } else {
        lastIterations_ = solver_.solve(handles, T, iterations_);
    }
    solver_.skin(T, vertices);
    previous_ = std::move(T);
    previousHandles_.assign(handles.begin(), handles.end());
}

bool LbsDeformer::valid(sdk::ArrayView<Eigen::Vector3d> handles) const {
    return bound_ && validity_.valid(handles);
}

bool LbsDeformer::fitHandles(const std::vector<int>& vertexIds, const std::vector<Eigen::Vector3d>& targets,
                             const std::vector<Eigen::Vector3d>& initial, const std::vector<bool>& pinned,
                             std::vector<Eigen::Vector3d>& handles) {
    if (!bound_) return false;
    SkinningArapSolver::Transforms T;
    if (!solver_.fit(vertexIds, targets, initial, pinned, handles, T)) return false;
    previous_ = std::move(T);  // the next deform(handles) starts from the fitted solution
    previousHandles_ = handles;
    return true;
}

}  // namespace zm::plugins::lbs
