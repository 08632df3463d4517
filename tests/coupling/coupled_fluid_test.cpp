#include "lbm/coupled_fluid.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

lbm::CoupledFluidSetup periodic_2d() {
  lbm::CoupledFluidSetup setup;
  setup.dimension = 2;
  setup.fluid.tau = 0.8;
  return setup;
}

// The output solid fraction carries the grains' IMB coverage: it sums to the disc's area.
TEST(CoupledFluid, OutputSolidFractionIsTheGrainCoverage) {
  lbm::mpi::Decomposition decomposition({40, 40, 1}, {}, {true, true, true});
  auto fluid =
      lbm::make_coupled_fluid(periodic_2d(), lbm::mpi::Communicator::self(), decomposition);
  lbm::imb::Particle disc;
  disc.id = 7;
  disc.centre = {19.3, 20.6, 0};
  disc.radius = 8.0;
  fluid->set_particles({disc});
  fluid->step();
  ASSERT_EQ(fluid->loads().size(), 1u);
  EXPECT_EQ(fluid->loads()[0].id, 7);
  double area = 0;
  for (const auto& field : fluid->output_fields())
    if (field.name == "solid_fraction")
      for (int i = 0; i < 40 * 40; ++i) area += field.components[0][i];
  EXPECT_NEAR(area, M_PI * 64.0, 1e-9);
}

// A rate source adds exactly its mass per step; a pressure source holds its cells' density.
TEST(CoupledFluid, SourcesAddMassAndHoldDensity) {
  lbm::mpi::Decomposition decomposition({20, 20, 1}, {}, {true, true, true});
  auto fluid =
      lbm::make_coupled_fluid(periodic_2d(), lbm::mpi::Communicator::self(), decomposition);
  lbm::FluidSource rate;
  rate.kind = lbm::FluidSource::Kind::rate;
  rate.cells = {{5, 5, 0}, {5, 6, 0}};
  rate.total_cells = 2;
  rate.mass_rate = 1e-3;
  lbm::FluidSource held;
  held.kind = lbm::FluidSource::Kind::pressure;
  held.cells = {{15, 15, 0}};
  held.total_cells = 1;
  held.density = 1.01;
  fluid->set_sources({rate, held});
  const double mass0 = fluid->mass();
  for (int s = 0; s < 10; ++s) fluid->step();
  EXPECT_NEAR(fluid->source_mass_added(0), 1e-2, 1e-15);
  EXPECT_NEAR(fluid->source_mean_density(1), 1.01, 1e-12);
  EXPECT_NEAR(fluid->mass() - mass0, fluid->source_mass_added(0) + fluid->source_mass_added(1),
              1e-11);
}

TEST(CoupledFluid, RejectsABadDimension) {
  lbm::mpi::Decomposition decomposition({8, 8, 1}, {}, {true, true, true});
  auto setup = periodic_2d();
  setup.dimension = 4;
  EXPECT_THROW(lbm::make_coupled_fluid(setup, lbm::mpi::Communicator::self(), decomposition),
               std::invalid_argument);
}

}  // namespace
