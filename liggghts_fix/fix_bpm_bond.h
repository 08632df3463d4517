// fix bpm/bond: the per-atom store of contact and bond history used by pair_style bpm/contact.
//
// Every pair in contact or bonded is recorded with both of its atoms (partner ID + history, in
// the orientation of the lower-ID atom), so each rank owns what it needs for its own atoms with
// newton off, and the records migrate with the atoms and go into restart files (the store itself
// is bpm_bond_store.h). The fix also decides when bonds are made, keeps the global break counters
// and the break log, writes cracks and intact bonds as .pvd time series (bpm_vtk.h) and applies
// the pair style's local damping to the summed force in post_force.
#ifdef FIX_CLASS
// In-tree LIGGGHTS source builds register the style from this line (patches/README.md).
// clang-format off
FixStyle(bpm/bond,FixBpmBond)
// clang-format on
#else

#ifndef BPLBM_FIX_BPM_BOND_H
#define BPLBM_FIX_BPM_BOND_H

#include <memory>
#include <string>
#include <vector>

#include "bpm_bond_store.h"
#include "bpm_cracks.h"
#include "bpm_force_law.h"
#include "bpm_vtk.h"
#include "fix.h"

namespace LAMMPS_NS {

class FixBpmBond : public Fix {
 public:
  FixBpmBond(class LAMMPS*, int, char**);
  ~FixBpmBond() override;
  int setmask() override;
  void init() override;
  void setup_pre_exchange() override;
  void setup(int) override;
  void post_force(int) override;
  void pre_exchange() override;
  void end_of_step() override;
  void post_run() override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double*) override;
  int unpack_exchange(int, double*) override;
  int pack_restart(int, double*) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;
  void write_restart(FILE*) override;
  void restart(char*) override;
  double memory_usage() override;

  // --- interface for pair_style bpm/contact ---
  // True while the pair evaluation in progress should bond the touching pairs.
  bool bonding_due() const;
  // Called by the pair after an evaluation that made bonds.
  void bonds_made() { bonds_made_ = 1; }
  // A new number for each pair evaluation; records seen in it carry it as their stamp.
  long next_stamp() { return ++stamp_; }
  // Cundall's local damping coefficient alpha of the pair style (0: off), applied in post_force.
  void set_local_damping(double alpha) { local_damping_ = alpha; }
  // Pairs whose gap is below this fraction of their mean radius are bonded.
  double bond_tolerance() const { return tolerance_; }
  // The contact and bond records of the atoms (the pair style finds, adds and drops them).
  bplbm::bpm::BondStore& bonds() { return bonds_; }
  // Called by the pair, once per bond, on the rank owning the lower-ID atom: the contact point,
  // the contact normal and the bond's contact width (bplbm::bpm::bond_contact_width).
  void record_break(int tag_a, int tag_b, bplbm::bpm::PairState mode, const double x[3],
                    const double normal[3], double width);
  // Every break so far, sorted (bplbm::bpm::sort_breaks), on rank 0; empty on the other ranks.
  // Collective: gathers the breaks not yet gathered.
  const std::vector<bplbm::bpm::Break>& gathered_breaks();
  // Removes the records not seen in evaluation `stamp` (pairs out of the neighbor list), given
  // the number of records the evaluation stamped; intact bonds whose partner is gone are counted
  // as dropped.
  void remove_unseen(long stamp, long stamped);

  // Global counts (collective): intact bonds, broken in tension, broken in shear, dropped.
  void global_counts(double counts[4]);
  int intact_bonds(int i);

 private:
  enum class Creation { setup, step, none };

  void update_exchange_size();
  void gather_broken();
  std::vector<double> gather_to_root(const std::vector<double>& mine);
  void write_cracks();
  void write_intact_bonds();
  void write_grains();
  void write_step(bplbm::bpm::PvdSeries& series, const std::string& bytes);

  // Local index of atom ID `id` on this rank (owned or ghost), or -1.
  int local_index(int id) const;
  const bplbm::bpm::BondStore::Record& current(int i, int k);
  void sync_copies();

  bplbm::bpm::BondStore bonds_{4};  // capacity 4: small, so every test also exercises the growth
  Creation creation_ = Creation::setup;
  bigint creation_step_ = 0;
  double tolerance_ = 1.0e-6;
  double local_damping_ = 0.0;
  int bonds_made_ = 0;  // 1 once bonds were made (saved in restart files)
  long stamp_ = 0;
  double broken_tension_ = 0.0, broken_shear_ = 0.0, dropped_ = 0.0;  // this rank's counts

  int vtk_every_ = 0;
  std::unique_ptr<bplbm::bpm::PvdSeries> crack_series_;  // with vtk
  std::unique_ptr<bplbm::bpm::PvdSeries> bond_series_;   // with vtk ... intact
  std::unique_ptr<bplbm::bpm::PvdSeries> grain_series_;  // with vtk ... grains
  std::vector<bplbm::bpm::Break> broken_new_;  // this rank's breaks not yet gathered
  std::vector<bplbm::bpm::Break> broken_all_;  // rank 0: every break so far, sorted
};

}  // namespace LAMMPS_NS

#endif
#endif
