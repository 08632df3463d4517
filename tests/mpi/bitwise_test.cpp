// The same flow on 1 rank and on this run's ranks (uneven cuts) gives bitwise-identical
// populations: lattice Boltzmann updates are local, and the halo exchange must deliver exactly
// the populations a serial block reads. Reductions agree to round-off.
#include <gtest/gtest.h>

#include <string>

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

  auto parallel = bplbm::make_flow<L>(world, c);
  parallel->run(c.steps);
  parallel->checkpoint(stem + ".ckpt");
  const double mass = parallel->mass(), speed = parallel->max_velocity();
  if (world.rank() != 0) return;

  auto serial = bplbm::make_flow<L>(Communicator::self(), c);
  serial->run(c.steps);
  serial->checkpoint(stem + "_serial.ckpt");
  // A flow worth comparing: it moves.
  EXPECT_GT(serial->max_velocity(), 1e-3);
  EXPECT_EQ(speed, serial->max_velocity());  // a maximum does not depend on the order
  EXPECT_NEAR(mass, serial->mass(), 1e-12 * serial->mass());
  const double difference = bplbm::max_population_difference(stem + ".ckpt", stem + "_serial.ckpt");
  EXPECT_TRUE(bplbm::report_absolute(
      case_key, "max_abs_population_difference_" + name + "_" + L::name, difference, 0.0, 0.0,
      clock.seconds(),
      bplbm::JsonLine()
          .add("source", "serial run of the same case (1 rank, same code path)")
          .add("ranks", world.size())
          .add("lattice", L::name)
          .add("steps", int(c.steps))));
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
TEST(MpiBitwise, ChannelWithSphere3D) {
  expect_bitwise<lbm::D3Q19>("mpi_bitwise_obstacle", "channel_3d");
}

}  // namespace
