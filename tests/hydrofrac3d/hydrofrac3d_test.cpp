// The quick case of examples/hydraulic_fracture_3d: a bonded sphere sample (the stand-in
// in.stand_in_sample here, with the interface of in.prepare3d) fractured from its central cavity by
// in.hydrofrac3d (D3Q19 fix lb/imb, drained faces, constant-rate source), unconfined. Checks the
// fluid mass balance of the 3D source and faces (drained and closed), breakdown (the cavity
// pressure peaks and drops, the broken bonds jump at the peak) and that 2 ranks give the breakdown
// pressure of 1.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "bplbm_run.hpp"
#include "breaks_table.hpp"
#include "validation_result.hpp"

namespace {

using namespace bplbm_test;

const std::string kExample = HYDROFRAC3D_EXAMPLE;
const std::string kStandIn = HYDROFRAC3D_TESTS "/in.stand_in_sample";
const double kRhoFluid = 1000.0;  // in.hydrofrac3d's default
const double kRate = 5.0e-7;      // its default injection rate q [m^3/s]
// The quick case: 536 grains in a ball of 5 mm, cavity 1.6 mm, lattice 2.5e-4 (50^3 cells),
// injected until just after breakdown (at about 4 ms), no VTK output.
const bplbm_test::Vars kSample = {{"R_sample", "5.0e-3"}, {"r_cavity", "1.6e-3"}};
const char* kInjectTime = "0.0045";

double broken(const std::vector<double>& row) {
  return row[kTensile] + row[kShear];
}

// The last row at or before time t (the first row if none).
std::size_t row_at(const std::vector<std::vector<double>>& rows, double t) {
  std::size_t k = 0;
  while (k + 1 < rows.size() && rows[k + 1][kTime] <= t) ++k;
  return k;
}

class Hydrofrac3d : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    setenv("OMP_NUM_THREADS", "1", 1);  // one lattice thread per run: the CI has 2 cores
    sample_run_ = run_bplbm("stand_in_sample", kStandIn, kSample);
    sample_ = sample_run_.dir + "/sample3d.restart";
  }

  // in.hydrofrac3d of the quick case on `ranks` ranks, run once per rank count.
  static const bplbm_test::Run& quick(int ranks) {
    static bplbm_test::Run runs[3];
    static bool done[3] = {false, false, false};
    if (!done[ranks]) {
      runs[ranks] = run_bplbm("quick_np" + std::to_string(ranks), kExample + "/in.hydrofrac3d",
                              {{"sample", sample_},
                               {"dx", "2.5e-4"},
                               {"t_inject", kInjectTime},
                               {"out_every", "100000"}},
                              ranks);
      done[ranks] = true;
    }
    return runs[ranks];
  }

  static bplbm_test::Run sample_run_;
  static std::string sample_;
};

bplbm_test::Run Hydrofrac3d::sample_run_;
std::string Hydrofrac3d::sample_;

// Drained faces: the fluid mass changes by rho times the injected volume less the volume drained
// through the six faces (fix lb/imb's outflow); the injected volume is q t; before breakdown a fair
// part of the injected fluid has already left through the faces (the pore space between the
// touching spheres connects the cavity wall with the outer faces, at the grains' full radius).
TEST_F(Hydrofrac3d, FluidMassBalanceDrained) {
  ASSERT_EQ(sample_run_.status, 0) << tail(sample_run_.text);
  const bplbm::Stopwatch clock;
  const auto& run = quick(1);
  ASSERT_EQ(run.status, 0) << tail(run.text);
  const auto rows = read_table(run.dir + "/breaks.txt");
  ASSERT_GT(rows.size(), 10u);
  ASSERT_GT(rows.front().size(), std::size_t(kOutflow));
  const double injected = rows.back()[kInjected] - rows.front()[kInjected];
  const double drained = rows.back()[kOutflow] - rows.front()[kOutflow];
  const double gained = rows.back()[kFluidMass] - rows.front()[kFluidMass];
  const double w = clock.seconds();
  EXPECT_TRUE(bplbm::report_relative("hydrofrac3d_mass_balance", "fluid_mass_gained_drained",
                                     gained, kRhoFluid * (injected - drained), 0.01, w,
                                     bplbm::JsonLine()
                                         .add("injected_mass", kRhoFluid * injected)
                                         .add("drained_mass", kRhoFluid * drained)));
  EXPECT_TRUE(bplbm::report_relative("hydrofrac3d_mass_balance", "injected_volume",
                                     rows.back()[kInjected], kRate * rows.back()[kTime], 1e-9, w));
  // the drained share of the injected volume half-way to the pressure peak
  const std::size_t half = row_at(rows, 0.5 * rows[peak_row(rows)][kTime]);
  ASSERT_GT(rows[half][kInjected], 0.0);
  EXPECT_TRUE(bplbm::report_absolute(
      "hydrofrac3d_mass_balance", "drained_share_before_breakdown",
      rows[half][kOutflow] / rows[half][kInjected], 0.5, 0.4, w,
      bplbm::JsonLine().add("t", rows[half][kTime]).add("source", "fluid reaches the faces")));
}

