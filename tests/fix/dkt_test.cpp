// Drafting-kissing-tumbling of two discs (examples/validation/dkt/in.dkt) run through bplbm: the
// three phases occur in order, and the features before the tumble (kissing time, peak settling
// speed) agree between 10 and 20 cells per diameter. No published number for this set-up could
// be found to compare with; examples/validation/dkt/README.md records the search and what the
// literature states.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "bplbm_run.hpp"
#include "validation_result.hpp"

namespace {

const std::string script = std::string(BPLBM_EXAMPLES) + "/dkt/in.dkt";
constexpr double radius = 1.0e-3;  // both discs, as in in.dkt

// IMB coupling is first order in dx, so the error at 10 cells per diameter is about twice the
// one at 20 and their difference is about the 20-cell error, <= 5% at ~20 cells per diameter
// (the IMB cases of doc/lbm_imb.md, "Validation": within 4% from 20 cells per diameter).
constexpr double resolution_tolerance = 0.05;

// The rows of in.dkt's dkt_trajectory.csv: t, x1, y1, x2, y2, vx1, vy1, vx2, vy2 (SI units).
std::vector<std::vector<double>> read_csv(const std::string& path) {
  std::vector<std::vector<double>> rows;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // column names
  while (std::getline(in, line)) {
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream words(line);
    std::vector<double> row;
    for (double v; words >> v;) row.push_back(v);
    if (row.size() == 9) rows.push_back(row);
  }
  return rows;
}

// Disc 1 is released below (leading), disc 2 above (trailing). Drafting: disc 2 still above and
// the gap closed to half its initial value; kissing: then the gap under 5% of the radius;
// tumbling: then disc 2 below disc 1. The peak settling speed is disc 2's, up to the tumble.
struct Features {
  double t_drafting = -1, t_kissing = -1, t_tumbling = -1, peak_settling_speed = 0;
  bool in_order() const {
    return t_drafting > 0 && t_kissing > t_drafting && t_tumbling > t_kissing;
  }
};

Features features_of(const std::vector<std::vector<double>>& rows) {
  auto gap = [](const std::vector<double>& row) {
    return std::hypot(row[1] - row[3], row[2] - row[4]) - 2 * radius;
  };
  Features f;
  const double initial_gap = gap(rows.front());
  for (const auto& row : rows) {
    const bool trailing_above = row[4] > row[2];
    if (f.t_drafting < 0 && trailing_above && gap(row) < 0.5 * initial_gap) f.t_drafting = row[0];
    if (f.t_drafting >= 0 && f.t_kissing < 0 && gap(row) < 0.05 * radius) f.t_kissing = row[0];
    if (f.t_kissing >= 0 && f.t_tumbling < 0 && !trailing_above) f.t_tumbling = row[0];
    if (f.t_tumbling < 0) f.peak_settling_speed = std::max(f.peak_settling_speed, -row[8]);
  }
  return f;
}

struct Result {
  Features features;
  double wall_s = 0;
};

// Runs in.dkt at lattice spacing dx (once per process) and reads its trajectory.
const Result& run_at(const std::string& dx) {
  static std::map<std::string, Result> done;
  if (auto it = done.find(dx); it != done.end()) return it->second;
  bplbm::Stopwatch clock;
  const auto run = bplbm_test::run_bplbm("dkt_dx" + dx, script, {{"dx", dx}});
  EXPECT_EQ(run.status, 0) << bplbm_test::tail(run.text);
  const auto rows = read_csv(run.dir + "/dkt_trajectory.csv");
  EXPECT_GT(rows.size(), 100u) << bplbm_test::tail(run.text);
  Result result;
  if (rows.size() > 100) result.features = features_of(rows);
  result.wall_s = clock.seconds();
  return done[dx] = result;
}

const std::string coarse = "2.0e-4";  // in.dkt's default: radius 5 cells
const std::string fine = "1.0e-4";    // radius 10 cells

TEST(FixLbImbDkt, PhasesOccurInOrder) {
  const Result& r = run_at(coarse);
  const Features& f = r.features;
  EXPECT_TRUE(bplbm::report_absolute(
      "dkt_phases", "phases_in_order", f.in_order() ? 1.0 : 0.0, 1.0, 0.0, r.wall_s,
      bplbm::JsonLine()
          .add("t_drafting", f.t_drafting)
          .add("t_kissing", f.t_kissing)
          .add("t_tumbling", f.t_tumbling)
          .add("source", "Fortes, Joseph & Lundgren 1987; 2D set-up of Glowinski et al. 2001")
          .add("resolution", "10 cells per diameter, 100 x 400 lattice, 6 s")
          .add("command", "bplbm -in examples/validation/dkt/in.dkt")))
      << "drafting " << f.t_drafting << " s, kissing " << f.t_kissing << " s, tumbling "
      << f.t_tumbling << " s";
}

// The kissing time and the trailing disc's peak settling speed come before the tumble, a
// symmetry-breaking instability whose timing is recorded but not compared.
TEST(FixLbImbDkt, KissingAndPeakSpeedAgreeBetweenResolutions) {
  const Result& c = run_at(coarse);
  const Result& f = run_at(fine);
  ASSERT_TRUE(c.features.in_order());
  ASSERT_TRUE(f.features.in_order());
  const double wall_s = c.wall_s + f.wall_s;
  const auto extra = [&] {
    return bplbm::JsonLine()
        .add("t_tumbling_10_cells", c.features.t_tumbling)
        .add("t_tumbling_20_cells", f.features.t_tumbling)
        .add("source",
             "20 cells per diameter (no published value found: examples/validation/dkt/README.md)")
        .add("resolution", "10 vs 20 cells per diameter (100 x 400, 200 x 800 lattices), 6 s")
        .add("command", "bplbm -in examples/validation/dkt/in.dkt [-var dx 1.0e-4]");
  };
  EXPECT_TRUE(bplbm::report_relative("dkt_kiss_time_resolution", "t_kissing", c.features.t_kissing,
                                     f.features.t_kissing, resolution_tolerance, wall_s, extra()));
  EXPECT_TRUE(bplbm::report_relative("dkt_vmax_resolution", "peak_settling_speed_trailing",
                                     c.features.peak_settling_speed, f.features.peak_settling_speed,
                                     resolution_tolerance, wall_s, extra()));
}

}  // namespace
