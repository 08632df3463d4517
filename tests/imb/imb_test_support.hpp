// Shared set-up of the IMB tests: particles, sums of loads, steady-state runs.
#ifndef BPLBM_TESTS_IMB_SUPPORT_HPP
#define BPLBM_TESTS_IMB_SUPPORT_HPP

#include <array>
#include <cmath>
#include <functional>
#include <vector>

#include "lbm/imb/immersed_boundary.hpp"
#include "lbm/lbm.hpp"

namespace imb_test {

constexpr double pi = 3.14159265358979323846;

inline lbm::imb::Particle particle(long id, std::array<double, 3> centre, double radius,
                                   std::array<double, 3> velocity = {0, 0, 0},
                                   std::array<double, 3> angular_velocity = {0, 0, 0}) {
  lbm::imb::Particle p;
  p.id = id;
  p.centre = centre;
  p.radius = radius;
  p.velocity = velocity;
  p.angular_velocity = angular_velocity;
  return p;
}

// Runs `chunk` steps at a time until the watched quantity changes by less than `rel_change`
// of its value between chunks (or max_steps); returns the steps run.
template <class Solver>
long run_to_steady(Solver& fluid, const std::function<double()>& watched, long chunk,
                   double rel_change, long max_steps) {
  double last = watched();
  long steps = 0;
  while (steps < max_steps) {
    fluid.run(chunk);
    steps += chunk;
    const double now = watched();
    if (std::fabs(now - last) <= rel_change * std::fabs(now)) break;
    last = now;
  }
  return steps;
}

}  // namespace imb_test

#endif
