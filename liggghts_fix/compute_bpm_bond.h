// compute bpm/bond: bond statistics of fix bpm/bond. Global vector: intact bonds, bonds broken
// in tension, bonds broken in shear, bonds dropped with a deleted atom. Per-atom vector: the
// number of intact bonds of each atom. Documentation: doc/compute_bpm_bond.txt.
#ifdef COMPUTE_CLASS
// In-tree LIGGGHTS source builds register the style from this line (patches/README.md).
// clang-format off
ComputeStyle(bpm/bond,ComputeBpmBond)
// clang-format on
#else

#ifndef BPLBM_COMPUTE_BPM_BOND_H
#define BPLBM_COMPUTE_BPM_BOND_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeBpmBond : public Compute {
 public:
  ComputeBpmBond(class LAMMPS*, int&, int, char**);
  ~ComputeBpmBond() override;
  void init() override;
  void compute_vector() override;
  void compute_peratom() override;
  double memory_usage() override;

 private:
  class FixBpmBond* store_ = nullptr;
  double counts_[4] = {0.0, 0.0, 0.0, 0.0};
  int nmax_ = 0;
  double* bonds_ = nullptr;
};

}  // namespace LAMMPS_NS

#endif
#endif
