#include "setup/MakeCase.H"
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <fstream>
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

// "(x y)" or "(x y z)", for messages.
std::string pointText(const Point& x, int dim) {
    std::string out = "(";
    for (int d = 0; d < dim; ++d) out += (d ? " " : "") + std::to_string(x[d]);
    return out + ")";
}

// The keyword a message about a shape's extent names: the box's own `key` (min or max), else its `type`.
std::string extentKey(const Dictionary& dict, const std::string& key) { return dict.found(key) ? key : "type"; }

// What the hydrostatic pressure and a body's depth are measured along: the height against gravity.
double heightAlong(const std::array<double, 3>& up, const Point& x) {
    return x[0] * up[0] + x[1] * up[1] + x[2] * up[2];
}

// A fluid block's lattice rows along each axis: whole rows of dp over the shape's bounds, as many as come
// nearest to their extent while keeping the outer particle centres at least dp/4 inside it (a box's filled
// extent is within 3/4 dp of the box).
std::array<long long, 3> latticeRows(const Shape& shape, double dp) {
    const Bounds extent = shape.bounds();
    std::array<long long, 3> n{1, 1, 1};
    for (int d = 0; d < shape.dimension(); ++d)
        n[d] = static_cast<long long>(std::floor((extent.hi[d] - extent.lo[d]) / dp + 0.25));
    return n;
}

// The lattice points the shape contains.
struct FluidLattice {
    std::vector<Point> points;
    double top = -1e300;   // the highest corner of the points' cells along up: the free surface
    double bottom = 1e300;  // the lowest: the bed an initial wave's depth is measured from
};

// Rows of the lattice (along x) are filled in parallel, each at its place in the order of a serial fill: a pass
// that asks the shape which points it contains (once each: an STL shape's test is the costly part) and counts them
// per row, a prefix sum, then the fill at the offsets, so the points (and every run from them) do not depend on
// the thread count. A 400M-particle case is some 2.5 x 10^5 rows (NOTES: the case set-up at scale).
FluidLattice fluidLattice(const Shape& shape, double dp, const std::array<double, 3>& up) {
    const int dim = shape.dimension();
    const Bounds extent = shape.bounds();
    const std::array<long long, 3> n = latticeRows(shape, dp);
    const long long rows = n[1] * n[2];
    // Lattice point i of a row at lo + (idx + 1/2) dp (corner -1), or a corner of its cell at lo + (idx + 0 or 1) dp.
    auto at = [&](long long i, long long row, int corner) {
        const long long idx[3] = {i, row % n[1], row / n[1]};
        Point x{0, 0, 0};
        for (int d = 0; d < dim; ++d) x[d] = extent.lo[d] + (idx[d] + (corner < 0 ? 0.5 : double((corner >> d) & 1))) * dp;
        return x;
    };
    auto point = [&](long long i, long long row) { return at(i, row, -1); };
    std::vector<char> inside(std::size_t(rows) * std::size_t(n[0]));
    std::vector<std::size_t> offset(rows + 1, 0);
#pragma omp parallel for schedule(dynamic, 64)
    for (long long row = 0; row < rows; ++row)
        for (long long i = 0; i < n[0]; ++i) {
            const bool in = shape.contains(point(i, row), 0);
            inside[std::size_t(row) * std::size_t(n[0]) + std::size_t(i)] = in;
            offset[row + 1] += in;
        }
    for (long long row = 0; row < rows; ++row) offset[row + 1] += offset[row];
    FluidLattice out;
    out.points.resize(offset[rows]);
    double top = -1e300, bottom = 1e300;
#pragma omp parallel for schedule(dynamic, 64) reduction(max : top) reduction(min : bottom)
    for (long long row = 0; row < rows; ++row) {
        std::size_t next = offset[row];
        for (long long i = 0; i < n[0]; ++i) {
            if (!inside[std::size_t(row) * std::size_t(n[0]) + std::size_t(i)]) continue;
            out.points[next++] = point(i, row);
            for (int corner = 0; corner < (1 << dim); ++corner) {
                const double z = heightAlong(up, at(i, row, corner));
                top = std::max(top, z);
                bottom = std::min(bottom, z);
            }
        }
    }
    out.top = top;
    out.bottom = bottom;
    return out;
}