// Closed faces (walls): the fluid mass grows by rho times the injected volume.
TEST_F(Hydrofrac3d, FluidMassBalanceClosed) {
  ASSERT_EQ(sample_run_.status, 0) << tail(sample_run_.text);
  const bplbm::Stopwatch clock;
  const auto run = run_bplbm("closed", kExample + "/in.hydrofrac3d",
                             {{"sample", sample_},
                              {"dx", "2.5e-4"},
                              {"t_inject", "0.001"},
                              {"out_every", "100000"},
                              {"drained", "0"}});
  ASSERT_EQ(run.status, 0) << tail(run.text);
  const auto rows = read_table(run.dir + "/breaks.txt");
  ASSERT_GT(rows.size(), 2u);
  const double injected = kRhoFluid * (rows.back()[kInjected] - rows.front()[kInjected]);
  const double gained = rows.back()[kFluidMass] - rows.front()[kFluidMass];
  ASSERT_GT(injected, 0.0);
  EXPECT_EQ(rows.back()[kOutflow], 0.0);
  EXPECT_TRUE(bplbm::report_relative("hydrofrac3d_mass_balance", "fluid_mass_gained_closed", gained,
                                     injected, 0.01, clock.seconds()));
}

// Breakdown: the cavity pressure peaks inside the run and falls by at least 10% of the peak after
// it; below half the peak fewer than 1% of the bonds are broken; the broken bonds jump at the peak:
// the break rate in the window t_peak +- 0.1 t_peak is at least 10 times the mean rate before the
// window (reported as their ratio; infinite when nothing broke before). The LB density deviation at
// the peak stays below 5%.
TEST_F(Hydrofrac3d, BreakdownPeakAndJump) {
  ASSERT_EQ(sample_run_.status, 0) << tail(sample_run_.text);
  const bplbm::Stopwatch clock;
  const auto& run = quick(1);
  ASSERT_EQ(run.status, 0) << tail(run.text);
  const auto rows = read_table(run.dir + "/breaks.txt");
  ASSERT_GT(rows.size(), 10u);
  const std::size_t peak = peak_row(rows);
  const double p_peak = rows[peak][kPressure], t_peak = rows[peak][kTime];
  ASSERT_GT(peak, 0u);
  ASSERT_LT(peak + 1, rows.size()) << "no breakdown peak before the end of the injection";
  const double bonds0 = rows.front()[kIntact] + broken(rows.front());
  double p_after_min = p_peak, broken_below_half = 0;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (k < peak && rows[k][kPressure] < 0.5 * p_peak) broken_below_half = broken(rows[k]);
    if (k > peak) p_after_min = std::min(p_after_min, rows[k][kPressure]);
  }
  const double window = 0.1 * t_peak;
  const std::size_t before = row_at(rows, t_peak - window), after = row_at(rows, t_peak + window);
  const double rate_window =
      (broken(rows[after]) - broken(rows[before])) / (rows[after][kTime] - rows[before][kTime]);
  const double rate_before = broken(rows[before]) / rows[before][kTime];
  const double jump = rate_before > 0 ? rate_window / rate_before : INFINITY;
  const double w = clock.seconds();
  bplbm::JsonLine info;
  info.add("p_peak", p_peak)
      .add("t_peak", t_peak)
      .add("broken_at_window_start", broken(rows[before]))
      .add("broken_at_window_end", broken(rows[after]))
      .add("bonds", bonds0);
  // the drop (p_peak - p_min after) / p_peak must reach 0.1 (the pressure may turn negative: the
  // fragments of the unconfined sample fly apart and draw fluid in)
  const double drop = (p_peak - p_after_min) / p_peak;
  EXPECT_TRUE(bplbm::report_error("hydrofrac3d_breakdown", "pressure_drop_after_peak", drop, 0.1,
                                  "shortfall", std::max(0.0, 0.1 - drop), 0.0, w, info));
  EXPECT_TRUE(bplbm::report_absolute("hydrofrac3d_breakdown", "broken_fraction_below_half_peak",
                                     broken_below_half / bonds0, 0.0, 0.01, w, info));
  // a jump: rate ratio >= 10, reported as its inverse against 0.1
  EXPECT_TRUE(bplbm::report_absolute("hydrofrac3d_breakdown", "rate_before_over_rate_at_peak",
                                     1.0 / jump, 0.0, 0.1, w,
                                     bplbm::JsonLine(info).add("rate_ratio", jump)));
  EXPECT_TRUE(bplbm::report_absolute("hydrofrac3d_breakdown", "density_deviation_at_peak",
                                     std::fabs(rows[peak][kDeviation]), 0.0, 0.05, w));
}

// The quick case on 2 ranks: breakdown pressure within 3% of the 1-rank run.
TEST_F(Hydrofrac3d, TwoRanksAgreeWithOne) {
  ASSERT_EQ(sample_run_.status, 0) << tail(sample_run_.text);
  const bplbm::Stopwatch clock;
  const auto& one = quick(1);
  const auto& two = quick(2);
  ASSERT_EQ(one.status, 0) << tail(one.text);
  ASSERT_EQ(two.status, 0) << tail(two.text);
  const auto rows1 = read_table(one.dir + "/breaks.txt");
  const auto rows2 = read_table(two.dir + "/breaks.txt");
  ASSERT_GT(rows1.size(), 10u);
  ASSERT_GT(rows2.size(), 10u);
  EXPECT_TRUE(bplbm::report_relative(
      "hydrofrac3d_mpi_consistent", "breakdown_pressure", rows2[peak_row(rows2)][kPressure],
      rows1[peak_row(rows1)][kPressure], 0.03, clock.seconds(),
      bplbm::JsonLine().add("ranks", 2).add("compared_with", "the 1-rank run")));
}

}  // namespace
