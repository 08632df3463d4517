// bpm3d_elastic_consistency: Young's modulus and Poisson ratio of a bonded random sphere packing
// (examples/bpm/in.elastic3d_prepare) from two independent measurements of one material:
//  1. unconfined uniaxial compression (in.elastic3d_compress) of a cube cut from the periodic
//     packing: E = axial stress / axial strain, nu = -lateral strain / axial strain in the core
//     (the central half of the cube): strains from the affine fit to its grain positions (a
//     strain gauge), stress its Love-Weber mean stress; run at two strain rates to show it is
//     quasi-static. The platen force over the cross-section gives a lower E: the grains at the
//     cut faces lost their bonds across the cut, an end effect the core measurement avoids;
//  2. the speeds Vp, Vs of plane P and S standing waves (in.elastic3d_modes) in the periodic
//     column the cube was cut from (in.elastic3d_prepare: one packing, no free faces, no source),
//     with E and nu of isotropic elasticity (elastic_analysis.hpp) and the column's density. A
//     plane wave strains the material uniaxially, so Vp^2 = M / rho with the constrained modulus
//     M = lambda + 2 G, and Vs^2 = G / rho. Speeds from the zero crossings of the waves of
//     wavelengths H and H/2 (H = 2 L, the column's height), extrapolated to the long-wave limit
//     (el::long_wave_speed: the packing disperses like a lattice).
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
constexpr double kStrainRate = 0.4;  // [1/s]; the check runs at half this rate too

struct Compression {
  double young = NAN, poisson = NAN;  // from the core's Love-Weber stress and strains
  double young_platen = NAN;          // from the platen force over the cross-section instead
  double core_fraction = NAN;         // volume fraction of the core's spheres in it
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
  if (info.size() != 5) return c;
  const double side = info[0], core_volume = std::pow(2 * info[1], 3);
  c.core_fraction = info[4] / core_volume;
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

struct Modes {
  double vs = NAN, vp = NAN;  // phase speeds: S (mean of the x and y polarisations), P
  double density = NAN;       // mass over the box volume
};

// The phase speeds of the three standing waves of an in.elastic3d_modes run: c = H / (n T), T the
// period from the zero crossings of each wave's amplitude.
Modes analyse_modes(const bplbm_test::Run& run) {
  Modes m;
  const auto info = bplbm_test::numbers_after(run.text, "elastic3d_modes");
  if (info.size() != 4) return m;
  std::vector<double> t, q[3];
  for (const auto& r : bplbm_test::read_table(run.dir + "/modes.txt")) {
    if (r.size() != 4) continue;
    t.push_back(r[0]);
    for (int i = 0; i < 3; ++i) q[i].push_back(r[1 + i]);
  }
  double c[3];
  for (int i = 0; i < 3; ++i) c[i] = info[0] / (info[1] * el::oscillation_period(t, q[i]));
  m.vs = 0.5 * (c[0] + c[1]);
  m.vp = c[2];
  m.density = info[3];
  return m;
}

// The waves of wavelengths H (n = 1) and H / 2 (n = 2) of a periodic sample, with the sin shape
// (phases 1) or the sin and the cos shapes (phases 2: together they weigh the box's planes
// alike), averaged per n.
struct ModeSpeeds {
  Modes n1, n2;
  double vs = NAN, vp = NAN;  // long-wave limit (el::long_wave_speed)
};

ModeSpeeds run_modes(const std::string& name, const std::string& restart, int phases) {
  ModeSpeeds out;
  for (int n = 1; n <= 2; ++n) {
    Modes mean{0, 0, 0};
    for (int phase = 0; phase < phases; ++phase) {
      const auto run = bplbm_test::run_bplbm(
          name + "_n" + std::to_string(n) + "_phase" + std::to_string(phase),
          kExamples + "/in.elastic3d_modes",
          {{"restart_file", restart}, {"n", std::to_string(n)}, {"phase", std::to_string(phase)}});
      EXPECT_EQ(run.status, 0) << bplbm_test::tail(run.text);
      const Modes m = analyse_modes(run);
      EXPECT_TRUE(std::isfinite(m.vs) && std::isfinite(m.vp)) << "see " << run.dir;
      mean.vs += m.vs / phases;
      mean.vp += m.vp / phases;
      mean.density = m.density;
    }
    (n == 1 ? out.n1 : out.n2) = mean;
  }
  out.vs = el::long_wave_speed(out.n1.vs, out.n2.vs);
  out.vp = el::long_wave_speed(out.n1.vp, out.n2.vp);
  return out;
}

double relative(double value, double reference) {
  return std::fabs(value - reference) / std::fabs(reference);
}

}  // namespace

