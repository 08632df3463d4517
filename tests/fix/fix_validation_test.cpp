// Validation cases of fix lb/imb: the input scripts of examples/validation/ run through bplbm;
// each prints its result line, compared here with the reference at the case's tolerance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "bplbm_run.hpp"
#include "validation_result.hpp"

namespace {

const std::string examples = BPLBM_EXAMPLES;

// Body-force Poiseuille channel through the fix, no grains: TRT (Lambda = 3/16) with half-way
// bounce-back is exact, so the steady node velocity matches g y (H - y) / (2 nu) to round-off.
TEST(FixLbImb, PoiseuilleChannelIsExact) {
  bplbm::Stopwatch clock;
  const auto run = bplbm_test::run_bplbm("poiseuille", examples + "/fix_poiseuille/in.poiseuille");
  ASSERT_EQ(run.status, 0) << bplbm_test::tail(run.text);
  const auto v = bplbm_test::numbers_after(run.text, "fix_poiseuille u_max");
  ASSERT_EQ(v.size(), 2u) << bplbm_test::tail(run.text);
  EXPECT_TRUE(bplbm::report_relative(
      "fix_poiseuille", "u_max", v[0], v[1], 1e-9, clock.seconds(),
      bplbm::JsonLine()
          .add("source", "plane Poiseuille u = g y (H - y) / (2 nu)")
          .add("resolution", "20 cells across the channel")
          .add("command", "bplbm -in examples/validation/fix_poiseuille/in.poiseuille")));
}

}  // namespace

