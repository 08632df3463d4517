// Immersed moving boundary (IMB) of Noble & Torczynski (1998) for many moving particles, as a
// sweep of lbm::Solver. Cells covered by particles are flagged `excluded`, so the bulk kernel
// skips them, and this sweep re-collides them from the source buffer with
//   f_q* = f_q + (1 - B) Omega_q^fluid + sum_n B_n Omega_q^{s,n}                  (N&T eq. 8)
//   Omega_q^{s,n} = [f_{-q} - f_{-q}^eq(rho, u)] - [f_q - f_q^eq(rho, u_s,n)]      (N&T eq. 9)
// where Omega^fluid is the core's collision (BGK or TRT, Smagorinsky, Guo forcing), B the cell's
// solid weight from its total fraction eps, B_n = B eps_n / eps its share for particle n, and
// u_s,n = v_n + omega_n x (x - x_n) the particle's surface velocity at the cell centre.
// The hydrodynamic force and torque on particle n are minus the momentum the solid term gives
// the fluid:  F_n = - sum_cells B_n sum_q Omega_q^{s,n} c_q,  T_n = - sum_cells (x - x_n) x (...)
// (Owen, Leonardi & Feng 2011, eqs. 12-13). They include the pressure and viscous parts.
//
// Use:
//   lbm::Solver<lbm::D2Q9> fluid(size, cfg);
//   lbm::imb::ImmersedBoundary<lbm::D2Q9> imb(fluid, lbm::imb::Weighting::noble_torczynski);
//   imb.set_particles(particles);   // each coupling step
//   fluid.step();                   // the sweep runs inside step()
//   for (const auto& load : imb.loads()) ...   // force/torque of that step, per particle id
#ifndef LBM_IMB_IMMERSED_BOUNDARY_HPP
#define LBM_IMB_IMMERSED_BOUNDARY_HPP

#include <array>
#include <stdexcept>
#include <vector>

#include "lbm/imb/coverage.hpp"
#include "lbm/imb/particle.hpp"
#include "lbm/solver.hpp"

namespace lbm::imb {

// How a cell's solid fraction eps becomes the weight B of the solid collision term.
enum class Weighting {
  fraction,          // B1: B = eps
  noble_torczynski,  // B2: B = eps (tau - 1/2) / ((1 - eps) + (tau - 1/2))  (N&T 1998, eq. 10)
};

template <Weighting W, class T>
inline T solid_weight(T eps, T tau) {
  if constexpr (W == Weighting::fraction) {
    return eps;
  } else {
    const T a = tau - T(0.5);
    return eps * a / ((T(1) - eps) + a);
  }
}

template <class L, class T = double>
class ImmersedBoundary {
 public:
  using SolverType = Solver<L, T>;

  // Registers the IMB sweep with `solver`, which must outlive this object's use in step().
  ImmersedBoundary(SolverType& solver, Weighting weighting) : solver_(solver) {
    dispatch_features(solver.config(), [&](auto features) {
      using F = decltype(features);
      if (weighting == Weighting::fraction)
        sweep_ = &ImmersedBoundary::template sweep<F, Weighting::fraction>;
      else
        sweep_ = &ImmersedBoundary::template sweep<F, Weighting::noble_torczynski>;
    });
    solver.add_sweep([this](SolverType&) { (this->*sweep_)(); });
  }
  ImmersedBoundary(const ImmersedBoundary&) = delete;
  ImmersedBoundary& operator=(const ImmersedBoundary&) = delete;

  // Maps the particles for the following steps: O(cells they cover). Cells of solid obstacles
  // (Solver::set_solid) and cells of other blocks are left out. Particles see the periodic
  // images along the solver's periodic faces.
  void set_particles(std::vector<Particle> particles) {
    particles_ = std::move(particles);
    Domain domain;
    for (int a = 0; a < 3; ++a) {
      domain.size[a] = solver_.block().global_size()[a];
      domain.periodic[a] = solver_.faces()[2 * a].type == BoundaryType::periodic;
    }
    coverage_.build(domain, particles_);
    Block<L, T>& block = solver_.block();
    const auto& lo = block.offset();
    std::vector<Index> previous;
    previous.swap(cell_index_);
    active_.clear();
    for (int c = 0; c < static_cast<int>(coverage_.cells().size()); ++c) {
      const auto& g = coverage_.cells()[c].cell;
      std::array<int, 3> x{};
      bool owned = true;
      for (int a = 0; a < 3; ++a) {
        x[a] = static_cast<int>(g[a] - lo[a]);
        owned = owned && x[a] >= 0 && x[a] < block.extent()[a];
      }
      if (!owned) continue;
      const Index i = block.index(x[0], x[1], x[2]);
      if (block.flags()[i] == solid) continue;
      active_.push_back(c);
      cell_index_.push_back(i);
    }
    if (cell_index_ != previous) {  // both lists are in increasing cell order
      std::uint8_t* flags = block.flags();
      for (Index i : previous) flags[i] = fluid;
      for (Index i : cell_index_) flags[i] = excluded;
      solver_.update_excluded();
    }
    loads_.assign(particles_.size(), ParticleLoad{});
    for (std::size_t p = 0; p < particles_.size(); ++p) loads_[p].id = particles_[p].id;
  }

