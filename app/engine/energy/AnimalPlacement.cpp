#include "energy/AnimalPlacement.h"

#include <Eigen/Geometry>

namespace zm {

Eigen::Matrix3d animalTurnRotation(const Configuration& phi, const Vec3& up) {
    if (phi.animalTurn == 0.0) return Eigen::Matrix3d::Identity();
    return Eigen::AngleAxisd(phi.animalTurn, up.normalized()).toRotationMatrix();
}

std::vector<Vec3> unplacedHandles(const Configuration& phi, const Vec3& centre, const Vec3& up) {
    std::vector<Vec3> u = phi.animalHandles;
    if (phi.animalScale == 1.0 && phi.animalTurn == 0.0) return u;
    const Eigen::Matrix3d Rt = animalTurnRotation(phi, up).transpose();
    for (Vec3& h : u) h = centre + Rt * (h - centre) / phi.animalScale;
    return u;
}

void applyAnimalPlacement(std::vector<Vec3>& points, const Configuration& phi, const Vec3& centre, const Vec3& up) {
    if (phi.animalScale == 1.0 && phi.animalTurn == 0.0) return;
    const Eigen::Matrix3d R = phi.animalScale * animalTurnRotation(phi, up);
    for (Vec3& p : points) p = centre + R * (p - centre);
}

void scaleAbout(std::vector<Vec3>& points, double sigma, const Vec3& centre) {
    for (Vec3& p : points) p = centre + sigma * (p - centre);
}

}  // namespace zm
