// A lattice Boltzmann fluid on one block: configuration, boundaries, time loop, macroscopic
// fields and the instability guard. One step reads like the algorithm:
//   ghost fill of src (periodic or halo exchange; x left to the sweep's seam, XSeam, where it
//   can be) -> boundary populations into src -> bulk collide-stream src -> dst over the fluid
//   spans -> extra sweeps (IMB) -> swap.
// Populations change only in a step or through the calls that say so (initialize,
// set_equilibrium, modify_populations), so the x seam knows when its images are current.
// With halo overlap (a ghost fill that sends messages, HaloOverlap) the bulk sweep is split:
//   start the ghost fill -> sweep the interior -> finish the fill -> boundaries ->
//   sweep the border -> extra sweeps -> swap,
// where interior cells read neither a ghost still in flight nor a cell the boundaries write
// (ghosts, solid cells), so both orders give bitwise the same populations.
#ifndef LBM_SOLVER_HPP
#define LBM_SOLVER_HPP

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "lbm/block.hpp"
#include "lbm/boundary.hpp"
#include "lbm/collision.hpp"
#include "lbm/halo.hpp"
#include "lbm/kernel.hpp"
#include "lbm/x_seam.hpp"

namespace lbm {

// What an extra sweep (Solver::add_sweep) pulls from: any cell's neighbours, or only those of
// excluded cells (the IMB sweep).
enum class SweepPulls { any, excluded_cells };

// Runtime choice of the fluid model, lattice units.
struct FluidConfig {
  double tau = 1.0;  // relaxation time (TRT: the viscous tau+), > 1/2
  CollisionModel collision = CollisionModel::bgk;
  double magic = 3.0 / 16.0;              // TRT Lambda
  double smagorinsky = 0.0;               // Smagorinsky Cs; 0 turns LES off
  std::array<double, 3> force{0, 0, 0};   // body force density; all zero turns forcing off
  double rho0 = 1.0;                      // reference density (p = cs2 (rho - rho0))
  int guard_interval = 1000;              // steps between instability checks; 0 = never
  double guard_max_velocity = 0.5;        // |u| above this is reported as unstable
  double guard_max_density_change = 0.5;  // |rho / rho0 - 1| above this is reported as unstable

  bool les() const { return smagorinsky > 0; }
  bool forcing() const { return force[0] != 0 || force[1] != 0 || force[2] != 0; }
  // Kinematic viscosity nu = cs2 (tau - 1/2), cs2 = 1/3 for all lattices here.
  double viscosity() const { return (tau - 0.5) / 3.0; }

  // Throws std::invalid_argument naming the bad value.
  void validate() const {
    auto fail = [](const std::string& what) {
      throw std::invalid_argument("lbm::FluidConfig: " + what);
    };
    if (!(tau > 0.5)) fail("tau = " + std::to_string(tau) + " must be > 0.5");
    if (!(magic > 0)) fail("TRT magic parameter = " + std::to_string(magic) + " must be > 0");
    if (!(smagorinsky >= 0))
      fail("Smagorinsky constant = " + std::to_string(smagorinsky) + " must be >= 0");
    if (!(rho0 > 0)) fail("rho0 = " + std::to_string(rho0) + " must be > 0");
    if (guard_interval < 0)
      fail("guard_interval = " + std::to_string(guard_interval) + " must be >= 0");
    if (!(guard_max_velocity > 0))
      fail("guard_max_velocity = " + std::to_string(guard_max_velocity) + " must be > 0");
    if (!(guard_max_density_change > 0))
      fail("guard_max_density_change = " + std::to_string(guard_max_density_change) +
           " must be > 0");
  }
};

// Calls f(Features<model, les, forcing>{}) for the feature set of `config`: the one place where
// the runtime configuration becomes a compile-time policy.
template <class Fn>
decltype(auto) dispatch_features(const FluidConfig& config, Fn&& f) {
  auto with_forcing = [&](auto model, auto les) -> decltype(auto) {
    constexpr CollisionModel M = decltype(model)::value;
    constexpr bool S = decltype(les)::value;
    if (config.forcing()) return f(Features<M, S, true>{});
    return f(Features<M, S, false>{});
  };
  auto with_les = [&](auto model) -> decltype(auto) {
    if (config.les()) return with_forcing(model, std::true_type{});
    return with_forcing(model, std::false_type{});
  };
  using Bgk = std::integral_constant<CollisionModel, CollisionModel::bgk>;
  using Trt = std::integral_constant<CollisionModel, CollisionModel::trt>;
  if (config.collision == CollisionModel::trt) return with_les(Trt{});
  return with_les(Bgk{});
}

// Thrown by the guard: names the step, the global cell, the quantity out of bounds and its limit.
class InstabilityError : public std::runtime_error {
 public:
  InstabilityError(long step, std::array<long, 3> cell, double rho, double speed,
                   const std::string& violated)
      : std::runtime_error(message(step, cell, rho, speed, violated)), step_(step), cell_(cell) {}
  long step() const { return step_; }
  const std::array<long, 3>& cell() const { return cell_; }

