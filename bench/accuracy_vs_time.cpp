// Run time against error for decaying vortices in periodic boxes with exact Navier-Stokes
// solutions (the flows of tests/lbm/taylor_green_test.cpp):
//  2D: Taylor-Green vortex (Taylor & Green 1937), D2Q9.
//  3D: Arnold-Beltrami-Childress (ABC) flow, curl u = k u, decaying as exp(-nu k^2 t), D3Q19
//      (the 3D Taylor-Green vortex is not an exact solution, so it has no error to measure).
// Each setting (collision model BGK or TRT, double or float populations, tau) runs at several
// resolutions N under diffusive scaling (tau fixed, amplitude u0 ~ 1/N) at one Reynolds number
// (u0 ~ nu: a larger tau takes fewer steps at a larger Mach number) until half the amplitude has
// decayed; the error is the relative L2 velocity error there, the cost the wall time of the steps
// (best of a few repeats) and the cell updates.
//
//   accuracy_vs_time [--quick] [--out DIR] [--threads T]
//
// Schaefer & Turek (1996) benchmark 2D-1 (the set-up of tests/imb/schaefer_turek_test.cpp: Re 20,
// the cylinder an IMB disc, tau 0.7, diffusive scaling): drag coefficient cD against the
// reference for B1 and B2 weighting, BGK and TRT, several cells per diameter, each from a
// Poiseuille start until consecutive acoustic-period means of cD change by less than 1e-3 (at
// most 40 periods); the cost is the wall time of the whole run (IMB sweep included). A run the
// guard stops is a row with error nan.
//
// A disc between walls (Faxen) and square arrays of cylinders (Sangani & Acrivos 1982): the
// steady IMB drag against the reference, B1 and B2, BGK and TRT, 8-40 cells per diameter
// (settling_disc, sangani_acrivos below). The hydraulic-fracture sweeps run through bplbm
// (bench/accuracy_vs_time.sh).
//
// Writes DIR/accuracy_vs_time.csv (one row per run) and, per flow, one JSON line (case
// pareto_taylor_green, field `flow`; pareto_schaefer_turek; pareto_settling_disc;
// pareto_sangani_acrivos, field `flow`): the cheapest run reaching 1% and 5% error.
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "bench_options.hpp"
#include "imb_test_support.hpp"
#include "json_line.hpp"
#include "lbm/imb/immersed_boundary.hpp"
#include "lbm/io/atomic_file.hpp"
#include "lbm/lbm.hpp"
#include "lbm/units.hpp"
#include "validation_result.hpp"

namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double reference_tau = 0.8;  // the tau of tests/lbm/taylor_green_test.cpp

// The exact decaying flow in a periodic box of n cells (wavenumber 2 pi / n).
struct Vortex {
  int dims;
  int n;
  double tau;
  static double viscosity(double t) { return (t - 0.5) / 3; }
  double nu() const { return viscosity(tau); }
  // Ma 0.07 (2D) / 0.1 (3D) at N = 16 and tau 0.8; the same Reynolds number at every tau.
  double u0() const { return (dims == 2 ? 0.04 : 0.03) * 16 / n * nu() / viscosity(reference_tau); }
  double k() const { return 2 * pi / n; }
  // Velocity decay rate: 2 nu k^2 (2D Taylor-Green), nu k^2 (ABC flow).
  double rate() const { return (dims == 2 ? 2 : 1) * nu() * k() * k(); }
  long half_decay_steps() const { return std::lround(std::log(2.0) / rate()); }

