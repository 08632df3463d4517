// The quick case of examples/hydraulic_fracture: in.prepare (about 600 grains) once, then
// in.hydrofrac under anisotropic in-situ stress (both ways) and with a closed outer boundary.
// Checks the stress the confined sample carries, breakdown (the borehole pressure rises, peaks and
// drops; below half the peak fewer than 1% of the bonds break; the LB density deviation stays
// below 5%), the crack orientation along the larger compression, and the fluid mass balance. The
// crack orientation is the major axis of the second-moment tensor of the broken-bond contact points
// about the borehole centre (compute bpm/cracks in in.hydrofrac).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include "bplbm_run.hpp"
#include "validation_result.hpp"

namespace {

using bplbm_test::numbers_after;
using bplbm_test::read_table;
using bplbm_test::read_text;
using bplbm_test::run_bplbm;
using bplbm_test::tail;

const std::string kExample = HYDROFRAC_EXAMPLE;
// Settings of the quick case (slower injection and shorter than the default, no VTK output).
const bplbm_test::Vars kQuick = {
    {"q", "1.0e-3"}, {"t_confine", "0.04"}, {"t_inject", "0.04"}, {"out_every", "100000"}};

// Columns of breaks.txt.
enum Column {
  kTime,
  kPressure,
  kInjected,
  kIntact,
  kTensile,
  kShear,
  kFluidMass,
  kDeviation,
  kPeakPressure,
  kOutflow
};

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
  }

  // in.hydrofrac of the quick case with `extra` settings, in its own directory.
  static bplbm_test::Run fracture(const std::string& name, bplbm_test::Vars extra) {
    bplbm_test::Vars vars = kQuick;
    vars.push_back({"sample", sample_});
    vars.insert(vars.end(), extra.begin(), extra.end());
    return run_bplbm(name, kExample + "/in.hydrofrac", vars);
  }

  // The anisotropic case sigma_xx = 2 sigma_yy on `ranks` ranks, run once per rank count.
  static const bplbm_test::Run& aniso_x(int ranks) {
    static bplbm_test::Run runs[3];
    static bool done[3] = {false, false, false};
    if (!done[ranks]) {
      bplbm_test::Vars vars = kQuick;
      vars.push_back({"sample", sample_});
      vars.push_back({"sigma_xx", "-200"});
      vars.push_back({"sigma_yy", "-100"});
      runs[ranks] =
          run_bplbm("aniso_x_np" + std::to_string(ranks), kExample + "/in.hydrofrac", vars, ranks);
      done[ranks] = true;
    }
    return runs[ranks];
  }

  static bplbm_test::Run prepared_;
  static std::string sample_;
  static double prepare_s_;
};

// The peak of the borehole pressure in breaks.txt: its row.
std::size_t peak_row(const std::vector<std::vector<double>>& rows) {
  std::size_t peak = 0;
  for (std::size_t k = 0; k < rows.size(); ++k)
    if (rows[k][kPressure] > rows[peak][kPressure]) peak = k;
  return peak;
}

bplbm_test::Run Hydrofrac::prepared_;
std::string Hydrofrac::sample_;
double Hydrofrac::prepare_s_ = 0.0;

TEST_F(Hydrofrac, SamplePackingIsDenseAndUnloaded) {
  ASSERT_EQ(prepared_.status, 0) << tail(prepared_.text);
  // sample_packing area_fraction A contact_number Z grains N bonds B locked_in_ratio L
  const std::vector<double> v = numbers_after(prepared_.text, "sample_packing");
  ASSERT_EQ(v.size(), 5u) << tail(prepared_.text);
  // Dense random 2D packings of polydisperse discs: area fraction 0.80-0.84 (jammed), mean
  // contact number 3-4 (isostatic 3 with friction, 4 without); locked-in stress < 5%.
  EXPECT_TRUE(
      bplbm::report_absolute("sample_packing", "area_fraction", v[0], 0.82, 0.02, prepare_s_));
  EXPECT_TRUE(
      bplbm::report_absolute("sample_packing", "contact_number", v[1], 3.5, 0.5, prepare_s_));
  // Isotropy: a random isotropic fabric of N bonds has an anisotropy of about sqrt(2 / N) (0.05
  // for the ~900 bonds of the quick sample).
  EXPECT_TRUE(bplbm::report_absolute("sample_packing", "fabric_anisotropy",
                                     fabric_anisotropy(prepared_.dir + "/sample_bonds.pvd"), 0.0,
                                     0.1, prepare_s_));
  EXPECT_TRUE(
      bplbm::report_absolute("sample_packing", "locked_in_ratio", v[4], 0.0, 0.05, prepare_s_));
}