 private:
  static std::string message(long step, std::array<long, 3> c, double rho, double speed,
                             const std::string& violated) {
    std::ostringstream s;
    s << "lbm: instability at step " << step << ", cell (" << c[0] << ", " << c[1] << ", " << c[2]
      << "): rho = " << rho << ", |u| = " << speed << " (" << violated
      << "); lower the velocity, force or source rate, or raise tau / resolution";
    return s.str();
  }
  long step_;
  std::array<long, 3> cell_;
};

// Whether a step overlaps the halo exchange with the interior sweep: always where the ghost
// fill sends messages (on), never (off), or where it pays (automatic: where at most
// kMaxOverlapBorderShare of the swept cells are left to the border sweep). A fill without
// messages (one rank) never overlaps.
enum class HaloOverlap { automatic, on, off };
// A border of a few percent gains, one of a quarter of the cells loses: a cut in x makes the
// first and last SIMD pack of every row border, swept apart from the rest (doc/lbm_io_mpi.md).
constexpr double kMaxOverlapBorderShare = 0.1;

template <class L, class T = double>
class Solver {
 public:
  using BlockType = Block<L, T>;
  // An extra sweep (add_sweep): reads the block's src, writes its dst.
  using Sweep = std::function<void(BlockType&)>;

  Solver(const Extent& global, const FluidConfig& config)
      : Solver(global, config, Box{{0, 0, 0}, {global[0], global[1], global[2]}}) {}

  Solver(const Extent& global, const FluidConfig& config, const Box& owned)
      : config_(config), block_(global, owned) {
    config_.validate();
    relaxation_.tau = T(config_.tau);
    relaxation_.magic = T(config_.magic);
    relaxation_.smagorinsky = T(config_.smagorinsky);
    for (int a = 0; a < 3; ++a) relaxation_.force[a] = T(config_.force[a]);
    select_kernel();
    initialize_uniform(config_.rho0, {0, 0, 0});
  }

  // Changes the body force density between steps; the kernel follows when forcing turns on or
  // off. Extra sweeps specialised on the feature set (the IMB's) must follow too
  // (ImmersedBoundary::follow_features).
  void set_body_force(const std::array<double, 3>& force) {
    config_.force = force;
    for (int a = 0; a < 3; ++a) relaxation_.force[a] = T(force[a]);
    select_kernel();
  }

  // --- setup -----------------------------------------------------------------------------------
  void set_face(Face face, const FaceSpec& spec) {
    faces_[static_cast<int>(face)] = spec;
    dirty_ = true;
  }
  // Shorthand: set_face(Face::xlo, BoundaryType::velocity, {0.05, 0, 0}); `density` is used by
  // pressure faces, `u` by wall and velocity faces.
  void set_face(Face face, BoundaryType type, std::array<double, 3> u = {0, 0, 0},
                double density = 1.0) {
    set_face(face, FaceSpec{type, u, density, {}});
  }
  const FaceSpecs& faces() const { return faces_; }

