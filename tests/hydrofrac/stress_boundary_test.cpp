// Unit tests of the traction law of fix stress/boundary (liggghts_fix/stress_boundary.h) and of
// its 3D direction bins and their surface (liggghts_fix/cube_sphere.h).
#include "stress_boundary.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "cube_sphere.h"

namespace st = bplbm::stress;
using st::kPi;
using st::Vec3;

namespace {

// A star-shaped ring of n points about (cx, cy): radius R with a random +-20% wobble.
std::vector<Vec3> random_ring(int n, double cx, double cy, double R, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> wobble(0.8, 1.2), jitter(-0.3, 0.3);
  std::vector<Vec3> x;
  for (int k = 0; k < n; ++k) {
    const double a = -kPi + 2 * kPi * (k + 0.5 + jitter(gen)) / n, r = R * wobble(gen);
    x.push_back({cx + r * std::cos(a), cy + r * std::sin(a), 0.0});
  }
  return x;
}

// A star-shaped surface over the bins of `sphere` about c: each vertex on its bin's centre
// direction, tilted by up to 0.3 bin widths, at radius R with a random +-20% wobble.
std::vector<Vec3> random_ball(const st::CubeSphere& sphere, const Vec3& c, double R,
                              unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> wobble(0.8, 1.2), tilt(-0.3, 0.3);
  const double width = 0.5 * kPi / sphere.n();
  std::vector<Vec3> x;
  for (int b = 0; b < sphere.size(); ++b) {
    const Vec3 d =
        sphere.centre_direction(b) + Vec3{width * tilt(gen), width * tilt(gen), width * tilt(gen)};
    x.push_back(c + (R * wobble(gen) / st::norm(d)) * d);
  }
  return x;
}

// The loads of the surface (x, facets) under sigma: zero net force and torque, and their mean
// stress over the enclosed volume is sigma, to round-off.
void expect_balanced_and_exact(const st::Stress& sigma, const std::vector<Vec3>& x,
                               const std::vector<st::Facet>& facets, int dimension,
                               double thickness) {
  std::vector<Vec3> f;
  st::boundary_forces(sigma, x, facets, dimension, thickness, f);
  Vec3 net, torque;
  double scale = 0.0, lever = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    net = net + f[k];
    torque = torque + st::cross(x[k], f[k]);
    scale += st::norm(f[k]);
    lever = std::max(lever, st::norm(x[k]));
  }
  EXPECT_LT(st::norm(net), 1e-12 * scale);
  EXPECT_LT(st::norm(torque), 1e-12 * scale * lever);
  const double volume = st::enclosed_volume(x, facets, dimension, thickness);
  ASSERT_GT(volume, 0.0);
  const st::Stress m = st::mean_stress_of_loads(x, f, volume);
  const double tol = 1e-10 * (std::fabs(sigma.xx) + std::fabs(sigma.yy) + std::fabs(sigma.zz));
  EXPECT_NEAR(m.xx, sigma.xx, tol);
  EXPECT_NEAR(m.yy, sigma.yy, tol);
  EXPECT_NEAR(m.zz, sigma.zz, tol);
  EXPECT_NEAR(m.xy, sigma.xy, tol);
  EXPECT_NEAR(m.xz, sigma.xz, tol);
  EXPECT_NEAR(m.yz, sigma.yz, tol);
}

}  // namespace

TEST(StressBoundary, PrincipalFormRotatesTheTensor) {
  const st::Stress s = st::from_principal(-3.0, -1.0, kPi / 6);
  // invariants: trace and determinant are those of diag(-3, -1)
  EXPECT_NEAR(s.xx + s.yy, -4.0, 1e-14);
  EXPECT_NEAR(s.xx * s.yy - s.xy * s.xy, 3.0, 1e-14);
  // (cos 30, sin 30) is the eigenvector of -3
  const double c = std::cos(kPi / 6), sn = std::sin(kPi / 6);
  EXPECT_NEAR(s.xx * c + s.xy * sn, -3.0 * c, 1e-14);
  EXPECT_NEAR(s.xy * c + s.yy * sn, -3.0 * sn, 1e-14);
  const st::Stress x = st::from_principal(-2.0, -1.0, 0.0);
  EXPECT_DOUBLE_EQ(x.xx, -2.0);
  EXPECT_DOUBLE_EQ(x.yy, -1.0);
  EXPECT_DOUBLE_EQ(x.xy, 0.0);
  EXPECT_DOUBLE_EQ(x.zz, 0.0);
}

