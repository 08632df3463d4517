// Unit tests of tests/bpm/elastic_analysis.hpp on synthetic data.
#include "elastic_analysis.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

namespace el = bplbm_test::elastic;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Random grain centres in a cube of side 0.01 and their images under x -> x + H x + c.
void deformed_cloud(const el::Mat3& h, el::Positions& reference, el::Positions& current,
                    double noise) {
  std::mt19937 random(10007);
  std::uniform_real_distribution<double> uniform(-0.005, 0.005);
  std::normal_distribution<double> jitter(0.0, noise);
  for (int id = 1; id <= 300; ++id) {
    const el::Vec3 x{uniform(random), uniform(random), uniform(random)};
    el::Vec3 y;
    for (int i = 0; i < 3; ++i)
      y[i] = x[i] + h[i][0] * x[0] + h[i][1] * x[1] + h[i][2] * x[2] + 1e-4 * (i + 1) +
             (noise > 0 ? jitter(random) : 0.0);
    reference[id] = x;
    current[id] = y;
  }
}

}  // namespace

TEST(ElasticAnalysis, AffineGradientOfAnExactlyAffineMotion) {
  const el::Mat3 h{{{-1.0e-3, 2.0e-4, 0.0}, {3.0e-5, 1.5e-4, -2.0e-4}, {1.0e-4, 0.0, 2.5e-4}}};
  el::Positions reference, current;
  deformed_cloud(h, reference, current, 0.0);
  current.erase(7);  // an atom missing from one state is left out
  reference[10000] = {0.1, 0.1, 0.1};
  const el::Mat3 fit = el::affine_gradient(reference, current);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(fit[i][j], h[i][j], 1e-12) << i << j;
}

TEST(ElasticAnalysis, AffineGradientAveragesGrainScaleNoise) {
  // non-affine grain displacements of 1e-8 m on an affine field of 1e-3 strain over 1 cm
  const el::Mat3 h{{{4.0e-4, 0.0, 0.0}, {0.0, 4.0e-4, 0.0}, {0.0, 0.0, -1.0e-3}}};
  el::Positions reference, current;
  deformed_cloud(h, reference, current, 1.0e-8);
  const el::Mat3 fit = el::affine_gradient(reference, current);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(fit[i][j], h[i][j], 1e-6) << i << j;
}

TEST(ElasticAnalysis, AffineGradientOfTooFewOrCoplanarAtomsIsZero) {
  el::Positions a{{1, {0, 0, 0}}, {2, {1, 0, 0}}, {3, {0, 1, 0}}, {4, {1, 1, 0}}};
  el::Positions b = a;
  for (auto& [id, x] : b) x[0] *= 1.01;
  const el::Mat3 fit = el::affine_gradient(a, b);  // all in the plane z = 0
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_EQ(fit[i][j], 0.0);
  EXPECT_EQ(el::affine_gradient({}, {})[0][0], 0.0);
}

TEST(ElasticAnalysis, ReadsPositionsOfATextDump) {
  const std::string path = ::testing::TempDir() + "elastic_dump.txt";
  std::FILE* f = std::fopen(path.c_str(), "w");
  ASSERT_NE(f, nullptr);
  std::fprintf(f,
               "ITEM: TIMESTEP\n500\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS ff ff ff\n"
               "-1 1\n-1 1\n-1 1\nITEM: ATOMS id x y z\n7 1.5e-3 -2.0e-3 3.25e-3\n3 0 0.5 -0.5\n");
  std::fclose(f);
  const el::Positions p = el::read_dump_positions(path);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_DOUBLE_EQ(p.at(7)[0], 1.5e-3);
  EXPECT_DOUBLE_EQ(p.at(7)[2], 3.25e-3);
  EXPECT_DOUBLE_EQ(p.at(3)[1], 0.5);
  EXPECT_TRUE(el::read_dump_positions(path + ".missing").empty());
}

TEST(ElasticAnalysis, LineFit) {
  const el::LineFit fit = el::fit_line({1, 2, 3, 4}, {2.5, 4.5, 6.5, 8.5});
  EXPECT_NEAR(fit.slope, 2.0, 1e-14);
  EXPECT_NEAR(fit.intercept, 0.5, 1e-14);
  EXPECT_NEAR(fit.rms_residual, 0.0, 1e-14);
  const el::LineFit noisy = el::fit_line({0, 1, 2, 3}, {0, 1.1, 1.9, 3.0});
  EXPECT_NEAR(noisy.slope, 0.98, 1e-12);  // sxy / sxx = 4.9 / 5
  EXPECT_TRUE(std::isnan(el::fit_line({1, 1}, {1, 2}).slope));
  EXPECT_TRUE(std::isnan(el::fit_line({1}, {1}).slope));
}

