// The fluid pair terms (interactions/FluidPair.H) against the papers' formulas, evaluated here from scratch with
// the kernels' derivatives written out by hand: seed Eq. 6 (continuity), Eq. 7 (pressure), Eq. 8-9 (artificial
// viscosity, Monaghan 1992), the laminar term of Lo & Shao (2002) and delta-SPH (Molteni & Colagrossi 2009) with
// the hydrostatic correction of Fourtakas et al. (2019). testPhysics.C checks signs and symmetry; these pin the
// values, so that a wrong coefficient, a lost factor or a flipped sign fails. Each term is isolated by the
// scheme (NoViscosity, NoDiffusion) or by equal and opposite pressures, then all are checked together.
#include <gtest/gtest.h>
#include <array>
#include <cmath>
#include <string>
#include <vector>
#include "boundaries/RepulsiveWall.H"
#include "diffusion/Diffusions.H"
#include "interactions/FluidPair.H"
#include "kernels/Kernels.H"
#include "viscosity/Viscosities.H"

using namespace sph;

namespace {

constexpr double pi = 3.14159265358979323846;

// dW/dr from each kernel's formula, q = r/h, support 2h.
template <template <class, int> class Kernel>
struct KernelFormula;

// Seed Eq. 3: W = sigma (1 - 1.5 q^2 + 0.75 q^3) for q < 1, sigma/4 (2 - q)^3 for 1 <= q < 2, sigma = 10/(7 pi h^2)
// in 2D and 1/(pi h^3) in 3D.
template <>
struct KernelFormula<CubicSpline> {
    static double dWdr(double r, double h, int dim) {
        const double sigma = dim == 2 ? 10.0 / (7.0 * pi * h * h) : 1.0 / (pi * h * h * h);
        const double q = r / h;
        if (q < 1) return sigma * (-3.0 * q + 2.25 * q * q) / h;
        if (q < 2) return sigma * 0.25 * 3.0 * (2 - q) * (2 - q) * (-1.0) / h;
        return 0;
    }
};

// Wendland C2: W = sigma (1 - q/2)^4 (2q + 1), sigma = 7/(4 pi h^2) in 2D and 21/(16 pi h^3) in 3D; the product
// rule as it stands (not the library's simplified -5 q sigma (1 - q/2)^3).
template <>
struct KernelFormula<WendlandC2> {
    static double dWdr(double r, double h, int dim) {
        const double sigma = dim == 2 ? 7.0 / (4.0 * pi * h * h) : 21.0 / (16.0 * pi * h * h * h);
        const double q = r / h;
        if (q >= 2) return 0;
        const double t = 1 - 0.5 * q;
        return sigma * (4 * t * t * t * (-0.5) * (2 * q + 1) + t * t * t * t * 2) / h;
    }
};

template <int Dim>
using Vector = std::array<double, Dim>;

template <int Dim>
double dot(const Vector<Dim>& a, const Vector<Dim>& b) {
    double s = 0;
    for (int d = 0; d < Dim; ++d) s += a[d] * b[d];
    return s;
}
template <int Dim>
Vector<Dim> scaled(double s, Vector<Dim> a) {
    for (double& v : a) v *= s;
    return a;
}
template <int Dim>
Vector<Dim> sum(Vector<Dim> a, const Vector<Dim>& b) {
    for (int d = 0; d < Dim; ++d) a[d] += b[d];
    return a;
}

// One kernel in one dimension: what a test is run for.
template <template <class, int> class K, int D>
struct Configuration {
    static constexpr int dim = D;
    template <class Real>
    using Kernel = K<Real, D>;
    using Formula = KernelFormula<K>;
    static std::string name() { return std::string(K<double, D>::name) + " " + std::to_string(D) + "D"; }
};

template <class F>
void forEachConfiguration(F check) {
    check(Configuration<CubicSpline, 2>{});
    check(Configuration<CubicSpline, 3>{});
    check(Configuration<WendlandC2, 2>{});
    check(Configuration<WendlandC2, 3>{});
}

template <class Real, class C, template <class, int> class Viscosity, template <class, int> class Diffusion>
using PairOf = FluidPair<Real, C::dim,
                         Scheme<typename C::template Kernel<Real>, Viscosity<Real, C::dim>, Diffusion<Real, C::dim>,
                                RepulsiveWall<Real, C::dim>>>;

// The sphSchemes coefficients a test gives, all away from their defaults (a coefficient read under the wrong
// name, or not read, then fails).
struct SchemeCoefficients {
    double tau, epsilon, nu, delta;
};
constexpr SchemeCoefficients nonDefault{0.05, 0.02, 1e-3, 0.2};
// What the entries take when sphSchemes gives nothing: the seed's tau and epsilon, and the headers' delta and
// laminar epsilon (nu has no default).
constexpr SchemeCoefficients defaults{0.01, 0.01, 1e-3, 0.1};

constexpr double c0 = 20, rho0 = 1000, gamma = 7;

// Water with c0 = 20 m/s, h = 0.02 and gravity tilted off the axes (the hydrostatic correction of delta-SPH
// takes the whole g . r_ij, not only its vertical part).
template <int Dim>
PhysicsParameters pairParameters() {
    PhysicsParameters p;
    p.dimension = Dim;
    p.h = 0.02;
    p.dp = p.h / 1.3;
    p.mass = rho0 * std::pow(p.dp, Dim);
    p.rho0 = rho0;
    p.gamma = gamma;
    p.P0 = rho0 * c0 * c0 / gamma;
    const double g[3] = {0.3, Dim == 2 ? -9.81 : -0.4, Dim == 2 ? 0.0 : -9.8};
    for (int d = 0; d < 3; ++d) p.gravity[d] = g[d];
    return p;
}
template <int Dim>
PhysicsParameters pairParameters(const SchemeCoefficients& k) {
    PhysicsParameters p = pairParameters<Dim>();
    p.viscosityCoeffs.numbers = {{"tau", k.tau}, {"epsilon", k.epsilon}, {"nu", k.nu}};
    p.diffusionCoeffs.numbers = {{"delta", k.delta}};
    return p;
}

template <int Dim>
struct PairState {
    Vector<Dim> xi, xj, ui, uj;
    double rhoI, rhoJ, pI, pJ, cI, cJ;
    Vector<Dim> rij() const { return sum<Dim>(xi, scaled<Dim>(-1, xj)); }
    Vector<Dim> uij() const { return sum<Dim>(ui, scaled<Dim>(-1, uj)); }
};

// A direction off the axes, and a unit vector across it.
template <int Dim>
struct Direction {
    Vector<Dim> along, across;
};
template <int Dim>
std::vector<Direction<Dim>> pairDirections() {
    if constexpr (Dim == 2) return {{{0.6, 0.8}, {-0.8, 0.6}}, {{-0.96, 0.28}, {-0.28, -0.96}}};
    else return {{{2 / 7.0, 3 / 7.0, 6 / 7.0}, {3 / 7.0, -6 / 7.0, 2 / 7.0}}, {{-6 / 7.0, 2 / 7.0, 3 / 7.0}, {3 / 7.0, 6 / 7.0, 2 / 7.0}}};
}

// The first Dim of three components.
template <int Dim>
Vector<Dim> firstComponents(const std::array<double, 3>& v) {
    Vector<Dim> r;
    for (int d = 0; d < Dim; ++d) r[d] = v[d];
    return r;
}

// Pairs inside the support (q = r/h from near 0 to just below 2, across the cubic spline's q = 1), along two
// directions off the axes, approaching (u_ij . r_ij < 0) and receding, with a tangential relative velocity too
// (the laminar term follows u_ij, not only its radial part).
template <int Dim>
std::vector<PairState<Dim>> chosenPairs(double h) {
    const std::vector<Direction<Dim>> directions = pairDirections<Dim>();
    std::vector<PairState<Dim>> pairs;
    int n = 0;
    for (double q : {0.05, 0.3, 0.9, 1.0, 1.3, 1.8, 1.97})
        for (double approach : {1.0, -1.0}) {
            const Direction<Dim>& e = directions[n++ % directions.size()];
            PairState<Dim> s;
            s.xi = firstComponents<Dim>({0.31, 0.17, 0.23});
            s.xj = sum<Dim>(s.xi, scaled<Dim>(-q * h, e.along));
            s.uj = firstComponents<Dim>({0.12, -0.35, 0.2});
            s.ui = sum<Dim>(s.uj, sum<Dim>(scaled<Dim>(-0.4 * approach, e.along), scaled<Dim>(0.25, e.across)));
            s.rhoI = 1003.2;
            s.rhoJ = 997.1;
            s.pI = 410;
            s.pJ = -35;
            s.cI = 20.4;
            s.cJ = 19.8;
            pairs.push_back(s);
        }
    return pairs;
}

template <int Dim>
struct PairRates {
    double density = 0;     // the density sum, without the leading rho_i (FluidPair::accumulate)
    double diffusion = 0;
    Vector<Dim> acceleration{};
};

// The papers' terms for neighbour j of particle i, grad_i W_ij = (r_ij / r) dW/dr.
template <class C>
struct Reference {
    static constexpr int Dim = C::dim;
    PhysicsParameters p;
    SchemeCoefficients k;

