#include "setup/MakeCase.H"
#include <algorithm>
#include <cmath>
#include <map>
#include <array>
#include "caseio/CaseSettings.H"
#include "caseio/TimeDirectories.H"
#include "core/FatalError.H"
#include "dictionary/Dictionary.H"
#include "eos/Tait.H"

namespace sph {

namespace {

struct Box {
    double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
    bool contains(const double* x, int dim, double margin) const {
        for (int d = 0; d < dim; ++d)
            if (x[d] < lo[d] - margin || x[d] > hi[d] + margin) return false;
        return true;
    }
};

const char* faceNames[6] = {"xMin", "xMax", "yMin", "yMax", "zMin", "zMax"};

Box readBox(const Dictionary& d, int dim) {
    Box b;
    readPoint(d, "min", dim, b.lo);
    readPoint(d, "max", dim, b.hi);
    for (int k = 0; k < dim; ++k)
        if (!(b.hi[k] > b.lo[k])) d.fail("max", "each component of max must exceed min");
    return b;
}

// One layer of boundary particles on the closed faces of a box, spacing db, one particle per lattice
// point (edges and corners shared by faces get the normalised sum of the face normals).
void addBoxSurface(const Box& box, int dim, double db, const std::vector<std::string>& open, double normalSign,
                   int body, CaseState& s) {
    int n[3] = {0, 0, 0};
    for (int d = 0; d < dim; ++d) n[d] = std::max(1, static_cast<int>(std::lround((box.hi[d] - box.lo[d]) / db)));
    std::map<std::array<int, 3>, std::array<double, 3>> points;  // lattice point -> summed normal
    for (int face = 0; face < 2 * dim; ++face) {
        if (std::find(open.begin(), open.end(), faceNames[face]) != open.end()) continue;
        const int axis = face / 2, side = face % 2;
        std::array<int, 3> idx{0, 0, 0};
        const int a = (axis + 1) % dim, b = dim == 3 ? (axis + 2) % 3 : a;
        for (int i = 0; i <= n[a]; ++i)
            for (int j = 0; j <= (dim == 3 ? n[b] : 0); ++j) {
                idx = {0, 0, 0};
                idx[axis] = side ? n[axis] : 0;
                idx[a] = i;
                if (dim == 3) idx[b] = j;
                std::array<double, 3>& normal = points.try_emplace(idx, std::array<double, 3>{0, 0, 0}).first->second;
                normal[axis] += normalSign * (side ? -1.0 : 1.0);
            }
    }
    for (const auto& [idx, normal] : points) {
        double len = 0;
        for (int d = 0; d < dim; ++d) len += normal[d] * normal[d];
        len = std::sqrt(len);
        for (int d = 0; d < dim; ++d) {
            s.solidPosition[d].push_back(box.lo[d] + (box.hi[d] - box.lo[d]) * idx[d] / n[d]);
            s.solidNormal[d].push_back(normal[d] / len);
        }
        s.solidBody.push_back(body);
    }
}

} // namespace

MadeCase makeCase(const std::string& caseDir, double dpOverride) {
    const std::string path = caseDir + "/system/sphMakeCaseDict";
    const Dictionary dict = Dictionary::readFile(path);
    dict.checkKeys({"dimension", "dp", "hOverDp", "boundarySpacing", "domain", "fluid", "walls", "bodies"});
    MadeCase made;
    PhysicsParameters& p = made.parameters;
    CaseState& s = made.state;
    const int dim = static_cast<int>(dict.integer("dimension"));
    if (dim != 2 && dim != 3) dict.fail("dimension", "expected 2 or 3, got " + std::to_string(dim));
    p.dimension = s.dimension = dim;
    p.dp = dict.positiveScalar("dp");
    if (dpOverride > 0) p.dp = dpOverride;
    else if (dpOverride < 0 || std::isnan(dpOverride))
        throw FatalError("-dp " + std::to_string(dpOverride) + ": the particle spacing must be positive");
    p.h = dict.positiveScalar("hOverDp") * p.dp;
    p.solidSpacing = (dict.found("boundarySpacing") ? dict.positiveScalar("boundarySpacing") : 1.0) * p.dp;

    const Dictionary& domainDict = dict.subDict("domain");
    domainDict.checkKeys({"min", "max"});
    const Box domain = readBox(domainDict, dim);
    for (int d = 0; d < 3; ++d) {
        p.domainMin[d] = domain.lo[d];
        p.domainMax[d] = domain.hi[d];
    }
    readFluidProperties(caseDir, p);
    p.mass = p.rho0 * std::pow(p.dp, dim);
    const double g = p.gravityMagnitude();
    const std::array<double, 3> up = p.up();
    auto height = [&](const double* x) { return x[0] * up[0] + x[1] * up[1] + x[2] * up[2]; };

    // Bodies first: fluid inside them (or within dp/2 of their surface) is left out.
    std::vector<Box> bodyBoxes;
    std::vector<std::vector<std::string>> bodyOpen;
    if (dict.found("bodies")) {
        const Dictionary& bodies = dict.subDict("bodies");
        for (const std::string& name : bodies.keys()) {
            const Dictionary& b = bodies.subDict(name);
            b.checkKeys({"type", "min", "max", "open", "motion", "A", "depth", "bottom", "clearance"});
            b.word("type", {"box"});
            const Box box = readBox(b, dim);
            if (!domain.contains(box.lo, dim, 0) || !domain.contains(box.hi, dim, 0))
                b.fail("min", "body '" + name + "' reaches outside the domain");
            BodyMotion m;
            m.name = name;
            m.law = b.word("motion", {"scottRussell"});
            m.A = b.scalar("A", 0.7);
            m.depth = b.positiveScalar("depth");
            m.bottom = b.scalar("bottom", 0.0);
            m.clearance = b.scalar("clearance", p.dp);
            if (m.clearance < 0) b.fail("clearance", "must not be negative");
            m.gravity = g;
            m.initialHeight = height(box.lo) - m.bottom;
            if (!(m.initialHeight > 0 && m.initialHeight < m.depth))
                b.fail("min", "the body's bottom must start below the still-water level (0 < Y < depth), got Y = " +
                                  std::to_string(m.initialHeight));
            p.bodies.push_back(m);
            bodyBoxes.push_back(box);
            bodyOpen.push_back(b.found("open") ? b.wordList("open") : std::vector<std::string>{});
        }
    }

    // Fluid blocks on the lattice lo + (i + 1/2) dp, hydrostatic from each block's top.
    const Tait<double> eos(p.rho0, p.P0, p.gamma, p.chi);
    const Dictionary& fluid = dict.subDict("fluid");
    for (const std::string& name : fluid.keys()) {
        const Dictionary& f = fluid.subDict(name);
        f.checkKeys({"type", "min", "max"});
        f.word("type", {"box"});
        const Box box = readBox(f, dim);
        if (!domain.contains(box.lo, dim, 1e-12) || !domain.contains(box.hi, dim, 1e-12))
            f.fail("max", "fluid block '" + name + "' lies (partly) outside the domain");
        // Whole rows of dp, as many as come nearest to the block's extent while keeping the outer
        // particle centres at least dp/4 inside it (the filled extent is within 3/4 dp of the block).
        int n[3] = {1, 1, 1};
        for (int d = 0; d < dim; ++d) n[d] = static_cast<int>(std::floor((box.hi[d] - box.lo[d]) / p.dp + 0.25));
        // Hydrostatic from the top of the filled lattice, which is the free surface.
        double top = -1e300;
        for (int corner = 0; corner < (1 << dim); ++corner) {
            double x[3] = {0, 0, 0};
            for (int d = 0; d < dim; ++d) x[d] = (corner >> d) & 1 ? box.lo[d] + n[d] * p.dp : box.lo[d];
            top = std::max(top, height(x));
        }
        for (int k = 0; k < n[2]; ++k)
            for (int j = 0; j < n[1]; ++j)
                for (int i = 0; i < n[0]; ++i) {
                    const int idx[3] = {i, j, k};
                    double x[3] = {0, 0, 0};
                    for (int d = 0; d < dim; ++d) x[d] = box.lo[d] + (idx[d] + 0.5) * p.dp;
                    bool covered = false;
                    for (const Box& b : bodyBoxes) covered = covered || b.contains(x, dim, 0.5 * p.dp);
                    if (covered) continue;
                    for (int d = 0; d < dim; ++d) {
                        s.position[d].push_back(x[d]);
                        s.velocity[d].push_back(0.0);
                    }
                    s.density.push_back(eos.density(p.chi + p.rho0 * g * (top - height(x))));
                }
    }
    // Still-water level and depth for the wall force scaling: the highest fluid top and the fluid's
    // vertical extent.
    double lowest = 1e300;
    p.stillWaterLevel = -1e300;
    for (std::size_t i = 0; i < s.fluidCount(); ++i) {
        double x[3] = {0, 0, 0};
        for (int d = 0; d < dim; ++d) x[d] = s.position[d][i];
        lowest = std::min(lowest, height(x) - 0.5 * p.dp);
        p.stillWaterLevel = std::max(p.stillWaterLevel, height(x) + 0.5 * p.dp);
    }
    p.stillWaterDepth = p.stillWaterLevel - lowest;
    if (s.fluidCount() == 0)
        throw FatalError(where(path, fluid.line()) + "no fluid particles: every fluid block is empty at dp = " +
                         std::to_string(p.dp) + " (or covered by a body)");

    if (dict.found("walls")) {
        const Dictionary& walls = dict.subDict("walls");
        for (const std::string& name : walls.keys()) {
            const Dictionary& w = walls.subDict(name);
            w.checkKeys({"type", "min", "max", "open"});
            w.word("type", {"box"});
            const Box box = readBox(w, dim);
            if (!domain.contains(box.lo, dim, 1e-12) || !domain.contains(box.hi, dim, 1e-12))
                w.fail("max", "wall '" + name + "' lies (partly) outside the domain");
            const std::vector<std::string> open = w.found("open") ? w.wordList("open") : std::vector<std::string>{};
            for (const std::string& face : open)
                if (std::find(faceNames, faceNames + 2 * dim, face) == faceNames + 2 * dim)
                    w.fail("open", "unknown face '" + face + "'; expected xMin, xMax, yMin, yMax" +
                                       (dim == 3 ? ", zMin or zMax" : ""));
            addBoxSurface(box, dim, p.solidSpacing, open, +1.0, -1, s);
        }
    }
    made.wallParticles = s.solidCount();
    for (std::size_t b = 0; b < bodyBoxes.size(); ++b) {
        addBoxSurface(bodyBoxes[b], dim, p.solidSpacing, bodyOpen[b], -1.0, static_cast<int>(b), s);
        s.bodyHeight.push_back(p.bodies[b].initialHeight);
    }
    made.bodyParticles = s.solidCount() - made.wallParticles;

    const int nf = static_cast<int>(s.fluidCount());
    for (int i = 0; i < nf; ++i) s.fluidId.push_back(i);
    for (std::size_t k = 0; k < s.solidCount(); ++k) s.solidId.push_back(nf + static_cast<int>(k));
    s.precisionBytes = 8;
    return made;
}

void writeInitialCase(const std::string& caseDir, const MadeCase& made) {
    PhysicsParameters p = made.parameters;
    readSchemes(caseDir, p);  // checked now, so a bad sphSchemes is reported before anything is written
    writeParticleProperties(caseDir, p, made.state);
    writeParticleTime(caseDir, made.state, p);
    writeSeries(caseDir);
}

} // namespace sph
