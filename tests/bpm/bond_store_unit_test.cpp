// Unit tests of the contact and bond store behind fix bpm/bond (liggghts_fix/bpm_bond_store.h),
// without LIGGGHTS: records, capacity growth, find/add/drop, remove-unseen, the history and its
// copy, and the exchange and restart packing round trips.
#include <gtest/gtest.h>

#include <map>
#include <utility>
#include <vector>

#include "bpm_bond_store.h"

namespace bpm = bplbm::bpm;
using Store = bpm::BondStore;

namespace {

// A history whose every field tells which pair and which version it is.
bpm::PairHistory history(int pair, int version) {
  bpm::PairHistory h;
  h.state = pair % 2 ? bpm::PairState::bonded : bpm::PairState::broken_shear;
  h.overlap0 = 1.0e-6 * pair + version;
  h.shear[0] = 0.25 * pair;
  h.shear[1] = -0.5 * version;
  h.shear[2] = 1.0 / (1.0 + pair);
  h.strength_n = 1.0 + 0.01 * pair;
  h.strength_s = 2.0 - 0.01 * version;
  return h;
}

void expect_same(const bpm::PairHistory& a, const bpm::PairHistory& b) {
  EXPECT_EQ(a.state, b.state);
  EXPECT_EQ(a.overlap0, b.overlap0);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(a.shear[k], b.shear[k]);
  EXPECT_EQ(a.strength_n, b.strength_n);
  EXPECT_EQ(a.strength_s, b.strength_s);
}

// Adds atom i's record of partner `id` with history(id, version).
void put(Store& s, int i, int id, int version = 0) {
  s.add(i, id);
  s.find(i, id)->history = history(id, version);
}

}  // namespace

TEST(BpmBondStoreUnit, RecordsAreOneCacheLine) {
  EXPECT_EQ(sizeof(Store::Record), 64u);
  EXPECT_EQ(alignof(Store::Record), 64u);
}

TEST(BpmBondStoreUnit, AddFindDrop) {
  Store s;
  s.grow(3);
  EXPECT_EQ(s.size(), 3);
  EXPECT_EQ(s.find(0, 7), nullptr);
  put(s, 0, 7);
  put(s, 0, 9);
  put(s, 2, 7);
  EXPECT_EQ(s.count(0), 2);
  EXPECT_EQ(s.count(1), 0);
  EXPECT_EQ(s.count(2), 1);
  ASSERT_NE(s.find(0, 9), nullptr);
  expect_same(s.find(0, 9)->history, history(9, 0));
  EXPECT_EQ(s.find(1, 7), nullptr);
  EXPECT_EQ(s.find(0, 8), nullptr);
  // A new record is empty: a contact that no evaluation has seen.
  s.add(1, 5);
  EXPECT_EQ(s.find(1, 5)->history.state, bpm::PairState::contact);
  EXPECT_EQ(s.find(1, 5)->stamp, -1);

  const unsigned long before = s.layout();
  s.drop(0, 7);  // moves 9 into the first slot
  EXPECT_NE(s.layout(), before);
  EXPECT_EQ(s.count(0), 1);
  EXPECT_EQ(s.find(0, 7), nullptr);
  EXPECT_EQ(s.partner(0, 0), 9);
  expect_same(s.find(0, 9)->history, history(9, 0));
  s.drop(0, 42);  // no such record: nothing changes
  EXPECT_EQ(s.count(0), 1);
  // at() and index_of() name the same record.
  const Store::Record* r = s.find(2, 7);
  EXPECT_EQ(s.at(s.index_of(r)), r);
}

TEST(BpmBondStoreUnit, AddingWithinCapacityKeepsTheLayout) {
  Store s(4);
  s.grow(2);
  put(s, 1, 3);
  const unsigned long layout = s.layout();
  const int index = s.index_of(s.find(1, 3));
  put(s, 1, 4);
  EXPECT_EQ(s.layout(), layout);
  EXPECT_EQ(s.index_of(s.find(1, 3)), index);
}

// More records than the capacity re-lay the store out: every record of every atom survives.
TEST(BpmBondStoreUnit, CapacityGrowsWithoutLosingRecords) {
  Store s(4);
  s.grow(5);
  for (int i = 0; i < 5; ++i)
    for (int k = 0; k < 3; ++k) put(s, i, 100 * i + k);
  const unsigned long layout = s.layout();
  for (int k = 3; k < 21; ++k) put(s, 2, 200 + k);
  EXPECT_NE(s.layout(), layout);
  EXPECT_GE(s.capacity(), 21);
  EXPECT_EQ(s.count(2), 21);
  for (int i = 0; i < 5; ++i)
    for (int k = 0; k < s.count(i); ++k) {
      const int id = s.partner(i, k);
      ASSERT_NE(s.find(i, id), nullptr);
      expect_same(s.find(i, id)->history, history(id, 0));
    }
  // Growing the number of atoms keeps the records and gives new atoms none.
  s.grow(9);
  EXPECT_EQ(s.count(8), 0);
  expect_same(s.find(4, 401)->history, history(401, 0));
}

TEST(BpmBondStoreUnit, CopyAndClear) {
  Store s;
  s.grow(3);
  put(s, 0, 11);
  put(s, 0, 12);
  put(s, 2, 99);
  s.copy(0, 2);
  EXPECT_EQ(s.count(2), 2);
  EXPECT_EQ(s.find(2, 99), nullptr);
  expect_same(s.find(2, 12)->history, history(12, 0));
  s.clear(0);
  EXPECT_EQ(s.count(0), 0);
  EXPECT_EQ(s.find(0, 11), nullptr);
}

