#include "caseio/StateFile.H"
#include <cstdint>
#include <cstring>
#include <fstream>
#include <vector>
#include "core/FatalError.H"

namespace sph {

namespace {

// The scripts read this format through etc/python/sphState.py: a change here is made there too
// (tests/unit/testStateReader.C fails while the two disagree).
constexpr char magic[8] = {'S', 'P', 'H', 'S', 'T', 'A', 'T', 'E'};
// Version 2: positions are always double (a float run's positions carry their rounding remainders,
// integrators/RungeKutta2.H); velocity and density in the run's precision.
constexpr std::uint32_t formatVersion = 2;

struct Header {
    char magic[8];
    std::uint32_t version, dimension, precisionBytes, bodies;
    std::uint64_t fluid, solid;
    double time, previousDeltaT;
    std::int64_t step;
    std::uint64_t payloadBytes, checksum;
};

// FNV-1a: cheap, and enough to catch a truncated or overwritten payload.
std::uint64_t fnv1a(const std::vector<char>& bytes) {
    std::uint64_t h = 1469598103934665603ull;
    for (char c : bytes) {
        h ^= static_cast<unsigned char>(c);
        h *= 1099511628211ull;
    }
    return h;
}

class Payload {
public:
    template <class T>
    void put(const std::vector<T>& v) {
        const char* p = reinterpret_cast<const char*>(v.data());
        bytes.insert(bytes.end(), p, p + v.size() * sizeof(T));
    }
    void putReal(const std::vector<double>& v, int precisionBytes) {
        if (precisionBytes == 4) put(std::vector<float>(v.begin(), v.end()));
        else put(v);
    }
    std::vector<char> bytes;
};

class Reader {
public:
    Reader(const std::vector<char>& b, const std::string& path) : bytes(b), path(path) {}
    template <class T>
    std::vector<T> get(std::size_t n) {
        if (offset + n * sizeof(T) > bytes.size()) throw FatalError(where(path, 0) + "particle file is truncated");
        std::vector<T> v(n);
        if (n) std::memcpy(v.data(), bytes.data() + offset, n * sizeof(T));
        offset += n * sizeof(T);
        return v;
    }
    std::vector<double> getReal(std::size_t n, int precisionBytes) {
        if (precisionBytes == 4) {
            const std::vector<float> f = get<float>(n);
            return std::vector<double>(f.begin(), f.end());
        }
        return get<double>(n);
    }
    const std::vector<char>& bytes;
    const std::string& path;
    std::size_t offset = 0;
};

// What writeStateFile puts after the header: fluid positions (double), velocity and density (the run's
// precision) and ids; solid positions and normals (double), body index and id; the bodies' heights.
std::uint64_t payloadSize(std::uint64_t dim, std::uint64_t prec, std::uint64_t fluid, std::uint64_t solid, std::uint64_t bodies) {
    return fluid * (dim * 8 + dim * prec + prec + 4) + solid * (2 * dim * 8 + 8) + bodies * 8;
}

} // namespace

double stateFileBytes(int dimension, int precisionBytes, double fluid, double solid, double bodies) {
    const std::uint64_t dim = dimension, prec = precisionBytes;
    return sizeof(Header) + fluid * payloadSize(dim, prec, 1, 0, 0) + solid * payloadSize(dim, prec, 0, 1, 0) +
           bodies * payloadSize(dim, prec, 0, 0, 1);
}

void writeStateFile(const std::string& path, const CaseState& s) {
    const int dim = s.dimension, prec = s.precisionBytes;
    Payload p;
    for (int d = 0; d < dim; ++d) p.put(s.position[d]);
    for (int d = 0; d < dim; ++d) p.putReal(s.velocity[d], prec);
    p.putReal(s.density, prec);
    p.put(s.fluidId);
    for (int d = 0; d < dim; ++d) p.put(s.solidPosition[d]);
    for (int d = 0; d < dim; ++d) p.put(s.solidNormal[d]);
    p.put(s.solidBody);
    p.put(s.solidId);
    p.put(s.bodyHeight);

    Header h{};
    std::memcpy(h.magic, magic, sizeof magic);
    h.version = formatVersion;
    h.dimension = dim;
    h.precisionBytes = prec;
    h.bodies = static_cast<std::uint32_t>(s.bodyHeight.size());
    h.fluid = s.fluidCount();
    h.solid = s.solidCount();
    h.time = s.time;
    h.previousDeltaT = s.previousDeltaT;
    h.step = s.step;
    h.payloadBytes = p.bytes.size();
    h.checksum = fnv1a(p.bytes);

    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(&h), sizeof h);
    out.write(p.bytes.data(), static_cast<std::streamsize>(p.bytes.size()));
    out.close();
    if (!out) throw FatalError(where(path, 0) + "cannot write particle file");
}

CaseState readStateFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw FatalError(where(path, 0) + "cannot open particle file");
    Header h{};
    in.read(reinterpret_cast<char*>(&h), sizeof h);
    if (!in || std::memcmp(h.magic, magic, sizeof magic) != 0)
        throw FatalError(where(path, 0) + "not a particle file (bad or missing header)");
    if (h.version != formatVersion)
        throw FatalError(where(path, 0) + "particle file format version " + std::to_string(h.version) +
                         "; this build reads version " + std::to_string(formatVersion));
    if ((h.dimension != 2 && h.dimension != 3) || (h.precisionBytes != 4 && h.precisionBytes != 8))
        throw FatalError(where(path, 0) + "corrupt particle file header (dimension " + std::to_string(h.dimension) +
                         ", precision " + std::to_string(h.precisionBytes) + " bytes)");
    const std::uint64_t dim = h.dimension, prec = h.precisionBytes;
    if (h.payloadBytes != payloadSize(dim, prec, h.fluid, h.solid, h.bodies))
        throw FatalError(where(path, 0) + "corrupt particle file header (payload size does not match the counts)");
    std::vector<char> bytes(h.payloadBytes);
    in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (static_cast<std::uint64_t>(in.gcount()) != h.payloadBytes)
        throw FatalError(where(path, 0) + "particle file is truncated: " + std::to_string(in.gcount()) + " of " +
                         std::to_string(h.payloadBytes) + " payload bytes");
    if (fnv1a(bytes) != h.checksum) throw FatalError(where(path, 0) + "particle file is corrupt (checksum mismatch)");

    CaseState s;
    s.dimension = h.dimension;
    s.precisionBytes = h.precisionBytes;
    s.time = h.time;
    s.previousDeltaT = h.previousDeltaT;
    s.step = h.step;
    Reader r(bytes, path);
    for (std::uint64_t d = 0; d < dim; ++d) s.position[d] = r.getReal(h.fluid, 8);
    for (std::uint64_t d = 0; d < dim; ++d) s.velocity[d] = r.getReal(h.fluid, prec);
    s.density = r.getReal(h.fluid, prec);
    s.fluidId = r.get<int>(h.fluid);
    for (std::uint64_t d = 0; d < dim; ++d) s.solidPosition[d] = r.get<double>(h.solid);
    for (std::uint64_t d = 0; d < dim; ++d) s.solidNormal[d] = r.get<double>(h.solid);
    s.solidBody = r.get<int>(h.solid);
    s.solidId = r.get<int>(h.solid);
    s.bodyHeight = r.get<double>(h.bodies);
    return s;
}

} // namespace sph