// The periodic column has 2 n_side^3 = 5488 spheres (14 per side), the cube half of them;
// BPLBM_ELASTIC3D_N_SIDE=20 runs the same check on 16000 (several minutes instead of about 40 s).
TEST(BpmElastic3d, CompressionAgreesWithWaveSpeeds) {
  bplbm::Stopwatch clock;
  const char* n_side = std::getenv("BPLBM_ELASTIC3D_N_SIDE");
  const auto sample = bplbm_test::run_bplbm("prepare", kExamples + "/in.elastic3d_prepare",
                                            {{"n_side", n_side ? n_side : "14"}});
  ASSERT_EQ(sample.status, 0) << bplbm_test::tail(sample.text);
  const auto packing = bplbm_test::numbers_after(sample.text, "elastic3d_sample");
  ASSERT_EQ(packing.size(), 6u) << bplbm_test::tail(sample.text);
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

  const ModeSpeeds modes = run_modes("modes", sample.dir + "/elastic3d_periodic.restart", 2);
  const double vp = modes.vp, vs = modes.vs, density = modes.n1.density;
  const el::Isotropic wave = el::from_wave_speeds(density, vp, vs);

  // The core's spheres (a few hundred) may fill more or less of it than the column's fill the
  // column, by the chance of their sizes; if their cells fill the same fraction as the column's,
  // the Love-Weber sum over them spans a volume in that proportion: E normalised so, reported.
  const double fraction = packing[5] / (packing[0] * packing[0] * packing[1]);
  const double error_e = relative(wave.young, quasi_static.young);
  const double error_nu = relative(wave.poisson, quasi_static.poisson);
  EXPECT_TRUE(bplbm::report_error(
      "bpm3d_elastic_consistency", "E_and_nu", wave.young, quasi_static.young, "rel_error",
      std::max(error_e, error_nu), kTolerance, clock.seconds(),
      bplbm::JsonLine()
          .add("source", "uniaxial compression vs P and S standing waves, isotropic elasticity")
          .add("E_compression", quasi_static.young)
          .add("nu_compression", quasi_static.poisson)
          .add("E_compression_platen", quasi_static.young_platen)
          .add("E_compression_solid_normalised",
               quasi_static.young * fraction / quasi_static.core_fraction)
          .add("core_volume_fraction", quasi_static.core_fraction)
          .add("E_compression_rate_x2", rates[0].young)
          .add("nu_compression_rate_x2", rates[0].poisson)
          .add("axial_strain", quasi_static.axial_strain)
          .add("E_waves", wave.young)
          .add("nu_waves", wave.poisson)
          .add("rel_error_E", error_e)
          .add("rel_error_nu", error_nu)
          .add("vp", vp)
          .add("vs", vs)
          .add("vp_wavelength_H", modes.n1.vp)
          .add("vs_wavelength_H", modes.n1.vs)
          .add("vp_wavelength_H/2", modes.n2.vp)
          .add("vs_wavelength_H/2", modes.n2.vs)
          .add("density", density)
          .add("grains_column", static_cast<int>(packing[2]))
          .add("contact_number", packing[4])
          .add("volume_fraction", fraction)));
}

// The wave-speed measurement on a bonded FCC lattice (in.elastic3d_fcc): a Bravais lattice has no
// non-affine relaxation, so its static moduli under an affine boundary (in.elastic3d_affine on
// the cube of 4631 spheres: C11 from uniaxial strain, C44 from simple shear, the core's
// Love-Weber stress over the core's density, so that its sphere count cancels) are exact, and the
// long-wave speeds of the standing waves along [001] in the periodic lattice of 4000 spheres
// (-var periodic 1, the same lattice and bonds) must be sqrt(C11/rho) and sqrt(C44/rho).
TEST(BpmElastic3d, StandingWaveSpeedsOfAnFccLatticeMatchItsStaticModuli) {
  bplbm::Stopwatch clock;
  const auto cube = bplbm_test::run_bplbm("fcc", kExamples + "/in.elastic3d_fcc");
  ASSERT_EQ(cube.status, 0) << bplbm_test::tail(cube.text);
  const auto lattice =
      bplbm_test::run_bplbm("fcc_periodic", kExamples + "/in.elastic3d_fcc", {{"periodic", "1"}});
  ASSERT_EQ(lattice.status, 0) << bplbm_test::tail(lattice.text);
  const bplbm_test::Vars sizes = {{"restart_file", cube.dir + "/elastic3d_sample.restart"},
                                  {"d_small", "1.0e-3"},
                                  {"d_large", "1.0e-3"}};
  double speed2[2] = {NAN, NAN};  // C11 / rho, C44 / rho
  for (int mode = 1; mode <= 2; ++mode) {
    bplbm_test::Vars vars = sizes;  // the lattice is at rest long before 2500 steps
    vars.insert(vars.end(),
                {{"mode", std::to_string(mode)}, {"n_ramp", "1000"}, {"n_hold", "1500"}});
    const auto run = bplbm_test::run_bplbm("fcc_affine" + std::to_string(mode),
                                           kExamples + "/in.elastic3d_affine", vars);
    ASSERT_EQ(run.status, 0) << bplbm_test::tail(run.text);
    const auto out = bplbm_test::numbers_after(run.text, "elastic3d_affine");
    ASSERT_EQ(out.size(), 7u) << bplbm_test::tail(run.text);
    if (mode == 1) speed2[1] = out[5] / out[1] / out[6];  // sxz / g / rho
    if (mode == 2) speed2[0] = out[4] / out[1] / out[6];  // szz / g / rho
  }
  // in the lattice the sin and the cos waves are alike: one phase is enough
  const ModeSpeeds modes = run_modes("fcc_modes", lattice.dir + "/elastic3d_sample.restart", 1);
  const auto extra = [&](double n1, double n2) {
    return bplbm::JsonLine()
        .add("source", "static C11, C44 of the same FCC lattice (affine boundary)")
        .add("speed_wavelength_H", n1)
        .add("speed_wavelength_H/2", n2)
        .add("grains", 4000);
  };
  EXPECT_TRUE(bplbm::report_relative("bpm3d_fcc_mode_speed_p", "vp", modes.vp, std::sqrt(speed2[0]),
                                     0.01, clock.seconds(), extra(modes.n1.vp, modes.n2.vp)));
  EXPECT_TRUE(bplbm::report_relative("bpm3d_fcc_mode_speed_s", "vs", modes.vs, std::sqrt(speed2[1]),
                                     0.01, clock.seconds(), extra(modes.n1.vs, modes.n2.vs)));
}