    Vector<Dim> gradW(const PairState<Dim>& s) const {
        const Vector<Dim> rij = s.rij();
        const double r = std::sqrt(dot<Dim>(rij, rij));
        return scaled<Dim>(C::Formula::dWdr(r, p.h, Dim) / r, rij);
    }
    // Seed Eq. 6, drho_i/dt = rho_i sum_j m_j/rho_j u_ij . grad_i W_ij, without the rho_i.
    double continuity(const PairState<Dim>& s) const { return p.mass / s.rhoJ * dot<Dim>(s.uij(), gradW(s)); }
    // Seed Eq. 7's pressure part, -m_j (P_i + P_j)/(rho_i rho_j) grad_i W_ij.
    Vector<Dim> pressure(const PairState<Dim>& s) const {
        return scaled<Dim>(-p.mass * (s.pI + s.pJ) / (s.rhoI * s.rhoJ), gradW(s));
    }
    // Seed Eq. 8-9: -m_j Pi_ij grad_i W_ij, Pi_ij = -tau mu_ij (c_i + c_j)/(rho_i + rho_j) for approaching pairs,
    // mu_ij = h u_ij . r_ij / (r^2 + eps h^2); 0 for receding ones.
    Vector<Dim> artificialViscosity(const PairState<Dim>& s) const {
        const Vector<Dim> rij = s.rij();
        const double ur = dot<Dim>(s.uij(), rij);
        if (ur >= 0) return Vector<Dim>{};
        const double mu = p.h * ur / (dot<Dim>(rij, rij) + k.epsilon * p.h * p.h);
        const double Pi = -k.tau * mu * (s.cI + s.cJ) / (s.rhoI + s.rhoJ);
        return scaled<Dim>(-p.mass * Pi, gradW(s));
    }
    // Lo & Shao 2002: m_j 4 nu (r_ij . grad_i W_ij) / ((rho_i + rho_j)(r^2 + eps h^2)) u_ij.
    Vector<Dim> laminarViscosity(const PairState<Dim>& s) const {
        const Vector<Dim> rij = s.rij();
        const double factor = p.mass * 4 * k.nu * dot<Dim>(rij, gradW(s)) /
                              ((s.rhoI + s.rhoJ) * (dot<Dim>(rij, rij) + k.epsilon * p.h * p.h));
        return scaled<Dim>(factor, s.uij());
    }
    // Molteni & Colagrossi 2009: delta h c0 psi_ij . grad_i W_ij m_j/rho_j with psi_ij = 2 (rho_j - rho_i - rho^H)
    // (x_j - x_i)/r^2, less the hydrostatic difference rho^H = rho_j - rho_i of a still fluid, linearised Tait:
    // rho0 g . (x_j - x_i)/c0^2 (Fourtakas et al. 2019).
    double deltaSPH(const PairState<Dim>& s) const {
        const double soundSpeed = std::sqrt(p.gamma * p.P0 / p.rho0);
        const Vector<Dim> rji = scaled<Dim>(-1, s.rij());
        Vector<Dim> g;
        for (int d = 0; d < Dim; ++d) g[d] = p.gravity[d];
        const double rhoH = p.rho0 * dot<Dim>(g, rji) / (soundSpeed * soundSpeed);
        const Vector<Dim> psi = scaled<Dim>(2 * (s.rhoJ - s.rhoI - rhoH) / dot<Dim>(rji, rji), rji);
        return k.delta * p.h * soundSpeed * dot<Dim>(psi, gradW(s)) * p.mass / s.rhoJ;
    }
};

// The pair state as Real holds it: the reference for a float pair is taken at the float's inputs, so that only
// its arithmetic differs.
template <class Real, int Dim>
PairState<Dim> roundedTo(PairState<Dim> s) {
    for (Vector<Dim>* v : {&s.xi, &s.xj, &s.ui, &s.uj})
        for (double& c : *v) c = double(Real(c));
    for (double* v : {&s.rhoI, &s.rhoJ, &s.pI, &s.pJ, &s.cI, &s.cJ}) *v = double(Real(*v));
    return s;
}

template <class Real, class Pair, int Dim>
PairRates<Dim> libraryRates(const Pair& pair, const PairState<Dim>& s) {
    auto particle = [](const Vector<Dim>& x, const Vector<Dim>& u, double rho, double p, double c) {
        typename Pair::Particle q;
        for (int d = 0; d < Dim; ++d) {
            q.x[d] = Real(x[d]);
            q.u[d] = Real(u[d]);
        }
        q.rho = Real(rho);
        q.p = Real(p);
        q.c = Real(c);
        return q;
    };
    const typename Pair::Particle i = particle(s.xi, s.ui, s.rhoI, s.pI, s.cI);
    const typename Pair::Particle j = particle(s.xj, s.uj, s.rhoJ, s.pJ, s.cJ);
    const Vec<Real, Dim> rij = i.x - j.x;   // as the rates loop forms it
    Real density = 0, diffusion = 0;
    Vec<Real, Dim> acceleration = Vec<Real, Dim>::zero();
    pair.accumulate(i, j, rij, dot(rij, rij), density, diffusion, acceleration);
    PairRates<Dim> rates;
    rates.density = density;
    rates.diffusion = diffusion;
    for (int d = 0; d < Dim; ++d) rates.acceleration[d] = acceleration[d];
    return rates;
}

// |got - want| within `relative` of |want| (a zero reference must come out exactly zero).
inline void expectClose(double got, double want, double relative, const std::string& what) {
    EXPECT_NEAR(got, want, relative * std::abs(want)) << what;
}
template <int Dim>
void expectClose(const Vector<Dim>& got, const Vector<Dim>& want, double relative, const std::string& what) {
    const double scale = std::sqrt(dot<Dim>(want, want));
    for (int d = 0; d < Dim; ++d) EXPECT_NEAR(got[d], want[d], relative * scale) << what << " component " << d;
}

// FluidPair with this viscosity and diffusion, in Real, against `expected(state)` for every chosen pair, each
// state first changed by `adjust` (which isolates a term).
template <class Real, class C, template <class, int> class Viscosity, template <class, int> class Diffusion,
          class Expected, class Adjust>
void checkChosenPairs(const PhysicsParameters& p, Expected expected, Adjust adjust, double relative) {
    constexpr int Dim = C::dim;
    const PairOf<Real, C, Viscosity, Diffusion> pair(p);
    int n = 0;
    for (PairState<Dim> s : chosenPairs<Dim>(p.h)) {
        adjust(s);
        s = roundedTo<Real, Dim>(s);
        const PairRates<Dim> want = expected(s), got = libraryRates<Real>(pair, s);
        const Vector<Dim> rij = s.rij();
        const std::string what = C::name() + ", pair " + std::to_string(n++) + " at q = " +
                                 std::to_string(std::sqrt(dot<Dim>(rij, rij)) / p.h) +
                                 (dot<Dim>(s.uij(), rij) < 0 ? ", approaching" : ", receding");
        expectClose(got.density, want.density, relative, what + ": density sum");
        expectClose(got.diffusion, want.diffusion, relative, what + ": diffusion");
        expectClose<Dim>(got.acceleration, want.acceleration, relative, what + ": acceleration");
    }
}

constexpr double doubleTolerance = 1e-12;
// Float's 6e-8 grows near the edge of the support, where (2 - q) is small: by about q/(2 - q), 66 at q = 1.97,
// and a few roundings add up (1.2e-5 seen).
constexpr double floatTolerance = 3e-5;
auto unchanged = [](auto&) {};
// P_i + P_j = 0 exactly: the acceleration is the viscous term alone.
auto opposingPressures = [](auto& s) { s.pJ = -s.pI; };

} // namespace

