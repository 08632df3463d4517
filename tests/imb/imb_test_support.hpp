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

// Dimensionless Stokes drag F / (mu U) per unit length of the square array of cylinders at
// solid fraction c (Sangani & Acrivos 1982), unit cell of `cells` lattice cells, U the
// superficial velocity; `config` gives tau and the collision model. The flow is driven by a body
// force density g on the fluid in place of a mean pressure gradient G = g; the drag of the
// pressure-driven problem is the IMB force plus the part of the mean gradient that acts on the
// particle's volume, F = F_imb + g A_solid (then F = g L^2 at steady state).
struct ArrayDrag {
  double drag;
  long steps;
};

inline ArrayDrag square_array_drag(double c, int cells, lbm::FluidConfig config,
                                   lbm::imb::Weighting weighting, double drag_estimate) {
  const double mu = config.viscosity();
  const double u_target = 2e-4;  // Re = U D / nu << 1
  config.force = {u_target * drag_estimate * mu / (double(cells) * cells), 0, 0};
  lbm::Solver<lbm::D2Q9> fluid({cells, cells, 1}, config);
  lbm::imb::ImmersedBoundary<lbm::D2Q9> imb(fluid, weighting);
  const double radius = cells * std::sqrt(c / pi);
  imb.set_particles({particle(1, {0.5 * cells - 0.5, 0.5 * cells - 0.5, 0}, radius)});
  const long steps = run_to_steady(
      fluid, [&] { return fluid.momentum()[0]; }, 500, 2e-6, 200000);
  const double u_superficial = fluid.momentum()[0] / (double(cells) * cells);
  double solid_area = 0.0;
  for (const auto& cell : imb.coverage().cells()) solid_area += cell.fraction;
  return {(imb.loads()[0].force[0] + config.force[0] * solid_area) / (mu * u_superficial), steps};
}

}  // namespace imb_test

#endif
