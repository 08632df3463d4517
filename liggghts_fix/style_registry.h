// Registration of bplbm's styles with Debian's prebuilt LIGGGHTS 3.8 library.
//
// The library's style tables are filled from style headers at its own compile time, so styles
// built outside it are added to the maps at run time (style_registry.cpp).
#ifndef BPLBM_STYLE_REGISTRY_H
#define BPLBM_STYLE_REGISTRY_H

#include <cstdio>

namespace LAMMPS_NS {
class LAMMPS;
}

namespace bplbm {

// Adds every bplbm style to the pair, fix and compute maps of `lmp`.
void register_styles(LAMMPS_NS::LAMMPS* lmp);

// Writes the `bplbm -h` list: each style with a one-line description.
void print_styles(std::FILE* out);

}  // namespace bplbm

#endif
