// What an output file shows of the particles at one time: every particle (fluid first, then walls and
// bodies) in double precision, independent of the precision and backend the solver ran with.
#pragma once
#include <string>
#include <utility>
#include <vector>

namespace sph {

enum class ParticleKind : int { fluid = 0, wall = 1, body = 2 };

struct ParticleSnapshot {
    int dimension = 2;
    double time = 0;
    std::vector<double> position;   // 3 per particle (z = 0 in 2D)
    std::vector<double> velocity;   // 3 per particle
    std::vector<double> density;
    std::vector<double> pressure;
    std::vector<int> kind;          // ParticleKind
    std::vector<int> id;
    // Further per-particle scalars a utility adds (e.g. sphSurface's freeSurface).
    std::vector<std::pair<std::string, std::vector<double>>> extraScalars;

    std::size_t size() const { return kind.size(); }
};

} // namespace sph
