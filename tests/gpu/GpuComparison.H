// CPU against GPU on the same input, per field, after N steps: what the GPU tests share (testGpu.C,
// testGpuSchemes.C). The tests skip themselves (REQUIRE_GPU, GTEST_SKIP) where no CUDA device is present.
#pragma once
#include <functional>
#include <string>
#include "setup/MakeCase.H"
#include "solver/Engine.H"

namespace sphtest {

// Largest difference per field, relative to the field's largest magnitude (positions: to the domain size).
struct FieldError {
    double position = 0, velocity = 0, density = 0;
};

// The bounds of a comparison. Double: the backends differ only by rounding (fused multiply-adds on the device),
// far below 1e-10 (NOTES: about 1e-17 in position, 1e-14 in velocity). Float: the two backends round
// differently (also the device's approximate division and square root), and the differences grow with the
// steps; bounded at 200 steps by 1e-5 of the domain in position, 1e-2 of the largest speed in velocity and
// 1e-5 in density.
constexpr FieldError doubleBound{1e-10, 1e-10, 1e-10};
constexpr FieldError floatBound{1e-5, 1e-2, 1e-5};
inline FieldError boundFor(int precisionBytes) { return precisionBytes == 4 ? floatBound : doubleBound; }

FieldError compare(const sph::CaseState& a, const sph::CaseState& b, const sph::PhysicsParameters& p);

// A tutorial's particles at spacing dp, with its schemes (made in a scratch case folder, removed after).
sph::MadeCase tutorialCase(const std::string& tutorial, double dp);

// The CPU engine and the CUDA engine from made's state, `steps` steps each at the same dt, compared (also their
// time and body heights, as GoogleTest expectations). decomposed: the engine calls a decomposed run makes
// (parallel/SlabPartition.C) without MPI: the fluid beyond mid-tank marked as ghosts (ids -(id + 1): left out of
// the maxima and the guards) and the fluid replaced after every step by what was downloaded (replaceFluid).
// onDevice: the device engine's own choices (rows of cells, each pair once; the CPU keeps the case's).
FieldError cpuAgainstGpu(sph::MadeCase made, int precisionBytes, int steps, bool decomposed = false,
                         const std::function<void(sph::PhysicsParameters&)>& onDevice = {});

// Each field against its bound (failures name `what`), and one line with the differences for the log.
void expectWithin(const FieldError& e, const FieldError& bound, const std::string& what);

} // namespace sphtest

#define REQUIRE_GPU() \
    if (sph::cudaDeviceCount() == 0) GTEST_SKIP() << "no CUDA device"
