// Strong scaling 1 -> 2 ranks of the distributed solver in one run, the halo-exchange share of
// the step time and what overlapping the exchange with the interior sweep gains. Not a test
// (timings never pass or fail).
//
// For each case (D2Q9 1024^2, D3Q19 128^3, BGK, periodic) the same lattice runs alternately on
// rank 0 alone (rank 1 waits) and on both ranks (cut in two along the slowest axis, or along x
// with --cut-along-x: case keys scaling_<lattice>_2ranks_xcut), `repeats`
// times; the best time of each is kept, so both see the same machine state. The 2-rank runs
// are made with the halo overlap forced off and forced on (lbm::HaloOverlap), in alternating
// order; the existing fields (speedup, mlups_2ranks, halo_fraction_2ranks, ...) are those of
// the mode the solver's default (HaloOverlap::automatic) picks, `overlap_default`. New fields:
// *_overlap_off / *_overlap_on, overlap_gain = best time off / best time on, and the median,
// min and max of the per-repeat ratios (time off / time on). `load_average` is the 1-minute
// load of the machine when the case started (2 cores: above 2 the ranks share them).
// Prints one JSON line per case: {"case":"scaling_<lattice>_2ranks","speedup":...}.
//
//   mpirun -np 2 -x OMP_NUM_THREADS=1 mpi_scaling_benchmark [--quick] [--repeats N] [--cut-along-x]
#include <mpi.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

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

// The case on `comm`: cut in equal blocks along `cut_axis`, periodic, a shear wave.
template <class L>
std::unique_ptr<lbm::mpi::DistributedSolver<L>> make_fluid(const Communicator& comm,
                                                           const std::array<int, 3>& n,
                                                           int cut_axis, lbm::HaloOverlap overlap) {
  std::array<std::vector<int>, 3> cuts;
  cuts[cut_axis] = Decomposition::even_cuts(n[cut_axis], comm.size());
  lbm::FluidConfig config;
  config.tau = 0.8;
  config.guard_interval = 0;
  auto fluid = std::make_unique<lbm::mpi::DistributedSolver<L>>(
      comm, Decomposition(n, cuts, {true, true, true}), config);
  fluid->solver().set_halo_overlap(overlap);
  fluid->solver().initialize([&](long x, long y, long, double& rho, std::array<double, 3>& u) {
    u = {0.02 * std::sin(0.05 * y), 0.02 * std::cos(0.05 * x), 0};
    rho = 1;
  });
  return fluid;
}

template <class L>
Timing time_run(const Communicator& comm, const std::array<int, 3>& n, int cut_axis, long steps,
                lbm::HaloOverlap overlap = lbm::HaloOverlap::automatic) {
  const auto fluid = make_fluid<L>(comm, n, cut_axis, overlap);
  fluid->run(std::max(2L, steps / 5));  // warm-up: first touch, caches, boundary lists
  comm.barrier();
  const double halo_before = fluid->halo().seconds();
  const double start = MPI_Wtime();
  fluid->run(steps);
  comm.barrier();
  Timing t;
  t.seconds = MPI_Wtime() - start;
  t.halo_fraction = comm.max((fluid->halo().seconds() - halo_before) / t.seconds);
  // The exchange alone, ranks aligned by a barrier before each fill: transfer + pack/unpack
  // without the wait for a slower rank.
  double aligned = 0;
  for (int i = 0; i < 10; ++i) {
    comm.barrier();
    const double before = fluid->halo().seconds();
    fluid->solver().modify_populations([&](auto& block) { fluid->halo().fill(block); });
    aligned += fluid->halo().seconds() - before;
  }
  t.aligned_halo_fraction = comm.max(aligned / 10 / (t.seconds / steps));
  t.messages = fluid->halo().messages_per_fill();
  t.halo_mib = fluid->halo().bytes_per_fill() / 1048576.0;
  return t;
}

// Of sorted values.
double median(const std::vector<double>& sorted) {
  const std::size_t m = sorted.size() / 2;
  return sorted.size() % 2 ? sorted[m] : 0.5 * (sorted[m - 1] + sorted[m]);
}

