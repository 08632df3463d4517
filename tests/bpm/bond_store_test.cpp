// fix bpm/bond's store (a bond to a deleted atom is dropped and counted, never a crash) and the
// error messages of bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "bplbm_run.hpp"

namespace {

const std::string kInputs = BPM_INPUTS;

}  // namespace

// The interior atom of a bonded hexagonal patch has six bonds; deleting it drops exactly those.
TEST(BpmBondStore, DeletedAtomDropsItsBonds) {
  const double l = 1.0e-3;
  const auto patch = bplbm_test::hex_packing(10, 10, l, 0.01, 0.01, false, 2500.0);
  const std::string dir = bplbm_test::fresh_workdir("delete");
  const double lo[3] = {0.0, 0.0, -0.5 * l}, hi[3] = {0.03, 0.03, 0.5 * l};
  ASSERT_TRUE(bplbm_test::write_data(dir + "/hex_patch.data", patch, lo, hi));
  const double hx = 0.01 + 4.0 * l, hy = 0.01 + 4.0 * l * std::sqrt(3.0) / 2.0;  // row 4, col 4
  const auto run = bplbm_test::run_bplbm("delete", kInputs + "/delete.in",
                                         {{"hx", std::to_string(hx)}, {"hy", std::to_string(hy)}},
                                         1, /*keep_directory=*/true);
  ASSERT_EQ(run.status, 0) << "see " << run.dir;
  const auto rows = bplbm_test::read_table(run.dir + "/bonds.txt");
  ASSERT_EQ(rows.size(), 2u);
  // A hexagonal patch of 10 rows (5 x 10 + 5 x 9 discs): 9 * 5 + 8 * 5 bonds along the rows and
  // 2 * 9 between each pair of adjacent rows.
  EXPECT_EQ(rows[0][1], 9 * 5 + 8 * 5 + 9 * 2 * 9);
  EXPECT_EQ(rows[0][2], 0.0);
  EXPECT_EQ(rows[1][1], rows[0][1] - 6);
  EXPECT_EQ(rows[1][2], 6.0);
}

// Bad input stops the run with a message naming the value and what is allowed.
TEST(BpmInput, ClearErrors) {
  const auto log_of = [](const std::string& name, const bplbm_test::Vars& vars) {
    const auto run = bplbm_test::run_bplbm(name, kInputs + "/two_particle.in", vars);
    EXPECT_NE(run.status, 0);
    return run.text;
  };
  bplbm_test::Vars vars = {{"contact", "linear"}, {"kn", "1.0e5"},    {"bond_fn", "1.0"},
                           {"bond_fs", "1.0"},    {"create", "none"}, {"x2", "0.002"},
                           {"v1x", "0.0"},        {"v1y", "0.0"},     {"n1", "1"},
                           {"v2x", "0.0"},        {"v2y", "0.0"},     {"n2", "1"}};
  bplbm_test::Vars stiff = vars;
  stiff[1].second = "1.0e9";  // sqrt(m/k) = 1e-7 s < the script's 1e-6 s time step
  EXPECT_NE(log_of("stiff", stiff).find("exceeds the critical time step"), std::string::npos);
  bplbm_test::Vars create = vars;
  create[4].second = "sometimes";
  EXPECT_NE(log_of("create", create).find("create = sometimes is not one of setup, step, none"),
            std::string::npos);
  bplbm_test::Vars model = vars;
  model[0].second = "hooke";
  EXPECT_NE(log_of("model", model).find("contact = hooke is not one of linear, hertz"),
            std::string::npos);
}

// A time step between 0.8 and 1 of the critical one runs, with a warning naming the fraction (a
// bonded packing blew up from 0.9 dt_c in bench/stability).
TEST(BpmInput, WarnsNearTheCriticalTimeStep) {
  // sqrt(m/k) with m = 2500 4/3 pi (1 mm)^3 and k = kn = 8.5e6: 1.110e-6 s, the script's 1e-6 s
  // time step is 0.901 of it
  const bplbm_test::Vars vars = {{"contact", "linear"}, {"kn", "8.5e6"},    {"bond_fn", "1.0"},
                                 {"bond_fs", "1.0"},    {"create", "none"}, {"x2", "0.002"},
                                 {"v1x", "0.0"},        {"v1y", "0.0"},     {"n1", "1"},
                                 {"v2x", "0.0"},        {"v2y", "0.0"},     {"n2", "1"}};
  const auto run = bplbm_test::run_bplbm("near_critical", kInputs + "/two_particle.in", vars);
  EXPECT_EQ(run.status, 0) << bplbm_test::tail(run.text);
  EXPECT_NE(run.text.find("WARNING: Pair bpm/contact: time step 1e-06 is 0.901 of the critical "
                          "time step 1.10995e-06, above 0.8"),
            std::string::npos)
      << bplbm_test::tail(run.text);
}
