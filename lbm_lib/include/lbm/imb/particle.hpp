// A particle as the caller describes it to the immersed moving boundary at each coupling step
// (lattice units: lengths in cells, velocities in cells per step, angular velocity in radians per
// step). Discs in 2D (the z components are ignored, except angular_velocity[2]), spheres in 3D.
#ifndef LBM_IMB_PARTICLE_HPP
#define LBM_IMB_PARTICLE_HPP

#include <array>

namespace lbm::imb {

struct Particle {
  long id = 0;                               // the caller's identifier, echoed in the results
  std::array<double, 3> centre{};            // position of the centre, cell centres at integers
  double radius = 0.0;                       // > 0
  std::array<double, 3> velocity{};          // translational velocity v_p
  std::array<double, 3> angular_velocity{};  // omega_p
};

// Hydrodynamic load on one particle, exerted BY the fluid ON the particle, lattice units:
// force in mass * cells / step^2 (rho = 1 reference density), torque about the particle centre.
// In 2D both are per unit cell thickness and only torque[2] is non-zero.
struct ParticleLoad {
  long id = 0;
  std::array<double, 3> force{};
  std::array<double, 3> torque{};
};

}  // namespace lbm::imb

#endif
