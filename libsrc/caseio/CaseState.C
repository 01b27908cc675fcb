#include "caseio/CaseState.H"

namespace sph {

void keepFluid(CaseState& s, const std::vector<std::size_t>& keep) {
    auto pick = [&](auto& v) {
        if (v.empty()) return;
        std::remove_reference_t<decltype(v)> out;
        out.reserve(keep.size());
        for (std::size_t i : keep) out.push_back(v[i]);
        v.swap(out);
    };
    for (int d = 0; d < 3; ++d) {
        pick(s.position[d]);
        pick(s.velocity[d]);
    }
    pick(s.density);
    pick(s.fluidId);
}

void appendFluid(CaseState& to, const CaseState& from) {
    auto append = [](auto& a, const auto& b) { a.insert(a.end(), b.begin(), b.end()); };
    for (int d = 0; d < 3; ++d) {
        append(to.position[d], from.position[d]);
        append(to.velocity[d], from.velocity[d]);
    }
    append(to.density, from.density);
    append(to.fluidId, from.fluidId);
}

} // namespace sph
