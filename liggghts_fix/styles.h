// The one list of bplbm's LIGGGHTS styles: style name, class, one-line description.
// A new style adds its header and one line here; registration and `bplbm -h` follow.
#ifndef BPLBM_STYLES_H
#define BPLBM_STYLES_H

#include "compute_bpm_bond.h"
#include "compute_bpm_cracks.h"
#include "fix_bpm_bond.h"
#include "fix_lb_imb.h"
#include "pair_bpm_contact.h"

#define BPLBM_STYLES                                                                       \
  BPLBM_PAIR("bpm/contact", LAMMPS_NS::PairBpmContact,                                     \
             "contact-bond model (Potyondy & Cundall 2004) with tensile/shear breakage")   \
  BPLBM_FIX("bpm/bond", LAMMPS_NS::FixBpmBond,                                             \
            "per-atom contact/bond store of bpm/contact; bonds at setup; broken-bond VTK") \
  BPLBM_FIX("lb/imb", LAMMPS_NS::FixLbImb,                                                 \
            "lattice Boltzmann fluid coupled to the grains (immersed moving boundary)")    \
  BPLBM_COMPUTE("bpm/bond", LAMMPS_NS::ComputeBpmBond,                                     \
                "bpm/bond counts: intact, broken tension/shear, dropped; bonds per atom")  \
  BPLBM_COMPUTE("bpm/cracks", LAMMPS_NS::ComputeBpmCracks,                                 \
                "crack analytics: breaks by mode, length, principal axes, breakdown peak")

#endif
