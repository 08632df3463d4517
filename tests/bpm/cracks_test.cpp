// compute bpm/cracks in a run (inputs/cracks.in): a bonded 2D bar pulled apart while it drifts
// across the processor sub-domains. The compute's counts match compute bpm/bond, the crack length
// is the broken contact widths, the breakdown record follows a pressure variable with a known
// peak, and 1 and 2 ranks give the same values.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "bplbm_run.hpp"

namespace {

constexpr int kSteps = 2000, kPeakStep = 1000;
constexpr double kSpacing = 0.001, kDt = 5.0e-6;
// Columns of cracks.txt: step, the 16 entries of c_cracks (1-based as in the doc page), then
// compute bpm/bond's intact, tension and shear counts.
constexpr int kIntact = 17, kTension = 18, kShear = 19;

bplbm_test::Vars vars(const std::string& pressure) {
  const double cy = 0.005 * std::sqrt(3.0) + 7.0 * kSpacing * std::sqrt(3.0) / 2.0;
  return {{"steps", std::to_string(kSteps)},
          {"peak_step", std::to_string(kPeakStep)},
          {"cx", "0.040"},
          {"cy", std::to_string(cy)},
          {"pressure", pressure}};
}

std::string prepare(const std::string& name) {
  const std::string dir = bplbm_test::fresh_workdir(name);
  const double lo[3] = {0.0, 0.0, -0.0005}, hi[3] = {0.08, 0.02 * std::sqrt(3.0), 0.0005};
  EXPECT_TRUE(bplbm_test::write_data(
      dir + "/hex_bar.data",
      bplbm_test::hex_packing(21, 15, kSpacing, 0.030, 0.005 * std::sqrt(3.0), false, 2500.0), lo,
      hi));
  return dir;
}

std::vector<std::vector<double>> run(const std::string& name, int ranks) {
  const std::string dir = prepare(name);
  const auto r = bplbm_test::run_bplbm(name, std::string(BPM_INPUTS) + "/cracks.in", vars("v_p"),
                                       ranks, /*keep_directory=*/true);
  EXPECT_EQ(r.status, 0) << bplbm_test::tail(r.text);
  return bplbm_test::read_table(dir + "/cracks.txt");
}

}  // namespace

TEST(BpmCracks, CountsLengthAndBreakdownOnOneAndTwoRanks) {
  const auto one = run("np1", 1);
  ASSERT_EQ(one.size(), static_cast<std::size_t>(kSteps / 100));
  ASSERT_GT(one.back()[1], 50.0) << "the case must break many bonds";
  double broken_at_peak_step = -1.0;
  for (const auto& row : one) {
    ASSERT_EQ(row.size(), 20u);
    EXPECT_EQ(row[1], row[kTension] + row[kShear]) << "step " << row[0];
    EXPECT_EQ(row[2], row[kTension]);
    EXPECT_EQ(row[3], row[kShear]);
    // Equal discs: every broken contact is one diameter wide.
    EXPECT_NEAR(row[4], row[1] * kSpacing, 1e-12) << "step " << row[0];
    EXPECT_GE(row[8], -90.0);
    EXPECT_LE(row[8], 90.0);
    EXPECT_GE(row[9], 0.0);
    EXPECT_LE(row[9], 1.0);
    EXPECT_EQ(row[7], 0.0);   // no third axis in 2D
    EXPECT_EQ(row[13], 0.0);  // nor a planarity
    EXPECT_GT(row[kIntact], 0.0);
    // The pressure 1e5 - 1e12 (t - t0)^2 rises until the peak step, then falls.
    const double t = row[0] * kDt, t0 = kPeakStep * kDt;
    const double expected_peak = row[0] <= kPeakStep ? 1.0e5 - 1.0e12 * (t - t0) * (t - t0) : 1e5;
    EXPECT_NEAR(row[14], expected_peak, 1e-6) << "step " << row[0];
    EXPECT_NEAR(row[15], std::min(t, t0), 1e-15) << "step " << row[0];
    if (row[0] == kPeakStep) broken_at_peak_step = row[1];
    if (row[0] >= kPeakStep) {
      EXPECT_EQ(row[16], broken_at_peak_step) << "step " << row[0];
    }
  }
  EXPECT_LT(broken_at_peak_step, one.back()[1]) << "bonds must also break after the peak";

  const auto two = run("np2", 2);
  ASSERT_EQ(two.size(), one.size());
  for (std::size_t k = 0; k < one.size(); ++k) {
    ASSERT_EQ(two[k].size(), one[k].size());
    for (std::size_t c = 0; c < one[k].size(); ++c)
      EXPECT_NEAR(two[k][c], one[k][c], 1e-9 * std::max(1.0, std::fabs(one[k][c])))
          << "step " << one[k][0] << " column " << c;
  }
}

// Bad input stops the run with a message naming the value and what is allowed.
TEST(BpmCracks, ClearErrors) {
  const auto log_of = [](const std::string& name, const std::string& pressure) {
    prepare(name);
    const auto r = bplbm_test::run_bplbm(name, std::string(BPM_INPUTS) + "/cracks.in",
                                         vars(pressure), 1, /*keep_directory=*/true);
    EXPECT_NE(r.status, 0);
    return r.text;
  };
  EXPECT_NE(log_of("novar", "v_nothere").find("no variable named nothere"), std::string::npos);
  EXPECT_NE(log_of("bogus", "p").find("must be v_NAME (equal-style variable), f_ID[N] or c_ID[N]"),
            std::string::npos);
  EXPECT_NE(log_of("index", "c_bonds[7]").find("compute bonds's vector has only 4 entries"),
            std::string::npos);
}
