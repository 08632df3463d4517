// Conversion between physical (SI) and lattice units. Input: the physical cell size dx, the
// kinematic viscosity nu and the density rho, and either the time step dt or the lattice
// relaxation time tau (nu_lattice = cs2 (tau - 1/2), cs2 = 1/3). Lattice units have
// dx = dt = rho = 1, so every conversion factor is a product of powers of dx, dt and rho.
#ifndef LBM_UNITS_HPP
#define LBM_UNITS_HPP

#include <string>
#include <vector>

namespace lbm {

class Units {
 public:
  static Units from_time_step(double dx, double nu, double rho, double dt);
  static Units from_tau(double dx, double nu, double rho, double tau);

  double dx() const { return dx_; }
  double dt() const { return dt_; }
  double rho() const { return rho_; }
  double nu() const { return nu_; }
  double tau() const { return tau_; }
  double lattice_viscosity() const { return nu_ * dt_ / (dx_ * dx_); }

  // Physical value = lattice value * factor.
  double velocity_factor() const { return dx_ / dt_; }
  double acceleration_factor() const { return dx_ / (dt_ * dt_); }
  double force_density_factor() const { return rho_ * dx_ / (dt_ * dt_); }   // N/m^3
  double force_factor(int dimension = 3) const;                              // N (2D: N/m)
  double pressure_factor() const { return rho_ * dx_ * dx_ / (dt_ * dt_); }  // Pa
  double density_factor() const { return rho_; }

  double to_lattice_velocity(double u) const { return u / velocity_factor(); }
  double to_lattice_acceleration(double g) const { return g / acceleration_factor(); }
  double to_lattice_force_density(double f) const { return f / force_density_factor(); }
  double to_lattice_pressure(double p) const { return p / pressure_factor(); }

  // Pressure relative to the reference <-> lattice density: p = cs2 (rho - rho0), rho0 = 1.
  double to_lattice_density(double p) const;
  double pressure_of_lattice_density(double rho) const;

  // Mach number u_lattice / cs of a physical speed, and Reynolds number U L / nu.
  double mach(double speed) const;
  double reynolds(double speed, double length) const { return speed * length / nu_; }

  // The smallest tau at which the lid-driven cavity of bench/stability stayed stable (128^2, lid
  // Ma 0.17, 4e4 steps; BENCHMARKS.md, "Stability envelope"): BGK 0.5206, TRT 0.5119, with
  // Smagorinsky LES (Cs 0.1) 0.5046 at worst.
  static double stable_tau_edge(bool trt, bool les) { return les ? 0.505 : trt ? 0.512 : 0.521; }
  // Warnings for a run with characteristic speed `speed`: Ma > 0.1, and tau below `tau_edge`
  // (stable_tau_edge of the collision model).
  std::vector<std::string> warnings(double speed, double tau_edge) const;
  // Multi-line summary: dx, dt, tau, lattice nu, Ma and Re for (speed, length), warnings.
  std::string summary(double speed, double length, double tau_edge) const;

 private:
  Units(double dx, double nu, double rho, double dt, double tau)
      : dx_(dx), nu_(nu), rho_(rho), dt_(dt), tau_(tau) {}
  double dx_, nu_, rho_, dt_, tau_;
};

}  // namespace lbm

#endif
