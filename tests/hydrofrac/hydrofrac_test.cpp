// The quick case of examples/hydraulic_fracture: in.prepare (about 600 grains) once, then
// in.hydrofrac under anisotropic in-situ stress (both ways) and with a closed outer boundary.
// Checks the stress the confined sample carries, breakdown (the borehole pressure rises, peaks and
// drops; below half the peak fewer than 1% of the bonds break; the LB density deviation stays
// below 5%), the crack orientation along the larger compression, and the fluid mass balance. The
// crack orientation is the major axis of the second-moment tensor of the broken-bond contact points
// about the borehole centre (compute bpm/cracks in in.hydrofrac).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include "bplbm_run.hpp"
#include "breaks_table.hpp"
#include "validation_result.hpp"

namespace {

using namespace bplbm_test;

const std::string kExample = HYDROFRAC_EXAMPLE;
// Settings of the quick case (slower injection and shorter than the default, no VTK output).
const bplbm_test::Vars kQuick = {
    {"q", "1.0e-3"}, {"t_confine", "0.04"}, {"t_inject", "0.04"}, {"out_every", "100000"}};

// The quick settings with `extra` (a name given again replaces the quick value: bplbm keeps the
// first -var of a name).
bplbm_test::Vars quick_with(const bplbm_test::Vars& extra) {
  bplbm_test::Vars vars;
  for (const auto& quick : kQuick) {
    bool replaced = false;
    for (const auto& e : extra) replaced = replaced || e.first == quick.first;
    if (!replaced) vars.push_back(quick);
  }
  vars.insert(vars.end(), extra.begin(), extra.end());
  return vars;
}

struct Orientation {
  int cracks = 0;
  double angle_deg = 0.0;   // of the major axis, in (-90, 90]
  double anisotropy = 0.0;  // 1 - minor / major eigenvalue
};

// compute bpm/cracks of in.hydrofrac about the borehole centre, from its closing line
// "hydrofrac_cracks broken N length L angle A anisotropy B peak P t_peak T broken_at_peak M".
Orientation crack_orientation(const std::string& text) {
  const std::vector<double> v = numbers_after(text, "hydrofrac_cracks");
  Orientation o;
  if (v.size() != 7u) return o;
  o.cracks = int(v[0]);
  o.angle_deg = v[2];
  o.anisotropy = v[3];
  return o;
}

// The last file of a .pvd series (its path), "" if none.
std::string last_file_of_series(const std::string& pvd) {
  const std::string text = read_text(pvd);
  const std::size_t at = text.rfind("file=\"");
  if (at == std::string::npos) return "";
  const std::size_t begin = at + 6, end = text.find('"', begin);
  return pvd.substr(0, pvd.rfind('/') + 1) + text.substr(begin, end - begin);
}

// Fabric anisotropy 2 |F1 - F2| / (F1 + F2) of the bond directions n (F = mean n (x) n) of the
// last file of a fix bpm/bond intact-bond series (line k joins points 2k and 2k + 1, read with
// VTK's reader); -1 if there are none.
double fabric_anisotropy(const std::string& pvd) {
  const std::string vtp = last_file_of_series(pvd);
  vtkNew<vtkXMLPolyDataReader> reader;
  if (vtp.empty() || !reader->CanReadFile(vtp.c_str())) return -1.0;
  reader->SetFileName(vtp.c_str());
  reader->Update();
  vtkPoints* points = reader->GetOutput()->GetPoints();
  if (!points) return -1.0;
  double fxx = 0, fyy = 0, fxy = 0;
  const vtkIdType n = points->GetNumberOfPoints() / 2;
  for (vtkIdType k = 0; k < n; ++k) {
    double a[3], b[3];
    points->GetPoint(2 * k, a);
    points->GetPoint(2 * k + 1, b);
    const double dx = b[0] - a[0], dy = b[1] - a[1], l2 = dx * dx + dy * dy;
    fxx += dx * dx / l2;
    fyy += dy * dy / l2;
    fxy += dx * dy / l2;
  }
  if (n == 0) return -1.0;
  return 2 * std::hypot(0.5 * (fxx - fyy), fxy) / (fxx + fyy);
}

// Smallest angle between two axes (degrees, in [0, 90]).
double axis_difference(double a_deg, double b_deg) {
  const double d = std::fmod(std::fabs(a_deg - b_deg), 180.0);
  return std::min(d, 180.0 - d);
}

class Hydrofrac : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    setenv("OMP_NUM_THREADS", "1", 1);  // one lattice thread per run: the CI has 2 cores
    const bplbm::Stopwatch clock;
    prepared_ = run_bplbm("prepare", kExample + "/in.prepare", {{"n_grains", "600"}});
    prepare_s_ = clock.seconds();
    sample_ = prepared_.dir + "/sample.restart";
    solid_sample_ = prepared_.dir + "/sample_solid.restart";
  }

  // in.hydrofrac of the quick case with `extra` settings, in its own directory.
  static bplbm_test::Run fracture(const std::string& name, bplbm_test::Vars extra) {
    extra.push_back({"sample", sample_});
    return run_bplbm(name, kExample + "/in.hydrofrac", quick_with(extra));
  }

  // The anisotropic case sigma_xx = 2 sigma_yy (-400 / -200) on `ranks` ranks, run once per rank
  // count.
  static const bplbm_test::Run& aniso_x(int ranks) {
    static bplbm_test::Run runs[3];
    static bool done[3] = {false, false, false};
    if (!done[ranks]) {
      const bplbm_test::Vars vars =
          quick_with({{"sample", sample_}, {"sigma_xx", "-400"}, {"sigma_yy", "-200"}});
      runs[ranks] =
          run_bplbm("aniso_x_np" + std::to_string(ranks), kExample + "/in.hydrofrac", vars, ranks);
      done[ranks] = true;
    }
    return runs[ranks];
  }

  static bplbm_test::Run prepared_;
  static std::string sample_, solid_sample_;  // with and without the borehole
  static double prepare_s_;
};

