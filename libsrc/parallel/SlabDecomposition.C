#include "parallel/SlabDecomposition.H"
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>
#include <ostream>
#include <sstream>
#include "caseio/CaseSettings.H"
#include "caseio/StateFile.H"
#include "core/FatalError.H"
#include "core/Text.H"
#include "dictionary/Dictionary.H"

namespace fs = std::filesystem;

namespace sph {

int SlabDecomposition::owner(double x) const {
    return static_cast<int>(std::upper_bound(cuts.begin(), cuts.end(), x) - cuts.begin());
}

double SlabDecomposition::lower(int k) const { return k == 0 ? -INFINITY : cuts[k - 1]; }

double SlabDecomposition::upper(int k) const { return k == subdomains() - 1 ? INFINITY : cuts[k]; }

double haloWidth(const PhysicsParameters& p) { return 2 * p.supportRadius() + p.h; }

namespace {

std::string decompositionPath(const std::string& caseDir, int k) { return processorDir(caseDir, k) + "/constant/decomposition"; }

// Cuts between equal shares of the fluid particles, in x.
std::vector<double> equalCountCuts(const CaseState& s, int n) {
    std::vector<double> x = s.position[0];
    std::sort(x.begin(), x.end());
    std::vector<double> cuts;
    for (int k = 1; k < n; ++k) {
        const std::size_t i = x.size() * k / n;
        cuts.push_back(i == 0 ? x.front() : 0.5 * (x[i - 1] + x[i]));
    }
    return cuts;
}

} // namespace

std::vector<std::size_t> inIdOrder(const CaseState& s, const std::vector<std::size_t>& index) {
    std::vector<std::pair<int, std::size_t>> keyed;
    keyed.reserve(index.size());
    for (std::size_t i : index) keyed.push_back({globalId(s.fluidId[i]), i});
    std::sort(keyed.begin(), keyed.end());
    std::vector<std::size_t> sorted;
    sorted.reserve(keyed.size());
    for (const auto& k : keyed) sorted.push_back(k.second);
    return sorted;
}

std::vector<std::size_t> inIdOrder(const CaseState& s) {
    std::vector<std::size_t> all(s.fluidCount());
    std::iota(all.begin(), all.end(), std::size_t(0));
    return inIdOrder(s, all);
}

std::string processorDir(const std::string& caseDir, int k) { return caseDir + "/processor" + std::to_string(k); }

int processorCount(const std::string& caseDir) {
    int n = 0;
    while (fs::is_directory(processorDir(caseDir, n))) ++n;
    return n;
}

SlabDecomposition decompositionFor(const std::string& caseDir, const CaseState& state, const PhysicsParameters& p) {
    const Dictionary dict = Dictionary::readFile(caseDir + "/system/decomposeParDict");
    dict.checkKeys({"numberOfSubdomains", "method", "cuts"});
    const long n = dict.integer("numberOfSubdomains");
    if (n < 1) dict.fail("numberOfSubdomains", "must be at least 1, got " + std::to_string(n));
    dict.word("method", {"slabs"});
    if (state.fluidCount() < static_cast<std::size_t>(n))
        dict.fail("numberOfSubdomains", std::to_string(n) + " subdomains for " + std::to_string(state.fluidCount()) +
                                            " fluid particles");
    SlabDecomposition d;
    if (dict.found("cuts")) {
        d.cuts = dict.scalarList("cuts");
        if (static_cast<long>(d.cuts.size()) != n - 1)
            dict.fail("cuts", "expected numberOfSubdomains - 1 = " + std::to_string(n - 1) + " values, got " +
                                  std::to_string(d.cuts.size()));
        if (!std::is_sorted(d.cuts.begin(), d.cuts.end()))
            dict.fail("cuts", "the cuts must increase");
    } else {
        d.cuts = equalCountCuts(state, static_cast<int>(n));
    }
    const double width = haloWidth(p);
    for (int k = 1; k + 1 < d.subdomains(); ++k)
        if (d.upper(k) - d.lower(k) < width)
            dict.fail(dict.found("cuts") ? "cuts" : "numberOfSubdomains",
                      "slab " + std::to_string(k) + " is " + number(d.upper(k) - d.lower(k)) +
                          " m wide, less than the halo width 4h + h = " + number(width) +
                          " m (ghosts would have to come from beyond the next slab): use fewer subdomains");
    for (int k = 0; k < d.subdomains(); ++k) {
        const bool empty = std::none_of(state.position[0].begin(), state.position[0].end(),
                                        [&](double x) { return d.owner(x) == k; });
        if (empty) dict.fail(dict.found("cuts") ? "cuts" : "numberOfSubdomains", "slab " + std::to_string(k) + " holds no fluid");
    }
    return d;
}

void writeDecomposition(const std::string& caseDir, int k, const SlabDecomposition& d) {
    std::ostringstream o;
    o << Dictionary::header("processor" + std::to_string(k) + "/constant", "decomposition");
    o << "// Written by sphDecompose: slab " << k << " owns the fluid with cut[" << k - 1 << "] <= x < cut[" << k
      << "].\n\nsubdomain          " << k << ";\nnumberOfSubdomains " << d.subdomains() << ";\ncuts               (";
    for (std::size_t c = 0; c < d.cuts.size(); ++c) o << (c ? " " : "") << number(d.cuts[c], 17);
    o << ");\n";
    const std::string path = decompositionPath(caseDir, k);
    fs::create_directories(fs::path(path).parent_path());
    writeTextFile(path, o.str());
}

SlabDecomposition readDecomposition(const std::string& caseDir, int k) {
    const std::string path = decompositionPath(caseDir, k);
    if (!fs::is_directory(processorDir(caseDir, k)))
        throw FatalError("case '" + caseDir + "' has no folder processor" + std::to_string(k) +
                         " (run sphDecompose first)");
    const Dictionary dict = Dictionary::readFile(path);
    dict.checkKeys({"subdomain", "numberOfSubdomains", "cuts"});
    if (dict.integer("subdomain") != k) dict.fail("subdomain", "expected " + std::to_string(k) + " in processor" + std::to_string(k));
    SlabDecomposition d;
    d.cuts = dict.scalarList("cuts");
    if (dict.integer("numberOfSubdomains") != d.subdomains())
        dict.fail("cuts", "numberOfSubdomains and the number of cuts disagree");
    return d;
}

CaseState ownedPart(const CaseState& whole, const SlabDecomposition& d, int k) {
    std::vector<std::size_t> index;
    for (std::size_t i : inIdOrder(whole))
        if (d.owner(whole.position[0][i]) == k) index.push_back(i);
    CaseState part = whole;
    keepFluid(part, index);
    return part;
}

CaseState joined(const std::vector<CaseState>& parts) {
    CaseState all = parts.front();
    for (std::size_t k = 1; k < parts.size(); ++k) appendFluid(all, parts[k]);
    keepFluid(all, inIdOrder(all));
    return all;
}

void decomposeCase(const std::string& caseDir, const TimeDirectory& time, bool force, std::ostream& log) {
    const PhysicsParameters p = readPhysics(caseDir);
    const CaseState whole = readStateFile(caseDir + "/" + time.name + "/" + stateFileName);
    const SlabDecomposition d = decompositionFor(caseDir, whole, p);
    const int existing = processorCount(caseDir);
    if (existing > 0 && !force)
        throw FatalError("case '" + caseDir + "' already has " + std::to_string(existing) +
                         " processor folder(s); sphDecompose -force replaces them");
    // Build the new folders beside the old ones and swap them in only when all are complete.
    const std::string staging = caseDir + "/.decomposing";
    fs::remove_all(staging);
    std::size_t total = 0;
    for (int k = 0; k < d.subdomains(); ++k) {
        const CaseState part = ownedPart(whole, d, k);
        total += part.fluidCount();
        writeDecomposition(staging, k, d);
        writeParticleTime(processorDir(staging, k), part, p, k == 0);
        writeSeries(processorDir(staging, k));
        log << "processor" << k << ": x in [" << d.lower(k) << ", " << d.upper(k) << "), " << part.fluidCount()
            << " fluid particles\n";
    }
    if (total != whole.fluidCount()) throw FatalError("internal: decomposition lost fluid particles");
    for (int k = 0; k < existing; ++k) fs::remove_all(processorDir(caseDir, k));
    for (int k = 0; k < d.subdomains(); ++k) fs::rename(processorDir(staging, k), processorDir(caseDir, k));
    fs::remove_all(staging);
}

void reconstructCase(const std::string& caseDir, const std::string& timeOption, bool latestTime, std::ostream& log) {
    const int n = processorCount(caseDir);
    if (n == 0) throw FatalError("case '" + caseDir + "' has no processor folders (run sphDecompose and sphSolve -parallel)");
    const std::vector<TimeDirectory> times = selectTimes(processorDir(caseDir, 0), timeOption, latestTime);
    log << n << " processors, " << times.size() << " time(s)\n";
    const SlabDecomposition d = readDecomposition(caseDir, 0);
    if (d.subdomains() != n)
        throw FatalError(where(decompositionPath(caseDir, 0), 0) + "the decomposition has " +
                         std::to_string(d.subdomains()) + " subdomains but the case has " + std::to_string(n) +
                         " processor folders");
    const PhysicsParameters p = readPhysics(caseDir);
    // Every part must be there before anything is written.
    for (const TimeDirectory& t : times)
        for (int k = 0; k < n; ++k)
            if (!fs::exists(processorDir(caseDir, k) + "/" + t.name + "/" + stateFileName))
                throw FatalError("processor" + std::to_string(k) + " has no time " + t.name + " (" +
                                 processorDir(caseDir, k) + "/" + t.name + "/" + stateFileName + " is missing)");
    for (const TimeDirectory& t : times) {
        std::vector<CaseState> parts;
        for (int k = 0; k < n; ++k) parts.push_back(readStateFile(processorDir(caseDir, k) + "/" + t.name + "/" + stateFileName));
        const CaseState all = joined(parts);
        writeParticleTime(caseDir, all, p);
        log << "Time = " << t.name << ": " << all.fluidCount() << " fluid particles from " << n << " processors\n";
    }
    writeSeries(caseDir);
}

} // namespace sph
