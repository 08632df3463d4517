// bpm3d_elastic_consistency: Young's modulus and Poisson ratio of a bonded random sphere cube
// (examples/bpm/in.elastic3d_prepare) from two independent measurements of the same sample:
//  1. unconfined uniaxial compression (in.elastic3d_compress): E = axial stress / axial strain,
//     nu = -lateral strain / axial strain in the core (the central half of the cube, where the
//     waves travel): strains from the affine fit to its grain positions (a strain gauge), stress
//     its Love-Weber mean stress; run at two strain rates to show it is quasi-static. The platen
//     force over the cross-section gives a lower E: the grain layers the preparation's walls
//     ordered are looser (volume fraction 0.646 against 0.676 in the core) and softer;
//  2. the speeds Vp, Vs of plane P and S step fronts (in.elastic3d_wave) through the same cube,
//     with E and nu of isotropic elasticity (elastic_analysis.hpp) and the core's bulk density.
//     A plane front in a body much wider than its wavelength strains it uniaxially (no lateral
//     strain: the material beside it moves alike), so Vp^2 = M / rho with the constrained
//     modulus M = lambda + 2 G, not the bar modulus E of a rod thinner than the wavelength; the
//     receivers sit in the central column, where the front passes before the free lateral
//     faces' release reaches it. The source step is short (5 us, a grain diameter of S
//     wavelength): its front is dispersion-dominated (an Airy front), and its one-third point
//     travels at the long-wave (continuum) speed whatever the rise time (el::front_arrival).
// Pass: both E and nu agree within 10%.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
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
  double young = NAN, poisson = NAN;  // from the core's Love-Weber stress and strains
  double young_platen = NAN;          // from the platen force over the cross-section instead
  double axial_strain = NAN;
  int states = 0;
};

// E and nu of in.elastic3d_compress's output: the core's Love-Weber sigma_zz (and, for
// comparison, the mean platen force over the cross-section side^2) and the core's lateral strain
// against its axial strain, fitted over the states after the first fifth of the loading (the
// start's ringing).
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
  c.young = el::fit_line(axial, stress_core).slope;  // tension positive
  c.young_platen = -el::fit_line(axial, stress).slope;
  c.poisson = -el::fit_line(axial, lateral).slope;
  c.axial_strain = axial.back();
  return c;
}

struct Wave {
  double speed = NAN;       // of the front (one-third point of the step)
  double speed_half = NAN;  // of the half-height point, for comparison
  double density = NAN;     // bulk density of the core
};

// The front speed of in.elastic3d_wave's output: the arrival times of the step front at the
// receiver slabs (el::front_arrival of their mean displacements) fitted against the slabs'
// heights.
Wave analyse_wave(const bplbm_test::Run& run) {
  Wave w;
  const auto info = bplbm_test::numbers_after(run.text, "elastic3d_wave");
  const auto density = bplbm_test::numbers_after(run.text, "elastic3d_density");
  if (info.size() != 15 || density.size() != 2) return w;
  const double u0 = info[1];
  const auto rows = bplbm_test::read_table(run.dir + "/wave.txt");
  std::vector<double> t;
  for (const auto& r : rows) t.push_back(r[0]);
  std::vector<double> heights, arrivals, half;
  for (int s = 0; s < 6; ++s) {
    if (info[9 + s] == 0) continue;  // an empty slab
    std::vector<double> u;
    for (const auto& r : rows) u.push_back(r.size() == 8 ? r[2 + s] : NAN);
    heights.push_back(info[3 + s]);
    arrivals.push_back(el::front_arrival(t, u, u0));
    half.push_back(el::crossing_time(t, u, 0.5 * u0));
  }
  const el::LineFit fit = el::fit_line(heights, arrivals);
  w.speed = 1.0 / fit.slope;
  w.speed_half = 1.0 / el::fit_line(heights, half).slope;
  w.density = kGrainDensity * density[0] / density[1];
  return w;
}

double relative(double value, double reference) {
  return std::fabs(value - reference) / std::fabs(reference);
}

}  // namespace

