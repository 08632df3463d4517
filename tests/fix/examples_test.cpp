// The application example runs to completion through bplbm: the pressurised borehole breaks
// bonds (both styles and the fluid source work together) and ParaView output is written.
#include <gtest/gtest.h>

#include <fstream>

#include "bplbm_run.hpp"

TEST(Examples, HydraulicFractureBreaksBondsNearTheBorehole) {
  const auto run = bplbm_test::run_bplbm(
      "hydrofrac", std::string(BPLBM_ROOT) + "/examples/hydraulic_fracture/in.hydrofrac",
      {{"t_end", "0.03"}});
  ASSERT_EQ(run.status, 0) << bplbm_test::tail(run.text);
  const auto rows = bplbm_test::read_table(run.dir + "/breaks.txt");
  ASSERT_FALSE(rows.empty());
  const auto& last = rows.back();  // t p_borehole V_injected intact tensile shear
  ASSERT_EQ(last.size(), 6u);
  EXPECT_NEAR(last[1], 600.0 * 0.03 / 0.04, 10.0);  // the ramped borehole pressure
  EXPECT_GT(last[2], 0.0);                          // fluid was injected
  EXPECT_GT(last[4], 0.0);                          // bonds broke in tension
  for (const char* file : {"post/fluid.pvd", "post/cracks.pvd"})
    EXPECT_TRUE(std::ifstream(run.dir + "/" + file).good()) << file;
}