// 3D: S1, S2, S3 are the eigenvalues of sigma with the eigenvectors d1, d2, d1 x d2 (directions
// of any length; the second made orthogonal when within the tolerance).
TEST(StressBoundary, PrincipalForm3DHasTheGivenEigenpairs) {
  const Vec3 d1{1.0, 2.0, 2.0}, d2{2.0 * 5.0, 1.0 * 5.0, -2.0 * 5.0}, e3{-2.0, 2.0, -1.0};
  st::Stress s;
  ASSERT_EQ(st::from_principal(-3.0, -2.0, -1.0, d1, d2, s), "");
  const Vec3 e[3] = {(1.0 / 3.0) * d1, (1.0 / 15.0) * d2, (1.0 / 3.0) * e3};
  const double value[3] = {-3.0, -2.0, -1.0};
  for (int k = 0; k < 3; ++k) {
    const Vec3 r = s * e[k] - value[k] * e[k];
    EXPECT_LT(st::norm(r), 1e-14) << "principal direction " << k + 1;
  }
  EXPECT_NEAR(s.xx + s.yy + s.zz, -6.0, 1e-14);
  // nearly orthogonal (cos 5e-4): accepted, S2's direction made exactly orthogonal
  ASSERT_EQ(st::from_principal(-3.0, -2.0, -1.0, {1, 0, 0}, {5e-4, 1, 0}, s), "");
  EXPECT_NEAR(s.xx, -3.0, 1e-14);
  EXPECT_NEAR(s.yy, -2.0, 1e-14);
  EXPECT_NEAR(s.zz, -1.0, 1e-14);
  EXPECT_NEAR(s.xy, 0.0, 1e-14);
}

TEST(StressBoundary, PrincipalForm3DRefusesBadDirections) {
  st::Stress s;
  EXPECT_EQ(st::from_principal(-1, -1, -1, {0, 0, 0}, {0, 1, 0}, s), "the direction of S1 is zero");
  EXPECT_EQ(st::from_principal(-1, -1, -1, {1, 0, 0}, {0, 0, 0}, s), "the direction of S2 is zero");
  const std::string skew = st::from_principal(-1, -1, -1, {1, 0, 0}, {1, 1, 0}, s);
  EXPECT_NE(skew.find("not orthogonal (angle 45 degrees"), std::string::npos) << skew;
  EXPECT_NE(st::from_principal(-1, -1, -1, {1, 0, 0}, {2e-3, 1, 0}, s), "");
  EXPECT_NE(st::from_principal(-1, -1, -1, {1, 0, 0}, {2, 0, 0}, s), "");  // parallel
}

TEST(StressBoundary, SectorsCoverAllAngles) {
  EXPECT_EQ(st::sector_of(-1.0, -1e-12, 4), 0);
  EXPECT_EQ(st::sector_of(1.0, -1e-12, 4), 1);
  EXPECT_EQ(st::sector_of(1.0, 1e-12, 4), 2);
  EXPECT_EQ(st::sector_of(-1.0, 1e-12, 4), 3);
  EXPECT_EQ(st::sector_of(-1.0, 0.0, 4), 3);  // atan2(0, -1) = pi: the last sector
  EXPECT_EQ(st::sector_of(0.0, 0.0, 7), 3);   // the centre itself: angle 0
}