  // Marks solid obstacle cells by a predicate on global cell coordinates (evaluated on interior
  // cells and on ghost cells of periodic or decomposed axes; periodic coordinates wrap).
  void set_solid(std::function<bool(long, long, long)> is_solid) {
    solid_ = std::move(is_solid);
    solid_dirty_ = true;
    dirty_ = true;
    ++solid_version_;
  }
  // Counts the set_solid calls: what a cached map of the solid cells compares against.
  long solid_version() const { return solid_version_; }
  // Changes which fluid cells are `excluded` (e.g. the IMB's covered cells, every coupling
  // step): `edit(flags)` sets flags[block().index(x, y, z)] to fluid or excluded; before the next
  // step just the row spans are rebuilt, a byte scan of the flags.
  template <class Edit>
  void update_excluded(Edit&& edit) {
    edit(block_.flags());
    spans_dirty_ = true;
  }

  // Replaces the periodic ghost fill, e.g. by an MPI halo exchange.
  void set_ghost_fill(std::unique_ptr<GhostFill<L, T>> fill) {
    ghost_fill_ = std::move(fill);
    custom_ghost_fill_ = true;
    dirty_ = true;
  }
  void set_halo_overlap(HaloOverlap overlap) {
    overlap_ = overlap;
    dirty_ = true;
  }
  // Whether steps overlap the ghost fill with the interior sweep (decided by the first step).
  bool halo_overlapped() {
    refresh();
    return overlapped_;
  }
  // Adds a sweep run after the bulk sweep, before the swap (reads src, writes dst).
  // `SweepPulls::excluded_cells`: it pulls only for excluded cells, whose x ghosts the x seam
  // copies; `any`: the x fill runs every step.
  void add_sweep(Sweep sweep, SweepPulls pulls = SweepPulls::any) {
    sweeps_.push_back(std::move(sweep));
    if (pulls == SweepPulls::any) x_seam_.fill_x_every_step();
  }

  // Sets every cell to the equilibrium of (rho, u) given by `init(gx, gy, gz, rho, u)`.
  void initialize(
      const std::function<void(long, long, long, double&, std::array<double, 3>&)>& init) {
    const auto& n = block_.extent();
    const auto& o = block_.offset();
    for (int z = 0; z < n[2]; ++z)
      for (int y = 0; y < n[1]; ++y)
        for (int x = 0; x < n[0]; ++x) {
          double rho = config_.rho0;
          std::array<double, 3> u{0, 0, 0};
          init(x + o[0], y + o[1], z + o[2], rho, u);
          set_equilibrium(x, y, z, rho, u);
        }
    time_ = 0;
  }
  void initialize_uniform(double rho, std::array<double, 3> u) {
    initialize([&](long, long, long, double& r, std::array<double, 3>& v) {
      r = rho;
      v = u;
    });
  }
  // Sets local cell (x, y, z) to the equilibrium of (rho, u); u is the physical velocity, the
  // stored post-collision momentum carries the half force shift.
  void set_equilibrium(int x, int y, int z, double rho, const std::array<double, 3>& u) {
    T uu[3], eq[L::Q];
    for (int a = 0; a < 3; ++a) uu[a] = T(u[a] + 0.5 * relaxation_.force[a] / rho);
    cell::equilibrium<L>(T(rho), uu, eq);
    const Index i = block_.index(x, y, z);
    for (int q = 0; q < L::Q; ++q) block_.src(q)[i] = eq[q];
    x_seam_.populations_written();
  }
  // The one way to write populations between steps: calls `write(block)` with the writable
  // block (src holds the current populations); the next step fills the x ghosts again.
  template <class Write>
  decltype(auto) modify_populations(Write&& write) {
    x_seam_.populations_written();
    return write(block_);
  }

