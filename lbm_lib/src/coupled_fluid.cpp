#include "lbm/coupled_fluid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "lbm/lattice.hpp"
#include "lbm/mpi/distributed_solver.hpp"

namespace lbm {
namespace {

template <class L>
class CoupledFluidOn final : public CoupledFluid {
 public:
  CoupledFluidOn(const CoupledFluidSetup& setup, const mpi::Communicator& comm,
                 const mpi::Decomposition& decomposition)
      : fluid_(comm, decomposition, setup.fluid), imb_(init_faces(setup), setup.weighting) {
    solver().initialize_uniform(setup.initial_density, setup.initial_velocity);
    if (!std::isfinite(setup.remap_tolerance))
      throw std::invalid_argument("lbm::CoupledFluid: remap_tolerance = " +
                                  std::to_string(setup.remap_tolerance) + " must be finite");
    imb_.set_remap_tolerance(setup.remap_tolerance);
    imb_.set_remap_decision(
        [this](bool mine) { return fluid_.communicator().sum(mine ? 1.0 : 0.0) > 0.0; });
    solver().add_sweep([this](Block<L>& block) { apply_sources(block); });  // after the IMB sweep
  }

  const char* lattice_name() const override { return L::name; }
  long time_step() const override { return fluid_.time_step(); }
  void step() override { fluid_.run(1); }

  void set_particles(std::vector<imb::Particle> particles) override {
    imb_.set_particles(std::move(particles));
  }
  const std::vector<imb::ParticleLoad>& loads() const override { return imb_.loads(); }
  std::size_t covered_cells() const override { return imb_.covered_cells(); }
  int mapped_particles() const override { return imb_.mapped_particles(); }
  bool refreshed_only() const override { return imb_.refreshed_only(); }

  void set_sources(std::vector<FluidSource> sources) override {
    const Box box = owned_box();
    for (const auto& s : sources)
      for (const auto& c : s.cells)
        for (int a = 0; a < 3; ++a)
          if (c[a] < box.lo[a] || c[a] >= box.hi[a])
            throw std::invalid_argument("lbm::CoupledFluid: source cell (" + std::to_string(c[0]) +
                                        ", " + std::to_string(c[1]) + ", " + std::to_string(c[2]) +
                                        ") is not owned by this rank");
    sources_ = std::move(sources);
    mass_added_.resize(sources_.size(), 0.0);
  }
  void set_source_value(int s, double value) override {
    auto& source = sources_.at(s);
    (source.kind == FluidSource::Kind::pressure ? source.density : source.mass_rate) = value;
  }
  double source_mass_added(int s) const override {
    return fluid_.communicator().sum(mass_added_.at(s));
  }
  double source_mean_density(int s) const override {
    const auto& source = sources_.at(s);
    double sum = 0;
    for (const auto& c : source.cells) sum += density(c);
    const double total = fluid_.communicator().sum(sum);
    return source.total_cells > 0 ? total / double(source.total_cells) : 0.0;
  }

  double mass() const override { return fluid_.mass(); }
  double boundary_outflow() const override { return fluid_.boundary_outflow(); }
  double max_speed() const override { return fluid_.max_velocity(); }
  std::array<double, 3> momentum() const override { return fluid_.momentum(); }
  double check_stability() const override {
    std::string failure;
    double fastest = 0;
    try {
      fastest = fluid_.solver().check_stability();
    } catch (const InstabilityError& e) {
      failure = e.what();
    }
    fluid_.communicator().throw_if_any_failed(failure);
    return fluid_.communicator().max(fastest);
  }
  void set_timing(bool on) override { solver().set_timing(on); }
  StepTimes step_times() const override {
    const auto& t = fluid_.solver().step_times();
    StepTimes out;
    out.halo_and_boundaries = t.halo_and_boundaries;
    out.bulk = t.bulk;
    if (t.sweeps.size() == 2) {  // the IMB sweep, then the sources (constructor)
      out.immersed_boundary = t.sweeps[0];
      out.sources = t.sweeps[1];
    }
    return out;
  }
  void reset_step_times() override { solver().reset_step_times(); }
  void set_body_force(const std::array<double, 3>& force) override {
    solver().set_body_force(force);
    imb_.follow_features();
  }

  Box owned_box() const override {
    return fluid_.decomposition().box(fluid_.communicator().rank());
  }
  double density(const std::array<int, 3>& cell) const override {
    const auto local = to_local(cell);
    return fluid_.solver().density(local[0], local[1], local[2]);
  }
  std::array<double, 3> velocity(const std::array<int, 3>& cell) const override {
    const auto local = to_local(cell);
    return fluid_.solver().velocity(local[0], local[1], local[2]);
  }