TEST(StressBoundary, EnclosedAreaOfASquare) {
  const std::vector<Vec3> ccw = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}};
  const std::vector<Vec3> cw = {{0, 0, 0}, {0, 2, 0}, {2, 2, 0}, {2, 0, 0}};
  EXPECT_DOUBLE_EQ(st::enclosed_volume(ccw, st::ring_facets(4), 2, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(st::enclosed_volume(ccw, st::ring_facets(4), 2, 0.5), 2.0);
  EXPECT_DOUBLE_EQ(st::enclosed_volume(cw, st::ring_facets(4), 2, 1.0), -4.0);
}

// 2D: zero net force and torque, and the loads' mean stress is the applied one, for any polygon.
TEST(StressBoundary, LoadsBalanceAndCarryTheAppliedStress) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const std::vector<Vec3> x = random_ring(37, 0.013, -0.004, 0.015, seed);
    expect_balanced_and_exact(st::from_principal(-2.0e5, -0.7e5, 0.4), x, st::ring_facets(37), 2,
                              0.01);
  }
}

// On a circle of n points under isotropic pressure p each grain gets p times its share of the
// perimeter, pointing inwards (compression negative).
TEST(StressBoundary, IsotropicPressureOnACircle) {
  const int n = 60;
  const double R = 0.02, p = 1.0e4;
  std::vector<Vec3> x, f;
  for (int k = 0; k < n; ++k)
    x.push_back({R * std::cos(2 * kPi * k / n), R * std::sin(2 * kPi * k / n), 0});
  st::Stress iso;
  iso.xx = iso.yy = -p;
  st::boundary_forces(iso, x, st::ring_facets(n), 2, 1.0, f);
  const double edge = 2 * R * std::sin(kPi / n);
  for (int k = 0; k < n; ++k) {
    EXPECT_NEAR(st::dot(f[k], x[k]), -p * edge * std::cos(kPi / n) * R, 1e-12 * p * R * R);
    EXPECT_NEAR(f[k].x * x[k].y - f[k].y * x[k].x, 0.0, 1e-12 * p * R * R);
    EXPECT_EQ(f[k].z, 0.0);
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
  std::vector<Vec3> x;
  for (int k = 0; k < 4; ++k) x.push_back({k * a, 0.0, 0.0});          // bottom, left to right
  for (int k = 0; k < 4; ++k) x.push_back({4 * a, k * a, 0.0});        // right, upwards
  for (int k = 0; k < 4; ++k) x.push_back({(4 - k) * a, 4 * a, 0.0});  // top
  for (int k = 0; k < 4; ++k) x.push_back({0.0, (4 - k) * a, 0.0});    // left, downwards
  const std::vector<double> radius(x.size(), r);
  const double inner = 9 * kPi * r * r;  // the 3 x 3 grains inside
  const double fraction = (inner + st::boundary_disc_area_inside(x, radius)) /
                          st::enclosed_volume(x, st::ring_facets(16), 2, 1.0);
  EXPECT_NEAR(fraction, kPi / 4, 1e-14);
  EXPECT_LT(fraction, st::kDensestDiscPacking);
}

// Any simple polygon: the interior angles sum to (n - 2) pi, so equal discs on its corners put
// (n - 2) / 2 disc areas inside.
TEST(StressBoundary, BoundaryDiscsInsideSumTheInteriorAngles) {
  const std::vector<Vec3> x = random_ring(37, 0.3, -0.2, 2.0, 11u);
  const std::vector<double> radius(x.size(), 0.1);
  EXPECT_NEAR(st::boundary_disc_area_inside(x, radius), 35 * kPi * 0.01 / 2, 1e-12);
}

// Every bin's centre direction is in the bin; every direction falls in a bin; the bins' solid
// angles (counted with uniformly random directions) differ by less than a factor of 1.5.
TEST(CubeSphere, BinsCoverTheSphereEvenly) {
  for (int n : {1, 2, 5}) {
    const st::CubeSphere sphere(n);
    ASSERT_EQ(sphere.size(), 6 * n * n);
    for (int b = 0; b < sphere.size(); ++b) EXPECT_EQ(sphere.bin_of(sphere.centre_direction(b)), b);
  }
  const st::CubeSphere sphere(4);
  std::mt19937 gen(7);
  std::normal_distribution<double> gauss;
  std::vector<int> count(sphere.size(), 0);
  const int samples = 400000;
  for (int s = 0; s < samples; ++s) {
    const int b = sphere.bin_of({gauss(gen), gauss(gen), gauss(gen)});
    ASSERT_GE(b, 0);
    ASSERT_LT(b, sphere.size());
    ++count[b];
  }
  const auto [least, most] = std::minmax_element(count.begin(), count.end());
  EXPECT_GT(*least, 0);
  EXPECT_LT(double(*most) / *least, 1.5);
  EXPECT_EQ(sphere.bin_of({0, 0, 0}), sphere.bin_of({1, 0, 0}));  // the centre itself: face +x
}

// The triangles of the bins form a closed, consistently oriented surface: every edge is used once
// in each direction, 12 n^2 - 4 triangles, every bin a vertex, outward normals (positive volume,
// 4/3 for the octahedron of n = 1, close to the unit ball's for n = 8).
TEST(CubeSphere, SurfaceIsClosedAndOrientedOutwards) {
  for (int n : {1, 2, 3, 6, 8}) {
    const st::CubeSphere sphere(n);
    const auto& triangles = sphere.triangles();
    EXPECT_EQ(int(triangles.size()), 12 * n * n - 4);
    std::map<std::pair<int, int>, int> directed;
    std::set<int> used;
    for (const st::Facet& t : triangles)
      for (int e = 0; e < 3; ++e) {
        ++directed[{t.v[e], t.v[(e + 1) % 3]}];
        used.insert(t.v[e]);
      }
    for (const auto& [edge, uses] : directed) {
      EXPECT_EQ(uses, 1);
      EXPECT_EQ(directed.count({edge.second, edge.first}), 1u);
    }
    EXPECT_EQ(int(used.size()), sphere.size());
    std::vector<Vec3> x;
    for (int b = 0; b < sphere.size(); ++b) x.push_back(sphere.centre_direction(b));
    const double volume = st::enclosed_volume(x, triangles, 3, 1.0);
    if (n == 1) {
      EXPECT_NEAR(volume, 4.0 / 3.0, 1e-14);
    } else if (n == 8) {
      EXPECT_NEAR(volume, 4.0 / 3.0 * kPi, 0.02 * 4.0 / 3.0 * kPi);
    }
    for (const st::Facet& t : triangles)  // each triangle faces away from the centre
      EXPECT_GT(st::dot(st::area_vector(t, x, 3, 1.0), x[t.v[0]] + x[t.v[1]] + x[t.v[2]]), 0.0);
    for (int b = 0; b < sphere.size(); ++b) {
      EXPECT_GE(sphere.neighbours()[b].size(), 3u);
      EXPECT_LE(sphere.neighbours()[b].size(), 8u);
    }
  }
}

// 3D: zero net force and torque, and the loads' mean stress is the applied one (rotated
// triaxial), on random star-shaped surfaces of the bins.
TEST(StressBoundary, LoadsBalanceAndCarryTheAppliedStress3D) {
  st::Stress sigma;
  ASSERT_EQ(st::from_principal(-3.0e5, -2.0e5, -1.0e5, {1, 1, 1}, {1, -1, 0}, sigma), "");
  for (int n : {1, 3, 6})
    for (unsigned seed : {1u, 2u}) {
      const st::CubeSphere sphere(n);
      expect_balanced_and_exact(sigma, random_ball(sphere, {0.01, -0.02, 0.005}, 0.03, seed),
                                sphere.triangles(), 3, 1.0);
    }
}

// Empty bins: each takes the grain of its farthest-reaching non-empty neighbour, round by round.
TEST(CubeSphere, EmptyBinsTakeTheFarthestNeighbour) {
  const st::CubeSphere sphere(3);
  const auto& nb = sphere.neighbours();
  std::vector<st::BinGrain> bins(sphere.size());
  for (int b = 0; b < sphere.size(); ++b) bins[b] = {1.0 + 0.001 * b, 1000 + b};
  const int empty = 13, far = nb[empty].front(), near = nb[empty].back();
  bins[empty].extent = -1.0;
  bins[far] = {5.0, 7};
  bins[near] = {2.0, 8};
  std::vector<st::BinGrain> filled = bins;
  st::fill_empty_bins(filled, nb);
  EXPECT_EQ(filled[empty].tag, 7);
  EXPECT_EQ(filled[empty].extent, 5.0);
  // all empty but bin 0: every bin takes its grain, in as many rounds as it is steps away
  std::vector<st::BinGrain> lone(sphere.size(), st::BinGrain{-1.0, 0});
  lone[0] = {1.0, 42};
  st::fill_empty_bins(lone, nb);
  for (const st::BinGrain& c : lone) EXPECT_EQ(c.tag, 42);
  // none: they stay empty
  std::vector<st::BinGrain> none(sphere.size(), st::BinGrain{-1.0, 0});
  st::fill_empty_bins(none, nb);
  for (const st::BinGrain& c : none) EXPECT_LT(c.extent, 0.0);
}

// The surface with empty bins filled (a grain on several vertices, degenerate triangles) is still
// closed: the loads summed per grain balance and carry sigma exactly.
TEST(StressBoundary, FilledEmptyBinsKeepTheLoadsExact) {
  const st::CubeSphere sphere(5);
  const std::vector<Vec3> grains = random_ball(sphere, {0, 0, 0}, 1.0, 5u);
  std::mt19937 gen(3);
  std::bernoulli_distribution drop(0.3);
  std::vector<st::BinGrain> bins(sphere.size());
  for (int b = 0; b < sphere.size(); ++b)
    bins[b] = {drop(gen) || (b >= 30 && b < 40) ? -1.0 : st::norm(grains[b]), b};
  st::fill_empty_bins(bins, sphere.neighbours());
  std::vector<Vec3> x;
  int duplicates = 0;
  for (int b = 0; b < sphere.size(); ++b) {
    ASSERT_GE(bins[b].extent, 0.0);
    x.push_back(grains[bins[b].tag]);
    duplicates += bins[b].tag != b;
  }
  EXPECT_GT(duplicates, 40);  // about a third of the 150 bins
  st::Stress sigma;
  ASSERT_EQ(st::from_principal(-1.5, -1.0, -3.0, {0, 1, 1}, {0, 1, -1}, sigma), "");
  expect_balanced_and_exact(sigma, x, sphere.triangles(), 3, 1.0);
  // per grain (what the fix applies): the same sums
  std::vector<Vec3> f, per_grain(grains.size());
  st::boundary_forces(sigma, x, sphere.triangles(), 3, 1.0, f);
  for (int b = 0; b < sphere.size(); ++b) per_grain[bins[b].tag] = per_grain[bins[b].tag] + f[b];
  const st::Stress m = st::mean_stress_of_loads(grains, per_grain,
                                                st::enclosed_volume(x, sphere.triangles(), 3, 1.0));
  EXPECT_NEAR(m.zz, sigma.zz, 1e-12);
  EXPECT_NEAR(m.yz, sigma.yz, 1e-12);
}

// A ball cut by a plane: a half with its centre on the plane, the cap volume pi t^2 (3 r - t) / 3
// of height t = r - h outside, nothing or all beyond a radius.
TEST(StressBoundary, BallFractionInsideAPlane) {
  const double r = 2.0, ball = 4.0 / 3.0 * kPi * r * r * r;
  EXPECT_DOUBLE_EQ(st::ball_fraction_inside(0.0, r), 0.5);
  EXPECT_DOUBLE_EQ(st::ball_fraction_inside(r, r), 1.0);
  EXPECT_DOUBLE_EQ(st::ball_fraction_inside(-r, r), 0.0);
  EXPECT_DOUBLE_EQ(st::ball_fraction_inside(-3 * r, r), 0.0);
  const double h = 0.5, t = r - h;
  EXPECT_NEAR(st::ball_fraction_inside(h, r), 1.0 - kPi * t * t * (3 * r - t) / 3 / ball, 1e-15);
  EXPECT_NEAR(st::ball_fraction_inside(h, r) + st::ball_fraction_inside(-h, r), 1.0, 1e-15);
}

// Grains against the surface of a cube-sphere whose vertices lie on the cube [-1, 1]^3: cut by the
// face they touch (a grain on a vertex in half), whole inside, nothing outside.
TEST(CubeSphere, GrainFractionInsideIsCutByTheSurface) {
  const st::CubeSphere sphere(4);
  std::vector<Vec3> x;
  for (int b = 0; b < sphere.size(); ++b) {
    const Vec3 d = sphere.centre_direction(b);
    x.push_back((1.0 / std::max({std::fabs(d.x), std::fabs(d.y), std::fabs(d.z)})) * d);
  }
  const Vec3 c{0, 0, 0};
  EXPECT_DOUBLE_EQ(st::grain_fraction_inside(x[5], 0.1, c, sphere, x), 0.5);
  EXPECT_DOUBLE_EQ(st::grain_fraction_inside({0.2, -0.3, 0.1}, 0.1, c, sphere, x), 1.0);
  EXPECT_DOUBLE_EQ(st::grain_fraction_inside({0.2, -1.3, 0.1}, 0.1, c, sphere, x), 0.0);
  // a grain poking out through the middle of face +z (the triangles there are in the plane z = 1
  // of the cube's face, within 0.75 of its centre)
  for (const Vec3& p : {Vec3{0.1, 0.05, 0.97}, Vec3{-0.3, 0.2, 1.04}})
    EXPECT_NEAR(st::grain_fraction_inside(p, 0.1, c, sphere, x),
                st::ball_fraction_inside(1.0 - p.z, 0.1), 1e-14);
  // the same about another centre, with the surface moved along
  const Vec3 shift{0.3, -0.2, 0.5};
  std::vector<Vec3> moved;
  for (const Vec3& v : x) moved.push_back(v + shift);
  EXPECT_NEAR(st::grain_fraction_inside(Vec3{0.1, 0.05, 0.97} + shift, 0.1, shift, sphere, moved),
              st::ball_fraction_inside(0.03, 0.1), 1e-14);
}

// The smooth volume through the vertices: exact on a sphere (any bins, any centre), larger than
// the triangles' volume there (they cut chords), and the loads scaled by V_s / V carry sigma over
// V_s with zero net force and torque.
TEST(StressBoundary, SmoothVolumeThroughTheVertices) {
  const Vec3 c{0.3, -0.1, 0.2};
  for (int n : {1, 3, 6}) {
    const st::CubeSphere sphere(n);
    std::vector<Vec3> x;
    for (int b = 0; b < sphere.size(); ++b) x.push_back(c + 2.0 * sphere.centre_direction(b));
    const double vs = st::smooth_volume(c, x, sphere.triangles());
    EXPECT_NEAR(vs, 4.0 / 3.0 * kPi * 8.0, 1e-12 * vs) << "n = " << n;
    EXPECT_GT(vs, st::enclosed_volume(x, sphere.triangles(), 3, 1.0));
  }
  const st::CubeSphere sphere(4);
  const std::vector<Vec3> x = random_ball(sphere, c, 1.0, 9u);
  const double vs = st::smooth_volume(c, x, sphere.triangles());
  const double v = st::enclosed_volume(x, sphere.triangles(), 3, 1.0);
  st::Stress sigma;
  ASSERT_EQ(st::from_principal(-3.0, -2.0, -1.0, {1, 2, 0}, {-2, 1, 3}, sigma), "");
  std::vector<Vec3> f;
  st::boundary_forces((vs / v) * sigma, x, sphere.triangles(), 3, 1.0, f);
  const st::Stress m = st::mean_stress_of_loads(x, f, vs);
  EXPECT_NEAR(m.xx, sigma.xx, 1e-12);
  EXPECT_NEAR(m.zz, sigma.zz, 1e-12);
  EXPECT_NEAR(m.xy, sigma.xy, 1e-12);
  EXPECT_NEAR(m.yz, sigma.yz, 1e-12);
}
