// Kernels, equation of state and pair terms: normalisation, gradients, symmetry.
#include <gtest/gtest.h>
#include <cmath>
#include "eos/Tait.H"
#include "boundaries/RepulsiveWall.H"
#include "diffusion/Diffusions.H"
#include "interactions/FluidPair.H"
#include "kernels/Kernels.H"
#include "solver/Parameters.H"
#include "viscosity/Viscosities.H"

using namespace sph;

namespace {

// A 2D water case for the pair terms: h, c0 and g as given, mass 0.1.
PhysicsParameters pairParameters(double h, double c0, double g) {
    PhysicsParameters p;
    p.h = h;
    p.mass = 0.1;
    p.P0 = p.rho0 * c0 * c0 / p.gamma;
    p.gravity[1] = -g;
    return p;
}

// Sum of W dV over a fine lattice around the origin: the kernel's integral.
template <class K, int Dim>
double latticeIntegral(const K& k, double h, double spacing) {
    const int n = static_cast<int>(std::ceil(2 * h / spacing)) + 1;
    double sum = 0;
    for (int i = -n; i <= n; ++i)
        for (int j = -n; j <= n; ++j)
            for (int l = (Dim == 3 ? -n : 0); l <= (Dim == 3 ? n : 0); ++l) {
                const double r = spacing * std::sqrt(double(i * i + j * j + l * l));
                sum += k.value(r) * std::pow(spacing, Dim);
            }
    return sum;
}

template <class K, int Dim>
void checkKernel(double h) {
    const K k(h);
    EXPECT_NEAR((latticeIntegral<K, Dim>(k, h, h / 20)), 1.0, 2e-3) << K::name << " " << Dim << "D";
    EXPECT_NEAR(k.value(2 * h), 0.0, 1e-12 * k.value(0));
    EXPECT_EQ(k.gradFactor(std::pow(2 * h * 1.0001, 2)), 0.0);
    EXPECT_TRUE(std::isfinite(k.gradFactor(0.0))) << K::name;   // coincident particles
    EXPECT_NEAR(k.gradFactor(0.0), k.gradFactor(1e-8 * h * h), 1e-3 * std::abs(k.gradFactor(0.0))) << K::name;
    // gradFactor is (dW/dr)/r: compare with a central difference of the value.
    for (double q : {0.3, 0.9, 1.1, 1.7}) {
        const double r = q * h, e = 1e-6 * h;
        const double dWdr = (k.value(r + e) - k.value(r - e)) / (2 * e);
        EXPECT_NEAR(k.gradFactor(r * r) * r, dWdr, 1e-6 * std::abs(dWdr) + 1e-9) << K::name << " q=" << q;
    }
    // Zero-sum gradient over a symmetric lattice of neighbours.
    double sum[3] = {0, 0, 0};
    const double dp = h / 1.3;
    for (int i = -3; i <= 3; ++i)
        for (int j = -3; j <= 3; ++j)
            for (int l = (Dim == 3 ? -3 : 0); l <= (Dim == 3 ? 3 : 0); ++l) {
                const double x[3] = {i * dp, j * dp, l * dp};
                const double r = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
                for (int d = 0; d < 3; ++d) sum[d] += x[d] * k.gradFactor(r * r);
            }
    for (double s : sum) EXPECT_NEAR(s, 0.0, 1e-9 / std::pow(h, Dim + 1));
}

} // namespace

TEST(Kernel, CubicSpline2D) { checkKernel<CubicSpline<double, 2>, 2>(0.013); }
TEST(Kernel, CubicSpline3D) { checkKernel<CubicSpline<double, 3>, 3>(0.04); }
TEST(Kernel, WendlandC2_2D) { checkKernel<WendlandC2<double, 2>, 2>(0.013); }
TEST(Kernel, WendlandC2_3D) { checkKernel<WendlandC2<double, 3>, 3>(0.04); }