TEST(PairTerms, ContinuityAndPressureAreSeedEquations6And7) {
    forEachConfiguration([](auto configuration) {
        using C = decltype(configuration);
        const Reference<C> ref{pairParameters<C::dim>(nonDefault), nonDefault};
        checkChosenPairs<double, C, NoViscosity, NoDiffusion>(
            ref.p, [&](const auto& s) { return PairRates<C::dim>{ref.continuity(s), 0.0, ref.pressure(s)}; }, unchanged,
            doubleTolerance);
    });
}

TEST(PairTerms, ArtificialViscosityIsSeedEquations8And9) {
    forEachConfiguration([](auto configuration) {
        using C = decltype(configuration);
        const Reference<C> ref{pairParameters<C::dim>(nonDefault), nonDefault};
        checkChosenPairs<double, C, ArtificialViscosity, NoDiffusion>(
            ref.p, [&](const auto& s) { return PairRates<C::dim>{ref.continuity(s), 0.0, ref.artificialViscosity(s)}; },
            opposingPressures, doubleTolerance);
    });
}

TEST(PairTerms, LaminarViscosityIsLoAndShao) {
    forEachConfiguration([](auto configuration) {
        using C = decltype(configuration);
        const Reference<C> ref{pairParameters<C::dim>(nonDefault), nonDefault};
        checkChosenPairs<double, C, LaminarViscosity, NoDiffusion>(
            ref.p, [&](const auto& s) { return PairRates<C::dim>{ref.continuity(s), 0.0, ref.laminarViscosity(s)}; },
            opposingPressures, doubleTolerance);
    });
}