  // --- time loop ---------------------------------------------------------------------------------
  void step() {
    refresh();
    PhaseClock clock(timing_);
    if (overlapped_) {
      ghost_fill_->start(block_);
      boundaries_.apply_ready(block_, relaxation_.force);
      clock.lap(times_.halo_and_boundaries);
      kernel_(block_, interior_, relaxation_);
      clock.lap(times_.bulk);
      ghost_fill_->finish(block_);
      boundaries_.apply_rest(block_, relaxation_.force);
      clock.lap(times_.halo_and_boundaries);
      kernel_(block_, border_, relaxation_);
    } else {
      x_seam_.fill(block_, *ghost_fill_);
      boundaries_.apply(block_, relaxation_.force);
      clock.lap(times_.halo_and_boundaries);
      kernel_(block_, spans_, relaxation_);
    }
    clock.lap(times_.bulk);
    times_.sweeps.resize(sweeps_.size(), 0.0);
    for (std::size_t k = 0; k < sweeps_.size(); ++k) {
      sweeps_[k](block_);
      clock.lap(times_.sweeps[k]);
    }
    x_seam_.end_step(block_);
    block_.swap();
    ++time_;
    if (config_.guard_interval > 0 && time_ % config_.guard_interval == 0) check_stability();
  }
  void run(long steps) {
    for (long s = 0; s < steps; ++s) step();
  }
  long time_step() const { return time_; }

  // Wall seconds spent in the parts of step() while timing is on: ghost fill and boundaries, the
  // bulk collide-stream sweep, and each extra sweep in the order they were added.
  struct StepTimes {
    double halo_and_boundaries = 0, bulk = 0;
    std::vector<double> sweeps;
  };
  void set_timing(bool on) { timing_ = on; }
  const StepTimes& step_times() const { return times_; }
  void reset_step_times() { times_ = {}; }

  // --- state -------------------------------------------------------------------------------------
  // Read access; writes go through modify_populations, update_excluded and set_solid.
  const BlockType& block() const { return block_; }
  const FluidConfig& config() const { return config_; }
  const Relaxation<T>& relaxation() const { return relaxation_; }
  // How the sweep handles the periodic x seam (decided by the first step, as halo_overlapped).
  const XSeam<L, T>& x_seam() {
    refresh();
    return x_seam_;
  }
  // Mass (lattice units) that left this block through its velocity, pressure and outflow
  // faces so far (Boundaries::outflow).
  double boundary_outflow() const { return boundaries_.outflow(); }
  const Boundaries<L, T>& boundaries() {
    if (dirty_) prepare();
    return boundaries_;
  }

  // Density and velocity of local cell (x, y, z) from the current populations (solid: rho0, 0).
  double density(int x, int y, int z = 0) const {
    double rho;
    std::array<double, 3> u;
    macroscopic(block_.index(x, y, z), rho, u);
    return rho;
  }
  std::array<double, 3> velocity(int x, int y, int z = 0) const {
    double rho;
    std::array<double, 3> u;
    macroscopic(block_.index(x, y, z), rho, u);
    return u;
  }
  // p = cs2 (rho - rho0), lattice units.
  double pressure(int x, int y, int z = 0) const {
    return L::cs2 * (density(x, y, z) - config_.rho0);
  }
  // Interior fields, x fastest: rho[nx*ny*nz] and u[3*nx*ny*nz] (components interleaved).
  void fields(std::vector<T>& rho, std::vector<T>& u) const {
    const auto& n = block_.extent();
    const Index count = Index(n[0]) * n[1] * n[2];
    rho.resize(count);
    u.resize(3 * count);
#pragma omp parallel for schedule(static) if (block_.worth_threads())
    for (Index r = 0; r < Index(n[1]) * n[2]; ++r) {
      const int y = int(r % n[1]), z = int(r / n[1]);
      for (int x = 0; x < n[0]; ++x) {
        double d;
        std::array<double, 3> v;
        macroscopic(block_.index(x, y, z), d, v);
        const Index c = r * n[0] + x;
        rho[c] = T(d);
        for (int a = 0; a < 3; ++a) u[3 * c + a] = T(v[a]);
      }
    }
  }
  // Sums over non-solid interior cells of rho and of rho u.
  double mass() const {
    return sums()[0];
  }
  std::array<double, 3> momentum() const {
    const auto s = sums();
    return {s[1], s[2], s[3]};
  }

