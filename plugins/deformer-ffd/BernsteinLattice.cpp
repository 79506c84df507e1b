#include "BernsteinLattice.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace zm::plugins::ffd {

Eigen::Vector3d LatticeGrid::point(int i, int j, int k) const {
    const Eigen::Vector3d f(double(i) / (dims[0] - 1), double(j) / (dims[1] - 1), double(k) / (dims[2] - 1));
    return origin + f.cwiseProduct(extent);
}

std::vector<Eigen::Vector3d> LatticeGrid::points() const {
    std::vector<Eigen::Vector3d> out(controlCount());
    for (int k = 0; k < dims[2]; ++k)
        for (int j = 0; j < dims[1]; ++j)
            for (int i = 0; i < dims[0]; ++i) out[index(i, j, k)] = point(i, j, k);
    return out;
}

std::vector<std::array<int, 2>> LatticeGrid::edges() const {
    std::vector<std::array<int, 2>> out;
    for (int k = 0; k < dims[2]; ++k)
        for (int j = 0; j < dims[1]; ++j)
            for (int i = 0; i < dims[0]; ++i) {
                if (i + 1 < dims[0]) out.push_back({index(i, j, k), index(i + 1, j, k)});
                if (j + 1 < dims[1]) out.push_back({index(i, j, k), index(i, j + 1, k)});
                if (k + 1 < dims[2]) out.push_back({index(i, j, k), index(i, j, k + 1)});
            }
    return out;
}

LatticeGrid enclosingLattice(sdk::MeshView mesh, std::array<int, 3> dims, double margin) {
    for (int a = 0; a < 3; ++a)
        if (dims[a] < 2)
            throw std::runtime_error("FFD: the lattice needs at least 2 control points per axis (got " +
                                     std::to_string(dims[0]) + "×" + std::to_string(dims[1]) + "×" +
                                     std::to_string(dims[2]) + ")");
    if (mesh.vertices.empty()) throw std::runtime_error("FFD: the rest mesh has no vertices");
    Eigen::Vector3d lo = mesh.vertices[0], hi = mesh.vertices[0];
    for (const Eigen::Vector3d& p : mesh.vertices) {
        if (!p.allFinite()) throw std::runtime_error("FFD: the rest mesh has a non-finite vertex");
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    double grow = margin * (hi - lo).norm();
    if (!(grow > 0)) grow = std::max(1e-3, 1e-3 * hi.cwiseAbs().maxCoeff());  // a single point
    LatticeGrid g;
    g.dims = dims;
    g.origin = lo.array() - grow;
    g.extent = (hi - lo).array() + 2 * grow;
    return g;
}

void bernsteinBasis(int n, double t, double* out) {
    // b_i^n(t) = C(n,i) tⁱ (1−t)ⁿ⁻ⁱ with the binomials built incrementally.
    const double s = 1.0 - t;
    double binom = 1.0;
    for (int i = 0; i <= n; ++i) {
        out[i] = binom * std::pow(t, i) * std::pow(s, n - i);
        binom = binom * (n - i) / (i + 1);
    }
}

Eigen::MatrixXd basisMatrix(const LatticeGrid& grid, sdk::ArrayView<Eigen::Vector3d> points) {
    const int nx = grid.dims[0], ny = grid.dims[1], nz = grid.dims[2];
    Eigen::MatrixXd B(static_cast<Eigen::Index>(points.size), grid.controlCount());
    std::vector<double> bx(nx), by(ny), bz(nz);
    for (std::size_t v = 0; v < points.size; ++v) {
        const Eigen::Vector3d local = (points[v] - grid.origin).cwiseQuotient(grid.extent);
        bernsteinBasis(nx - 1, local.x(), bx.data());
        bernsteinBasis(ny - 1, local.y(), by.data());
        bernsteinBasis(nz - 1, local.z(), bz.data());
        for (int k = 0; k < nz; ++k)
            for (int j = 0; j < ny; ++j) {
                const double jk = by[j] * bz[k];
                for (int i = 0; i < nx; ++i) B(static_cast<Eigen::Index>(v), grid.index(i, j, k)) = bx[i] * jk;
            }
    }
    return B;
}

}  // namespace zm::plugins::ffd
