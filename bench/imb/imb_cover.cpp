// Cost of the immersed moving boundary: time per step of the coupled kernel with 0%, 10% and 40%
// of the cells covered by discs (the square grid of r = 8 discs whose covered cells come closest
// to that fraction), relative to the plain kernel of the same run, and the mapping
// time per coupling step against the number of particles (imb_mapping_N: D2Q9 512^2, r = 4
// discs; imb_mapping_3d_spheres: D3Q19 64^3, 64 spheres of r = 4 on a cubic grid, each moved by
// 0.3 cells per mapping, also in microseconds per sphere); for the covered cases also the IMB
// sweep's part in ns per covered cell (the step less the plain kernel's time for the cells the
// bulk still updates). The machine is shared and its bandwidth drifts: the coupled and the plain
// solver run in pairs of rounds in ABBA order (plain, coupled, coupled, plain), each pair gives
// one ratio, and the result is the median over the pairs (with the extremes). JSON lines on
// stdout (and appended to $BPLBM_JSONL).
// Run: build/bench/imb/imb_cover [--quick] [--pairs N] [--steps N] [--cpu-time] [--mapping-only]
// --steps: steps per round (the mapping rounds: a tenth of it); --mapping-only: the mapping
// cases alone (to profile them); --cpu-time measures the process CPU time (all threads) instead of
// wall-clock time (with OMP_NUM_THREADS=1: the A/B measure on a loaded machine).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "json_line.hpp"
#include "lbm/imb/immersed_boundary.hpp"
#include "lbm/lbm.hpp"

