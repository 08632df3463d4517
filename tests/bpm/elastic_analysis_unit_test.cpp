// Unit tests of tests/bpm/elastic_analysis.hpp on synthetic data.
#include "elastic_analysis.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <utility>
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

// A smooth step u0 s((t - z/c)/T), s(tau) = tau - sin(2 pi tau)/(2 pi) on [0, 1] (the source of
// in.elastic3d_wave), sampled at dt, passes heights z at the speed c: the half-amplitude times
// against z give 1/c.
TEST(ElasticAnalysis, SpeedFromHalfAmplitudeCrossings) {
  const double c = 250.0, rise = 1.0e-5, dt = 5.0e-7, u0 = 2.0e-7;
  std::vector<double> heights, arrivals;
  for (double z = 1.0e-3; z < 6.0e-3; z += 0.8e-3) {
    std::vector<double> t, u;
    for (int n = 0; n < 400; ++n) {
      t.push_back(n * dt);
      const double tau = std::min(1.0, std::max(0.0, (n * dt - z / c) / rise));
      u.push_back(u0 * (tau - std::sin(2 * kPi * tau) / (2 * kPi)));
    }
    heights.push_back(z);
    arrivals.push_back(el::crossing_time(t, u, 0.5 * u0));
  }
  const el::LineFit fit = el::fit_line(heights, arrivals);
  EXPECT_NEAR(1.0 / fit.slope, c, 0.01 * c);
  EXPECT_NEAR(fit.intercept, 0.5 * rise, 0.05 * dt);
  EXPECT_TRUE(std::isnan(el::crossing_time({0, 1}, {0, 0.1}, 0.5)));
}

// A mass-spring chain (mass 1, spring 1, spacing 1: long-wave speed c0 = 1, phase speed
// 2 sin(k/2)/k below it) driven at its first mass by the smooth step of rise time 2: the speeds
// of the one-third and of the half-height points of the front fitted over the sites `receivers`.
std::pair<double, double> chain_front_speeds(const std::vector<int>& receivers) {
  const int n = 300;
  const double dt = 0.05, rise = 2.0;
  std::vector<double> u(n, 0.0), v(n, 0.0), a(n, 0.0), t;
  std::vector<std::vector<double>> traces(receivers.size());
  const auto source = [&](double time) {
    const double tau = std::min(1.0, time / rise);
    return tau - std::sin(2 * kPi * tau) / (2 * kPi);
  };
  const auto accelerations = [&]() {
    for (int j = 0; j < n; ++j)
      a[j] = (j > 0 ? u[j - 1] - u[j] : 0.0) + (j + 1 < n ? u[j + 1] - u[j] : 0.0);
  };
  accelerations();
  for (int step = 1; step <= 3000; ++step) {  // the front reaches the free end at t = 300
    for (int j = 0; j < n; ++j) {
      v[j] += 0.5 * dt * a[j];
      u[j] += dt * v[j];
    }
    u[0] = source(step * dt);
    accelerations();
    for (int j = 0; j < n; ++j) v[j] += 0.5 * dt * a[j];
    t.push_back(step * dt);
    for (std::size_t r = 0; r < receivers.size(); ++r) traces[r].push_back(u[receivers[r]]);
  }
  std::vector<double> sites, third, half;
  for (std::size_t r = 0; r < receivers.size(); ++r) {
    sites.push_back(receivers[r]);
    third.push_back(el::front_arrival(t, traces[r], 1.0));
    half.push_back(el::crossing_time(t, traces[r], 0.5));
  }
  return {1.0 / el::fit_line(sites, third).slope, 1.0 / el::fit_line(sites, half).slope};
}

// The front spreads as an Airy front: far from the source its one-third point travels at c0,
// while the half-height point lags it more and more and gives a low speed. A few sites from the
// source (as the receivers of in.elastic3d_wave are, a few grains from theirs) the front is not
// yet the Airy front and the one-third point is slow too.
TEST(ElasticAnalysis, FrontArrivalOfADispersiveStepTravelsAtTheLongWaveSpeed) {
  const auto [c_third, c_half] = chain_front_speeds({20, 40, 60, 80, 100});
  EXPECT_NEAR(c_third, 1.0, 1e-3);  // measured 0.99964
  EXPECT_LT(c_half, 0.997);         // measured 0.99496
  const auto near = chain_front_speeds({2, 3, 4, 5, 6, 7});
  EXPECT_LT(near.first, 0.995);  // measured 0.9916
  EXPECT_GT(near.first, 0.985);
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
