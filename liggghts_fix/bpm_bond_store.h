// The per-atom store of contact and bond histories behind fix bpm/bond, free of LIGGGHTS so that
// unit tests exercise exactly the code the fix runs.
//
// Every pair in contact or bonded is recorded with both of its atoms (partner ID + history, in
// the orientation of the lower-ID atom), so each rank owns what it needs for its own atoms with
// newton off. Atoms are local indices 0 .. size() - 1; partners are atom IDs. Atom i's records are
// slots [i * capacity, i * capacity + count(i)) of two arrays (partner IDs apart for a fast
// find()); the capacity doubles when an atom needs more, so there is no fixed number of bonds per
// atom.
//
// Where one rank owns both atoms of a pair, the record of the atom with the lower local index is
// the pair's history and that of the other atom a copy, brought up to date by sync_copies() and
// read through current() (the pair style updates the copy only in a sweep).
#ifndef BPLBM_BPM_BOND_STORE_H
#define BPLBM_BPM_BOND_STORE_H

#include <cstddef>
#include <vector>

#include "bpm_force_law.h"

namespace bplbm::bpm {

class BondStore {
 public:
  // One cache line each (64 bytes, aligned), so reading a record touches one line.
  struct alignas(64) Record {
    PairHistory history;
    long stamp = -1;  // last pair evaluation that saw this pair
  };
  // Values per record in exchange and restart buffers: partner, state, overlap0, shear[3],
  // strength_n, strength_s.
  static constexpr int kValuesPerRecord = 8;

  explicit BondStore(int capacity = 4) : capacity_(capacity) {}

  // --- per-atom arrays (the fix's grow/copy/set callbacks) ---
  // Room for `atoms` atoms; the first ones keep their records, new ones have none.
  void grow(int atoms);
  int size() const { return atoms_; }
  // Atom j's records become copies of atom i's.
  void copy(int i, int j);
  // Atom i has no records.
  void clear(int i);

  int count(int i) const { return counts_[i]; }
  int capacity() const { return capacity_; }
  int partner(int i, int k) const { return partners_[slot(i, k)]; }
  Record& record(int i, int k) { return records_[slot(i, k)]; }
  const Record& record(int i, int k) const { return records_[slot(i, k)]; }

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
  // Removes atom i's k-th record (moves i's last record into its place).
  void remove(int i, int k);

  // Removes the records of atoms 0 .. atoms - 1 not seen in evaluation `stamp`, given the number
  // of records the evaluation stamped; calls on_lost_bond(i, partner) before removing an intact
  // bond.
  template <class OnLostBond>
  void remove_unseen(int atoms, long stamp, long stamped, OnLostBond&& on_lost_bond);

  // --- the pair's history and its copy ---
  // The up-to-date record of atom i's k-th pair: that of the partner where the partner is the
  // atom of the lower index on this rank (it holds the history, i's record is its copy), else
  // i's own. tag_i is i's ID; local_index(id) gives the local index of atom ID `id` (owned or
  // ghost), or -1.
  template <class LocalIndex>
  const Record& current(int i, int k, int tag_i, LocalIndex&& local_index);
  // Brings every copy among atoms 0 .. atoms - 1 up to date (tag: atom IDs by local index).
  template <class LocalIndex>
  void sync_copies(int atoms, const int* tag, LocalIndex&& local_index);

  // --- exchange and restart buffers ---
  // Atom i's records as 1 + kValuesPerRecord * count(i) values (count, then the records);
  // record_of(k) gives the k-th record to write (the record itself or its up-to-date original).
  // Returns the number of values written.
  template <class RecordOf>
  int pack(int i, double* buf, RecordOf&& record_of) const;
  int pack(int i, double* buf) const {
    return pack(i, buf, [&](int k) -> const Record& { return record(i, k); });
  }
  // Replaces atom i's records by those packed in buf (stamps reset); returns the values read.
  int unpack(int i, const double* buf);
  // Values pack() writes for atom i, and the most for any of atoms 0 .. atoms - 1.
  int packed_size(int i) const { return 1 + kValuesPerRecord * counts_[i]; }
  int longest_packed_size(int atoms) const;

  std::size_t memory_usage() const;

 private:
  std::size_t slot(int i, int k) const { return static_cast<std::size_t>(i) * capacity_ + k; }
  void set_capacity(int capacity);

  int capacity_;              // records per atom before the store is re-laid out
  unsigned long layout_ = 1;  // see layout()
  int atoms_ = 0;
  std::vector<int> counts_;
  std::vector<int> partners_;
  std::vector<Record> records_;
};

template <class OnLostBond>
void BondStore::remove_unseen(int atoms, long stamp, long stamped, OnLostBond&& on_lost_bond) {
  long held = 0;
  for (int i = 0; i < atoms; ++i) held += counts_[i];
  if (held == stamped) return;  // every record was seen
  for (int i = 0; i < atoms; ++i)
    for (int k = 0; k < counts_[i];) {
      const Record& r = record(i, k);
      if (r.stamp == stamp) {
        ++k;
        continue;
      }
      if (r.history.state == PairState::bonded) on_lost_bond(i, partner(i, k));
      remove(i, k);
    }
}

template <class LocalIndex>
const BondStore::Record& BondStore::current(int i, int k, int tag_i, LocalIndex&& local_index) {
  const int m = local_index(partner(i, k));
  if (m >= 0 && m < i)
    if (const Record* lower = find(m, tag_i)) return *lower;
  return record(i, k);
}

template <class LocalIndex>
void BondStore::sync_copies(int atoms, const int* tag, LocalIndex&& local_index) {
  for (int i = 0; i < atoms; ++i)
    for (int k = 0; k < counts_[i]; ++k) {
      const Record& r = current(i, k, tag[i], local_index);
      if (&r != &record(i, k)) record(i, k).history = r.history;
    }
}

template <class RecordOf>
int BondStore::pack(int i, double* buf, RecordOf&& record_of) const {
  buf[0] = counts_[i];
  double* out = buf + 1;
  for (int k = 0; k < counts_[i]; ++k, out += kValuesPerRecord) {
    const PairHistory& h = record_of(k).history;
    out[0] = partner(i, k);
    out[1] = static_cast<int>(h.state);
    out[2] = h.overlap0;
    out[3] = h.shear[0];
    out[4] = h.shear[1];
    out[5] = h.shear[2];
    out[6] = h.strength_n;
    out[7] = h.strength_s;
  }
  return static_cast<int>(out - buf);
}

}  // namespace bplbm::bpm

#endif