  // The solver's fields, with the grains' solid fraction (IMB coverage, capped at 1) added to
  // the obstacle cells' in "solid_fraction".
  std::vector<io::FieldView> output_fields() override {
    std::vector<io::FieldView> fields = fluid_.output_fields();
    const auto& block = fluid_.solver().block();
    const auto& n = block.extent();
    const auto& offset = block.offset();
    for (io::FieldView& field : fields) {
      if (field.name != "solid_fraction") continue;
      solid_fraction_.assign(field.components[0],
                             field.components[0] + std::size_t(n[0]) * n[1] * n[2]);
      for (const imb::CoveredCell& covered : imb_.coverage().cells()) {
        long x[3];
        bool owned = true;
        for (int a = 0; a < 3; ++a) {
          x[a] = covered.cell[a] - offset[a];
          owned = owned && x[a] >= 0 && x[a] < n[a];
        }
        if (!owned) continue;
        double& eps = solid_fraction_[std::size_t((x[2] * n[1] + x[1]) * n[0] + x[0])];
        eps = std::min(1.0, eps + covered.fraction);
      }
      field.components[0] = solid_fraction_.data();
    }
    return fields;
  }
  void checkpoint(const std::string& path, const io::UnitParameters& units) const override {
    fluid_.checkpoint(path, units);
  }
  long restore(const std::string& path, const io::UnitParameters& units) override {
    return fluid_.restore(path, units);
  }

 private:
  Solver<L>& solver() { return fluid_.solver(); }

  // Sets the faces before the IMB reads them (it maps periodic images along periodic faces).
  Solver<L>& init_faces(const CoupledFluidSetup& setup) {
    validate(setup.faces, L::D);
    for (int f = 0; f < 6; ++f) solver().set_face(Face(f), setup.faces[f]);
    return solver();
  }

  std::array<int, 3> to_local(const std::array<int, 3>& cell) const {
    const auto& offset = fluid_.solver().block().offset();
    return {int(cell[0] - offset[0]), int(cell[1] - offset[1]), int(cell[2] - offset[2])};
  }

  // Runs after the collide-stream sweep, on the new (dst) populations of the source cells.
  void apply_sources(Block<L>& block) {
    for (std::size_t k = 0; k < sources_.size(); ++k) {
      const FluidSource& source = sources_[k];
      double added = 0;
      if (source.kind == FluidSource::Kind::pressure) {
        for (const auto& c : source.cells) added += hold_density(block, c, source.density);
      } else if (source.total_cells > 0) {
        const double per_cell = source.mass_rate / double(source.total_cells);
        for (const auto& c : source.cells) add_mass(block, c, per_cell);
        added = per_cell * double(source.cells.size());
      }
      mass_added_[k] += added;
    }
  }

  // Resets a cell to the equilibrium of density `rho` at its current velocity; returns the mass
  // added. A Dirichlet density node, as a pressure boundary on an interior cell set.
  double hold_density(Block<L>& block, const std::array<int, 3>& cell, double rho) {
    const auto local = to_local(cell);
    const Index i = block.index(local[0], local[1], local[2]);
    double f[L::Q], rho_old, j[3], u[3], feq[L::Q];
    for (int q = 0; q < L::Q; ++q) f[q] = block.dst(q)[i];
    cell::moments<L>(f, rho_old, j);
    for (int a = 0; a < 3; ++a) u[a] = j[a] / rho_old;
    cell::equilibrium<L>(rho, u, feq);
    for (int q = 0; q < L::Q; ++q) block.dst(q)[i] = feq[q];
    return rho - rho_old;
  }

  // Adds mass `dm` to a cell isotropically (w_q dm per population: no momentum).
  void add_mass(Block<L>& block, const std::array<int, 3>& cell, double dm) {
    const auto local = to_local(cell);
    const Index i = block.index(local[0], local[1], local[2]);
    for (int q = 0; q < L::Q; ++q) block.dst(q)[i] += L::w[q] * dm;
  }

  mpi::DistributedSolver<L> fluid_;
  imb::ImmersedBoundary<L> imb_;
  std::vector<double> solid_fraction_;  // output buffer
  std::vector<FluidSource> sources_;
  std::vector<double> mass_added_;
};

}  // namespace

std::unique_ptr<CoupledFluid> make_coupled_fluid(const CoupledFluidSetup& setup,
                                                 const mpi::Communicator& comm,
                                                 const mpi::Decomposition& decomposition) {
  if (setup.dimension == 2)
    return std::make_unique<CoupledFluidOn<D2Q9>>(setup, comm, decomposition);
  if (setup.dimension == 3)
    return std::make_unique<CoupledFluidOn<D3Q19>>(setup, comm, decomposition);
  throw std::invalid_argument("lbm::make_coupled_fluid: dimension = " +
                              std::to_string(setup.dimension) + " must be 2 or 3");
}

}  // namespace lbm