  std::array<double, 3> velocity(double x, double y, double z, double t) const {
    const double a = u0() * std::exp(-rate() * t), kk = k();
    if (dims == 2)
      return {-a * std::cos(kk * x) * std::sin(kk * y), a * std::sin(kk * x) * std::cos(kk * y), 0};
    return {a * (std::sin(kk * z) + std::cos(kk * y)), a * (std::sin(kk * x) + std::cos(kk * z)),
            a * (std::sin(kk * y) + std::cos(kk * x))};
  }
  // Pressure: -u0^2/4 (cos 2kx + cos 2ky) decaying at twice the velocity's rate (2D);
  // -|u|^2 / 2 for a Beltrami field (3D).
  double pressure(double x, double y, double z, double t) const {
    if (dims == 2)
      return -u0() * u0() / 4 * (std::cos(2 * k() * x) + std::cos(2 * k() * y)) *
             std::exp(-2 * rate() * t);
    const auto v = velocity(x, y, z, t);
    return -0.5 * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  }
};

struct Sample {
  std::string flow, collision;
  std::string variant;  // float or double populations; B1 or B2 weighting (Schaefer-Turek)
  double tau = 0;
  int n = 0;
  long steps = 0;
  double cell_updates = 0, seconds = 0, error = 0;
  double signed_error = std::nan("");  // (value - reference) / reference, for the drag cases
  std::string setting() const {
    char t[16];
    std::snprintf(t, sizeof t, "%g", tau);
    return collision + " " + variant + " tau " + t;
  }
};

const char* name(lbm::CollisionModel m) {
  return m == lbm::CollisionModel::trt ? "TRT" : "BGK";
}

// Steps `fluid` a period at a time until consecutive period means of `value()` (read after
// each step) differ by at most `change` of the mean, at most `max_periods` periods; returns the
// last mean (NaN if the fluid went unstable, reported as `what` N=n) and counts the steps.
template <class Fluid, class Value>
double steady_mean(Fluid& fluid, long period, int max_periods, double change, Value value,
                   long& steps, const char* what, int n) {
  double mean = 0;
  steps = 0;
  try {
    for (int p = 1; p <= max_periods; ++p) {
      double sum = 0;
      for (long step = 0; step < period; ++step) {
        fluid.step();
        sum += value();
      }
      steps += period;
      const double previous = mean;
      mean = sum / period;
      if (p > 1 && std::fabs(mean - previous) <= change * std::fabs(mean)) break;
    }
  } catch (const lbm::InstabilityError& e) {  // a failed setting: no error to plot
    std::printf("%s N=%d: %s\n", what, n, e.what());
    mean = std::nan("");
  }
  return mean;
}

// The sample of an IMB drag case: `value` against `reference` (NaN where the run failed).
Sample drag_sample(const std::string& flow, lbm::CollisionModel model,
                   lbm::imb::Weighting weighting, double tau, int n, long steps,
                   double cell_updates, double seconds, double value, double reference) {
  Sample s;
  s.flow = flow;
  s.collision = name(model);
  s.variant = weighting == lbm::imb::Weighting::fraction ? "B1" : "B2";
  s.tau = tau;
  s.n = n;
  s.steps = steps;
  s.cell_updates = cell_updates;
  s.seconds = seconds;
  s.signed_error = (value - reference) / reference;
  s.error = std::fabs(s.signed_error);
  return s;
}

