#include "SkinningArapSolver.h"

#include "RotationClusters.h"

#include "zoomorph/sdk/math/BestFitRotation.h"
#include "zoomorph/sdk/math/CotangentWeights.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace zm::plugins::lbs {

namespace {
constexpr double kWeightPrune = 1e-6;
}

void SkinningArapSolver::bind(sdk::MeshView rest, const std::vector<Eigen::Vector3d>& joints,
                              const std::vector<std::array<int, 2>>& bones, const Eigen::MatrixXd& weights,
                              const Options& options) {
    const int n = static_cast<int>(rest.vertices.size);
    const int nb = static_cast<int>(bones.size());
    const int nj = static_cast<int>(joints.size());
    if (n == 0) throw std::runtime_error("LBS: the rest mesh has no vertices");
    if (nj == 0 || nb == 0) throw std::runtime_error("LBS: the skeleton is empty (no joints or no bones)");
    if (weights.rows() != n)
        throw std::runtime_error("LBS: the skinning weights have " + std::to_string(weights.rows()) +
                                 " rows but the mesh has " + std::to_string(n) + " vertices");
    if (weights.cols() != nb)
        throw std::runtime_error("LBS: the skinning weights have " + std::to_string(weights.cols()) +
                                 " columns but the skeleton has " + std::to_string(nb) + " bones");
    if (!weights.allFinite()) throw std::runtime_error("LBS: the skinning weights contain NaN or infinite values");
    for (int b = 0; b < nb; ++b)
        for (int e = 0; e < 2; ++e)
            if (bones[b][e] < 0 || bones[b][e] >= nj)
                throw std::runtime_error("LBS: bone " + std::to_string(b) + " refers to joint " +
                                         std::to_string(bones[b][e]) + " of a skeleton with " +
                                         std::to_string(nj) + " joints");

    for (std::size_t f = 0; f < rest.faces.size; ++f)
        for (int k = 0; k < 3; ++k)
            if (rest.faces[f](k) < 0 || rest.faces[f](k) >= n)
                throw std::runtime_error("LBS: face " + std::to_string(f) + " refers to vertex " +
                                         std::to_string(rest.faces[f](k)) + " of a mesh with " + std::to_string(n) +
                                         " vertices");

    options_ = options;
    bones_ = bones;

    // Work in a normalised frame (centre at the origin, unit bounding-box diagonal): the KKT
    // matrix mixes linear (length²) and translational (1) entries.
    Eigen::Vector3d lo = rest.vertices[0], hi = rest.vertices[0];
    for (const Eigen::Vector3d& p : rest.vertices) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    for (const Eigen::Vector3d& j : joints) {
        lo = lo.cwiseMin(j);
        hi = hi.cwiseMax(j);
    }
    center_ = 0.5 * (lo + hi);
    scale_ = (hi - lo).norm();
    if (!(scale_ > 0) || !std::isfinite(scale_)) throw std::runtime_error("LBS: the rest mesh has no extent");
    std::vector<Eigen::Vector3d> p(n);
    for (int i = 0; i < n; ++i) p[i] = (rest.vertices[i] - center_) / scale_;
    joints_.resize(nj);
    for (int j = 0; j < nj; ++j) joints_[j] = (joints[j] - center_) / scale_;
    for (int b = 0; b < nb; ++b)
        if (!((joints_[bones[b][1]] - joints_[bones[b][0]]).norm() > 1e-12))
            throw std::runtime_error("LBS: bone " + std::to_string(b) + " has zero length");

    // Pruned, normalised weights and the LBS matrix M.
    Eigen::MatrixXd w = weights;
    for (int i = 0; i < n; ++i) {
        for (int b = 0; b < nb; ++b)
            if (std::abs(w(i, b)) < kWeightPrune) w(i, b) = 0;
        const double sum = w.row(i).sum();
        if (!(std::abs(sum) > 1e-9))
            throw std::runtime_error("LBS: vertex " + std::to_string(i) + " has no skinning weight");
        w.row(i) /= sum;
    }
    std::vector<Eigen::Triplet<double>> mt;
    for (int i = 0; i < n; ++i)
        for (int b = 0; b < nb; ++b)
            if (w(i, b) != 0) {
                for (int r = 0; r < 3; ++r) mt.emplace_back(i, 4 * b + r, w(i, b) * p[i](r));
                mt.emplace_back(i, 4 * b + 3, w(i, b));
            }
    M_.resize(n, 4 * nb);
    M_.setFromTriplets(mt.begin(), mt.end());
    M_.makeCompressed();

    // Rotation clusters, cotangent Laplacian, A = Mᵀ L M and G.
    const std::vector<int> cluster = clusterByWeights(w, options.rotationClusters);
    clusters_ = 1 + *std::max_element(cluster.begin(), cluster.end());
    const int nr = clusters_ + nb;  // rotations: clusters, then bones

    std::vector<Eigen::Vector3d> restCopy = p;
    const sdk::MeshView normalised{{restCopy.data(), restCopy.size()}, rest.faces};
    const std::vector<sdk::math::WeightedEdge> edges =
        sdk::math::cotangentEdgeWeights(normalised, sdk::math::NegativeWeights::Absolute);
    std::vector<Eigen::Triplet<double>> lt, et;
    energyConstant_ = 0;
    for (const sdk::math::WeightedEdge& e : edges) {
        if (e.w == 0) continue;
        lt.emplace_back(e.i, e.i, e.w);
        lt.emplace_back(e.j, e.j, e.w);
        lt.emplace_back(e.i, e.j, -e.w);
        lt.emplace_back(e.j, e.i, -e.w);
        const Eigen::Vector3d d = p[e.i] - p[e.j];
        energyConstant_ += 2.0 * e.w * d.squaredNorm();
        for (const int c : {cluster[e.i], cluster[e.j]})
            for (int r = 0; r < 3; ++r) {
                et.emplace_back(3 * c + r, e.i, e.w * d(r));
                et.emplace_back(3 * c + r, e.j, -e.w * d(r));
            }
    }
    Eigen::SparseMatrix<double> L(n, n), EK(3 * clusters_, n);
    L.setFromTriplets(lt.begin(), lt.end());
    EK.setFromTriplets(et.begin(), et.end());
    const Eigen::SparseMatrix<double> Mc = M_;  // column-major copy for the products
    const Eigen::MatrixXd A = Eigen::MatrixXd(Mc.transpose() * (L * Mc));
    const Eigen::MatrixXd G = Eigen::MatrixXd(EK * Mc);

    double trLin = 0;
    for (int b = 0; b < nb; ++b)
        for (int r = 0; r < 3; ++r) trLin += A(4 * b + r, 4 * b + r);
    rho_ = options.boneRigidity * 0.5 * (4.0 * trLin / (3.0 * nb));
    if (!(rho_ > 0)) rho_ = options.boneRigidity;  // no edges at all
    energyConstant_ += 3.0 * rho_ * nb;

    Gall_ = Eigen::MatrixXd::Zero(3 * nr, 4 * nb);
    Gall_.topRows(3 * clusters_) = G;
    Eigen::MatrixXd W = Eigen::MatrixXd::Zero(3 * nr, 4 * nb);
    W.topRows(3 * clusters_) = G;
    for (int b = 0; b < nb; ++b)
        for (int r = 0; r < 3; ++r) {
            Gall_(3 * (clusters_ + b) + r, 4 * b + r) = 1.0;
            W(3 * (clusters_ + b) + r, 4 * b + r) = rho_;
        }
    W2t_ = 2.0 * W.transpose();

    K_ = 4.0 * A;
    for (int b = 0; b < nb; ++b)
        for (int r = 0; r < 3; ++r) K_(4 * b + r, 4 * b + r) += 2.0 * rho_;

    const int nt = 4 * nb, nc = 2 * nb;
    Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(nt + nc, nt + nc);
    kkt.topLeftCorner(nt, nt) = K_;
    for (int b = 0; b < nb; ++b)
        for (int e = 0; e < 2; ++e) {
            const Eigen::Vector3d& j = joints_[bones[b][e]];
            for (int r = 0; r < 3; ++r) kkt(nt + 2 * b + e, 4 * b + r) = kkt(4 * b + r, nt + 2 * b + e) = j(r);
            kkt(nt + 2 * b + e, 4 * b + 3) = kkt(4 * b + 3, nt + 2 * b + e) = 1.0;
        }
    Eigen::FullPivLU<Eigen::MatrixXd> lu(kkt);
    if (lu.rank() < nt + nc)
        throw std::runtime_error("LBS: the skinning system is singular (rank " + std::to_string(lu.rank()) +
                                 " of " + std::to_string(nt + nc) + ")");
    const Eigen::MatrixXd inv = lu.inverse();
    P_ = inv.topLeftCorner(nt, nt) * W2t_;
    Q_ = inv.topRightCorner(nt, nc);
    Z_ = Eigen::MatrixXd::Zero(nt, nj);
    for (int b = 0; b < nb; ++b)
        for (int e = 0; e < 2; ++e) Z_.col(bones[b][e]) += Q_.col(2 * b + e);
    ZtK_ = Z_.transpose() * K_;
    ZtKZ_ = ZtK_ * Z_;

    cov_.resize(3 * nr, 3);
    rot_.resize(3 * nr, 3);
}

