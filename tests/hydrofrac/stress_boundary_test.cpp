// Unit tests of the traction law of fix stress/boundary (liggghts_fix/stress_boundary.h).
#include "stress_boundary.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace st = bplbm::stress;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A star-shaped ring of n points about (cx, cy): radius R with a random +-20% wobble.
void random_ring(int n, double cx, double cy, double R, unsigned seed, std::vector<double>& x,
                 std::vector<double>& y) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> wobble(0.8, 1.2), jitter(-0.3, 0.3);
  x.clear();
  y.clear();
  for (int k = 0; k < n; ++k) {
    const double a = -kPi + 2 * kPi * (k + 0.5 + jitter(gen)) / n, r = R * wobble(gen);
    x.push_back(cx + r * std::cos(a));
    y.push_back(cy + r * std::sin(a));
  }
}

}  // namespace

TEST(StressBoundary, PrincipalFormRotatesTheTensor) {
  const st::Stress2 s = st::from_principal(-3.0, -1.0, kPi / 6);
  // invariants: trace and determinant are those of diag(-3, -1)
  EXPECT_NEAR(s.xx + s.yy, -4.0, 1e-14);
  EXPECT_NEAR(s.xx * s.yy - s.xy * s.xy, 3.0, 1e-14);
  // (cos 30, sin 30) is the eigenvector of -3
  const double c = std::cos(kPi / 6), sn = std::sin(kPi / 6);
  EXPECT_NEAR(s.xx * c + s.xy * sn, -3.0 * c, 1e-14);
  EXPECT_NEAR(s.xy * c + s.yy * sn, -3.0 * sn, 1e-14);
  const st::Stress2 x = st::from_principal(-2.0, -1.0, 0.0);
  EXPECT_DOUBLE_EQ(x.xx, -2.0);
  EXPECT_DOUBLE_EQ(x.yy, -1.0);
  EXPECT_DOUBLE_EQ(x.xy, 0.0);
}

TEST(StressBoundary, SectorsCoverAllAngles) {
  EXPECT_EQ(st::sector_of(-1.0, -1e-12, 4), 0);
  EXPECT_EQ(st::sector_of(1.0, -1e-12, 4), 1);
  EXPECT_EQ(st::sector_of(1.0, 1e-12, 4), 2);
  EXPECT_EQ(st::sector_of(-1.0, 1e-12, 4), 3);
  EXPECT_EQ(st::sector_of(-1.0, 0.0, 4), 3);  // atan2(0, -1) = pi: the last sector
  EXPECT_EQ(st::sector_of(0.0, 0.0, 7), 3);   // the centre itself: angle 0
}

TEST(StressBoundary, PolygonAreaOfASquare) {
  EXPECT_DOUBLE_EQ(st::polygon_area({0, 2, 2, 0}, {0, 0, 2, 2}), 4.0);
  EXPECT_DOUBLE_EQ(st::polygon_area({0, 0, 2, 2}, {0, 2, 2, 0}), -4.0);
}

// Zero net force and torque, and the loads' mean stress is the applied one, for any polygon.
TEST(StressBoundary, LoadsBalanceAndCarryTheAppliedStress) {
  std::vector<double> x, y, fx, fy;
  for (unsigned seed : {1u, 2u, 3u}) {
    random_ring(37, 0.013, -0.004, 0.015, seed, x, y);
    const st::Stress2 sigma = st::from_principal(-2.0e5, -0.7e5, 0.4);
    const double t = 0.01;
    st::boundary_forces(sigma, x, y, t, fx, fy);
    double sx = 0, sy = 0, torque = 0, scale = 0;
    for (std::size_t k = 0; k < x.size(); ++k) {
      sx += fx[k];
      sy += fy[k];
      torque += x[k] * fy[k] - y[k] * fx[k];
      scale += std::hypot(fx[k], fy[k]);
    }
    EXPECT_LT(std::fabs(sx), 1e-12 * scale);
    EXPECT_LT(std::fabs(sy), 1e-12 * scale);
    EXPECT_LT(std::fabs(torque), 1e-12 * scale * 0.03);
    const double area = st::polygon_area(x, y);
    EXPECT_GT(area, 0.0);
    const st::Stress2 m = st::mean_stress_of_loads(x, y, fx, fy, area, t);
    EXPECT_NEAR(m.xx, sigma.xx, 1e-9 * 2e5);
    EXPECT_NEAR(m.yy, sigma.yy, 1e-9 * 2e5);
    EXPECT_NEAR(m.xy, sigma.xy, 1e-9 * 2e5);
  }
}