// One run: the relative L2 velocity error after half the decay and the fastest of the timed
// repeats (each from the initial state; repeated while they add up to under 0.3 s).
template <class L, class T>
Sample run(const Vortex& vortex, lbm::CollisionModel model) {
  lbm::FluidConfig config;
  config.tau = vortex.tau;
  config.collision = model;
  config.guard_interval = 0;
  const int n = vortex.n;
  const lbm::Extent extent = L::D == 2 ? lbm::Extent{n, n, 1} : lbm::Extent{n, n, n};
  const long steps = vortex.half_decay_steps();
  Sample s;
  s.flow = L::D == 2 ? "taylor_green_2d" : "abc_3d";
  s.collision = name(model);
  s.variant = sizeof(T) == 4 ? "float" : "double";
  s.tau = vortex.tau;
  s.n = n;
  s.steps = steps;
  s.cell_updates = double(extent[0]) * extent[1] * extent[2] * double(steps);
  s.seconds = std::numeric_limits<double>::infinity();
  double total = 0;
  for (int repeat = 0; repeat < 5 && (repeat == 0 || total < 0.3); ++repeat) {
    lbm::Solver<L, T> fluid(extent, config);
    fluid.initialize([&](long x, long y, long z, double& rho, std::array<double, 3>& u) {
      u = vortex.velocity(double(x), double(y), double(z), 0);
      rho = 1 + vortex.pressure(double(x), double(y), double(z), 0) / L::cs2;
    });
    bplbm::Stopwatch clock;
    fluid.run(steps);
    const double seconds = clock.seconds();
    total += seconds;
    s.seconds = std::min(s.seconds, seconds);
    if (repeat > 0) continue;
    double err = 0, norm = 0;
    for (int z = 0; z < extent[2]; ++z)
      for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
          const auto u = fluid.velocity(x, y, z);
          const auto ue = vortex.velocity(x, y, z, double(steps));
          for (int a = 0; a < 3; ++a) {
            err += (u[a] - ue[a]) * (u[a] - ue[a]);
            norm += ue[a] * ue[a];
          }
        }
    s.error = std::sqrt(err / norm);
  }
  return s;
}

// Schaefer-Turek 2D-1 at `cells_per_diameter`: the relative cD error of the steady state
// (reference: Schaefer & Turek 1996). Lattice placement as in the test: the channel
// height a whole number of cells, walls half a cell outside, inlet and outlet at ghost nodes.
Sample schaefer_turek(int cells_per_diameter, lbm::imb::Weighting weighting,
                      lbm::CollisionModel model) {
  constexpr double length = 2.2, height = 0.41, cylinder_x = 0.2, cylinder_y = 0.2;
  constexpr double diameter = 0.1, viscosity = 1e-3, u_max = 0.3, cd_reference = 5.57953523384;
  constexpr double st_tau = 0.7, steady_change = 1e-3;
  constexpr int max_periods = 40;
  const double dx = diameter / cells_per_diameter;
  const lbm::Units units = lbm::Units::from_tau(dx, viscosity, 1.0, st_tau);
  const int ny = int(std::lround(height / dx)), nx = int(std::lround(length / dx)) - 1;
  lbm::FluidConfig config;
  config.tau = st_tau;
  config.collision = model;
  bplbm::Stopwatch clock;
  lbm::Solver<lbm::D2Q9> fluid({nx, ny, 1}, config);
  // Poiseuille profile u(y) = 4 u_max y (H - y) / H^2 in lattice units at cell row j.
  auto inflow = [&](double, double j, double) -> std::array<double, 3> {
    const double y = (j + 0.5) * dx;
    return {units.to_lattice_velocity(4 * u_max * y * (height - y) / (height * height)), 0, 0};
  };
  fluid.set_face(lbm::Face::xlo, lbm::FaceSpec::inflow(inflow));
  fluid.set_face(lbm::Face::xhi, lbm::FaceSpec::pressure(1.0));
  fluid.set_face(lbm::Face::ylo, lbm::FaceSpec::wall());
  fluid.set_face(lbm::Face::yhi, lbm::FaceSpec::wall());
  fluid.initialize([&](long i, long j, long k, double& rho, std::array<double, 3>& u) {
    rho = 1.0;
    u = inflow(double(i), double(j), double(k));
  });
  lbm::imb::ImmersedBoundary<lbm::D2Q9> imb(fluid, weighting);
  lbm::imb::Particle disc;
  disc.id = 1;
  disc.centre = {cylinder_x / dx - 1.0, cylinder_y / dx - 0.5, 0};
  disc.radius = 0.5 * cells_per_diameter;
  imb.set_particles({disc});
  const double u_mean = units.to_lattice_velocity(2.0 / 3.0 * u_max);
  const double force_scale = 0.5 * u_mean * u_mean * cells_per_diameter;  // cD = 2 F / (U^2 D)
  // Forces averaged over the channel's quarter-wave acoustic period (see the test's header).
  const long period = std::lround(4.0 * (nx + 1) / std::sqrt(lbm::D2Q9::cs2));
  long steps = 0;
  const double cd =
      steady_mean(
          fluid, period, max_periods, steady_change, [&] { return imb.loads()[0].force[0]; }, steps,
          "schaefer_turek", cells_per_diameter) /
      force_scale;
  return drag_sample("schaefer_turek_2d1", model, weighting, st_tau, cells_per_diameter, steps,
                     double(nx) * ny * double(steps), clock.seconds(), cd, cd_reference);
}

