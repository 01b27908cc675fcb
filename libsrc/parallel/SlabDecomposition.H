// Domain decomposition into slabs along x, as decomposePar / reconstructPar do for meshes:
//   sphDecompose    splits a time directory of a case into processor<N>/<time>/ (the fluid each slab
//                   owns, and every wall and body particle: they are few and every rank needs those near it)
//                   and writes processor<N>/constant/decomposition (the slab edges);
//   sphSolve -parallel  runs one MPI rank a slab (parallel/SlabPartition.H);
//   sphReconstruct  joins processor*/<time>/ into <time>/ again.
// Slab k owns the fluid with cut[k-1] <= x < cut[k] (the first and last slabs reach past the domain).
// The cuts come from system/decomposeParDict: `numberOfSubdomains N; method slabs;` puts them where the
// slabs hold equal numbers of fluid particles, or `cuts (x1 .. x{N-1});` places them by hand. Each
// inner slab must be at least haloWidth wide, so that ghosts and migrants come only from the next slab.
#pragma once
#include <string>
#include <vector>
#include "caseio/CaseState.H"
#include "caseio/TimeDirectories.H"
#include "solver/Parameters.H"

namespace sph {

struct SlabDecomposition {
    std::vector<double> cuts;   // numberOfSubdomains - 1 increasing x positions
    int subdomains() const { return static_cast<int>(cuts.size()) + 1; }
    int owner(double x) const;
    // The x range slab k owns ([-inf, cut0), ..., [cut{N-2}, +inf)).
    double lower(int k) const;
    double upper(int k) const;
};

// Ghosts a rank needs from each side: the reach of one RK2 step's two rate evaluations (2 x 2h) and a
// step's drift (below maxCFL h <= h).
double haloWidth(const PhysicsParameters& p);

// system/decomposeParDict against the particles it splits (equal fluid counts, or the given cuts);
// too narrow a slab is an error naming the dictionary.
SlabDecomposition decompositionFor(const std::string& caseDir, const CaseState& state, const PhysicsParameters& p);

std::string processorDir(const std::string& caseDir, int k);
// processor<k>/constant/decomposition: which slab this is and where every cut lies.
void writeDecomposition(const std::string& caseDir, int k, const SlabDecomposition& d);
SlabDecomposition readDecomposition(const std::string& caseDir, int k);

// A decomposed run's ghost (another rank's particle) carries the id -(id + 1); globalId undoes that.
inline int ghostId(int id) { return -(id + 1); }
inline int globalId(int id) { return id < 0 ? -(id + 1) : id; }
// The fluid indices `index` of s sorted by global id.
std::vector<std::size_t> inIdOrder(const CaseState& s, const std::vector<std::size_t>& index);
std::vector<std::size_t> inIdOrder(const CaseState& s);   // every fluid particle

// The part of a state slab k owns: its fluid (in id order) and all the solids and bodies.
CaseState ownedPart(const CaseState& whole, const SlabDecomposition& d, int k);
// The parts joined again, fluid in id order; the solids are taken from the first part.
CaseState joined(const std::vector<CaseState>& parts);

// sphDecompose: writes processor<k>/<time>/ for every slab. Existing processor folders are an error
// unless `force` (then they are replaced, after the new ones are complete).
void decomposeCase(const std::string& caseDir, const TimeDirectory& time, bool force, std::ostream& log);
// sphReconstruct: the times of processor0 that -time / -latestTime select (all when neither), which every
// processor folder must hold, joined into <case>/<time>/, written atomically.
void reconstructCase(const std::string& caseDir, const std::string& timeOption, bool latestTime, std::ostream& log);
// How many processor<k> folders the case has (0, 1, ... contiguous).
int processorCount(const std::string& caseDir);

} // namespace sph
