/*---------------------------------------------------------------------------*\
Application
    sphBenchmark

Description
    Speed of the solver on a case's geometry at several resolutions, precisions, backends and thread
    counts: builds the particles in memory (as sphMakeCase would, nothing is written to the case),
    times a number of steps of the case's integrator (or of each -integrator), and prints a table (and writes a CSV) of wall time, ms per step,
    particle-steps per second, ms per step per million particles, pair interactions per second and
    memory per particle. With -scene damBreakDualSPHysics instead of a case: issue 20's dam break (DualSPHysics'
    CaseDambreak, dp 0.02, to 0.2 s, h/dp 1.3 and 1.732) run to its end for each integrator (default rungeKutta2
    and verlet): steps, wall time, force evaluations per second and simulated seconds per wall second.
    A benchmark program, not a test.

Usage
    sphBenchmark -case dir [-dp 0.02,0.01] [-precision float,double] [-backend cpu,cuda]
                 [-threads 1,2] [-cellsPerSupport 1,2] [-chunk 1,16] [-rows full,sphere] [-threadsPerParticle 1,8] [-integrator rungeKutta2,verlet]
                 [-steps 200] [-csv file]
    sphBenchmark -scene damBreakDualSPHysics [-integrator rungeKutta2,verlet] [-precision float] [-threads 2] [-csv file]
\*---------------------------------------------------------------------------*/
#include "caseio/ArgList.H"
#include "core/FatalError.H"
#include "solver/Benchmark.H"

static int sphBenchmark(int argc, char** argv) {
    const sph::ArgList args(argc, argv, "Times steps of a case's geometry, or a built-in scene to its end; prints a table and writes a CSV.",
                            {{"dp", "list", "Particle spacings, comma-separated (default: the dictionary's)"},
                             {"precision", "list", "float,double (default both)"},
                             {"backend", "list", "cpu,cuda (default: cpu, and cuda when a device is present)"},
                             {"threads", "list", "OpenMP thread counts for the cpu backend (default: all cores)"},
                             {"cellsPerSupport", "list", "Neighbour-grid cells across the support, 1 and/or 2 (default: sphSchemes)"},
                             {"chunk", "list", "Candidates tested before their pairs run, 1 to 32 (default: sphSchemes)"},
                             {"rows", "list", "Rows of cells: full, sphere (cut to the support; default: sphSchemes)"},
                             {"pairs", "list", "Each pair evaluated twice (from both particles) or once: twice, once (default: sphSchemes)"},
                             {"threadsPerParticle", "list", "Threads sharing a particle's rates, 0 (the backend's choice) or 1 to 32 (default: sphSchemes)"},
                             {"integrator", "list", "Integrators, comma-separated (default: sphSchemes; -scene: rungeKutta2,verlet)"},
                             {"scene", "name", "A built-in scene instead of the case: damBreakDualSPHysics (issue 20)"},
                             {"steps", "n", "Timed steps per configuration (default 200)"},
                             {"csv", "file", "Append the rows to this CSV file"}});
    sph::BenchmarkOptions o;
    o.caseDir = args.caseDir();
    if (args.found("dp")) o.dp = sph::parseList(args.value("dp"));
    if (args.found("precision")) o.precisions = sph::parseWords(args.value("precision"));
    if (args.found("backend")) o.backends = sph::parseWords(args.value("backend"));
    if (args.found("threads")) for (double t : sph::parseList(args.value("threads"))) o.threads.push_back(int(t));
    if (args.found("cellsPerSupport"))
        for (double c : sph::parseList(args.value("cellsPerSupport"))) o.cellsPerSupport.push_back(int(c));
    if (args.found("chunk")) for (double c : sph::parseList(args.value("chunk"))) o.chunks.push_back(int(c));
    if (args.found("rows"))
        for (const std::string& w : sph::parseWords(args.value("rows"))) {
            const int cut = sph::cutRowsFromWord(w);
            if (cut < 0) throw sph::FatalError("-rows: expected full or sphere, got '" + w + "'");
            o.cutRows.push_back(cut);
        }
    if (args.found("pairs"))
        for (const std::string& w : sph::parseWords(args.value("pairs"))) {
            const int once = sph::pairsOnceFromWord(w);
            if (once < 0) throw sph::FatalError("-pairs: expected twice or once, got '" + w + "'");
            o.pairsOnce.push_back(once);
        }
    if (args.found("threadsPerParticle"))
        for (double t : sph::parseList(args.value("threadsPerParticle"))) o.threadsPerParticle.push_back(int(t));
    if (args.found("integrator")) o.integrators = sph::parseWords(args.value("integrator"));
    if (args.found("scene")) o.scene = args.value("scene");
    if (args.found("steps")) o.steps = static_cast<int>(args.scalar("steps"));
    if (args.found("csv")) o.csv = args.value("csv");
    return sph::runBenchmark(o);
}

int main(int argc, char** argv) { return sph::runGuarded(sphBenchmark, argc, argv); }
