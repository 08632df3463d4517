// Stokes drag of a simple cubic array of spheres (IMB, D3Q19) against Zick & Homsy (1982):
// F = 6 pi mu a K U with U the superficial velocity.
#include <gtest/gtest.h>

#include <cmath>

#include "imb_test_support.hpp"
#include "validation_result.hpp"

namespace {

using imb_test::particle;
using imb_test::pi;

struct SphereCase {
  const char* key;
  double c, reference;
  int cells;
};

TEST(ImbZickHomsy, SimpleCubicArrayDragWithinFivePercent) {
  const SphereCase cases[] = {{"zick_homsy_c0.064", 0.064, 2.810, 24},
                              {"zick_homsy_c0.216", 0.216, 7.442, 24}};
  for (const SphereCase& k : cases) {
    bplbm::Stopwatch clock;
    lbm::FluidConfig cfg;
    cfg.tau = 0.7;
    const double mu = cfg.viscosity(), volume = double(k.cells) * k.cells * k.cells;
    const double radius = k.cells * std::cbrt(3.0 * k.c / (4.0 * pi));
    // Body force for U ~ 2e-4 (Re << 1); the drag adds g V_solid as in the 2D arrays
    // (imb_periodic_test.cpp): the mean pressure gradient's part on the particle volume.
    cfg.force = {2e-4 * 6.0 * pi * mu * radius * k.reference / volume, 0, 0};
    lbm::Solver<lbm::D3Q19> fluid({k.cells, k.cells, k.cells}, cfg);
    lbm::imb::ImmersedBoundary<lbm::D3Q19> imb(fluid, lbm::imb::Weighting::noble_torczynski);
    const double mid = 0.5 * k.cells - 0.5;
    imb.set_particles({particle(1, {mid, mid, mid}, radius)});
    const long steps = imb_test::run_to_steady(
        fluid, [&] { return fluid.momentum()[0]; }, 200, 2e-6, 20000);
    double solid_volume = 0.0;
    for (const auto& cell : imb.coverage().cells()) solid_volume += cell.fraction;
    const double u_superficial = fluid.momentum()[0] / volume;
    const double drag = imb.loads()[0].force[0] + cfg.force[0] * solid_volume;
    const double K = drag / (6.0 * pi * mu * radius * u_superficial);
    EXPECT_TRUE(bplbm::report_relative(k.key, "K", K, k.reference, 0.05, clock.seconds(),
                                       bplbm::JsonLine()
                                           .add("source", "Zick & Homsy 1982")
                                           .add("cells_per_diameter", 2.0 * radius)
                                           .add("unit_cell", k.cells)
                                           .add("tau", cfg.tau)
                                           .add("weighting", "B2")
                                           .add("steps", steps)));
  }
}

}  // namespace
