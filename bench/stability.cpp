// Stability envelope of the 2D lid-driven cavity (the set-up of tests/lbm/cavity_test.cpp: D2Q9,
// half-way bounce-back walls, the lid at y = N moving along x) at a fixed resolution N. A run is
// stable when the guard (Solver::check_stability every 100 steps: NaN, |rho/rho0 - 1| > 0.5,
// |u| > max(0.5, 2 U)) stays quiet for a fixed number of steps.
//  - Reynolds sweep: lid speed U = 0.1 (Ma 0.17), Re = U N / nu raised by bisection on
//    log(tau - 1/2) until the first failure, for BGK, TRT, and both with Smagorinsky LES.
//  - Mach sweep: Re fixed (moderate), the lid speed raised by bisection (tau follows Re).
//
//   stability [--quick] [--out DIR] [--threads T]
//
// Writes DIR/stability_runs.csv (every run), DIR/stability.csv (one row per sweep and model:
// the largest stable and smallest failing value) and one JSON line (case stability_cavity) with
// the largest stable Re per collision model.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "bench_options.hpp"
#include "json_line.hpp"
#include "lbm/io/atomic_file.hpp"
#include "lbm/lbm.hpp"
#include "validation_result.hpp"

namespace {

using lbm::BoundaryType;
using lbm::Face;

constexpr double lattice_sound_speed = 0.57735026918962576;  // 1/sqrt(3)

struct Model {
  std::string name;
  lbm::CollisionModel collision;
  double smagorinsky;
};

struct Run {
  double tau = 0, lid = 0;
  bool stable = false;
  long failed_at = 0;     // step of the guard's report (0 when stable)
  std::string violation;  // the guard's message (empty when stable)
};

struct Cavity {
  int n;
  long steps;
  double reynolds(double tau, double lid) const { return lid * n / ((tau - 0.5) / 3); }
  double tau(double reynolds, double lid) const { return 0.5 + 3 * lid * n / reynolds; }

  Run run(const Model& model, double tau, double lid) const {
    lbm::FluidConfig c;
    c.tau = tau;
    c.collision = model.collision;
    c.smagorinsky = model.smagorinsky;
    c.guard_interval = 100;
    c.guard_max_velocity = std::max(0.5, 2 * lid);
    Run r;
    r.tau = tau;
    r.lid = lid;
    lbm::Solver<lbm::D2Q9> s({n, n, 1}, c);
    for (Face f : {Face::xlo, Face::xhi, Face::ylo}) s.set_face(f, BoundaryType::wall);
    s.set_face(Face::yhi, BoundaryType::wall, {lid, 0, 0});
    try {
      s.run(steps);
      s.check_stability();
      r.stable = true;
    } catch (const lbm::InstabilityError& e) {
      r.failed_at = e.step();
      r.violation = e.what();
    }
    return r;
  }
};

// Bisection between a stable and a failing value of the parameter (`at` maps the bisection
// coordinate to a run); `iterations` halvings of the bracket. The bracket ends are run first:
// a stable `fail_end` (then `stable` is that run, a lower bound of the edge) or a failing
// `stable_end` (then `stable` is that failed run) ends the search there.
struct Edge {
  Run stable, failing;
  bool bracketed = false;  // false: the whole range was stable (or none of it)
};
template <class At>
Edge bisect(double stable_end, double fail_end, int iterations, At at, std::vector<Run>& log) {
  Edge e;
  e.stable = at(stable_end);
  log.push_back(e.stable);
  e.failing = at(fail_end);
  log.push_back(e.failing);
  if (e.failing.stable) e.stable = e.failing;
  if (!e.stable.stable || e.failing.stable) return e;
  e.bracketed = true;
  double lo = stable_end, hi = fail_end;
  for (int i = 0; i < iterations; ++i) {
    const double mid = 0.5 * (lo + hi);
    const Run r = at(mid);
    log.push_back(r);
    if (r.stable) {
      lo = mid;
      e.stable = r;
    } else {
      hi = mid;
      e.failing = r;
    }
  }
  return e;
}

// A JSON key from a model name: "BGK+LES Cs 0.1" -> prefix + "bgk_les_cs_0_1".
std::string json_key(const std::string& prefix, const std::string& model) {
  std::string key = prefix + model;
  for (char& ch : key) ch = (ch == ' ' || ch == '+' || ch == '.') ? '_' : char(std::tolower(ch));
  return key;
}

std::string limit_crossed(const Run& r) {
  const auto close = r.violation.find("); ");
  const auto open = close == std::string::npos ? close : r.violation.rfind(" (", close);
  if (open == std::string::npos) return "";
  return r.violation.substr(open + 2, close - open - 2);
}

}  // namespace