// Faxen's wall correction for a cylinder moving midway between two plane walls W diameters apart
// at low Reynolds number: drag per length F = 4 pi mu U K (examples/validation/
// settling_disc_faxen/in.settling_disc; W = 4: K = 1.7534).
double faxen_k(double w) {
  return 1 / (std::log(w) - 0.9175 + 1.7244 / std::pow(w, 2) - 1.7302 / std::pow(w, 4) +
              2.4056 / std::pow(w, 6) - 4.5913 / std::pow(w, 8));
}

// The settling disc of examples/validation/settling_disc_faxen (W = 4) at its terminal velocity,
// seen from the disc: a fixed IMB disc of `cells_per_diameter` midway between walls moving at -U
// (along y), the fluid entering at -U through the upper face and leaving at the reference
// pressure through the lower one, 1.5 W upstream and downstream (the Stokes disturbance of a
// channel decays as exp(-4.2 |y| / width)); Re = U D / nu = 0.01. The error is that of the drag
// factor K = F / (4 pi mu U) against Faxen's, the terminal velocity's at a given weight within
// round-off of it. Steady state: consecutive means of K over acoustic periods of the channel
// length differ by < 1e-4.
Sample settling_disc(int cells_per_diameter, lbm::imb::Weighting weighting,
                     lbm::CollisionModel model) {
  constexpr double width_over_d = 4, tau = 1.1, reynolds = 0.01, steady_change = 1e-4;
  constexpr int max_periods = 200;
  const int nx = int(width_over_d) * cells_per_diameter, ny = 3 * nx;
  lbm::FluidConfig config;
  config.tau = tau;
  config.collision = model;
  const double nu = config.viscosity(), u = reynolds * nu / cells_per_diameter;
  bplbm::Stopwatch clock;
  lbm::Solver<lbm::D2Q9> fluid({nx, ny, 1}, config);
  fluid.set_face(lbm::Face::xlo, lbm::FaceSpec::wall({0, -u, 0}));
  fluid.set_face(lbm::Face::xhi, lbm::FaceSpec::wall({0, -u, 0}));
  fluid.set_face(lbm::Face::yhi, lbm::FaceSpec::inflow({0, -u, 0}));
  fluid.set_face(lbm::Face::ylo, lbm::FaceSpec::pressure(1.0));
  fluid.initialize_uniform(1.0, {0, -u, 0});
  lbm::imb::ImmersedBoundary<lbm::D2Q9> imb(fluid, weighting);
  lbm::imb::Particle disc;
  disc.id = 1;
  disc.centre = {0.5 * (nx - 1), 0.5 * (ny - 1), 0};
  disc.radius = 0.5 * cells_per_diameter;
  imb.set_particles({disc});
  const long period = std::lround(4.0 * ny / std::sqrt(lbm::D2Q9::cs2));
  long steps = 0;
  const double k = steady_mean(
                       fluid, period, max_periods, steady_change,
                       [&] { return -imb.loads()[0].force[1]; }, steps, "settling_disc",
                       cells_per_diameter) /
                   (4 * pi * nu * u);  // rho = 1: mu = nu
  const double k_reference = faxen_k(width_over_d);
  return drag_sample("settling_disc_w4", model, weighting, tau, cells_per_diameter, steps,
                     double(nx) * ny * double(steps), clock.seconds(), k, k_reference);
}

