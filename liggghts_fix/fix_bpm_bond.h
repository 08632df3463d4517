// fix bpm/bond: the per-atom store of contact and bond history used by pair_style bpm/contact.
//
// Every pair in contact or bonded is recorded with both of its atoms (partner ID + history, in
// the orientation of the lower-ID atom), so each rank owns what it needs for its own atoms with
// newton off, and the records migrate with the atoms and go into restart files. The fix also
// decides when bonds are made, keeps the global break counters, writes broken bonds as VTK and
// applies the pair style's local damping to the summed force in post_force.
#ifdef FIX_CLASS
// In-tree LIGGGHTS source builds register the style from this line (patches/README.md).
// clang-format off
FixStyle(bpm/bond,FixBpmBond)
// clang-format on
#else

#ifndef BPLBM_FIX_BPM_BOND_H
#define BPLBM_FIX_BPM_BOND_H

#include <string>
#include <vector>

#include "bpm_force_law.h"
#include "fix.h"

namespace LAMMPS_NS {

class FixBpmBond : public Fix {
 public:
  // Where one rank owns both atoms of a pair, the record of the atom with the lower local index
  // is the pair's history and that of the other atom a copy: pair_style bpm/contact updates the
  // copy only in its first evaluation after a neighbor list build, and this fix brings the copies
  // up to date before atoms migrate and at the end of a run (sync_copies()), and reads through them
  // where it reports mid-run (current()).
  //
  // One cache line each (64 bytes, aligned), so reading a record touches one line.
  struct alignas(64) Record {
    bplbm::bpm::PairHistory history;
    long stamp = -1;  // last pair evaluation that saw this pair
  };

  struct BrokenBond {
    int tag_a, tag_b;  // tag_a < tag_b
    int mode;          // PairState::broken_tension or broken_shear
    bigint step;
    double time;
    double x[3];  // contact point
  };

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
  // The record of atom i's pair with atom ID `partner`, or nullptr.
  Record* find(int i, int partner) {
    const std::size_t first = static_cast<std::size_t>(i) * capacity_;
    const int* ids = &partners_[first];
    // A partner appears once. No early exit: the loop's branch then follows the number of
    // records, not the partner's unpredictable place (a mispredicted branch per pair cost more
    // than the whole scan).
    int found = -1;
    for (int k = 0; k < counts_[i]; ++k) found = ids[k] == partner ? k : found;
    return found < 0 ? nullptr : &records_[first + found];
  }
  // A record by its index in the store, and the index of a record. An index stays valid until
  // layout() changes (an int: 2^31 records of 64 bytes would need 128 GiB): it changes whenever
  // records move (one removed, the store re-laid out, an atom's records copied, cleared or
  // received), not when one is added without moving others.
  Record* at(int index) { return &records_[index]; }
  int index_of(const Record* r) const { return static_cast<int>(r - records_.data()); }
  unsigned long layout() const { return layout_; }
  // Adds an empty record for atom i's pair with atom ID `partner`. May move all records: find
  // them again afterwards.
  void add(int i, int partner);
  // Removes atom i's record of its pair with atom ID `partner`, if any (moves i's records).
  void drop(int i, int partner);
  // Called by the pair, once per bond, on the rank owning the lower-ID atom.
  void record_break(int tag_a, int tag_b, bplbm::bpm::PairState mode, const double x[3]);
  // Removes the records not seen in evaluation `stamp` (pairs out of the neighbor list), given
  // the number of records the evaluation stamped; intact bonds whose partner is gone are counted
  // as dropped.
  void remove_unseen(long stamp, long stamped);

  // Global counts (collective): intact bonds, broken in tension, broken in shear, dropped.
  void global_counts(double counts[4]);
  int intact_bonds(int i);

 private:
  enum class Creation { setup, step, none };
  static constexpr int kValuesPerRecord = 8;

  void pack_record(int partner, const Record& r, double* buf) const;
  int unpack_record(const double* buf, Record& r) const;
  void update_exchange_size();
  void gather_broken();
  std::vector<double> gather_to_root(const std::vector<double>& mine);
  FILE* open_output(const std::string& path);
  void close_output(FILE* fp, const std::string& path);
  void write_vtk();
  void write_intact_vtk();

  void set_capacity(int capacity);
  Record& record(int i, int k) { return records_[static_cast<std::size_t>(i) * capacity_ + k]; }
  int& partner(int i, int k) { return partners_[static_cast<std::size_t>(i) * capacity_ + k]; }
  void remove(int i, int k);
  const Record& current(int i, int k);
  void sync_copies();

  // Atom i's records are slots [i * capacity_, i * capacity_ + counts_[i]) of records_ and
  // partners_ (partner atom IDs, apart for a fast find); capacity_ doubles when an atom needs
  // more, so there is no fixed number of bonds per atom.
  int capacity_ = 4;          // small, so that every test also exercises the growth
  unsigned long layout_ = 1;  // see layout()
  int nmax_ = 0;
  std::vector<int> counts_;
  std::vector<int> partners_;
  std::vector<Record> records_;
  Creation creation_ = Creation::setup;
  bigint creation_step_ = 0;
  double tolerance_ = 1.0e-6;
  double local_damping_ = 0.0;
  int bonds_made_ = 0;  // 1 once bonds were made (saved in restart files)
  long stamp_ = 0;
  double broken_tension_ = 0.0, broken_shear_ = 0.0, dropped_ = 0.0;  // this rank's counts

  int vtk_every_ = 0;
  std::string vtk_file_;
  std::string vtk_intact_file_;         // empty: intact bonds are not written
  std::vector<BrokenBond> broken_new_;  // this rank's breaks not yet gathered
  std::vector<BrokenBond> broken_all_;  // rank 0: every break so far, sorted
};

}  // namespace LAMMPS_NS

#endif
#endif
