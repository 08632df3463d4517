// bpm3d_elastic_consistency: Young's modulus and Poisson ratio of a bonded random sphere cube
// (examples/bpm/in.elastic3d_prepare) from two independent measurements of the same sample:
//  1. unconfined uniaxial compression (in.elastic3d_compress): E = axial stress / axial strain,
//     nu = -lateral strain / axial strain, strains from the affine fit to the grain positions of
//     the core (a strain gauge in the middle of the cube), axial stress = platen force / cube
//     cross-section; run at two strain rates to show it is quasi-static;
//  2. the speeds Vp, Vs of plane P and S pulses (in.elastic3d_wave) through the same cube, with
//     E and nu of isotropic elasticity (elastic_analysis.hpp). A plane pulse in a body much wider
//     than its wavelength strains it uniaxially (no lateral strain: the material beside it
//     moves alike), so Vp^2 = M / rho with the constrained modulus M = lambda + 2 G, not the bar
//     modulus E of a rod thinner than the wavelength; the receivers sit in the central column,
//     where the front passes before the free lateral faces' release reaches it.
// Pass: both E and nu agree within 10%.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "bplbm_run.hpp"
#include "elastic_analysis.hpp"
#include "validation_result.hpp"

namespace el = bplbm_test::elastic;

namespace {

const std::string kExamples = BPM_EXAMPLES;
constexpr double kTolerance = 0.10;
constexpr double kGrainDensity = 2500.0;  // rho_s of in.elastic3d_prepare
constexpr double kStrainRate = 0.2;       // [1/s]; the check runs at half this rate too

struct Compression {
  double young = NAN, poisson = NAN;
  double young_core = NAN;  // from the Love-Weber stress of the core instead of the platens
  double axial_strain = NAN;
  int states = 0;
};

// E and nu of in.elastic3d_compress's output in `dir`: the axial stress (mean of the top and
// bottom platen forces over the cross-section side^2) and the core's Love-Weber sigma_zz against
// the core's axial strain, and its lateral strain against it, fitted over the states after the
// first fifth of the loading (the start's ringing).
Compression analyse_compression(const bplbm_test::Run& run) {
  Compression c;
  const auto info = bplbm_test::numbers_after(run.text, "elastic3d_compress");
  if (info.size() != 4) return c;
  const double side = info[0], core_volume = std::pow(2 * info[1], 3);
  std::map<int, std::vector<double>> rows;  // step -> time, F_top, F_bottom, sum sigma_zz V
  for (const auto& r : bplbm_test::read_table(run.dir + "/compress.txt"))
    if (r.size() == 5) rows[static_cast<int>(r[0])] = {r[1], r[2], r[3], r[4]};
  const el::Positions reference = el::read_dump_positions(
      run.dir + "/core_" + std::to_string(static_cast<int>(info[3])) + ".txt");
  std::vector<double> axial, lateral, stress, stress_core;
  std::size_t k = 0;
  for (const auto& [step, r] : rows) {
    if (k++ < rows.size() / 5) continue;
    const el::Mat3 h = el::affine_gradient(
        reference, el::read_dump_positions(run.dir + "/core_" + std::to_string(step) + ".txt"));
    axial.push_back(h[2][2]);
    lateral.push_back(0.5 * (h[0][0] + h[1][1]));
    stress.push_back(0.5 * (r[1] - r[2]) / (side * side));  // compression: F_top > 0 is down
    stress_core.push_back(r[3] / core_volume);
  }
  c.states = static_cast<int>(axial.size());
  if (c.states < 5) return c;
  c.young = -el::fit_line(axial, stress).slope;  // compressive stress, tension positive
  c.young_core = el::fit_line(axial, stress_core).slope;
  c.poisson = -el::fit_line(axial, lateral).slope;
  c.axial_strain = axial.back();
  return c;
}

struct Wave {
  double speed = NAN;
  double residual = NAN;  // rms misfit of the arrival times [s]
  double density = NAN;   // bulk density of the core
  int grains = 0;         // receiver grains
};

// The front speed of in.elastic3d_wave's output: the times at which each receiver slab's mean
// displacement reaches half the source step, fitted against the slabs' heights.
Wave analyse_wave(const bplbm_test::Run& run) {
  Wave w;
  const auto info = bplbm_test::numbers_after(run.text, "elastic3d_wave");
  const auto density = bplbm_test::numbers_after(run.text, "elastic3d_density");
  if (info.size() != 15 || density.size() != 2) return w;
  const double u0 = info[1];
  const auto rows = bplbm_test::read_table(run.dir + "/wave.txt");
  std::vector<double> t;
  for (const auto& r : rows) t.push_back(r[0]);
  std::vector<double> heights, arrivals;
  for (int s = 0; s < 6; ++s) {
    std::vector<double> u;
    for (const auto& r : rows) u.push_back(r.size() == 8 ? r[2 + s] : NAN);
    heights.push_back(info[3 + s]);
    arrivals.push_back(el::crossing_time(t, u, 0.5 * u0));
    w.grains += static_cast<int>(info[9 + s]);
  }
  const el::LineFit fit = el::fit_line(heights, arrivals);
  w.speed = 1.0 / fit.slope;
  w.residual = fit.rms_residual;
  w.density = kGrainDensity * density[0] / density[1];
  return w;
}

double relative(double value, double reference) {
  return std::fabs(value - reference) / std::fabs(reference);
}

}  // namespace

