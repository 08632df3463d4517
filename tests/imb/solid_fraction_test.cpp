// Solid fractions of discs and spheres: cell-wise exactness, covered area/volume against the
// exact value, smooth variation under sub-cell motion, periodic images and shared cells.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "lbm/imb/coverage.hpp"
#include "lbm/imb/solid_fraction.hpp"
#include "validation_result.hpp"

namespace {

using lbm::imb::Coverage;
using lbm::imb::Domain;
using lbm::imb::Particle;

constexpr double pi = 3.14159265358979323846;

template <int D>
double covered_total(const Coverage<D>& map) {
  double sum = 0.0;
  for (const auto& cell : map.cells()) sum += cell.fraction;
  return sum;
}

Particle particle_at(double x, double y, double z, double r, long id = 0) {
  Particle p;
  p.id = id;
  p.centre = {x, y, z};
  p.radius = r;
  return p;
}

// The mapping's own atan2 (detail::polar_angle) against libm's: random points of every octant
// and scale, the axes, the diagonals, zeros and the reduction boundaries tan(pi/16), tan(3pi/16).
TEST(SolidFraction, PolarAngleAgreesWithAtan2) {
  using lbm::imb::detail::polar_angle;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), decade(-6.0, 6.0);
  double worst = 0.0;
  for (int t = 0; t < 200000; ++t) {
    const double scale = std::pow(10.0, decade(rng));
    const double x = scale * unit(rng), y = scale * unit(rng);
    worst = std::max(worst, std::fabs(polar_angle(y, x) - std::atan2(y, x)));
  }
  EXPECT_LT(worst, 5e-16);
  const double special[] = {0.0,
                            1.0,
                            -1.0,
                            0.19891236737965800691,
                            0.66817863791929891999,
                            1.0 / 0.19891236737965800691,
                            1.0 / 0.66817863791929891999,
                            3.5};
  for (double y : special)
    for (double x : {1.0, -1.0, 0.0, 2.0})
      EXPECT_NEAR(polar_angle(y, x), std::atan2(y, x), 5e-16) << "y " << y << " x " << x;
}

TEST(SolidFraction, DiscCellAgreesWithFineSampling) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int t = 0; t < 40; ++t) {
    const double r = 0.3 + 8.0 * unit(rng);
    const std::array<double, 2> lo{(2 * unit(rng) - 1) * (r + 1) - 0.5,
                                   (2 * unit(rng) - 1) * (r + 1) - 0.5};
    // Midpoint sampling of the indicator on 1000 x 1000 points: error < perimeter / 1000.
    const int n = 1000;
    double inside = 0.0;
    for (int i = 0; i < n; ++i) {
      const double x = lo[0] + (i + 0.5) / n;
      for (int j = 0; j < n; ++j) {
        const double y = lo[1] + (j + 0.5) / n;
        inside += x * x + y * y < r * r;
      }
    }
    EXPECT_NEAR(lbm::imb::disc_cell_fraction(lo, r), inside / (double(n) * n), 4.0 / n)
        << "r = " << r << " lo = (" << lo[0] << ", " << lo[1] << ")";
  }
}

// The quadrant area Q(a, b) = |disc in {x >= a, y >= b}|, the building block of every cell
// area: against an independent integral of the chord length (x = r cos t, 200000 midpoints,
// error ~1e-10 r^2), and the exact identities Q(a, b) + Q(a, -b) = cap x >= a,
// Q(a, b) = Q(b, a), Q(0, 0) = pi r^2 / 4, Q(-r, -r) = pi r^2.
TEST(SolidFraction, DiscQuadrantAreaMatchesChordIntegral) {
  using lbm::imb::disc_quadrant_area;
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int t = 0; t < 60; ++t) {
    const double r = 0.3 + 20.0 * unit(rng);
    const double a = (2 * unit(rng) - 1) * 1.2 * r, b = (2 * unit(rng) - 1) * 1.2 * r;
    // int_a^r |[max(b, -h), h]| dx, h = sqrt(r^2 - x^2), over t in [0, acos(a / r)]
    const double t_end = std::acos(std::clamp(a / r, -1.0, 1.0));
    const int n = 200000;
    double integral = 0.0;
    for (int i = 0; i < n; ++i) {
      const double angle = t_end * (i + 0.5) / n, h = r * std::sin(angle);
      integral += std::max(0.0, h - std::max(b, -h)) * h * t_end / n;
    }
    const double q = disc_quadrant_area(a, b, r), scale = r * r;
    EXPECT_NEAR(q, integral, 1e-8 * scale) << "r = " << r << " a = " << a << " b = " << b;
    EXPECT_NEAR(q + disc_quadrant_area(a, -b, r), disc_quadrant_area(a, -r, r), 1e-13 * scale);
    EXPECT_NEAR(q, disc_quadrant_area(b, a, r), 1e-13 * scale);
    EXPECT_NEAR(disc_quadrant_area(0.0, 0.0, r), 0.25 * pi * r * r, 1e-13 * scale);
    EXPECT_NEAR(disc_quadrant_area(-r, -r, r), pi * r * r, 1e-13 * scale);
  }
}