bplbm_test::Run Hydrofrac::prepared_;
std::string Hydrofrac::sample_;
std::string Hydrofrac::solid_sample_;
double Hydrofrac::prepare_s_ = 0.0;

TEST_F(Hydrofrac, SamplePackingIsDenseAndUnloaded) {
  ASSERT_EQ(prepared_.status, 0) << tail(prepared_.text);
  // sample_packing area_fraction A contact_number Z grains N bonds B locked_in_ratio L
  const std::vector<double> v = numbers_after(prepared_.text, "sample_packing");
  ASSERT_EQ(v.size(), 5u) << tail(prepared_.text);
  // Compacted without friction: a jammed random 2D packing of polydisperse discs, area fraction
  // 0.84 (O'Hern et al. 2003) and mean contact number 4 (isostatic without friction; the bonds
  // also join pairs within the bonding tolerance); locked-in stress < 5%.
  EXPECT_TRUE(
      bplbm::report_absolute("sample_packing", "area_fraction", v[0], 0.84, 0.02, prepare_s_));
  EXPECT_TRUE(
      bplbm::report_absolute("sample_packing", "contact_number", v[1], 4.0, 0.5, prepare_s_));
  // Isotropy: a random isotropic fabric of N bonds has an anisotropy of about sqrt(2 / N) (0.05
  // for the ~900 bonds of the quick sample).
  EXPECT_TRUE(bplbm::report_absolute("sample_packing", "fabric_anisotropy",
                                     fabric_anisotropy(prepared_.dir + "/sample_bonds.pvd"), 0.0,
                                     0.1, prepare_s_));
  EXPECT_TRUE(
      bplbm::report_absolute("sample_packing", "locked_in_ratio", v[4], 0.0, 0.05, prepare_s_));
}