TEST(PairTerms, DeltaSPHIsMolteniColagrossiLessTheHydrostaticPart) {
    forEachConfiguration([](auto configuration) {
        using C = decltype(configuration);
        const Reference<C> ref{pairParameters<C::dim>(nonDefault), nonDefault};
        checkChosenPairs<double, C, NoViscosity, DeltaSPH>(
            ref.p, [&](const auto& s) { return PairRates<C::dim>{ref.continuity(s), ref.deltaSPH(s), ref.pressure(s)}; },
            unchanged, doubleTolerance);
    });
}

// Viscosity adds to the pressure term (it does not replace it), and diffusion goes beside the density sum.
TEST(PairTerms, AllTermsTogetherAreTheirSum) {
    forEachConfiguration([](auto configuration) {
        using C = decltype(configuration);
        const Reference<C> ref{pairParameters<C::dim>(nonDefault), nonDefault};
        checkChosenPairs<double, C, ArtificialViscosity, DeltaSPH>(
            ref.p,
            [&](const auto& s) {
                return PairRates<C::dim>{ref.continuity(s), ref.deltaSPH(s),
                                         sum<C::dim>(ref.pressure(s), ref.artificialViscosity(s))};
            },
            unchanged, doubleTolerance);
        checkChosenPairs<double, C, LaminarViscosity, DeltaSPH>(
            ref.p,
            [&](const auto& s) {
                return PairRates<C::dim>{ref.continuity(s), ref.deltaSPH(s),
                                         sum<C::dim>(ref.pressure(s), ref.laminarViscosity(s))};
            },
            unchanged, doubleTolerance);
    });
}

