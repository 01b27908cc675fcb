// sphScatterCost: would evaluating each pair once pay for the scatter it needs? (issue 20's lever "each pair
// evaluated once with an order-fixed accumulation"; NOTES, "Each pair once: what the scatter costs").
//
// Particles on a jittered cubic lattice of side^3, numbered x fastest (the order the cell sort leaves a lattice
// in), h/dp 1.3 as the tutorials, and each particle's neighbours the lattice offsets within the support 2h = 2.6 dp
// (fixed offsets: no cell rows and no candidate tests, which both schemes need and NOTES measures). The pair terms are
// the weakly-compressible ones (cubic-spline gradient, continuity, pressure and artificial viscosity: a pair's 4
// sums for each side). Timed, one launch after another on the device:
//   full         each particle all its neighbours, a pair's terms added to its own sums only (the solver's scheme)
//   half         the half of the offsets that lead to a later particle, its own sums only: what pair-once would cost
//                with a free scatter (its sums are wrong, it is the bound)
//   half, earlier the other half (the offsets to earlier particles), the same way: whether the direction matters
//   half + f32   and the partner's 4 sums by float atomics (the order of the additions varies: not reproducible)
//   half + f32x4 the same by sm_90's float4 atomicAdd (one vector atomic a pair)
//   half + i64   by 64-bit fixed-point integer atomics, reproducible (integer addition is associative), with the
//                pass that turns the sums back into floats
//   half + i32   the same in 32 bits (2^20 a unit here: a solver would need each sum's scale, from the step before)
// Each atomic variant's sums are checked against full's (they are the same sums in another order).
// Usage: sphScatterCost [side ...] (default 100 159: 1M and 4M particles). Prints a table and a CSV (stdout).
#include <cuda_runtime.h>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