TEST(Kernel, CubicSplineMatchesSeedEquation3) {
    // Seed Eq. 3 with beta = 0.7 pi h^2 in 2D.
    const double h = 0.02, beta = 0.7 * M_PI * h * h;
    const CubicSpline<double, 2> k(h);
    EXPECT_NEAR(k.value(0.5 * h), (1 - 1.5 * 0.25 + 0.75 * 0.125) / beta, 1e-9);
    EXPECT_NEAR(k.value(1.5 * h), 0.25 * 0.125 / beta, 1e-9);
}

TEST(EquationOfState, TaitPressureAndSoundSpeed) {
    const double rho0 = 1000, c0 = 20, gamma = 7, P0 = rho0 * c0 * c0 / gamma, chi = 50;
    const Tait<double> eos(rho0, P0, gamma, chi);
    EXPECT_DOUBLE_EQ(eos.pressure(rho0), chi);
    EXPECT_NEAR(eos.pressure(1.01 * rho0), P0 * (std::pow(1.01, 7) - 1) + chi, 1e-9);
    EXPECT_NEAR(eos.soundSpeed(rho0), c0, 1e-12);  // seed Eq. 11
    // c^2 = dP/drho at any density.
    const double rho = 1020, e = 1e-4;
    const double dPdrho = (eos.pressure(rho + e) - eos.pressure(rho - e)) / (2 * e);
    EXPECT_NEAR(eos.soundSpeed(rho) * eos.soundSpeed(rho), dPdrho, 1e-6 * dPdrho);
    EXPECT_NEAR(eos.density(eos.pressure(1013.0)), 1013.0, 1e-9);
    // Float evaluation agrees with double to float precision.
    const Tait<float> eosF(rho0, P0, gamma, chi);
    EXPECT_NEAR(eosF.pressure(1010.f), eos.pressure(1010.0), 1e-5 * eos.pressure(1010.0));
}

TEST(FluidPair, MomentumExchangeIsAntisymmetric) {
    using Pair = FluidPair<double, 2, Scheme<CubicSpline<double, 2>, ArtificialViscosity<double, 2>, DeltaSPH<double, 2>,
                                             RepulsiveWall<double, 2>>>;
    PhysicsParameters p = pairParameters(0.013, 20, 9.81);
    p.viscosityCoeffs.numbers["tau"] = 0.05;
    const Pair pair(p);
    Pair::Particle a{{{0.1, 0.2}}, {{0.3, -0.1}}, 1003, 420, 20.3};
    Pair::Particle b{{{0.111, 0.207}}, {{-0.2, 0.05}}, 998, -30, 19.9};
    Vec<double, 2> rab = a.x - b.x, rba = b.x - a.x;
    double dA = 0, dB = 0, diffA = 0, diffB = 0;
    Vec<double, 2> accA = Vec<double, 2>::zero(), accB = Vec<double, 2>::zero();
    pair.accumulate(a, b, rab, dot(rab, rab), dA, diffA, accA);
    pair.accumulate(b, a, rba, dot(rba, rba), dB, diffB, accB);
    // Equal masses: the accelerations are exactly opposite.
    EXPECT_EQ(accA[0], -accB[0]);
    EXPECT_EQ(accA[1], -accB[1]);
    EXPECT_NE(accA[0], 0.0);
    // Approaching particles (u_ab . r_ab < 0) compress: density rises on both.
    EXPECT_GT(dA, 0.0);
    EXPECT_GT(dB, 0.0);
    // Diffusion moves density from the denser particle a to b.
    EXPECT_LT(diffA, 0.0);
    EXPECT_GT(diffB, 0.0);
}