// The surfaces of a wall's, solid's or body's layers: the shape grown (normals inward: a tank's walls lie
// outside the fluid) or shrunk (outward: a solid's lie inside it) by each layer's offset. A solid thinner than
// its layers gets as many as fit.
std::vector<std::unique_ptr<Shape>> layerShapes(const Shape& shape, const WallLayout& layout, Normals normals) {
    std::vector<std::unique_ptr<Shape>> out;
    for (int l = 0; l < layout.layers; ++l) {
        const double offset = layout.offset + l * layout.spacing;
        std::unique_ptr<Shape> layer = shape.grown(normals == Normals::inward ? offset : -offset);
        if (!layer) break;
        out.push_back(std::move(layer));
    }
    return out;
}

// How far a layer particle at q.x, `offset` behind the shape's surface, lies from that surface along its normal:
// where the ray x + t n crosses the surface (enters a wall's shape, leaves a solid's), by bisection on contains. A
// face gives offset, a box's edge or corner (the summed normal) offset sqrt(2) or sqrt(3), so that x + 2 depth n
// mirrors the particle through the face, edge or corner (boundaries/MdbcWall.H's ghost node). A ray that does not
// cross within sqrt(3) offset (a normal of a sampled mesh off the nearest face) keeps offset.
double depthBehind(const Shape& shape, const BoundaryParticle& q, double offset) {
    if (offset <= 0) return 0;
    const auto at = [&](double t) {
        Point x = q.x;
        for (int d = 0; d < shape.dimension(); ++d) x[d] += t * q.normal[d];
        return shape.contains(x, 0);
    };
    const bool start = at(0);
    double before = 0, after = 1.01 * std::sqrt(3.0) * offset;
    if (at(after) == start) return offset;
    for (int k = 0; k < 50 && after - before > 1e-12 * offset; ++k) {
        const double t = 0.5 * (before + after);
        (at(t) == start ? before : after) = t;
    }
    return 0.5 * (before + after);
}

// A shape's boundary particles, in its layers, appended to the solid particles (body -1: a fixed wall or solid),
// each with its depth behind the shape's surface.
void addSurface(const Shape& shape, const WallLayout& layout, Normals normals, const std::vector<std::string>& open,
                int body, CaseState& s) {
    const std::vector<std::unique_ptr<Shape>> layers = layerShapes(shape, layout, normals);
    for (std::size_t l = 0; l < layers.size(); ++l) {
        const std::vector<BoundaryParticle> layer = layers[l]->surface(layout.spacing, normals, open);
        std::vector<double> depth(layer.size());
        const double offset = layout.offset + l * layout.spacing;
#pragma omp parallel for schedule(dynamic, 256)
        for (std::size_t k = 0; k < layer.size(); ++k) depth[k] = depthBehind(shape, layer[k], offset);
        for (std::size_t k = 0; k < layer.size(); ++k) {
            for (int d = 0; d < shape.dimension(); ++d) {
                s.solidPosition[d].push_back(layer[k].x[d]);
                s.solidNormal[d].push_back(layer[k].normal[d]);
            }
            s.solidBody.push_back(body);
            s.solidDepth.push_back(depth[k]);
        }
    }
}

// The layers of the case's boundary kind: system/sphSchemes's `boundary` (its table: boundaries/Boundaries.H);
// a case without sphSchemes yet gets the default kind's.
WallLayout readWallLayout(const std::string& caseDir, PhysicsParameters& p) {
    if (std::ifstream(caseDir + "/system/sphSchemes")) readSchemes(caseDir, p);
    return wallLayoutOf(p.boundary, p);
}

// The extent of a shape's layers: the shape itself, or its outermost layer for a tank's walls.
Bounds layeredBounds(const Shape& shape, const WallLayout& layout, Normals normals) {
    if (normals == Normals::outward || layout.layers == 0) return shape.bounds();
    return shape.grown(layout.offset + (layout.layers - 1) * layout.spacing)->bounds();
}

