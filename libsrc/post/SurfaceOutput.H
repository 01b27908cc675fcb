// sphSurface's results, per time directory <case>/postProcessing/sphSurface/<time>/:
//   surface.csv    header "x,y,nx,ny,lambda" (3D: "x,y,z,nx,ny,nz,lambda"), one line per free-surface
//                  particle, sorted by x (then y, z) so the profile reads in order
//   surface.vtp    every particle of the time (fluid, walls, bodies) with the extra point scalars
//                  freeSurface (1/0) and lambda (-1 for boundary particles, which are not classified)
//   elevation.csv  2D only, header "x,height": per bin [k w, (k+1) w) along x, w = elevationBinWidth dp,
//                  the bin centre and the height y of the highest free-surface particle in it (empty
//                  bins are left out); y is vertical, as in every 2D case. Bins start at x = 0, so a
//                  lattice made from x = 0 (particles at (i + 1/2) dp) has one column in the middle of
//                  each bin, never on an edge
// and <case>/postProcessing/sphSurface/sphSurface.pvd over the times that have a surface.vtp.
// Heights are those of the particle centres: no offset is applied here.
#pragma once
#include <string>
#include <vector>
#include "caseio/TimeDirectories.H"
#include "post/FreeSurface.H"

namespace sph {

std::string surfaceOutputDir(const std::string& caseDir);  // <case>/postProcessing/sphSurface

struct SurfacePoint {
    double x[3] = {0, 0, 0};
    double normal[3] = {0, 0, 0};
    double lambda = 0;
};

struct ElevationPoint {
    double x = 0, height = 0;
};

struct SurfaceTimeSummary {
    std::size_t fluidParticles = 0, surfaceParticles = 0, elevationBins = 0;
};

// Reads <case>/<time>/particles.bin, detects the free surface and writes that time's three files
// (the folder is replaced atomically).
SurfaceTimeSummary writeSurfaceTime(const std::string& caseDir, const TimeDirectory& time,
                                    const PhysicsParameters& p, const FreeSurfaceSettings& settings);

// Rewrites sphSurface.pvd; returns its path.
std::string writeSurfaceSeries(const std::string& caseDir);

// The surface particles of a detection, sorted as surface.csv lists them.
std::vector<SurfacePoint> surfacePoints(const ParticleSnapshot& s, const FreeSurface& f);

// Highest surface particle per bin [xMin + k w, xMin + (k+1) w), in increasing x.
std::vector<ElevationPoint> elevationProfile(const std::vector<SurfacePoint>& points, double xMin, double binWidth);

// Readers for the utilities that use sphSurface's results; a missing file, a wrong header or a bad
// number is an error naming the file and line.
std::vector<SurfacePoint> readSurfaceCsv(const std::string& path, int dimension);
std::vector<ElevationPoint> readElevationCsv(const std::string& path);

} // namespace sph
