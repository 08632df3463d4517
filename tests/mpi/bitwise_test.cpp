// The same flow on 1 rank and on this run's ranks (uneven cuts) gives bitwise-identical
// populations: lattice Boltzmann updates are local, and the halo exchange must deliver exactly
// the populations a serial block reads. Reductions agree to round-off.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "flow_cases.hpp"
#include "validation_result.hpp"

namespace {

using lbm::mpi::Communicator;

template <class L>
void expect_bitwise(const std::string& case_key, const std::string& name) {
  const bplbm::Stopwatch clock;
  const Communicator world;
  const bplbm::FlowCase c = bplbm::flow_case(name);
  const std::string stem = "bitwise_" + name + "_np" + std::to_string(world.size());

  // Overlapped and plain steps: both must give the serial populations.
  auto parallel = bplbm::make_flow<L>(world, c, lbm::HaloOverlap::on);
  EXPECT_TRUE(parallel->solver().halo_overlapped());
  const double mass0 = parallel->mass();
  parallel->run(c.steps);
  parallel->checkpoint(stem + ".ckpt");
  const double mass = parallel->mass(), speed = parallel->max_velocity();
  // Mass balance: what the open faces let out is what the lattice lost (no sources here).
  const double outflow = parallel->boundary_outflow();
  EXPECT_NEAR(mass0 - mass, outflow, 1e-12 * mass0);
  auto plain = bplbm::make_flow<L>(world, c, lbm::HaloOverlap::off);
  EXPECT_FALSE(plain->solver().halo_overlapped());
  plain->run(c.steps);
  plain->checkpoint(stem + "_plain.ckpt");
  if (world.rank() != 0) return;

  auto serial = bplbm::make_flow<L>(Communicator::self(), c);
  serial->run(c.steps);
  serial->checkpoint(stem + "_serial.ckpt");
  // A flow worth comparing: it moves.
  EXPECT_GT(serial->max_velocity(), 1e-3);
  EXPECT_EQ(speed, serial->max_velocity());  // a maximum does not depend on the order
  EXPECT_NEAR(mass, serial->mass(), 1e-12 * serial->mass());
  EXPECT_NEAR(outflow, serial->boundary_outflow(), 1e-12 * serial->mass());
  if (name == "drained_2d") {
    EXPECT_GT(std::fabs(outflow), 1e-3);  // the faces let mass through
  }
  const double difference = bplbm::max_population_difference(stem + ".ckpt", stem + "_serial.ckpt");
  EXPECT_TRUE(bplbm::report_absolute(
      case_key, "max_abs_population_difference_" + name + "_" + L::name, difference, 0.0, 0.0,
      clock.seconds(),
      bplbm::JsonLine()
          .add("source", "serial run of the same case (1 rank, same code path)")
          .add("ranks", world.size())
          .add("lattice", L::name)
          .add("steps", int(c.steps))
          .add("halo_overlap", true)));
  EXPECT_EQ(bplbm::max_population_difference(stem + "_plain.ckpt", stem + "_serial.ckpt"), 0.0)
      << "without halo overlap";
}

TEST(MpiBitwise, TaylorGreen2D) {
  expect_bitwise<lbm::D2Q9>("mpi_bitwise_taylor_green", "taylor_green_2d");
}
TEST(MpiBitwise, TaylorGreen3D) {
  expect_bitwise<lbm::D3Q19>("mpi_bitwise_taylor_green", "taylor_green_3d");
}
// D3Q27 has corner velocities: the corner ghosts come through three exchange phases.
TEST(MpiBitwise, TaylorGreen3DWithCornerVelocities) {
  expect_bitwise<lbm::D3Q27>("mpi_bitwise_taylor_green", "taylor_green_3d");
}
TEST(MpiBitwise, ChannelWithCylinder2D) {
  expect_bitwise<lbm::D2Q9>("mpi_bitwise_obstacle", "channel_2d");
}
// Pressure faces across the cut: their corner ghosts next to the cut are extrapolated from
// halo cells.
TEST(MpiBitwise, DrainedBox2D) {
  expect_bitwise<lbm::D2Q9>("mpi_bitwise_obstacle", "drained_2d");
}
TEST(MpiBitwise, ChannelWithSphere3D) {
  expect_bitwise<lbm::D3Q19>("mpi_bitwise_obstacle", "channel_3d");
}

// The automatic choice overlaps where the border sweep is a small share of the block (a cut
// across rows) and not where it is large (a cut along x of a narrow block: the first and last
// SIMD pack of every row). Where it does not overlap, the step makes no extra sweep.
TEST(HaloOverlap, AutomaticWhereTheBorderIsSmall) {
  const Communicator world;
  auto overlapped = [&](int axis, std::array<int, 3> size) {
    std::array<std::vector<int>, 3> cuts;
    cuts[axis] = lbm::mpi::Decomposition::even_cuts(size[axis], world.size());
    lbm::mpi::DistributedSolver<lbm::D2Q9> fluid(
        world, lbm::mpi::Decomposition(size, cuts, {true, true, true}), lbm::FluidConfig{});
    return fluid.solver().halo_overlapped();
  };
  // 256 rows in blocks of >= 64: border 2 rows of each, <= 3 %.
  EXPECT_TRUE(overlapped(1, {64, 256, 1}));
  // Blocks of <= 32 columns: at least 2 of 4 packs of each row are border.
  EXPECT_FALSE(overlapped(0, {32 * world.size(), 64, 1}));
}

}  // namespace
