// Reliability regressions of fix lb/imb: the fluid follows the gravity of the run (defined after
// the fix, removed between runs) and the guard stops a blow-up within its interval with the step,
// the cell and the violated limit in the message (1 and 2 ranks); a run killed with SIGKILL
// continues from its last restart file exactly, with a valid ParaView series; an unwritable
// output path is a clear error.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "bplbm_run.hpp"
#include "validation_result.hpp"

namespace {

const std::string inputs = BPLBM_INPUTS;
std::string inputs_dir_bad() {
  return inputs + "/../bad";
}

struct GravityRun {
  double with_gravity = NAN, after_unfix = NAN, later = NAN;
};

GravityRun gravity_run(const std::string& order, int ranks) {
  const auto run = bplbm_test::run_bplbm("gravity_" + order + std::to_string(ranks),
                                         inputs + "/in.gravity_follows_run",
                                         {{"after", order == "after" ? "1" : "0"}}, ranks);
  EXPECT_EQ(run.status, 0) << bplbm_test::tail(run.text);
  const auto v = bplbm_test::numbers_after(run.text, "gravity_follows_run v_with_gravity");
  if (v.size() != 3u) {
    ADD_FAILURE() << bplbm_test::tail(run.text);
    return {};
  }
  return {v[0], v[1], v[2]};
}

// A periodic box of fluid under g = 0.1 m/s^2 for 20 ms gains u = -g t = -0.002 m/s (Guo forcing
// is exact for uniform acceleration); once gravity is unfixed it keeps its velocity. Where gravity
// appears or goes, the velocity may differ by half an LB step of g (Guo's half-force shift of the
// stored momentum: the force acts from the middle of the step).
TEST(FixLbImbReliability, GravityFollowsTheRun) {
  bplbm::Stopwatch clock;
  const double g = 0.1, expected = -g * 0.02;
  double worst = 0;
  for (int ranks : {1, 2}) {
    for (const std::string order : {"before", "after"}) {
      const GravityRun r = gravity_run(order, ranks);
      SCOPED_TRACE(order + " on " + std::to_string(ranks) + " rank(s)");
      const double half_step = 0.5 * g * 1.0e-3 * (1 + 1e-9);
      EXPECT_NEAR(r.with_gravity, expected, half_step);
      EXPECT_NEAR(r.after_unfix, r.with_gravity, half_step);
      EXPECT_NEAR(r.later, r.after_unfix, 1e-15);  // no force left: no more acceleration
      for (double v : {r.with_gravity, r.after_unfix, r.later})
        worst = std::max(worst, std::fabs(v - expected) / std::fabs(expected));
    }
  }
  EXPECT_TRUE(bplbm::report_error(
      "gravity_follows_run", "fluid_velocity", expected * (1 + worst), expected, "rel_error", worst,
      0.03, clock.seconds(),
      bplbm::JsonLine()
          .add("source",
               "u = -g t under gravity, constant after unfix; gravity defined before "
               "and after fix lb/imb; 1 and 2 ranks")
          .add("command", "ctest -R fix_lb_imb_reliability")));
}

// A body force of 1e3 m/s^2 on a 4 mm channel blows the fluid up in a few LB steps: the guard
// (every 10 LB steps by default) stops the run with the step, the cell and the limit.
TEST(FixLbImbReliability, GuardStopsABlowUpWithinItsInterval) {
  bplbm::Stopwatch clock;
  long worst_steps = 0;
  for (int ranks : {1, 2}) {
    const auto run = bplbm_test::run_bplbm("guard" + std::to_string(ranks),
                                           inputs + "/in.guard_blowup", {{"g", "1.0e3"}}, ranks);
    SCOPED_TRACE(std::to_string(ranks) + " rank(s)");
    EXPECT_NE(run.status, 0) << bplbm_test::tail(run.text);
    const auto at = run.text.find("ERROR");
    ASSERT_NE(at, std::string::npos) << bplbm_test::tail(run.text);
    const std::string message = run.text.substr(at, run.text.find('\n', at) - at);
    EXPECT_NE(message.find("cell ("), std::string::npos) << message;
    EXPECT_TRUE(message.find("exceeds") != std::string::npos) << message;
    const auto lb = message.find("LB step ");
    ASSERT_NE(lb, std::string::npos) << message;
    const long stopped = std::stol(message.substr(lb + 8));
    EXPECT_LE(stopped, 10) << message;
    // No garbage printed before the stop: no thermo line with nan or a huge mass.
    EXPECT_EQ(run.text.find("nan"), std::string::npos) << bplbm_test::tail(run.text);
    worst_steps = std::max(worst_steps, stopped);
  }
  EXPECT_TRUE(bplbm::report_absolute(
      "guard_catches_blowup", "lb_steps_to_stop", double(worst_steps), 0.0, 10.0, clock.seconds(),
      bplbm::JsonLine()
          .add("source",
               "body force 1e3 m/s^2 on a 40 x 20 channel: blows up from step 1; "
               "guard every 10 LB steps, at thermo output and at the end of a run")
          .add("command", "ctest -R fix_lb_imb_reliability")));
}

bool exists(const std::string& path) {
  return std::ifstream(path).good();
}

// The steps of the restart files settle.N.restart in `dir`, newest first.
std::vector<long> restart_steps(const std::string& dir) {
  std::vector<long> steps;
  const std::string listing = dir + "/restarts.txt";
  if (std::system(("ls '" + dir + "' > '" + listing + "'").c_str()) != 0) return steps;
  const std::regex name(R"(settle\.(\d+)\.restart)");
  std::ifstream in(listing);
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (std::regex_match(line, m, name)) steps.push_back(std::stol(m[1]));
  }
  std::sort(steps.rbegin(), steps.rend());
  return steps;
}