namespace {

const std::string settling = examples + "/settling_disc_faxen/in.settling_disc";

// A disc settling midway between walls 4 diameters apart at Re ~ 0.003, 20 cells per diameter:
// terminal velocity within 3% of Faxen's wall-corrected Stokes value (formula in the input).
TEST(FixLbImb, SettlingDiscMatchesFaxen) {
  bplbm::Stopwatch clock;
  const auto run = bplbm_test::run_bplbm("faxen", settling, {{"t_end", "0.1"}});
  ASSERT_EQ(run.status, 0) << bplbm_test::tail(run.text);
  const auto v = bplbm_test::numbers_after(run.text, "settling_disc_faxen_w4 u_terminal");
  ASSERT_EQ(v.size(), 2u) << bplbm_test::tail(run.text);
  EXPECT_TRUE(bplbm::report_relative(
      "settling_disc_faxen_w4", "u_terminal", v[0], v[1], 0.03, clock.seconds(),
      bplbm::JsonLine()
          .add("source", "Faxen wall correction, W = 4: K = 1.7534 (REFERENCES.md)")
          .add("resolution", "20 cells per diameter, 80 x 160 lattice, t = 0.1 s")
          .add("command", "bplbm -in examples/validation/settling_disc_faxen/in.settling_disc")));
}

// The settling run with remap_tolerance 0.05 cells (the disc is mapped again once it has moved
// that far; in between only its velocity is refreshed in the kept packs): the terminal velocity
// moves by 3.5e-5 of itself against mapping every step (bound 1e-4) and still matches Faxen.
TEST(FixLbImb, SettlingDiscRemapToleranceBoundsTheChange) {
  bplbm::Stopwatch clock;
  const auto every = bplbm_test::run_bplbm("faxen_every", settling, {{"t_end", "0.1"}});
  ASSERT_EQ(every.status, 0) << bplbm_test::tail(every.text);
  const auto lagging = bplbm_test::run_bplbm("faxen_tolerance", settling,
                                             {{"t_end", "0.1"}, {"remap_tolerance", "0.05"}});
  ASSERT_EQ(lagging.status, 0) << bplbm_test::tail(lagging.text);
  const auto v_every = bplbm_test::numbers_after(every.text, "settling_disc_faxen_w4 u_terminal");
  const auto v_lagging =
      bplbm_test::numbers_after(lagging.text, "settling_disc_faxen_w4 u_terminal");
  ASSERT_EQ(v_every.size(), 2u) << bplbm_test::tail(every.text);
  ASSERT_EQ(v_lagging.size(), 2u) << bplbm_test::tail(lagging.text);
  EXPECT_NEAR(v_lagging[0], v_lagging[1], 0.03 * v_lagging[1]);
  EXPECT_NE(lagging.text.find("LB steps kept every pack (remap_tolerance 0.05 cells)"),
            std::string::npos);
  EXPECT_TRUE(bplbm::report_relative(
      "settling_disc_remap_tolerance", "u_terminal", v_lagging[0], v_every[0], 1e-4,
      clock.seconds(),
      bplbm::JsonLine()
          .add("source", "the same run mapped every step")
          .add("remap_tolerance", 0.05)
          .add("u_terminal_faxen", v_lagging[1])
          .add("command",
               "bplbm -in examples/validation/settling_disc_faxen/in.settling_disc "
               "-var t_end 0.1 -var remap_tolerance 0.05")));
}

// The same settling run on 1, 2 and 4 ranks: the trajectories agree to round-off (the DEM and
// the partial IMB loads are summed in a different order across ranks).
TEST(FixLbImb, SettlingTrajectoryIndependentOfRankCount) {
  bplbm::Stopwatch clock;
  std::vector<std::vector<std::vector<double>>> trajectories;
  for (int ranks : {1, 2, 4}) {
    const auto run = bplbm_test::run_bplbm("ranks" + std::to_string(ranks), settling,
                                           {{"t_end", "0.02"}}, ranks);
    ASSERT_EQ(run.status, 0) << ranks << " ranks:\n" << bplbm_test::tail(run.text);
    trajectories.push_back(bplbm_test::read_table(run.dir + "/trajectory.txt"));
    ASSERT_FALSE(trajectories.back().empty());
  }
  double worst = 0;
  for (std::size_t r = 1; r < trajectories.size(); ++r) {
    ASSERT_EQ(trajectories[r].size(), trajectories[0].size());
    for (std::size_t i = 0; i < trajectories[0].size(); ++i) {
      ASSERT_EQ(trajectories[r][i].size(), trajectories[0][i].size());
      worst = std::max(worst,
                       bplbm_test::max_relative_difference(trajectories[0][i], trajectories[r][i]));
    }
  }
  EXPECT_TRUE(bplbm::report_absolute(
      "settling_mpi_identical", "max_rel_difference_1_2_4_ranks", worst, 0.0, 1e-9, clock.seconds(),
      bplbm::JsonLine()
          .add("source", "the 1-rank run")
          .add("command",
               "mpirun -np N bplbm -in examples/validation/settling_disc_faxen/"
               "in.settling_disc -var t_end 0.02")));
}

// N steps + write_restart + read_restart + N steps continue exactly as 2N steps in one run:
// the fluid comes back from the checkpoint written beside the restart file, the held grain
// forces from the per-atom restart data.
TEST(FixLbImb, RestartContinuesIdentically) {
  bplbm::Stopwatch clock;
  const std::string script = std::string(BPLBM_TESTS) + "/in.restart_settling";
  const auto whole = bplbm_test::run_bplbm("restart_whole", script, {{"phase", "0"}});
  ASSERT_EQ(whole.status, 0) << bplbm_test::tail(whole.text);
  const auto first = bplbm_test::run_bplbm("restart_split", script, {{"phase", "1"}});
  ASSERT_EQ(first.status, 0) << bplbm_test::tail(first.text);
  const auto second =
      bplbm_test::run_bplbm("restart_split", script, {{"phase", "2"}}, 1, /*keep_directory=*/true);
  ASSERT_EQ(second.status, 0) << bplbm_test::tail(second.text);
  const auto a = bplbm_test::numbers_after(whole.text, "final");
  const auto b = bplbm_test::numbers_after(second.text, "final");
  ASSERT_EQ(a.size(), 6u) << bplbm_test::tail(whole.text);
  ASSERT_EQ(b.size(), a.size()) << bplbm_test::tail(second.text);
  const double worst = bplbm_test::max_relative_difference(a, b);
  EXPECT_TRUE(bplbm::report_absolute(
      "fix_restart_identical", "max_rel_difference", worst, 0.0, 0.0, clock.seconds(),
      bplbm::JsonLine()
          .add("source", "the uninterrupted run (x, y, vx, vy, omega_z, fluid mass; 15 digits)")
          .add("command", "bplbm -in tests/fix/in.restart_settling -var phase 0|1|2")));
}

// `extent` confines the lattice to a sub-box: an extent equal to the box changes nothing, and
// the 80 x 80 lattice as an extent inside a box grown by 1 mm or 4 mm per side (walls on the
// extent's faces) settles the disc exactly as the 80 x 80 box does, on 1 and 2 ranks; the
// cells of the margin do not exist (the setup table prints 80 x 80).
TEST(FixLbImb, ExtentActsAsTheBoxOfItsSize) {
  bplbm::Stopwatch clock;
  const std::string script = std::string(BPLBM_TESTS) + "/in.extent_settling";
  double worst_whole_box = 0, worst_inside = 0;  // extent = box; extent inside a larger box
  for (int ranks : {1, 2}) {
    const auto box = bplbm_test::run_bplbm("extent_box", script, {}, ranks);
    ASSERT_EQ(box.status, 0) << bplbm_test::tail(box.text);
    const auto reference = bplbm_test::numbers_after(box.text, "final");
    ASSERT_EQ(reference.size(), 6u) << bplbm_test::tail(box.text);
    for (const char* margin : {"0", "1.0e-3", "4.0e-3"}) {
      const auto run = bplbm_test::run_bplbm(std::string("extent_margin") + margin, script,
                                             {{"extent", "1"}, {"margin", margin}}, ranks);
      ASSERT_EQ(run.status, 0) << bplbm_test::tail(run.text);
      EXPECT_NE(run.text.find("D2Q9, 80 x 80 x 1 = 6400 cells"), std::string::npos)
          << "margin " << margin << ":\n"
          << bplbm_test::tail(run.text);
      const auto b = bplbm_test::numbers_after(run.text, "final");
      ASSERT_EQ(b.size(), reference.size()) << bplbm_test::tail(run.text);
      double& worst = std::string(margin) == "0" ? worst_whole_box : worst_inside;
      worst = std::max(worst, bplbm_test::max_relative_difference(reference, b));
    }
  }
  const auto details = [&] {
    return bplbm::JsonLine()
        .add("source",
             "the 80 x 80 box without extent, same rank count (x, y, vx, vy, omega_z, "
             "fluid mass; 15 digits)")
        .add("command",
             "mpirun -np 1|2 bplbm -in tests/fix/in.extent_settling [-var extent 1 -var margin "
             "0|1.0e-3|4.0e-3]");
  };
  EXPECT_TRUE(bplbm::report_absolute("fix_extent_whole_box", "max_rel_difference", worst_whole_box,
                                     0.0, 0.0, clock.seconds(), details()));
  EXPECT_TRUE(bplbm::report_absolute("fix_extent_inside_box", "max_rel_difference", worst_inside,
                                     0.0, 1e-12, clock.seconds(), details()));
}

// Outside the extent a grain has no fluid: a disc beyond it falls freely (vy = -g t after 200
// steps of 2e-5 s); one across its face feels the fluid on the covered cells inside.
TEST(FixLbImb, ExtentMapsOnlyGrainsReachingIt) {
  bplbm::Stopwatch clock;
  const std::string script = std::string(BPLBM_TESTS) + "/in.extent_settling";
  const bplbm_test::Vars extent{{"extent", "1"}, {"margin", "4.0e-3"}};
  auto outside_vars = extent;
  outside_vars.push_back({"cx", "11.0e-3"});
  auto across_vars = extent;
  across_vars.push_back({"cx", "8.0e-3"});
  const auto outside = bplbm_test::run_bplbm("extent_outside", script, outside_vars, 2);
  ASSERT_EQ(outside.status, 0) << bplbm_test::tail(outside.text);
  const auto across = bplbm_test::run_bplbm("extent_across", script, across_vars, 2);
  ASSERT_EQ(across.status, 0) << bplbm_test::tail(across.text);
  const auto free = bplbm_test::numbers_after(outside.text, "final");
  const auto held = bplbm_test::numbers_after(across.text, "final");
  ASSERT_EQ(free.size(), 6u) << bplbm_test::tail(outside.text);
  ASSERT_EQ(held.size(), 6u) << bplbm_test::tail(across.text);
  const double free_fall = -9.81 * 200 * 2.0e-5;
  EXPECT_TRUE(bplbm::report_absolute(
      "fix_extent_grain_outside", "vy", free[3], free_fall, 1e-12 * std::fabs(free_fall),
      clock.seconds(),
      bplbm::JsonLine()
          .add("source", "free fall -g t")
          .add("command",
               "mpirun -np 2 bplbm -in tests/fix/in.extent_settling -var extent 1 -var margin "
               "4.0e-3 -var cx 11.0e-3")));
  EXPECT_GT(held[3], 0.5 * free_fall) << "a disc across the extent's face must feel the fluid";
}

}  // namespace

