#include "optimize/BaseFit.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace zm {

PointBox pointBox(const std::vector<Vec3>& points) {
    PointBox b;
    if (points.empty()) return b;
    for (const Vec3& p : points) b.centre += p;
    b.centre /= static_cast<double>(points.size());
    for (const Vec3& p : points) b.spread += (p - b.centre).cwiseAbs2();
    b.spread = (b.spread / static_cast<double>(points.size())).cwiseSqrt();
    return b;
}

namespace {

struct Problem {
    const BaseDeformationModel& model;
    const std::vector<BaseFitPair>& pairs;
    double diagonal;
    const BaseFitOptions& options;

    std::vector<double> parameters(const Eigen::VectorXd& x) const {
        std::vector<double> p(x.size());
        for (int k = 0; k < x.size(); ++k) p[k] = std::clamp(std::exp(x[k]), options.minScale, options.maxScale);
        return p;
    }

    Eigen::VectorXd residuals(const Eigen::VectorXd& x) const {
        const std::vector<double> p = parameters(x);
        const std::vector<PartTransform> parts = model.partTransforms(p);
        const std::vector<Vec3> scales = model.segmentScales(p);
        const std::vector<Vec3> mismatch = model.adjacencyMismatch(parts);
        Eigen::VectorXd r(6 * pairs.size() + x.size() + 3 * mismatch.size());
        for (std::size_t i = 0; i < pairs.size(); ++i) {
            const BaseFitPair& q = pairs[i];
            const PartTransform& t = BaseDeformationModel::segmentTransform(parts, model, q.denseSegment);
            const Vec3 centre = t.apply(q.base.centre);
            const Vec3 spread = scales[q.denseSegment].cwiseAbs().cwiseProduct(q.base.spread);
            r.segment<3>(6 * i) = q.weight * (centre - q.animal.centre) / diagonal;
            r.segment<3>(6 * i + 3) = q.weight * (spread - q.animal.spread) / diagonal;
        }
        r.segment(6 * pairs.size(), x.size()) = std::sqrt(options.regularisation) * x;
        for (std::size_t k = 0; k < mismatch.size(); ++k)
            r.segment<3>(6 * pairs.size() + x.size() + 3 * k) = options.adjacencyWeight * mismatch[k] / diagonal;
        return r;
    }
};

}  // namespace

std::vector<double> fitBaseToCorrespondence(const BaseDeformationModel& model, const std::vector<BaseFitPair>& pairs,
                                            double diagonal, const BaseFitOptions& options, std::vector<double> start) {
    const int n = model.parameterCount();
    if (start.size() != static_cast<std::size_t>(n)) start = model.restParameters();
    if (n == 0 || pairs.empty() || !(diagonal > 0)) return start;
    const Problem problem{model, pairs, diagonal, options};
    Eigen::VectorXd x(n);
    for (int k = 0; k < n; ++k) x[k] = std::log(std::clamp(start[k], options.minScale, options.maxScale));
    Eigen::VectorXd r = problem.residuals(x);
    double cost = r.squaredNorm();
    double mu = 1e-3;
    constexpr double h = 1e-5;
    for (int it = 0; it < options.iterations; ++it) {
        Eigen::MatrixXd J(r.size(), n);
        for (int k = 0; k < n; ++k) {
            Eigen::VectorXd xh = x;
            xh[k] += h;
            J.col(k) = (problem.residuals(xh) - r) / h;
        }
        const Eigen::MatrixXd JtJ = J.transpose() * J;
        const Eigen::VectorXd g = J.transpose() * r;
        bool improved = false;
        for (int tries = 0; tries < 6 && !improved; ++tries) {
            Eigen::MatrixXd A = JtJ;
            A.diagonal() += mu * (JtJ.diagonal().array() + 1e-12).matrix();
            const Eigen::VectorXd dx = A.ldlt().solve(-g);
            Eigen::VectorXd xn = x + dx;
            // The clamp of the scales, in log space, so that the step stays meaningful.
            for (int k = 0; k < n; ++k) xn[k] = std::clamp(xn[k], std::log(options.minScale), std::log(options.maxScale));
            const Eigen::VectorXd rn = problem.residuals(xn);
            if (const double c = rn.squaredNorm(); c < cost) {
                improved = true;
                const double gain = cost - c;
                x = xn, r = rn, cost = c, mu = std::max(mu / 3, 1e-9);
                if (gain < 1e-10) it = options.iterations;  // converged
            } else {
                mu *= 4;
            }
        }
        if (!improved) break;
    }
    return problem.parameters(x);
}

}  // namespace zm
