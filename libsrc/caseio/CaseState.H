// The exact state of a run at one time, on the host, in double precision (a float run's values are held
// exactly). Written to and read from each time directory; enough to restart bit for bit.
#pragma once
#include <cstdint>
#include <vector>

namespace sph {

struct CaseState {
    int dimension = 2;
    int precisionBytes = 8;   // precision of the run that wrote it (4 float, 8 double)
    double time = 0;
    double previousDeltaT = 0;
    std::int64_t step = 0;

    // Fluid particles, one array per component (structure of arrays).
    std::vector<double> position[3], velocity[3];
    std::vector<double> density;
    std::vector<int> fluidId;

    // Solid (boundary) particles: reference positions and unit normals into the fluid; solidBody = -1
    // for fixed walls, b >= 0 for particles of moving body b (displaced rigidly by bodyHeight).
    std::vector<double> solidPosition[3], solidNormal[3];
    std::vector<int> solidBody;
    std::vector<int> solidId;
    // How far each solid particle lies behind the surface it stands for, along its normal (0 on the surface: a
    // repulsive wall's one layer); a boundary kind with ghost nodes (boundaries/MdbcWall.H) mirrors the particle
    // through the surface there, to x + 2 depth n. Empty in a state made by hand: no particle has depth.
    std::vector<double> solidDepth;

    // Per moving body: its current height Y (see BodyMotion).
    std::vector<double> bodyHeight;

    std::size_t fluidCount() const { return density.size(); }
    std::size_t solidCount() const { return solidBody.size(); }
};

// Keeps the fluid particles at `keep`, in that order (everything else of s unchanged).
void keepFluid(CaseState& s, const std::vector<std::size_t>& keep);
// Appends the fluid particles of `from` to those of `to`.
void appendFluid(CaseState& to, const CaseState& from);

} // namespace sph