namespace {

constexpr double pi = 3.14159265358979323846;
constexpr int n = 512;

bool use_cpu_time = false;

int threads() {
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

// Seconds on the chosen clock (wall-clock or process CPU time).
double now() {
  if (use_cpu_time) {
    timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// per_row^2 discs of `radius` on a square grid that fits the periodic lattice.
std::vector<lbm::imb::Particle> disc_grid(int per_row, double radius) {
  std::vector<lbm::imb::Particle> discs;
  const double spacing = double(n) / per_row;
  long id = 0;
  for (int j = 0; j < per_row; ++j)
    for (int i = 0; i < per_row; ++i) {
      lbm::imb::Particle p;
      p.id = id++;
      p.centre = {(i + 0.5) * spacing, (j + 0.5) * spacing, 0};
      p.radius = radius;
      p.velocity = {0.01, 0, 0};
      discs.push_back(p);
    }
  return discs;
}

// The grid of discs of radius 8 whose covered cells (any solid fraction > 0, the cells the IMB
// updates) come closest to the fraction `cover` of the lattice, mapped into `imb`.
template <class Imb>
std::vector<lbm::imb::Particle> map_covering(Imb& imb, double cover, double radius = 8.0) {
  std::vector<lbm::imb::Particle> best;
  double best_error = cover;  // no discs
  for (int per_row = 1; 2 * radius * per_row <= n; ++per_row) {
    auto discs = disc_grid(per_row, radius);
    imb.set_particles(discs);
    const double error = std::fabs(double(imb.covered_cells()) / (double(n) * n) - cover);
    if (error < best_error) {
      best_error = error;
      best = std::move(discs);
    }
  }
  imb.set_particles(best);
  return best;
}

// Seconds per step of `steps` steps.
template <class S>
double time_per_step(S& fluid, int steps) {
  const double t0 = now();
  fluid.run(steps);
  return (now() - t0) / steps;
}

// Ratios of time per step, coupled over plain, of `pairs` ABBA pairs of `steps`-step rounds,
// sorted, and the mean plain time per step.
struct Comparison {
  std::vector<double> ratios;
  double plain_step = 0;
  double median() const { return ratios[ratios.size() / 2]; }
};

template <class S>
Comparison compare(S& plain, S& coupled, int pairs, int steps) {
  plain.run(20);  // warm-up: first touch and caches
  coupled.run(20);
  Comparison c;
  for (int k = 0; k < pairs; ++k) {
    const double a0 = time_per_step(plain, steps);
    const double b = time_per_step(coupled, steps) + time_per_step(coupled, steps);
    const double a1 = time_per_step(plain, steps);
    c.ratios.push_back(b / (a0 + a1));
    c.plain_step += 0.5 * (a0 + a1) / pairs;
  }
  std::sort(c.ratios.begin(), c.ratios.end());
  return c;
}

// Mapping time per coupling step of `particles` (each moved by 0.3 cells in x before each
// mapping) in ABBA rounds against the plain solver's step: `pairs` pairs of steps/10 mappings.
struct Mapping {
  std::vector<double> ratios;  // mapping over plain step, sorted
  double mapping = 0, plain_step = 0;
  int repeats = 0;
  template <class Imb>
  bplbm::JsonLine json(const std::string& key, const Imb& imb, long particles, int pairs) const {
    bplbm::JsonLine line;
    line.add("case", key)
        .add("particles", particles)
        .add("covered_cells", static_cast<long>(imb.covered_cells()))
        .add("mapping_s_per_coupling_step", mapping)
        .add("mapping_relative_to_plain_step", ratios[ratios.size() / 2])
        .add("ratio_min", ratios.front())
        .add("ratio_max", ratios.back())
        .add("plain_s_per_step", plain_step)
        .add("pairs", pairs)
        .add("mappings_per_round", repeats)
        .add("clock", use_cpu_time ? "process CPU time" : "wall-clock")
        .add("threads", threads());
    return line;
  }
};

template <class S, class Imb>
Mapping time_mapping(S& plain, Imb& imb, std::vector<lbm::imb::Particle>& particles, int pairs,
                     int steps) {
  Mapping m;
  m.repeats = std::max(1, steps / 10);
  const int plain_steps = std::max(1, steps / 10);
  const auto mapping_time = [&] {
    const double t0 = now();
    for (int r = 0; r < m.repeats; ++r) {
      for (auto& p : particles) p.centre[0] += 0.3;  // moved: the covered cells change
      imb.set_particles(particles);
    }
    return (now() - t0) / m.repeats;
  };
  mapping_time();  // warm-up
  plain.run(plain_steps);
  for (int k = 0; k < pairs; ++k) {
    const double a0 = time_per_step(plain, plain_steps);
    const double b = mapping_time() + mapping_time();
    const double a1 = time_per_step(plain, plain_steps);
    m.ratios.push_back(b / (a0 + a1));
    m.mapping += 0.5 * b / pairs;
    m.plain_step += 0.5 * (a0 + a1) / pairs;
  }
  std::sort(m.ratios.begin(), m.ratios.end());
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  int steps = 200, pairs = 7;
  bool mapping_only = false;
  for (int a = 1; a < argc; ++a) {
    if (std::strcmp(argv[a], "--steps") == 0 && a + 1 < argc) steps = std::atoi(argv[++a]);
    if (std::strcmp(argv[a], "--pairs") == 0 && a + 1 < argc) pairs = std::atoi(argv[++a]);
    if (std::strcmp(argv[a], "--cpu-time") == 0) use_cpu_time = true;
    if (std::strcmp(argv[a], "--quick") == 0) pairs = 3;
    if (std::strcmp(argv[a], "--mapping-only") == 0) mapping_only = true;
  }
  if (steps < 1 || pairs < 1) {
    std::fprintf(stderr, "imb_cover: --steps and --pairs must be >= 1\n");
    return 1;
  }
  lbm::FluidConfig cfg;
  cfg.tau = 0.8;
  cfg.guard_interval = 0;

  lbm::Solver<lbm::D2Q9> plain({n, n, 1}, cfg);
  const double cells = double(n) * n;
  for (int percent : mapping_only ? std::vector<int>{} : std::vector<int>{0, 10, 40}) {
    lbm::Solver<lbm::D2Q9> fluid({n, n, 1}, cfg);
    lbm::imb::ImmersedBoundary<lbm::D2Q9> imb(fluid, lbm::imb::Weighting::noble_torczynski);
    const auto discs = map_covering(imb, percent / 100.0);
    const Comparison c = compare(plain, fluid, pairs, steps);
    const double ratio = c.median();
    // The IMB sweep's share of the step in absolute terms: the step less the plain kernel's
    // time for the cells the bulk still updates, per covered cell.
    const double swept = double(imb.swept_cells());
    const double imb_part = c.plain_step * (ratio - (1.0 - swept / cells));
    bplbm::JsonLine()
        .add("case", "imb_cover_" + std::to_string(percent))
        .add("lattice", "D2Q9 512^2 double")
        .add("covered_fraction", double(imb.covered_cells()) / cells)
        .add("particles", static_cast<long>(discs.size()))
        .add("time_per_step_relative_to_plain", ratio)
        .add("ratio_min", c.ratios.front())
        .add("ratio_max", c.ratios.back())
        .add("pairs", pairs)
        .add("steps_per_round", steps)
        .add("imb_swept_fraction", swept / cells)
        .add("imb_ns_per_covered_cell",
             imb.covered_cells() > 0 ? 1e9 * imb_part / double(imb.covered_cells()) : 0.0)
        .add("plain_ns_per_cell", 1e9 * c.plain_step / cells)
        .add("clock", use_cpu_time ? "process CPU time" : "wall-clock")
        .add("threads", threads())
        .add("mlups", cells / (ratio * c.plain_step) * 1e-6)
        .add("plain_mlups", cells / c.plain_step * 1e-6)
        .add("target", percent == 0 ? "1.0" : (percent == 40 ? "<= 1.6" : "-"))
        .emit();
  }
  // Mapping (set_particles: coverage, packs and flags) time per coupling step against the number
  // of particles, every particle moved by 0.3 cells before each mapping, relative to the plain
  // step in ABBA rounds (plain, mapping, mapping, plain) like the coupled steps above.
  for (double cover : {0.01, 0.04, 0.16, 0.4}) {
    lbm::Solver<lbm::D2Q9> fluid({n, n, 1}, cfg);
    lbm::imb::ImmersedBoundary<lbm::D2Q9> imb(fluid, lbm::imb::Weighting::noble_torczynski);
    const double radius = 4.0;  // per_row from the discs' area fraction
    auto discs = disc_grid(static_cast<int>(n / (radius * std::sqrt(pi / cover))), radius);
    const Mapping m = time_mapping(plain, imb, discs, pairs, steps);
    const long particles = static_cast<long>(discs.size());
    const std::string target = particles == 2025 ? "<= 1.0" : (particles == 784 ? "<= 0.4" : "-");
    m.json("imb_mapping_" + std::to_string(discs.size()), imb, particles, pairs)
        .add("target", target)
        .emit();
  }
  // The same for spheres of radius 4 on a cubic grid of spacing 16 in a periodic D3Q19 lattice
  // of 64^3 cells (the rim cells' covered volume is the closed form of sphere_cell_fraction).
  {
    constexpr int n3 = 64, per_row = 4;
    lbm::Solver<lbm::D3Q19> plain3({n3, n3, n3}, cfg), fluid({n3, n3, n3}, cfg);
    lbm::imb::ImmersedBoundary<lbm::D3Q19> imb(fluid, lbm::imb::Weighting::noble_torczynski);
    std::vector<lbm::imb::Particle> spheres;
    const double spacing = double(n3) / per_row;
    for (int k = 0; k < per_row; ++k)
      for (int j = 0; j < per_row; ++j)
        for (int i = 0; i < per_row; ++i) {
          lbm::imb::Particle p;
          p.id = static_cast<long>(spheres.size());
          p.centre = {(i + 0.5) * spacing, (j + 0.5) * spacing, (k + 0.5) * spacing};
          p.radius = 4.0;
          p.velocity = {0.01, 0, 0};
          spheres.push_back(p);
        }
    const Mapping m = time_mapping(plain3, imb, spheres, pairs, steps);
    m.json("imb_mapping_3d_spheres", imb, static_cast<long>(spheres.size()), pairs)
        .add("lattice", "D3Q19 64^3 double")
        .add("radius", 4.0)
        .add("mapping_us_per_sphere", 1e6 * m.mapping / double(spheres.size()))
        .add("target", "-")
        .emit();
  }
  return 0;
}