// The cube has n_side^3 = 2744 spheres (14 per side); BPLBM_ELASTIC3D_N_SIDE=20 runs the same
// check on 8000 (about 3 minutes instead of 20 s).
TEST(BpmElastic3d, CompressionAgreesWithWaveSpeeds) {
  bplbm::Stopwatch clock;
  const char* n_side = std::getenv("BPLBM_ELASTIC3D_N_SIDE");
  const auto sample = bplbm_test::run_bplbm("prepare", kExamples + "/in.elastic3d_prepare",
                                            {{"n_side", n_side ? n_side : "14"}});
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

  // Six pulses: from the bottom and from the top face, P and S polarised along x and along y; the
  // speeds are averaged over the two faces (and polarisations). An S column is narrow across its
  // polarisation and wide along the other lateral axis: a plane S wave leaves the faces parallel
  // to its polarisation traction-free, but the two faces normal to it must shed its shear stress.
  // That release starts where the source meets them and runs at Vp, so it reaches the column
  // (a = 0.35 L from those faces) at height z before the S front only above
  // z = a / sqrt((Vp/Vs)^2 - 1), about 0.3 L: the S slabs lie between 0.06 L (above the source
  // layer) and 0.31 L; the P slabs, which the lateral release reaches after the front, between
  // 0.15 L and 0.51 L.
  struct Pulse {
    const char* axis;
    const char* wx;
    const char* wy;
    const char* z_first;
    const char* slab_frac;
  };
  const Pulse pulses[3] = {
      {"3", "0.3", "0.3", "0.15", "0.06"},
      {"1", "0.3", "0.7", "0.06", "0.042"},
      {"2", "0.7", "0.3", "0.06", "0.042"},
  };
  Wave waves[2][3];  // [face: bottom, top][P, S along x, S along y]
  for (int f = 0; f < 2; ++f)
    for (int k = 0; k < 3; ++k) {
      const Pulse& q = pulses[k];
      const auto run =
          bplbm_test::run_bplbm(std::string("wave_") + (f == 0 ? "bottom_" : "top_") + q.axis,
                                kExamples + "/in.elastic3d_wave",
                                {{"restart_file", restart},
                                 {"face", f == 0 ? "-1" : "1"},
                                 {"axis", q.axis},
                                 {"wx", q.wx},
                                 {"wy", q.wy},
                                 {"z_first", q.z_first},
                                 {"slab_frac", q.slab_frac}});
      ASSERT_EQ(run.status, 0) << bplbm_test::tail(run.text);
      waves[f][k] = analyse_wave(run);
      ASSERT_TRUE(std::isfinite(waves[f][k].speed)) << "see " << run.dir;
    }
  const double vp = 0.5 * (waves[0][0].speed + waves[1][0].speed);
  const double vs =
      0.25 * (waves[0][1].speed + waves[0][2].speed + waves[1][1].speed + waves[1][2].speed);
  const double vp_half = 0.5 * (waves[0][0].speed_half + waves[1][0].speed_half);
  const double vs_half = 0.25 * (waves[0][1].speed_half + waves[0][2].speed_half +
                                 waves[1][1].speed_half + waves[1][2].speed_half);
  const double density = waves[0][0].density;
  const el::Isotropic wave = el::from_wave_speeds(density, vp, vs);

  const double error_e = relative(wave.young, quasi_static.young);
  const double error_nu = relative(wave.poisson, quasi_static.poisson);
  EXPECT_TRUE(bplbm::report_error(
      "bpm3d_elastic_consistency", "E_and_nu", wave.young, quasi_static.young, "rel_error",
      std::max(error_e, error_nu), kTolerance, clock.seconds(),
      bplbm::JsonLine()
          .add("source", "uniaxial compression vs P and S wave speeds, isotropic elasticity")
          .add("E_compression", quasi_static.young)
          .add("nu_compression", quasi_static.poisson)
          .add("E_compression_platen", quasi_static.young_platen)
          .add("E_compression_rate_x2", rates[0].young)
          .add("nu_compression_rate_x2", rates[0].poisson)
          .add("axial_strain", quasi_static.axial_strain)
          .add("E_waves", wave.young)
          .add("nu_waves", wave.poisson)
          .add("rel_error_E", error_e)
          .add("rel_error_nu", error_nu)
          .add("vp", vp)
          .add("vs", vs)
          .add("vp_bottom", waves[0][0].speed)
          .add("vp_top", waves[1][0].speed)
          .add("vs_x_bottom", waves[0][1].speed)
          .add("vs_y_bottom", waves[0][2].speed)
          .add("vs_x_top", waves[1][1].speed)
          .add("vs_y_top", waves[1][2].speed)
          .add("vp_half_height", vp_half)
          .add("vs_half_height", vs_half)
          .add("bulk_density", density)
          .add("grains", static_cast<int>(packing[1]))
          .add("contact_number", packing[3])));
}