namespace {

// radius_scale f < 1 opens the pore throats of a touching square array of discs: the Darcy
// permeability k = nu U / g must rise as f falls (f = 1 leaves only the leak through the
// partially covered contact cells).
TEST(FixLbImb, PermeabilityRisesAsRadiusScaleFalls) {
  bplbm::Stopwatch clock;
  const std::vector<std::string> scales = {"1.0", "0.9", "0.8"};
  std::vector<double> k;
  for (const auto& f : scales) {
    const auto run = bplbm_test::run_bplbm(
        "permeability_" + f, examples + "/radius_scale_permeability/in.permeability", {{"f", f}});
    ASSERT_EQ(run.status, 0) << bplbm_test::tail(run.text);
    const auto v = bplbm_test::numbers_after(run.text, "radius_scale_permeability f");
    ASSERT_EQ(v.size(), 2u) << bplbm_test::tail(run.text);  // f and k
    k.push_back(v[1]);
  }
  bool rising = true;
  for (std::size_t i = 1; i < k.size(); ++i) rising = rising && k[i] > k[i - 1] && k[i] > 0;
  EXPECT_TRUE(bplbm::report_absolute(
      "radius_scale_permeability", "k_rises_as_f_falls", rising ? 1.0 : 0.0, 1.0, 0.0,
      clock.seconds(),
      bplbm::JsonLine()
          .add("k_f1.0", k[0])
          .add("k_f0.9", k[1])
          .add("k_f0.8", k[2])
          .add("source", "Darcy k = nu U / g; monotonic in the open pore fraction")
          .add("resolution", "10 cells per radius, 2 x 2 discs, periodic 40 x 40")
          .add("command",
               "bplbm -in examples/validation/radius_scale_permeability/"
               "in.permeability -var f F")))
      << "k(1.0) " << k[0] << ", k(0.9) " << k[1] << ", k(0.8) " << k[2];
}

}  // namespace

