// Lid-driven cavity of N^3 cells, D3Q19 BGK double, the benchmark other LBM codes print (Palabos's
// examples/benchmarks/cavity3d, waLBerla's UniformGrid): walls on five faces, the lid at z = N
// moving along x, tau 0.6 (Re = U N / nu). Prints the million lattice updates per second of the
// timed steps, as those codes do, and one JSON line (case cavity3d_N).
//
//   cavity3d N STEPS [--threads T]                 (one rank; OpenMP threads, default all)
//   mpirun -np R -x OMP_NUM_THREADS=1 cavity3d N STEPS   (R ranks, cut along z)
#include <mpi.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "json_line.hpp"
#include "lbm/lattice.hpp"
#include "lbm/mpi/distributed_solver.hpp"

namespace {

int usage() {
  std::fprintf(stderr, "usage: cavity3d N STEPS [--threads T]  (N >= 8, STEPS >= 1)\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  lbm::mpi::Communicator comm(MPI_COMM_WORLD);
  if (argc < 3) return usage();
  const int n = std::atoi(argv[1]);
  const long steps = std::atol(argv[2]);
  int threads = 0;
  for (int i = 3; i + 1 < argc; i += 2)
    if (std::string(argv[i]) == "--threads") threads = std::atoi(argv[i + 1]);
  if (n < 8 || steps < 1 || n < 2 * comm.size()) return usage();
#ifdef _OPENMP
  if (threads > 0) omp_set_num_threads(threads);
  const int used_threads = omp_get_max_threads();
#else
  const int used_threads = 1;
#endif

  const double lid = 0.05;
  lbm::FluidConfig config;
  config.tau = 0.6;
  config.guard_interval = 0;
  std::array<std::vector<int>, 3> cuts;
  cuts[2] = lbm::mpi::Decomposition::even_cuts(n, comm.size());
  lbm::mpi::DistributedSolver<lbm::D3Q19> fluid(
      comm, lbm::mpi::Decomposition({n, n, n}, cuts, {false, false, false}), config);
  for (lbm::Face f :
       {lbm::Face::xlo, lbm::Face::xhi, lbm::Face::ylo, lbm::Face::yhi, lbm::Face::zlo})
    fluid.solver().set_face(f, lbm::BoundaryType::wall);
  fluid.solver().set_face(lbm::Face::zhi, lbm::BoundaryType::wall, {lid, 0, 0});

  fluid.run(std::max(2L, steps / 10));  // warm-up: first touch, boundary lists
  comm.barrier();
  const double start = MPI_Wtime();
  fluid.run(steps);
  comm.barrier();
  const double seconds = MPI_Wtime() - start;
  const double mlups = double(n) * n * n * double(steps) / seconds / 1e6;
  const double reynolds = lid * n / ((config.tau - 0.5) / 3.0);
  if (comm.rank() == 0) {
    std::printf(
        "cavity3d %d^3, D3Q19 BGK double, %d rank(s) x %d thread(s), %ld steps: %.3f s, "
        "%.1f MLUPS (Re %.0f)\n",
        n, comm.size(), used_threads, steps, seconds, mlups, reynolds);
    bplbm::JsonLine()
        .add("case", "cavity3d_" + std::to_string(n))
        .add("quantity", "mlups")
        .add("value", mlups)
        .add("ranks", comm.size())
        .add("threads", used_threads)
        .add("steps", double(steps))
        .add("wall_s", seconds)
        .add("reynolds", reynolds)
        .add("command", "build/bench/cavity3d " + std::to_string(n) + " " + std::to_string(steps))
        .emit();
  }
  MPI_Finalize();
  return 0;
}