// The square array of cylinders at solid fraction c (Sangani & Acrivos 1982; the set-up of
// tests/imb/imb_periodic_test.cpp, tau 1) with about `cells_per_diameter`: the relative error of
// the Stokes drag F / (mu U).
Sample sangani_acrivos(double c, double reference, int cells_per_diameter,
                       lbm::imb::Weighting weighting, lbm::CollisionModel model) {
  lbm::FluidConfig config;
  config.tau = 1.0;
  config.collision = model;
  const int cells = int(std::lround(cells_per_diameter / (2 * std::sqrt(c / pi))));
  bplbm::Stopwatch clock;
  double drag = std::nan("");
  long steps = 0;
  try {
    const auto result = imb_test::square_array_drag(c, cells, config, weighting, reference);
    drag = result.drag;
    steps = result.steps;
  } catch (const lbm::InstabilityError& e) {
    std::printf("sangani_acrivos N=%d: %s\n", cells_per_diameter, e.what());
  }
  char flow[32];
  std::snprintf(flow, sizeof flow, "sangani_acrivos_c%g", c);
  return drag_sample(flow, model, weighting, config.tau, cells_per_diameter, steps,
                     double(cells) * cells * double(steps), clock.seconds(), drag, reference);
}

// The cheapest sample (least wall time) of `flow` whose error is at most `target` and stays so at
// every finer resolution of its setting (an error that changes sign is small at one N by luck),
// or null.
const Sample* cheapest(const std::vector<Sample>& samples, const std::string& flow, double target) {
  auto holds = [&](const Sample& s) {
    for (const Sample& finer : samples)
      if (finer.flow == flow && finer.setting() == s.setting() && finer.n >= s.n &&
          !(finer.error <= target))
        return false;
    return true;
  };
  const Sample* best = nullptr;
  for (const Sample& s : samples)
    if (s.flow == flow && holds(s) && (!best || s.seconds < best->seconds)) best = &s;
  return best;
}

void add_cheapest(bplbm::JsonLine& line, const std::string& tag, const Sample* s) {
  line.add("setting_" + tag, s ? s->setting() + " N=" + std::to_string(s->n) : "none reached")
      .add("wall_s_" + tag, s ? s->seconds : std::nan(""))
      .add("error_" + tag, s ? s->error : std::nan(""));
}

}  // namespace