  // The guard, one pass over the non-solid cells: throws InstabilityError for the first cell
  // whose density is not finite or differs from rho0 by more than guard_max_density_change, or
  // whose speed exceeds guard_max_velocity; returns the largest speed.
  double check_stability() const {
    const auto& n = block_.extent();
    const double max_speed = config_.guard_max_velocity;
    const double max_change = config_.guard_max_density_change;
    double fastest = 0;
    for (int z = 0; z < n[2]; ++z)
      for (int y = 0; y < n[1]; ++y)
        for (int x = 0; x < n[0]; ++x) {
          const Index i = block_.index(x, y, z);
          if (block_.flags()[i] == solid) continue;
          double rho;
          std::array<double, 3> u;
          macroscopic(i, rho, u);
          const double speed = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
          const double change = std::fabs(rho / config_.rho0 - 1.0);
          if (!(change <= max_change && speed <= max_speed)) {  // NaN fails both
            std::ostringstream violated;
            if (!(change <= max_change))
              violated << "density change " << change << " exceeds " << max_change;
            else
              violated << "speed exceeds " << max_speed;
            throw InstabilityError(
                time_, {x + block_.offset()[0], y + block_.offset()[1], z + block_.offset()[2]},
                rho, speed, violated.str());
          }
          fastest = std::max(fastest, speed);
        }
    return fastest;
  }

 private:
  void macroscopic(Index i, double& rho, std::array<double, 3>& u) const {
    if (block_.flags()[i] == solid) {
      rho = config_.rho0;
      u = {0, 0, 0};
      return;
    }
    T f[L::Q], r, j[3], v[3];
    for (int q = 0; q < L::Q; ++q) f[q] = block_.src(q)[i];
    cell::moments<L>(f, r, j);
    cell::velocity<true>(r, j, relaxation_.force, T(-1), v);
    rho = r;
    u = {double(v[0]), double(v[1]), double(v[2])};
  }

  std::array<double, 4> sums() const {
    const auto& n = block_.extent();
    double m = 0, px = 0, py = 0, pz = 0;
#pragma omp parallel for schedule(static) reduction(+ : m, px, py, pz) if (block_.worth_threads())
    for (Index r = 0; r < Index(n[1]) * n[2]; ++r)
      for (int x = 0; x < n[0]; ++x) {
        const Index i = block_.index(x, int(r % n[1]), int(r / n[1]));
        if (block_.flags()[i] == solid) continue;
        double rho;
        std::array<double, 3> u;
        macroscopic(i, rho, u);
        m += rho;
        px += rho * u[0];
        py += rho * u[1];
        pz += rho * u[2];
      }
    return {m, px, py, pz};
  }

  // Adds the time since its last lap to a bucket; does nothing when off.
  class PhaseClock {
   public:
    explicit PhaseClock(bool on) : on_(on) {
      if (on_) last_ = std::chrono::steady_clock::now();
    }
    void lap(double& bucket) {
      if (!on_) return;
      const auto now = std::chrono::steady_clock::now();
      bucket += std::chrono::duration<double>(now - last_).count();
      last_ = now;
    }

   private:
    bool on_;
    std::chrono::steady_clock::time_point last_;
  };

  void select_kernel() {
    dispatch_features(config_,
                      [&](auto features) { kernel_ = &collide_stream<L, decltype(features), T>; });
  }

