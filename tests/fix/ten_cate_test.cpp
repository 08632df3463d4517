// ten Cate et al. (2002) settling sphere, cases E1 (Re 1.5) and E3 (Re 11.6), 3D D3Q19 through
// fix lb/imb at 12 cells per diameter: terminal velocity within 5% of the measured u_ref.
#include <gtest/gtest.h>

#include "bplbm_run.hpp"
#include "validation_result.hpp"

namespace {

void settle(int tc_case, const std::string& tau) {
  bplbm::Stopwatch clock;
  const std::string name = "ten_cate_e" + std::to_string(tc_case);
  const auto run = bplbm_test::run_bplbm(
      name, std::string(BPLBM_EXAMPLES) + "/ten_cate/in.ten_cate",
      {{"case", std::to_string(tc_case)}, {"dx", "1.25e-3"}, {"tau", tau}, {"t_end", "1.0"}});
  ASSERT_EQ(run.status, 0) << bplbm_test::tail(run.text);
  const auto v = bplbm_test::numbers_after(run.text, name + " u_terminal");
  ASSERT_EQ(v.size(), 2u) << bplbm_test::tail(run.text);
  EXPECT_TRUE(bplbm::report_relative(
      name, "u_terminal", v[0], v[1], 0.05, clock.seconds(),
      bplbm::JsonLine()
          .add("source", "ten Cate, Nieuwstad, Derksen & Van den Akker 2002 (PIV), u_ref")
          .add("resolution", "12 cells per diameter, 80 x 80 x 128 lattice, t = 1.0 s, tau " + tau)
          .add("command", "bplbm -in examples/validation/ten_cate/in.ten_cate -var case " +
                              std::to_string(tc_case) + " -var dx 1.25e-3 -var tau " + tau)));
}

TEST(TenCate, E1TerminalVelocity) {
  settle(1, "1.0");
}
TEST(TenCate, E3TerminalVelocity) {
  settle(3, "0.6");
}

}  // namespace
