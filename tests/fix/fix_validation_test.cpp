// Validation cases of fix lb/imb: the input scripts of examples/validation/ run through bplbm;
// each prints its result line, compared here with the reference at the tolerance.
#include <gtest/gtest.h>

#include "bplbm_run.hpp"
#include "validation_result.hpp"

namespace {

const std::string examples = BPLBM_EXAMPLES;

// Body-force Poiseuille channel through the fix, no grains: TRT (Lambda = 3/16) with half-way
// bounce-back is exact, so the steady node velocity matches g y (H - y) / (2 nu) to round-off.
TEST(FixLbImb, PoiseuilleChannelIsExact) {
  bplbm::Stopwatch clock;
  const auto run = bplbm_test::run_bplbm("poiseuille", examples + "/fix_poiseuille/in.poiseuille");
  ASSERT_EQ(run.status, 0) << bplbm_test::tail(run.text);
  const auto v = bplbm_test::numbers_after(run.text, "fix_poiseuille u_max");
  ASSERT_EQ(v.size(), 2u) << bplbm_test::tail(run.text);
  EXPECT_TRUE(bplbm::report_relative(
      "fix_poiseuille", "u_max", v[0], v[1], 1e-9, clock.seconds(),
      bplbm::JsonLine()
          .add("source", "plane Poiseuille u = g y (H - y) / (2 nu)")
          .add("resolution", "20 cells across the channel")
          .add("command", "bplbm -in examples/validation/fix_poiseuille/in.poiseuille")));
}

}  // namespace