  // Applies the solid predicate, rebuilds the fluid spans, boundary lists and ghost fill.
  void prepare() {
    validate(faces_, L::D);
    if (solid_dirty_) mark_solid();
    boundaries_.build(block_, faces_, T(config_.rho0));
    if (custom_ghost_fill_) {
      x_seam_.turn_off();
    } else {
      std::array<bool, 3> periodic;
      for (int a = 0; a < 3; ++a) periodic[a] = faces_[2 * a].type == BoundaryType::periodic;
      ghost_fill_ = std::make_unique<PeriodicGhostFill<L, T>>(periodic, ghost_populations());
      x_seam_.configure(periodic, ghost_populations());
    }
    overlapped_ = overlap_ != HaloOverlap::off && ghost_fill_->overlaps();
    if (overlapped_) {
      build_interior_area();
      boundaries_.order_for_fill(ghost_fill_->final_after_start());
    }
    build_spans();
    if (overlapped_ && overlap_ == HaloOverlap::automatic &&
        double(cell_count(border_)) > kMaxOverlapBorderShare * double(cell_count(spans_)))
      overlapped_ = false;
    dirty_ = false;
  }

  // Brings the lists up to date with the flags: everything after a change of faces, solids or
  // ghost fill, the spans alone after update_excluded().
  void refresh() {
    if (dirty_) prepare();
    if (spans_dirty_) build_spans();
  }

  void build_spans() {
    spans_.build(block_);
    x_seam_.build(block_, spans_);
    if (overlapped_) split_spans();
    spans_dirty_ = false;
  }

  // The cells an overlapped step may sweep before the ghost fill is finished, per row in whole
  // SIMD packs (so that no pack is computed by both sweeps): those whose pull sources are all
  // owned cells or ghosts final after GhostFill::start(), and none of them solid (the
  // boundaries write into solid cells after the fill).
  void build_interior_area() {
    const auto final = ghost_fill_->final_after_start();
    const auto& n = block_.extent();
    int lo[3] = {0, 0, 0}, hi[3] = {n[0], n[1], n[2]};
    for (int a = 0; a < L::D; ++a) {
      if (!final[2 * a]) lo[a] = 1;
      if (!final[2 * a + 1]) hi[a] = n[a] - 1;
    }
    constexpr int W = int(BlockType::line);
    lo[0] = (lo[0] + W - 1) / W * W;
    if (hi[0] < n[0]) hi[0] = hi[0] / W * W;
    Index offset[L::Q];
    for (int q = 0; q < L::Q; ++q) offset[q] = block_.neighbour_offset(q);
    const std::uint8_t* flags = block_.flags();
    auto reads_solid = [&](Index i) {
      for (int q = 0; q < L::Q; ++q)
        if (flags[i - offset[q]] == solid) return true;
      return false;
    };
    interior_area_.row_begin.assign(1, 0);
    interior_area_.spans.clear();
    for (int z = 0; z < n[2]; ++z)
      for (int y = 0; y < n[1]; ++y) {
        if (y >= lo[1] && y < hi[1] && z >= lo[2] && z < hi[2])
          for (int x0 = lo[0]; x0 < hi[0]; x0 += W) {
            const int x1 = std::min(x0 + W, hi[0]);
            bool clean = true;
            for (int x = x0; x < x1 && clean; ++x) clean = !reads_solid(block_.index(x, y, z));
            if (!clean) continue;
            auto& spans = interior_area_.spans;
            if (Index(spans.size()) > interior_area_.row_begin.back() && spans.back().x1 == x0)
              spans.back().x1 = x1;
            else
              spans.push_back({x0, x1});
          }
        interior_area_.row_begin.push_back(Index(interior_area_.spans.size()));
      }
  }

  static Index cell_count(const RowSpans& spans) {
    Index n = 0;
    for (const auto& span : spans.spans) n += span.x1 - span.x0;
    return n;
  }

