// pair_style bpm/contact: contact-bond model of bonded rock (Potyondy & Cundall 2004) with
// breakage in tension and shear; unbonded and broken pairs interact by linear or Hertz contact
// with Coulomb friction. The force law is in bpm_force_law.h; the per-pair history lives in
// fix bpm/bond. Documentation: doc/pair_bpm_contact.txt.
#ifdef PAIR_CLASS
// In-tree LIGGGHTS source builds register the style from this line (patches/README.md).
// clang-format off
PairStyle(bpm/contact,PairBpmContact)
// clang-format on
#else

#ifndef BPLBM_PAIR_BPM_CONTACT_H
#define BPLBM_PAIR_BPM_CONTACT_H

#include <vector>

#include "bpm_force_law.h"
#include "pair.h"

namespace LAMMPS_NS {

class PairBpmContact : public Pair {
 public:
  explicit PairBpmContact(class LAMMPS*);
  ~PairBpmContact() override;
  void compute(int, int) override;
  void settings(int, char**) override;
  void coeff(int, char**) override;
  void init_style() override;
  double init_one(int, int) override;

 private:
  struct BondCoeff {
    bplbm::bpm::BondParams bond;
    double weibull_shape = 0.0;  // 0: every bond has the nominal strengths
    int seed = 0;
  };

  void allocate();
  [[noreturn]] void coincident_atoms(int tag_a, int tag_b, double r);
  void check_timestep();
  bplbm::bpm::PairHistory make_bond(const BondCoeff& c, int tag_a, int tag_b, double overlap) const;

  bplbm::bpm::ContactParams contact_;
  std::vector<std::vector<BondCoeff> > coeff_;  // [itype][jtype], 1-based
  class FixBpmBond* store_ = nullptr;
  double max_radius_ = 0.0;
  double local_damping_ = 0.0;  // alpha of Cundall's local damping, applied by fix bpm/bond
  // Per neighbor-list entry, in list order, the store index of the pair's history (-1: none),
  // valid while the list and the store's layout are those of slots_layout_ (0: invalid).
  std::vector<int> slots_;
  unsigned long slots_layout_ = 0;
};

}  // namespace LAMMPS_NS

#endif
#endif
