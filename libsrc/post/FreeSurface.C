#include "post/FreeSurface.H"
#include <algorithm>
#include <cmath>
#include <Eigen/Dense>
#include "backends/HostBackend.H"
#include "core/FatalError.H"
#include "core/Vec.H"
#include "dictionary/Dictionary.H"
#include "grid/CellGrid.H"
#include "kernels/Kernels.H"

namespace sph {

FreeSurfaceSettings readFreeSurfaceSettings(const std::string& caseDir) {
    const Dictionary dict = Dictionary::readFile(caseDir + "/system/sphSurfaceDict");
    dict.checkKeys({"lambdaSurface", "lambdaInterior", "scanRegion", "elevationBinWidth"});
    FreeSurfaceSettings s;
    s.lambdaSurface = dict.scalar("lambdaSurface");
    if (s.lambdaSurface < 0) dict.fail("lambdaSurface", "must not be negative");
    s.lambdaInterior = dict.scalar("lambdaInterior");
    if (!(s.lambdaInterior > s.lambdaSurface))
        dict.fail("lambdaInterior", "must be larger than lambdaSurface (" + dict.tokens("lambdaSurface")[0].text + ")");
    if (!dict.found("scanRegion")) dict.fail("scanRegion", "is missing (on or off)");
    s.scanRegion = dict.boolean("scanRegion", true);
    s.elevationBinWidth = dict.positiveScalar("elevationBinWidth");
    return s;
}

namespace {

// B = L^-1 is only trusted where L is well away from singular; for an isolated particle or a line of
// particles the plain colour gradient gives the direction instead.
constexpr double singularLambda = 1e-3;

template <int Dim, class Kernel>
void detect(const ParticleSnapshot& s, const PhysicsParameters& p, const FreeSurfaceSettings& settings,
            FreeSurface& out) {
    using V = Vec<double, Dim>;
    using M = Eigen::Matrix<double, Dim, Dim>;
    using EV = Eigen::Matrix<double, Dim, 1>;
    const int n = static_cast<int>(s.size());
    const Kernel W(p.h);
    const double support = p.supportRadius(), support2 = support * support;
    const double solidVolume = std::pow(p.solidSpacing, Dim - 1) * p.dp;

    std::vector<V> x(n);
    std::vector<double> volume(n);
    double lo[Dim], hi[Dim];
    for (int d = 0; d < Dim; ++d) lo[d] = hi[d] = n ? s.position[d] : 0.0;
    for (int i = 0; i < n; ++i) {
        for (int d = 0; d < Dim; ++d) {
            x[i][d] = s.position[3 * i + d];
            lo[d] = std::min(lo[d], x[i][d]);
            hi[d] = std::max(hi[d], x[i][d]);
        }
        volume[i] = s.kind[i] == static_cast<int>(ParticleKind::fluid) ? p.mass / s.density[i] : solidVolume;
    }

    // Cell list over the particles' bounding box: cells of the support radius, so the 3^Dim cells
    // around a particle hold all its neighbours.
    const CellGrid<double, Dim> grid = CellGrid<double, Dim>::covering(lo, hi, support);
    std::vector<int> key(n);
    for (int i = 0; i < n; ++i) key[i] = grid.clampedIndex(x[i]);
    HostBackend::Array<int> order, cellStart;
    HostBackend::sortByKey(n, grid.cellCount(), key.data(), order, cellStart);
    const int* sorted = order.data();
    auto forNeighbours = [&](int i, auto&& visit) {
        int c[Dim];
        grid.coords(x[i], c);
        grid.forNeighbourRanges(c, cellStart.data(), [&](int begin, int end) {
            for (int k = begin; k < end; ++k) {
                const int j = sorted[k];
                if (j == i) continue;
                const V xji = x[j] - x[i];
                const double r2 = dot(xji, xji);
                if (r2 < support2) visit(j, xji, r2);
            }
        });
    };

    out.lambda.assign(n, -1.0);
    out.normal.assign(3 * std::size_t(n), 0.0);
    out.surface.assign(n, 0);
    const double h = p.h, sqrt2h2 = 2 * h * h;

#pragma omp parallel for schedule(dynamic, 256)
    for (int i = 0; i < n; ++i) {
        if (s.kind[i] != static_cast<int>(ParticleKind::fluid)) continue;
        // L = sum_j grad_i W_ij (x) x_ji V_j with grad_i W_ij = -x_ji gradFactor: symmetric, and the
        // identity for a full, regular neighbourhood. G = sum_j grad_i W_ij V_j points into the fluid.
        M L = M::Zero();
        EV G = EV::Zero();
        forNeighbours(i, [&](int j, const V& xji, double r2) {
            const double f = -W.gradFactor(r2) * volume[j];
            for (int a = 0; a < Dim; ++a) {
                G[a] += f * xji[a];
                for (int b = 0; b < Dim; ++b) L(a, b) += f * xji[a] * xji[b];
            }
        });
        Eigen::SelfAdjointEigenSolver<M> eigen;
        eigen.computeDirect(L, Eigen::EigenvaluesOnly);
        const double lambda = eigen.eigenvalues().minCoeff();
        EV normal = lambda > singularLambda ? EV(-(L.inverse() * G)) : EV(-G);
        const double length = normal.norm();
        if (length > 0) normal /= length;
        out.lambda[i] = lambda;
        for (int d = 0; d < Dim; ++d) out.normal[3 * i + d] = normal[d];

        bool surface = lambda <= settings.lambdaSurface;
        if (!surface && lambda <= settings.lambdaInterior) {
            surface = true;
            if (settings.scanRegion && length > 0) {
                V nv;
                for (int d = 0; d < Dim; ++d) nv[d] = normal[d];
                forNeighbours(i, [&](int, const V& xji, double r2) {
                    if (!surface) return;
                    V xjT = xji;
                    for (int d = 0; d < Dim; ++d) xjT[d] -= h * nv[d];
                    bool inside;
                    if (r2 >= sqrt2h2) {
                        inside = dot(xjT, xjT) < h * h;
                    } else if constexpr (Dim == 2) {
                        const double along = nv[0] * xjT[0] + nv[1] * xjT[1];
                        const double across = -nv[1] * xjT[0] + nv[0] * xjT[1];
                        inside = std::abs(along) + std::abs(across) < h;
                    } else {
                        const double along = dot(nv, xji);  // cos(angle to n) > cos(pi/4)
                        inside = along > 0 && 2 * along * along > r2;
                    }
                    if (inside) surface = false;
                });
            }
        }
        out.surface[i] = surface ? 1 : 0;
    }
    out.surfaceCount = static_cast<std::size_t>(std::count(out.surface.begin(), out.surface.end(), 1));
}

template <int Dim>
void detectDim(const ParticleSnapshot& s, const PhysicsParameters& p, const FreeSurfaceSettings& settings,
               FreeSurface& out) {
    selectType<Kernels<double, Dim>>("kernel", p.kernel,
                                     [&](auto kernel) { detect<Dim, typename decltype(kernel)::type>(s, p, settings, out); });
}

} // namespace

FreeSurface detectFreeSurface(const ParticleSnapshot& s, const PhysicsParameters& p, const FreeSurfaceSettings& settings) {
    if (s.density.size() < s.size() || s.position.size() != 3 * s.size())
        throw FatalError("free-surface detection: inconsistent particle arrays");
    if (!(p.h > 0) || !(p.mass > 0) || !(p.dp > 0))
        throw FatalError("free-surface detection: h, mass and dp must be positive");
    FreeSurface out;
    if (s.dimension == 2) detectDim<2>(s, p, settings, out);
    else if (s.dimension == 3) detectDim<3>(s, p, settings, out);
    else throw FatalError("free-surface detection: dimension must be 2 or 3, got " + std::to_string(s.dimension));
    return out;
}

} // namespace sph