// A fluid block, wall or solid named `name` (its `role` in messages): its shape, checked to lie in the domain
// (a tank's walls with their layers too: `layers`), and its open faces where the role has them.
CaseLayout::Part readPart(const Dictionary& dict, const std::string& name, const std::string& role, int dim,
                          const Bounds& domain, bool hasOpenFaces, const WallLayout* layers = nullptr,
                          const std::string& boundary = "", std::vector<std::string> own = {}) {
    if (hasOpenFaces) own.push_back("open");
    std::unique_ptr<Shape> shape = readShape(dict, dim, own);
    if (!domain.contains(shape->bounds(), dim, 1e-12))
        dict.fail(extentKey(dict, "max"), role + " '" + name + "' lies (partly) outside the domain");
    if (layers && !domain.contains(layeredBounds(*shape, *layers, Normals::inward), dim, 1e-12))
        dict.fail(extentKey(dict, "max"), role + " '" + name + "': its " + std::to_string(layers->layers) + " layers of " +
                                              boundary + " boundary particles reach " +
                                              std::to_string(layers->offset + (layers->layers - 1) * layers->spacing) +
                                              " m beyond it, outside the domain: grow `domain`");
    std::vector<std::string> open = hasOpenFaces ? shape->openFaces(dict) : std::vector<std::string>{};
    return {name, std::move(shape), std::move(open), std::nullopt};
}

// The long-wave velocity under a solitary wave of elevation eta(x - c t) on depth d, at x above the bed at `bed`:
// horizontal u = c eta / (d + eta), uniform over the depth (the flux c eta carries the wave), vertical growing
// linearly from the bed to the surface's, w = -c d eta' (y - bed) / (d + eta)^2 (continuity with that u).
std::array<double, 2> waveVelocity(const SolitaryWave& wave, double bed, const Point& x) {
    const double eta = wave.elevation(x[0]), h = wave.depth + eta, c = wave.speed();
    const double step = 1e-4 / wave.inverseLength();
    const double slope = (wave.elevation(x[0] + step) - wave.elevation(x[0] - step)) / (2 * step);
    return {c * eta / h, -c * wave.depth * slope * (x[1] - bed) / (h * h)};
}

// A fluid block's `solitaryWave { depth d; amplitude a; crest x0; theory firstOrder|thirdOrder; }`: still water of
// depth d from the block's bottom, the wave's crest at x0, running towards +x. 2D with gravity along -y; the block
// must reach the crest (its top at least d + a above its bottom), so that the lattice holds the whole wave.
SolitaryWave readInitialWave(const Dictionary& block, const std::string& name, const Shape& shape, const PhysicsParameters& p) {
    const Dictionary& w = block.subDict("solitaryWave");
    w.checkKeys({"depth", "amplitude", "crest", "theory"});
    const std::array<double, 3> up = p.up();
    if (p.dimension != 2 || up[1] < 1 - 1e-12)
        w.fail("depth", "an initial solitary wave needs a 2D case with gravity along -y (fluid block '" + name + "')");
    SolitaryWave wave;
    wave.depth = w.positiveScalar("depth");
    wave.amplitude = w.positiveScalar("amplitude");
    wave.crest = w.scalar("crest");
    wave.gravity = p.gravityMagnitude();
    wave.theory = w.word("theory", {"firstOrder", "thirdOrder"}, "firstOrder") == "thirdOrder" ? SolitaryWaveTheory::thirdOrder
                                                                                              : SolitaryWaveTheory::firstOrder;
    const Bounds b = shape.bounds();
    if (b.hi[1] - b.lo[1] < wave.depth + wave.amplitude - 1e-12)
        block.fail(extentKey(block, "max"), "fluid block '" + name + "' is " + std::to_string(b.hi[1] - b.lo[1]) +
                                               " m high; its solitary wave's crest needs depth + amplitude = " +
                                               std::to_string(wave.depth + wave.amplitude) + " m");
    return wave;
}

} // namespace