// Every file a .pvd lists (relative to the .pvd) exists, and the .pvd is a whole XML document;
// returns the problems.
int pvd_problems(const std::string& dir, const std::string& pvd) {
  const std::string text = bplbm_test::read_text(dir + "/" + pvd);
  int problems = 0;
  if (text.find("</VTKFile>") == std::string::npos) {
    ADD_FAILURE() << "missing or truncated: " << pvd;
    ++problems;
  }
  const std::regex entry(R"re(file="([^"]+)")re");
  int listed = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), entry);
       it != std::sregex_iterator(); ++it, ++listed)
    if (!exists(dir + "/" + pvd.substr(0, pvd.rfind('/') + 1) + (*it)[1].str())) {
      ADD_FAILURE() << pvd << " lists a missing " << (*it)[1];
      ++problems;
    }
  if (listed == 0) {
    ADD_FAILURE() << pvd << " lists no step";
    ++problems;
  }
  return problems;
}

// A run killed with SIGKILL part-way continues from its newest complete restart file (restart
// file + fluid checkpoint) and ends bit-identical to the uninterrupted run; the fluid's .pvd
// series left by the killed run lists only complete steps.
TEST(FixLbImbReliability, SigkillRestartReproducesTheUninterruptedRun) {
  bplbm::Stopwatch clock;
  const std::string script = inputs + "/in.kill_restart";
  const auto whole = bplbm_test::run_bplbm("kill_whole", script);
  ASSERT_EQ(whole.status, 0) << bplbm_test::tail(whole.text);
  const auto reference = bplbm_test::numbers_after(whole.text, "final x");
  ASSERT_EQ(reference.size(), 5u) << bplbm_test::tail(whole.text);

  const std::string dir = bplbm_test::fresh_workdir("kill_run");
  ASSERT_FALSE(dir.empty());
  const std::string launch = "cd '" + dir + "' && { '" + BPLBM_BINARY + "' -in '" + script +
                             "' -log none > screen.txt 2>&1 & echo $! > pid; }";
  ASSERT_EQ(std::system(launch.c_str()), 0);
  // Kill it once a restart file past the middle of the run is there.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!exists(dir + "/settle.2000.restart") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_EQ(std::system(("kill -9 $(cat '" + dir + "/pid') 2>/dev/null; sleep 0.2").c_str()), 0);
  ASSERT_EQ(bplbm_test::read_text(dir + "/screen.txt").find("final x"), std::string::npos)
      << "the run ended before it was killed: nothing was tested";
  int problems = pvd_problems(dir, "post/fluid.pvd");

  double worst = NAN;
  long resumed_from = -1;
  for (long step : restart_steps(dir)) {
    if (!exists(dir + "/lbm_fluid_" + std::to_string(step) + ".chk")) continue;
    const auto rerun = bplbm_test::run_bplbm(
        "kill_run", script,
        {{"phase", "2"}, {"file", "settle." + std::to_string(step) + ".restart"}}, 1, true);
    if (rerun.status != 0) continue;  // a restart file cut by the kill: take the one before
    const auto final = bplbm_test::numbers_after(rerun.text, "final x");
    ASSERT_EQ(final.size(), 5u) << bplbm_test::tail(rerun.text);
    worst = bplbm_test::max_relative_difference(final, reference);
    resumed_from = step;
    break;
  }
  ASSERT_GE(resumed_from, 2000) << "no usable restart file after the kill";
  EXPECT_EQ(worst, 0.0);
  problems += pvd_problems(dir, "post/fluid.pvd");
  EXPECT_TRUE(bplbm::report_absolute(
      "sigkill_restart", "max_rel_difference", worst, 0.0, 0.0, clock.seconds(),
      bplbm::JsonLine()
          .add("resumed_from_step", double(resumed_from))
          .add("source",
               "settling disc, restart every 500 of 4000 steps, SIGKILL after step "
               "2000, read_restart of the newest complete restart file")
          .add("command", "ctest -R fix_lb_imb_reliability")));
  EXPECT_TRUE(bplbm::report_absolute(
      "pvd_valid_after_kill", "problems", double(problems), 0.0, 0.0, clock.seconds(),
      bplbm::JsonLine()
          .add("source",
               "post/fluid.pvd after SIGKILL and after the restarted run: whole XML, "
               "every listed file present")
          .add("command", "ctest -R fix_lb_imb_reliability")));
}