SkinningArapSolver::Transforms SkinningArapSolver::restTransforms() const {
    Transforms T = Transforms::Zero(4 * boneCount(), 3);
    for (int b = 0; b < boneCount(); ++b) T.block<3, 3>(4 * b, 0).setIdentity();
    return T;
}

Eigen::Matrix<double, Eigen::Dynamic, 3> SkinningArapSolver::constraintValues(
    sdk::ArrayView<Eigen::Vector3d> joints) const {
    if (joints.size != joints_.size())
        throw std::invalid_argument("LBS: " + std::to_string(joints.size) + " joint positions for a skeleton of " +
                                    std::to_string(joints_.size()) + " joints");
    Eigen::Matrix<double, Eigen::Dynamic, 3> phi(2 * boneCount(), 3);
    for (int b = 0; b < boneCount(); ++b)
        for (int e = 0; e < 2; ++e) phi.row(2 * b + e) = ((joints[bones_[b][e]] - center_) / scale_).transpose();
    return phi;
}

SkinningArapSolver::Transforms SkinningArapSolver::initialGuess(sdk::ArrayView<Eigen::Vector3d> joints) const {
    const Eigen::Matrix<double, Eigen::Dynamic, 3> phi = constraintValues(joints);
    Transforms T(4 * boneCount(), 3);
    for (int b = 0; b < boneCount(); ++b) {
        const Eigen::Vector3d j0 = joints_[bones_[b][0]], j1 = joints_[bones_[b][1]];
        const Eigen::Vector3d f0 = phi.row(2 * b).transpose(), f1 = phi.row(2 * b + 1).transpose();
        const Eigen::Vector3d d0 = j1 - j0, d1 = f1 - f0;
        const Eigen::Vector3d a = d0.normalized();
        const double s = d1.norm() / d0.norm();
        Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
        if (d1.norm() > 1e-12) R = Eigen::Quaterniond::FromTwoVectors(d0, d1).toRotationMatrix();
        const Eigen::Matrix3d Lb = R * (Eigen::Matrix3d::Identity() + (s - 1.0) * a * a.transpose());
        T.block<3, 3>(4 * b, 0) = Lb.transpose();
        T.row(4 * b + 3) = (f0 - Lb * j0).transpose();
    }
    return T;
}