namespace {

#define CHECK(call)                                                                                    \
    do {                                                                                               \
        cudaError_t e = (call);                                                                        \
        if (e != cudaSuccess) {                                                                        \
            std::fprintf(stderr, "sphScatterCost: %s: %s\n", #call, cudaGetErrorString(e));            \
            std::exit(1);                                                                              \
        }                                                                                              \
    } while (0)

constexpr float dp = 1.0f, h = 1.3f, support = 2.0f * h;
constexpr int maxOffsets = 128;
__constant__ int3 offsets[maxOffsets];

struct Lattice {
    int side;
    const float4* xRho;   // position, density
    const float4* uP;     // velocity, pressure
};

// j's index for offset o of particle i at lattice coordinates (x, y, z), or -1 outside the lattice.
__device__ __forceinline__ int neighbour(const Lattice& l, int x, int y, int z, int o) {
    const int3 d = offsets[o];
    const int a = x + d.x, b = y + d.y, c = z + d.z;
    if (a < 0 || a >= l.side || b < 0 || b >= l.side || c < 0 || c >= l.side) return -1;
    return a + l.side * (b + l.side * c);
}

struct Sums {
    float density = 0, ax = 0, ay = 0, az = 0;
};

// The pair terms (the solver's FluidPair with a cubic spline and artificial viscosity, in one function): adds to i's
// sums, and returns in toJ what j's would get (continuity's term with i's volume, the opposite acceleration).
template <bool forJ>
__device__ __forceinline__ bool pairTerms(float4 xi, float4 ui, float4 xj, float4 uj, Sums& si, Sums& toJ) {
    const float rx = xi.x - xj.x, ry = xi.y - xj.y, rz = xi.z - xj.z;
    const float r2 = rx * rx + ry * ry + rz * rz;
    if (!(r2 < support * support)) return false;
    const float invH = 1.0f / h, r = sqrtf(r2), q = r * invH;
    const float sigma = 1.0f / (3.14159265f * h * h * h);
    // grad W = r F: dW/dr / r
    const float F = q < 1.0f ? sigma * invH * invH * (-3.0f + 2.25f * q) : -0.75f * sigma * invH * (2.0f - q) * (2.0f - q) / r;
    const float ux = ui.x - uj.x, uy = ui.y - uj.y, uz = ui.z - uj.z;
    const float ur = ux * rx + uy * ry + uz * rz;
    const float invRhoI = 1.0f / xi.w, invRhoJ = 1.0f / xj.w, mass = 1.0f;
    si.density += ur * mass * F * invRhoJ;
    float coefficient = (ui.w + uj.w) * invRhoI * invRhoJ;
    if (ur < 0.0f) {
        const float mu = h * ur / (r2 + 0.01f * h * h);
        coefficient += -0.1f * 10.0f * mu * 2.0f / (xi.w + xj.w);
    }
    const float g = mass * coefficient * F;
    si.ax -= g * rx;
    si.ay -= g * ry;
    si.az -= g * rz;
    if (forJ) {
        toJ.density = ur * mass * F * invRhoI;
        toJ.ax = g * rx;
        toJ.ay = g * ry;
        toJ.az = g * rz;
    }
    return true;
}

__device__ __forceinline__ void decode(int i, int side, int& x, int& y, int& z) {
    x = i % side;
    y = (i / side) % side;
    z = i / (side * side);
}

enum Scatter { none, f32, f32x4, i64, i32 };
constexpr double fixedScale = 4294967296.0;   // 2^32 a unit: the benchmark's sums are of order 1
constexpr double fixedScale32 = 1048576.0;    // 2^20

template <Scatter scatter>
__device__ __forceinline__ void add(int j, const Sums& v, float* d, float* ax, float* ay, float* az, float4* v4,
                                    unsigned long long* fixed, int n) {
    if (scatter == f32) {
        atomicAdd(d + j, v.density);
        atomicAdd(ax + j, v.ax);
        atomicAdd(ay + j, v.ay);
        atomicAdd(az + j, v.az);
    } else if (scatter == f32x4) {
        atomicAdd(v4 + j, make_float4(v.density, v.ax, v.ay, v.az));
    } else if (scatter == i64) {
        atomicAdd(fixed + j, static_cast<unsigned long long>(__float2ll_rn(v.density * float(fixedScale))));
        atomicAdd(fixed + n + j, static_cast<unsigned long long>(__float2ll_rn(v.ax * float(fixedScale))));
        atomicAdd(fixed + 2 * n + j, static_cast<unsigned long long>(__float2ll_rn(v.ay * float(fixedScale))));
        atomicAdd(fixed + 3 * n + j, static_cast<unsigned long long>(__float2ll_rn(v.az * float(fixedScale))));
    } else if (scatter == i32) {
        unsigned* words = reinterpret_cast<unsigned*>(fixed);
        atomicAdd(words + j, static_cast<unsigned>(__float2int_rn(v.density * float(fixedScale32))));
        atomicAdd(words + n + j, static_cast<unsigned>(__float2int_rn(v.ax * float(fixedScale32))));
        atomicAdd(words + 2 * n + j, static_cast<unsigned>(__float2int_rn(v.ay * float(fixedScale32))));
        atomicAdd(words + 3 * n + j, static_cast<unsigned>(__float2int_rn(v.az * float(fixedScale32))));
    }
}

// The pairs of offsets first .. first + count - 1 (the list holds those to later particles first, then the others:
// 0 .. all is "full", 0 .. half "half"); scatter picks how j's share is added (none: j gets nothing).
template <Scatter scatter>
__global__ void pairsKernel(Lattice l, int first, int count, float* d, float* ax, float* ay, float* az, float4* v4,
                           unsigned long long* fixed) {
    const int i = blockIdx.x * blockDim.x + threadIdx.x;
    const int n = l.side * l.side * l.side;
    if (i >= n) return;
    int x, y, z;
    decode(i, l.side, x, y, z);
    const float4 xi = l.xRho[i], ui = l.uP[i];
    Sums s;
    for (int o = first; o < first + count; ++o) {
        const int j = neighbour(l, x, y, z, o);
        if (j < 0) continue;
        Sums toJ;
        if (pairTerms<scatter != none>(xi, ui, l.xRho[j], l.uP[j], s, toJ)) add<scatter>(j, toJ, d, ax, ay, az, v4, fixed, n);
    }
    if (scatter == none) {
        d[i] = s.density;
        ax[i] = s.ax;
        ay[i] = s.ay;
        az[i] = s.az;
    } else {
        add<scatter>(i, s, d, ax, ay, az, v4, fixed, n);   // others add to i at the same time
    }
}

__global__ void fromFixed(int n, const unsigned long long* fixed, float* d, float* ax, float* ay, float* az) {
    const int i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i >= n) return;
    const float inverse = float(1.0 / fixedScale);
    d[i] = float(static_cast<long long>(fixed[i])) * inverse;
    ax[i] = float(static_cast<long long>(fixed[n + i])) * inverse;
    ay[i] = float(static_cast<long long>(fixed[2 * n + i])) * inverse;
    az[i] = float(static_cast<long long>(fixed[3 * n + i])) * inverse;
}

__global__ void fromFixed32(int n, const unsigned* words, float* d, float* ax, float* ay, float* az) {
    const int i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i >= n) return;
    const float inverse = float(1.0 / fixedScale32);
    d[i] = float(static_cast<int>(words[i])) * inverse;
    ax[i] = float(static_cast<int>(words[n + i])) * inverse;
    ay[i] = float(static_cast<int>(words[2 * n + i])) * inverse;
    az[i] = float(static_cast<int>(words[3 * n + i])) * inverse;
}

