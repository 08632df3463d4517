// Decomposition: boxes from cut planes, rank order, neighbours, and errors for bad cuts.
#include <gtest/gtest.h>

#include <functional>
#include <stdexcept>
#include <string>

#include "lbm/mpi/decomposition.hpp"

namespace {

using lbm::mpi::Decomposition;

TEST(Decomposition, UnevenCutsTileTheLatticeXFastest) {
  const Decomposition d({50, 30, 8}, {{{7, 40}, {12}, {}}}, {true, false, true});
  ASSERT_EQ(d.ranks(), 6);
  EXPECT_EQ(d.blocks_per_axis(), (std::array<int, 3>{3, 2, 1}));
  std::int64_t cells = 0;
  for (int r = 0; r < d.ranks(); ++r) cells += lbm::mpi::cell_count(d.box(r));
  EXPECT_EQ(cells, 50 * 30 * 8);
  // Rank 4 = block (1, 1, 0): x in [7, 40), y in [12, 30).
  const lbm::Box b = d.box(4);
  EXPECT_EQ(b.lo, (std::array<long, 3>{7, 12, 0}));
  EXPECT_EQ(b.hi, (std::array<long, 3>{40, 30, 8}));
  EXPECT_EQ(d.rank_of({1, 1, 0}), 4);
}

TEST(Decomposition, NeighboursWrapOnlyOnPeriodicAxes) {
  const Decomposition d({50, 30, 8}, {{{7, 40}, {12}, {}}}, {true, false, true});
  EXPECT_EQ(d.neighbor(0, 0, -1), 2);  // x periodic: wraps to block 2
  EXPECT_EQ(d.neighbor(2, 0, +1), 0);
  EXPECT_EQ(d.neighbor(0, 1, -1), -1);  // y walls
  EXPECT_EQ(d.neighbor(0, 1, +1), 3);
  EXPECT_EQ(d.neighbor(3, 1, +1), -1);
  EXPECT_EQ(d.neighbor(1, 2, +1), 1);  // one block along periodic z: itself
}

TEST(Decomposition, CutHelpers) {
  EXPECT_EQ(Decomposition::even_cuts(10, 3), (std::vector<int>{4, 7}));
  EXPECT_EQ(Decomposition::even_cuts(10, 1), (std::vector<int>{}));
}

void expect_invalid(const std::function<void()>& make, const std::string& part) {
  try {
    make();
    ADD_FAILURE() << "no error, expected one naming '" << part << "'";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(Decomposition, BadInputIsAClearError) {
  expect_invalid([] { Decomposition({10, 10, 1}, {{{5, 5}, {}, {}}}, {}); }, "cut plane 5");
  expect_invalid([] { Decomposition({10, 10, 1}, {{{}, {10}, {}}}, {}); }, "cut plane 10");
  expect_invalid([] { Decomposition({10, 10, 1}, {{{0}, {}, {}}}, {}); }, "cut plane 0");
  expect_invalid([] { Decomposition({10, 0, 1}, {}, {}); }, "is 0");
  expect_invalid([] { Decomposition::even_cuts(3, 4); }, "4 blocks for 3 cells");
  const Decomposition d({10, 10, 1}, {{{4}, {}, {}}}, {});
  expect_invalid([&] { d.box(2); }, "rank 2");
}

}  // namespace