  // Splits the fluid spans into the parts inside the interior area and the rest (the border).
  void split_spans() {
    interior_.row_begin.assign(1, 0);
    border_.row_begin.assign(1, 0);
    interior_.spans.clear();
    border_.spans.clear();
    for (Index r = 0; r < spans_.rows(); ++r) {
      Index a = interior_area_.row_begin[r];
      const Index area_end = interior_area_.row_begin[r + 1];
      for (Index s = spans_.row_begin[r]; s < spans_.row_begin[r + 1]; ++s) {
        int x = spans_.spans[s].x0;
        const int x1 = spans_.spans[s].x1;
        for (; a < area_end && interior_area_.spans[a].x0 < x1; ++a) {
          const auto& area = interior_area_.spans[a];
          if (area.x1 <= x) continue;
          if (area.x0 > x) border_.spans.push_back({x, area.x0});
          x = std::max(x, area.x0);
          const int end = std::min(x1, area.x1);
          interior_.spans.push_back({x, end});
          x = end;
          if (area.x1 > x1) break;  // the area goes on into the next span
        }
        if (x < x1) border_.spans.push_back({x, x1});
      }
      interior_.row_begin.push_back(Index(interior_.spans.size()));
      border_.row_begin.push_back(Index(border_.spans.size()));
    }
  }

  // Extrapolated faces (velocity, pressure, outflow) read the full state of ghost cells next to
  // them; otherwise a ghost fill only needs the populations that cross into the block.
  GhostPopulations ghost_populations() const {
    for (const FaceSpec& f : faces_)
      if (f.type != BoundaryType::periodic && f.type != BoundaryType::wall)
        return GhostPopulations::all;
    return GhostPopulations::crossing;
  }

  void mark_solid() {
    const auto& n = block_.extent();
    const auto& g = block_.ghost();
    const auto& o = block_.offset();
    const auto& global = block_.global_size();
    std::uint8_t* flags = block_.flags();
    for (int z = -g[2]; z < n[2] + g[2]; ++z)
      for (int y = -g[1]; y < n[1] + g[1]; ++y)
        for (int x = -g[0]; x < n[0] + g[0]; ++x) {
          long c[3] = {x + o[0], y + o[1], z + o[2]};
          bool outside_lattice = false;
          for (int a = 0; a < 3; ++a) {
            if (c[a] >= 0 && c[a] < global[a]) continue;
            if (faces_[2 * a].type == BoundaryType::periodic)
              c[a] = (c[a] + global[a]) % global[a];
            else
              outside_lattice = true;
          }
          std::uint8_t& flag = flags[block_.index(x, y, z)];
          const bool is_solid = !outside_lattice && solid_ && solid_(c[0], c[1], c[2]);
          if (is_solid)
            flag = solid;
          else if (flag == solid)
            flag = fluid;
        }
    solid_dirty_ = false;
  }

  FluidConfig config_;
  Relaxation<T> relaxation_;
  BlockType block_;
  FaceSpecs faces_{};
  std::function<bool(long, long, long)> solid_;
  RowSpans spans_;
  RowSpans interior_area_;      // overlap: where interior cells may lie (flags only)
  RowSpans interior_, border_;  // overlap: spans_ split by interior_area_
  HaloOverlap overlap_ = HaloOverlap::automatic;
  bool overlapped_ = false;
  Boundaries<L, T> boundaries_;
  std::unique_ptr<GhostFill<L, T>> ghost_fill_;
  bool custom_ghost_fill_ = false;
  XSeam<L, T> x_seam_;
  std::vector<Sweep> sweeps_;
  void (*kernel_)(BlockType&, const RowSpans&, const Relaxation<T>&) = nullptr;
  bool timing_ = false;
  StepTimes times_;
  bool dirty_ = true;
  bool spans_dirty_ = false;
  bool solid_dirty_ = false;
  long solid_version_ = 0;
  long time_ = 0;
};

}  // namespace lbm

#endif