SkinningArapSolver::Transforms SkinningArapSolver::transport(const Transforms& T, sdk::ArrayView<Eigen::Vector3d> from,
                                                             sdk::ArrayView<Eigen::Vector3d> to) const {
    const Eigen::Matrix<double, Eigen::Dynamic, 3> a = constraintValues(from), c = constraintValues(to);
    if (T.rows() != 4 * boneCount()) return initialGuess(to);
    Transforms out(T.rows(), 3);
    for (int b = 0; b < boneCount(); ++b) {
        const Eigen::Vector3d d0 = (a.row(2 * b + 1) - a.row(2 * b)).transpose();
        const Eigen::Vector3d d1 = (c.row(2 * b + 1) - c.row(2 * b)).transpose();
        if (!(d0.norm() > 1e-12 && d1.norm() > 1e-12)) return initialGuess(to);  // a collapsed bone
        const Eigen::Matrix3d R = Eigen::Quaterniond::FromTwoVectors(d0, d1).toRotationMatrix();
        const Eigen::Vector3d axis = d1.normalized();
        const double s = d1.norm() / d0.norm();
        const Eigen::Matrix3d previous = T.block<3, 3>(4 * b, 0).transpose();
        const Eigen::Matrix3d Lb = (Eigen::Matrix3d::Identity() + (s - 1.0) * axis * axis.transpose()) * R * previous;
        out.block<3, 3>(4 * b, 0) = Lb.transpose();
        out.row(4 * b + 3) = c.row(2 * b) - (Lb * joints_[bones_[b][0]]).transpose();
    }
    return out;
}