TEST(BpmElastic3d, CompressionAgreesWithWaveSpeeds) {
  bplbm::Stopwatch clock;
  const auto sample = bplbm_test::run_bplbm("prepare", kExamples + "/in.elastic3d_prepare");
  ASSERT_EQ(sample.status, 0) << bplbm_test::tail(sample.text);
  const auto packing = bplbm_test::numbers_after(sample.text, "elastic3d_sample");
  ASSERT_EQ(packing.size(), 5u) << bplbm_test::tail(sample.text);
  const std::string restart = sample.dir + "/elastic3d_sample.restart";

  Compression rates[2];
  for (int k = 0; k < 2; ++k) {
    const double rate = kStrainRate / (k + 1);
    const auto run =
        bplbm_test::run_bplbm("compress" + std::to_string(k), kExamples + "/in.elastic3d_compress",
                              {{"restart_file", restart}, {"erate", std::to_string(rate)}});
    ASSERT_EQ(run.status, 0) << bplbm_test::tail(run.text);
    rates[k] = analyse_compression(run);
    ASSERT_GE(rates[k].states, 5) << "see " << run.dir;
  }
  const Compression& quasi_static = rates[1];
  // quasi-static: halving the strain rate changes E and nu by far less than the tolerance
  EXPECT_LT(relative(rates[0].young, rates[1].young), 0.1 * kTolerance);
  EXPECT_LT(relative(rates[0].poisson, rates[1].poisson), 0.1 * kTolerance);

  // S: polarised along x, the column narrow across x (the faces normal to the polarisation
  // release the shear) and wide along y (faces that a plane S wave leaves traction-free)
  const auto p_run = bplbm_test::run_bplbm("wave_p", kExamples + "/in.elastic3d_wave",
                                           {{"restart_file", restart}, {"axis", "3"}});
  ASSERT_EQ(p_run.status, 0) << bplbm_test::tail(p_run.text);
  const auto s_run = bplbm_test::run_bplbm(
      "wave_s", kExamples + "/in.elastic3d_wave",
      {{"restart_file", restart}, {"axis", "1"}, {"wx", "0.3"}, {"wy", "0.7"}});
  ASSERT_EQ(s_run.status, 0) << bplbm_test::tail(s_run.text);
  const Wave p = analyse_wave(p_run), s = analyse_wave(s_run);
  ASSERT_TRUE(std::isfinite(p.speed) && std::isfinite(s.speed)) << "see " << p_run.dir;
  const el::Isotropic wave = el::from_wave_speeds(p.density, p.speed, s.speed);

  const double error_e = relative(wave.young, quasi_static.young);
  const double error_nu = relative(wave.poisson, quasi_static.poisson);
  EXPECT_TRUE(bplbm::report_error(
      "bpm3d_elastic_consistency", "E_and_nu", wave.young, quasi_static.young, "max_rel_error",
      std::max(error_e, error_nu), kTolerance, clock.seconds(),
      bplbm::JsonLine()
          .add("source", "uniaxial compression vs P and S wave speeds, isotropic elasticity")
          .add("E_compression", quasi_static.young)
          .add("nu_compression", quasi_static.poisson)
          .add("E_compression_core_love_weber", quasi_static.young_core)
          .add("E_compression_rate_x2", rates[0].young)
          .add("nu_compression_rate_x2", rates[0].poisson)
          .add("axial_strain", quasi_static.axial_strain)
          .add("E_waves", wave.young)
          .add("nu_waves", wave.poisson)
          .add("rel_error_E", error_e)
          .add("rel_error_nu", error_nu)
          .add("vp", p.speed)
          .add("vs", s.speed)
          .add("bulk_density", p.density)
          .add("arrival_rms_residual_p", p.residual)
          .add("arrival_rms_residual_s", s.residual)
          .add("grains", static_cast<int>(packing[1]))
          .add("contact_number", packing[3])));
}
