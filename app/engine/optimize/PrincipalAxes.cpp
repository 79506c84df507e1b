#include "optimize/PrincipalAxes.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace zm {

PrincipalAxes principalAxes(const std::vector<Vec3>& points) {
    PrincipalAxes a;
    if (points.empty()) return a;
    for (const Vec3& p : points) a.centroid += p;
    a.centroid /= static_cast<double>(points.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const Vec3& p : points) cov += (p - a.centroid) * (p - a.centroid).transpose();
    cov /= static_cast<double>(points.size());
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);  // ascending eigenvalues
    a.axis = eig.eigenvectors().col(2).normalized();
    a.major = std::sqrt(std::max(eig.eigenvalues()[2], 0.0));
    a.second = std::sqrt(std::max(eig.eigenvalues()[1], 0.0));
    a.minor = std::sqrt(std::max(eig.eigenvalues()[0], 0.0));
    return a;
}

}  // namespace zm
