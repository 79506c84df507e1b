#include "energy/AnimalScale.h"

namespace zm {

std::vector<Vec3> unscaledHandles(const Configuration& phi, const Vec3& centre) {
    std::vector<Vec3> u = phi.animalHandles;
    if (phi.animalScale != 1.0) scaleAbout(u, 1.0 / phi.animalScale, centre);
    return u;
}

void scaleAbout(std::vector<Vec3>& points, double sigma, const Vec3& centre) {
    for (Vec3& p : points) p = centre + sigma * (p - centre);
}

}  // namespace zm