CaseLayout readCaseLayout(const std::string& caseDir, double dpOverride) {
    CaseLayout layout;
    layout.path = caseDir + "/system/sphMakeCaseDict";
    const Dictionary dict = Dictionary::readFile(layout.path);
    dict.checkKeys({"dimension", "dp", "hOverDp", "boundarySpacing", "domain", "fluid", "walls", "solids", "bodies"});
    PhysicsParameters& p = layout.parameters;
    const long dimension = dict.integer("dimension");   // checked before it is narrowed: 2^32 + 2 is not 2
    if (dimension != 2 && dimension != 3) dict.fail("dimension", "expected 2 or 3, got " + std::to_string(dimension));
    const int dim = static_cast<int>(dimension);
    p.dimension = dim;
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
    layout.wallLayout = readWallLayout(caseDir, p);
    p.solidSpacing = layout.wallLayout.spacing;
    const double g = p.gravityMagnitude();
    const std::array<double, 3> up = p.up();

    if (dict.found("bodies")) {
        const Dictionary& bodies = dict.subDict("bodies");
        for (const std::string& name : bodies.keys()) {
            const Dictionary& b = bodies.subDict(name);
            std::unique_ptr<Shape> shape = readShape(b, dim, {"open", "motion", "A", "depth", "bottom", "clearance"});
            if (!domain.contains(shape->bounds(), dim, 0))
                b.fail(extentKey(b, "min"), "body '" + name + "' reaches outside the domain");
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
                b.fail(extentKey(b, "min"), "the body's bottom must start below the still-water level (0 < Y < depth), got Y = " +
                                  std::to_string(m.initialHeight));
            p.bodies.push_back(m);
            std::vector<std::string> open = shape->openFaces(b);
            layout.bodies.push_back({name, std::move(shape), std::move(open)});
        }
    }

    const Dictionary& fluid = dict.subDict("fluid");
    layout.fluidLine = fluid.line();
    for (const std::string& name : fluid.keys()) {
        const Dictionary& block = fluid.subDict(name);
        CaseLayout::Part part = readPart(block, name, "fluid block", dim, domain, false, nullptr, "", {"solitaryWave"});
        if (block.found("solitaryWave")) part.wave = readInitialWave(block, name, *part.shape, p);
        layout.fluid.push_back(std::move(part));
    }

    if (dict.found("walls")) {
        const Dictionary& walls = dict.subDict("walls");
        for (const std::string& name : walls.keys()) {
            layout.walls.push_back(readPart(walls.subDict(name), name, "wall", dim, domain, true, &layout.wallLayout, p.boundary));
        }
    }

    if (dict.found("solids")) {
        const Dictionary& solids = dict.subDict("solids");
        for (const std::string& name : solids.keys()) {
            const Dictionary& d = solids.subDict(name);
            CaseLayout::Part solid = readPart(d, name, "solid", dim, domain, true);
            // A solid standing in the tank may touch its walls (rest on the floor), not cut through them.
            for (const CaseLayout::Part& wall : layout.walls)
                for (const BoundaryParticle& q : wall.shape->surface(p.dp, Normals::inward, wall.open))
                    if (solid.shape->contains(q.x, -1e-9 * p.dp))
                        d.fail("type", "solid '" + name + "' cuts wall '" + wall.name + "' (at " + pointText(q.x, dim) +
                                           "): a solid stands inside the tank; make the tank's shape the wall");
            layout.solids.push_back(std::move(solid));
        }
    }
    return layout;
}

namespace {

FatalError noFluid(const CaseLayout& layout, const std::string& why) {
    return FatalError(where(layout.path, layout.fluidLine) + "no fluid particles: every fluid block is empty at dp = " +
                      std::to_string(layout.parameters.dp) + why);
}

} // namespace

