#include "setup/MakeCase.H"
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include "caseio/CaseSettings.H"
#include "caseio/TimeDirectories.H"
#include "core/FatalError.H"
#include "dictionary/Dictionary.H"
#include "eos/Tait.H"
#include "setup/Shape.H"

namespace sph {

namespace {

// The shape a fluid block, wall or body names, its dictionary checked against the shape's keywords and
// `own`, the ones the role reads itself.
std::unique_ptr<Shape> readShape(const Dictionary& dict, int dim, const std::vector<std::string>& own) {
    std::vector<std::string> keys = Shape::keywords(dict);
    keys.insert(keys.end(), own.begin(), own.end());
    dict.checkKeys(keys);
    return Shape::New(dict, dim);
}

// What the hydrostatic pressure and a body's depth are measured along: the height against gravity.
double heightAlong(const std::array<double, 3>& up, const Point& x) {
    return x[0] * up[0] + x[1] * up[1] + x[2] * up[2];
}

// A fluid block's lattice: whole rows of dp over the shape's bounds, as many as come nearest to their
// extent while keeping the outer particle centres at least dp/4 inside it (a box's filled extent is
// within 3/4 dp of the box), and the lattice points the shape contains.
struct FluidLattice {
    std::vector<Point> points;
    double top = -1e300;   // the highest corner of the points' cells along up: the free surface
};

FluidLattice fluidLattice(const Shape& shape, double dp, const std::array<double, 3>& up) {
    const int dim = shape.dimension();
    const Bounds extent = shape.bounds();
    int n[3] = {1, 1, 1};
    for (int d = 0; d < dim; ++d) n[d] = static_cast<int>(std::floor((extent.hi[d] - extent.lo[d]) / dp + 0.25));
    FluidLattice out;
    for (int k = 0; k < n[2]; ++k)
        for (int j = 0; j < n[1]; ++j)
            for (int i = 0; i < n[0]; ++i) {
                const int idx[3] = {i, j, k};
                Point x{0, 0, 0};
                for (int d = 0; d < dim; ++d) x[d] = extent.lo[d] + (idx[d] + 0.5) * dp;
                if (!shape.contains(x, 0)) continue;
                out.points.push_back(x);
                for (int corner = 0; corner < (1 << dim); ++corner) {
                    Point c{0, 0, 0};
                    for (int d = 0; d < dim; ++d) c[d] = extent.lo[d] + (idx[d] + ((corner >> d) & 1)) * dp;
                    out.top = std::max(out.top, heightAlong(up, c));
                }
            }
    return out;
}

// A shape's boundary particles appended to the solid particles (body -1: a fixed wall).
void addSurface(const Shape& shape, double db, Normals normals, const std::vector<std::string>& open, int body,
                CaseState& s) {
    for (const BoundaryParticle& q : shape.surface(db, normals, open)) {
        for (int d = 0; d < shape.dimension(); ++d) {
            s.solidPosition[d].push_back(q.x[d]);
            s.solidNormal[d].push_back(q.normal[d]);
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
    const Bounds domain = readBounds(domainDict, dim);
    for (int d = 0; d < 3; ++d) {
        p.domainMin[d] = domain.lo[d];
        p.domainMax[d] = domain.hi[d];
    }
    readFluidProperties(caseDir, p);
    p.mass = p.rho0 * std::pow(p.dp, dim);
    const double g = p.gravityMagnitude();
    const std::array<double, 3> up = p.up();

    // Bodies first: fluid inside them (or within dp/2 of their surface) is left out.
    std::vector<std::unique_ptr<Shape>> bodyShapes;
    std::vector<std::vector<std::string>> bodyOpen;
    if (dict.found("bodies")) {
        const Dictionary& bodies = dict.subDict("bodies");
        for (const std::string& name : bodies.keys()) {
            const Dictionary& b = bodies.subDict(name);
            std::unique_ptr<Shape> shape = readShape(b, dim, {"open", "motion", "A", "depth", "bottom", "clearance"});
            if (!domain.contains(shape->bounds(), dim, 0))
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
            m.initialHeight = heightAlong(up, shape->bounds().lo) - m.bottom;
            if (!(m.initialHeight > 0 && m.initialHeight < m.depth))
                b.fail("min", "the body's bottom must start below the still-water level (0 < Y < depth), got Y = " +
                                  std::to_string(m.initialHeight));
            p.bodies.push_back(m);
            bodyOpen.push_back(shape->openFaces(b));
            bodyShapes.push_back(std::move(shape));
        }
    }

    // Fluid blocks on the lattice lo + (i + 1/2) dp over each block's bounds, hydrostatic from the block's top.
    const Tait<double> eos(p.rho0, p.P0, p.gamma, p.chi);
    const Dictionary& fluid = dict.subDict("fluid");
    for (const std::string& name : fluid.keys()) {
        const Dictionary& f = fluid.subDict(name);
        const std::unique_ptr<Shape> shape = readShape(f, dim, {});
        if (!domain.contains(shape->bounds(), dim, 1e-12))
            f.fail("max", "fluid block '" + name + "' lies (partly) outside the domain");
        const FluidLattice lattice = fluidLattice(*shape, p.dp, up);
        for (const Point& x : lattice.points) {
            bool covered = false;
            for (const std::unique_ptr<Shape>& b : bodyShapes) covered = covered || b->contains(x, 0.5 * p.dp);
            if (covered) continue;
            for (int d = 0; d < dim; ++d) {
                s.position[d].push_back(x[d]);
                s.velocity[d].push_back(0.0);
            }
            const double density = eos.density(p.chi + p.rho0 * g * (lattice.top - heightAlong(up, x)));
            if (!std::isfinite(density)) {
                const Dictionary properties = Dictionary::readFile(caseDir + "/constant/fluidProperties");
                properties.fail("gravity", "the hydrostatic pressure rho0 |g| depth in fluid block '" + name +
                                               "' overflows the equation of state (|g| = " + std::to_string(g) + ")");
            }
            s.density.push_back(density);
        }
    }
    // Still-water level and depth for the wall force scaling: the highest fluid top and the fluid's
    // vertical extent.
    double lowest = 1e300;
    p.stillWaterLevel = -1e300;
    for (std::size_t i = 0; i < s.fluidCount(); ++i) {
        Point x{0, 0, 0};
        for (int d = 0; d < dim; ++d) x[d] = s.position[d][i];
        lowest = std::min(lowest, heightAlong(up, x) - 0.5 * p.dp);
        p.stillWaterLevel = std::max(p.stillWaterLevel, heightAlong(up, x) + 0.5 * p.dp);
    }
    p.stillWaterDepth = p.stillWaterLevel - lowest;
    if (s.fluidCount() == 0)
        throw FatalError(where(path, fluid.line()) + "no fluid particles: every fluid block is empty at dp = " +
                         std::to_string(p.dp) + " (or covered by a body)");

    if (dict.found("walls")) {
        const Dictionary& walls = dict.subDict("walls");
        for (const std::string& name : walls.keys()) {
            const Dictionary& w = walls.subDict(name);
            const std::unique_ptr<Shape> shape = readShape(w, dim, {"open"});
            if (!domain.contains(shape->bounds(), dim, 1e-12))
                w.fail("max", "wall '" + name + "' lies (partly) outside the domain");
            addSurface(*shape, p.solidSpacing, Normals::inward, shape->openFaces(w), -1, s);
        }
    }
    made.wallParticles = s.solidCount();
    for (std::size_t b = 0; b < bodyShapes.size(); ++b) {
        addSurface(*bodyShapes[b], p.solidSpacing, Normals::outward, bodyOpen[b], static_cast<int>(b), s);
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
