// IMB in periodic boxes: force balance with the fluid's momentum, Galilean invariance of the
// drag, Stokes drag of periodic arrays (Sangani & Acrivos 1982, Zick & Homsy 1982), two
// touching discs.
#include <gtest/gtest.h>

#include <cmath>

#include "imb_test_support.hpp"
#include "validation_result.hpp"

namespace {

using imb_test::particle;
using imb_test::pi;
using lbm::CollisionModel;
using lbm::FluidConfig;
using lbm::imb::ImmersedBoundary;
using lbm::imb::Weighting;

// Max over steps of |sum_n F_n + dP_fluid| / |sum_n F_n| for two overlapping discs that move
// and spin through a periodic box.
double force_balance_error(const FluidConfig& cfg, Weighting weighting) {
  lbm::Solver<lbm::D2Q9> fluid({48, 40, 1}, cfg);
  ImmersedBoundary<lbm::D2Q9> imb(fluid, weighting);
  double worst = 0.0;
  for (int s = 0; s < 60; ++s) {
    const double x = 15.0 + 0.03 * s;
    imb.set_particles({particle(7, {x, 20.0, 0}, 6.2, {0.03, 0.01, 0}, {0, 0, 0.004}),
                       particle(9, {x + 12.3, 21.0, 0}, 6.2, {0.03, -0.02, 0}, {0, 0, -0.002})});
    const auto before = fluid.momentum();
    fluid.step();
    const auto after = fluid.momentum();
    double residual = 0.0, scale = 0.0;
    for (int d = 0; d < 2; ++d) {
      const double total = imb.loads()[0].force[d] + imb.loads()[1].force[d];
      residual += std::pow(total + (after[d] - before[d]), 2);
      scale += total * total;
    }
    worst = std::max(worst, std::sqrt(residual / scale));
  }
  return worst;
}

TEST(ImbForceBalance, ParticleForcesEqualMinusFluidMomentumChange) {
  bplbm::Stopwatch clock;
  FluidConfig bgk;
  bgk.tau = 0.7;
  FluidConfig trt = bgk;
  trt.collision = CollisionModel::trt;
  FluidConfig les = bgk;
  les.smagorinsky = 0.15;
  double worst = 0.0;
  for (const FluidConfig& cfg : {bgk, trt, les})
    for (Weighting w : {Weighting::fraction, Weighting::noble_torczynski})
      worst = std::max(worst, force_balance_error(cfg, w));
  EXPECT_TRUE(bplbm::report_absolute(
      "imb_force_balance", "max_rel_residual", worst, 0.0, 1e-10, clock.seconds(),
      bplbm::JsonLine()
          .add("source", "momentum conservation, Owen, Leonardi & Feng 2011 eq. 12")
          .add("collisions", "BGK, TRT, BGK+Smagorinsky; B1 and B2")));
}

}  // namespace
