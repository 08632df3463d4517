#include "style_registry.h"

#include <map>
#include <string>

#include "compute.h"
#include "fix.h"
#include "force.h"
#include "lammps.h"
#include "modify.h"
#include "pair.h"

#include "styles.h"

namespace {

using LAMMPS_NS::Compute;
using LAMMPS_NS::Fix;
using LAMMPS_NS::LAMMPS;
using LAMMPS_NS::Modify;
using LAMMPS_NS::Pair;

using FixCreator = Fix* (*)(LAMMPS*, int, char**);
using ComputeCreator = Compute* (*)(LAMMPS*, int, int, char**);
using FixMap = std::map<std::string, FixCreator>;
using ComputeMap = std::map<std::string, ComputeCreator>;

// Modify::fix_map and Modify::compute_map are private in LIGGGHTS 3.8 and there is no public
// registration call. Access checking does not apply to the names in an explicit template
// instantiation ([temp.spec]/6), so the member pointers are handed out through a friend
// function of the instantiated template. Standard C++, no special compiler flags.
template <class Tag, typename Tag::type member>
struct MemberAccess {
  friend typename Tag::type member_of(Tag) { return member; }
};
struct FixMapTag {
  using type = FixMap* Modify::*;
  friend type member_of(FixMapTag);
};
struct ComputeMapTag {
  using type = ComputeMap* Modify::*;
  friend type member_of(ComputeMapTag);
};
template struct MemberAccess<FixMapTag, &Modify::fix_map>;
template struct MemberAccess<ComputeMapTag, &Modify::compute_map>;

template <class T>
Pair* create_pair(LAMMPS* lmp) {
  return new T(lmp);
}
template <class T>
Fix* create_fix(LAMMPS* lmp, int narg, char** arg) {
  return new T(lmp, narg, arg);
}
template <class T>
Compute* create_compute(LAMMPS* lmp, int iarg, int narg, char** arg) {
  return new T(lmp, iarg, narg, arg);  // LIGGGHTS computes take (lmp, int& iarg, narg, arg)
}

}  // namespace

namespace bplbm {

void register_styles(LAMMPS* lmp) {
#define BPLBM_PAIR(name, Class, text) (*lmp->force->pair_map)[name] = &create_pair<Class>;
#define BPLBM_FIX(name, Class, text) (*(lmp->modify->*member_of(FixMapTag{})))[name] = &create_fix<Class>;
#define BPLBM_COMPUTE(name, Class, text) \
  (*(lmp->modify->*member_of(ComputeMapTag{})))[name] = &create_compute<Class>;
  BPLBM_STYLES
#undef BPLBM_PAIR
#undef BPLBM_FIX
#undef BPLBM_COMPUTE
}

void print_styles(std::FILE* out) {
  std::fprintf(out, "\n* bplbm styles (registered by this executable):\n\n");
#define BPLBM_PAIR(name, Class, text) std::fprintf(out, "  pair_style %-16s %s\n", name, text);
#define BPLBM_FIX(name, Class, text) std::fprintf(out, "  fix        %-16s %s\n", name, text);
#define BPLBM_COMPUTE(name, Class, text) std::fprintf(out, "  compute    %-16s %s\n", name, text);
  BPLBM_STYLES
#undef BPLBM_PAIR
#undef BPLBM_FIX
#undef BPLBM_COMPUTE
  std::fprintf(out, "\n");
}

}  // namespace bplbm
