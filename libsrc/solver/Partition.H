// Where a run's particles live: the whole case in one process (SerialPartition), or one slab of a
// decomposed case per MPI rank (parallel/SlabPartition.H). The time loop (solver/Run.C) is written
// once against this interface; the serial one costs nothing per step.
#pragma once
#include <cstddef>
#include <functional>
#include <ostream>
#include <string>
#include "caseio/CaseState.H"
#include "caseio/TimeDirectories.H"
#include "solver/Engine.H"
#include "solver/Parameters.H"

namespace sph {

class Partition {
public:
    virtual ~Partition() = default;
    // The rank that prints the log (every rank prints its own errors).
    virtual bool master() const { return true; }
    // This process's index among those on its host (a decomposed run takes device localRank % devices).
    virtual int localRank() const { return 0; }
    // Whether this rank's .vtp files show the walls and bodies (every rank holds them; one shows them).
    virtual bool showsSolids() const { return true; }
    // Where this rank's time directories are: the case, or its processor<N> folder.
    virtual std::string timeRoot(const std::string& caseDir) const { return caseDir; }
    // Reads what the partition needs of the case (a decomposed run: processor<rank>/constant/decomposition).
    virtual void configure(const std::string& caseDir, const PhysicsParameters& p) { (void)caseDir, (void)p; }
    // Runs the set-up; in a decomposed run every rank learns whether any failed, so none waits for a
    // rank that stopped (each prints its own message).
    virtual void agreeOnSetup(const std::function<void()>& setup) const { setup(); }
    // Loads this rank's particles into the engine (a decomposed run adds the ghosts).
    virtual void load(Engine& engine, const CaseState& owned) { engine.upload(owned); }
    // After each step: a decomposed run migrates particles that crossed a slab edge and refreshes the ghosts.
    virtual void exchange(Engine&) {}
    // This rank's own particles (ghosts left out).
    virtual void owned(const Engine& engine, CaseState& state) const { engine.download(state); }
    // Flags (guard code, stop signal, progress due) combined over the ranks by maximum.
    virtual void agree(int* flags, int count) const { (void)flags, (void)count; }
    // Particles of the whole run.
    virtual std::size_t total(std::size_t local) const { return local; }
    // Lines for the start banner and the end of the run (a decomposed run: the load per rank).
    virtual void describe(std::ostream&) const {}
    virtual void summary(std::ostream&, double stepSeconds) const { (void)stepSeconds; }
    // After a time directory is written: the .pvd series (a decomposed run: each processor folder's, and
    // the master's over every rank's parts). Returns the series the user opens.
    virtual std::string written(const std::string& caseDir) const { return writeSeries(caseDir); }
};

} // namespace sph
