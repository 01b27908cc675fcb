/*---------------------------------------------------------------------------*\
Application
    sphProbes

Description
    Evaluates the probes and waveGauges of system/controlDict's functions dictionary (or of the file -dict
    names, relative to the case) on the written time directories, with the code sphSolve runs them with:
    postProcessing/<name>/<firstTime>/<field or name>.dat, a line a time, equal to sphSolve's line of that
    step. Other function objects (fieldMinMax) are left out.

Usage
    sphProbes [-case dir] [-time t[,t2...] | -latestTime] [-dict file]
\*---------------------------------------------------------------------------*/
#include "caseio/ArgList.H"
#include "core/FatalError.H"
#include "functionObjects/PostProcess.H"

static int sphProbes(int argc, char** argv) {
    std::vector<sph::OptionSpec> options = sph::ArgList::timeOptions();
    options.push_back({"dict", "file", "Read the functions dictionary from this file (relative to the case) instead of "
                                       "system/controlDict"});
    const sph::ArgList args(argc, argv, "Evaluates the probes and wave gauges on written time directories.", options);
    sph::PostProcessOptions o;
    o.caseDir = args.caseDir();
    if (args.found("time")) o.times = args.value("time");
    o.latestTime = args.found("latestTime");
    if (args.found("dict")) o.dictFile = args.value("dict");
    return sph::runProbesPostProcess(o);
}

int main(int argc, char** argv) { return sph::runGuarded(sphProbes, argc, argv); }
