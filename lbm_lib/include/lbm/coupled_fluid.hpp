// A fluid for a particle code: the distributed lattice Boltzmann solver of one rank, fluid
// sources, and the interface a DEM coupling needs, with the lattice (D2Q9 or D3Q19) chosen at
// run time. Everything is in lattice units (dx = dt = 1, reference density 1); the caller
// converts. This is what LIGGGHTS's `fix lb/imb` drives; a C++ user can drive it the same way.
//
//   auto fluid = lbm::make_coupled_fluid(setup, comm, decomposition);
//   fluid->set_sources(...);             // optional: pressure-held or rate-fed cell sets
//   for (...) { fluid->set_particles(grains); fluid->step(); use(fluid->loads()); }
#ifndef LBM_COUPLED_FLUID_HPP
#define LBM_COUPLED_FLUID_HPP

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "lbm/boundary.hpp"
#include "lbm/imb/immersed_boundary.hpp"
#include "lbm/imb/particle.hpp"
#include "lbm/io/checkpoint.hpp"
#include "lbm/io/field_view.hpp"
#include "lbm/mpi/communicator.hpp"
#include "lbm/mpi/decomposition.hpp"
#include "lbm/solver.hpp"

namespace lbm {

// A set of cells where fluid enters (a borehole): either held at a density (`pressure`), or fed
// a mass per step spread evenly over its cells (`rate`). `cells` are this rank's owned cells
// of the set, global indices; `total_cells` counts them over all ranks.
struct FluidSource {
  enum class Kind { pressure, rate };
  Kind kind = Kind::pressure;
  std::vector<std::array<int, 3>> cells;
  long total_cells = 0;
  double density = 1.0;    // pressure: the density held, rho0 + p / cs2
  double mass_rate = 0.0;  // rate: mass added per step over the whole set
};

struct CoupledFluidSetup {
  int dimension = 3;  // 2: D2Q9, 3: D3Q19
  FluidConfig fluid;
  FaceSpecs faces;
  imb::Weighting weighting = imb::Weighting::noble_torczynski;
  // Grains whose centre and radius moved by at most this many cells since they were last mapped
  // keep their coverage (ImmersedBoundary::set_remap_tolerance): 0 skips exactly unchanged grains
  // (bitwise the same results), < 0 maps every grain at every step.
  double remap_tolerance = 0.0;
  double initial_density = 1.0;
  std::array<double, 3> initial_velocity{0, 0, 0};
};

class CoupledFluid {
 public:
  virtual ~CoupledFluid() = default;

  virtual const char* lattice_name() const = 0;
  virtual long time_step() const = 0;
  // One time step of the whole fluid (collective).
  virtual void step() = 0;

  // The particles for the following steps (lattice units, global lattice coordinates with cell
  // centres at integers; any image of a periodic particle, each particle once). Only the
  // cells this rank owns are mapped, so a particle covering several blocks is given to each.
  virtual void set_particles(std::vector<imb::Particle> particles) = 0;
  // Force and torque on each particle from the last step, in set_particles order: the part of
  // the load that comes from this rank's cells (sum over ranks for the total).
  virtual const std::vector<imb::ParticleLoad>& loads() const = 0;
  virtual std::size_t covered_cells() const = 0;
  // Particles the last set_particles mapped anew (the others kept their coverage), and whether
  // it kept every pack and refreshed only their velocities (remap_tolerance).
  virtual int mapped_particles() const = 0;
  virtual bool refreshed_only() const = 0;

  // Replaces the sources (not collective); the mass added through source s so far is kept
  // while a source s is given again. Source s's density (pressure kind) or mass rate
  // (rate kind) can be changed later with `set_source_value(s, v)`, e.g. for a pressure ramp.
  virtual void set_sources(std::vector<FluidSource> sources) = 0;
  virtual void set_source_value(int source, double value) = 0;
  // Mass added through source s since the start (collective: summed over ranks).
  virtual double source_mass_added(int source) const = 0;
  // Mean density over the cells of source s (collective).
  virtual double source_mean_density(int source) const = 0;

  // Collective reductions over non-solid cells.
  virtual double mass() const = 0;
  // Mass that has left through the velocity, pressure and outflow faces (collective): the mass
  // changes by the sources' added mass minus this.
  virtual double boundary_outflow() const = 0;
  virtual double max_speed() const = 0;
  virtual std::array<double, 3> momentum() const = 0;
  // The guard (collective): throws std::runtime_error on every rank, with the message of the
  // first rank that found a cell out of the configured bounds (Solver::check_stability: NaN,
  // density change, speed); else returns the largest speed of all ranks.
  virtual double check_stability() const = 0;
  // Changes the body force density (lattice units) for the following steps.
  virtual void set_body_force(const std::array<double, 3>& force) = 0;

  // Wall seconds of this rank's steps by part, summed while timing is on (off by default).
  struct StepTimes {
    double halo_and_boundaries = 0, bulk = 0, immersed_boundary = 0, sources = 0;
  };
  virtual void set_timing(bool on) = 0;
  virtual StepTimes step_times() const = 0;
  virtual void reset_step_times() = 0;

  // Owned cells of this rank (global index box) and the density at a global cell it owns.
  virtual Box owned_box() const = 0;
  virtual double density(const std::array<int, 3>& global_cell) const = 0;
  virtual std::array<double, 3> velocity(const std::array<int, 3>& global_cell) const = 0;

  // Output fields of the owned cells (density, pressure, velocity, solid fraction), valid
  // until the next call.
  virtual std::vector<io::FieldView> output_fields() = 0;

  // Decomposition-independent checkpoint of the populations (collective).
  virtual void checkpoint(const std::string& path, const io::UnitParameters& units) const = 0;
  // Restores a checkpoint written on any rank count; returns its time step (collective).
  virtual long restore(const std::string& path, const io::UnitParameters& units) = 0;
};

// The fluid of `comm`'s rank in `decomposition` (whose rank r is comm's rank r). Throws
// std::invalid_argument naming a bad value (tau, faces, sizes).
std::unique_ptr<CoupledFluid> make_coupled_fluid(const CoupledFluidSetup& setup,
                                                 const mpi::Communicator& comm,
                                                 const mpi::Decomposition& decomposition);

}  // namespace lbm

#endif