MadeCase makeCase(const std::string& caseDir, double dpOverride) {
    const CaseLayout layout = readCaseLayout(caseDir, dpOverride);
    MadeCase made;
    PhysicsParameters& p = made.parameters;
    p = layout.parameters;
    CaseState& s = made.state;
    const int dim = s.dimension = p.dimension;
    const double g = p.gravityMagnitude();
    const std::array<double, 3> up = p.up();

    // Fluid blocks on the lattice lo + (i + 1/2) dp over each block's bounds, hydrostatic from the block's top;
    // fluid inside a body (or within dp/2 of its surface) is left out, and inside a solid (a lattice point dp/2
    // from its surface stays: the fluid continues the solid's layers' lattice).
    const Tait<double> eos(p.rho0, p.P0, p.gamma, p.chi);
    for (const CaseLayout::Part& block : layout.fluid) {
        const FluidLattice lattice = fluidLattice(*block.shape, p.dp, up);
        const long long m = static_cast<long long>(lattice.points.size());
        // Which points stay and their densities, in parallel; then appended in the lattice's order.
        std::vector<char> keep(m);
        std::vector<double> density(m);
        long long inSolids = 0;
#pragma omp parallel for schedule(dynamic, 4096) reduction(+ : inSolids)
        for (long long q = 0; q < m; ++q) {
            const Point& x = lattice.points[q];
            bool covered = false;
            for (const CaseLayout::Part& b : layout.bodies) covered = covered || b.shape->contains(x, 0.5 * p.dp);
            bool solid = false;
            for (const CaseLayout::Part& b : layout.solids) solid = solid || b.shape->contains(x, 0.5 * p.dp * (1 - 1e-6));
            inSolids += solid;
            // A wave's block keeps the points below its surface, each hydrostatic from the surface above it.
            const double top = block.wave ? lattice.bottom + block.wave->depth + block.wave->elevation(x[0]) : lattice.top;
            keep[q] = !covered && !solid && (!block.wave || heightAlong(up, x) < top);
            density[q] = eos.density(p.chi + p.rho0 * g * (top - heightAlong(up, x)));
        }
        const std::size_t before = s.fluidCount();
        const std::size_t kept = before + static_cast<std::size_t>(std::count(keep.begin(), keep.end(), char(1)));
        for (int d = 0; d < dim; ++d) {
            s.position[d].reserve(kept);
            s.velocity[d].resize(kept, 0.0);
        }
        s.density.reserve(kept);
        for (long long q = 0; q < m; ++q) {
            if (!keep[q]) continue;
            if (!std::isfinite(density[q])) {
                const Dictionary properties = Dictionary::readFile(caseDir + "/constant/fluidProperties");
                properties.fail("gravity", "the hydrostatic pressure rho0 |g| depth in fluid block '" + block.name +
                                               "' overflows the equation of state (|g| = " + std::to_string(g) + ")");
            }
            for (int d = 0; d < dim; ++d) s.position[d].push_back(lattice.points[q][d]);
            s.density.push_back(density[q]);
            if (block.wave) {
                const std::size_t i = s.position[0].size() - 1;
                const std::array<double, 2> u = waveVelocity(*block.wave, lattice.bottom, lattice.points[q]);
                s.velocity[0][i] = u[0];
                s.velocity[1][i] = u[1];
            }
        }
        if (m > 0 && inSolids == m)
            throw FatalError(where(layout.path, layout.fluidLine) + "fluid block '" + block.name +
                             "' lies wholly inside the solids");
    }
    // Still-water level and depth for the wall force scaling: the highest fluid top and the fluid's
    // vertical extent (a wave's block: its still level, not its crest).
    double lowest = 1e300;
    p.stillWaterLevel = -1e300;
    for (std::size_t i = 0; i < s.fluidCount(); ++i) {
        Point x{0, 0, 0};
        for (int d = 0; d < dim; ++d) x[d] = s.position[d][i];
        lowest = std::min(lowest, heightAlong(up, x) - 0.5 * p.dp);
        p.stillWaterLevel = std::max(p.stillWaterLevel, heightAlong(up, x) + 0.5 * p.dp);
    }
    for (const CaseLayout::Part& block : layout.fluid)
        if (block.wave) p.stillWaterLevel = std::min(p.stillWaterLevel, lowest + block.wave->depth);
    p.stillWaterDepth = p.stillWaterLevel - lowest;
    if (s.fluidCount() == 0) throw noFluid(layout, " (or covered by a body)");

    // Each wall's and solid's particles together, ids from the fluid count on: a patch is a range of ids.
    p.patches.clear();
    auto addPatch = [&](const CaseLayout::Part& part, const char* type, Normals normals) {
        const std::size_t first = s.solidCount();
        addSurface(*part.shape, layout.wallLayout, normals, part.open, -1, s);
        p.patches.push_back({part.name, type, static_cast<long long>(s.fluidCount() + first),
                             static_cast<long long>(s.solidCount() - first)});
    };
    for (const CaseLayout::Part& wall : layout.walls) addPatch(wall, "wall", Normals::inward);
    for (const CaseLayout::Part& solid : layout.solids) addPatch(solid, "solid", Normals::outward);
    made.wallParticles = s.solidCount();
    for (std::size_t b = 0; b < layout.bodies.size(); ++b) {
        addSurface(*layout.bodies[b].shape, layout.wallLayout, Normals::outward, layout.bodies[b].open, static_cast<int>(b), s);
        s.bodyHeight.push_back(p.bodies[b].initialHeight);
    }
    made.bodyParticles = s.solidCount() - made.wallParticles;

    const int nf = static_cast<int>(s.fluidCount());
    for (int i = 0; i < nf; ++i) s.fluidId.push_back(i);
    for (std::size_t k = 0; k < s.solidCount(); ++k) s.solidId.push_back(nf + static_cast<int>(k));
    s.precisionBytes = 8;
    return made;
}