struct Device {
    int n;
    float4 *xRho, *uP, *v4;
    float *d, *ax, *ay, *az;
    unsigned long long* fixed;
};

std::vector<float> download(const float* p, int n) {
    std::vector<float> h(n);
    CHECK(cudaMemcpy(h.data(), p, n * sizeof(float), cudaMemcpyDeviceToHost));
    return h;
}

// The largest difference of the 4 sums from full's, relative to the largest |sum| of each.
double difference(const std::vector<std::vector<float>>& a, const std::vector<std::vector<float>>& b) {
    double worst = 0;
    for (int k = 0; k < 4; ++k) {
        double scale = 0, diff = 0;
        for (std::size_t i = 0; i < a[k].size(); ++i) {
            scale = std::fmax(scale, std::fabs(a[k][i]));
            diff = std::fmax(diff, std::fabs(double(a[k][i]) - b[k][i]));
        }
        worst = std::fmax(worst, diff / scale);
    }
    return worst;
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<int> sides;
    for (int a = 1; a < argc; ++a) {
        const int s = std::atoi(argv[a]);
        if (s < 8 || s > 400) {
            std::fprintf(stderr, "sphScatterCost: a lattice side is 8 .. 400 particles, not '%s'\n", argv[a]);
            return 1;
        }
        sides.push_back(s);
    }
    if (sides.empty()) sides = {100, 159};

    // The offsets within the support at rest, those to later particles first.
    std::vector<int3> later, earlier;
    const int reach = 3;
    for (int z = -reach; z <= reach; ++z)
        for (int y = -reach; y <= reach; ++y)
            for (int x = -reach; x <= reach; ++x) {
                if (float(x * x + y * y + z * z) * dp * dp >= support * support || (x == 0 && y == 0 && z == 0)) continue;
                const bool isLater = z > 0 || (z == 0 && (y > 0 || (y == 0 && x > 0)));
                (isLater ? later : earlier).push_back(make_int3(x, y, z));
            }
    std::vector<int3> all = later;
    all.insert(all.end(), earlier.begin(), earlier.end());
    CHECK(cudaMemcpyToSymbol(offsets, all.data(), all.size() * sizeof(int3)));
    cudaDeviceProp prop;
    CHECK(cudaGetDeviceProperties(&prop, 0));
    std::printf("sphScatterCost on %s: %zu neighbours a particle at rest (%zu later), h/dp 1.3, float, 20 launches each\n",
                prop.name, all.size(), later.size());
    std::printf("%10s %-14s %12s %14s %18s\n", "particles", "variant", "ms a launch", "against full", "sums against full");
    std::vector<std::string> csv{"particles,variant,ms,againstFull,sumsDifference"};

    for (int side : sides) {
        const int n = side * side * side;
        std::vector<float4> xRho(n), uP(n);
        std::mt19937 rng(7);
        std::uniform_real_distribution<float> jitter(-0.1f, 0.1f), speed(-0.05f, 0.05f), pressure(0.0f, 0.1f),
            density(0.99f, 1.01f);
        for (int i = 0; i < n; ++i) {
            const int x = i % side, y = (i / side) % side, z = i / (side * side);
            xRho[i] = make_float4(x + jitter(rng), y + jitter(rng), z + jitter(rng), density(rng));
            uP[i] = make_float4(speed(rng), speed(rng), speed(rng), pressure(rng));
        }
        Device g;
        g.n = n;
        CHECK(cudaMalloc(&g.xRho, n * sizeof(float4)));
        CHECK(cudaMalloc(&g.uP, n * sizeof(float4)));
        CHECK(cudaMalloc(&g.v4, n * sizeof(float4)));
        CHECK(cudaMalloc(&g.d, 4 * n * sizeof(float)));
        CHECK(cudaMalloc(&g.fixed, 4 * std::size_t(n) * sizeof(unsigned long long)));
        g.ax = g.d + n;
        g.ay = g.d + 2 * n;
        g.az = g.d + 3 * n;
        CHECK(cudaMemcpy(g.xRho, xRho.data(), n * sizeof(float4), cudaMemcpyHostToDevice));
        CHECK(cudaMemcpy(g.uP, uP.data(), n * sizeof(float4), cudaMemcpyHostToDevice));
        const Lattice l{side, g.xRho, g.uP};
        const int block = 128, blocks = (n + block - 1) / block;
        const int full = static_cast<int>(all.size()), half = static_cast<int>(later.size());

        auto launch = [&](const std::string& variant) {
            if (variant == "full") pairsKernel<none><<<blocks, block>>>(l, 0, full, g.d, g.ax, g.ay, g.az, g.v4, g.fixed);
            else if (variant == "half") pairsKernel<none><<<blocks, block>>>(l, 0, half, g.d, g.ax, g.ay, g.az, g.v4, g.fixed);
            else if (variant == "half, earlier")
                pairsKernel<none><<<blocks, block>>>(l, half, full - half, g.d, g.ax, g.ay, g.az, g.v4, g.fixed);
            else if (variant == "half + f32") {
                CHECK(cudaMemsetAsync(g.d, 0, 4 * n * sizeof(float)));
                pairsKernel<f32><<<blocks, block>>>(l, 0, half, g.d, g.ax, g.ay, g.az, g.v4, g.fixed);
            } else if (variant == "half + f32x4") {
                CHECK(cudaMemsetAsync(g.v4, 0, n * sizeof(float4)));
                pairsKernel<f32x4><<<blocks, block>>>(l, 0, half, g.d, g.ax, g.ay, g.az, g.v4, g.fixed);
            } else if (variant == "half + i32") {
                CHECK(cudaMemsetAsync(g.fixed, 0, 4 * std::size_t(n) * sizeof(unsigned)));
                pairsKernel<i32><<<blocks, block>>>(l, 0, half, g.d, g.ax, g.ay, g.az, g.v4, g.fixed);
                fromFixed32<<<blocks, block>>>(n, reinterpret_cast<const unsigned*>(g.fixed), g.d, g.ax, g.ay, g.az);
            } else {
                CHECK(cudaMemsetAsync(g.fixed, 0, 4 * std::size_t(n) * sizeof(unsigned long long)));
                pairsKernel<i64><<<blocks, block>>>(l, 0, half, g.d, g.ax, g.ay, g.az, g.v4, g.fixed);
                fromFixed<<<blocks, block>>>(n, g.fixed, g.d, g.ax, g.ay, g.az);
            }
        };
        auto sums = [&](const std::string& variant) {
            std::vector<std::vector<float>> s(4);
            if (variant == "half + f32x4") {
                std::vector<float4> v(n);
                CHECK(cudaMemcpy(v.data(), g.v4, n * sizeof(float4), cudaMemcpyDeviceToHost));
                for (const float4& e : v) {
                    s[0].push_back(e.x);
                    s[1].push_back(e.y);
                    s[2].push_back(e.z);
                    s[3].push_back(e.w);
                }
                return s;
            }
            for (int k = 0; k < 4; ++k) s[k] = download(g.d + k * n, n);
            return s;
        };
        const char* variants[] = {"full", "half", "half, earlier", "half + f32", "half + f32x4", "half + i64", "half + i32"};
        std::vector<std::vector<float>> reference;
        double fullMs = 0;
        cudaEvent_t start, stop;
        CHECK(cudaEventCreate(&start));
        CHECK(cudaEventCreate(&stop));
        for (const char* variant : variants) {
            launch(variant);   // warm-up, and the sums to check
            CHECK(cudaDeviceSynchronize());
            CHECK(cudaGetLastError());
            const std::vector<std::vector<float>> s = sums(variant);
            if (reference.empty()) reference = s;
            const int repeats = 20;
            CHECK(cudaEventRecord(start));
            for (int r = 0; r < repeats; ++r) launch(variant);
            CHECK(cudaEventRecord(stop));
            CHECK(cudaEventSynchronize(stop));
            float ms = 0;
            CHECK(cudaEventElapsedTime(&ms, start, stop));
            ms /= repeats;
            if (std::string(variant) == "full") fullMs = ms;
            const bool bound = std::string(variant).rfind("half", 0) == 0 && std::string(variant).find('+') == std::string::npos;
            const double diff = bound ? -1 : difference(reference, s);
            char line[256];
            std::snprintf(line, sizeof line, "%10d %-14s %12.4f %14.3f %18s", n, variant, ms, ms / fullMs,
                          bound ? "(not the sums)" : (std::to_string(diff)).c_str());
            std::puts(line);
            std::snprintf(line, sizeof line, "%d,%s,%.5f,%.4f,%.3g", n, variant, ms, ms / fullMs, diff);
            csv.push_back(line);
        }
        CHECK(cudaFree(g.xRho));
        CHECK(cudaFree(g.uP));
        CHECK(cudaFree(g.v4));
        CHECK(cudaFree(g.d));
        CHECK(cudaFree(g.fixed));
    }
    std::puts("");
    for (const std::string& line : csv) std::puts(line.c_str());
    return 0;
}