// Tanh-sinh quadrature of f on [lo, hi] (step 1/64 in t up to |t| = 4): accurate to round-off
// for integrands analytic inside with algebraic end singularities, like the quadrant area of a
// sphere's slice, Q(s(z)) ~ (z* - z)^(3/2) or (z* - z)^2 at the top.
template <class F>
double tanh_sinh(F f, double lo, double hi) {
  const double half = 0.5 * (hi - lo), h = 1.0 / 64;
  double sum = 0.0;
  for (int k = -256; k <= 256; ++k) {
    const double t = k * h, u = 0.5 * pi * std::sinh(t), x = std::tanh(u);
    const double w = 0.5 * pi * std::cosh(t) / (std::cosh(u) * std::cosh(u));
    const double gap = 1.0 / (std::exp(u) * std::cosh(u));  // 1 - x without cancellation
    const double z = x >= 0 ? hi - half * gap : lo + half * (2.0 - gap);
    if (z > lo && z < hi) sum += w * f(z);
  }
  return half * h * sum;
}

// The closed-form octant volume G(a, b, c) = |ball in {x > a, y > b, z > c}| against the
// numerical integral of the exact slice quadrant areas, for random corners of radii 0.5..50 with
// zero coordinates mixed in, and its exact values: G(0, 0, 0) = ball / 8, G(a, 0, 0) = cap / 4,
// G(0, 0, c) likewise, symmetry under permutation, 0 outside the ball.
TEST(SolidFraction, SphereOctantVolumeMatchesIntegralOfSliceAreas) {
  using lbm::imb::disc_quadrant_area;
  using lbm::imb::detail::sphere_octant_volume;
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double worst = 0.0;  // in units of r^3
  for (int t = 0; t < 400; ++t) {
    const double r = 0.5 * std::pow(100.0, unit(rng));
    double x[3];
    for (double& v : x) v = unit(rng) < 0.2 ? 0.0 : unit(rng) * r;
    const double a = x[0], b = x[1], c = x[2], r2 = r * r;
    const double g = sphere_octant_volume(a, b, c, r);
    if (a * a + b * b + c * c >= r2) {
      EXPECT_EQ(g, 0.0);
      continue;
    }
    const double z_top = std::sqrt(r2 - a * a - b * b);
    const double integral = tanh_sinh(
        [&](double z) { return disc_quadrant_area(a, b, std::sqrt(r2 - z * z)); }, c, z_top);
    const double scale = r * r * r;
    worst = std::max(worst, std::fabs(g - integral) / scale);
    EXPECT_NEAR(g, integral, 1e-14 * scale) << "r " << r << " a " << a << " b " << b << " c " << c;
    EXPECT_NEAR(g, sphere_octant_volume(c, a, b, r), 1e-15 * scale);
    EXPECT_NEAR(g, sphere_octant_volume(b, c, a, r), 1e-15 * scale);
    const double cap_quarter = pi * (r - a) * (r - a) * (2 * r + a) / 12;
    EXPECT_NEAR(sphere_octant_volume(a, 0.0, 0.0, r), cap_quarter, 1e-15 * scale);
    EXPECT_NEAR(sphere_octant_volume(0.0, 0.0, a, r), cap_quarter, 1e-15 * scale);
    EXPECT_NEAR(sphere_octant_volume(0.0, 0.0, 0.0, r), pi * scale / 6, 1e-15 * scale);
  }
  std::printf("octant volume vs tanh-sinh integral: worst %.2e r^3\n", worst);
}

