// Compile-time selection tables, for the choices that change the particle loop on the device (kernels,
// viscosity, density diffusion, boundary kinds, integrators): each folder keeps a list of its entry types,
//     template <class Real, int Dim> using Kernels = TypeList<CubicSpline<Real, Dim>, WendlandC2<Real, Dim>>;
// and every entry type has `static constexpr const char* name`. A run-time word selects a type once, at start
// (selectType), and the valid choices in a message come from the list: adding an entry is its own file plus
// its line in the list. Only these lists multiply the engine's instantiations (solver/EngineFactory.H).
#pragma once
#include <string>
#include <vector>
#include "core/FatalError.H"

namespace sph {

template <class... Types>
struct TypeList {
    static constexpr int size = sizeof...(Types);
};

// Carries a type through a generic lambda: [](auto tag) { using T = typename decltype(tag)::type; }.
template <class T>
struct Tag {
    using type = T;
};

template <class... Types>
std::vector<std::string> typeNames(TypeList<Types...>) {
    return {Types::name...};
}

// "a, b or c": the valid choices of a list, for messages.
template <class List>
std::string choices() {
    const std::vector<std::string> names = typeNames(List{});
    std::string out;
    for (std::size_t k = 0; k < names.size(); ++k)
        out += (k == 0 ? "" : k + 1 == names.size() ? " or " : ", ") + names[k];
    return out;
}

// Calls f(Tag<T>{}) for the entry of the list named `name`; false when there is none.
template <class... Types, class F>
bool withType(TypeList<Types...>, const std::string& name, F&& f) {
    bool found = false;
    ((!found && name == Types::name ? (f(Tag<Types>{}), found = true) : false), ...);
    return found;
}

// The same, with an error naming the axis and the valid choices when no entry has the name.
template <class List, class F>
void selectType(const char* axis, const std::string& name, F&& f) {
    if (!withType(List{}, name, f))
        throw FatalError(std::string("unknown ") + axis + " '" + name + "'; expected " + choices<List>());
}

// Calls f(Tag<T>{}, index) for every entry, in list order.
template <class... Types, class F>
void forEachType(TypeList<Types...>, F&& f) {
    int index = 0;
    (f(Tag<Types>{}, index++), ...);
}

// The position of the entry named `name` in the list, or -1.
template <class List>
int typeIndex(const std::string& name) {
    int found = -1;
    forEachType(List{}, [&](auto tag, int index) {
        if (name == decltype(tag)::type::name) found = index;
    });
    return found;
}

} // namespace sph
