// Solid fractions of discs and spheres: cell-wise exactness, covered area/volume against the
// exact value, smooth variation under sub-cell motion, periodic images and shared cells.
#include <gtest/gtest.h>

#include <cmath>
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

TEST(SolidFraction, SphereCellQuadratureErrorBelowTolerance) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double max_error = 0.0;
  for (int t = 0; t < 120; ++t) {
    const double r = 0.5 + 10.0 * unit(rng);
    const std::array<double, 3> lo{(2 * unit(rng) - 1) * (r + 1) - 0.5,
                                   (2 * unit(rng) - 1) * (r + 1) - 0.5,
                                   (2 * unit(rng) - 1) * (r + 1) - 0.5};
    // Reference: midpoint rule over z of the exact slice areas, 20000 slices (error < 1e-9).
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
  EXPECT_LT(worst, 1e-9);  // quadrature tolerance 1e-10 per cell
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
