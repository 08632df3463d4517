// Schaefer & Turek (1996) benchmark 2D-1: steady flow at Re = 20 past a cylinder in a channel,
// the cylinder an IMB disc (Noble & Torczynski B2 weighting, TRT). Channel 2.2 x 0.41, cylinder
// radius 0.05 centred at (0.2, 0.2), nu = 1e-3, rho = 1, parabolic inflow u_max = 0.3
// (Schaefer & Turek 1996, Notes Numer. Fluid Mech. 52). cD = 2 F_x / (rho U_mean^2 D), cL likewise.
//
// Lattice placement: dx = D / N and the channel height is a whole number of cells (4.1 N, so N
// is a multiple of 10). Cell (i, j) sits at x = (i + 1) dx, y = (j + 1/2) dx: the half-way
// bounce-back walls lie at y = 0 and y = H, the inflow profile is imposed at the inlet ghost
// nodes i = -1 (x = 0; non-equilibrium extrapolation is a node boundary), the outlet pressure at
// the ghost nodes i = nx (x = L).
//
// Diffusive scaling: tau is the same at every resolution, so dt ~ dx^2 and the lattice velocity
// (and Mach number) ~ 1/N: the compressibility error ~ Ma^2 falls with the discretisation error.
//
// The velocity inlet and the pressure outlet both reflect sound, so the channel rings as a
// quarter-wave resonator of period 4 (nx + 1) / cs steps that viscosity hardly damps. Forces are
// averaged over whole periods (which removes the mode and its odd harmonics); a level is steady
// when consecutive period means change by less than `steady_change`. Grid sequencing: the
// coarsest level starts from Poiseuille flow everywhere, each finer one from the previous
// level's period-averaged fields.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "imb_test_support.hpp"
#include "lbm/units.hpp"
#include "validation_result.hpp"

namespace {

using lbm::D2Q9;

constexpr double channel_length = 2.2, channel_height = 0.41;
constexpr double cylinder_x = 0.2, cylinder_y = 0.2, cylinder_diameter = 0.1;
constexpr double viscosity = 1e-3, density = 1.0, inflow_max = 0.3;
constexpr double inflow_mean = 2.0 / 3.0 * inflow_max;  // U_mean of the parabola
constexpr double cd_reference = 5.57953523384, cl_reference = 0.010618948146;
constexpr double cl_band_low = 0.0104, cl_band_high = 0.0110;  // accepted band
constexpr double tau = 0.7;
constexpr double steady_change = 1e-3;  // relative change of consecutive period means
constexpr int max_periods = 20;
constexpr int field_sample_interval = 16;  // steps between samples of the mean fields

// Poiseuille inflow u(y) = 4 u_max y (H - y) / H^2.
double inflow(double y) {
  return 4.0 * inflow_max * y * (channel_height - y) / (channel_height * channel_height);
}

// Period-averaged physical fields of one level on its lattice.
struct MeanFlow {
  int nx = 0, ny = 0;
  double dx = 0;
  std::vector<double> pressure;  // nx * ny, x fastest
  std::vector<double> velocity;  // 2 * nx * ny, (u, v) interleaved