// Stress boundary: the bonded sample before the borehole is carved, confined (in.hydrofrac -var
// t_inject 0) with principal axes along x and y and rotated; the Love-Weber mean stress (compute
// stress/atom) of the grains between 2 d_large and 0.7 R is the applied stress within 5% of the
// largest applied component, per component.
TEST_F(Hydrofrac, StressBoundaryHoldsTheInterior) {
  ASSERT_EQ(prepared_.status, 0) << tail(prepared_.text);
  struct Load {
    const char* name;
    const char *xx, *yy, *xy;
  };
  for (const Load& load :
       {Load{"aligned", "-400", "-200", "0"}, Load{"rotated", "-300", "-300", "-100"}}) {
    const bplbm::Stopwatch clock;
    const bplbm_test::Vars vars = quick_with({{"sample", solid_sample_},
                                              {"t_inject", "0"},
                                              {"sigma_xx", load.xx},
                                              {"sigma_yy", load.yy},
                                              {"sigma_xy", load.xy}});
    const auto run = run_bplbm(std::string("solid_") + load.name, kExample + "/in.hydrofrac", vars);
    ASSERT_EQ(run.status, 0) << tail(run.text);
    // applied xx yy xy measured xx yy xy
    const std::vector<double> v = numbers_after(run.text, "hydrofrac_confined applied");
    ASSERT_GE(v.size(), 6u) << tail(run.text);
    // relative to the component, or to the largest component for one applied as zero
    const double scale = std::max({std::fabs(v[0]), std::fabs(v[1]), std::fabs(v[2])});
    const char* component[3] = {"xx", "yy", "xy"};
    for (int c = 0; c < 3; ++c) {
      const double reference = v[c] != 0.0 ? std::fabs(v[c]) : scale;
      EXPECT_TRUE(bplbm::report_error(
          "hydrofrac_stress_boundary", std::string("interior_mean_stress_") + component[c],
          v[3 + c], v[c], "rel_error", std::fabs(v[3 + c] - v[c]) / reference, 0.05,
          clock.seconds(),
          bplbm::JsonLine()
              .add("load", load.name)
              .add("error_over", v[c] != 0.0 ? "the component" : "the largest applied component")
              .add("region", "2 d_large < r < 0.7 R of the sample without borehole")));
    }
  }
}

// Strength: the Brazilian tensile strength of the sample before the borehole is carved
// (in.hydrofrac -var brazilian 1: the same bonds) next to the breakdown pressure without
// confinement, reported (the elastic borehole limits: P_b = T for a non-penetrating fluid, Hubbert
// & Willis 1957).
TEST_F(Hydrofrac, StrengthBrazilianAndUnconfinedBreakdown) {
  ASSERT_EQ(prepared_.status, 0) << tail(prepared_.text);
  const bplbm::Stopwatch clock;
  const auto disc = run_bplbm("brazilian", kExample + "/in.hydrofrac",
                              quick_with({{"sample", solid_sample_}, {"brazilian", "1"}}));
  ASSERT_EQ(disc.status, 0) << tail(disc.text);
  // peak_load F diameter D tensile_strength T broken N broken_at_peak M angle A anisotropy B
  const std::vector<double> b = numbers_after(disc.text, "hydrofrac_brazilian peak_load");
  ASSERT_EQ(b.size(), 7u) << tail(disc.text);
  const double tensile_strength = b[2];
  EXPECT_GT(b[3], 20) << "the disc did not fail";
  EXPECT_GT(b[3], b[4]) << "the peak load is not before the failure";
  const auto unconfined = fracture("unconfined", {{"sigma_xx", "0"}, {"sigma_yy", "0"}});
  ASSERT_EQ(unconfined.status, 0) << tail(unconfined.text);
  const auto rows = read_table(unconfined.dir + "/breaks.txt");
  ASSERT_GT(rows.size(), 10u);
  const std::size_t peak = peak_row(rows);
  EXPECT_LT(peak + 1, rows.size()) << "no breakdown peak before the end of the injection";
  const double breakdown = rows[peak][kPressure];
  const double w = clock.seconds();
  const auto reported = [&](const char* quantity, double value) {
    bplbm::JsonLine()
        .add("case", "hydrofrac_strength")
        .add("quantity", quantity)
        .add("value", value)
        .add("wall_s", w)
        .add("source", "quick sample, reported")
        .emit();
  };
  reported("brazilian_tensile_strength", tensile_strength);
  reported("unconfined_breakdown_pressure", breakdown);
  reported("breakdown_over_tensile_strength", breakdown / tensile_strength);
  bplbm::JsonLine()
      .add("case", "hydrofrac_strength")
      .add("quantity", "brazilian_crack_angle_deg")
      .add("value", b[5])
      .add("anisotropy", b[6])
      .add("broken", b[3])
      .add("wall_s", w)
      .add("source", "the split of the disc, along the loading axis y (90 degrees)")
      .emit();
}