// The wave-speed measurement on a bonded FCC cube (in.elastic3d_fcc, 4631 spheres): a Bravais
// lattice has no non-affine relaxation, so its static moduli under an affine boundary
// (in.elastic3d_affine: C11 from uniaxial strain, C44 from simple shear, the core's Love-Weber
// stress) are exact and the fronts along [001] must travel at sqrt(C11/rho) and sqrt(C44/rho)
// (rho and the stresses both from the core's spheres, so their region's count cancels).
TEST(BpmElastic3d, FrontSpeedsOfAnFccCubeMatchItsStaticModuli) {
  bplbm::Stopwatch clock;
  const auto cube = bplbm_test::run_bplbm("fcc", kExamples + "/in.elastic3d_fcc");
  ASSERT_EQ(cube.status, 0) << bplbm_test::tail(cube.text);
  const std::string restart = cube.dir + "/elastic3d_sample.restart";
  const bplbm_test::Vars sizes = {
      {"restart_file", restart}, {"d_small", "1.0e-3"}, {"d_large", "1.0e-3"}};
  double modulus[2] = {NAN, NAN};  // C11, C44
  for (int mode = 1; mode <= 2; ++mode) {
    bplbm_test::Vars vars = sizes;  // the lattice is at rest long before 2500 steps
    vars.insert(vars.end(),
                {{"mode", std::to_string(mode)}, {"n_ramp", "1000"}, {"n_hold", "1500"}});
    const auto run = bplbm_test::run_bplbm("fcc_affine" + std::to_string(mode),
                                           kExamples + "/in.elastic3d_affine", vars);
    ASSERT_EQ(run.status, 0) << bplbm_test::tail(run.text);
    const auto out = bplbm_test::numbers_after(run.text, "elastic3d_affine");
    ASSERT_EQ(out.size(), 6u) << bplbm_test::tail(run.text);
    if (mode == 1) modulus[1] = out[5] / out[1];  // sxz / g
    if (mode == 2) modulus[0] = out[4] / out[1];  // szz / g
  }
  // the S slabs (0.06 L to 0.31 L) are one lattice plane each; the sixth is empty, so only five
  // are used by the fit (an empty slab has no height)
  const auto p_run = bplbm_test::run_bplbm("fcc_wave_p", kExamples + "/in.elastic3d_wave",
                                           bplbm_test::Vars(sizes.begin(), sizes.end()));
  bplbm_test::Vars s_vars = sizes;
  s_vars.insert(
      s_vars.end(),
      {{"axis", "1"}, {"wx", "0.3"}, {"wy", "0.7"}, {"z_first", "0.06"}, {"slab_frac", "0.042"}});
  const auto s_run = bplbm_test::run_bplbm("fcc_wave_s", kExamples + "/in.elastic3d_wave", s_vars);
  ASSERT_EQ(p_run.status, 0) << bplbm_test::tail(p_run.text);
  ASSERT_EQ(s_run.status, 0) << bplbm_test::tail(s_run.text);
  const Wave p = analyse_wave(p_run), s = analyse_wave(s_run);
  ASSERT_TRUE(std::isfinite(p.speed) && std::isfinite(s.speed));
  const double vp_static = std::sqrt(modulus[0] / p.density);
  const double vs_static = std::sqrt(modulus[1] / s.density);
  const auto extra = bplbm::JsonLine()
                         .add("source", "static C11, C44 of the same FCC cube (affine boundary)")
                         .add("grains", 4631);
  EXPECT_TRUE(bplbm::report_relative("bpm3d_fcc_front_speed_p", "vp", p.speed, vp_static, 0.01,
                                     clock.seconds(), extra));
  EXPECT_TRUE(bplbm::report_relative("bpm3d_fcc_front_speed_s", "vs", s.speed, vs_static, 0.01,
                                     clock.seconds(), extra));
}