namespace {

// `source REGION rate q`: the fluid gains exactly q t of volume, and the output vector reports it.
TEST(FixLbImb, RateSourceInjectsItsVolume) {
  const auto run =
      bplbm_test::run_bplbm("source_rate", std::string(BPLBM_TESTS) + "/in.source_rate");
  ASSERT_EQ(run.status, 0) << bplbm_test::tail(run.text);
  const auto v = bplbm_test::numbers_after(run.text, "source_rate injected");
  ASSERT_EQ(v.size(), 3u) << bplbm_test::tail(run.text);  // injected, expected, gained
  EXPECT_NEAR(v[0], v[1], 1e-12 * v[1]);
  EXPECT_NEAR(v[2], v[1], 1e-7 * v[1]);  // mass sums over the lattice: round-off
}

}  // namespace

namespace {

// Grains deleted and inserted during a coupled run: no stale per-atom data (the per-atom loads
// sum to the reported total) and the loads stay physical (of the order of the grains' weight,
// 2 x 1100 kg/m^3 x pi (0.8 mm)^2 x 9.81 = 0.043 N/m).
TEST(FixLbImb, GrainsCanLeaveAndEnter) {
  const auto run =
      bplbm_test::run_bplbm("insert_delete", std::string(BPLBM_TESTS) + "/in.insert_delete");
  ASSERT_EQ(run.status, 0) << bplbm_test::tail(run.text);
  const auto v = bplbm_test::numbers_after(run.text, "insert_delete atoms");
  ASSERT_EQ(v.size(), 3u) << bplbm_test::tail(run.text);  // atoms, total, per-atom sum
  EXPECT_EQ(v[0], 2.0);
  EXPECT_NEAR(v[1], v[2], 1e-12 * std::fabs(v[1]));
  EXPECT_GT(v[1], 0.0);
  EXPECT_LT(v[1], 0.1);
}

}  // namespace
