// Bond bookkeeping under MPI and restarts (inputs/hex_pull.in): a bonded 2D bar with Weibull
// bond strengths is pulled apart while it drifts across the processor sub-domains, so bonded
// atoms migrate between ranks in the steps their bonds break.
//  - bpm_mpi_identical: 1, 2 and 4 ranks break the same bonds (atom IDs, mode) at the same steps.
//  - bpm_restart_identical: the first half on 1 rank, write_restart, the second half on 2 ranks
//    from the restart file, gives the breaks and bond counts of the uninterrupted run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "bplbm_run.hpp"
#include "crack_file.hpp"
#include "validation_result.hpp"

namespace {

constexpr int kSteps = 2000;

struct Break {
  long step, id_a, id_b, mode;
  double x, y;
};

// The broken bonds of the step-`step` file of the broken.pvd series written by fix bpm/bond.
std::vector<Break> read_breaks(const std::string& dir, int step) {
  std::vector<Break> out;
  for (const auto& s :
       bplbm_test::read_crack_file(dir + "/broken_" + std::to_string(step) + ".vtp"))
    out.push_back({s.step, s.id_a, s.id_b, s.mode, s.x[0], s.x[1]});
  return out;
}

// Number of breaks that differ (a different bond, mode or step, or a contact point more than
// 1e-6 relative apart), counting a length difference as that many mismatches.
int mismatches(const std::vector<Break>& a, const std::vector<Break>& b) {
  int n = static_cast<int>(std::max(a.size(), b.size()) - std::min(a.size(), b.size()));
  for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) {
    const bool same = a[k].step == b[k].step && a[k].id_a == b[k].id_a && a[k].id_b == b[k].id_b &&
                      a[k].mode == b[k].mode &&
                      std::fabs(a[k].x - b[k].x) <= 1e-6 * std::fabs(a[k].x) &&
                      std::fabs(a[k].y - b[k].y) <= 1e-6 * std::fabs(a[k].y);
    if (!same) ++n;
  }
  return n;
}

std::string prepare(const std::string& name) {
  const std::string dir = bplbm_test::fresh_workdir(name);
  const double lo[3] = {0.0, 0.0, -0.0005}, hi[3] = {0.08, 0.02 * std::sqrt(3.0), 0.0005};
  EXPECT_TRUE(bplbm_test::write_data(
      dir + "/hex_bar.data",
      bplbm_test::hex_packing(21, 15, 0.001, 0.030, 0.005 * std::sqrt(3.0), false, 2500.0), lo,
      hi));
  return dir;
}

// Runs phase p of inputs/hex_pull.in (0: whole run, 1: first half and restart file, 2: the
// continuation) in the prepared directory `name`; returns the exit status.
int pull(const std::string& name, int p, int ranks) {
  const bplbm_test::Vars vars = {{"phase", std::to_string(p)}, {"steps", std::to_string(kSteps)}};
  return bplbm_test::run_bplbm(name, std::string(BPM_INPUTS) + "/hex_pull.in", vars, ranks,
                               /*keep_directory=*/true)
      .status;
}

}  // namespace

TEST(BpmMpi, SameBreaksOnOneTwoFourRanks) {
  bplbm::Stopwatch clock;
  std::vector<std::vector<Break>> runs;
  std::vector<std::vector<std::vector<double>>> states;
  for (int ranks : {1, 2, 4}) {
    const std::string name = "np" + std::to_string(ranks);
    const std::string dir = prepare(name);
    ASSERT_EQ(pull(name, 0, ranks), 0) << "see " << dir;
    runs.push_back(read_breaks(dir, kSteps));
    states.push_back(bplbm_test::read_table(dir + "/state.txt"));
  }
  ASSERT_GT(runs[0].size(), 50u) << "the case must break many bonds";
  int differ = 0;
  for (std::size_t r = 1; r < runs.size(); ++r) {
    differ += mismatches(runs[0], runs[r]);
    ASSERT_EQ(states[r].size(), states[0].size());
    for (std::size_t k = 0; k < states[0].size(); ++k)
      for (int c = 0; c < 4; ++c) EXPECT_EQ(states[r][k][c], states[0][k][c]) << "row " << k;
  }
  EXPECT_TRUE(bplbm::report_absolute(
      "bpm_mpi_identical", "mismatched_breaks_2_and_4_ranks", differ, 0.0, 0.0, clock.seconds(),
      bplbm::JsonLine()
          .add("source", "exact bookkeeping: same atom IDs, mode and step on every rank count")
          .add("breaks", static_cast<int>(runs[0].size()))
          .add("steps", kSteps)));
}

TEST(BpmRestart, ContinuesIdentically) {
  bplbm::Stopwatch clock;
  const std::string full = prepare("full");
  ASSERT_EQ(pull("full", 0, 1), 0) << "see " << full;
  const std::string split = prepare("split");
  ASSERT_EQ(pull("split", 1, 1), 0) << "see " << split;
  const auto first_half = read_breaks(split, kSteps / 2);
  ASSERT_EQ(pull("split", 2, 2), 0) << "see " << split;

  const auto reference = read_breaks(full, kSteps);
  const auto continued = read_breaks(split, kSteps);
  ASSERT_GT(reference.size(), first_half.size()) << "bonds must also break after the restart";
  ASSERT_FALSE(first_half.empty());
  const auto full_state = bplbm_test::read_table(full + "/state.txt");
  const auto second_state = bplbm_test::read_table(split + "/state.txt");  // steps after restart
  ASSERT_FALSE(second_state.empty());
  double worst_ke = 0.0;
  for (const auto& row : second_state) {
    const auto match = std::find_if(full_state.begin(), full_state.end(),
                                    [&](const auto& r) { return r[0] == row[0]; });
    ASSERT_NE(match, full_state.end()) << "step " << row[0];
    for (int c = 1; c < 4; ++c) EXPECT_EQ(row[c], (*match)[c]) << "step " << row[0];
    worst_ke = std::max(worst_ke, std::fabs(row[4] - (*match)[4]) / (*match)[4]);
  }
  EXPECT_LT(worst_ke, 1e-9);  // round-off only: pair order differs after re-neighboring
  EXPECT_TRUE(
      bplbm::report_absolute("bpm_restart_identical", "mismatched_breaks",
                             mismatches(reference, continued), 0.0, 0.0, clock.seconds(),
                             bplbm::JsonLine()
                                 .add("source", "uninterrupted run of the same case")
                                 .add("breaks", static_cast<int>(reference.size()))
                                 .add("breaks_before_restart", static_cast<int>(first_half.size()))
                                 .add("max_rel_diff_kinetic_energy", worst_ke)));
}
