#include "caseio/StateFile.H"
#include <algorithm>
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
// integrators/RungeKutta2.H); velocity and density in the run's precision. Version 3 adds each solid particle's
// depth behind its surface (CaseState::solidDepth); a version 2 file reads with every depth 0.
constexpr std::uint32_t formatVersion = 3, depthlessVersion = 2;

struct Header {
    char magic[8];
    std::uint32_t version, dimension, precisionBytes, bodies;
    std::uint64_t fluid, solid;
    double time, previousDeltaT;
    std::int64_t step;
    std::uint64_t payloadBytes, checksum;
};

// FNV-1a: cheap, and enough to catch a truncated or overwritten payload (its offset basis is this format's own,
// not FNV's; etc/python/sphState.py uses the same).
constexpr std::uint64_t fnvBasis = 1469598103934665603ull;
std::uint64_t fnv1a(std::uint64_t h, const char* bytes, std::size_t n) {
    for (std::size_t k = 0; k < n; ++k) {
        h ^= static_cast<unsigned char>(bytes[k]);
        h *= 1099511628211ull;
    }
    return h;
}

// Writes the payload's arrays straight to the file as it hashes them: no copy of the whole payload in memory (at
// 1.2M particles building that 72 MB buffer took 0.7 s of fresh pages here; a 400M-particle case's is 20 GB).
class PayloadWriter {
public:
    explicit PayloadWriter(std::ofstream& out) : out_(out) {}
    template <class T>
    void put(const std::vector<T>& v) {
        write(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
    }
    void putReal(const std::vector<double>& v, int precisionBytes) {
        if (precisionBytes != 4) return put(v);
        float chunk[4096];
        for (std::size_t first = 0; first < v.size(); first += 4096) {
            const std::size_t n = std::min<std::size_t>(4096, v.size() - first);
            for (std::size_t k = 0; k < n; ++k) chunk[k] = static_cast<float>(v[first + k]);
            write(reinterpret_cast<const char*>(chunk), n * sizeof(float));
        }
    }
    std::uint64_t checksum = fnvBasis, bytes = 0;

private:
    void write(const char* p, std::size_t n) {
        checksum = fnv1a(checksum, p, n);
        out_.write(p, static_cast<std::streamsize>(n));
        bytes += n;
    }
    std::ofstream& out_;
};

// Reads the payload's arrays straight from the file into the state's vectors, hashing as it goes (the mirror of
// PayloadWriter: no second copy of a payload that is 20 GB at 400M particles). The checksum is compared once the
// whole payload is in, before the state is handed out.
class PayloadReader {
public:
    PayloadReader(std::ifstream& in, const std::string& path, std::uint64_t payloadBytes)
        : in_(in), path_(path), left_(payloadBytes) {}
    template <class T>
    std::vector<T> get(std::size_t n) {
        std::vector<T> v(n);
        read(reinterpret_cast<char*>(v.data()), n * sizeof(T));
        return v;
    }
    std::vector<double> getReal(std::size_t n, int precisionBytes) {
        if (precisionBytes != 4) return get<double>(n);
        std::vector<double> v(n);
        float chunk[4096];
        for (std::size_t first = 0; first < n; first += 4096) {
            const std::size_t m = std::min<std::size_t>(4096, n - first);
            read(reinterpret_cast<char*>(chunk), m * sizeof(float));
            std::copy(chunk, chunk + m, v.begin() + static_cast<std::ptrdiff_t>(first));
        }
        return v;
    }
    std::uint64_t checksum = fnvBasis;

private:
    void read(char* p, std::size_t n) {
        if (n > left_) throw FatalError(where(path_, 0) + "particle file is truncated");
        in_.read(p, static_cast<std::streamsize>(n));
        const std::uint64_t got = static_cast<std::uint64_t>(in_.gcount());
        if (got != n) throw FatalError(where(path_, 0) + "particle file is truncated: " + std::to_string(done_ + got) + " of " +
                                       std::to_string(done_ + left_) + " payload bytes");
        checksum = fnv1a(checksum, p, n);
        left_ -= n;
        done_ += n;
    }
    std::ifstream& in_;
    const std::string& path_;
    std::uint64_t left_, done_ = 0;
};

// What writeStateFile puts after the header: fluid positions (double), velocity and density (the run's
// precision) and ids; solid positions and normals (double), body index and id, depth (double, from version 3); the
// bodies' heights.
std::uint64_t payloadSize(std::uint64_t dim, std::uint64_t prec, std::uint64_t fluid, std::uint64_t solid, std::uint64_t bodies,
                          std::uint32_t version = formatVersion) {
    return fluid * (dim * 8 + dim * prec + prec + 4) + solid * (2 * dim * 8 + 8 + (version > depthlessVersion ? 8 : 0)) + bodies * 8;
}

} // namespace

