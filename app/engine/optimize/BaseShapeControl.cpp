#include "optimize/BaseShapeControl.h"

#include "core/Error.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>

namespace zm {
namespace {

Vec3 inverseApply(const PartTransform& t, const Vec3& p) {
    return (p - t.origin - t.translation).cwiseQuotient(t.scale) + t.origin;
}

}  // namespace

BaseShapeControl::BaseShapeControl(const DesignProblem& problem, EnergyEvaluator& evaluator, const Configuration& start)
    : problem_(problem), evaluator_(evaluator), start_(start), current_(start.baseScales) {
    const BaseDeformationModel& model = problem.baseModel();
    startParts_ = model.partTransforms(start.baseScales);
    // The animal as φ̂ poses it, to find each handle's segment.
    evaluator.evaluateDeformationOnly(start);
    const std::vector<Vec3>& animal = evaluator.deformedAnimal();
    const Shape& proxy = problem.animalProxy();
    std::vector<int> vertexSegment(proxy.mesh.vertexCount(), -1);
    for (int f = 0; f < proxy.mesh.faceCount(); ++f)
        for (int v : proxy.mesh.faces[f]) vertexSegment[v] = proxy.faceSegments.empty() ? -1 : proxy.faceSegments[f];
    std::map<int, int> partner;  // animal segment id → dense base segment
    for (const auto& [a, b] : start.correspondence) {
        const auto& ids = model.segmentation().ids;
        const auto it = std::find(ids.begin(), ids.end(), b);
        if (it != ids.end()) partner[a] = static_cast<int>(it - ids.begin());
    }
    const int n = static_cast<int>(start.animalHandles.size());
    carrier_.assign(n, -1);
    for (int h = 0; h < n; ++h) {
        int nearest = -1;
        double best = std::numeric_limits<double>::infinity();
        for (int v = 0; v < static_cast<int>(animal.size()); ++v) {
            const double d = (animal[v] - start.animalHandles[h]).squaredNorm();
            if (d < best) best = d, nearest = v;
        }
        if (nearest >= 0)
            if (auto it = partner.find(vertexSegment[nearest]); it != partner.end()) carrier_[h] = it->second;
    }
    if (partner.empty()) return;
    std::vector<int> own = carrier_;
    for (int h = 0; h < n; ++h) {
        if (own[h] >= 0) continue;
        double best = std::numeric_limits<double>::infinity();
        for (int k = 0; k < n; ++k)
            if (own[k] >= 0 && (start.animalHandles[k] - start.animalHandles[h]).squaredNorm() < best)
                best = (start.animalHandles[k] - start.animalHandles[h]).squaredNorm(), carrier_[h] = own[k];
    }
}

Configuration BaseShapeControl::follow(const std::vector<double>& scales) const {
    Configuration c = start_;
    c.baseScales = scales;
    const BaseDeformationModel& model = problem_.baseModel();
    const std::vector<PartTransform> parts = model.partTransforms(scales);
    for (std::size_t h = 0; h < c.animalHandles.size(); ++h) {
        if (carrier_[h] < 0) continue;
        const PartTransform& before = BaseDeformationModel::segmentTransform(startParts_, model, carrier_[h]);
        const PartTransform& after = BaseDeformationModel::segmentTransform(parts, model, carrier_[h]);
        c.animalHandles[h] = after.apply(inverseApply(before, start_.animalHandles[h]));
    }
    return c;
}

BaseControlUpdate BaseShapeControl::update(double baseWeight, const EnergyWeights& weightsIn, int maxIterations) {
    if (!(baseWeight >= 0) || !std::isfinite(baseWeight))
        throw UsageError("", "the base deformation weight must be a non-negative number");
    const auto t0 = std::chrono::steady_clock::now();
    EnergyWeights weights = weightsIn;
    for (const std::string& id : evaluator_.baseRegulariserIds()) weights[id] = baseWeight;  // E_df^b, Eq. (4)
    BaseControlUpdate u;
    const int k = static_cast<int>(current_.size());
    auto energyOf = [&](const Eigen::VectorXd& logScales) {
        std::vector<double> s(k);
        for (int i = 0; i < k; ++i) s[i] = std::exp(logScales[i]);
        ++u.evaluations;
        return evaluator_.evaluateDeformationOnly(follow(s), weights).total;
    };
    Eigen::VectorXd x(k);
    for (int i = 0; i < k; ++i) x[i] = std::log(current_[i]);
    double fx = energyOf(x);
    const double h = 1e-5;
    double step = 0.1;
    for (int it = 0; it < maxIterations && std::isfinite(fx); ++it) {
        Eigen::VectorXd g(k);
        for (int i = 0; i < k; ++i) {  // forward differences: k evaluations per step
            Eigen::VectorXd a = x;
            a[i] += h;
            const double fa = energyOf(a);
            g[i] = std::isfinite(fa) ? (fa - fx) / h : 0.0;
        }
        const double gn = g.norm();
        if (gn < 1e-10) break;
        // Armijo backtracking along −g, the step normalised to `step` in log-scale units.
        bool moved = false;
        for (int tries = 0; tries < 8; ++tries, step *= 0.5) {
            const Eigen::VectorXd y = x - (step / gn) * g;
            const double fy = energyOf(y);
            if (std::isfinite(fy) && fy <= fx - 1e-4 * step * gn) {
                x = y, fx = fy, moved = true;
                step *= 1.5;
                break;
            }
        }
        ++u.iterations;
        if (!moved) break;
    }
    for (int i = 0; i < k; ++i) current_[i] = std::exp(x[i]);
    u.phi = follow(current_);
    u.energy = evaluator_.evaluateDeformationOnly(u.phi, weights);
    u.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return u;
}

}  // namespace zm
