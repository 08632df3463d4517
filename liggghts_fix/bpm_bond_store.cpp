#include "bpm_bond_store.h"

#include <algorithm>

namespace bplbm::bpm {

void BondStore::grow(int atoms) {
  ++layout_;
  atoms_ = atoms;
  counts_.resize(atoms, 0);
  partners_.resize(static_cast<std::size_t>(atoms) * capacity_);
  records_.resize(static_cast<std::size_t>(atoms) * capacity_);
}

void BondStore::copy(int i, int j) {
  ++layout_;
  counts_[j] = counts_[i];
  for (int k = 0; k < counts_[i]; ++k) {
    partners_[slot(j, k)] = partners_[slot(i, k)];
    records_[slot(j, k)] = records_[slot(i, k)];
  }
}

void BondStore::clear(int i) {
  ++layout_;
  counts_[i] = 0;
}

void BondStore::add(int i, int id) {
  if (counts_[i] == capacity_) set_capacity(2 * capacity_);
  const int k = counts_[i]++;
  partners_[slot(i, k)] = id;
  records_[slot(i, k)] = Record{};
}

void BondStore::drop(int i, int id) {
  for (int k = 0; k < counts_[i]; ++k)
    if (partners_[slot(i, k)] == id) return remove(i, k);
}

void BondStore::remove(int i, int k) {
  ++layout_;
  const int last = --counts_[i];
  partners_[slot(i, k)] = partners_[slot(i, last)];
  records_[slot(i, k)] = records_[slot(i, last)];
}

// Re-lays the slots out for a new number of records per atom.
void BondStore::set_capacity(int capacity) {
  std::vector<int> partners(static_cast<std::size_t>(atoms_) * capacity);
  std::vector<Record> records(static_cast<std::size_t>(atoms_) * capacity);
  for (int i = 0; i < atoms_; ++i)
    for (int k = 0; k < counts_[i]; ++k) {
      partners[static_cast<std::size_t>(i) * capacity + k] = partners_[slot(i, k)];
      records[static_cast<std::size_t>(i) * capacity + k] = records_[slot(i, k)];
    }
  capacity_ = capacity;
  ++layout_;
  partners_.swap(partners);
  records_.swap(records);
}

int BondStore::unpack(int i, const double* buf) {
  const int n = static_cast<int>(buf[0]);
  if (n > capacity_) set_capacity(std::max(n, 2 * capacity_));
  ++layout_;
  counts_[i] = n;
  const double* in = buf + 1;
  for (int k = 0; k < n; ++k, in += kValuesPerRecord) {
    partners_[slot(i, k)] = static_cast<int>(in[0]);
    Record& r = records_[slot(i, k)];
    PairHistory& h = r.history;
    h.state = static_cast<PairState>(static_cast<int>(in[1]));
    h.overlap0 = in[2];
    h.shear[0] = in[3];
    h.shear[1] = in[4];
    h.shear[2] = in[5];
    h.strength_n = in[6];
    h.strength_s = in[7];
    r.stamp = -1;
  }
  return static_cast<int>(in - buf);
}

int BondStore::longest_packed_size(int atoms) const {
  int longest = 0;
  for (int i = 0; i < atoms; ++i) longest = std::max(longest, counts_[i]);
  return 1 + kValuesPerRecord * longest;
}

std::size_t BondStore::memory_usage() const {
  return counts_.capacity() * sizeof(int) + partners_.capacity() * sizeof(int) +
         records_.capacity() * sizeof(Record);
}

}  // namespace bplbm::bpm