// Bad input on 1 and 2 ranks: each run must fail with an ERROR line holding `message`, without a
// crash; returns the number of (case, rank count) runs that did.
struct BadInput {
  std::string script;  // in tests/fix/bad
  bplbm_test::Vars vars;
  std::string message;
};

int stopped_with_message(const std::string& key, const std::vector<BadInput>& inputs) {
  const std::string bad = inputs_dir_bad();
  int good = 0, k = 0;
  for (const BadInput& in : inputs)
    for (int ranks : {1, 2}) {
      bplbm_test::Vars vars = in.vars;
      vars.push_back({"dir", bad});
      const auto run =
          bplbm_test::run_bplbm(key + std::to_string(k++), bad + "/" + in.script, vars, ranks);
      const bool ok = run.status != 0 && run.text.find("ERROR") != std::string::npos &&
                      run.text.find(in.message) != std::string::npos &&
                      run.text.find("Segmentation") == std::string::npos;
      EXPECT_TRUE(ok) << in.script << " on " << ranks << " rank(s), expected '" << in.message
                      << "':\n"
                      << bplbm_test::tail(run.text);
      good += ok;
    }
  return good;
}

void report_bad_inputs(const std::string& key, const std::vector<BadInput>& inputs,
                       const std::string& what) {
  bplbm::Stopwatch clock;
  const int runs = 2 * int(inputs.size());
  const int good = stopped_with_message(key, inputs);
  EXPECT_TRUE(bplbm::report_absolute(
      key, "runs_without_the_error", double(runs - good), 0.0, 0.0, clock.seconds(),
      bplbm::JsonLine()
          .add("runs", runs)
          .add("source", what + "; 1 and 2 ranks: an ERROR line naming the problem, no crash")
          .add("command", "ctest -R fix_lb_imb_reliability")));
}

TEST(FixLbImbReliability, ADeletedSourceRegionIsAnError) {
  report_bad_inputs("region_delete_error",
                    {{"region_deleted.in", {}, "source region hole no longer exists"}},
                    "region delete of a source region between two runs");
}

TEST(FixLbImbReliability, CoincidentGrainsAreAnError) {
  report_bad_inputs("coincident_grains_error",
                    {{"coincident_grains.in", {}, "are 0 apart, at the same position"}},
                    "two bonded grains at one position (pair_style bpm/contact)");
}

// A full file system: a 64 kB tmpfs filled to the last byte (needs root and mount; without them
// only the two other cases run, and the JSON line says so).
std::string full_file_system() {
  const std::string dir = std::string(BPLBM_WORKDIR) + "/full_fs/mnt";
  const std::string cmd = "umount '" + dir + "' 2>/dev/null; rm -rf '" + dir + "' && mkdir -p '" +
                          dir + "' && mount -t tmpfs -o size=64k tmpfs '" + dir +
                          "' 2>/dev/null && (dd if=/dev/zero of='" + dir +
                          "/filler' bs=4k 2>/dev/null; true)";
  return std::system(cmd.c_str()) == 0 ? dir : std::string();
}

TEST(FixLbImbReliability, UnwritableOutputIsAnError) {
  std::vector<BadInput> inputs = {
      {"vtk_not_a_directory.in", {}, "cannot use VTK output directory 'notadir': not a directory"},
      {"checkpoint_unwritable.in", {}, "checkpoint failed: cannot create"}};
  const std::string full = full_file_system();
  if (!full.empty())
    inputs.push_back({"vtk_full_disk.in", {{"full", full}}, "No space left on device"});
  report_bad_inputs(
      "readonly_output_error", inputs,
      std::string("VTK directory that is a file, checkpoint into a missing directory") +
          (full.empty() ? " (no tmpfs mount here: full disk not tried)"
                        : ", VTK output into a full file system"));
  if (!full.empty()) {
    EXPECT_EQ(std::system(("umount '" + full + "'").c_str()), 0);
  }
}

// Numbers that strtod/atof-based readers take as something else, each in fix lb/imb's dx.
TEST(FixLbImbReliability, NumbersAreReadWholeAndFinite) {
  const std::string fluid = " nu 1.0e-6 rho 1000 dt_lb 1.0e-3";
  std::vector<BadInput> inputs;
  for (const char* token : {"1-e4", "1.0e-4e3", "1e-4x", "0x1p-13", "abc"})
    inputs.push_back({"args.in",
                      {{"args", std::string("dx ") + token + fluid}},
                      std::string("dx = ") + token + " is not a number"});
  for (const char* token : {"nan", "inf"})
    inputs.push_back({"args.in",
                      {{"args", std::string("dx ") + token + fluid}},
                      std::string("dx = ") + token + " is not finite"});
  inputs.push_back({"args.in", {{"args", "dx 1e-400" + fluid}}, "is out of the range"});
  inputs.push_back({"args.in",
                    {{"args", "dx 1.0e-4" + fluid + " guard 4294967297"}},
                    "guard N = 4294967297 does not fit in an int"});
  inputs.push_back({"args.in", {{"args", "dx 1.0e-12" + fluid}}, "more than 1073741824"});
  report_bad_inputs("number_parsing", inputs,
                    "malformed, non-finite, out-of-range numbers and counts in fix lb/imb");
}

}  // namespace