TEST(FluidPair, DensityDiffusionLeavesHydrostaticDensityAlone) {
    // Two particles one above the other with the hydrostatic density difference rho0 g dz / c0^2:
    // the corrected delta-SPH term vanishes (Fourtakas et al. 2019), the uncorrected one would not.
    using Pair = FluidPair<double, 2, Scheme<CubicSpline<double, 2>, NoViscosity<double, 2>, DeltaSPH<double, 2>,
                                             RepulsiveWall<double, 2>>>;
    const double c0 = 20, g = 9.81, dz = 0.01;
    const Pair pair(pairParameters(0.013, c0, g));
    Pair::Particle upper{{{0.0, dz}}, {{0, 0}}, 1000, 0, c0};
    Pair::Particle lower{{{0.0, 0.0}}, {{0, 0}}, 1000 + 1000 * g * dz / (c0 * c0), 0, c0};
    Vec<double, 2> r = upper.x - lower.x;
    double d = 0, diffusion = 0;
    Vec<double, 2> acc = Vec<double, 2>::zero();
    pair.accumulate(upper, lower, r, dot(r, r), d, diffusion, acc);
    EXPECT_NEAR(diffusion, 0.0, 1e-9);
    Pair::Particle denser = lower;
    denser.rho += 1;
    pair.accumulate(upper, denser, r, dot(r, r), d, diffusion, acc);
    EXPECT_GT(diffusion, 1e-3);
}

TEST(FluidPair, LaminarViscosityOpposesRelativeMotionAndConservesMomentum) {
    using Pair = FluidPair<double, 2, Scheme<WendlandC2<double, 2>, LaminarViscosity<double, 2>, NoDiffusion<double, 2>,
                                             RepulsiveWall<double, 2>>>;
    PhysicsParameters p = pairParameters(0.013, 20, 0);
    p.viscosityCoeffs.numbers["nu"] = 1e-3;
    const Pair pair(p);
    // Equal pressure: only viscosity acts. a moves right relative to b, side by side.
    Pair::Particle a{{{0.0, 0.01}}, {{0.2, 0}}, 1000, 0, 20};
    Pair::Particle b{{{0.0, 0.0}}, {{-0.1, 0}}, 1000, 0, 20};
    Vec<double, 2> rab = a.x - b.x, rba = b.x - a.x;
    double d = 0, diffusion = 0;
    Vec<double, 2> accA = Vec<double, 2>::zero(), accB = Vec<double, 2>::zero();
    pair.accumulate(a, b, rab, dot(rab, rab), d, diffusion, accA);
    pair.accumulate(b, a, rba, dot(rba, rba), d, diffusion, accB);
    EXPECT_LT(accA[0], 0.0);   // a is slowed
    EXPECT_GT(accB[0], 0.0);   // b is dragged along
    EXPECT_EQ(accA[0], -accB[0]);
    EXPECT_NEAR(accA[1], 0.0, 1e-15);
    // Proportional to nu.
    p.viscosityCoeffs.numbers["nu"] = 2e-3;
    const Pair twice(p);
    Vec<double, 2> acc2 = Vec<double, 2>::zero();
    twice.accumulate(a, b, rab, dot(rab, rab), d, diffusion, acc2);
    EXPECT_NEAR(acc2[0], 2 * accA[0], 1e-12 * std::abs(accA[0]));
}

// strength hydrostatic: the walls' A is coefficient g d / h whatever c0; soundSpeed: coefficient c0^2 / h,
// four times stiffer at twice c0 (what lifted the still water at c0 = 40, NOTES.md).
TEST(Boundary, HydrostaticWallStrengthDoesNotDependOnSoundSpeed) {
    sph::PhysicsParameters p;
    p.h = 0.013;
    p.gravity[1] = -9.81;
    p.stillWaterDepth = 0.21;
    p.boundaryCoeffs.numbers["coefficient"] = 1;
    auto strengthAt = [&](double c0, const std::string& scale) {
        p.P0 = p.rho0 * c0 * c0 / p.gamma;
        p.boundaryCoeffs.words["strength"] = scale;
        return RepulsiveWall<double, 2>::strengthOf(p);
    };
    EXPECT_DOUBLE_EQ(strengthAt(20, "hydrostatic"), strengthAt(40, "hydrostatic"));
    EXPECT_NEAR(strengthAt(20, "hydrostatic"), 9.81 * 0.21 / 0.013, 1e-9);
    EXPECT_NEAR(strengthAt(40, "soundSpeed") / strengthAt(20, "soundSpeed"), 4.0, 1e-12);
}
