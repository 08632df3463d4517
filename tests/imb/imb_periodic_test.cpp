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

struct ArrayCase {
  const char* key;
  double c, reference;
  int cells;
};

TEST(ImbSanganiAcrivos, SquareArrayDragWithinThreePercent) {
  // Sangani & Acrivos (1982, Int. J. Multiphase Flow 8), table 1; >= 20 cells per diameter.
  const ArrayCase cases[] = {{"sangani_acrivos_c0.05", 0.05, 15.56, 80},
                             {"sangani_acrivos_c0.1", 0.10, 24.83, 58},
                             {"sangani_acrivos_c0.2", 0.20, 51.53, 42},
                             {"sangani_acrivos_c0.4", 0.40, 217.89, 40}};
  for (const ArrayCase& k : cases) {
    bplbm::Stopwatch clock;
    const double tau = 1.0;
    FluidConfig cfg;
    cfg.tau = tau;
    const double drag =
        imb_test::square_array_drag(k.c, k.cells, cfg, Weighting::noble_torczynski, k.reference)
            .drag;
    const double diameter = 2.0 * k.cells * std::sqrt(k.c / pi);
    EXPECT_TRUE(bplbm::report_relative(k.key, "F/(mu U)", drag, k.reference, 0.03, clock.seconds(),
                                       bplbm::JsonLine()
                                           .add("source", "Sangani & Acrivos 1982")
                                           .add("cells_per_diameter", diameter)
                                           .add("unit_cell", k.cells)
                                           .add("tau", tau)
                                           .add("weighting", "B2")));
  }
}

// Mean drag over steps [start, end) of a disc in a periodic box, either moving at +u through
// fluid initially at rest, or fixed in fluid initially moving at -u (the same flow seen from the
// disc). Both flows evolve alike by Galilean invariance.
double mean_drag(bool moving_disc, double u, long start, long end) {
  FluidConfig cfg;
  cfg.tau = 0.8;
  lbm::Solver<lbm::D2Q9> fluid({96, 64, 1}, cfg);
  fluid.initialize_uniform(1.0, {moving_disc ? 0.0 : -u, 0, 0});
  ImmersedBoundary<lbm::D2Q9> imb(fluid, Weighting::noble_torczynski);
  const double radius = 6.0;
  double sum = 0.0;
  for (long s = 0; s < end; ++s) {
    const double x = 30.0 + (moving_disc ? u * s : 0.0);
    imb.set_particles({particle(1, {x, 31.5, 0}, radius, {moving_disc ? u : 0.0, 0, 0})});
    fluid.step();
    if (s >= start) sum += imb.loads()[0].force[0];
  }
  return sum / double(end - start);
}

TEST(ImbGalileanInvariance, MovingDiscDragEqualsFixedDiscInUniformFlow) {
  bplbm::Stopwatch clock;
  const double u = 0.02;
  // 400 steps of averaging = 8 crossings of a cell by the moving disc.
  const double moving = mean_drag(true, u, 600, 1000);
  const double fixed = -mean_drag(false, u, 600, 1000);  // same drag, opposite direction
  EXPECT_TRUE(bplbm::report_relative("galilean_moving_disc", "mean drag, steps 600-1000", -moving,
                                     fixed, 0.02, clock.seconds(),
                                     bplbm::JsonLine()
                                         .add("source", "Galilean invariance (fixed disc run)")
                                         .add("radius", 6.0)
                                         .add("speed", u)
                                         .add("tau", 0.8)));
}

// Two discs touching with 1% overlap, side by side across a uniform flow: finite forces,
// equal drags and opposite lifts by the mirror symmetry y -> -y about the contact line.
TEST(ImbTouchingDiscs, ForcesFiniteAndMirrorSymmetric) {
  FluidConfig cfg;
  cfg.tau = 0.8;
  cfg.force = {2e-6, 0, 0};
  lbm::Solver<lbm::D2Q9> fluid({80, 81, 1}, cfg);
  ImmersedBoundary<lbm::D2Q9> imb(fluid, Weighting::noble_torczynski);
  const double r = 8.0, gap = 2.0 * r * 0.995;  // centre distance: overlap 1% of r
  imb.set_particles(
      {particle(1, {40.0, 40.0 - 0.5 * gap, 0}, r), particle(2, {40.0, 40.0 + 0.5 * gap, 0}, r)});
  fluid.run(3000);
  const auto& a = imb.loads()[0];
  const auto& b = imb.loads()[1];
  for (int d = 0; d < 3; ++d) {
    ASSERT_TRUE(std::isfinite(a.force[d]) && std::isfinite(b.force[d]));
    ASSERT_TRUE(std::isfinite(a.torque[d]) && std::isfinite(b.torque[d]));
  }
  EXPECT_GT(a.force[0], 0.0);  // dragged along the flow
  EXPECT_NEAR(a.force[0], b.force[0], 1e-10 * std::fabs(a.force[0]));
  EXPECT_NEAR(a.force[1], -b.force[1], 1e-10 * std::fabs(a.force[0]));
  EXPECT_NEAR(a.torque[2], -b.torque[2], 1e-10 * std::fabs(a.torque[2]) + 1e-16);
}

}  // namespace
