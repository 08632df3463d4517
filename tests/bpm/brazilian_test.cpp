// Brazilian test on a bonded disc (inputs/brazilian.in): the tensile strength
// sigma_t = 2 F_peak / (pi D t) (t = 1: 2D, per unit thickness) grows in proportion to the bond
// strength at fixed packing (Potyondy & Cundall 2004), and the disc splits along the loading
// diameter. The platen speed is proportional to the bond strength, so every disc fails after
// the same number of steps at the same ratio of damping to bond forces (fix viscous resists the
// platens' motion: at one speed for all, its force adds a strength-independent offset to the
// peak load).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "bplbm_run.hpp"
#include "crack_file.hpp"
#include "validation_result.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kSpacing = 1.0e-3;
constexpr double kRadius = 15.0e-3;  // disc radius R: 30 particle diameters across
constexpr double kCentre = 0.02;
constexpr int kSteps = 3000;

struct Result {
  double peak_load = 0.0;
  double near_diameter = 0.0;  // fraction of broken bonds within R/4 of the loading diameter
  int broken = 0;
};

// x coordinates of the broken bonds in the step-`step` file of the crack series of fix bpm/bond.
std::vector<double> broken_x(const std::string& dir, int step) {
  std::vector<double> xs;
  for (const auto& s : bplbm_test::read_crack_file(dir + "/crack_" + std::to_string(step) + ".vtp"))
    xs.push_back(s.x[0]);
  return xs;
}

Result run_disc(const std::string& name, double strength) {
  Result r;
  const std::string dir = bplbm_test::fresh_workdir(name);
  std::vector<bplbm_test::Particle> disc;
  for (const auto& p : bplbm_test::hex_packing(41, 41, kSpacing, 0.0, 0.0, true, 2500.0)) {
    const double dx = p.x[0] - kCentre, dy = p.x[1] - kCentre;
    if (dx * dx + dy * dy <= (kRadius - 0.5 * kSpacing) * (kRadius - 0.5 * kSpacing))
      disc.push_back(p);
  }
  const double lo[3] = {0.0, 0.0, -0.5 * kSpacing}, hi[3] = {0.04, 0.04, 0.5 * kSpacing};
  EXPECT_TRUE(bplbm_test::write_data(dir + "/disc.data", disc, lo, hi));
  const bplbm_test::Vars vars = {
      {"xc", std::to_string(kCentre)},        {"yc", std::to_string(kCentre)},
      {"R", std::to_string(kRadius)},         {"cap", "0.0015"},
      {"v", std::to_string(0.01 * strength)}, {"gamma", "3.0"},
      {"fn", std::to_string(strength)},       {"steps", std::to_string(kSteps)}};
  EXPECT_EQ(bplbm_test::run_bplbm(name, std::string(BPM_INPUTS) + "/brazilian.in", vars, 1,
                                  /*keep_directory=*/true)
                .status,
            0)
      << "see " << dir;
  for (const auto& row : bplbm_test::read_table(dir + "/load.txt"))
    if (row.size() == 5) r.peak_load = std::max(r.peak_load, row[1]);
  const auto xs = broken_x(dir, kSteps);
  r.broken = static_cast<int>(xs.size());
  int near = 0;
  for (double x : xs)
    if (std::fabs(x - kCentre) < 0.25 * kRadius) ++near;
  r.near_diameter = xs.empty() ? 0.0 : static_cast<double>(near) / xs.size();
  return r;
}

}  // namespace

TEST(BpmBrazilian, TensileStrengthProportionalToBondStrength) {
  bplbm::Stopwatch clock;
  const double strengths[3] = {0.25, 0.5, 0.75};
  double ratio[3];
  for (int k = 0; k < 3; ++k) {
    const Result r = run_disc("fn" + std::to_string(k), strengths[k]);
    ASSERT_GT(r.broken, 20) << "the disc did not fail (bond strength " << strengths[k] << ")";
    EXPECT_GT(r.near_diameter, 0.5) << "no splitting crack along the loading diameter";
    const double sigma_t = 2.0 * r.peak_load / (kPi * 2.0 * kRadius);
    ratio[k] = sigma_t / strengths[k];
    std::printf(
        "bond strength %g N: peak load %g N, sigma_t %g N/m, %d broken bonds, %.0f%% "
        "within R/4 of the loading diameter\n",
        strengths[k], r.peak_load, sigma_t, r.broken, 100.0 * r.near_diameter);
  }
  const double mean = (ratio[0] + ratio[1] + ratio[2]) / 3.0;
  double worst = 0.0;
  for (double q : ratio) worst = std::max(worst, std::fabs(q - mean) / mean);
  EXPECT_TRUE(bplbm::report_absolute(
      "brazilian_linearity", "max_rel_deviation_sigma_t_over_Fbn", worst, 0.0, 0.05,
      clock.seconds(),
      bplbm::JsonLine()
          .add("source", "Potyondy & Cundall 2004: sigma_t proportional to bond strength")
          .add("sigma_t_over_Fbn_per_m", mean)
          .add("disc_diameter_particles", 30)));
}
