// A checkpoint written on 2 ranks restarts on 1 rank and on all ranks of this run (4 under
// the registered test) and continues bitwise identically to the uninterrupted 2-rank run;
// also after an odd number of steps, where the writer's populations are in the other in-place
// (AA) layout than those of the fresh solver that reads them.
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <functional>
#include <set>
#include <string>

#include "flow_cases.hpp"
#include "validation_result.hpp"

namespace {

using lbm::mpi::Communicator;

// Runs `work` on the first `ranks` ranks of the world (their own communicator); all wait.
void on_first_ranks(int ranks, const std::function<void(const Communicator&)>& work) {
  const Communicator world;
  MPI_Comm sub;
  MPI_Comm_split(MPI_COMM_WORLD, world.rank() < ranks ? 0 : MPI_UNDEFINED, world.rank(), &sub);
  if (sub != MPI_COMM_NULL) {
    work(Communicator(sub));
    MPI_Comm_free(&sub);
  }
  world.barrier();
}

// Checkpoints after `split` steps (default: half of the case's steps).
template <class L>
void expect_identical_continuation(const std::string& name, long split = -1) {
  const bplbm::Stopwatch clock;
  const Communicator world;
  const bplbm::FlowCase c = bplbm::flow_case(name);
  const long half = split >= 0 ? split : c.steps / 2;
  const int writers = std::min(2, world.size());
  const std::string stem =
      "rank_change_" + name + "_at_" + std::to_string(half) + "_np" + std::to_string(world.size());
  const std::string restart = stem + "_written_on_" + std::to_string(writers) + ".ckpt";
  const std::string reference = stem + "_uninterrupted.ckpt";

  on_first_ranks(writers, [&](const Communicator& comm) {
    auto fluid = bplbm::make_flow<L>(comm, c);
    fluid->run(half);
    fluid->checkpoint(restart);
    fluid->run(c.steps - half);
    fluid->checkpoint(reference);
  });
  const std::set<int> restart_ranks = {1, world.size()};
  for (int ranks : restart_ranks) {
    on_first_ranks(ranks, [&](const Communicator& comm) {
      auto fluid = bplbm::make_flow<L>(comm, c);
      EXPECT_EQ(fluid->restore(restart), half);
      fluid->run(c.steps - half);
      EXPECT_EQ(fluid->time_step(), c.steps);
      fluid->checkpoint(stem + "_restarted_on_" + std::to_string(ranks) + ".ckpt");
    });
  }
  if (world.rank() != 0) return;
  for (int ranks : restart_ranks) {
    const double difference = bplbm::max_population_difference(
        reference, stem + "_restarted_on_" + std::to_string(ranks) + ".ckpt");
    EXPECT_TRUE(bplbm::report_absolute("checkpoint_rank_change",
                                       "max_abs_population_difference_" + name + "_" +
                                           std::to_string(writers) + "_to_" +
                                           std::to_string(ranks) + "_ranks" +
                                           (split >= 0 ? "_at_step_" + std::to_string(half) : ""),
                                       difference, 0.0, 0.0, clock.seconds(),
                                       bplbm::JsonLine()
                                           .add("source", "uninterrupted run on the writing ranks")
                                           .add("lattice", L::name)
                                           .add("steps", int(c.steps))
                                           .add("checkpoint_step", int(half))));
  }
}

TEST(CheckpointRankChange, ChannelWithCylinder2D) {
  expect_identical_continuation<lbm::D2Q9>("channel_2d");
}
TEST(CheckpointRankChange, ChannelWithSphere3D) {
  expect_identical_continuation<lbm::D3Q19>("channel_3d");
}
TEST(CheckpointRankChange, AfterAnOddNumberOfSteps) {
  const long odd = bplbm::flow_case("channel_2d").steps / 2 + 1;
  ASSERT_EQ(odd % 2, 1);
  expect_identical_continuation<lbm::D2Q9>("channel_2d", odd);
}

}  // namespace
