// What a feature that is off costs: the time per step of one lattice with each feature of a
// coupled run on and off, against the plain kernel (lbm::Solver, BGK, periodic, nothing else) of
// the same run. "Off" variants must cost nothing: the coupled fluid (lbm::CoupledFluid, what
// fix lb/imb drives) with no grains and no sources, with its step timing on (fix lb/imb's time
// split), and the solver with zero body force. "On" variants show what each feature costs when
// used: forcing, LES, a pressure source of 1% of the cells, pressure faces, grains covering 10%.
// Each variant runs in rounds alternated with the plain kernel (plain, variant, variant, plain);
// the ratio is the median over the rounds. JSON lines: skip_features_<lattice> with one field
// per variant, and `pass` when every "off" variant is within 3% of the plain kernel.
//
//   build/bench/skip_features [--quick] [--rounds N]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "json_line.hpp"
#include "lbm/coupled_fluid.hpp"
#include "lbm/lbm.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double seconds_of(const std::function<void()>& step, int steps) {
  const auto start = Clock::now();
  for (int s = 0; s < steps; ++s) step();
  return std::chrono::duration<double>(Clock::now() - start).count();
}

struct Variant {
  std::string name;
  bool off;  // a feature that is off: must cost nothing
  std::function<void()> step;
};

std::unique_ptr<lbm::CoupledFluid> coupled(int dimension, const std::array<int, 3>& n,
                                           const lbm::FaceSpecs& faces) {
  lbm::CoupledFluidSetup setup;
  setup.dimension = dimension;
  setup.fluid.tau = 0.8;
  setup.fluid.guard_interval = 0;
  setup.faces = faces;
  lbm::mpi::Communicator comm = lbm::mpi::Communicator::self();
  lbm::mpi::Decomposition decomposition(n, {}, {true, true, true});
  return lbm::make_coupled_fluid(setup, comm, decomposition);
}

template <class L>
void run_case(const char* name, const std::array<int, 3>& n, int steps, int rounds) {
  const int dimension = L::D;
  lbm::FluidConfig plain_config;
  plain_config.tau = 0.8;
  plain_config.guard_interval = 0;
  lbm::Solver<L> plain(n, plain_config);

  lbm::FaceSpecs periodic;  // default: every face periodic
  for (auto& f : periodic) f.type = lbm::BoundaryType::periodic;
  auto off = coupled(dimension, n, periodic);
  auto timed = coupled(dimension, n, periodic);
  timed->set_timing(true);
  lbm::FluidConfig zero_force = plain_config;
  zero_force.force = {0, 0, 0};
  lbm::Solver<L> unforced(n, zero_force);

  lbm::FluidConfig forced_config = plain_config;
  forced_config.force = {1e-6, 0, 0};
  lbm::Solver<L> forced(n, forced_config);
  lbm::FluidConfig les_config = plain_config;
  les_config.smagorinsky = 0.1;
  lbm::Solver<L> les(n, les_config);

  auto with_source = coupled(dimension, n, periodic);
  {
    lbm::FluidSource source;
    source.kind = lbm::FluidSource::Kind::pressure;
    source.density = 1.001;
    const int side = std::max(1, int(std::lround(std::pow(0.01 * n[0] * n[1] * n[2], 1.0 / L::D))));
    for (int z = 0; z < (L::D == 3 ? side : 1); ++z)
      for (int y = 0; y < side; ++y)
        for (int x = 0; x < side; ++x) source.cells.push_back({x, y, z});
    source.total_cells = long(source.cells.size());
    with_source->set_sources({source});
  }
  lbm::FaceSpecs pressure_faces = periodic;
  pressure_faces[0].type = pressure_faces[1].type = lbm::BoundaryType::pressure;
  pressure_faces[0].density = 1.001;
  pressure_faces[1].density = 1.0;
  auto with_faces = coupled(dimension, n, pressure_faces);

  auto with_grains = coupled(dimension, n, periodic);
  {
    // A square grid of discs / spheres of radius 6 cells covering about 10% of the cells.
    const double r = 6.0;
    const double cell_volume_share = L::D == 2 ? 3.14159265 * r * r : 4.18879 * r * r * r;
    const double spacing = std::pow(cell_volume_share / 0.10, 1.0 / L::D);
    std::vector<lbm::imb::Particle> grains;
    int id = 0;
    for (double z = (L::D == 3 ? spacing / 2 : 0); z < (L::D == 3 ? n[2] : 1); z += spacing)
      for (double y = spacing / 2; y < n[1]; y += spacing)
        for (double x = spacing / 2; x < n[0]; x += spacing) {
          lbm::imb::Particle p;
          p.id = id++;
          p.centre = {x, y, z};
          p.radius = r;
          p.velocity = {1e-3, 0, 0};
          grains.push_back(p);
        }
    with_grains->set_particles(std::move(grains));
  }

  std::vector<Variant> variants = {
      {"coupled_no_grains_no_sources", true, [&] { off->step(); }},
      {"coupled_timing_on", true, [&] { timed->step(); }},
      {"solver_zero_force", true, [&] { unforced.step(); }},
      {"forcing", false, [&] { forced.step(); }},
      {"les", false, [&] { les.step(); }},
      {"pressure_source_1pct", false, [&] { with_source->step(); }},
      {"pressure_faces_x", false, [&] { with_faces->step(); }},
      {"grains_10pct", false, [&] { with_grains->step(); }},
  };
  auto plain_step = [&] { plain.step(); };
  for (auto& v : variants) seconds_of(v.step, 2);  // warm-up: first touch, lists
  seconds_of(plain_step, 2);

  bplbm::JsonLine line;
  line.add("case", std::string("skip_features_") + name)
      .add("cells", double(n[0]) * n[1] * n[2])
      .add("steps_per_round", steps)
      .add("rounds", rounds);
  double worst_off = 0;
  std::printf("%s %d x %d x %d, ratio to the plain kernel (median of %d rounds):\n", name, n[0],
              n[1], n[2], rounds);
  for (auto& v : variants) {
    std::vector<double> ratios;
    for (int k = 0; k < rounds; ++k) {
      const double a = seconds_of(plain_step, steps);
      const double b = seconds_of(v.step, steps) + seconds_of(v.step, steps);
      const double c = seconds_of(plain_step, steps);
      ratios.push_back(b / (a + c));
    }
    std::sort(ratios.begin(), ratios.end());
    const double median = ratios[ratios.size() / 2];
    std::printf("  %-30s %s %.3f\n", v.name.c_str(), v.off ? "off" : "on ", median);
    line.add(v.name, median);
    if (v.off) worst_off = std::max(worst_off, median - 1.0);
  }
  line.add("quantity", "worst_off_overhead").add("value", worst_off).add("target", 0.03);
  line.add("pass", worst_off <= 0.03)
      .add("command", "build/bench/skip_features")
      .add("source", "every feature off vs the plain kernel, alternated rounds in one process");
  line.emit();
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  int rounds = 9;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--quick")) quick = true;
    if (!std::strcmp(argv[i], "--rounds") && i + 1 < argc) rounds = std::atoi(argv[++i]);
  }
  if (quick) rounds = std::min(rounds, 5);
  run_case<lbm::D2Q9>("D2Q9", {512, 512, 1}, quick ? 10 : 20, rounds);
  run_case<lbm::D3Q19>("D3Q19", {96, 96, 96}, quick ? 4 : 8, rounds);
  return 0;
}