// sigma_xx = 2 sigma_yy (compression): breakdown, and the crack runs along x.
TEST_F(Hydrofrac, BreakdownAndOrientationAlongX) {
  ASSERT_EQ(prepared_.status, 0) << tail(prepared_.text);
  const bplbm::Stopwatch clock;
  const auto& run = aniso_x(1);
  ASSERT_EQ(run.status, 0) << tail(run.text);
  // Stress boundary: Love-Weber mean stress (compute stress/atom) of the whole confined sample over
  // the boundary polygon (asserted, 5%), and over an annulus between borehole and 0.7 R (reported:
  // in a hollow disc of finite size the annulus carries more than the far field, see
  // StressBoundaryHoldsTheInterior for the judged interior check).
  const std::vector<double> whole = numbers_after(run.text, "hydrofrac_confined_whole measured");
  const std::vector<double> annulus = numbers_after(run.text, "hydrofrac_confined applied");
  ASSERT_EQ(whole.size(), 3u) << tail(run.text);
  ASSERT_GE(annulus.size(), 6u) << tail(run.text);
  const char* axis[2] = {"xx", "yy"};
  for (int c = 0; c < 2; ++c) {
    EXPECT_TRUE(bplbm::report_relative("hydrofrac_stress_boundary",
                                       std::string("sample_mean_stress_") + axis[c], whole[c],
                                       annulus[c], 0.05, clock.seconds()));
    // Reported, not judged: the elastic hollow disc with a / R = 0.3 carries -226 / -103 in this
    // annulus under -200 / -100 (the mean of the whole body is sigma / (1 - a^2 / R^2)), more
    // where the cut grains of the borehole wall carry less.
    bplbm::JsonLine()
        .add("case", "hydrofrac_stress_boundary")
        .add("quantity", std::string("annulus_mean_stress_") + axis[c])
        .add("value", annulus[3 + c])
        .add("reference", annulus[c])
        .add("rel_error", std::fabs(annulus[3 + c] - annulus[c]) / std::fabs(annulus[c]))
        .add("wall_s", clock.seconds())
        .add("source", "annulus from the borehole to 0.7 R of the hollow disc, reported")
        .emit();
  }
  const auto rows = read_table(run.dir + "/breaks.txt");
  ASSERT_GT(rows.size(), 10u);
  const std::size_t peak = peak_row(rows);
  const double p_peak = rows[peak][kPressure];
  const double bonds0 = rows[0][kIntact] + rows[0][kTensile] + rows[0][kShear];
  double broken_below_half = 0, p_after_min = p_peak, deviation_max = 0;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (k < peak && rows[k][kPressure] < 0.5 * p_peak)
      broken_below_half = rows[k][kTensile] + rows[k][kShear];
    if (k > peak) p_after_min = std::min(p_after_min, rows[k][kPressure]);
    deviation_max = std::max(deviation_max, std::fabs(rows[k][kDeviation]));
  }
  const double broken_at_peak = rows[peak][kTensile] + rows[peak][kShear];
  const double broken_end = rows.back()[kTensile] + rows.back()[kShear];
  const double w = clock.seconds();
  bplbm::JsonLine info;
  info.add("t_peak", rows[peak][kTime])
      .add("broken_at_peak", broken_at_peak)
      .add("broken_end", broken_end)
      .add("bonds", bonds0);
  // peak strictly inside the run, and the pressure falls by at least 10% after it
  EXPECT_GT(peak, 0u);
  EXPECT_LT(peak + 1, rows.size());
  EXPECT_TRUE(bplbm::report_absolute("hydrofrac_breakdown", "pressure_drop_after_peak",
                                     p_after_min / p_peak, 0.0, 0.9, w, info));
  EXPECT_GT(broken_end, broken_at_peak);
  EXPECT_TRUE(bplbm::report_absolute("hydrofrac_breakdown", "broken_fraction_below_half_peak",
                                     broken_below_half / bonds0, 0.0, 0.01, w, info));
  EXPECT_TRUE(bplbm::report_absolute("hydrofrac_breakdown", "density_deviation_max", deviation_max,
                                     0.0, 0.05, w, bplbm::JsonLine().add("p_peak", p_peak)));
  const Orientation o = crack_orientation(run.text);
  ASSERT_GT(o.cracks, 5);
  EXPECT_TRUE(bplbm::report_absolute(
      "hydrofrac_orientation_x", "crack_angle_deg", o.angle_deg, 0.0, 20.0, w,
      bplbm::JsonLine().add("cracks", o.cracks).add("anisotropy", o.anisotropy)));
  EXPECT_LE(axis_difference(o.angle_deg, 0.0), 20.0);
}