int main(int argc, char** argv) {
  const auto options = bplbm::BenchOptions::parse(argc, argv);
  const std::vector<int> n2d = options.quick
                                   ? std::vector<int>{8, 12, 16, 24, 32, 48, 64, 96}
                                   : std::vector<int>{8, 12, 16, 24, 32, 48, 64, 96, 128, 192, 256};
  const std::vector<int> n3d = options.quick ? std::vector<int>{6, 8, 12, 16, 24, 32}
                                             : std::vector<int>{6, 8, 12, 16, 24, 32, 48, 64};
  std::vector<Sample> samples;
  auto report = [&](const Sample& s) {
    std::printf("%-16s %s %-6s tau %.1f N=%4d steps=%6ld  %8.4f s  %6.1f MLUPS  error %.3e\n",
                s.flow.c_str(), s.collision.c_str(), s.variant.c_str(), s.tau, s.n, s.steps,
                s.seconds, s.cell_updates / s.seconds / 1e6, s.error);
    std::fflush(stdout);
    samples.push_back(s);
  };
  // Float against double at the reference tau; tau 0.6 and 1.0 in double.
  for (auto model : {lbm::CollisionModel::bgk, lbm::CollisionModel::trt}) {
    for (int n : n2d) {
      report(run<lbm::D2Q9, double>({2, n, reference_tau}, model));
      report(run<lbm::D2Q9, float>({2, n, reference_tau}, model));
      for (double tau : {0.6, 1.0}) report(run<lbm::D2Q9, double>({2, n, tau}, model));
    }
    for (int n : n3d) {
      report(run<lbm::D3Q19, double>({3, n, reference_tau}, model));
      report(run<lbm::D3Q19, float>({3, n, reference_tau}, model));
      for (double tau : {0.6, 1.0}) report(run<lbm::D3Q19, double>({3, n, tau}, model));
    }
  }

  const std::vector<int> n_cylinder =
      options.quick ? std::vector<int>{10, 14, 20, 28} : std::vector<int>{10, 14, 20, 28, 40, 56};
  for (auto weighting : {lbm::imb::Weighting::fraction, lbm::imb::Weighting::noble_torczynski})
    for (auto model : {lbm::CollisionModel::bgk, lbm::CollisionModel::trt})
      for (int n : n_cylinder) report(schaefer_turek(n, weighting, model));

  // Discs with radius_scale 1 (the fluid sees the whole grain), 8-40 cells per diameter.
  const std::vector<int> n_disc =
      options.quick ? std::vector<int>{8, 12, 16, 24} : std::vector<int>{8, 12, 16, 24, 32, 40};
  for (auto weighting : {lbm::imb::Weighting::fraction, lbm::imb::Weighting::noble_torczynski})
    for (auto model : {lbm::CollisionModel::bgk, lbm::CollisionModel::trt}) {
      for (int n : n_disc) report(settling_disc(n, weighting, model));
      // Sangani & Acrivos (1982), table 1: F / (mu U) = 24.83 (c = 0.1), 51.53 (c = 0.2).
      for (int n : n_disc) report(sangani_acrivos(0.2, 51.53, n, weighting, model));
      if (!options.quick)
        for (int n : n_disc) report(sangani_acrivos(0.1, 24.83, n, weighting, model));
    }

  std::ostringstream csv;
  csv << "flow,collision,variant,tau,n,steps,cell_updates,wall_s,mlups,error,signed_error\n";
  for (const Sample& s : samples) {
    char row[256];
    std::snprintf(row, sizeof row, "%s,%s,%s,%g,%d,%ld,%.0f,%.6g,%.4g,%.6g,%.6g\n", s.flow.c_str(),
                  s.collision.c_str(), s.variant.c_str(), s.tau, s.n, s.steps, s.cell_updates,
                  s.seconds, s.cell_updates / s.seconds / 1e6, s.error, s.signed_error);
    csv << row;
  }
  const std::string path = options.out + "/accuracy_vs_time.csv";
  lbm::io::write_file_atomically(path, csv.str());
  std::printf("accuracy_vs_time: %zu runs -> %s\n", samples.size(), path.c_str());

  struct Case {
    const char *flow, *key, *quantity;
  };
  std::vector<Case> cases = {
      {"taylor_green_2d", "pareto_taylor_green", "wall_s_to_1pct_l2_error"},
      {"abc_3d", "pareto_taylor_green", "wall_s_to_1pct_l2_error"},
      {"schaefer_turek_2d1", "pareto_schaefer_turek", "wall_s_to_1pct_cd_error"},
      {"settling_disc_w4", "pareto_settling_disc", "wall_s_to_1pct_drag_error"},
      {"sangani_acrivos_c0.2", "pareto_sangani_acrivos", "wall_s_to_1pct_drag_error"}};
  if (!options.quick)
    cases.push_back(
        {"sangani_acrivos_c0.1", "pareto_sangani_acrivos", "wall_s_to_1pct_drag_error"});
  for (const Case& c : cases) {
    const Sample* one = cheapest(samples, c.flow, 0.01);
    bplbm::JsonLine line;
    line.add("case", c.key)
        .add("flow", c.flow)
        .add("quantity", c.quantity)
        .add("value", one ? one->seconds : std::nan(""));
    add_cheapest(line, "1pct", one);
    add_cheapest(line, "5pct", cheapest(samples, c.flow, 0.05));
    line.add("threads", options.threads)
        .add("command",
             std::string("bench/accuracy_vs_time.sh") + (options.quick ? " --quick" : ""))
        .emit();
  }
  return 0;
}