// The machine's 1-minute load average (/proc/loadavg), -1 where unknown.
double load_average() {
  double load = -1;
  if (std::FILE* f = std::fopen("/proc/loadavg", "r")) {
    if (std::fscanf(f, "%lf", &load) != 1) load = -1;
    std::fclose(f);
  }
  return load;
}

// Whether the solver's default (HaloOverlap::automatic) overlaps on this case's decomposition.
template <class L>
bool overlapped_by_default(const Communicator& comm, const std::array<int, 3>& n, int cut_axis) {
  return make_fluid<L>(comm, n, cut_axis, lbm::HaloOverlap::automatic)->solver().halo_overlapped();
}

template <class L>
void scaling_case(const std::array<int, 3>& n, bool cut_along_x, long steps, int repeats) {
  const int axis = cut_along_x ? 0 : L::D - 1;
  const Communicator world;
  if (world.size() != 2) throw std::runtime_error("run on exactly 2 ranks (mpirun -np 2)");
  Timing one, off, on;
  std::vector<double> gains;  // per repeat: time with overlap off / time with overlap on
  auto keep_best = [](Timing& best, const Timing& t) {
    if (t.seconds < best.seconds) best = t;
    return t.seconds;
  };
  const double load = load_average();
  for (int r = 0; r < repeats; ++r) {
    if (world.rank() == 0) keep_best(one, time_run<L>(Communicator::self(), n, axis, steps));
    world.barrier();
    double t_off, t_on;
    if (r % 2 == 0) {
      t_off = keep_best(off, time_run<L>(world, n, axis, steps, lbm::HaloOverlap::off));
      t_on = keep_best(on, time_run<L>(world, n, axis, steps, lbm::HaloOverlap::on));
    } else {
      t_on = keep_best(on, time_run<L>(world, n, axis, steps, lbm::HaloOverlap::on));
      t_off = keep_best(off, time_run<L>(world, n, axis, steps, lbm::HaloOverlap::off));
    }
    gains.push_back(t_off / t_on);
  }
  const bool overlap_default = overlapped_by_default<L>(world, n, axis);
  if (world.rank() != 0) return;
  const Timing& two = overlap_default ? on : off;
  const double cells = double(n[0]) * n[1] * n[2];
  auto mlups = [&](const Timing& t) { return cells * steps / t.seconds / 1e6; };
  const double mlups1 = mlups(one), mlups2 = mlups(two);
  std::sort(gains.begin(), gains.end());
  const int bytes_per_update =
      2 * L::Q * int(sizeof(double));  // one read + one write per population
  bplbm::JsonLine()
      .add("case", std::string("scaling_") + L::name + "_2ranks" + (cut_along_x ? "_xcut" : ""))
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
      .add("overlap_default", overlap_default)
      .add("mlups_2ranks_overlap_off", mlups(off))
      .add("mlups_2ranks_overlap_on", mlups(on))
      .add("overlap_gain", off.seconds / on.seconds)
      .add("overlap_gain_median", median(gains))
      .add("overlap_gain_min", gains.front())
      .add("overlap_gain_max", gains.back())
      .add("halo_fraction_2ranks_overlap_off", off.halo_fraction)
      .add("halo_fraction_2ranks_overlap_on", on.halo_fraction)
      .add("load_average", load)
      .add("cut_axis", std::string(1, "xyz"[axis]))
      .add("size", std::to_string(n[0]) + "x" + std::to_string(n[1]) + "x" + std::to_string(n[2]))
      .add("steps", int(steps))
      .add("repeats", repeats)
      .emit();
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  bool quick = false, cut_along_x = false;
  int repeats = 0;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0) quick = true;
    if (std::strcmp(argv[i], "--cut-along-x") == 0) cut_along_x = true;
    if (std::strcmp(argv[i], "--repeats") == 0 && i + 1 < argc) repeats = std::atoi(argv[++i]);
  }
  if (repeats < 1) repeats = quick ? 1 : 3;
  int status = 0;
  try {
    scaling_case<lbm::D2Q9>({1024, 1024, 1}, cut_along_x, quick ? 20 : 100, repeats);
    scaling_case<lbm::D3Q19>({128, 128, 128}, cut_along_x, quick ? 5 : 30, repeats);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mpi_scaling_benchmark: %s\n", e.what());
    status = 1;
  }
  MPI_Finalize();
  return status;
}
