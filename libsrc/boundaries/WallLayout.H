// What a boundary kind asks of sphMakeCase (setup/MakeCase.C): how many layers of boundary particles a wall,
// solid or body gets, how far apart (along the surface and between layers), and how far the first lies behind
// the surface (layer l at offset + l spacing, into the solid).
#pragma once

namespace sph {

struct WallLayout {
    int layers;
    double spacing;
    double offset;
};

} // namespace sph
