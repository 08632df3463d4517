// Order of accuracy in space and time under diffusive scaling (fixed Re and tau, U ~ 1/N,
// t ~ N^2): L2 velocity error against exact decaying Navier-Stokes solutions in periodic boxes.
//  2D: Taylor-Green vortex (Taylor & Green 1937), D2Q9.
//  3D: Arnold-Beltrami-Childress (ABC) flow, a Beltrami field (curl u = k u) that decays as
//      exp(-nu k^2 t) with p = -rho |u|^2 / 2 (Ethier & Steinman 1994 use the same property),
//      D3Q19. The 3D Taylor-Green vortex is not an exact solution, so it cannot give an order.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

#include "lbm/lbm.hpp"
#include "validation_result.hpp"

namespace {

constexpr double pi = 3.14159265358979323846;

using Field = std::function<std::array<double, 3>(double x, double y, double z, double t)>;
using Pressure = std::function<double(double x, double y, double z, double t)>;

// Relative L2 error of the velocity after the steps that reach decay time `t_scaled` N^2.
template <class L>
double l2_error(int n, double tau, const Field& u_exact, const Pressure& p_exact, long steps) {
  lbm::FluidConfig c;
  c.tau = tau;
  const lbm::Extent e = L::D == 2 ? lbm::Extent{n, n, 1} : lbm::Extent{n, n, n};
  lbm::Solver<L> s(e, c);
  s.initialize([&](long x, long y, long z, double& rho, std::array<double, 3>& u) {
    u = u_exact(double(x), double(y), double(z), 0);
    rho = 1 + p_exact(double(x), double(y), double(z), 0) / L::cs2;
  });
  s.run(steps);
  double err = 0, norm = 0;
  for (int z = 0; z < e[2]; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const auto u = s.velocity(x, y, z);
        const auto ue = u_exact(x, y, z, double(steps));
        for (int a = 0; a < 3; ++a) {
          err += (u[a] - ue[a]) * (u[a] - ue[a]);
          norm += ue[a] * ue[a];
        }
      }
  return std::sqrt(err / norm);
}

// Least-squares slope of log(error) against log(1/N).
double observed_order(const std::vector<int>& n, const std::vector<double>& error) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double m = double(n.size());
  for (std::size_t i = 0; i < n.size(); ++i) {
    const double x = -std::log(double(n[i])), y = std::log(error[i]);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  return (m * sxy - sx * sy) / (m * sxx - sx * sx);
}

std::string join(const std::vector<double>& v) {
  std::string s;
  for (double d : v) s += (s.empty() ? "" : ",") + std::to_string(d);
  return s;
}

TEST(TaylorGreen, SecondOrder2D) {
  bplbm::Stopwatch clock;
  const double tau = 0.8, nu = (tau - 0.5) / 3;
  const std::vector<int> resolutions{16, 32, 64, 128};
  std::vector<double> errors;
  for (int n : resolutions) {
    const double u0 = 0.04 * 16 / n, k = 2 * pi / n;
    Field u = [=](double x, double y, double, double t) {
      const double d = std::exp(-2 * nu * k * k * t);
      return std::array<double, 3>{-u0 * std::cos(k * x) * std::sin(k * y) * d,
                                   u0 * std::sin(k * x) * std::cos(k * y) * d, 0};
    };
    Pressure p = [=](double x, double y, double, double t) {
      return -u0 * u0 / 4 * (std::cos(2 * k * x) + std::cos(2 * k * y)) *
             std::exp(-4 * nu * k * k * t);
    };
    // Half the amplitude decays: 2 nu k^2 t = ln 2.
    const long steps = std::lround(std::log(2.0) / (2 * nu * k * k));
    errors.push_back(l2_error<lbm::D2Q9>(n, tau, u, p, steps));
  }
  const double order = observed_order(resolutions, errors);
  EXPECT_TRUE(bplbm::report_absolute(
      "taylor_green_2d_order", "l2_velocity_order", order, 2.0, 0.2, clock.seconds(),
      bplbm::JsonLine()
          .add("source", "Taylor-Green vortex, exact NS solution (Taylor & Green 1937)")
          .add("lattice", "D2Q9 BGK tau 0.8, diffusive scaling, Ma 0.07 at N=16")
          .add("resolutions", "16,32,64,128")
          .add("l2_errors", join(errors))));
}

TEST(TaylorGreen, SecondOrder3DBeltramiFlow) {
  bplbm::Stopwatch clock;
  const double tau = 0.8, nu = (tau - 0.5) / 3;
  const std::vector<int> resolutions{16, 24, 32, 48};
  std::vector<double> errors;
  for (int n : resolutions) {
    const double u0 = 0.03 * 16 / n, k = 2 * pi / n;
    // ABC flow with A = B = C = u0: curl u = k u.
    Field u = [=](double x, double y, double z, double t) {
      const double d = std::exp(-nu * k * k * t);
      return std::array<double, 3>{u0 * (std::sin(k * z) + std::cos(k * y)) * d,
                                   u0 * (std::sin(k * x) + std::cos(k * z)) * d,
                                   u0 * (std::sin(k * y) + std::cos(k * x)) * d};
    };
    Pressure p = [=](double x, double y, double z, double t) {
      const auto v = u(x, y, z, t);
      return -0.5 * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    };
    const long steps = std::lround(std::log(2.0) / (nu * k * k));
    errors.push_back(l2_error<lbm::D3Q19>(n, tau, u, p, steps));
  }
  const double order = observed_order(resolutions, errors);
  EXPECT_TRUE(bplbm::report_absolute(
      "taylor_green_3d_order", "l2_velocity_order", order, 2.0, 0.2, clock.seconds(),
      bplbm::JsonLine()
          .add("source", "decaying ABC (Beltrami) flow, exact 3D NS solution")
          .add("lattice", "D3Q19 BGK tau 0.8, diffusive scaling, Ma 0.1 at N=16")
          .add("resolutions", "16,24,32,48")
          .add("l2_errors", join(errors))));
}

}  // namespace