// The closed form's round-off: the worst cell error of sphere_cell_fraction (double, the mapping's
// polar angle) against the same formula in long double (libm atan2, 64-bit mantissa), over random
// partial cells of every position about the sphere (rim cells, cells straddling one, two or three
// coordinate planes) and radii 0.5..50, below sphere_fraction_tolerance(r) and 1e-10.
TEST(SolidFraction, SphereCellRoundOffBelowTolerance) {
  bplbm::Stopwatch clock;
  using lbm::imb::sphere_cell_fraction;
  using lbm::imb::sphere_fraction_tolerance;
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> normal;
  double worst = 0.0, worst_ratio = 0.0, worst_small = 0.0;  // worst_small: r <= 4
  int cells = 0;
  while (cells < 200000) {
    const double r = 0.5 * std::pow(100.0, unit(rng));
    std::array<double, 3> lo;
    if (unit(rng) < 0.1) {  // near the centre: straddling coordinate planes
      for (double& v : lo) v = -unit(rng) * std::min(r, 1.0);
    } else {  // about the rim
      const double dir[3] = {normal(rng), normal(rng), normal(rng)};
      const double norm = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
      const double rho = r + 2.0 * (2 * unit(rng) - 1);
      for (int d = 0; d < 3; ++d) lo[d] = rho * dir[d] / norm - unit(rng);
    }
    const double eps = sphere_cell_fraction(lo, r);
    if (eps == 0.0 || eps == 1.0) continue;
    ++cells;
    const long double ref = lbm::imb::detail::sphere_box_volume<long double>(
        {static_cast<long double>(lo[0]), static_cast<long double>(lo[1]),
         static_cast<long double>(lo[2])},
        static_cast<long double>(r));
    const double error = std::fabs(static_cast<double>(eps - ref));
    worst = std::max(worst, error);
    worst_ratio = std::max(worst_ratio, error / sphere_fraction_tolerance(r));
    if (r <= 4.0) worst_small = std::max(worst_small, error);
  }
  EXPECT_TRUE(bplbm::report_absolute("solid_fraction_sphere_cell", "max_cell_error", worst, 0.0,
                                     1e-10, clock.seconds(),
                                     bplbm::JsonLine()
                                         .add("source", "closed form in long double")
                                         .add("radius_range", "0.5-50 cells")
                                         .add("max_cell_error_r_le_4", worst_small)
                                         .add("max_error_over_tolerance", worst_ratio)
                                         .add("cells", cells)));
  EXPECT_LE(worst_ratio, 1.0);
}

// Independent of the closed form: against a midpoint sum over z of the exact slice areas
// (20000 slices, error < 1e-9), random cells about spheres of radii 0.5..10.5.
TEST(SolidFraction, SphereCellAgreesWithSliceMidpointSum) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double max_error = 0.0;
  for (int t = 0; t < 120; ++t) {
    const double r = 0.5 + 10.0 * unit(rng);
    const std::array<double, 3> lo{(2 * unit(rng) - 1) * (r + 1) - 0.5,
                                   (2 * unit(rng) - 1) * (r + 1) - 0.5,
                                   (2 * unit(rng) - 1) * (r + 1) - 0.5};
    const int n = 20000;
    double ref = 0.0;
    for (int i = 0; i < n; ++i) {
      const double z = lo[2] + (i + 0.5) / n;
      const double s = std::sqrt(std::max(r * r - z * z, 0.0));
      ref += lbm::imb::disc_rectangle_area(lo[0], lo[0] + 1, lo[1], lo[1] + 1, s) / n;
    }
    max_error = std::max(max_error, std::fabs(lbm::imb::sphere_cell_fraction(lo, r) - ref));
  }
  EXPECT_LT(max_error, 1e-9);
}

