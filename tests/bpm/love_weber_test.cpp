// The virial of pair_style bpm/contact through stock LIGGGHTS computes (inputs/love_weber.in): a
// bonded 2D hexagonal patch held on its left column and pulled by a total force F on its right
// column comes to rest; the Love-Weber mean stress of the interior grains, the sum of compute
// stress/atom over the interior region divided by the region's area, is the applied boundary
// force per length F / H (H the patch height), on 1 and 2 ranks.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "bplbm_run.hpp"
#include "validation_result.hpp"

namespace {

constexpr int kColumns = 20, kRows = 20;
constexpr double kSpacing = 1.0e-3, kForce = 2.0;
// The interior region: columns 4 to 15 of every row (12 discs a row).
constexpr double kXlo = 0.0135, kXhi = 0.0255;

std::vector<double> run(const std::string& name, int ranks) {
  const std::string dir = bplbm_test::fresh_workdir(name);
  const double lo[3] = {0.0, 0.0, -0.5 * kSpacing}, hi[3] = {0.04, 0.04, 0.5 * kSpacing};
  EXPECT_TRUE(bplbm_test::write_data(
      dir + "/hex_patch.data",
      bplbm_test::hex_packing(kColumns, kRows, kSpacing, 0.01, 0.01, false, 2500.0), lo, hi));
  const auto r = bplbm_test::run_bplbm(name, std::string(BPM_INPUTS) + "/love_weber.in",
                                       {{"force", std::to_string(kForce)},
                                        {"steps", "15000"},
                                        {"xlo", std::to_string(kXlo)},
                                        {"xhi", std::to_string(kXhi)}},
                                       ranks, /*keep_directory=*/true);
  EXPECT_EQ(r.status, 0) << bplbm_test::tail(r.text);
  const auto rows = bplbm_test::read_table(dir + "/stress.txt");
  return rows.size() == 1 ? rows[0] : std::vector<double>();
}

}  // namespace

TEST(BpmLoveWeber, StressAtomMeanStressIsTheBoundaryLoad) {
  bplbm::Stopwatch clock;
  const auto one = run("np1", 1);
  ASSERT_EQ(one.size(), 6u);
  const double row_height = kSpacing * std::sqrt(3.0) / 2.0;
  const double height = kRows * row_height;
  const double area = (kXhi - kXlo) * height;
  EXPECT_EQ(one[4], 12 * kRows);  // the region holds 12 discs of every row
  EXPECT_LT(one[5], 1e-15);       // at rest
  const double sxx = one[1] / area, syy = one[2] / area, sxy = one[3] / area;
  const double expected = kForce / height;  // tension positive
  EXPECT_LT(std::fabs(syy), 0.03 * expected);
  EXPECT_LT(std::fabs(sxy), 0.03 * expected);

  const auto two = run("np2", 2);
  ASSERT_EQ(two.size(), 6u);
  for (int c = 1; c < 4; ++c)
    EXPECT_NEAR(two[c], one[c], 1e-6 * std::fabs(one[1])) << "stress sum " << c;
  EXPECT_TRUE(bplbm::report_relative(
      "bpm_love_weber_stress", "sigma_xx", sxx, expected, 0.03, clock.seconds(),
      bplbm::JsonLine()
          .add("source", "static equilibrium: boundary force per sample height")
          .add("sigma_yy_over_sigma_xx", syy / expected)
          .add("sigma_xy_over_sigma_xx", sxy / expected)
          .add("rel_diff_2_ranks", std::fabs(two[1] - one[1]) / std::fabs(one[1]))));
}
