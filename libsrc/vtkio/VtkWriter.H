// VTK XML output of particle snapshots (.vtp) and of their time series (.pvd), in the form ParaView
// opens directly, plus the matching reader for tests and post-processing. VTK stays inside
// VtkWriter.C so that code using this header needs no VTK include paths.
#pragma once
#include "caseio/ParticleSnapshot.H"

#include <string>
#include <utility>
#include <vector>

namespace sph {

// Writes s as VTK XML PolyData: one vertex cell per particle (so ParaView draws the points), double
// positions, point arrays "velocity" (3 components), "density", "pressure", "kind" (Int32), "id"
// (Int32) and one array per extraScalars entry, and the snapshot time as field data "TimeValue".
// Inline binary with zlib compression (vtkio/InlineBinary.H: each array's blocks compressed on up to `threads`
// threads, 0: one a core), never appended mode: ParaView 5.11 on Debian 12 reads appended-mode files as empty
// datasets. Written to path + ".tmp" and renamed onto path, so a crash never leaves a half-written file. Throws
// FatalError naming path on inconsistent sizes or failure.
void writeVtp(const std::string& path, const ParticleSnapshot& s, int threads = 0);

// About the bytes writeVtp takes for this many particles of a moving flow (no extra scalars): the arrays whose
// values vary (the dimension's components of position and velocity, density, pressure, id) in base64, as zlib
// gains little on them and nearly all of the rest (zero components, kinds, the cells). A state at rest
// compresses far better (sphMakeCase's 0/: a quarter of a later write), so it is no measure of the run's writes.
double vtpBytesEstimate(double particles, int dimension);

// One dataset of a ParaView collection: a time, the file (relative to the .pvd's folder, as ParaView
// resolves it) and its part (a decomposed run's rank; ParaView joins the parts of one time).
struct PvdEntry {
    double time;
    std::string file;
    int part = 0;
};

// Writes a ParaView collection file listing the entries. Atomic like writeVtp.
void writePvd(const std::string& path, const std::vector<PvdEntry>& series);

// Reads a .vtp written by writeVtp. Point arrays other than the standard ones become extraScalars
// (single-component arrays only, since extraScalars holds scalars); dimension is 3 if any z != 0,
// else 2; time comes from "TimeValue" if present. Throws FatalError naming path if the file is
// missing or unreadable, has no points, or lacks a standard array.
ParticleSnapshot readVtp(const std::string& path);

} // namespace sph