// Every octant: a cell and its mirror images in the coordinate planes (lo -> -lo - 1 per axis)
// are covered alike; cells straddling one, two or three planes equal the sum of their parts in
// each octant; a sphere inside one cell covers 4/3 pi r^3 of it.
TEST(SolidFraction, SphereCellMirrorImagesAndStraddlingCellsAgree) {
  using lbm::imb::sphere_cell_fraction;
  using lbm::imb::detail::sphere_octant_volume;
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int t = 0; t < 200; ++t) {
    const double r = 0.5 + 8.0 * unit(rng);
    const std::array<double, 3> lo{(2 * unit(rng) - 1) * r - 0.5, (2 * unit(rng) - 1) * r - 0.5,
                                   (2 * unit(rng) - 1) * r - 0.5};
    const double eps = sphere_cell_fraction(lo, r);
    for (int mirror = 1; mirror < 8; ++mirror) {
      std::array<double, 3> image = lo;
      for (int d = 0; d < 3; ++d)
        if (mirror >> d & 1) image[d] = -lo[d] - 1.0;
      EXPECT_NEAR(sphere_cell_fraction(image, r), eps, lbm::imb::sphere_fraction_tolerance(r))
          << "mirror " << mirror;
    }
  }
  // Cells straddling one, two or three coordinate planes (the others at lo >= 0): the sum over
  // the octants of the parts [p0, p1] per axis ([0, -lo] and [0, 1 + lo] on a straddled axis),
  // each from G at its 8 corners.
  const auto part = [](const double(&p)[3][2], double r) {
    double sum = 0.0;
    for (int corner = 0; corner < 8; ++corner) {
      const double g =
          sphere_octant_volume(p[0][corner & 1], p[1][corner >> 1 & 1], p[2][corner >> 2 & 1], r);
      sum += __builtin_popcount(corner) & 1 ? -g : g;
    }
    return sum;
  };
  for (int t = 0; t < 300; ++t) {
    const double r = 0.3 + 3.0 * unit(rng);
    const int straddled = 1 + t % 7;  // a bit per axis
    std::array<double, 3> lo;
    for (int d = 0; d < 3; ++d) lo[d] = straddled >> d & 1 ? -unit(rng) : r * unit(rng);
    double expected = 0.0;
    for (int octant = 0; octant < 8; ++octant) {
      double p[3][2];
      bool used = true;
      for (int d = 0; d < 3; ++d) {
        const bool negative = octant >> d & 1;
        if (!(straddled >> d & 1)) {
          used = used && !negative;
          p[d][0] = lo[d], p[d][1] = lo[d] + 1.0;
        } else {
          p[d][0] = 0.0, p[d][1] = negative ? -lo[d] : 1.0 + lo[d];
        }
      }
      if (used) expected += part(p, r);
    }
    EXPECT_NEAR(sphere_cell_fraction(lo, r), std::clamp(expected, 0.0, 1.0), 1e-14)
        << "straddled " << straddled << " r " << r;
  }
  for (double r : {0.05, 0.2, 0.45})  // inside the cell [-1/2, 1/2]^3 (off centre by 0.03)
    EXPECT_NEAR(sphere_cell_fraction({-0.47, -0.5, -0.52}, r), 4.0 / 3.0 * pi * r * r * r, 1e-15);
}

// Tangent and corner-touching cells: a face or corner on the sphere covers nothing, a face just
// inside covers the cap pi h^2 (3r - h)/3 of height h, a corner just inside a tiny positive
// amount; the far corner on the sphere makes the cell full.
TEST(SolidFraction, SphereCellTangentAndCornerTouching) {
  using lbm::imb::sphere_cell_fraction;
  for (double r : {0.7, 3.0, 11.0, 40.0}) {
    EXPECT_EQ(sphere_cell_fraction({r, -0.5, -0.5}, r), 0.0);
    EXPECT_EQ(sphere_cell_fraction({-0.5, -r - 1.0, -0.5}, r), 0.0);
    for (double h : {1e-3, 1e-2, 0.1}) {
      const double cap = pi * h * h * (3 * r - h) / 3;
      if (2 * r * h - h * h >= 0.25) continue;  // the cap's disc must fit the cell's face
      EXPECT_NEAR(sphere_cell_fraction({r - h, -0.5, -0.5}, r), cap,
                  lbm::imb::sphere_fraction_tolerance(r))
          << "r " << r << " h " << h;
      EXPECT_NEAR(sphere_cell_fraction({-0.5, -0.5, -r - 1.0 + h}, r), cap,
                  lbm::imb::sphere_fraction_tolerance(r));
    }
    const double k = r / std::sqrt(3.0), tolerance = lbm::imb::sphere_fraction_tolerance(r);
    EXPECT_NEAR(sphere_cell_fraction({k, k, k}, r), 0.0, tolerance);
    const double in = sphere_cell_fraction({k - 1e-3, k - 1e-3, k - 1e-3}, r);
    EXPECT_GT(in, 0.0);
    EXPECT_LT(in, 1e-8);  // a corner piece of size ~ 3e-3: volume ~ 5e-9 at most
    if (r > std::sqrt(3.0)) {
      const double f = k - 1.0;  // the far corner on the sphere
      EXPECT_NEAR(sphere_cell_fraction({f, f, f}, r), 1.0, tolerance);
      EXPECT_NEAR(sphere_cell_fraction({f + 1e-3, f + 1e-3, f + 1e-3}, r), 1.0, 1e-8);
      EXPECT_LT(sphere_cell_fraction({f + 1e-3, f + 1e-3, f + 1e-3}, r), 1.0);
    }
  }
}