// A standing wave's displacement a sin(omega t) with a smaller, faster oscillation on it (the
// grain-scale motions of a packing), sampled at 100 points per period.
TEST(ElasticAnalysis, PeriodFromZeroCrossings) {
  const double period = 8.0e-5, dt = period / 100, omega = 2 * kPi / period;
  std::vector<double> t, q;
  for (int n = 0; n <= 350; ++n) {
    t.push_back(n * dt);
    q.push_back(1.0e-8 * std::sin(omega * n * dt) + 3.0e-10 * std::sin(5.7 * omega * n * dt + 0.3));
  }
  EXPECT_EQ(el::zero_crossings(t, q).size(), 7u);  // t = 0 is no crossing
  EXPECT_NEAR(el::oscillation_period(t, q), period, 1e-3 * period);
  t.resize(120);  // one crossing
  q.resize(120);
  EXPECT_TRUE(std::isnan(el::oscillation_period(t, q)));
}

// The phase speed of the standing wave u_j = sin(2 pi n j / N) of a periodic mass-spring ring (N
// masses 1, springs 1, spacing 1: long-wave speed c0 = 1), started with that velocity and timed
// as in.elastic3d_modes and the test time a wave of the packing: N / (n T).
double ring_wave_speed(int sites, int n) {
  const double dt = 0.02, k = 2 * kPi * n / sites;
  std::vector<double> u(sites, 0.0), v(sites), a(sites), t, q;
  double norm = 0;
  for (int j = 0; j < sites; ++j) {
    v[j] = std::sin(k * j);
    norm += v[j] * v[j];
  }
  const auto accelerations = [&]() {
    for (int j = 0; j < sites; ++j)
      a[j] = u[(j + sites - 1) % sites] + u[(j + 1) % sites] - 2 * u[j];
  };
  accelerations();
  for (int step = 0; step * dt < 2.5 * sites / n; ++step) {
    double projection = 0;
    for (int j = 0; j < sites; ++j) projection += u[j] * std::sin(k * j) / norm;
    t.push_back(step * dt);
    q.push_back(projection);
    for (int j = 0; j < sites; ++j) {
      v[j] += 0.5 * dt * a[j];
      u[j] += dt * v[j];
    }
    accelerations();
    for (int j = 0; j < sites; ++j) v[j] += 0.5 * dt * a[j];
  }
  return sites / (n * el::oscillation_period(t, q));
}

// The ring's dispersion omega = 2 sin(k/2) is the lattice's: the n = 1 and 2 waves of 24 sites
// are 0.29% and 1.1% slower than c0, the extrapolation of both recovers c0.
TEST(ElasticAnalysis, LongWaveSpeedFromTwoStandingWavesOfAChain) {
  const int sites = 24;
  for (int n = 1; n <= 2; ++n) {
    const double k = 2 * kPi * n / sites;
    EXPECT_NEAR(ring_wave_speed(sites, n), std::sin(k / 2) / (k / 2), 2e-5) << n;
  }
  const double c1 = ring_wave_speed(sites, 1), c2 = ring_wave_speed(sites, 2);
  EXPECT_LT(c1, 0.998);
  EXPECT_NEAR(el::long_wave_speed(c1, c2), 1.0, 5e-5);
  EXPECT_DOUBLE_EQ(el::long_wave_speed(0.9, 0.6), 1.0);  // c = 1 - 0.1 (k/k1)^2
}

TEST(ElasticAnalysis, ElasticConstantsFromWaveSpeeds) {
  // E = 1e8 Pa, nu = 0.2, rho = 1600 kg/m^3: Vp^2 = E (1 - nu) / (rho (1 + nu) (1 - 2 nu)),
  // Vs^2 = E / (2 rho (1 + nu))
  const double e = 1.0e8, nu = 0.2, rho = 1600.0;
  const double vp = std::sqrt(e * (1 - nu) / (rho * (1 + nu) * (1 - 2 * nu)));
  const double vs = std::sqrt(e / (2 * rho * (1 + nu)));
  const el::Isotropic m = el::from_wave_speeds(rho, vp, vs);
  EXPECT_NEAR(m.young, e, 1e-6 * e);
  EXPECT_NEAR(m.poisson, nu, 1e-12);
  EXPECT_NEAR(m.shear, e / 2.4, 1e-6 * e);
  EXPECT_NEAR(m.p_wave, rho * vp * vp, 1e-6 * e);
  // Vp / Vs = sqrt(3) is the Poisson solid, nu = 1/4
  EXPECT_NEAR(el::from_wave_speeds(1.0, std::sqrt(3.0), 1.0).poisson, 0.25, 1e-14);
}