double stateFileBytes(int dimension, int precisionBytes, double fluid, double solid, double bodies) {
    const std::uint64_t dim = dimension, prec = precisionBytes;
    return sizeof(Header) + fluid * payloadSize(dim, prec, 1, 0, 0) + solid * payloadSize(dim, prec, 0, 1, 0) +
           bodies * payloadSize(dim, prec, 0, 0, 1);
}

void writeStateFile(const std::string& path, const CaseState& s) {
    const int dim = s.dimension, prec = s.precisionBytes;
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
    h.payloadBytes = payloadSize(dim, prec, h.fluid, h.solid, h.bodies);

    // The header goes first with the checksum still open, and again once the payload is written and hashed.
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(&h), sizeof h);
    PayloadWriter p(out);
    for (int d = 0; d < dim; ++d) p.put(s.position[d]);
    for (int d = 0; d < dim; ++d) p.putReal(s.velocity[d], prec);
    p.putReal(s.density, prec);
    p.put(s.fluidId);
    for (int d = 0; d < dim; ++d) p.put(s.solidPosition[d]);
    for (int d = 0; d < dim; ++d) p.put(s.solidNormal[d]);
    p.put(s.solidBody);
    p.put(s.solidId);
    p.put(s.solidDepth.empty() ? std::vector<double>(s.solidCount(), 0.0) : s.solidDepth);
    p.put(s.bodyHeight);
    if (p.bytes != h.payloadBytes)
        throw FatalError(where(path, 0) + "particle arrays of unequal lengths (" + std::to_string(p.bytes) + " bytes, " +
                         std::to_string(h.payloadBytes) + " expected): not written");
    h.checksum = p.checksum;
    out.seekp(0);
    out.write(reinterpret_cast<const char*>(&h), sizeof h);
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
    if (h.version != formatVersion && h.version != depthlessVersion)
        throw FatalError(where(path, 0) + "particle file format version " + std::to_string(h.version) +
                         "; this build reads versions " + std::to_string(depthlessVersion) + " and " + std::to_string(formatVersion));
    if ((h.dimension != 2 && h.dimension != 3) || (h.precisionBytes != 4 && h.precisionBytes != 8))
        throw FatalError(where(path, 0) + "corrupt particle file header (dimension " + std::to_string(h.dimension) +
                         ", precision " + std::to_string(h.precisionBytes) + " bytes)");
    const std::uint64_t dim = h.dimension, prec = h.precisionBytes;
    if (h.payloadBytes != payloadSize(dim, prec, h.fluid, h.solid, h.bodies, h.version))
        throw FatalError(where(path, 0) + "corrupt particle file header (payload size does not match the counts)");
    CaseState s;
    s.dimension = h.dimension;
    s.precisionBytes = h.precisionBytes;
    s.time = h.time;
    s.previousDeltaT = h.previousDeltaT;
    s.step = h.step;
    PayloadReader r(in, path, h.payloadBytes);
    for (std::uint64_t d = 0; d < dim; ++d) s.position[d] = r.getReal(h.fluid, 8);
    for (std::uint64_t d = 0; d < dim; ++d) s.velocity[d] = r.getReal(h.fluid, prec);
    s.density = r.getReal(h.fluid, prec);
    s.fluidId = r.get<int>(h.fluid);
    for (std::uint64_t d = 0; d < dim; ++d) s.solidPosition[d] = r.get<double>(h.solid);
    for (std::uint64_t d = 0; d < dim; ++d) s.solidNormal[d] = r.get<double>(h.solid);
    s.solidBody = r.get<int>(h.solid);
    s.solidId = r.get<int>(h.solid);
    s.solidDepth = h.version > depthlessVersion ? r.get<double>(h.solid) : std::vector<double>(h.solid, 0.0);
    s.bodyHeight = r.get<double>(h.bodies);
    if (r.checksum != h.checksum) throw FatalError(where(path, 0) + "particle file is corrupt (checksum mismatch)");
    return s;
}

} // namespace sph