TEST(SolidFraction, DiscAreaExactForRandomPositionsAndRadii) {
  bplbm::Stopwatch clock;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double worst = 0.0;
  for (int t = 0; t < 100; ++t) {
    const double r = 5.0 + 20.0 * unit(rng);
    Domain domain{{64, 64, 1}, {false, false, false}};
    Coverage<2> map;
    map.build(domain, {particle_at(26 + 12 * unit(rng), 26 + 12 * unit(rng), 0, r)});
    worst = std::max(worst, std::fabs(covered_total(map) / (pi * r * r) - 1.0));
  }
  EXPECT_TRUE(bplbm::report_absolute("solid_fraction_disc", "max_rel_area_error", worst, 0.0, 5e-3,
                                     clock.seconds(),
                                     bplbm::JsonLine()
                                         .add("source", "exact disc area pi r^2")
                                         .add("radius_range", "5-25 cells")
                                         .add("samples", 100)));
  EXPECT_LT(worst, 1e-12);  // the per-cell areas are exact: only round-off remains
}

TEST(SolidFraction, SphereVolumeExactForRandomPositionsAndRadii) {
  bplbm::Stopwatch clock;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double worst = 0.0;
  for (int t = 0; t < 20; ++t) {
    const double r = 5.0 + 7.0 * unit(rng);
    Domain domain{{32, 32, 32}, {false, false, false}};
    Coverage<3> map;
    map.build(domain, {particle_at(14 + 3 * unit(rng), 14 + 3 * unit(rng), 14 + 3 * unit(rng), r)});
    worst = std::max(worst, std::fabs(covered_total(map) / (4.0 / 3.0 * pi * r * r * r) - 1.0));
  }
  EXPECT_TRUE(bplbm::report_absolute("solid_fraction_sphere", "max_rel_volume_error", worst, 0.0,
                                     5e-3, clock.seconds(),
                                     bplbm::JsonLine()
                                         .add("source", "exact sphere volume 4/3 pi r^3")
                                         .add("radius_range", "5-12 cells")
                                         .add("samples", 20)));
  // Bound: the rim cells (< 4 pi r^2 * 2) times sphere_fraction_tolerance(12) over the volume.
  EXPECT_LT(worst, 1e-12);
}

// Moving a disc by 1/100 cell changes each cell's fraction by at most O(1/100): no jumps.
TEST(SolidFraction, CoveredFractionChangesSmoothlyUnderSubCellMotion) {
  const Domain domain{{40, 40, 1}, {false, false, false}};
  const double step = 0.01, r = 7.3;
  Coverage<2> before, after;
  for (int s = 0; s < 150; ++s) {
    const double x = 18.0 + s * step, y = 19.0 + 0.37 * s * step;
    before.build(domain, {particle_at(x, y, 0, r)});
    after.build(domain, {particle_at(x + step, y + 0.37 * step, 0, r)});
    std::vector<double> eps_before(40 * 40, 0.0), eps_after(40 * 40, 0.0);
    for (const auto& c : before.cells()) eps_before[c.cell[0] + 40 * c.cell[1]] = c.fraction;
    for (const auto& c : after.cells()) eps_after[c.cell[0] + 40 * c.cell[1]] = c.fraction;
    for (int i = 0; i < 40 * 40; ++i)
      ASSERT_LE(std::fabs(eps_after[i] - eps_before[i]), 2.0 * step) << "cell " << i;
    EXPECT_NEAR(covered_total(after), covered_total(before), 1e-10);
  }
}

TEST(SolidFraction, SphereFractionChangesSmoothlyUnderSubCellMotion) {
  const Domain domain{{24, 24, 24}, {false, false, false}};
  const double step = 0.05, r = 5.2;
  Coverage<3> before, after;
  for (int s = 0; s < 20; ++s) {
    const double x = 11.0 + s * step;
    before.build(domain, {particle_at(x, 11.3, 11.6, r)});
    after.build(domain, {particle_at(x + step, 11.3, 11.6, r)});
    std::vector<double> eps_before(24 * 24 * 24, 0.0), eps_after(24 * 24 * 24, 0.0);
    auto index = [](const std::array<int, 3>& c) { return c[0] + 24 * (c[1] + 24 * c[2]); };
    for (const auto& c : before.cells()) eps_before[index(c.cell)] = c.fraction;
    for (const auto& c : after.cells()) eps_after[index(c.cell)] = c.fraction;
    for (int i = 0; i < 24 * 24 * 24; ++i)
      ASSERT_LE(std::fabs(eps_after[i] - eps_before[i]), 2.0 * step) << "cell " << i;
  }
}

