// pair_style bpm/contact: contact-bond model of bonded rock (Potyondy & Cundall 2004) with
// breakage in tension and shear; unbonded and broken pairs interact by linear or Hertz contact
// with Coulomb friction. The per-pair evaluation is in bpm_contact.h (force law: bpm_force_law.h);
// the per-pair history lives in fix bpm/bond. Documentation: doc/pair_bpm_contact.txt.
#ifdef PAIR_CLASS
// In-tree LIGGGHTS source builds register the style from this line (patches/README.md).
// clang-format off
PairStyle(bpm/contact,PairBpmContact)
// clang-format on
#else

#ifndef BPLBM_PAIR_BPM_CONTACT_H
#define BPLBM_PAIR_BPM_CONTACT_H

#include <vector>

#include "bpm_contact.h"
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
  void allocate();
  [[noreturn]] void coincident_atoms(int tag_a, int tag_b, double r);
  void check_timestep();
  bplbm::bpm::AtomArrays atom_arrays() const;
  bplbm::bpm::PassSettings pass_settings();
  std::size_t list_entries() const;

  bplbm::bpm::ContactParams contact_;
  std::vector<std::vector<bplbm::bpm::BondCoeff> > coeff_;  // [itype][jtype], 1-based
  class FixBpmBond* store_ = nullptr;
  double max_radius_ = 0.0;
  double local_damping_ = 0.0;  // alpha of Cundall's local damping, applied by fix bpm/bond
  bplbm::bpm::HistoryIndex history_index_;  // the pairs' store indices, reused between builds
};

}  // namespace LAMMPS_NS

#endif
#endif