  // Bilinear interpolation of component `c` of `field` (`stride` values per cell) at physical
  // (x, y), clamped to the lattice.
  double at(const std::vector<double>& field, int stride, int c, double x, double y) const {
    const double gx = std::clamp(x / dx - 1.0, 0.0, nx - 1.0);
    const double gy = std::clamp(y / dx - 0.5, 0.0, ny - 1.0);
    const int i = std::min(int(gx), nx - 2), j = std::min(int(gy), ny - 2);
    const double fx = gx - i, fy = gy - j;
    auto value = [&](int a, int b) { return field[(std::size_t(b) * nx + a) * stride + c]; };
    return (1 - fy) * ((1 - fx) * value(i, j) + fx * value(i + 1, j)) +
           fy * ((1 - fx) * value(i, j + 1) + fx * value(i + 1, j + 1));
  }
};

struct LevelResult {
  int cells_per_diameter = 0;
  int nx = 0, ny = 0;
  double mach = 0, cd = 0, cl = 0;
  long steps = 0;
  bool steady = false;
};

// Runs the benchmark at N = `cells_per_diameter` to steady state, starting from `coarse` when
// it is given; returns the coefficients and leaves this level's mean fields in `mean`.
LevelResult run_level(int cells_per_diameter, const MeanFlow* coarse, MeanFlow& mean) {
  const double dx = cylinder_diameter / cells_per_diameter;
  const lbm::Units units = lbm::Units::from_tau(dx, viscosity, density, tau);
  const int ny = int(std::lround(channel_height / dx));
  const int nx = int(std::lround(channel_length / dx)) - 1;  // inlet and outlet ghost nodes
  lbm::FluidConfig cfg;
  cfg.tau = tau;
  cfg.collision = lbm::CollisionModel::trt;
  lbm::Solver<D2Q9> fluid({nx, ny, 1}, cfg);
  auto lattice_inflow = [&](double, double y, double) -> std::array<double, 3> {
    return {units.to_lattice_velocity(inflow((y + 0.5) * dx)), 0, 0};
  };
  fluid.set_face(lbm::Face::xlo, lbm::FaceSpec::inflow(lattice_inflow));
  fluid.set_face(lbm::Face::xhi, lbm::FaceSpec::pressure(1.0));
  fluid.set_face(lbm::Face::ylo, lbm::FaceSpec::wall());
  fluid.set_face(lbm::Face::yhi, lbm::FaceSpec::wall());
  if (coarse) {
    fluid.initialize([&](long i, long j, long, double& rho, std::array<double, 3>& u) {
      const double x = (i + 1) * dx, y = (j + 0.5) * dx;
      rho = units.to_lattice_density(coarse->at(coarse->pressure, 1, 0, x, y));
      u = {units.to_lattice_velocity(coarse->at(coarse->velocity, 2, 0, x, y)),
           units.to_lattice_velocity(coarse->at(coarse->velocity, 2, 1, x, y)), 0};
    });
  } else {
    fluid.initialize([&](long i, long j, long k, double& rho, std::array<double, 3>& u) {
      rho = 1.0;
      u = lattice_inflow(i, j, k);
    });
  }
  lbm::imb::ImmersedBoundary<D2Q9> imb(fluid, lbm::imb::Weighting::noble_torczynski);
  imb.set_particles({imb_test::particle(1, {cylinder_x / dx - 1.0, cylinder_y / dx - 0.5, 0},
                                        0.5 * cylinder_diameter / dx)});

  const double u_mean = units.to_lattice_velocity(inflow_mean);
  const double force_scale = 0.5 * u_mean * u_mean * cells_per_diameter;  // rho = 1
  const long period = std::lround(4.0 * (nx + 1) / std::sqrt(D2Q9::cs2));
  LevelResult result;
  result.cells_per_diameter = cells_per_diameter;
  result.nx = nx;
  result.ny = ny;
  result.mach = units.mach(inflow_max);
  std::vector<double> rho, u, rho_sum, u_sum;
  long samples = 0;
  for (int p = 1; p <= max_periods && !result.steady; ++p) {
    double force_x = 0, force_y = 0;
    rho_sum.assign(std::size_t(nx) * ny, 0.0);
    u_sum.assign(3 * rho_sum.size(), 0.0);
    samples = 0;
    for (long s = 0; s < period; ++s) {
      fluid.step();
      force_x += imb.loads()[0].force[0];
      force_y += imb.loads()[0].force[1];
      if (s % field_sample_interval != 0) continue;
      fluid.fields(rho, u);
      for (std::size_t c = 0; c < rho.size(); ++c) rho_sum[c] += rho[c];
      for (std::size_t c = 0; c < u.size(); ++c) u_sum[c] += u[c];
      ++samples;
    }
    const double cd = force_x / (period * force_scale), cl = force_y / (period * force_scale);
    result.steady = p > 1 && std::fabs(cd - result.cd) <= steady_change * std::fabs(cd) &&
                    std::fabs(cl - result.cl) <= steady_change * std::fabs(cl);
    result.cd = cd;
    result.cl = cl;
    result.steps += period;
  }
  mean.nx = nx;
  mean.ny = ny;
  mean.dx = dx;
  mean.pressure.resize(rho_sum.size());
  mean.velocity.resize(2 * rho_sum.size());
  for (std::size_t c = 0; c < rho_sum.size(); ++c) {
    mean.pressure[c] = units.pressure_of_lattice_density(rho_sum[c] / samples);
    for (int a = 0; a < 2; ++a)
      mean.velocity[2 * c + a] = u_sum[3 * c + a] / samples * units.velocity_factor();
  }
  return result;
}

// Order p of f(N) = f_inf + C N^-p through three levels N1 < N2 < N3 (bisection on the ratio of
// successive differences, which grows with p) and the extrapolated f_inf; NaN when the three
// values do not converge monotonically with an order in [0.25, 6].
std::array<double, 2> richardson(const double n[3], const double f[3]) {
  const double ratio = (f[0] - f[1]) / (f[1] - f[2]);
  auto model_ratio = [&](double p) {
    return (std::pow(n[0], -p) - std::pow(n[1], -p)) / (std::pow(n[1], -p) - std::pow(n[2], -p));
  };
  double lo = 0.25, hi = 6.0;
  if (!(ratio > model_ratio(lo) && ratio < model_ratio(hi))) return {NAN, NAN};
  for (int it = 0; it < 60; ++it)
    (model_ratio(0.5 * (lo + hi)) < ratio ? lo : hi) = 0.5 * (lo + hi);
  const double p = 0.5 * (lo + hi);
  const double extrapolated =
      f[2] - (f[1] - f[2]) * std::pow(n[2], -p) / (std::pow(n[1], -p) - std::pow(n[2], -p));
  return {p, extrapolated};
}

std::string join(const std::vector<double>& values) {
  std::ostringstream s;
  s.precision(4);
  for (std::size_t i = 0; i < values.size(); ++i) s << (i ? "," : "") << values[i];
  return s.str();
}

TEST(SchaeferTurek2D1, ImbCylinderDragAndLiftConverge) {
  bplbm::Stopwatch clock;
  // The coarsest N where cL enters its band is the result; the coarser ones show convergence.
  const std::vector<int> resolutions = {20, 30, 40, 60};
  std::vector<LevelResult> levels;
  MeanFlow previous, current;
  for (int n : resolutions) {
    levels.push_back(run_level(n, levels.empty() ? nullptr : &previous, current));
    std::swap(previous, current);
    EXPECT_TRUE(levels.back().steady)
        << "N = " << n << " not steady after " << max_periods << " acoustic periods";
  }

  std::vector<double> n_values, cd_errors, cl_errors, cd_orders, cl_orders;
  for (const LevelResult& level : levels) {
    n_values.push_back(level.cells_per_diameter);
    cd_errors.push_back(std::fabs(level.cd - cd_reference) / cd_reference);
    cl_errors.push_back(std::fabs(level.cl - cl_reference) / cl_reference);
  }
  for (std::size_t k = 1; k < levels.size(); ++k) {
    const double refinement = std::log(n_values[k] / n_values[k - 1]);
    cd_orders.push_back(std::log(cd_errors[k - 1] / cd_errors[k]) / refinement);
    cl_orders.push_back(std::log(cl_errors[k - 1] / cl_errors[k]) / refinement);
    EXPECT_LT(cd_errors[k], cd_errors[k - 1])
        << "cD error does not fall from N = " << n_values[k - 1] << " to " << n_values[k];
    EXPECT_LT(cl_errors[k], cl_errors[k - 1])
        << "cL error does not fall from N = " << n_values[k - 1] << " to " << n_values[k];
  }
  const std::size_t last = levels.size() - 1;
  const double finest_n[3] = {n_values[last - 2], n_values[last - 1], n_values[last]};
  const double cd_last[3] = {levels[last - 2].cd, levels[last - 1].cd, levels[last].cd};
  const double cl_last[3] = {levels[last - 2].cl, levels[last - 1].cl, levels[last].cl};
  const auto cd_fit = richardson(finest_n, cd_last);
  const auto cl_fit = richardson(finest_n, cl_last);

  const LevelResult& result = levels[last];
  std::ostringstream resolution;
  resolution << result.cells_per_diameter << " cells per diameter (" << result.nx << " x "
             << result.ny << " lattice), Ma " << result.mach;
  const double seconds = clock.seconds();
  auto details = [&] {
    return bplbm::JsonLine()
        .add("source", "Schaefer & Turek 1996, benchmark 2D-1 (Re 20)")
        .add("resolution", resolution.str())
        .add("cells_per_diameter", result.cells_per_diameter)
        .add("mach", result.mach)
        .add("tau", tau)
        .add("collision", "TRT")
        .add("weighting", "B2")
        .add("steps", result.steps)
        .add("convergence_cells_per_diameter", join(n_values));
  };
  EXPECT_TRUE(bplbm::report_relative("schaefer_turek_2d1_cd", "cD", result.cd, cd_reference, 0.01,
                                     seconds,
                                     details()
                                         .add("cd_rel_errors", join(cd_errors))
                                         .add("cd_observed_orders", join(cd_orders))
                                         .add("cd_richardson_order", cd_fit[0])
                                         .add("cd_richardson_value", cd_fit[1])));
  // The accepted band is asymmetric about the reference: the tolerance is its side's width.
  const double cl_tolerance =
      (result.cl < cl_reference ? cl_reference - cl_band_low : cl_band_high - cl_reference) /
      cl_reference;
  EXPECT_TRUE(bplbm::report_relative("schaefer_turek_2d1_cl", "cL", result.cl, cl_reference,
                                     cl_tolerance, seconds,
                                     details()
                                         .add("band_low", cl_band_low)
                                         .add("band_high", cl_band_high)
                                         .add("cl_rel_errors", join(cl_errors))
                                         .add("cl_observed_orders", join(cl_orders))
                                         .add("cl_richardson_order", cl_fit[0])
                                         .add("cl_richardson_value", cl_fit[1])));
}

}  // namespace
