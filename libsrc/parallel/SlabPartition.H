// sphSolve -parallel: one MPI rank a slab of a decomposed case (parallel/SlabDecomposition.H).
//
// Each rank holds its own fluid, every wall and body particle, and ghosts: copies of the neighbouring
// slabs' fluid within haloWidth (4h + h) of its edges, with ids -(id + 1). One exchange a step is enough:
// an owned particle's step needs the midpoint states of its neighbours within 2h, and those need their
// own neighbours within 2h at the start, so a 4h halo holds every ghost that matters with a complete
// neighbourhood (the outer ghosts' rates are incomplete: they are left out of the CFL maxima and the
// guards, and dropped after the step). The two CFL maxima are combined over the ranks before dt is
// chosen, so every rank takes the same step. After the step, owned particles that crossed a cut move
// to the next slab's rank, and the ghosts are sent again. Walls and bodies are on every rank, so a body
// that spans slabs needs nothing more; every rank integrates its motion the same way.
//
// Before each upload the rank's fluid is put in id order, and the engine's sort by cell is stable: the
// neighbours of a particle are summed in the same order whatever the number of ranks, so 1, 2 and 4
// ranks give the same results bit for bit (the serial sphSolve keeps the previous step's order inside a
// cell, so it differs from them by round-off; NOTES.md has the measured bound).
//
// Device buffers are staged through the host (download, exchange, upload once a step).
#pragma once
#include <memory>
#include <string>
#include "solver/Partition.H"

namespace sph {

// The partition for this MPI rank (MPI must be initialised: MpiSession).
std::unique_ptr<Partition> makeSlabPartition();

// runGuarded (core/FatalError.H) inside MPI_Init/MPI_Finalize. An error every rank agreed on ends all
// of them normally; an error on one rank alone aborts the others (MPI_Abort), so none waits for ever.
// Without MPI support in the build: the error, exit code 1.
int runGuardedOverMpi(int (*body)(int, char**), int argc, char** argv);

} // namespace sph
