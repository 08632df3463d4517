// A Solver (lbm/solver.hpp) on one block of a Decomposition: the rank's block, the halo
// exchange as its ghost fill, reductions over all ranks, decomposition-independent
// checkpoints and VTK output. One rank runs the same code (its halo exchange wraps periodic
// axes locally and makes no MPI call).
#ifndef LBM_MPI_DISTRIBUTED_SOLVER_HPP
#define LBM_MPI_DISTRIBUTED_SOLVER_HPP

#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "lbm/io/checkpoint.hpp"
#include "lbm/io/field_view.hpp"
#include "lbm/mpi/communicator.hpp"
#include "lbm/mpi/decomposition.hpp"
#include "lbm/mpi/halo_exchange.hpp"
#include "lbm/solver.hpp"

namespace lbm::mpi {

template <class L, class T = double>
class DistributedSolver {
 public:
  DistributedSolver(const Communicator& comm, const Decomposition& decomposition,
                    const FluidConfig& config)
      : comm_(comm), decomposition_(decomposition) {
    if (decomposition.ranks() != comm.size())
      throw std::invalid_argument("DistributedSolver: decomposition has " +
                                  std::to_string(decomposition.ranks()) + " blocks for " +
                                  std::to_string(comm.size()) + " ranks");
    solver_ = std::make_unique<Solver<L, T>>(decomposition.global_size(), config,
                                             decomposition.box(comm.rank()));
    auto halo = std::make_unique<HaloExchange<L, T>>(comm, decomposition, solver_->block());
    halo_ = halo.get();
    solver_->set_ghost_fill(std::move(halo));
  }

  Solver<L, T>& solver() { return *solver_; }
  const Solver<L, T>& solver() const { return *solver_; }
  const HaloExchange<L, T>& halo() const { return *halo_; }
  HaloExchange<L, T>& halo() { return *halo_; }
  const Communicator& communicator() const { return comm_; }
  const Decomposition& decomposition() const { return decomposition_; }

  // The time step, continued from a checkpoint after restore().
  long time_step() const { return first_step_ + solver_->time_step(); }
  void run(long steps) { solver_->run(steps); }

  // --- reductions over all ranks (collective) ------------------------------------------------
  double mass() const { return comm_.sum(solver_->mass()); }
  double boundary_outflow() const { return comm_.sum(solver_->boundary_outflow()); }
  std::array<double, 3> momentum() const {
    const auto p = solver_->momentum();
    std::vector<double> sums(p.begin(), p.end());
    comm_.sum_in_place(sums);
    return {sums[0], sums[1], sums[2]};
  }
  // Largest |u| over the non-solid cells of all ranks.
  double max_velocity() const {
    const auto& block = solver_->block();
    double local = 0;
    for (int z = 0; z < block.nz(); ++z)
      for (int y = 0; y < block.ny(); ++y)
        for (int x = 0; x < block.nx(); ++x) {
          if (block.flag(x, y, z) == solid) continue;
          const auto u = solver_->velocity(x, y, z);
          local = std::max(local, std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]));
        }
    return comm_.max(local);
  }

  // --- checkpoint/restart (collective) -------------------------------------------------------
  // `units.tau` is taken from the solver's configuration.
  void checkpoint(const std::string& path, io::UnitParameters units = {}) const {
    const auto& block = solver_->block();
    auto populations = view<const T>(block);
    populations.flags = block.flags() + block.index(0, 0, 0);
    populations.stateless = solid;
    io::write_checkpoint<T>(comm_, path, decomposition_, header(time_step(), units), populations);
  }
  // Loads the populations of a checkpoint written on any decomposition; returns its step.
  long restore(const std::string& path, io::UnitParameters units = {}) {
    const auto stored = solver_->modify_populations([&](Block<L, T>& block) {
      return io::read_checkpoint<T>(comm_, path, decomposition_, header(0, units), view<T>(block));
    });
    first_step_ = stored.step - solver_->time_step();
    return stored.step;
  }

  // --- output --------------------------------------------------------------------------------
  // Density, pressure, velocity and solid fraction of the owned cells, refreshed by each call
  // and valid until the next (views into this object).
  std::vector<io::FieldView> output_fields() {
    solver_->fields(rho_lattice_, u_lattice_);
    const auto& block = solver_->block();
    const std::size_t n = rho_lattice_.size();
    density_.assign(rho_lattice_.begin(), rho_lattice_.end());
    velocity_.assign(u_lattice_.begin(), u_lattice_.end());
    pressure_.resize(n);
    solid_.resize(n);
    std::size_t c = 0;
    for (int z = 0; z < block.nz(); ++z)
      for (int y = 0; y < block.ny(); ++y)
        for (int x = 0; x < block.nx(); ++x, ++c) {
          pressure_[c] = L::cs2 * (density_[c] - solver_->config().rho0);  // p = cs2 (rho - rho0)
          solid_[c] = block.flag(x, y, z) == solid ? 1.0 : 0.0;
        }
    io::FieldView velocity =
        io::vector_field("velocity", {&velocity_[0], &velocity_[1], &velocity_[2]});
    velocity.stride_x = 3;  // interleaved, as Solver::fields() gives it
    return {io::scalar_field("density", density_.data()),
            io::scalar_field("pressure", pressure_.data()), velocity,
            io::scalar_field("solid_fraction", solid_.data())};
  }

 private:
  io::CheckpointHeader header(long step, io::UnitParameters units) const {
    io::CheckpointHeader h;
    h.lattice = L::name;
    h.q = L::Q;
    h.real_size = sizeof(T);
    h.global_size = decomposition_.global_size();
    h.step = step;
    units.tau = solver_->config().tau;
    h.units = units;
    return h;
  }
  // The current populations (Block::src) of the owned cells.
  template <class U, class B>
  static io::PopulationView<U> view(B& block) {
    static_assert(L::Q <= io::PopulationView<U>::max_q, "a checkpoint holds up to 27 populations");
    io::PopulationView<U> v;
    for (int q = 0; q < L::Q; ++q) v.first[q] = block.src(q) + block.index(0, 0, 0);
    v.stride_y = block.stride(1);
    v.stride_z = block.stride(2);
    return v;
  }

  Communicator comm_;
  Decomposition decomposition_;
  std::unique_ptr<Solver<L, T>> solver_;
  HaloExchange<L, T>* halo_ = nullptr;  // owned by the solver
  long first_step_ = 0;
  std::vector<T> rho_lattice_, u_lattice_;
  std::vector<double> density_, velocity_, pressure_, solid_;
};

}  // namespace lbm::mpi

#endif