  // Force and torque on each particle (in the order given to set_particles) from the last step.
  const std::vector<ParticleLoad>& loads() const { return loads_; }
  const Coverage<L::D>& coverage() const { return coverage_; }
  // Number of covered cells this block updates.
  std::size_t covered_cells() const { return cell_index_.size(); }

 private:
  // One step of the IMB over the covered cells: pull from src, collide, write dst, and sum the
  // particle loads.
  template <class F, Weighting W>
  void sweep() {
    constexpr int Q = L::Q;
    Block<L, T>& block = solver_.block();
    const Relaxation<T>& p = solver_.relaxation();
    Index offset[Q];
    for (int q = 0; q < Q; ++q) offset[q] = block.neighbour_offset(q);
    for (auto& load : loads_) load.force = load.torque = {0, 0, 0};
    const auto& cells = coverage_.cells();
    const auto& shares = coverage_.shares();

    for (std::size_t a = 0; a < active_.size(); ++a) {
      const CoveredCell& cc = cells[active_[a]];
      const Index i = cell_index_[a];
      T f[Q], out[Q], feq[Q];
      for (int q = 0; q < Q; ++q) out[q] = f[q] = block.src(q)[i - offset[q]];

      T rho, j[3], u[3];
      cell::moments<L>(f, rho, j);
      cell::velocity<F::forcing>(rho, j, p.force, T(1), u);
      T omega = T(1) / p.tau;
      if constexpr (F::les)
        omega = T(1) / cell::smagorinsky_tau<L>(f, rho, u, p.tau, p.smagorinsky);
      cell::relax<L, F>(out, rho, u, omega, p);  // out = f + Omega^fluid
      cell::equilibrium<L>(rho, u, feq);

      const T b_total = solid_weight<W>(T(cc.fraction), T(1) / omega);
      for (int q = 0; q < Q; ++q) out[q] = f[q] + (T(1) - b_total) * (out[q] - f[q]);
      for (int s = cc.first; s < cc.first + cc.count; ++s) {
        const CellShare& share = shares[s];
        const Particle& particle = particles_[share.particle];
        const T b = b_total * T(share.fraction / cc.fraction);
        const std::array<double, 3> us = surface_velocity(particle, share.arm);
        const T u_solid[3] = {T(us[0]), T(us[1]), T(us[2])};
        T feq_solid[Q];
        cell::equilibrium<L>(rho, u_solid, feq_solid);
        std::array<double, 3> transfer{0, 0, 0};  // momentum the solid term gives the fluid
        for (int q = 0; q < Q; ++q) {
          const T omega_s = (f[L::opp[q]] - feq[L::opp[q]]) - (f[q] - feq_solid[q]);
          out[q] += b * omega_s;
          for (int d = 0; d < 3; ++d) transfer[d] += double(b * omega_s) * L::c[q][d];
        }
        ParticleLoad& load = loads_[share.particle];
        const std::array<double, 3> moment = cross(share.arm, transfer);
        for (int d = 0; d < 3; ++d) {
          load.force[d] -= transfer[d];
          load.torque[d] -= moment[d];
        }
      }
      for (int q = 0; q < Q; ++q) block.dst(q)[i] = out[q];
    }
  }

  static std::array<double, 3> cross(const std::array<double, 3>& a,
                                     const std::array<double, 3>& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  }
  // u_s = v + omega x r, r = x - x_p.
  static std::array<double, 3> surface_velocity(const Particle& p, const std::array<double, 3>& r) {
    const std::array<double, 3> spin = cross(p.angular_velocity, r);
    return {p.velocity[0] + spin[0], p.velocity[1] + spin[1], p.velocity[2] + spin[2]};
  }

  SolverType& solver_;
  void (ImmersedBoundary::*sweep_)() = nullptr;
  std::vector<Particle> particles_;
  Coverage<L::D> coverage_;
  std::vector<int> active_;        // indices into coverage_.cells() updated by this block
  std::vector<Index> cell_index_;  // their block indices
  std::vector<ParticleLoad> loads_;
};

}  // namespace lbm::imb

#endif
