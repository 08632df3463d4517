// Reliability regressions of fix lb/imb, each on 1 and 2 ranks: the fluid follows the gravity of
// the run (defined after the fix, removed between runs), and the guard stops a blow-up within its
// interval with the step, the cell and the violated limit in the message.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "bplbm_run.hpp"
#include "validation_result.hpp"

namespace {

const std::string inputs = BPLBM_INPUTS;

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

}  // namespace