// With no sphSchemes coefficients (only the laminar nu, which is required), the seed's tau = epsilon = 0.01,
// delta 0.1 and the laminar epsilon 0.01.
TEST(PairTerms, DefaultCoefficientsAreTheSeedsAndTheHeaders) {
    forEachConfiguration([](auto configuration) {
        using C = decltype(configuration);
        PhysicsParameters p = pairParameters<C::dim>();
        p.viscosityCoeffs.numbers["nu"] = defaults.nu;
        const Reference<C> ref{p, defaults};
        checkChosenPairs<double, C, ArtificialViscosity, DeltaSPH>(
            p,
            [&](const auto& s) {
                return PairRates<C::dim>{ref.continuity(s), ref.deltaSPH(s),
                                         sum<C::dim>(ref.pressure(s), ref.artificialViscosity(s))};
            },
            unchanged, doubleTolerance);
        checkChosenPairs<double, C, LaminarViscosity, NoDiffusion>(
            p, [&](const auto& s) { return PairRates<C::dim>{ref.continuity(s), 0.0, ref.laminarViscosity(s)}; },
            opposingPressures, doubleTolerance);
    });
}

// The float pair against the double reference at the same (float) inputs, within floatTolerance.
TEST(PairTerms, FloatPairMatchesTheDoubleReference) {
    forEachConfiguration([](auto configuration) {
        using C = decltype(configuration);
        const Reference<C> ref{pairParameters<C::dim>(nonDefault), nonDefault};
        checkChosenPairs<float, C, ArtificialViscosity, DeltaSPH>(
            ref.p,
            [&](const auto& s) {
                return PairRates<C::dim>{ref.continuity(s), ref.deltaSPH(s),
                                         sum<C::dim>(ref.pressure(s), ref.artificialViscosity(s))};
            },
            unchanged, floatTolerance);
        checkChosenPairs<float, C, LaminarViscosity, NoDiffusion>(
            ref.p, [&](const auto& s) { return PairRates<C::dim>{ref.continuity(s), 0.0, ref.laminarViscosity(s)}; },
            opposingPressures, floatTolerance);
    });
}
