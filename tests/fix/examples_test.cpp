// The application example runs to completion through bplbm: in.prepare makes a bonded sample,
// in.hydrofrac with the borehole pressure ramp (-var p_ramp) breaks bonds (the stress boundary,
// both bond styles and the fluid source work together) and ParaView output is written. The
// constant-rate default is checked by tests/hydrofrac.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "bplbm_run.hpp"

TEST(Examples, HydraulicFractureBreaksBondsNearTheBorehole) {
  setenv("OMP_NUM_THREADS", "1", 1);  // one lattice thread per run: the CI has 2 cores
  const std::string example = std::string(BPLBM_ROOT) + "/examples/hydraulic_fracture";
  const auto prepared =
      bplbm_test::run_bplbm("hydrofrac_prepare", example + "/in.prepare", {{"n_grains", "600"}});
  ASSERT_EQ(prepared.status, 0) << bplbm_test::tail(prepared.text);
  const auto run = bplbm_test::run_bplbm("hydrofrac", example + "/in.hydrofrac",
                                         {{"sample", prepared.dir + "/sample.restart"},
                                          {"p_ramp", "1200"},
                                          {"t_ramp", "0.01"},
                                          {"t_confine", "0.04"},
                                          {"t_inject", "0.015"}});
  ASSERT_EQ(run.status, 0) << bplbm_test::tail(run.text);
  const auto rows = bplbm_test::read_table(run.dir + "/breaks.txt");
  ASSERT_FALSE(rows.empty());
  // t p_borehole V_injected intact tensile shear fluid_mass density_deviation p_peak V_outflow
  const auto& last = rows.back();
  ASSERT_EQ(last.size(), 10u);
  EXPECT_NEAR(last[1], 1200.0, 10.0);  // the borehole pressure after the ramp
  EXPECT_GT(last[2], 0.0);             // fluid was injected
  EXPECT_GT(last[4], 0.0);             // bonds broke in tension
  for (const char* file : {"post/fluid.pvd", "post/cracks.pvd", "post/grains_23750.vtp"})
    EXPECT_TRUE(std::ifstream(run.dir + "/" + file).good()) << file;
}