// On a circle of n points under isotropic pressure p each grain gets p times its share of the
// perimeter, pointing inwards (compression negative).
TEST(StressBoundary, IsotropicPressureOnACircle) {
  const int n = 60;
  const double R = 0.02, p = 1.0e4;
  std::vector<double> x, y, fx, fy;
  for (int k = 0; k < n; ++k) {
    x.push_back(R * std::cos(2 * kPi * k / n));
    y.push_back(R * std::sin(2 * kPi * k / n));
  }
  st::boundary_forces({-p, -p, 0.0}, x, y, 1.0, fx, fy);
  const double edge = 2 * R * std::sin(kPi / n);
  for (int k = 0; k < n; ++k) {
    EXPECT_NEAR(fx[k] * x[k] + fy[k] * y[k], -p * edge * std::cos(kPi / n) * R, 1e-12 * p * R * R);
    EXPECT_NEAR(fx[k] * y[k] - fy[k] * x[k], 0.0, 1e-12 * p * R * R);
  }
}

TEST(StressBoundary, RampIsLinearThenOne) {
  EXPECT_DOUBLE_EQ(st::ramp_factor(0.5, 2.0), 0.25);
  EXPECT_DOUBLE_EQ(st::ramp_factor(3.0, 2.0), 1.0);
  EXPECT_DOUBLE_EQ(st::ramp_factor(-1.0, 2.0), 0.0);
  EXPECT_DOUBLE_EQ(st::ramp_factor(0.0, 0.0), 1.0);
}

// A 5 x 5 square lattice of touching discs: the boundary polygon through the 16 outer centres
// holds pi / 4 of its area in discs (edge grains half inside, corner grains a quarter).
TEST(StressBoundary, AreaFractionOfASquareLatticeIsPiOverFour) {
  const double r = 0.5, a = 2 * r;
  std::vector<double> x, y, radius;
  for (int k = 0; k < 4; ++k) x.push_back(k * a), y.push_back(0.0);    // bottom, left to right
  for (int k = 0; k < 4; ++k) x.push_back(4 * a), y.push_back(k * a);  // right, upwards
  for (int k = 0; k < 4; ++k) x.push_back((4 - k) * a), y.push_back(4 * a);  // top
  for (int k = 0; k < 4; ++k) x.push_back(0.0), y.push_back((4 - k) * a);    // left, downwards
  radius.assign(x.size(), r);
  const double inner = 9 * kPi * r * r;  // the 3 x 3 grains inside
  const double fraction =
      (inner + st::boundary_disc_area_inside(x, y, radius)) / st::polygon_area(x, y);
  EXPECT_NEAR(fraction, kPi / 4, 1e-14);
  EXPECT_LT(fraction, st::kDensestDiscPacking);
}

// Any simple polygon: the interior angles sum to (n - 2) pi, so equal discs on its corners put
// (n - 2) / 2 disc areas inside.
TEST(StressBoundary, BoundaryDiscsInsideSumTheInteriorAngles) {
  std::vector<double> x, y;
  random_ring(37, 0.3, -0.2, 2.0, 11u, x, y);
  const std::vector<double> radius(x.size(), 0.1);
  EXPECT_NEAR(st::boundary_disc_area_inside(x, y, radius), 35 * kPi * 0.01 / 2, 1e-12);
}