int main(int argc, char** argv) {
  const auto options = bplbm::BenchOptions::parse(argc, argv);
  const Cavity cavity{options.quick ? 64 : 128, options.quick ? 20000L : 40000L};
  const int iterations = options.quick ? 7 : 9;
  const double lid = 0.1, mach_sweep_reynolds = 400;
  const std::vector<Model> models{{"BGK", lbm::CollisionModel::bgk, 0},
                                  {"TRT", lbm::CollisionModel::trt, 0},
                                  {"BGK+LES Cs 0.1", lbm::CollisionModel::bgk, 0.1},
                                  {"TRT+LES Cs 0.1", lbm::CollisionModel::trt, 0.1},
                                  {"BGK+LES Cs 0.17", lbm::CollisionModel::bgk, 0.17},
                                  {"TRT+LES Cs 0.17", lbm::CollisionModel::trt, 0.17}};
  // Reynolds sweep over tau - 1/2 from 0.5 (Re = 6 U N) down to 1e-5, in log space.
  const double log_tau_stable = std::log(0.5), log_tau_fail = std::log(1e-5);
  // Mach sweep over the lid speed, from Ma 0.09 to Ma 1.4.
  const double lid_stable = 0.05, lid_fail = 0.8;

  std::ostringstream runs_csv, table_csv;
  runs_csv << "sweep,model,collision,smagorinsky,n,steps,tau,lid,lid_mach,reynolds,stable,"
              "failed_at_step,limit_crossed\n";
  table_csv << "sweep,model,n,steps,bracketed,stable_tau,stable_reynolds,stable_lid_mach,"
               "failing_tau,failing_reynolds,failing_lid_mach,failing_step,limit_crossed\n";
  auto add_run = [&](const char* sweep, const Model& m, const Run& r) {
    char row[512];
    std::snprintf(row, sizeof row, "%s,%s,%s,%g,%d,%ld,%.8g,%.6g,%.6g,%.6g,%d,%ld,%s\n", sweep,
                  m.name.c_str(), m.collision == lbm::CollisionModel::trt ? "TRT" : "BGK",
                  m.smagorinsky, cavity.n, cavity.steps, r.tau, r.lid, r.lid / lattice_sound_speed,
                  cavity.reynolds(r.tau, r.lid), r.stable ? 1 : 0, r.failed_at,
                  limit_crossed(r).c_str());
    runs_csv << row;
  };
  auto add_edge = [&](const char* sweep, const Model& m, const Edge& e) {
    const Run& s = e.stable;
    const Run& f = e.failing;
    char row[512];
    std::snprintf(row, sizeof row, "%s,%s,%d,%ld,%d,%.8g,%.6g,%.4g,%.8g,%.6g,%.4g,%ld,%s\n", sweep,
                  m.name.c_str(), cavity.n, cavity.steps, e.bracketed ? 1 : 0, s.tau,
                  cavity.reynolds(s.tau, s.lid), s.lid / lattice_sound_speed, f.tau,
                  cavity.reynolds(f.tau, f.lid), f.lid / lattice_sound_speed, f.failed_at,
                  limit_crossed(f).c_str());
    table_csv << row;
    if (!s.stable)
      std::printf("%-9s %-16s fails already at Re %.1f Ma %.3f (tau %.6f), step %ld: %s\n", sweep,
                  m.name.c_str(), cavity.reynolds(s.tau, s.lid), s.lid / lattice_sound_speed, s.tau,
                  s.failed_at, limit_crossed(s).c_str());
    else if (!e.bracketed)
      std::printf("%-9s %-16s stable over the whole range, up to Re %.1f Ma %.3f (tau %.6f)\n",
                  sweep, m.name.c_str(), cavity.reynolds(s.tau, s.lid), s.lid / lattice_sound_speed,
                  s.tau);
    else
      std::printf(
          "%-9s %-16s stable up to Re %9.1f Ma %.3f (tau %.6f); fails at Re %9.1f Ma "
          "%.3f, step %ld: %s\n",
          sweep, m.name.c_str(), cavity.reynolds(s.tau, s.lid), s.lid / lattice_sound_speed, s.tau,
          cavity.reynolds(f.tau, f.lid), f.lid / lattice_sound_speed, f.failed_at,
          limit_crossed(f).c_str());
    std::fflush(stdout);
  };

  bplbm::Stopwatch clock;
  bplbm::JsonLine headline;
  headline.add("case", "stability_cavity")
      .add("quantity", "largest_stable_reynolds_bgk")
      .add("resolution", cavity.n)
      .add("steps", cavity.steps)
      .add("lid_mach", lid / lattice_sound_speed);
  std::vector<Run> log;
  for (const Model& m : models) {
    log.clear();
    const Edge e = bisect(
        log_tau_stable, log_tau_fail, iterations,
        [&](double log_excess) { return cavity.run(m, 0.5 + std::exp(log_excess), lid); }, log);
    for (const Run& r : log) add_run("reynolds", m, r);
    add_edge("reynolds", m, e);
    const double re = e.stable.stable ? cavity.reynolds(e.stable.tau, lid) : std::nan("");
    if (m.name == "BGK") headline.add("value", re);
    const std::string key = json_key("re_", m.name);
    headline.add(key, re).add(key + "_bracketed", e.bracketed);
  }
  for (const Model& m : models) {
    log.clear();
    const Edge e = bisect(
        lid_stable, lid_fail, iterations,
        [&](double u) { return cavity.run(m, cavity.tau(mach_sweep_reynolds, u), u); }, log);
    for (const Run& r : log) add_run("mach", m, r);
    add_edge("mach", m, e);
    headline.add(json_key("lid_mach_", m.name),
                 e.stable.stable ? e.stable.lid / lattice_sound_speed : std::nan(""));
  }
  lbm::io::write_file_atomically(options.out + "/stability_runs.csv", runs_csv.str());
  lbm::io::write_file_atomically(options.out + "/stability.csv", table_csv.str());
  std::printf("stability: %s/stability.csv, %s/stability_runs.csv\n", options.out.c_str(),
              options.out.c_str());
  headline.add("mach_sweep_reynolds", mach_sweep_reynolds)
      .add("wall_s", clock.seconds())
      .add("threads", options.threads)
      .add("command", std::string("bench/stability.sh") + (options.quick ? " --quick" : ""))
      .emit();
  return 0;
}