TEST(Coverage, PeriodicImagesCoverTheWrappedCells) {
  const Domain domain{{20, 16, 1}, {true, true, false}};
  Coverage<2> map;
  const double r = 5.5;
  map.build(domain, {particle_at(1.2, 14.7, 0, r, 42)});
  EXPECT_NEAR(covered_total(map), pi * r * r, 1e-10);
  for (const auto& share : map.shares()) {  // the lever arm points from the nearest image
    EXPECT_LE(std::hypot(share.arm[0], share.arm[1]), r + 1.0);
  }
  // Non-periodic x: the part beyond x = -1/2 is cut off.
  Coverage<2> cut;
  cut.build({{20, 16, 1}, {false, true, false}}, {particle_at(-0.5, 8.0, 0, r)});
  EXPECT_NEAR(covered_total(cut), 0.5 * pi * r * r, 1e-10);
}

TEST(Coverage, OverlappingParticlesShareCellsWithTotalCappedAtOne) {
  const Domain domain{{40, 30, 1}, {false, false, false}};
  Coverage<2> map;
  const double r = 6.0;
  // Overlap 1% of the radius.
  map.build(domain, {particle_at(20.0 - 0.995 * r, 15.0, 0, r, 1),
                     particle_at(20.0 + 0.995 * r, 15.0, 0, r, 2)});
  int shared = 0;
  std::array<double, 2> per_particle{0.0, 0.0};
  for (const auto& cell : map.cells()) {
    EXPECT_LE(cell.fraction, 1.0);
    double sum = 0.0;
    for (int s = cell.first; s < cell.first + cell.count; ++s) {
      sum += map.shares()[s].fraction;
      per_particle[map.shares()[s].particle] += map.shares()[s].fraction;
    }
    EXPECT_NEAR(sum, cell.fraction, 1e-14);
    shared += cell.count > 1;
  }
  EXPECT_GT(shared, 0);
  EXPECT_NEAR(per_particle[0], per_particle[1], 1e-10);  // mirror symmetric
  EXPECT_LT(covered_total(map), 2.0 * pi * r * r);
  EXPECT_GT(covered_total(map), 2.0 * pi * r * r - 1.0);  // the lens is tiny
}

// The per-cell view the IMB maps its packs from: every covered cell once, in row order
// (increasing k, j, i), with a positive fraction.
TEST(Coverage, CellsListEveryCoveredCellOnceInRowOrder) {
  const Domain domain{{30, 30, 1}, {false, false, false}};
  Coverage<2> map;
  map.build(domain, {particle_at(10.3, 10.1, 0, 4.2), particle_at(20.0, 12.0, 0, 3.1)});
  const auto& cells = map.cells();
  ASSERT_FALSE(cells.empty());
  auto row_order = [](const std::array<int, 3>& c) { return std::array<int, 3>{c[2], c[1], c[0]}; };
  for (std::size_t c = 0; c < cells.size(); ++c) {
    EXPECT_GT(cells[c].fraction, 0.0);
    if (c > 0) {
      EXPECT_LT(row_order(cells[c - 1].cell), row_order(cells[c].cell)) << "cell " << c;
    }
  }
  Coverage<2> none;
  none.build(domain, {});
  EXPECT_TRUE(none.empty());
  EXPECT_TRUE(none.cells().empty());
}

TEST(Coverage, RejectsBadParticles) {
  const Domain domain{{20, 20, 1}, {true, false, false}};
  Coverage<2> map;
  EXPECT_THROW(map.build(domain, {particle_at(5, 5, 0, -1.0)}), std::invalid_argument);
  EXPECT_THROW(map.build(domain, {particle_at(5, 5, 0, 10.0)}), std::invalid_argument);
  EXPECT_THROW(map.build(domain, {particle_at(NAN, 5, 0, 2.0)}), std::invalid_argument);
  EXPECT_THROW(map.build({{20, 20, 2}, {false, false, false}}, {}), std::invalid_argument);
}

}  // namespace
