#include "BendDeformer.h"

#include <zoomorph/sdk/DeformerBlock.h>

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace zm::example {

using sdk::ParameterSpec;

sdk::ParameterSchema BendDeformer::parameters() const {
    return {
        {"max-stretch", "Maximum stretch",
         "A spine segment may grow to (1 + this) times its rest length or shrink to 1/(1 + this).",
         ParameterSpec::Type::Real, 0.5, 0.0, 4.0, {}},
        {"max-bend", "Maximum bend",
         "Largest angle, in degrees, between neighbouring spine segments.",
         ParameterSpec::Type::Real, 75.0, 0.0, 180.0, {}},
    };
}

namespace {
int axisFromBlock(const std::string& name, const Eigen::Vector3d& extent) {
    if (name == "x") return 0;
    if (name == "y") return 1;
    if (name == "z") return 2;
    if (name != "auto") throw std::runtime_error("deformer.axis: expected \"x\", \"y\", \"z\" or \"auto\", got \"" + name + "\"");
    int longest = 0;
    extent.maxCoeff(&longest);
    return longest;
}
}  // namespace

void BendDeformer::bind(const sdk::AnimalRig& rig, const sdk::ParameterValues& params) {
    bound_ = false;
    if (rig.deformerBlock.empty()) throw std::runtime_error("bend: the animal's annotations have no \"deformer\" block");
    const sdk::DeformerBlock block(rig.deformerBlock);
    block.rejectUnknownKeys({"axis", "handles"});
    const int n = block.integer("handles", 5, 3, 64);
    if (rig.restMesh.vertices.size == 0) throw std::runtime_error("bend: the animal mesh has no vertices");

    Eigen::Vector3d lo = rig.restMesh.vertices[0], hi = lo;
    for (const Eigen::Vector3d& v : rig.restMesh.vertices) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
    }
    axis_ = axisFromBlock(block.string("axis", "auto"), hi - lo);
    const double length = hi[axis_] - lo[axis_];
    if (!(length > 0)) throw std::runtime_error("bend: the animal is flat along its spine axis");

    const sdk::ParameterValues defaults = sdk::defaultsOf(parameters());
    maxStretch_ = params.get("max-stretch", defaults.get("max-stretch"));
    maxBendDegrees_ = params.get("max-bend", defaults.get("max-bend"));

    direction_ = Eigen::Vector3d::Unit(axis_);
    restSegment_ = length / (n - 1);
    Eigen::Vector3d start = 0.5 * (lo + hi);
    start[axis_] = lo[axis_];
    rest_.resize(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) rest_[k] = start + (k * restSegment_) * direction_;

    bindings_.resize(rig.restMesh.vertices.size);
    for (std::size_t i = 0; i < bindings_.size(); ++i) {
        const Eigen::Vector3d& v = rig.restMesh.vertices[i];
        const double t = std::clamp((v[axis_] - lo[axis_]) / restSegment_, 0.0, double(n - 1));
        Binding& b = bindings_[i];
        b.segment = std::min(static_cast<int>(t), n - 2);
        b.u = t - b.segment;
        b.offset = v - (rest_[b.segment] + b.u * (rest_[b.segment + 1] - rest_[b.segment]));
    }
    bound_ = true;
}

std::vector<Eigen::Quaterniond> BendDeformer::segmentRotations(sdk::ArrayView<Eigen::Vector3d> handles) const {
    std::vector<Eigen::Quaterniond> s(handles.size - 1, Eigen::Quaterniond::Identity());
    for (std::size_t k = 0; k + 1 < handles.size; ++k) {
        const Eigen::Vector3d d = handles[k + 1] - handles[k];
        // A collapsed segment has no direction: it keeps the previous one's rotation.
        if (d.norm() > 1e-12 * restSegment_) s[k] = Eigen::Quaterniond::FromTwoVectors(direction_, d);
        else if (k > 0) s[k] = s[k - 1];
    }
    return s;
}

void BendDeformer::deform(sdk::ArrayView<Eigen::Vector3d> handles, std::vector<Eigen::Vector3d>& vertices) {
    if (!bound_) throw std::logic_error("bend: deform() before bind()");
    const std::size_t n = rest_.size();
    if (handles.size != n)
        throw std::invalid_argument("bend: " + std::to_string(handles.size) + " handles for a spine of " + std::to_string(n));
    const std::vector<Eigen::Quaterniond> s = segmentRotations(handles);
    std::vector<Eigen::Quaterniond> joint(n);
    joint[0] = s.front();
    joint[n - 1] = s.back();
    for (std::size_t h = 1; h + 1 < n; ++h) joint[h] = s[h - 1].slerp(0.5, s[h]);

    vertices.resize(bindings_.size());
    for (std::size_t i = 0; i < bindings_.size(); ++i) {
        const Binding& b = bindings_[i];
        const Eigen::Vector3d& q0 = handles[b.segment];
        const Eigen::Vector3d& q1 = handles[b.segment + 1];
        const Eigen::Quaterniond r = joint[b.segment].slerp(b.u, joint[b.segment + 1]);
        vertices[i] = q0 + b.u * (q1 - q0) + r * b.offset;
    }
}

