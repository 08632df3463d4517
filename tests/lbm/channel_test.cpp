// Channel flows against their analytic solutions: body-force Poiseuille (BGK at the magic tau,
// TRT with Lambda = 3/16 at any tau: exact to round-off with half-way bounce-back), Couette,
// and pressure / velocity boundaries (flow rate within 1%, no mass drift).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "lbm/lbm.hpp"
#include "validation_result.hpp"

namespace {

using lbm::BoundaryType;
using lbm::CollisionModel;
using lbm::Face;

// Runs until the centre-line velocity changes by less than `tol` (relative) over `chunk`
// steps; returns the number of steps.
template <class S>
long run_to_steady(S& s, const std::array<int, 3>& probe, double tol, long chunk, long max_steps) {
  double last = s.velocity(probe[0], probe[1], probe[2])[0];
  long steps = 0;
  while (steps < max_steps) {
    s.run(chunk);
    steps += chunk;
    const double now = s.velocity(probe[0], probe[1], probe[2])[0];
    if (std::fabs(now - last) <= tol * std::fabs(now)) break;
    last = now;
  }
  return steps;
}

// Max over the channel of |u - u_exact| / u_max for plane Poiseuille flow driven by a body
// force g along x between half-way walls at y = -1/2 and y = H - 1/2:
// u(y) = g (y + 1/2)(H - 1/2 - y) / (2 nu)  (rho0 = 1).
template <class L>
double force_poiseuille_error(CollisionModel model, double tau, int height, long& steps) {
  lbm::FluidConfig c;
  c.tau = tau;
  c.collision = model;
  c.force = {1e-6, 0, 0};
  const lbm::Extent n = L::D == 2 ? lbm::Extent{8, height, 1} : lbm::Extent{8, height, 4};
  lbm::Solver<L> s(n, c);
  s.set_face(Face::ylo, BoundaryType::wall);
  s.set_face(Face::yhi, BoundaryType::wall);
  steps = run_to_steady(s, {0, height / 2, 0}, 1e-14, 500, 400000);
  const double nu = c.viscosity(), g = c.force[0];
  const double u_max = g * height * height / (8 * nu);
  double error = 0;
  for (int y = 0; y < height; ++y) {
    const double yw = y + 0.5;
    const double exact = g * yw * (height - yw) / (2 * nu);
    for (int x = 0; x < n[0]; ++x)
      error = std::max(error, std::fabs(s.velocity(x, y, n[2] / 2)[0] - exact) / u_max);
  }
  return error;
}

TEST(Poiseuille, BgkExactAtMagicTau) {
  bplbm::Stopwatch clock;
  const double tau = 0.5 + std::sqrt(3.0 / 16.0);
  long steps;
  const double error = force_poiseuille_error<lbm::D2Q9>(CollisionModel::bgk, tau, 16, steps);
  EXPECT_TRUE(bplbm::report_absolute(
      "poiseuille_force_bgk", "max_rel_velocity_error", error, 0, 1e-10, clock.seconds(),
      bplbm::JsonLine()
          .add("source",
               "analytic plane Poiseuille; BGK + half-way bounce-back exact at tau = "
               "1/2 + sqrt(3/16) (Ginzburg & d'Humieres 2003)")
          .add("lattice", "D2Q9")
          .add("resolution", 16)
          .add("tau", tau)
          .add("steps", steps)));
  // Control: away from the magic tau BGK + bounce-back has an O(1/H^2) wall-slip error.
  EXPECT_GT(force_poiseuille_error<lbm::D2Q9>(CollisionModel::bgk, 1.5, 16, steps), 1e-3);
}

TEST(Poiseuille, TrtMagicExactForAnyTau) {
  bplbm::Stopwatch clock;
  double worst = 0;
  long steps_total = 0;
  for (double tau : {0.55, 0.8, 1.5, 3.0}) {
    long steps;
    worst = std::max(worst, force_poiseuille_error<lbm::D2Q9>(CollisionModel::trt, tau, 12, steps));
    steps_total += steps;
  }
  long steps;
  worst = std::max(worst, force_poiseuille_error<lbm::D3Q19>(CollisionModel::trt, 0.7, 12, steps));
  steps_total += steps;
  EXPECT_TRUE(bplbm::report_absolute(
      "poiseuille_trt_exact", "max_rel_velocity_error", worst, 0, 1e-10, clock.seconds(),
      bplbm::JsonLine()
          .add("source",
               "analytic plane Poiseuille; TRT Lambda = 3/16 exact for any tau "
               "(Ginzburg, Verhaeghe & d'Humieres 2008)")
          .add("lattice", "D2Q9 tau 0.55, 0.8, 1.5, 3.0; D3Q19 tau 0.7")
          .add("resolution", 12)
          .add("steps", steps_total)));
}

TEST(Couette, LinearProfileExact) {
  bplbm::Stopwatch clock;
  const int height = 16;
  const double wall_speed = 0.05;
  double worst = 0;
  long steps = 0;
  for (CollisionModel model : {CollisionModel::bgk, CollisionModel::trt}) {
    lbm::FluidConfig c;
    c.tau = 0.7;
    c.collision = model;
    lbm::Solver<lbm::D2Q9> s({8, height, 1}, c);
    s.set_face(Face::ylo, BoundaryType::wall);
    s.set_face(Face::yhi, BoundaryType::wall, {wall_speed, 0, 0});
    steps += run_to_steady(s, {0, height / 2, 0}, 1e-13, 500, 100000);
    for (int y = 0; y < height; ++y) {
      const double exact = wall_speed * (y + 0.5) / height;  // u = U y / H
      worst = std::max(worst, std::fabs(s.velocity(3, y)[0] - exact) / wall_speed);
    }
  }
  EXPECT_TRUE(bplbm::report_absolute("couette", "max_rel_velocity_error", worst, 0, 1e-10,
                                     clock.seconds(),
                                     bplbm::JsonLine()
                                         .add("source", "analytic Couette u = U y / H")
                                         .add("lattice", "D2Q9 BGK and TRT, tau 0.7")
                                         .add("resolution", height)
                                         .add("steps", steps)));
}

// Pressure-driven channel: density rho_in / rho_out on the ghost node layers x = -1 and
// x = nx (non-equilibrium extrapolation), walls at y = -1/2, H - 1/2. Flow rate per unit depth
// Q = H^3 dp / (12 rho0 nu L), dp = cs2 (rho_in - rho_out), L = nx + 1.
TEST(PoiseuillePressure, FlowRateAndNoMassDrift) {
  bplbm::Stopwatch clock;
  const int nx = 64, height = 16;
  const double rho_in = 1.001, rho_out = 0.999;
  lbm::FluidConfig c;
  c.tau = 0.8;
  c.collision = CollisionModel::trt;
  lbm::Solver<lbm::D2Q9> s({nx, height, 1}, c);
  s.set_face(Face::xlo, BoundaryType::pressure, {}, rho_in);
  s.set_face(Face::xhi, BoundaryType::pressure, {}, rho_out);
  s.set_face(Face::ylo, BoundaryType::wall);
  s.set_face(Face::yhi, BoundaryType::wall);
  const long steps = run_to_steady(s, {nx / 2, height / 2, 0}, 1e-12, 1000, 400000);
  double flow = 0;
  for (int y = 0; y < height; ++y) flow += s.velocity(nx / 2, y)[0];
  const double dp = (rho_in - rho_out) / 3.0, length = nx + 1;
  const double exact = height * height * height * dp / (12 * c.viscosity() * length);
  const double mass0 = s.mass();
  s.run(2000);
  const double drift = std::fabs(s.mass() - mass0) / mass0;
  const auto extra = bplbm::JsonLine()
                         .add("source", "analytic plane Poiseuille flow rate H^3 dp/(12 mu L)")
                         .add("lattice", "D2Q9 TRT tau 0.8, NEE pressure boundaries")
                         .add("resolution", height)
                         .add("length", nx)
                         .add("steps", steps);
  EXPECT_TRUE(bplbm::report_relative("poiseuille_pressure", "flow_rate", flow, exact, 0.01,
                                     clock.seconds(), extra));
  EXPECT_TRUE(bplbm::report_absolute("poiseuille_pressure", "mass_drift_2000_steps", drift, 0,
                                     1e-10, clock.seconds(), extra));
}

// Velocity inlet with the parabolic profile, pressure outlet: the developed profile mid-channel
// matches the parabola and the flow rate the inflow.
TEST(PoiseuilleVelocityInlet, DevelopedProfileMatchesInflow) {
  bplbm::Stopwatch clock;
  const int nx = 64, height = 16;
  const double u_max = 0.02;
  auto parabola = [&](double y) {
    const double yw = y + 0.5;
    return 4 * u_max * yw * (height - yw) / (height * height);
  };
  lbm::FluidConfig c;
  c.tau = 0.8;
  c.collision = CollisionModel::trt;
  lbm::Solver<lbm::D2Q9> s({nx, height, 1}, c);
  s.set_face(Face::xlo, lbm::FaceSpec::inflow([&](double, double y, double) {
               return std::array<double, 3>{parabola(y), 0, 0};
             }));
  s.set_face(Face::xhi, BoundaryType::pressure, {}, 1.0);
  s.set_face(Face::ylo, BoundaryType::wall);
  s.set_face(Face::yhi, BoundaryType::wall);
  const long steps = run_to_steady(s, {nx / 2, height / 2, 0}, 1e-12, 1000, 400000);
  double flow = 0, exact_flow = 0, profile_error = 0;
  for (int y = 0; y < height; ++y) {
    flow += s.velocity(nx / 2, y)[0];
    exact_flow += parabola(y);
    profile_error = std::max(profile_error, std::fabs(s.velocity(nx / 2, y)[0] - parabola(y)));
  }
  const double mass0 = s.mass();
  s.run(2000);
  const double drift = std::fabs(s.mass() - mass0) / mass0;
  const auto extra = bplbm::JsonLine()
                         .add("source", "analytic plane Poiseuille profile")
                         .add("lattice", "D2Q9 TRT tau 0.8, NEE velocity inlet + pressure outlet")
                         .add("resolution", height)
                         .add("steps", steps);
  EXPECT_TRUE(bplbm::report_relative("channel_velocity_inlet", "flow_rate", flow, exact_flow, 0.01,
                                     clock.seconds(), extra));
  EXPECT_TRUE(bplbm::report_absolute("channel_velocity_inlet", "max_profile_error_over_umax",
                                     profile_error / u_max, 0, 0.01, clock.seconds(), extra));
  EXPECT_TRUE(bplbm::report_absolute("channel_velocity_inlet", "mass_drift_2000_steps", drift, 0,
                                     1e-10, clock.seconds(), extra));
}

// The same channel on other faces: flowing -y (inlet on yhi, outlet on ylo, walls on x) in
// D2Q9, and +z in D3Q19 (walls on y, periodic x); the mid-channel flow rate equals the inflow.
template <class L>
void rotated_channel_flow(int axis, bool reversed, double& flow, double& exact) {
  const int length = 32, height = 12, u_sign = reversed ? -1 : 1;
  const int wall_axis = axis == 1 ? 0 : 1;
  lbm::Extent n{4, 4, 1};
  n[axis] = length;
  n[wall_axis] = height;
  const double u_max = 0.02;
  auto parabola = [&](double h) {
    const double hw = h + 0.5;
    return 4 * u_max * hw * (height - hw) / (height * height);
  };
  lbm::FluidConfig c;
  c.tau = 0.8;
  c.collision = CollisionModel::trt;
  lbm::Solver<L> s(n, c);
  const Face in = Face(2 * axis + (reversed ? 1 : 0)), out = Face(2 * axis + (reversed ? 0 : 1));
  s.set_face(in, lbm::FaceSpec::inflow([&](double x, double y, double) {
               std::array<double, 3> u{0, 0, 0};
               u[axis] = u_sign * parabola(wall_axis == 0 ? x : y);
               return u;
             }));
  s.set_face(out, BoundaryType::pressure, {}, 1.0);
  s.set_face(Face(2 * wall_axis), BoundaryType::wall);
  s.set_face(Face(2 * wall_axis + 1), BoundaryType::wall);
  int probe[3] = {n[0] / 2, n[1] / 2, n[2] / 2};
  double last = 0;
  for (int chunk = 0; chunk < 200; ++chunk) {
    s.run(500);
    const double now = s.velocity(probe[0], probe[1], probe[2])[axis];
    if (std::fabs(now - last) <= 1e-9 * std::fabs(now)) break;
    last = now;
  }
  flow = exact = 0;
  for (int h = 0; h < height; ++h) {
    int cell[3] = {probe[0], probe[1], probe[2]};
    cell[wall_axis] = h;
    flow += s.velocity(cell[0], cell[1], cell[2])[axis];
    exact += u_sign * parabola(h);
  }
}

TEST(PoiseuilleVelocityInlet, OtherFacesAndDirections) {
  bplbm::Stopwatch clock;
  double flow, exact;
  rotated_channel_flow<lbm::D2Q9>(1, true, flow, exact);
  EXPECT_TRUE(bplbm::report_relative("channel_velocity_inlet", "flow_rate_D2Q9_minus_y", flow,
                                     exact, 0.01, clock.seconds(),
                                     bplbm::JsonLine()
                                         .add("source", "analytic plane Poiseuille profile")
                                         .add("lattice", "D2Q9 TRT, inlet yhi, outlet ylo")
                                         .add("resolution", 12)));
  rotated_channel_flow<lbm::D3Q19>(2, false, flow, exact);
  EXPECT_TRUE(bplbm::report_relative("channel_velocity_inlet", "flow_rate_D3Q19_plus_z", flow,
                                     exact, 0.01, clock.seconds(),
                                     bplbm::JsonLine()
                                         .add("source", "analytic plane Poiseuille profile")
                                         .add("lattice", "D3Q19 TRT, inlet zlo, outlet zhi")
                                         .add("resolution", 12)));
}

}  // namespace