// The stresses swapped: the crack runs along y.
TEST_F(Hydrofrac, OrientationAlongYWithStressesSwapped) {
  ASSERT_EQ(prepared_.status, 0) << tail(prepared_.text);
  const bplbm::Stopwatch clock;
  const auto run = fracture("aniso_y", {{"sigma_xx", "-200"}, {"sigma_yy", "-400"}});
  ASSERT_EQ(run.status, 0) << tail(run.text);
  const Orientation o = crack_orientation(run.text);
  ASSERT_GT(o.cracks, 5);
  const double off = axis_difference(o.angle_deg, 90.0);
  EXPECT_TRUE(bplbm::report_absolute("hydrofrac_orientation_y", "crack_angle_from_y_deg", off, 0.0,
                                     20.0, clock.seconds(),
                                     bplbm::JsonLine()
                                         .add("angle_deg", o.angle_deg)
                                         .add("cracks", o.cracks)
                                         .add("anisotropy", o.anisotropy)));
}

// Robustness: two more packings (seeds of in.prepare), each fractured under sigma_xx = 2 sigma_yy
// and with the stresses swapped: the crack axis within 20 degrees of the larger compression on
// every one.
TEST_F(Hydrofrac, OrientationOnOtherPackings) {
  struct Seeds {
    const char *packing, *sizes;
  };
  for (const Seeds& seeds : {Seeds{"49979687", "67867967"}, Seeds{"86028121", "104395301"}}) {
    const bplbm::Stopwatch clock;
    const std::string name = std::string("seed_") + seeds.packing;
    const auto prepared =
        run_bplbm(name, kExample + "/in.prepare",
                  {{"n_grains", "600"}, {"seed", seeds.packing}, {"seed_types", seeds.sizes}});
    ASSERT_EQ(prepared.status, 0) << tail(prepared.text);
    for (const bool along_x : {true, false}) {
      const auto run = run_bplbm(name + (along_x ? "_x" : "_y"), kExample + "/in.hydrofrac",
                                 quick_with({{"sample", prepared.dir + "/sample.restart"},
                                             {"sigma_xx", along_x ? "-400" : "-200"},
                                             {"sigma_yy", along_x ? "-200" : "-400"}}));
      ASSERT_EQ(run.status, 0) << tail(run.text);
      const Orientation o = crack_orientation(run.text);
      ASSERT_GT(o.cracks, 5);
      EXPECT_TRUE(bplbm::report_absolute(
          along_x ? "hydrofrac_orientation_x" : "hydrofrac_orientation_y",
          along_x ? "crack_angle_deg" : "crack_angle_from_y_deg",
          axis_difference(o.angle_deg, along_x ? 0.0 : 90.0), 0.0, 20.0, clock.seconds(),
          bplbm::JsonLine()
              .add("seed", seeds.packing)
              .add("angle_deg", o.angle_deg)
              .add("cracks", o.cracks)
              .add("anisotropy", o.anisotropy)));
    }
  }
}

// Bounds on how far a run may be from a reference run of the same case.
struct Agreement {
  double pressure;   // relative, breakdown pressure
  double bonds;      // relative, broken bonds at the end
  double angle_deg;  // crack axis
};

// Reports `run` against `reference` under `key`: breakdown pressure, broken bonds, crack axis.
void expect_agreement(const std::string& key, const bplbm_test::Run& run,
                      const bplbm_test::Run& reference, const Agreement& bound, double wall_s,
                      const bplbm::JsonLine& detail) {
  ASSERT_EQ(run.status, 0) << tail(run.text);
  ASSERT_EQ(reference.status, 0) << tail(reference.text);
  const auto rows = read_table(run.dir + "/breaks.txt");
  const auto rows_ref = read_table(reference.dir + "/breaks.txt");
  ASSERT_GT(rows.size(), 10u);
  ASSERT_GT(rows_ref.size(), 10u);
  EXPECT_TRUE(bplbm::report_relative(key, "breakdown_pressure", rows[peak_row(rows)][kPressure],
                                     rows_ref[peak_row(rows_ref)][kPressure], bound.pressure,
                                     wall_s, detail));
  const double broken = rows.back()[kTensile] + rows.back()[kShear];
  const double broken_ref = rows_ref.back()[kTensile] + rows_ref.back()[kShear];
  ASSERT_GT(broken_ref, 0.0);
  EXPECT_TRUE(
      bplbm::report_relative(key, "broken_bonds", broken, broken_ref, bound.bonds, wall_s, detail));
  const Orientation o = crack_orientation(run.text), o_ref = crack_orientation(reference.text);
  ASSERT_GT(o_ref.cracks, 5);
  EXPECT_TRUE(bplbm::report_absolute(key, "crack_angle_difference_deg",
                                     axis_difference(o.angle_deg, o_ref.angle_deg), 0.0,
                                     bound.angle_deg, wall_s, detail));
}

