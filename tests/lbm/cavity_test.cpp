// Lid-driven cavity, 2D, Re = 100 and 1000 at 128^2: u on the vertical centre line against
// Ghia, Ghia & Shin (1982), Table I; error as a fraction of the lid speed.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "lbm/lbm.hpp"
#include "validation_result.hpp"

namespace {

using lbm::BoundaryType;
using lbm::Face;

// Ghia, Ghia & Shin (1982), u along x = 0.5 (interior points; y = 0 and 1 are the walls).
const std::vector<double> ghia_y{0.9766, 0.9688, 0.9609, 0.9531, 0.8516, 0.7344, 0.6172, 0.5,
                                 0.4531, 0.2813, 0.1719, 0.1016, 0.0703, 0.0625, 0.0547};
const std::vector<double> ghia_u100{0.84123, 0.78871,  0.73722,  0.68717,  0.23151,
                                    0.00332, -0.13641, -0.20581, -0.2109,  -0.15662,
                                    -0.1015, -0.06434, -0.04775, -0.04192, -0.03717};
const std::vector<double> ghia_u1000{0.65928,  0.57492, 0.51117, 0.46604,  0.33304,
                                     0.18719,  0.05702, -0.0608, -0.10648, -0.27805,
                                     -0.38289, -0.2973, -0.2222, -0.20196, -0.18109};

// Max |u/U - u_Ghia| over the centre-line points after the flow has become steady.
double cavity_error(double reynolds, const std::vector<double>& reference, long& steps) {
  const int n = 128;
  const double lid = 0.1;
  lbm::FluidConfig c;
  c.collision = lbm::CollisionModel::trt;
  c.tau = 0.5 + 3 * lid * n / reynolds;  // nu = U L / Re, L = n (walls half a cell outside)
  lbm::Solver<lbm::D2Q9> s({n, n, 1}, c);
  for (Face f : {Face::xlo, Face::xhi, Face::ylo}) s.set_face(f, BoundaryType::wall);
  s.set_face(Face::yhi, BoundaryType::wall, {lid, 0, 0});
  // u / U on the centre line x = 0.5 (between cells n/2 - 1 and n/2), linear in y between
  // cell centres y_j = (j + 1/2) / n.
  auto centre_line = [&](double y) {
    const double j = y * n - 0.5;
    const int j0 = std::min(std::max(int(std::floor(j)), 0), n - 2);
    const double w = j - j0;
    auto u = [&](int jj) {
      return 0.5 * (s.velocity(n / 2 - 1, jj)[0] + s.velocity(n / 2, jj)[0]);
    };
    return ((1 - w) * u(j0) + w * u(j0 + 1)) / lid;
  };
  std::vector<double> last(ghia_y.size(), 0.0);
  steps = 0;
  const long chunk = 2000, max_steps = 400000;
  while (steps < max_steps) {
    s.run(chunk);
    steps += chunk;
    double change = 0;
    for (std::size_t i = 0; i < ghia_y.size(); ++i) {
      const double u = centre_line(ghia_y[i]);
      change = std::max(change, std::fabs(u - last[i]));
      last[i] = u;
    }
    if (change < 1e-5) break;  // centre line steady to 1e-5 U per chunk
  }
  double error = 0;
  for (std::size_t i = 0; i < ghia_y.size(); ++i)
    error = std::max(error, std::fabs(last[i] - reference[i]));
  return error;
}

void cavity_case(const char* key, double reynolds, const std::vector<double>& reference) {
  bplbm::Stopwatch clock;
  long steps;
  const double error = cavity_error(reynolds, reference, steps);
  EXPECT_TRUE(bplbm::report_absolute(
      key, "max_centreline_u_error_over_lid_speed", error, 0, 0.02, clock.seconds(),
      bplbm::JsonLine()
          .add("source", "Ghia, Ghia & Shin 1982, Table I")
          .add("lattice", "D2Q9 TRT, half-way bounce-back walls, lid speed 0.1")
          .add("resolution", 128)
          .add("reynolds", reynolds)
          .add("steps", steps)));
}

TEST(Cavity, Re100MatchesGhia) {
  cavity_case("cavity_re100_ghia", 100, ghia_u100);
}
TEST(Cavity, Re1000MatchesGhia) {
  cavity_case("cavity_re1000_ghia", 1000, ghia_u1000);
}

}  // namespace
