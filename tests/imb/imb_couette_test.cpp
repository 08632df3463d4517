// A cylinder (IMB disc) rotating inside a fixed outer circle: circular Couette flow. The torque
// per unit length on the inner cylinder is T = -4 pi mu omega R1^2 R2^2 / (R2^2 - R1^2)
// (e.g. Landau & Lifshitz, Fluid Mechanics, sec. 18).
#include <gtest/gtest.h>

#include <cmath>

#include "imb_test_support.hpp"
#include "validation_result.hpp"

namespace {

using imb_test::particle;
using imb_test::pi;

TEST(ImbRotatingCylinder, CouetteTorqueWithinTwoPercent) {
  bplbm::Stopwatch clock;
  lbm::FluidConfig cfg;
  cfg.tau = 0.8;
  const int n = 68;
  const double centre = 0.5 * (n - 1), r_inner = 10.0, r_outer = 30.0, omega = 0.002;
  lbm::Solver<lbm::D2Q9> fluid({n, n, 1}, cfg);
  // The outer circle: bounce-back solid cells beyond r_outer (the half-way staircase wall).
  fluid.set_solid(
      [&](long x, long y, long) { return std::hypot(x - centre, y - centre) > r_outer; });
  lbm::imb::ImmersedBoundary<lbm::D2Q9> imb(fluid, lbm::imb::Weighting::noble_torczynski);
  imb.set_particles({particle(3, {centre, centre, 0}, r_inner, {0, 0, 0}, {0, 0, omega})});
  const double torque_ref = -4.0 * pi * cfg.viscosity() * omega * r_inner * r_inner * r_outer *
                            r_outer / (r_outer * r_outer - r_inner * r_inner);
  // The annulus flow develops in a few (R2 - R1)^2 / (pi^2 nu) = 405 steps; measure after 5000.
  // Longer runs drift (the density inside the spinning disc slowly falls, see doc/lbm_imb.md).
  const long steps = 5000;
  fluid.run(steps);
  const auto& load = imb.loads()[0];
  EXPECT_TRUE(bplbm::report_relative(
      "rotating_cylinder_torque", "torque per length", load.torque[2], torque_ref, 0.02,
      clock.seconds(),
      bplbm::JsonLine()
          .add("source", "circular Couette flow, analytic torque")
          .add("r_inner", r_inner)
          .add("r_outer", r_outer)
          .add("tau", cfg.tau)
          .add("steps", steps)
          .add("density_at_centre", fluid.density(int(centre), int(centre)))));
  // By symmetry the net force on the spinning cylinder vanishes.
  EXPECT_LT(std::hypot(load.force[0], load.force[1]), 1e-6 * std::fabs(load.torque[2]) / r_inner);
}

}  // namespace
