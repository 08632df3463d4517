// Soak of a small coupled bonded run (reliability/in.soak, 1e5 DEM steps): fluid mass constant to
// round-off in a closed box, bond counts equal on 1 and 2 ranks, rank 0's memory flat between
// the first tenth of the run and its end.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "bplbm_run.hpp"
#include "validation_result.hpp"

namespace {

// Appends the resident size (kB) of the nearest bplbm ancestor process to rss.txt.
const char* const kRssScript =
    "p=$$\n"
    "while [ \"$p\" -gt 1 ]; do\n"
    "  if [ \"$(cat /proc/$p/comm)\" = bplbm ]; then\n"
    "    awk '/VmRSS/ {print $2}' /proc/$p/status >> rss.txt; exit 0\n"
    "  fi\n"
    "  p=$(awk '{print $4}' /proc/$p/stat)\n"
    "done\n";

TEST(FixLbImbSoak, MassBondsAndMemoryStayPut) {
  bplbm::Stopwatch clock;
  const std::string script = std::string(BPLBM_INPUTS) + "/in.soak";
  std::vector<std::vector<double>> results;
  std::vector<double> rss;
  for (int ranks : {1, 2}) {
    const std::string name = "soak" + std::to_string(ranks);
    const std::string dir = bplbm_test::fresh_workdir(name);
    ASSERT_FALSE(dir.empty());
    std::ofstream(dir + "/rss.sh") << kRssScript;
    const auto run = bplbm_test::run_bplbm(name, script, {}, ranks, true);
    ASSERT_EQ(run.status, 0) << bplbm_test::tail(run.text);
    const auto v = bplbm_test::numbers_after(run.text, "soak mass_drift");
    ASSERT_EQ(v.size(), 4u) << bplbm_test::tail(run.text);  // drift, intact, tensile, shear
    results.push_back(v);
    if (ranks == 1) {
      const auto table = bplbm_test::read_table(dir + "/rss.txt");
      ASSERT_EQ(table.size(), 2u);
      rss = {table[0][0], table[1][0]};
    }
  }
  const double drift = std::max(std::fabs(results[0][0]), std::fabs(results[1][0]));
  EXPECT_LT(drift, 1e-11);  // round-off: 5e4 LB steps of ~1e-16 each
  EXPECT_GT(results[0][1], 100);            // the patch is bonded
  EXPECT_EQ(results[0][1], results[1][1]);  // intact bonds, 1 vs 2 ranks
  EXPECT_EQ(results[0][2] + results[0][3], results[1][2] + results[1][3]);  // broken
  const double growth_kb = rss[1] - rss[0];
  EXPECT_LT(growth_kb, 1024.0) << "rank 0 grew from " << rss[0] << " kB to " << rss[1] << " kB";
  EXPECT_TRUE(bplbm::report_absolute(
      "soak_mass_conservation", "relative_mass_drift", drift, 0.0, 1e-11, clock.seconds(),
      bplbm::JsonLine()
          .add("intact_bonds_1_rank", results[0][1])
          .add("intact_bonds_2_ranks", results[1][1])
          .add("rss_growth_kb", growth_kb)
          .add("source", "bonded patch spinning in a closed box, 1e5 DEM steps, 5e4 LB steps")
          .add("command", "ctest -R fix_lb_imb_soak")));
}

}  // namespace