// The same case on 2 ranks: breakdown pressure within 2%, broken bonds within 5%, crack axis
// within 10 degrees of the 1-rank run (the grains and the fluid agree to round-off, which the
// fracture may amplify).
TEST_F(Hydrofrac, TwoRanksAgreeWithOne) {
  ASSERT_EQ(prepared_.status, 0) << tail(prepared_.text);
  const bplbm::Stopwatch clock;
  const auto& one = aniso_x(1);
  const auto& two = aniso_x(2);
  expect_agreement("hydrofrac_mpi_consistent", two, one, {0.02, 0.05, 10.0}, clock.seconds(),
                   bplbm::JsonLine().add("ranks", 2).add("compared_with", "the 1-rank run"));
}

// in.hydrofrac maps a grain again once it has moved 0.05 cells (fix lb/imb remap_tolerance; in
// between only the velocities in its packs are refreshed): against mapping every grain at every
// step, the breakdown pressure moves by 9.4e-4 of itself (bound 2e-3), the broken bonds and the
// crack axis stay (5%, 1 degree).
TEST_F(Hydrofrac, RemapToleranceBoundsTheChange) {
  ASSERT_EQ(prepared_.status, 0) << tail(prepared_.text);
  const bplbm::Stopwatch clock;
  const auto& lagging = aniso_x(1);
  const auto every = fracture("remap_every", {{"remap_tolerance", "0"}});
  expect_agreement("hydrofrac_remap_tolerance", lagging, every, {2e-3, 0.05, 1.0}, clock.seconds(),
                   bplbm::JsonLine()
                       .add("remap_tolerance", 0.05)
                       .add("compared_with", "the same run mapped every step"));
}

// Drained outer boundary (the anisotropic case): the fluid mass changes by rho times the
// injected volume less the volume that left through the box faces (fix lb/imb's outflow,
// counted from the populations that cross the faces).
TEST_F(Hydrofrac, FluidMassBalanceWithDrainedBoundary) {
  ASSERT_EQ(prepared_.status, 0) << tail(prepared_.text);
  const bplbm::Stopwatch clock;
  const auto& run = aniso_x(1);
  ASSERT_EQ(run.status, 0) << tail(run.text);
  const auto rows = read_table(run.dir + "/breaks.txt");
  ASSERT_GT(rows.size(), 2u);
  ASSERT_GT(rows.front().size(), std::size_t(kOutflow));
  const double rho_f = 1000.0;  // in.hydrofrac's default
  const double injected = rows.back()[kInjected] - rows.front()[kInjected];
  const double drained = rows.back()[kOutflow] - rows.front()[kOutflow];
  const double gained = rows.back()[kFluidMass] - rows.front()[kFluidMass];
  ASSERT_GT(drained, 0.1 * injected);  // a drained run: a fair part leaves through the faces
  EXPECT_TRUE(bplbm::report_relative("hydrofrac_mass_balance", "fluid_mass_gained_drained", gained,
                                     rho_f * (injected - drained), 0.01, clock.seconds(),
                                     bplbm::JsonLine()
                                         .add("injected_mass", rho_f * injected)
                                         .add("drained_mass", rho_f * drained)));
}

// Closed outer boundary: the fluid mass grows by rho times the injected volume.
TEST_F(Hydrofrac, FluidMassBalanceWithClosedBoundary) {
  ASSERT_EQ(prepared_.status, 0) << tail(prepared_.text);
  const bplbm::Stopwatch clock;
  const auto run = fracture("closed", {{"drained", "0"}, {"t_inject", "0.02"}});
  ASSERT_EQ(run.status, 0) << tail(run.text);
  const auto rows = read_table(run.dir + "/breaks.txt");
  ASSERT_GT(rows.size(), 2u);
  const double rho_f = 1000.0;  // in.hydrofrac's default
  const double injected = rho_f * (rows.back()[kInjected] - rows.front()[kInjected]);
  const double gained = rows.back()[kFluidMass] - rows.front()[kFluidMass];
  ASSERT_GT(injected, 0.0);
  EXPECT_TRUE(bplbm::report_relative("hydrofrac_mass_balance", "fluid_mass_gained", gained,
                                     injected, 0.01, clock.seconds()));
}

}  // namespace
