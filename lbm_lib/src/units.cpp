#include "lbm/units.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace lbm {
namespace {

constexpr double cs2 = 1.0 / 3.0;

void require_positive(const char* name, double value) {
  if (!(value > 0) || !std::isfinite(value)) {
    std::ostringstream s;
    s << "lbm::Units: " << name << " = " << value << " must be a positive finite number";
    throw std::invalid_argument(s.str());
  }
}

void require_stable_tau(double tau, const char* how) {
  if (!(tau > 0.5)) {
    std::ostringstream s;
    s << "lbm::Units: lattice tau = " << tau << " (" << how
      << ") must be > 0.5; use a smaller dt or a larger dx";
    throw std::invalid_argument(s.str());
  }
}

}  // namespace

Units Units::from_time_step(double dx, double nu, double rho, double dt) {
  require_positive("dx", dx);
  require_positive("nu", nu);
  require_positive("rho", rho);
  require_positive("dt", dt);
  const double tau = 0.5 + nu * dt / (cs2 * dx * dx);  // nu_lattice = cs2 (tau - 1/2)
  require_stable_tau(tau, "from dt");
  return Units(dx, nu, rho, dt, tau);
}

Units Units::from_tau(double dx, double nu, double rho, double tau) {
  require_positive("dx", dx);
  require_positive("nu", nu);
  require_positive("rho", rho);
  require_stable_tau(tau, "given");
  const double dt = cs2 * (tau - 0.5) * dx * dx / nu;
  return Units(dx, nu, rho, dt, tau);
}

double Units::force_factor(int dimension) const {
  if (dimension != 2 && dimension != 3)
    throw std::invalid_argument("lbm::Units::force_factor: dimension " + std::to_string(dimension) +
                                " must be 2 or 3");
  return rho_ * std::pow(dx_, dimension + 1) / (dt_ * dt_);
}

double Units::to_lattice_density(double p) const {
  return 1.0 + to_lattice_pressure(p) / cs2;
}

double Units::pressure_of_lattice_density(double rho) const {
  return cs2 * (rho - 1.0) * pressure_factor();
}

double Units::mach(double speed) const {
  return to_lattice_velocity(speed) / std::sqrt(cs2);
}

std::vector<std::string> Units::warnings(double speed, double tau_edge) const {
  std::vector<std::string> out;
  const double ma = mach(speed);
  if (ma > 0.1) {
    std::ostringstream s;
    s << "Mach number " << ma << " > 0.1 for speed " << speed
      << " m/s: compressibility errors grow as Ma^2; reduce dt";
    out.push_back(s.str());
  }
  if (tau_ < tau_edge) {
    std::ostringstream s;
    s << "tau = " << tau_ << " is below " << tau_edge
      << ", where the lid-driven cavity benchmark (bench/stability) of this collision model became "
      << "unstable: expect instability at high Reynolds numbers; use TRT or LES, or a larger dt "
      << "/ smaller dx";
    out.push_back(s.str());
  }
  return out;
}

std::string Units::summary(double speed, double length, double tau_edge) const {
  std::ostringstream s;
  s << "lattice units: dx = " << dx_ << " m, dt = " << dt_ << " s, tau = " << tau_
    << ", nu_lattice = " << lattice_viscosity() << "\n"
    << "  speed " << speed << " m/s -> " << to_lattice_velocity(speed)
    << " lattice, Ma = " << mach(speed) << ", Re = " << reynolds(speed, length) << " (length "
    << length << " m)\n";
  for (const std::string& w : warnings(speed, tau_edge)) s << "  warning: " << w << "\n";
  return s.str();
}

}  // namespace lbm