// sigma_xx = 2 sigma_yy (compression): breakdown, and the crack runs along x.
TEST_F(Hydrofrac, BreakdownAndOrientationAlongX) {
  ASSERT_EQ(prepared_.status, 0) << tail(prepared_.text);
  const bplbm::Stopwatch clock;
  const auto& run = aniso_x(1);
  ASSERT_EQ(run.status, 0) << tail(run.text);
  // Stress boundary: Love-Weber mean stress (compute stress/atom) of the whole confined sample over
  // the boundary polygon (asserted, 5%), and over an annulus between borehole and 0.7 R (the
  // interior measure, reported).
  const std::vector<double> whole = numbers_after(run.text, "hydrofrac_confined_whole measured");
  const std::vector<double> annulus = numbers_after(run.text, "hydrofrac_confined applied");
  ASSERT_EQ(whole.size(), 3u) << tail(run.text);
  ASSERT_GE(annulus.size(), 6u) << tail(run.text);
  const char* axis[2] = {"xx", "yy"};
  for (int c = 0; c < 2; ++c) {
    EXPECT_TRUE(bplbm::report_relative("hydrofrac_stress_boundary",
                                       std::string("sample_mean_stress_") + axis[c], whole[c],
                                       annulus[c], 0.05, clock.seconds()));
    // Reported, not judged: around the borehole the stress concentrates (Kirsch), so the
    // annulus does not carry the far-field stress.
    bplbm::JsonLine()
        .add("case", "hydrofrac_stress_boundary")
        .add("quantity", std::string("annulus_mean_stress_") + axis[c])
        .add("value", annulus[3 + c])
        .add("reference", annulus[c])
        .add("rel_error", std::fabs(annulus[3 + c] - annulus[c]) / std::fabs(annulus[c]))
        .add("wall_s", clock.seconds())
        .add("source", "annulus from the borehole to 0.7 R: the Kirsch concentration, reported")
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
  const auto run = fracture("aniso_y", {{"sigma_xx", "-100"}, {"sigma_yy", "-200"}});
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

// The same case on 2 ranks: breakdown pressure within 2%, broken bonds within 5%, crack axis
// within 10 degrees of the 1-rank run (the grains and the fluid agree to round-off, which the
// fracture may amplify).
TEST_F(Hydrofrac, TwoRanksAgreeWithOne) {
  ASSERT_EQ(prepared_.status, 0) << tail(prepared_.text);
  const bplbm::Stopwatch clock;
  const auto& one = aniso_x(1);
  const auto& two = aniso_x(2);
  ASSERT_EQ(one.status, 0) << tail(one.text);
  ASSERT_EQ(two.status, 0) << tail(two.text);
  const auto rows1 = read_table(one.dir + "/breaks.txt");
  const auto rows2 = read_table(two.dir + "/breaks.txt");
  ASSERT_GT(rows1.size(), 10u);
  ASSERT_GT(rows2.size(), 10u);
  const double p1 = rows1[peak_row(rows1)][kPressure], p2 = rows2[peak_row(rows2)][kPressure];
  const double w = clock.seconds();
  const bplbm::JsonLine ranks =
      bplbm::JsonLine().add("ranks", 2).add("compared_with", "the 1-rank run");
  EXPECT_TRUE(bplbm::report_relative("hydrofrac_mpi_consistent", "breakdown_pressure", p2, p1, 0.02,
                                     w, ranks));
  const double broken1 = rows1.back()[kTensile] + rows1.back()[kShear];
  const double broken2 = rows2.back()[kTensile] + rows2.back()[kShear];
  ASSERT_GT(broken1, 0.0);
  EXPECT_TRUE(bplbm::report_relative("hydrofrac_mpi_consistent", "broken_bonds", broken2, broken1,
                                     0.05, w, ranks));
  const Orientation o1 = crack_orientation(one.text), o2 = crack_orientation(two.text);
  ASSERT_GT(o1.cracks, 5);
  EXPECT_TRUE(bplbm::report_absolute("hydrofrac_mpi_consistent", "crack_angle_difference_deg",
                                     axis_difference(o2.angle_deg, o1.angle_deg), 0.0, 10.0, w,
                                     ranks));
}

// in.hydrofrac maps a grain again once it has moved 0.05 cells (fix lb/imb remap_tolerance; in
// between only the velocities in its packs are refreshed): against mapping every grain at every
// step, the breakdown pressure moves by 6.5e-4 of itself (bound 2e-3), the broken bonds and the
// crack axis stay (5%, 1 degree).
TEST_F(Hydrofrac, RemapToleranceBoundsTheChange) {
  ASSERT_EQ(prepared_.status, 0) << tail(prepared_.text);
  const bplbm::Stopwatch clock;
  const auto& lagging = aniso_x(1);
  const auto every = fracture("remap_every", {{"remap_tolerance", "0"}});
  ASSERT_EQ(lagging.status, 0) << tail(lagging.text);
  ASSERT_EQ(every.status, 0) << tail(every.text);
  const auto rows_lagging = read_table(lagging.dir + "/breaks.txt");
  const auto rows_every = read_table(every.dir + "/breaks.txt");
  ASSERT_GT(rows_lagging.size(), 10u);
  ASSERT_GT(rows_every.size(), 10u);
  const double p_lagging = rows_lagging[peak_row(rows_lagging)][kPressure];
  const double p_every = rows_every[peak_row(rows_every)][kPressure];
  const double w = clock.seconds();
  const bplbm::JsonLine setting = bplbm::JsonLine()
                                      .add("remap_tolerance", 0.05)
                                      .add("compared_with", "the same run mapped every step");
  EXPECT_TRUE(bplbm::report_relative("hydrofrac_remap_tolerance", "breakdown_pressure", p_lagging,
                                     p_every, 2e-3, w, setting));
  const double broken_lagging = rows_lagging.back()[kTensile] + rows_lagging.back()[kShear];
  const double broken_every = rows_every.back()[kTensile] + rows_every.back()[kShear];
  ASSERT_GT(broken_every, 0.0);
  EXPECT_TRUE(bplbm::report_relative("hydrofrac_remap_tolerance", "broken_bonds", broken_lagging,
                                     broken_every, 0.05, w, setting));
  const Orientation a = crack_orientation(lagging.text), b = crack_orientation(every.text);
  ASSERT_GT(b.cracks, 5);
  EXPECT_TRUE(bplbm::report_absolute("hydrofrac_remap_tolerance", "crack_angle_difference_deg",
                                     axis_difference(a.angle_deg, b.angle_deg), 0.0, 1.0, w,
                                     setting));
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
