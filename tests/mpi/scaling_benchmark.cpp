// Strong scaling 1 -> 2 ranks of the distributed solver in one run, and the halo-exchange
// share of the step time. Not a test (timings never pass or fail).
//
//   mpirun -np 2 -x OMP_NUM_THREADS=1 build/tests/mpi/mpi_scaling_benchmark [--quick]
//
// For each case (D2Q9 1024^2, D3Q19 128^3, BGK, periodic) the same lattice runs alternately on
// rank 0 alone (rank 1 waits) and on both ranks (cut in two along the slowest axis), `repeats`
// times; the best time of each is kept, so both see the same machine state. Prints one JSON
// line per case: {"case":"scaling_<lattice>_2ranks","speedup":...} (json_line.hpp).
#include <mpi.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <string>

#include "json_line.hpp"
#include "lbm/lattice.hpp"
#include "lbm/mpi/distributed_solver.hpp"

namespace {

using lbm::mpi::Communicator;
using lbm::mpi::Decomposition;

struct Timing {
  double seconds = 1e300;            // best wall time of the timed steps
  double halo_fraction = 0;          // time in the halo fill / step time, in the time loop
  double aligned_halo_fraction = 0;  // the same for fills started together (no imbalance)
  int messages = 0;
  double halo_mib = 0;
};

template <class L>
Timing time_run(const Communicator& comm, const std::array<int, 3>& n, long steps) {
  std::array<std::vector<int>, 3> cuts;
  const int axis = L::D - 1;
  cuts[axis] = Decomposition::even_cuts(n[axis], comm.size());
  lbm::FluidConfig config;
  config.tau = 0.8;
  config.guard_interval = 0;
  lbm::mpi::DistributedSolver<L> fluid(comm, Decomposition(n, cuts, {true, true, true}), config);
  fluid.solver().initialize([&](long x, long y, long, double& rho, std::array<double, 3>& u) {
    u = {0.02 * std::sin(0.05 * y), 0.02 * std::cos(0.05 * x), 0};
    rho = 1;
  });
  fluid.run(std::max(2L, steps / 5));  // warm-up: first touch, caches, boundary lists
  comm.barrier();
  const double halo_before = fluid.halo().seconds();
  const double start = MPI_Wtime();
  fluid.run(steps);
  comm.barrier();
  Timing t;
  t.seconds = MPI_Wtime() - start;
  t.halo_fraction = comm.max((fluid.halo().seconds() - halo_before) / t.seconds);
  // The exchange alone, ranks aligned by a barrier before each fill: transfer + pack/unpack
  // without the wait for a slower rank.
  double aligned = 0;
  for (int i = 0; i < 10; ++i) {
    comm.barrier();
    const double before = fluid.halo().seconds();
    fluid.halo().fill(fluid.solver().block());
    aligned += fluid.halo().seconds() - before;
  }
  t.aligned_halo_fraction = comm.max(aligned / 10 / (t.seconds / steps));
  t.messages = fluid.halo().messages_per_fill();
  t.halo_mib = fluid.halo().bytes_per_fill() / 1048576.0;
  return t;
}

template <class L>
void scaling_case(const std::array<int, 3>& n, long steps, int repeats) {
  const Communicator world;
  if (world.size() != 2) throw std::runtime_error("run on exactly 2 ranks (mpirun -np 2)");
  Timing one, two;
  for (int r = 0; r < repeats; ++r) {
    if (world.rank() == 0) {
      const Timing t = time_run<L>(Communicator::self(), n, steps);
      if (t.seconds < one.seconds) one = t;
    }
    world.barrier();
    const Timing t = time_run<L>(world, n, steps);
    if (t.seconds < two.seconds) two = t;
  }
  if (world.rank() != 0) return;
  const double cells = double(n[0]) * n[1] * n[2];
  const double mlups1 = cells * steps / one.seconds / 1e6,
               mlups2 = cells * steps / two.seconds / 1e6;
  const int bytes_per_update =
      2 * L::Q * int(sizeof(double));  // one read + one write per population
  bplbm::JsonLine()
      .add("case", std::string("scaling_") + L::name + "_2ranks")
      .add("speedup", mlups2 / mlups1)
      .add("mlups_1rank", mlups1)
      .add("mlups_2ranks", mlups2)
      .add("bandwidth_gbs_1rank", mlups1 * bytes_per_update / 1e3)
      .add("bandwidth_gbs_2ranks", mlups2 * bytes_per_update / 1e3)
      .add("halo_fraction_1rank", one.halo_fraction)
      .add("halo_fraction_2ranks", two.halo_fraction)
      .add("halo_fraction_aligned_2ranks", two.aligned_halo_fraction)
      .add("halo_messages_per_step", two.messages)
      .add("halo_mib_per_step", two.halo_mib)
      .add("size", std::to_string(n[0]) + "x" + std::to_string(n[1]) + "x" + std::to_string(n[2]))
      .add("steps", int(steps))
      .add("repeats", repeats)
      .emit();
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  int status = 0;
  try {
    scaling_case<lbm::D2Q9>({1024, 1024, 1}, quick ? 20 : 100, quick ? 1 : 3);
    scaling_case<lbm::D3Q19>({128, 128, 128}, quick ? 5 : 30, quick ? 1 : 3);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mpi_scaling_benchmark: %s\n", e.what());
    status = 1;
  }
  MPI_Finalize();
  return status;
}
