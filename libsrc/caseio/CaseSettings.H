// Reading a case's dictionaries: system/controlDict, system/sphSchemes, constant/fluidProperties and the
// generated constant/particleProperties. Every keyword is checked against the valid list.
#pragma once
#include <string>
#include <vector>
#include "boundaries/WallLayout.H"
#include "caseio/CaseState.H"
#include "caseio/ParticleSnapshot.H"
#include "caseio/TimeDirectories.H"
#include "solver/Parameters.H"

namespace sph {

class Dictionary;

struct ControlSettings {
    std::string startFrom = "latestTime";  // startTime | latestTime
    double startTime = 0;
    double endTime = 0;
    double writeInterval = 0;
    TimeStepControl timeStep;
    int precisionBytes = 8;                // precision float | double
    std::string backend = "auto";          // auto | cpu | cuda
    double densityBand = 0.5;              // guards { densityBand; }: rho within rho0 (1 +- band)
    bool runTimeModifiable = true;         // controlDict is read again at each write time
};

// The `functions` sub-dictionary is the function objects' (functionObjects/FunctionObjectList.H checks it).
ControlSettings readControlDict(const std::string& caseDir);

// runTimeModifiable (OpenFOAM's): controlDict read again during a run. endTime, writeInterval, maxCFL and
// maxDeltaT take the file's values now; the rest stays as the run started. Returns what to log: each change
// ("endTime 10 -> 0.5"), or why the file was not taken (a bad edit: the run keeps the values it had).
std::vector<std::string> rereadControlDict(const std::string& caseDir, ControlSettings& control);

// The time directory a run starts from: timeOption (sphSolve -time) or latestTime (-latestTime) when given,
// else controlDict's startFrom. Under root (a decomposed run's processor<k>/), messages naming caseDir's controlDict.
TimeDirectory startDirectory(const std::string& caseDir, const std::string& root, const ControlSettings& control,
                             const std::string& timeOption, bool latestTime);

// Fluid properties and schemes (the parts of PhysicsParameters the user sets in constant/ and system/).
void readFluidProperties(const std::string& caseDir, PhysicsParameters& p);
void readSchemes(const std::string& caseDir, PhysicsParameters& p);
// The layers of boundary particles the boundary kind `boundary` needs (boundaries/Boundaries.H), for p's spacings.
WallLayout wallLayoutOf(const std::string& boundary, const PhysicsParameters& p);
// Geometry written by sphMakeCase.
void readParticleProperties(const std::string& caseDir, PhysicsParameters& p);
void writeParticleProperties(const std::string& caseDir, const PhysicsParameters& p, const CaseState& s);

// All of the above, for a solver or a post-processing utility. A case whose walls were made for another boundary
// kind's layers than system/sphSchemes asks for is refused (an error naming sphSchemes' `boundary`).
PhysicsParameters readPhysics(const std::string& caseDir);

// <case>/<time>/particles.bin of a case whose constant/particleProperties are p; a state of another
// dimension or other bodies is an error naming the file.
CaseState readTimeState(const std::string& caseDir, const std::string& timeName, const PhysicsParameters& p);

// The particles as an output file shows them: pressure from the equation of state, solids at their
// current position (bodies displaced), solid velocity from the body motion. withSolids false: the fluid
// only (a decomposed run's processor<k>/ for k > 0, so ParaView does not show the walls once a part).
ParticleSnapshot makeSnapshot(const CaseState& s, const PhysicsParameters& p, bool withSolids = true);

// Writes <root>/<time of s>/ atomically: the state file and its .vtp (withSolids as for makeSnapshot), the .vtp's
// blocks compressed on up to `threads` threads (0: one a core).
void writeParticleTime(const std::string& root, const CaseState& s, const PhysicsParameters& p, bool withSolids = true,
                       int threads = 0);

// A list of exactly `dimension` numbers, padded to 3 with zeros.
void readPoint(const Dictionary& dict, const std::string& key, int dimension, double out[3]);

} // namespace sph