bool BendDeformer::valid(sdk::ArrayView<Eigen::Vector3d> handles) const {
    if (!bound_ || handles.size != rest_.size()) return false;
    for (const Eigen::Vector3d& h : handles)
        if (!h.allFinite()) return false;
    const double longest = (1 + maxStretch_) * restSegment_, shortest = restSegment_ / (1 + maxStretch_);
    const double cosMaxBend = std::cos(maxBendDegrees_ * 3.14159265358979323846 / 180.0);
    Eigen::Vector3d previous = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k + 1 < handles.size; ++k) {
        const Eigen::Vector3d d = handles[k + 1] - handles[k];
        const double length = d.norm();
        if (length > longest || length < shortest) return false;
        const Eigen::Vector3d unit = d / length;
        if (k > 0 && unit.dot(previous) < cosMaxBend - 1e-12) return false;
        previous = unit;
    }
    return true;
}

// The fit linearises the deformation by ignoring the rotation of the offsets: vertex i on
// segment k at u is taken to (1 − u) Q_k + u Q_{k+1} + o_i, so the handles solve one small
// least-squares problem per coordinate (at most 64 unknowns):
//   Σ_i ‖(1 − u_i) Q_k + u_i Q_{k+1} − (y_i − o_i)‖² + λ Σ_h ‖Q_h − Q⁰_h‖² + μ Σ_h ‖Δ²(Q − Q⁰)_h‖²
// with Q⁰ = initial, Δ² the second difference along the spine (a straight spine that only
// moves costs no smoothness), λ = 1e-3 and μ = 0.1, both times the number of targets per
// handle. Exact for translations and stretches along the spine; for bends it is the start
// the search evaluates (with the real, rotating deformation) and the refinement improves.
bool BendDeformer::fitHandles(const std::vector<int>& vertexIds, const std::vector<Eigen::Vector3d>& targets,
                              const std::vector<Eigen::Vector3d>& initial, const std::vector<bool>& pinned,
                              std::vector<Eigen::Vector3d>& handles) {
    const int n = static_cast<int>(rest_.size());
    if (!bound_ || static_cast<int>(initial.size()) != n || targets.size() != vertexIds.size()) return false;
    if (!pinned.empty() && static_cast<int>(pinned.size()) != n) return false;
    for (int id : vertexIds)
        if (id < 0 || id >= static_cast<int>(bindings_.size())) return false;
    handles = initial;
    if (vertexIds.empty()) return true;

    const double perHandle = double(vertexIds.size()) / n;
    const double lambda = 1e-3 * perHandle, mu = 0.1 * perHandle;
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
    Eigen::MatrixXd b = Eigen::MatrixXd::Zero(n, 3);
    const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>> q0(initial.data()->data(), n, 3);
    for (std::size_t k = 0; k < vertexIds.size(); ++k) {
        const Binding& v = bindings_[vertexIds[k]];
        const int i = v.segment, j = v.segment + 1;
        const double wi = 1 - v.u, wj = v.u;
        const Eigen::RowVector3d y = (targets[k] - v.offset).transpose();
        a(i, i) += wi * wi, a(i, j) += wi * wj, a(j, i) += wi * wj, a(j, j) += wj * wj;
        b.row(i) += wi * y, b.row(j) += wj * y;
    }
    a.diagonal().array() += lambda;
    b += lambda * q0;
    for (int h = 1; h + 1 < n; ++h) {  // μ ‖Q_{h−1} − 2 Q_h + Q_{h+1} − (the same of Q⁰)‖²
        const int idx[3] = {h - 1, h, h + 1};
        const double c[3] = {1, -2, 1};
        const Eigen::RowVector3d d0 = q0.row(h - 1) - 2 * q0.row(h) + q0.row(h + 1);
        for (int r = 0; r < 3; ++r) {
            for (int s = 0; s < 3; ++s) a(idx[r], idx[s]) += mu * c[r] * c[s];
            b.row(idx[r]) += mu * c[r] * d0;
        }
    }
    // Pinned handles keep their initial position: move them to the right-hand side.
    std::vector<int> freeH;
    for (int h = 0; h < n; ++h)
        if (pinned.empty() || !pinned[h]) freeH.push_back(h);
    if (freeH.empty()) return true;
    const int m = static_cast<int>(freeH.size());
    Eigen::MatrixXd af(m, m), bf(m, 3);
    for (int r = 0; r < m; ++r) {
        bf.row(r) = b.row(freeH[r]);
        for (int h = 0; h < n; ++h)
            if (!pinned.empty() && pinned[h]) bf.row(r) -= a(freeH[r], h) * q0.row(h);
        for (int s = 0; s < m; ++s) af(r, s) = a(freeH[r], freeH[s]);
    }
    const Eigen::LDLT<Eigen::MatrixXd> solver(af);
    if (solver.info() != Eigen::Success) return false;
    const Eigen::MatrixXd x = solver.solve(bf);
    if (!x.allFinite()) return false;
    for (int r = 0; r < m; ++r) handles[freeH[r]] = x.row(r).transpose();
    return true;
}

std::vector<std::array<int, 2>> BendDeformer::handleEdges() const {
    std::vector<std::array<int, 2>> edges;
    for (int k = 0; k + 1 < static_cast<int>(rest_.size()); ++k) edges.push_back({k, k + 1});
    return edges;
}

}  // namespace zm::example