// Records not stamped by the evaluation go; the callback hears of each intact bond among them.
TEST(BpmBondStoreUnit, RemoveUnseen) {
  Store s;
  s.grow(3);
  for (int id = 1; id <= 6; ++id) put(s, id % 3, id);  // odd IDs are bonded (history())
  const long stamp = 5;
  for (int id : {1, 2, 6}) s.find(id % 3, id)->stamp = stamp;
  std::vector<std::pair<int, int>> lost;
  // Atom 2 is past `atoms`: its records stay whatever their stamp.
  s.remove_unseen(2, stamp, 2, [&](int i, int id) { lost.push_back({i, id}); });
  EXPECT_EQ(s.count(0), 1);  // 6 stays (3 goes)
  EXPECT_NE(s.find(0, 6), nullptr);
  EXPECT_EQ(s.count(1), 1);  // 1 stays (4 goes)
  EXPECT_NE(s.find(1, 1), nullptr);
  EXPECT_EQ(s.count(2), 2);
  ASSERT_EQ(lost.size(), 1u);  // 3 is bonded, 4 is a broken bond
  EXPECT_EQ(lost[0], std::make_pair(0, 3));

  // When every record was stamped nothing is scanned or removed.
  lost.clear();
  s.remove_unseen(3, stamp, 4, [&](int i, int id) { lost.push_back({i, id}); });
  EXPECT_EQ(s.count(2), 2);
  EXPECT_TRUE(lost.empty());
}

// Two atoms on one rank: the lower local index holds the history, the other a copy.
TEST(BpmBondStoreUnit, CurrentReadsThroughTheCopy) {
  Store s;
  s.grow(3);
  const int tag[3] = {30, 10, 20};  // local index -> atom ID
  const std::map<int, int> index_of_tag = {{30, 0}, {10, 1}, {20, 2}};
  const auto local_index = [&](int id) {
    const auto it = index_of_tag.find(id);
    return it == index_of_tag.end() ? -1 : it->second;
  };
  put(s, 0, 10, 2);  // the history of pair (0, 1): up to date
  put(s, 1, 30, 1);  // its copy: stale
  put(s, 1, 77, 1);  // a partner on another rank
  s.find(1, 30)->history = history(10, 1);
  expect_same(s.current(1, 0, tag[1], local_index).history, history(10, 2));
  expect_same(s.current(0, 0, tag[0], local_index).history, history(10, 2));
  expect_same(s.current(1, 1, tag[1], local_index).history, history(77, 1));
  s.sync_copies(3, tag, local_index);
  expect_same(s.find(1, 30)->history, history(10, 2));
  expect_same(s.find(1, 77)->history, history(77, 1));
}

// An atom's records packed on one rank and unpacked on another (migration), into a store of
// smaller capacity and at another index: the same partners and histories, stamps reset.
TEST(BpmBondStoreUnit, ExchangeRoundTrip) {
  Store from(4), to(2);
  from.grow(2);
  to.grow(4);
  for (int k = 0; k < 7; ++k) put(from, 1, 50 + k, k);
  from.find(1, 52)->stamp = 9;
  put(to, 3, 1);
  std::vector<double> buf(from.packed_size(1));
  EXPECT_EQ(static_cast<int>(buf.size()), 1 + Store::kValuesPerRecord * 7);
  EXPECT_EQ(from.longest_packed_size(2), static_cast<int>(buf.size()));
  EXPECT_EQ(from.pack(1, buf.data()), static_cast<int>(buf.size()));
  const unsigned long layout = to.layout();
  EXPECT_EQ(to.unpack(3, buf.data()), static_cast<int>(buf.size()));
  EXPECT_NE(to.layout(), layout);
  ASSERT_EQ(to.count(3), 7);
  EXPECT_EQ(to.find(3, 1), nullptr);  // replaced, not appended
  for (int k = 0; k < 7; ++k) {
    EXPECT_EQ(to.partner(3, k), from.partner(1, k));
    expect_same(to.record(3, k).history, from.record(1, k).history);
    EXPECT_EQ(to.record(3, k).stamp, -1);
  }
  // An atom without records packs to its count alone.
  EXPECT_EQ(from.pack(0, buf.data()), 1);
  EXPECT_EQ(to.unpack(3, buf.data()), 1);
  EXPECT_EQ(to.count(3), 0);
}

// Restart packing writes the up-to-date history of each pair, also where the atom holds a copy.
TEST(BpmBondStoreUnit, RestartPackingWritesTheCurrentHistory) {
  Store s;
  s.grow(2);
  const int tag[2] = {1, 2};
  const auto local_index = [](int id) { return id - 1; };
  put(s, 0, 2, 5);  // history
  put(s, 1, 1, 4);  // stale copy
  std::vector<double> buf(s.packed_size(1));
  s.pack(
      1, buf.data(), [&](int k) -> const auto& { return s.current(1, k, tag[1], local_index); });
  Store restarted;
  restarted.grow(1);
  restarted.unpack(0, buf.data());
  ASSERT_EQ(restarted.count(0), 1);
  EXPECT_EQ(restarted.partner(0, 0), 1);
  expect_same(restarted.record(0, 0).history, history(2, 5));
  // Without the lookup the record itself is written.
  s.pack(1, buf.data());
  restarted.unpack(0, buf.data());
  expect_same(restarted.record(0, 0).history, history(1, 4));
}