void SkinningArapSolver::localStep(const Transforms& T) {
    cov_.noalias() = Gall_ * T;
    const int nr = static_cast<int>(cov_.rows() / 3);
    for (int k = 0; k < nr; ++k) {
        const Eigen::Matrix3d S = cov_.block<3, 3>(3 * k, 0);
        rot_.block<3, 3>(3 * k, 0) = sdk::math::bestFitRotation(S).transpose();
    }
}

double SkinningArapSolver::energyAfterLocalStep(const Transforms& T) const {
    // f = ½ tr(Tᵀ K T) − tr(Tᵀ b) + c with tr(Tᵀ b) = 2 Σ_k w_k ⟨S_k, R_kᵀ⟩ (w = 1 for the
    // clusters, ρ for the bones): S_k is in cov_, R_kᵀ in rot_.
    double linear = 0;
    const int nr = static_cast<int>(cov_.rows() / 3);
    for (int k = 0; k < nr; ++k)
        linear += (k < clusters_ ? 2.0 : 2.0 * rho_) *
                  cov_.block<3, 3>(3 * k, 0).cwiseProduct(rot_.block<3, 3>(3 * k, 0)).sum();
    return 0.5 * (T.transpose() * K_ * T).trace() - linear + energyConstant_;
}

int SkinningArapSolver::solve(sdk::ArrayView<Eigen::Vector3d> joints, Transforms& T, int iterations,
                              double tolerance, const Transforms* alternative) {
    const Eigen::Matrix<double, Eigen::Dynamic, 3> phi = constraintValues(joints);
    if (T.rows() != 4 * boneCount()) T = initialGuess(joints);
    if (iterations <= 0) return 0;
    const Eigen::Matrix<double, Eigen::Dynamic, 3> qphi = Q_ * phi;
    localStep(T);
    if (alternative && alternative->rows() == T.rows()) {
        const double current = energyAfterLocalStep(T);
        const Eigen::Matrix<double, Eigen::Dynamic, 3> kept = rot_;
        localStep(*alternative);
        if (energyAfterLocalStep(*alternative) < current)
            T = *alternative;
        else
            rot_ = kept;
    }
    Transforms next(T.rows(), 3);
    for (int it = 0; it < iterations; ++it) {
        if (it > 0) localStep(T);
        next.noalias() = P_ * rot_;
        next += qphi;
        const double delta = (next - T).cwiseAbs().maxCoeff();
        T.swap(next);
        if (delta <= tolerance) return it + 1;
    }
    return iterations;
}

void SkinningArapSolver::skin(const Transforms& T, std::vector<Eigen::Vector3d>& vertices) const {
    vertices.resize(M_.rows());
    Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>> X(vertices.data()->data(), M_.rows(), 3);
    X.noalias() = M_ * T;
    X *= scale_;
    X.rowwise() += center_.transpose();
}

double SkinningArapSolver::energy(const Transforms& T) {
    localStep(T);
    return energyAfterLocalStep(T);
}

