// Skipping unchanged grains (ImmersedBoundary::set_remap_tolerance): with the default tolerance 0
// the run is bitwise that of mapping every grain at every step; with a tolerance of a fraction of
// a cell the drag of a towed disc changes by a bounded amount.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "imb_test_support.hpp"
#include "validation_result.hpp"

namespace {

using imb_test::particle;
using lbm::FluidConfig;
using lbm::imb::ImmersedBoundary;
using lbm::imb::Particle;
using lbm::imb::Weighting;

// The grains of step s: one held still, one moving, one spinning in place, one held still with a
// changing velocity, one sharing cells with the still one; the list is reversed on odd tens of
// steps (a DEM code reorders its atoms).
std::vector<Particle> grains_2d(int s) {
  std::vector<Particle> grains{
      particle(11, {20.3, 15.7, 0}, 5.2),
      particle(12, {40.0 + 0.013 * s, 30.2 + 0.004 * s, 0}, 4.6, {0.013, 0.004, 0}),
      particle(13, {12.6, 36.1, 0}, 6.1, {0, 0, 0}, {0, 0, 0.002 * std::sin(0.1 * s)}),
      particle(14, {50.2, 10.4, 0}, 3.7, {0.01 * std::cos(0.2 * s), 0.0, 0}),
      particle(15, {29.0, 17.1, 0}, 4.1)};
  if (s / 10 % 2 == 1) std::reverse(grains.begin(), grains.end());
  return grains;
}

// The grains of grains_2d with the moving one moved on every fifth step only: on the other steps
// every grain keeps its coverage, except at step 1, where grain 13 starts to spin.
std::vector<Particle> grains_2d_intermittent(int s) {
  std::vector<Particle> grains = grains_2d(s);
  for (Particle& p : grains)
    if (p.id == 12) p.centre = {40.0 + 0.013 * (s / 5 * 5), 30.2 + 0.004 * (s / 5 * 5), 0};
  return grains;
}

std::vector<Particle> grains_3d(int s) {
  return {particle(1, {9.2, 10.1, 11.3}, 4.2),
          particle(2, {16.0 + 0.02 * s, 14.3, 12.2}, 3.6, {0.02, 0, 0}, {0, 0.001, 0})};
}

struct Run {
  std::vector<double> loads;    // force and torque components of every grain, every step
  std::vector<double> fluid;    // density and velocity of every cell at the end
  std::vector<int> mapped;      // particles mapped per step
  std::vector<bool> refreshed;  // steps that refreshed the velocities of unchanged packs only
};

template <class L>
Run run(const std::array<int, 3>& size, std::vector<Particle> (*grains)(int), int steps,
        double tolerance) {
  FluidConfig cfg;
  cfg.tau = 0.8;
  cfg.force = {1e-6, 2e-7, 0};
  lbm::Solver<L> fluid(size, cfg);
  ImmersedBoundary<L> imb(fluid, Weighting::noble_torczynski);
  imb.set_remap_tolerance(tolerance);
  Run result;
  for (int s = 0; s < steps; ++s) {
    imb.set_particles(grains(s));
    result.mapped.push_back(imb.mapped_particles());
    result.refreshed.push_back(imb.refreshed_only());
    fluid.step();
    for (const auto& load : imb.loads())
      for (int d = 0; d < 3; ++d) {
        result.loads.push_back(load.force[d]);
        result.loads.push_back(load.torque[d]);
      }
  }
  for (int z = 0; z < size[2]; ++z)
    for (int y = 0; y < size[1]; ++y)
      for (int x = 0; x < size[0]; ++x) {
        result.fluid.push_back(fluid.density(x, y, z));
        for (double u : fluid.velocity(x, y, z)) result.fluid.push_back(u);
      }
  return result;
}

bool bitwise_equal(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

TEST(ImbRemap, SkippingUnchangedGrainsIsBitwiseMappingEveryStep2D) {
  const auto skipping = run<lbm::D2Q9>({64, 48, 1}, grains_2d, 60, 0.0);
  const auto every = run<lbm::D2Q9>({64, 48, 1}, grains_2d, 60, -1.0);
  EXPECT_TRUE(bitwise_equal(skipping.loads, every.loads));
  EXPECT_TRUE(bitwise_equal(skipping.fluid, every.fluid));
  // Only the moving grain is mapped again (all five at the first step)...
  EXPECT_EQ(skipping.mapped[0], 5);
  for (int s = 1; s < 60; ++s) EXPECT_EQ(skipping.mapped[s], 1) << "step " << s;
  // ... against all five every step without skipping.
  for (int s = 0; s < 60; ++s) EXPECT_EQ(every.mapped[s], 5);
}

TEST(ImbRemap, SkippingUnchangedGrainsIsBitwiseMappingEveryStep3D) {
  const auto skipping = run<lbm::D3Q19>({24, 24, 24}, grains_3d, 12, 0.0);
  const auto every = run<lbm::D3Q19>({24, 24, 24}, grains_3d, 12, -1.0);
  EXPECT_TRUE(bitwise_equal(skipping.loads, every.loads));
  EXPECT_TRUE(bitwise_equal(skipping.fluid, every.fluid));
  for (int s = 1; s < 12; ++s) EXPECT_EQ(skipping.mapped[s], 1) << "step " << s;
}

// Where every grain keeps its coverage, the packs are kept and only the velocities in them are
// refreshed (spinning grains, changing velocities, shared cells): bitwise the full mapping.
TEST(ImbRemap, RefreshingTheVelocitiesOfUnchangedPacksIsBitwiseMappingEveryStep2D) {
  const auto skipping = run<lbm::D2Q9>({64, 48, 1}, grains_2d_intermittent, 60, 0.0);
  const auto every = run<lbm::D2Q9>({64, 48, 1}, grains_2d_intermittent, 60, -1.0);
  EXPECT_TRUE(bitwise_equal(skipping.loads, every.loads));
  EXPECT_TRUE(bitwise_equal(skipping.fluid, every.fluid));
  for (int s = 0; s < 60; ++s) {
    EXPECT_EQ(skipping.refreshed[s], s % 5 != 0 && s != 1) << "step " << s;
    EXPECT_FALSE(every.refreshed[s]);
  }
}

std::vector<Particle> grains_3d_intermittent(int s) {
  const int moved = s / 3 * 3;
  return {particle(1, {9.2, 10.1, 11.3}, 4.2, {0, 0, 0}, {0.001 * std::cos(0.3 * s), 0, 0}),
          particle(2, {16.0 + 0.02 * moved, 14.3, 12.2}, 3.6, {0.02, 0, 0}, {0, 0.001, 0})};
}

TEST(ImbRemap, RefreshingTheVelocitiesOfUnchangedPacksIsBitwiseMappingEveryStep3D) {
  const auto skipping = run<lbm::D3Q19>({24, 24, 24}, grains_3d_intermittent, 12, 0.0);
  const auto every = run<lbm::D3Q19>({24, 24, 24}, grains_3d_intermittent, 12, -1.0);
  EXPECT_TRUE(bitwise_equal(skipping.loads, every.loads));
  EXPECT_TRUE(bitwise_equal(skipping.fluid, every.fluid));
  for (int s = 0; s < 12; ++s) EXPECT_EQ(skipping.refreshed[s], s % 3 != 0) << "step " << s;
}

// The drag of a disc towed at u through a periodic box of fluid at rest, at every step, remapped
// when it has moved more than `tolerance` cells; `mappings`: how often it was mapped.
std::vector<double> towed_disc_drag(double u, double tolerance, long steps, long& mappings) {
  FluidConfig cfg;
  cfg.tau = 0.8;
  lbm::Solver<lbm::D2Q9> fluid({96, 64, 1}, cfg);
  ImmersedBoundary<lbm::D2Q9> imb(fluid, Weighting::noble_torczynski);
  imb.set_remap_tolerance(tolerance);
  std::vector<double> drag;
  mappings = 0;
  for (long s = 0; s < steps; ++s) {
    imb.set_particles({particle(1, {30.0 + u * s, 31.5, 0}, 6.0, {u, 0, 0})});
    mappings += imb.mapped_particles();
    fluid.step();
    drag.push_back(imb.loads()[0].force[0]);
  }
  return drag;
}

// A tolerance t lets the coverage lag the grain by up to t cells. For the towed disc at t = 0.1
// cell (u = 0.02: remapped every fifth or sixth step) the mean drag over steps 600-1000 moves by
// 3e-6 of itself (the lag averages out; bound 1e-4), the drag of single steps by up to 2.0% of the
// mean (bound 4%).
TEST(ImbRemap, ToleranceBoundsTheChangeOfTheTowedDiscDrag) {
  bplbm::Stopwatch clock;
  const double u = 0.02, tolerance = 0.1;
  const long start = 600, end = 1000;
  long mapped_every = 0, mapped_lagging = 0;
  const auto every = towed_disc_drag(u, 0.0, end, mapped_every);
  const auto lagging = towed_disc_drag(u, tolerance, end, mapped_lagging);
  EXPECT_EQ(mapped_every, end);
  EXPECT_LT(mapped_lagging, end / 5);
  double mean_every = 0.0, mean_lagging = 0.0, worst_step = 0.0;
  for (long s = start; s < end; ++s) {
    mean_every += every[s] / double(end - start);
    mean_lagging += lagging[s] / double(end - start);
  }
  for (long s = start; s < end; ++s)
    worst_step = std::max(worst_step, std::fabs(lagging[s] - every[s]) / std::fabs(mean_every));
  EXPECT_LT(worst_step, 0.04);
  EXPECT_TRUE(bplbm::report_relative("imb_remap_tolerance_drag", "mean drag, steps 600-1000",
                                     mean_lagging, mean_every, 1e-4, clock.seconds(),
                                     bplbm::JsonLine()
                                         .add("source", "the same run mapped every step")
                                         .add("remap_tolerance", tolerance)
                                         .add("mappings", mapped_lagging)
                                         .add("max_step_rel_change", worst_step)
                                         .add("radius", 6.0)
                                         .add("speed", u)
                                         .add("tau", 0.8)));
}

}  // namespace
