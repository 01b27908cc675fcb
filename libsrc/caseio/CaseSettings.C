#include "caseio/CaseSettings.H"
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include "backends/Combinators.H"
#include "boundaries/Boundaries.H"
#include "caseio/StateFile.H"
#include "caseio/TimeDirectories.H"
#include "core/BackgroundTask.H"
#include "core/FatalError.H"
#include "dictionary/Dictionary.H"
#include "diffusion/Diffusions.H"
#include "eos/Tait.H"
#include "integrators/Integrators.H"
#include "kernels/Kernels.H"
#include "viscosity/Viscosities.H"
#include "vtkio/VtkWriter.H"

namespace sph {

void readPoint(const Dictionary& dict, const std::string& key, int dimension, double out[3]) {
    const std::vector<double> v = dict.vector(key, dimension);
    for (int d = 0; d < 3; ++d) out[d] = d < dimension ? v[d] : 0.0;
}

ControlSettings readControlDict(const std::string& caseDir) {
    const Dictionary dict = Dictionary::readFile(caseDir + "/system/controlDict");
    dict.checkKeys({"application", "startFrom", "startTime", "stopAt", "endTime", "writeControl", "writeInterval",
                    "maxCFL", "maxDeltaT", "precision", "backend", "guards", "functions", "runTimeModifiable"});
    ControlSettings c;
    if (dict.found("application")) dict.word("application");   // one word, as OpenFOAM's (not used: the solver is sphSolve)
    c.startFrom = dict.word("startFrom", {"startTime", "latestTime"}, "latestTime");
    c.startTime = dict.scalar("startTime", 0.0);
    if (dict.found("stopAt")) dict.word("stopAt", {"endTime"});
    if (dict.found("writeControl")) dict.word("writeControl", {"adjustableRunTime"});
    c.endTime = dict.scalar("endTime");
    if (c.endTime < 0) dict.fail("endTime", "must not be negative");
    c.writeInterval = dict.positiveScalar("writeInterval");
    c.timeStep.maxCFL = dict.found("maxCFL") ? dict.positiveScalar("maxCFL") : 0.2;
    if (c.timeStep.maxCFL > 1) dict.fail("maxCFL", "must be at most 1, got " + std::to_string(c.timeStep.maxCFL));
    c.timeStep.maxDeltaT = dict.found("maxDeltaT") ? dict.positiveScalar("maxDeltaT") : 1e30;
    c.precisionBytes = dict.word("precision", {"float", "double"}, "double") == "float" ? 4 : 8;
    c.backend = dict.word("backend", {"auto", "cpu", "cuda"}, "auto");
    c.runTimeModifiable = dict.boolean("runTimeModifiable", true);
    if (dict.found("guards")) {
        const Dictionary& guards = dict.subDict("guards");
        guards.checkKeys({"densityBand", "minDeltaTFraction"});
        if (guards.found("densityBand")) c.densityBand = guards.positiveScalar("densityBand");
        if (guards.found("minDeltaTFraction")) c.timeStep.minDeltaTFraction = guards.positiveScalar("minDeltaTFraction");
    }
    return c;
}

std::vector<std::string> rereadControlDict(const std::string& caseDir, ControlSettings& control) {
    ControlSettings now;
    try {
        now = readControlDict(caseDir);
    } catch (const FatalError& e) {
        return {std::string("--> SPH Warning : controlDict not re-read: ") + e.what() + "\n    (the run keeps the values it had)"};
    }
    std::vector<std::string> changes;
    auto take = [&](const char* key, double& value, double fresh) {
        if (fresh == value) return;
        std::ostringstream o;
        o << "controlDict: " << key << " " << value << " -> " << fresh;
        changes.push_back(o.str());
        value = fresh;
    };
    take("endTime", control.endTime, now.endTime);
    take("writeInterval", control.writeInterval, now.writeInterval);
    take("maxCFL", control.timeStep.maxCFL, now.timeStep.maxCFL);
    take("maxDeltaT", control.timeStep.maxDeltaT, now.timeStep.maxDeltaT);
    control.runTimeModifiable = now.runTimeModifiable;
    return changes;
}

TimeDirectory startDirectory(const std::string& caseDir, const std::string& root, const ControlSettings& c,
                             const std::string& timeOption, bool latestTime) {
    if (!timeOption.empty()) return selectTimes(root, timeOption, false).front();
    if (latestTime || c.startFrom == "latestTime") return selectTimes(root, "", true).front();
    const std::vector<TimeDirectory> all = selectTimes(root, "", false);
    for (const TimeDirectory& t : all)
        if (std::abs(t.value - c.startTime) <= 1e-12 * std::max(1.0, std::abs(c.startTime))) return t;
    throw FatalError(where(caseDir + "/system/controlDict", 0) + "keyword 'startTime': no time directory for " +
                     timeName(c.startTime) + " (startFrom startTime)");
}

void readFluidProperties(const std::string& caseDir, PhysicsParameters& p) {
    const Dictionary dict = Dictionary::readFile(caseDir + "/constant/fluidProperties");
    dict.checkKeys({"rho0", "gamma", "speedOfSound", "P0", "backgroundPressure", "gravity"});
    p.rho0 = dict.positiveScalar("rho0");
    p.gamma = dict.positiveScalar("gamma");
    if (dict.found("speedOfSound") == dict.found("P0"))
        dict.fail(dict.found("P0") ? "P0" : "speedOfSound", "give exactly one of speedOfSound (c0) and P0 (seed Eq. 11)");
    if (dict.found("speedOfSound")) {
        const double c0 = dict.positiveScalar("speedOfSound");
        p.P0 = p.rho0 * c0 * c0 / p.gamma;
    } else {
        p.P0 = dict.positiveScalar("P0");
    }
    if (!std::isfinite(p.P0) || !std::isfinite(p.soundSpeed()))
        dict.fail(dict.found("P0") ? "P0" : "speedOfSound", "with rho0 " + std::to_string(p.rho0) + " and gamma " +
                                                                std::to_string(p.gamma) + " the equation of state overflows");
    p.chi = dict.scalar("backgroundPressure", 0.0);
    const std::vector<double> g = dict.scalarList("gravity");
    if (static_cast<int>(g.size()) != p.dimension)
        dict.fail("gravity", "expected " + std::to_string(p.dimension) + " components for a " +
                                 std::to_string(p.dimension) + "D case, got " + std::to_string(g.size()));
    for (int d = 0; d < 3; ++d) p.gravity[d] = d < p.dimension ? g[d] : 0.0;
}

namespace {

// The `<name>Coeffs` sub-dictionaries every entry of a table may have.
template <class... Entries>
void addCoeffsNames(TypeList<Entries...>, std::vector<std::string>& keys) {
    for (const char* name : {Entries::coeffsName...})
        if (name) keys.push_back(name);
}

// The entry of the table `List` that `key` names, with its coefficients read into `coeffs` by the entry itself.
template <class List>
std::string readSelection(const Dictionary& dict, const std::string& key, const std::string& fallback,
                          const PhysicsParameters& p, Coefficients& coeffs) {
    const std::string name = fallback.empty() ? dict.word(key, typeNames(List{})) : dict.word(key, typeNames(List{}), fallback);
    withType(List{}, name, [&](auto entry) {
        using Entry = typename decltype(entry)::type;
        coeffs = Coefficients();
        if (Entry::coeffsName && (Entry::coeffsRequired || dict.found(Entry::coeffsName)))
            Entry::read(dict.subDict(Entry::coeffsName), p, coeffs);
    });
    return name;
}

} // namespace

void readSchemes(const std::string& caseDir, PhysicsParameters& p) {
    const Dictionary dict = Dictionary::readFile(caseDir + "/system/sphSchemes");
    using V = Viscosities<double, 2>;
    using D = Diffusions<double, 2>;
    using W = Boundaries<double, 2>;
    std::vector<std::string> keys = {"kernel", "viscosity", "densityDiffusion", "boundary", "integrator", "neighbourSearch"};
    addCoeffsNames(V{}, keys);
    addCoeffsNames(D{}, keys);
    addCoeffsNames(W{}, keys);
    addCoeffsNames(Integrators{}, keys);
    dict.checkKeys(keys);
    p.kernel = dict.word("kernel", typeNames(Kernels<double, 2>{}));
    p.viscosity = readSelection<V>(dict, "viscosity", "", p, p.viscosityCoeffs);
    p.densityDiffusion = readSelection<D>(dict, "densityDiffusion", "none", p, p.diffusionCoeffs);
    p.boundary = readSelection<W>(dict, "boundary", "", p, p.boundaryCoeffs);
    p.integrator = readSelection<Integrators>(dict, "integrator", "", p, p.integratorCoeffs);
    if (dict.found("neighbourSearch")) {
        const Dictionary& search = dict.subDict("neighbourSearch");
        search.checkKeys({"cellsPerSupport", "chunk", "rows", "threadsPerParticle", "pairs"});
        const long cells = search.integer("cellsPerSupport", p.cellsPerSupport);
        if (cells != 1 && cells != 2) search.fail("cellsPerSupport", "expected 1 or 2, got " + std::to_string(cells));
        p.cellsPerSupport = static_cast<int>(cells);
        const long chunk = search.integer("chunk", p.neighbourChunk);
        if (chunk < 0 || chunk > maxNeighbourChunk)
            search.fail("chunk", "expected 0 (the backend's choice) to " + std::to_string(maxNeighbourChunk) + ", got " +
                                     std::to_string(chunk));
        p.neighbourChunk = static_cast<int>(chunk);
        if (search.found("rows")) p.cutRows = cutRowsFromWord(search.word("rows", {rowsWords[0], rowsWords[1]}));
        if (search.found("pairs")) p.pairsOnce = pairsOnceFromWord(search.word("pairs", {pairsWords[0], pairsWords[1]})) == 1;
        const long threads = search.integer("threadsPerParticle", p.threadsPerParticle);
        if (!validThreadsPerParticle(threads))
            search.fail("threadsPerParticle", "expected 0 (the backend's choice) or a power of two up to " +
                                                  std::to_string(maxThreadsPerParticle) + ", got " + std::to_string(threads));
        p.threadsPerParticle = static_cast<int>(threads);
    }
}

void readParticleProperties(const std::string& caseDir, PhysicsParameters& p) {
    const Dictionary dict = Dictionary::readFile(caseDir + "/constant/particleProperties");
    dict.checkKeys({"dimension", "dp", "h", "mass", "domain", "solidSpacing", "boundary", "stillWaterLevel", "stillWaterDepth", "fluidParticles", "solidParticles", "bodies", "patches"});
    const long dimension = dict.integer("dimension");   // checked before it is narrowed
    if (dimension != 2 && dimension != 3) dict.fail("dimension", "expected 2 or 3, got " + std::to_string(dimension));
    p.dimension = static_cast<int>(dimension);
    p.dp = dict.positiveScalar("dp");
    p.h = dict.positiveScalar("h");
    p.mass = dict.positiveScalar("mass");
    p.solidSpacing = dict.positiveScalar("solidSpacing");
    p.wallsMadeFor = dict.found("boundary") ? dict.word("boundary", typeNames(Boundaries<double, 2>{})) : "repulsive";
    p.stillWaterLevel = dict.scalar("stillWaterLevel");
    p.stillWaterDepth = dict.positiveScalar("stillWaterDepth");
    const Dictionary& domain = dict.subDict("domain");
    domain.checkKeys({"min", "max"});
    readPoint(domain, "min", p.dimension, p.domainMin);
    readPoint(domain, "max", p.dimension, p.domainMax);
    p.bodies.clear();
    if (dict.found("bodies")) {
        const Dictionary& bodies = dict.subDict("bodies");
        for (const std::string& name : bodies.keys()) {
            const Dictionary& b = bodies.subDict(name);
            b.checkKeys({"motion", "A", "depth", "bottom", "initialHeight", "clearance"});
            BodyMotion m;
            m.name = name;
            m.law = b.word("motion", {"scottRussell"});
            m.A = b.scalar("A");
            m.depth = b.positiveScalar("depth");
            m.bottom = b.scalar("bottom");
            m.initialHeight = b.scalar("initialHeight");
            m.clearance = b.scalar("clearance", 0.0);
            p.bodies.push_back(m);
        }
    }
    p.patches.clear();
    if (dict.found("patches")) {
        const Dictionary& patches = dict.subDict("patches");
        for (const std::string& name : patches.keys()) {
            const Dictionary& d = patches.subDict(name);
            d.checkKeys({"type", "startId", "particles"});
            BoundaryPatch patch{name, d.word("type", {"wall", "solid"}), d.integer("startId"), d.integer("particles")};
            if (patch.startId < 0) d.fail("startId", "expected a solid id (>= 0), got " + std::to_string(patch.startId));
            if (patch.particles < 0) d.fail("particles", "expected a count (>= 0), got " + std::to_string(patch.particles));
            p.patches.push_back(patch);
        }
    }
}

void writeParticleProperties(const std::string& caseDir, const PhysicsParameters& p, const CaseState& s) {
    std::ostringstream o;
    o.precision(17);
    o << Dictionary::header("constant", "particleProperties");
    o << "// Generated by sphMakeCase from system/sphMakeCaseDict: edit that and re-run sphMakeCase.\n\n";
    auto point = [&](const double* x) {
        std::ostringstream q;
        q.precision(17);
        q << "(";
        for (int d = 0; d < p.dimension; ++d) q << (d ? " " : "") << x[d];
        return q.str() + ")";
    };
    o << "dimension       " << p.dimension << ";\n";
    o << "dp              " << p.dp << ";\n";
    o << "h               " << p.h << ";\n";
    o << "mass            " << p.mass << ";\n";
    o << "solidSpacing    " << p.solidSpacing << ";\n";
    o << "boundary        " << p.boundary << ";  // the boundary kind the walls' layers were made for\n";
    o << "stillWaterLevel " << p.stillWaterLevel << ";  // initial free surface height\n";
    o << "stillWaterDepth " << p.stillWaterDepth << ";  // initial fluid depth\n";
    o << "fluidParticles  " << s.fluidCount() << ";\n";
    o << "solidParticles  " << s.solidCount() << ";\n";
    o << "domain\n{\n    min " << point(p.domainMin) << ";\n    max " << point(p.domainMax) << ";\n}\n";
    if (!p.bodies.empty()) {
        o << "bodies\n{\n";
        for (const BodyMotion& b : p.bodies)
            o << "    " << b.name << "\n    {\n        motion        " << b.law << ";\n        A             " << b.A
              << ";\n        depth         " << b.depth << ";\n        bottom        " << b.bottom
              << ";\n        initialHeight " << b.initialHeight << ";\n        clearance     " << b.clearance
              << ";\n    }\n";
        o << "}\n";
    }
    if (!p.patches.empty()) {
        o << "// The fixed boundary's parts (walls and solids): each one's particles are the solid ids startId ..\n"
             "// startId + particles - 1 (forces' `patches`).\npatches\n{\n";
        for (const BoundaryPatch& patch : p.patches)
            o << "    " << patch.name << " { type " << patch.type << "; startId " << patch.startId << "; particles "
              << patch.particles << "; }\n";
        o << "}\n";
    }
    const std::string path = caseDir + "/constant/particleProperties";
    std::ofstream out(path + ".tmp");
    out << o.str();
    out.close();
    if (!out || std::rename((path + ".tmp").c_str(), path.c_str()) != 0)
        throw FatalError(where(path, 0) + "cannot write");
}

WallLayout wallLayoutOf(const std::string& boundary, const PhysicsParameters& p) {
    WallLayout layout{1, p.solidSpacing, 0.0};
    selectType<Boundaries<double, 2>>("boundary", boundary, [&](auto entry) { layout = decltype(entry)::type::layout(p); });
    return layout;
}

PhysicsParameters readPhysics(const std::string& caseDir) {
    PhysicsParameters p;
    readParticleProperties(caseDir, p);
    readFluidProperties(caseDir, p);
    readSchemes(caseDir, p);
    const WallLayout made = wallLayoutOf(p.wallsMadeFor, p), wanted = wallLayoutOf(p.boundary, p);
    if (made.layers != wanted.layers || made.offset != wanted.offset || made.spacing != wanted.spacing)
        Dictionary::readFile(caseDir + "/system/sphSchemes")
            .fail("boundary", "the " + p.boundary + " boundary needs " + std::to_string(wanted.layers) +
                                  " layer(s) of boundary particles, but sphMakeCase made the walls for " + p.wallsMadeFor +
                                  " (" + std::to_string(made.layers) + "): run sphMakeCase again");
    const double g = p.gravityMagnitude();
    for (BodyMotion& b : p.bodies) b.gravity = g;
    return p;
}

CaseState readTimeState(const std::string& caseDir, const std::string& timeName, const PhysicsParameters& p) {
    const std::string path = caseDir + "/" + timeName + "/" + stateFileName;
    CaseState state = readStateFile(path);
    if (state.dimension != p.dimension)
        throw FatalError(where(path, 0) + "the particle file is " + std::to_string(state.dimension) +
                         "D but constant/particleProperties says " + std::to_string(p.dimension) + "D");
    if (state.bodyHeight.size() != p.bodies.size())
        throw FatalError(where(path, 0) +
                         "the particle file does not match the bodies of constant/particleProperties (re-run sphMakeCase)");
    if (!p.patches.empty())
        for (std::size_t k = 0; k < state.solidCount(); ++k)
            if ((state.solidBody[k] < 0) != (patchOf(p.patches, state.solidId[k]) >= 0))
                throw FatalError(where(path, 0) + "boundary particle " + std::to_string(state.solidId[k]) +
                                 (state.solidBody[k] < 0 ? " is fixed but in none" : " moves with a body but is in one") +
                                 " of the patches of constant/particleProperties (re-run sphMakeCase)");
    return state;
}

ParticleSnapshot makeSnapshot(const CaseState& s, const PhysicsParameters& p, bool withSolids) {
    const Tait<double> eos(p.rho0, p.P0, p.gamma, p.chi);
    const std::array<double, 3> up = p.up();
    ParticleSnapshot snap;
    snap.dimension = s.dimension;
    snap.time = s.time;
    const std::size_t nf = s.fluidCount(), ns = withSolids ? s.solidCount() : 0;
    for (std::vector<double>* v : {&snap.position, &snap.velocity}) v->reserve(3 * (nf + ns));
    for (std::vector<double>* v : {&snap.density, &snap.pressure}) v->reserve(nf + ns);
    snap.kind.reserve(nf + ns);
    snap.id.reserve(nf + ns);
    for (std::size_t i = 0; i < nf; ++i) {
        for (int d = 0; d < 3; ++d) {
            snap.position.push_back(d < s.dimension ? s.position[d][i] : 0.0);
            snap.velocity.push_back(d < s.dimension ? s.velocity[d][i] : 0.0);
        }
        snap.density.push_back(s.density[i]);
        snap.pressure.push_back(eos.pressure(s.density[i]));
        snap.kind.push_back(static_cast<int>(ParticleKind::fluid));
        snap.id.push_back(s.fluidId[i]);
    }
    for (std::size_t k = 0; k < ns; ++k) {
        const int b = s.solidBody[k];
        double shift = 0, speed = 0;
        if (b >= 0 && b < static_cast<int>(s.bodyHeight.size()) && b < static_cast<int>(p.bodies.size())) {
            shift = s.bodyHeight[b] - p.bodies[b].initialHeight;
            speed = p.bodies[b].heightRate(s.bodyHeight[b]);
        }
        for (int d = 0; d < 3; ++d) {
            snap.position.push_back(d < s.dimension ? s.solidPosition[d][k] + shift * up[d] : 0.0);
            snap.velocity.push_back(speed * up[d]);
        }
        snap.density.push_back(p.rho0);
        snap.pressure.push_back(0.0);
        snap.kind.push_back(static_cast<int>(b < 0 ? ParticleKind::wall : ParticleKind::body));
        snap.id.push_back(s.solidId[k]);
    }
    return snap;
}

void writeParticleTime(const std::string& root, const CaseState& s, const PhysicsParameters& p, bool withSolids, int threads) {
    writeTimeDirectory(root, timeName(s.time), [&](const std::string& dir) {
        // The two files are independent: the state file is written beside the VTK file's snapshot and compression,
        // the longer of the two (0.27 s against 1.1 s at 1.2M particles, this workstation).
        BackgroundTask stateFile;
        stateFile.start([&] { writeStateFile(dir + "/" + stateFileName, s); });
        writeVtp(dir + "/" + vtkFileName, makeSnapshot(s, p, withSolids), threads);
        stateFile.wait();
    });
}

} // namespace sph