bool SkinningArapSolver::fit(const std::vector<int>& vertexIds, const std::vector<Eigen::Vector3d>& targets,
                             const std::vector<Eigen::Vector3d>& initial, const std::vector<bool>& pinned,
                             std::vector<Eigen::Vector3d>& joints, Transforms& T) {
    const int nj = jointCount(), m = static_cast<int>(vertexIds.size());
    if (static_cast<int>(initial.size()) != nj || targets.size() != vertexIds.size()) return false;
    if (!pinned.empty() && static_cast<int>(pinned.size()) != nj) return false;
    for (int id : vertexIds)
        if (id < 0 || id >= vertexCount()) return false;
    std::vector<int> freeJ, fixedJ;
    for (int j = 0; j < nj; ++j) (!pinned.empty() && pinned[j] ? fixedJ : freeJ).push_back(j);
    if (m == 0 && fixedJ.empty()) return false;

    const sdk::ArrayView<Eigen::Vector3d> initialView{initial.data(), initial.size()};
    joints = initial;
    if (freeJ.empty() || m == 0) {
        T = initialGuess(initialView);
        solve(initialView, T, options_.fitIterations);
        return true;
    }

    Eigen::Matrix<double, Eigen::Dynamic, 3> J(nj, 3), Y(m, 3);
    for (int j = 0; j < nj; ++j) J.row(j) = ((initial[j] - center_) / scale_).transpose();
    for (int k = 0; k < m; ++k) Y.row(k) = ((targets[k] - center_) / scale_).transpose();
    Eigen::MatrixXd Ms(m, M_.cols());
    for (int k = 0; k < m; ++k) Ms.row(k) = M_.row(vertexIds[k]);
    const Eigen::MatrixXd MsZ = Ms * Z_;
    const Eigen::MatrixXd Ndata = MsZ.transpose() * MsZ;
    const double trE = ZtKZ_.trace(), trD = Ndata.trace();
    const double beta = trD > 0 ? options_.fitTargetWeight * trE / trD : 0.0;
    // Bone lengths (issue 14, point 1): γ Σ_b ‖(J_child − J_parent) − ℓ_b d_b‖² with d_b the
    // bone's current direction (updated in each local step, like the ARAP rotations), so a
    // bone turns freely but resists stretching; without it inconsistent targets (legs
    // spread wider than the animal's) were met by stretching bones many times their length.
    const int nb = boneCount();
    Eigen::MatrixXd incidence = Eigen::MatrixXd::Zero(nb, nj);
    Eigen::VectorXd restLength(nb);
    for (int b = 0; b < nb; ++b) {
        incidence(b, bones_[b][0]) = -1.0;
        incidence(b, bones_[b][1]) = 1.0;
        restLength[b] = (joints_[bones_[b][1]] - joints_[bones_[b][0]]).norm();
    }
    const Eigen::MatrixXd BtB = incidence.transpose() * incidence;
    const double gamma = options_.fitBoneWeight * trE / std::max(BtB.trace(), 1e-12);
    Eigen::MatrixXd N = ZtKZ_ + beta * Ndata + gamma * BtB;
    const double mu = 1e-10 * N.trace() / nj;
    N.diagonal().array() += mu;

    const int nf = static_cast<int>(freeJ.size()), np = static_cast<int>(fixedJ.size());
    Eigen::MatrixXd Nff(nf, nf), Nfp(nf, np);
    for (int a = 0; a < nf; ++a) {
        for (int b = 0; b < nf; ++b) Nff(a, b) = N(freeJ[a], freeJ[b]);
        for (int b = 0; b < np; ++b) Nfp(a, b) = N(freeJ[a], fixedJ[b]);
    }
    Eigen::Matrix<double, Eigen::Dynamic, 3> Jp(np, 3);
    for (int b = 0; b < np; ++b) Jp.row(b) = J.row(fixedJ[b]);
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(Nff);

    T = initialGuess(initialView);
    solve(initialView, T, 4);
    for (int it = 0; it < options_.fitIterations; ++it) {
        localStep(T);
        const Eigen::Matrix<double, Eigen::Dynamic, 3> b = W2t_ * rot_;
        const Eigen::Matrix<double, Eigen::Dynamic, 3> T0 = P_ * rot_;
        Eigen::Matrix<double, Eigen::Dynamic, 3> boneVectors(nb, 3);
        for (int k = 0; k < nb; ++k) {
            const Eigen::Vector3d d = (J.row(bones_[k][1]) - J.row(bones_[k][0])).transpose();
            const Eigen::Vector3d rest = joints_[bones_[k][1]] - joints_[bones_[k][0]];
            boneVectors.row(k) = (restLength[k] * (d.norm() > 1e-12 ? d.normalized() : rest.normalized())).transpose();
        }
        const Eigen::Matrix<double, Eigen::Dynamic, 3> rhs = Z_.transpose() * b - ZtK_ * T0 +
                                                             beta * MsZ.transpose() * (Y - Ms * T0) +
                                                             gamma * incidence.transpose() * boneVectors + mu * J;
        Eigen::Matrix<double, Eigen::Dynamic, 3> rf(nf, 3);
        for (int a = 0; a < nf; ++a) rf.row(a) = rhs.row(freeJ[a]);
        if (np > 0) rf -= Nfp * Jp;
        const Eigen::Matrix<double, Eigen::Dynamic, 3> jf = ldlt.solve(rf);
        double delta = 0;
        for (int a = 0; a < nf; ++a) {
            delta = std::max(delta, (jf.row(a) - J.row(freeJ[a])).cwiseAbs().maxCoeff());
            J.row(freeJ[a]) = jf.row(a);
        }
        T = T0 + Z_ * J;
        if (!J.allFinite()) return false;
        if (delta <= 1e-8) break;  // 1e-8 of the rig's diagonal: far below a voxel
    }
    for (int a = 0; a < nf; ++a) joints[freeJ[a]] = center_ + scale_ * J.row(freeJ[a]).transpose();
    return true;
}

}  // namespace zm::plugins::lbs