namespace {

// A surface's boundary particles at spacing db, sampled at a spacing coarse enough for about a million of
// them and scaled by the count's db^(1 - dim): exact for any ordinary db, and an absurd one is never sampled.
double surfaceParticles(const Shape& shape, double db, const std::vector<std::string>& open) {
    const int dim = shape.dimension();
    const Bounds b = shape.bounds();
    double area = 0;   // of the bounds' faces, in units of db^(dim - 1)
    for (int d = 0; d < dim; ++d) {
        double face = 2;
        for (int e = 0; e < dim; ++e)
            if (e != d) face *= (b.hi[e] - b.lo[e]) / db;
        area += face;
    }
    const double coarse = db * std::max(1.0, std::pow(area / 1e6, 1.0 / (dim - 1)));
    return std::round(shape.surface(coarse, Normals::inward, open).size() * std::pow(coarse / db, dim - 1));
}

} // namespace

CaseEstimate estimateCase(const std::string& caseDir, double dpOverride) {
    const CaseLayout layout = readCaseLayout(caseDir, dpOverride);
    CaseEstimate e;
    PhysicsParameters& p = e.parameters;
    p = layout.parameters;
    const std::array<double, 3> up = p.up();
    // The still water spans the blocks' lattices (what makeCase measures from the points, for boxes).
    double lowest = 1e300;
    p.stillWaterLevel = -1e300;
    for (const CaseLayout::Part& block : layout.fluid) {
        const std::array<long long, 3> n = latticeRows(*block.shape, p.dp);
        const Point lo = block.shape->bounds().lo;
        double points = 1;
        for (int d = 0; d < p.dimension; ++d) points *= double(n[d]);
        e.fluidBlocks.emplace_back(block.name, points);
        e.fluid += points;
        for (int corner = 0; corner < (1 << p.dimension); ++corner) {
            Point c = lo;
            for (int d = 0; d < p.dimension; ++d) c[d] += ((corner >> d) & 1) * n[d] * p.dp;
            lowest = std::min(lowest, heightAlong(up, c));
            p.stillWaterLevel = std::max(p.stillWaterLevel, heightAlong(up, c));
        }
    }
    p.stillWaterDepth = p.stillWaterLevel - lowest;
    if (e.fluid == 0) throw noFluid(layout, "");
    // Each layer's surface.
    auto layered = [&](const CaseLayout::Part& part, Normals normals) {
        double count = 0;
        for (const std::unique_ptr<Shape>& layer : layerShapes(*part.shape, layout.wallLayout, normals))
            count += surfaceParticles(*layer, p.solidSpacing, part.open);
        return count;
    };
    for (const CaseLayout::Part& wall : layout.walls) e.wallParticles += layered(wall, Normals::inward);
    for (const CaseLayout::Part& solid : layout.solids) e.wallParticles += layered(solid, Normals::outward);
    for (const CaseLayout::Part& body : layout.bodies) e.bodyParticles += layered(body, Normals::outward);
    return e;
}

void writeInitialCase(const std::string& caseDir, const MadeCase& made) {
    PhysicsParameters p = made.parameters;
    readSchemes(caseDir, p);  // checked now, so a bad sphSchemes is reported before anything is written
    writeParticleProperties(caseDir, p, made.state);
    writeParticleTime(caseDir, made.state, p);
    writeSeries(caseDir);
}

} // namespace sph
