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
// Layout: the sweep works on SIMD packs of one cache line of cells, like the bulk kernel. Every
// line of W cells (aligned in global x) that holds a covered cell is taken over whole: its
// uncovered fluid cells are excluded from the bulk sweep too and updated here with B = 0, so no
// cache line is read by both sweeps. Which cells take this path depends only on the global
// coverage, not on the block decomposition. The per-cell inputs (B, or eps with LES, and the share
// moments of the solid velocity, solid_operator.hpp) live in compact per-pack arrays; the loads are
// summed per particle over its shares in a fixed order, the same for any thread count.
//
// Use:
//   lbm::Solver<lbm::D2Q9> fluid(size, cfg);
//   lbm::imb::ImmersedBoundary<lbm::D2Q9> imb(fluid, lbm::imb::Weighting::noble_torczynski);
//   imb.set_particles(particles);   // each coupling step
//   fluid.step();                   // the sweep runs inside step()
//   for (const auto& load : imb.loads()) ...   // force/torque of that step, per particle id
#ifndef LBM_IMB_IMMERSED_BOUNDARY_HPP
#define LBM_IMB_IMMERSED_BOUNDARY_HPP

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "lbm/imb/coverage.hpp"
#include "lbm/imb/particle.hpp"
#include "lbm/imb/solid_operator.hpp"
#include "lbm/parallel.hpp"
#include "lbm/simd.hpp"
#include "lbm/solver.hpp"

namespace lbm::imb {

template <class L, class T = double>
class ImmersedBoundary {
  using V = typename simd::Pack<T>::type;
  static constexpr int W = simd::Pack<T>::lanes;
  static_assert(W == Block<L, T>::line, "a pack is one cache line of cells");
  static constexpr int D = L::D;
  // Share moments a pack carries lane by lane (indices into SolidMoments): m1 always; the
  // covariance m2 - m1 m1 only where particles share a cell (it is zero for one particle).
  // 2D discs have no z velocity.
  static constexpr int m2_count = D == 2 ? 3 : 6;
  static constexpr int m2_component[6] = {0, 1, D == 2 ? 3 : 2, 3, 4, 5};
  static constexpr int fields_single = 1 + D;  // B (eps with LES), m1 (B alone: an owner's)
  static constexpr int fields_shared = 1 + D + m2_count;

 public:
  using SolverType = Solver<L, T>;

  // Registers the IMB sweep with `solver`, which must outlive this object's use in step().
  ImmersedBoundary(SolverType& solver, Weighting weighting)
      : solver_(solver), weighting_(weighting) {
    follow_features();
    // Pulls only for its covered (excluded) cells: the x seam stays with the bulk sweep.
    solver.add_sweep([this](Block<L, T>& block) { (this->*sweep_)(block); },
                     SweepPulls::excluded_cells);
  }
  // Selects the sweep for the solver's feature set: call again after Solver::set_body_force.
  void follow_features() {
    dispatch_features(solver_.config(), [&](auto features) {
      using F = decltype(features);
      if (weighting_ == Weighting::fraction)
        sweep_ = &ImmersedBoundary::template sweep<F, Weighting::fraction>;
      else
        sweep_ = &ImmersedBoundary::template sweep<F, Weighting::noble_torczynski>;
    });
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
    // The block's cells, widened in x to whole lines (which lines share cells is global).
    CellWindow window;
    for (int a = 0; a < 3; ++a) {
      window.lo[a] = static_cast<int>(solver_.block().offset()[a]);
      window.hi[a] = window.lo[a] + solver_.block().extent()[a];
    }
    window.lo[0] = window.lo[0] / W * W;
    window.hi[0] = (window.hi[0] + W - 1) / W * W;
    find_kept();
    if (scene_unchanged(domain, window)) {
      refresh_velocities();
      mapped_particles_ = 0;
      refreshed_only_ = true;
    } else {
      refreshed_only_ = false;
      coverage_.build(domain, particles_, window, kept_.data());
      mapped_particles_ = coverage_.mapped_particles();
      previous_index_.swap(cell_index_);
      cell_index_.clear();
      build_packs();
      if (cell_index_ != previous_index_) {  // both lists are in increasing cell order
        solver_.update_excluded([&](std::uint8_t* flags) {
          for (Index i : previous_index_) flags[i] = fluid;
          for (Index i : cell_index_) flags[i] = excluded;
        });
      }
      record_scene(domain, window);
    }
    loads_.assign(particles_.size(), ParticleLoad{});
    for (std::size_t p = 0; p < particles_.size(); ++p) loads_[p].id = particles_[p].id;
  }

  // While every particle's centre and radius each differ by at most `cells` (lattice cells,
  // >= 0) from those it was last mapped with (matched by id), all keep that coverage, lever arms
  // included, and only the velocities in the packs are refreshed. When one moves farther (or a
  // particle is new), every particle that moved at all is mapped anew. The default 0 keeps
  // only exactly unchanged particles: the result is bitwise that of mapping every particle;
  // < 0 maps every particle at every call.
  void set_remap_tolerance(double cells) { remap_tolerance_ = cells; }
  // Where several blocks map the same particles (MPI), whether a remapping is due must be
  // decided together: `any` gets this block's answer and returns whether any block's is true
  // (e.g. a reduction over the ranks), so that every block keeps the same coverage of a particle.
  void set_remap_decision(std::function<bool(bool)> any) { any_block_remaps_ = std::move(any); }
  double remap_tolerance() const { return remap_tolerance_; }
  // Particles the last set_particles mapped (the others kept their coverage; 0 where every
  // particle kept it and only the velocities of the packs were refreshed).
  int mapped_particles() const { return mapped_particles_; }
  // Whether the last set_particles kept every pack and refreshed only their velocities.
  bool refreshed_only() const { return refreshed_only_; }

  // Force and torque on each particle (in the order given to set_particles) from the last step.
  const std::vector<ParticleLoad>& loads() const { return loads_; }
  const Coverage<L::D>& coverage() const { return coverage_; }
  // Number of covered cells this block updates.
  std::size_t covered_cells() const { return covered_cells_; }
  // Number of cells this block's IMB sweep updates: the covered cells and the other fluid cells
  // of their lines (the bulk kernel skips all of them).
  std::size_t swept_cells() const { return cell_index_.size(); }

 private:
  // A cache line of cells this sweep updates: the block index of lane 0 (local x a multiple of
  // W), a bit per lane it updates, where its inputs start, whether particles share a cell, and
  // its first load segment. A pack whose covered lanes are all covered by one particle alone
  // (`owner`, through one periodic image) sums that particle's load in SIMD; the lever arm of
  // lane l is (x0 + l - centre_x, arm_yz), x0 the global x of lane 0, its u_s = v + omega x arm
  // is formed in the sweep from the particle's motion (per cell as the mapping would, so the
  // same on any decomposition), and its inputs are B alone. Other packs sum their shares one by
  // one.
  struct CoveredPack {
    Index base;
    Index input;
    std::uint32_t lanes;
    bool shared;
    int owner;  // -1: several particles or shared cells
    int segment;
    int x0;
    double centre_x;
    std::array<double, 2> arm_yz;
  };
  // The solid input of a covered cell with total fraction eps: its weight B where every cell
  // relaxes with the run's tau (computed here once per mapping), eps with LES (B needs the cell's
  // Smagorinsky time; collide_covered computes it).
  double solid_input(double eps) const {
    if (solver_.config().les()) return eps;
    const T tau = solver_.relaxation().tau;
    if (weighting_ == Weighting::fraction) return solid_weight<Weighting::fraction>(T(eps), tau);
    return solid_weight<Weighting::noble_torczynski>(T(eps), tau);
  }

  // One particle's share of a covered cell of a pack without owner.
  struct PackShare {
    int lane;
    int segment;
    double weight;                   // w_n = eps_n / eps
    std::array<double, 3> velocity;  // u_s,n at the cell centre
    std::array<double, 3> arm;       // x - x_n
  };
  // A share as the mapping collects it, before its pack is classified.
  struct LaneShare {
    int lane;
    int particle;
    PackShare share;
  };
  static constexpr int load_fields = D + (D == 2 ? 1 : 3);  // force, torque (z only in 2D)

  // Whether the packs of the last mapping still hold: every particle kept its coverage, in the
  // same order and number, and the lattice, the solid cells and the relaxation time are those
  // it was mapped on.
  bool scene_unchanged(const Domain& domain, const CellWindow& window) const {
    if (!scene_.mapped || scene_.particles != particles_.size() ||
        domain.size != scene_.domain.size || domain.periodic != scene_.domain.periodic ||
        window.lo != scene_.window.lo || window.hi != scene_.window.hi ||
        solver_.solid_version() != scene_.solid_version || solver_.relaxation().tau != scene_.tau ||
        solver_.config().les() != scene_.les)
      return false;
    for (std::size_t p = 0; p < particles_.size(); ++p)
      if (kept_[p] != static_cast<int>(p)) return false;
    return true;
  }
  void record_scene(const Domain& domain, const CellWindow& window) {
    scene_.mapped = true;
    scene_.domain = domain;
    scene_.window = window;
    scene_.solid_version = solver_.solid_version();
    scene_.tau = solver_.relaxation().tau;
    scene_.les = solver_.config().les();
    scene_.particles = particles_.size();
  }

  // The inputs that depend on the particles' velocities, for an unchanged coverage: the shares'
  // velocities and moments of the packs without owner (an owner's u_s is formed in the sweep),
  // the same values, in the same order of operations, as build_packs.
  void refresh_velocities() {
    for (const std::size_t k : shared_packs_) {
      T* in = input_.data() + packs_[k].input;
      const std::size_t end = pack_share_end_[k];
      for (std::size_t s = k == 0 ? 0 : pack_share_end_[k - 1]; s < end;) {
        const int lane = pack_shares_[s].lane;
        ShareMoments m;
        for (; s < end && pack_shares_[s].lane == lane; ++s) {
          PackShare& share = pack_shares_[s];
          share.velocity =
              surface_velocity(particles_[segment_particle_[share.segment]], share.arm);
          m.add(share.weight, share.velocity);
        }
        m.write(in + lane);
      }
    }
  }

  // The share moments of a covered cell: m1 = sum w_n u_s,n and m2 = sum w_n u_s,n u_s,n,
  // written to a lane of its shared pack as m1 and the covariance m2 - m1 m1.
  struct ShareMoments {
    double m1[3] = {0, 0, 0}, m2[6] = {0, 0, 0, 0, 0, 0};
    void add(double w, const std::array<double, 3>& us) {
      const double uu[6] = {us[0] * us[0], us[1] * us[1], us[2] * us[2],
                            us[0] * us[1], us[0] * us[2], us[1] * us[2]};
      for (int d = 0; d < 3; ++d) m1[d] += w * us[d];
      for (int c = 0; c < 6; ++c) m2[c] += w * uu[c];
    }
    void write(T* lane_input) const {
      for (int d = 0; d < D; ++d) lane_input[(1 + d) * W] = T(m1[d]);
      const double mm[6] = {m1[0] * m1[0], m1[1] * m1[1], m1[2] * m1[2],
                            m1[0] * m1[1], m1[0] * m1[2], m1[1] * m1[2]};
      for (int c = 0; c < m2_count; ++c) {
        const int a = m2_component[c];
        lane_input[(1 + D + c) * W] = T(m2[a] - mm[a]);
      }
    }
  };

  // Lays out the lines of W cells (aligned in global x) that hold covered cells as packs, in
  // increasing block index, with their per-lane inputs; lists the block indices they update
  // (cell_index_), the load segments (one per particle and pack) and each particle's segments.
  // A line that one run alone meets is filled from it directly (B of a whole cell computed once);
  // other lines collect each covered cell's shares.
  void build_packs() {
    const Block<L, T>& block = solver_.block();
    const auto& runs = coverage_.runs();
    const auto& lo = block.offset();
    const auto& n = block.extent();
    packs_.clear();
    input_.clear();
    pack_shares_.clear();
    pack_share_end_.clear();
    shared_packs_.clear();
    segment_particle_.clear();
    covered_cells_ = 0;
    full_input_ = solid_input(1.0);
    for (std::size_t row = 0; row < coverage_.rows(); ++row) {
      const std::size_t first = coverage_.row_begin(row), last = coverage_.row_begin(row + 1);
      if (first == last) continue;
      const int y = static_cast<int>(runs[first].j - lo[1]);
      const int z = static_cast<int>(runs[first].k - lo[2]);
      if (y < 0 || y >= n[1] || z < 0 || z >= n[2]) continue;
      // The lines of the row in increasing x; `low`: no run before it reaches the line.
      std::size_t low = first;
      long line = runs[first].begin / W;
      while (line >= 0) {
        const long x0 = line * W;
        while (low < last && runs[low].end <= x0) ++low;
        std::size_t meeting[Coverage<D>::max_shares];
        int count = 0;
        bool shared = false, extends = false;
        int reach = std::numeric_limits<int>::min();
        std::size_t s = low;
        for (; s < last && runs[s].begin < x0 + W; ++s) {
          if (runs[s].end <= x0) continue;
          if (count == Coverage<D>::max_shares)
            throw std::runtime_error("imb::ImmersedBoundary: more than " +
                                     std::to_string(Coverage<D>::max_shares) +
                                     " particle runs meet one line of cells");
          meeting[count++] = s;
          shared = shared || runs[s].begin < reach;
          reach = std::max(reach, runs[s].end);
          extends = extends || runs[s].end > x0 + W;
        }
        add_line(x0, y, z, lo[0], n[0], meeting, count, shared, low, s);
        line = extends ? line + 1 : (s < last ? runs[s].begin / W : -1);
      }
    }
    // Each particle's segments in increasing order: a fixed summation order for any threads.
    segment_begin_.assign(particles_.size() + 1, 0);
    for (int p : segment_particle_) ++segment_begin_[p + 1];
    for (std::size_t p = 0; p < particles_.size(); ++p) segment_begin_[p + 1] += segment_begin_[p];
    particle_segments_.resize(segment_particle_.size());
    std::vector<std::size_t> next(segment_begin_.begin(), segment_begin_.end() - 1);
    for (std::size_t s = 0; s < segment_particle_.size(); ++s)
      particle_segments_[next[segment_particle_[s]]++] = static_cast<int>(s);
    segment_loads_.assign(load_fields * segment_particle_.size(), 0.0);
  }

  // The block's cells of the line at global x0 of row (y, z), which the runs `meeting` meet
  // (all among the runs [first, last)); `shared`: some cell of the line has several shares.
  // A pack holds cells of one global line and one block line: where the block's x offset is not
  // a multiple of W, the global line lies in two block lines, each part in packs of its own.
  void add_line(long x0, int y, int z, long block_x, int block_nx, const std::size_t* meeting,
                int count, bool shared, std::size_t first, std::size_t last) {
    const long x_begin = std::max<long>(x0 - block_x, 0);
    const long x_end = std::min<long>(x0 + W - block_x, block_nx);
    for (long xa = x_begin; xa < x_end;) {
      const long xb = std::min<long>(x_end, (xa / W + 1) * W);
      if (shared)
        add_shared_part(xa, xb, y, z, block_x, first, last);
      else
        add_owned_part(xa, xb, y, z, block_x, meeting, count);
      xa = xb;
    }
  }

  // Cells [xa, xb) of one block line where no cell has several shares: a pack per run that covers
  // some of them, owned by its particle (B alone as input; the sweep forms u_s from the
  // particle's motion); the pack of the first such run also updates the line's fluid cells, and
  // a line part no run covers is a pack of fluid cells. The packs of one line have disjoint lanes,
  // so each cell is updated once (block.hpp: a cell's slots are read and written by it alone).
  void add_owned_part(long xa, long xb, int y, int z, long block_x, const std::size_t* meeting,
                      int count) {
    const Block<L, T>& block = solver_.block();
    const auto& runs = coverage_.runs();
    const double* rim = coverage_.rim_fractions();
    const long line_x = xa - xa % W;  // block x of lane 0
    const Index base = block.index(static_cast<int>(line_x), y, z);
    const long base_x = line_x + block_x;  // global x of lane 0
    // Lanes [a, b) as a mask (a <= b <= W).
    const auto lanes_between = [](long a, long b) {
      return b <= a ? 0u : static_cast<std::uint32_t>(((std::uint64_t(1) << b) - 1) >> a << a);
    };
    const std::uint32_t open = lanes_between(xa - line_x, xb - line_x) & ~solid_lanes(base);
    for (std::uint32_t rest = open; rest != 0u; rest &= rest - 1u)
      cell_index_.push_back(base + __builtin_ctz(rest));
    std::uint32_t covered[Coverage<D>::max_shares];
    std::uint32_t fluid_lanes = open;
    for (int r = 0; r < count; ++r) {
      const CoveredRun& run = runs[meeting[r]];
      covered[r] = open & lanes_between(std::max<long>(run.begin - base_x, 0),
                                        std::min<long>(run.end - base_x, W));
      fluid_lanes &= ~covered[r];
    }
    for (int r = 0; r < count; ++r) {
      if (covered[r] == 0u) continue;
      const CoveredRun& run = runs[meeting[r]];
      CoveredPack& pack = new_pack(base, false, 1);
      pack.lanes = covered[r] | fluid_lanes;
      fluid_lanes = 0u;
      pack.owner = run.particle;
      pack.x0 = static_cast<int>(base_x);
      pack.centre_x = run.centre[0];
      const std::array<double, 3> arm = run.arm(pack.x0);
      pack.arm_yz = {arm[1], arm[2]};
      segment_particle_.push_back(run.particle);
      T* in = input_.data() + pack.input;
      for (std::uint32_t rest = covered[r]; rest != 0u; rest &= rest - 1u) {
        const int lane = __builtin_ctz(rest);
        const int x = static_cast<int>(base_x + lane);
        in[lane] = x >= run.full_begin && x < run.full_end ? T(full_input_)
                                                           : T(solid_input(run.fraction(x, rim)));
      }
      covered_cells_ += static_cast<std::size_t>(__builtin_popcount(covered[r]));
    }
    if (fluid_lanes != 0u) new_pack(base, false, fields_single).lanes = fluid_lanes;  // m1 = 0
  }

  // The lanes of the block line at `base` that are solid obstacle cells (Solver::set_solid).
  std::uint32_t solid_lanes(Index base) const {
    if (solver_.solid_version() == 0) return 0u;
    const std::uint8_t* flags = solver_.block().flags() + base;
    std::uint32_t lanes = 0u;
    for (int lane = 0; lane < W; ++lane) lanes |= std::uint32_t(flags[lane] == solid) << lane;
    return lanes;
  }

  // Cells [xa, xb) of one block line where some cell has several shares: one pack, its cells'
  // shares listed (loads share by share) and their moments as inputs.
  void add_shared_part(long xa, long xb, int y, int z, long block_x, std::size_t first,
                       std::size_t last) {
    const Block<L, T>& block = solver_.block();
    const std::uint8_t* flags = block.flags();
    const Index base = block.index(static_cast<int>(xa - xa % W), y, z);
    bool opened = false;
    for (long x = xa; x < xb; ++x) {
      const Index i = base + (x - xa + xa % W);
      if (flags[i] == solid) continue;
      const int lane = static_cast<int>(x % W);
      if (!opened) {
        opened = true;
        new_pack(base, true, fields_shared);
        lane_shares_.clear();
      }
      packs_.back().lanes |= 1u << lane;
      cell_index_.push_back(i);
      CellShare shares[Coverage<D>::max_shares];
      double total = 0.0;
      const int n_shares =
          coverage_.cell_shares(first, last, static_cast<int>(x + block_x), shares, total);
      if (n_shares > 0) add_covered_cell(total, shares, n_shares, lane);
    }
    if (opened) list_shares();
  }

  // Appends a pack of block index `base` with `fields` lines of zero inputs, no owner, no shares
  // and no lanes yet.
  CoveredPack& new_pack(Index base, bool shared, int fields) {
    CoveredPack& pack = packs_.emplace_back();  // in place: a 64-byte copy stalled on its stores
    pack.base = base;
    pack.input = static_cast<Index>(input_.size());
    pack.lanes = 0u;
    pack.shared = shared;
    pack.owner = -1;
    pack.segment = static_cast<int>(segment_particle_.size());
    pack.x0 = 0;
    pack.centre_x = 0.0;
    pack.arm_yz = {0.0, 0.0};
    input_.resize(input_.size() + fields * W, T(0));
    pack_share_end_.push_back(pack_shares_.size());
    return pack;
  }

  // Writes B (eps with LES) and the share moments of a covered cell of total fraction
  // `fraction` into its lane of the open shared pack.
  void add_covered_cell(double fraction, const CellShare* shares, int count, int lane) {
    ++covered_cells_;
    T* in = input_.data() + packs_.back().input + lane;
    ShareMoments m;
    for (int s = 0; s < count; ++s) {
      const CellShare& share = shares[s];
      const double w = share.fraction / fraction;
      const std::array<double, 3> us = surface_velocity(particles_[share.particle], share.arm);
      m.add(w, us);
      LaneShare& ls = lane_shares_.emplace_back();  // in place: a copy stalled on its stores
      ls.lane = lane;
      ls.particle = share.particle;
      ls.share.lane = lane;
      ls.share.segment = 0;
      ls.share.weight = w;
      ls.share.velocity = us;
      ls.share.arm = share.arm;
    }
    in[0] = T(solid_input(fraction));
    m.write(in);
  }

  // The shares of the open shared pack, with a load segment per particle in order of appearance.
  void list_shares() {
    const int first_segment = packs_.back().segment;
    for (const LaneShare& ls : lane_shares_) {
      int segment = first_segment;
      while (segment < static_cast<int>(segment_particle_.size()) &&
             segment_particle_[segment] != ls.particle)
        ++segment;
      if (segment == static_cast<int>(segment_particle_.size()))
        segment_particle_.push_back(ls.particle);
      pack_shares_.push_back(ls.share);
      pack_shares_.back().segment = segment;
    }
    pack_share_end_.back() = pack_shares_.size();
    shared_packs_.push_back(packs_.size() - 1);
  }

  // For each particle, the index in the last mapping's list of the same id (kept_) if it keeps
  // that coverage, else -1; records the centre and radius each is mapped with. While every
  // particle is matched and within the tolerance of where it was mapped, all keep their
  // coverage; otherwise the packs are rebuilt anyway, and every particle that moved at all is
  // mapped anew (its lag starts again from 0), only the exactly unchanged ones keep theirs.
  void find_kept() {
    const std::size_t n = particles_.size();
    kept_.assign(n, -1);
    std::vector<MappedAt>& mapped = next_mapped_at_;
    mapped.resize(n);
    for (std::size_t p = 0; p < n; ++p)
      mapped[p] = {particles_[p].id, particles_[p].centre, particles_[p].radius};
    if (remap_tolerance_ >= 0.0) {  // (collective with a remap decision: on every block)
      const double tolerance = remap_tolerance_;
      bool by_index = true;  // the usual case: the same particles in the same order
      for (std::size_t p = 0; p < n && by_index; ++p)
        by_index = p < mapped_at_.size() && mapped_at_[p].id == particles_[p].id;
      if (!by_index) {
        previous_ids_.resize(mapped_at_.size());
        for (std::size_t q = 0; q < mapped_at_.size(); ++q)
          previous_ids_[q] = {mapped_at_[q].id, static_cast<int>(q)};
        std::sort(previous_ids_.begin(), previous_ids_.end());
      }
      // How far particle p is from where its match q was mapped: squared centre distance, radius.
      const auto moved = [&](std::size_t p, int q) {
        const MappedAt& before = mapped_at_[q];
        double moved2 = 0.0;
        for (int d = 0; d < D; ++d) {
          const double dx = particles_[p].centre[d] - before.centre[d];
          moved2 += dx * dx;
        }
        return std::pair<double, double>{moved2, std::fabs(particles_[p].radius - before.radius)};
      };
      bool remapping = false;
      for (std::size_t p = 0; p < n; ++p) {
        int q = static_cast<int>(p);
        if (!by_index) {
          const std::pair<long, int> key{particles_[p].id, -1};
          const auto it = std::upper_bound(previous_ids_.begin(), previous_ids_.end(), key);
          // an id listed twice is ambiguous: mapped anew
          const bool unique = it != previous_ids_.end() && it->first == key.first &&
                              (it + 1 == previous_ids_.end() || (it + 1)->first != key.first);
          q = unique ? it->second : -1;
        }
        kept_[p] = q;
        if (q < 0) {
          remapping = true;
          continue;
        }
        const auto [moved2, radius_change] = moved(p, q);
        remapping = remapping || moved2 > tolerance * tolerance || radius_change > tolerance;
      }
      if (any_block_remaps_) remapping = any_block_remaps_(remapping);
      for (std::size_t p = 0; p < n; ++p) {
        const int q = kept_[p];
        if (q < 0) continue;
        const auto [moved2, radius_change] = moved(p, q);
        if (remapping && (moved2 > 0.0 || radius_change > 0.0)) {
          kept_[p] = -1;
          continue;
        }
        mapped[p] = mapped_at_[q];
      }
    }
    mapped_at_.swap(mapped);
  }

  // One step of the IMB over the packs: pull from src, collide, write the lanes it owns to dst
  // and the momentum transfers of the pack's shares to its load segments; then sum the
  // particle loads.
  template <class F, Weighting Wt>
  void sweep(Block<L, T>& block) {
    const Index n_packs = static_cast<Index>(packs_.size());
    parallel_region(n_packs >= min_packs_for_threads, [&] {
      // Per-thread copies: no store can alias them, so nothing is reloaded per pack.
      // From lane 0 of a pack to lane 0 of its pull source and of its destination, and to lane
      // 0 of the line its pull source lies in (a shift step pulls from c_q,x before that line:
      // in it and the one next to it, which the pack before or after in the run shares), per
      // population.
      Index pull[L::Q], write[L::Q], pull_line[L::Q];
      for (int q = 0; q < L::Q; ++q) {
        pull[q] = block.src_offset(q) - block.neighbour_offset(q);
        write[q] = block.dst_offset(q);
        pull_line[q] = pull[q] + (block.shift_step() ? L::c[q][0] : 0);
      }
      const Relaxation<T> p = solver_.relaxation();
      const cell::Rates<T> rates = cell::rates_of_tau<F>(p);
      const SweepView view{block.data(), packs_.data(), input_.data(), segment_loads_.data(),
                           particles_.data()};
      const Index n = n_packs;
#pragma omp for schedule(static)
      for (Index k = 0; k < n; ++k) {
        // The packs are not contiguous in memory, so the hardware prefetcher loses the
        // streams at every gap: fetch the source lines of a later pack now.
        if (k + prefetch_distance < n)
          prefetch_sources(view.data + view.packs[k + prefetch_distance].base, pull_line);
        if (view.packs[k].shared)
          update_pack<F, Wt, true, false>(k, view, pull, write, p, rates);
        else if (view.packs[k].owner >= 0)
          update_pack<F, Wt, false, true>(k, view, pull, write, p, rates);
        else
          update_pack<F, Wt, false, false>(k, view, pull, write, p, rates);
      }
    });
    sum_loads();
  }

  // The arrays a sweep reads and writes, taken once per thread: the compiler cannot tell that
  // the lattice stores leave this object's members alone, and reloaded them per pack.
  struct SweepView {
    T* data;  // the block's populations
    const CoveredPack* packs;
    const T* input;
    double* segments;
    const Particle* particles;
  };

  static LBM_INLINE void prefetch_sources(const T* src, const Index* pull_line) {
    // A plain loop: GCC dropped the prefetches of a static_for lambda (no side effect to it).
    for (int q = 0; q < L::Q; ++q) __builtin_prefetch(src + pull_line[q]);
  }

  template <class F, Weighting Wt, bool Shared, bool Owned>
  LBM_INLINE void update_pack(Index k, const SweepView& view, const Index* pull, const Index* write,
                              const Relaxation<T>& p, const cell::Rates<T>& rates) {
    constexpr int Q = L::Q;
    const CoveredPack& pack = view.packs[k];
    T* slots = view.data + pack.base;  // read, then written in place (block.hpp)
    V f[Q];
    static_for<0, Q>([&](auto q) { f[q] = simd::load_once<V>(slots + pull[q]); });
    const T* in = view.input + pack.input;
    const V solid = simd::load<V>(in);
    SolidMoments<V> m;
    if constexpr (Owned) {  // u_s = v + omega x arm, arm_x = x - x_p of each lane's cell
      const Particle& owner = view.particles[pack.owner];
      const std::array<double, 3>&v = owner.velocity, &w = owner.angular_velocity;
      const double ay = pack.arm_yz[0], az = pack.arm_yz[1];
      const V arm_x = (T(pack.x0) + lane_index()) - T(pack.centre_x);  // (x0 + l) exact
      m.m1[0] = T(v[0] + (w[1] * az - w[2] * ay)) + V{};
      m.m1[1] = T(v[1]) + (T(w[2]) * arm_x - T(w[0] * az));
      if constexpr (D == 3) m.m1[2] = T(v[2]) + (T(w[0] * ay) - T(w[1]) * arm_x);
    } else {
      for (int d = 0; d < D; ++d) m.m1[d] = simd::load<V>(in + (1 + d) * W);
    }
    if constexpr (Shared)
      for (int c = 0; c < m2_count; ++c)
        m.covariance[m2_component[c]] = simd::load<V>(in + (1 + D + c) * W);
    V out[Q], b, rho, j[3], u[3];
    collide_covered<L, F, Wt, Shared>(f, solid, m, p, rates, out, b, rho, j, u);
    store_lanes(slots, write, out, pack.lanes);
    V g[D], b_rho;
    solid_momentum_transfer<L>(b, rho, j, u, g, b_rho);
    double* segment = view.segments + load_fields * std::size_t(pack.segment);
    if (pack.owner >= 0)
      owner_load(b, g, b_rho, m.m1,
                 {double(pack.x0) - pack.centre_x, pack.arm_yz[0], pack.arm_yz[1]}, segment);
    else
      share_loads(k, g, b_rho, segment);
  }

  // 0, 1, ..., W - 1.
  static LBM_INLINE V lane_index() {
    V lane{};
    for (int l = 0; l < W; ++l) lane[l] = T(l);
    return lane;
  }

  // The load of a pack's owner: the transfers t = g + b_rho u_s of its covered lanes summed,
  // F = -sum t, T = -sum (arm0 + lane x) x t = -(arm0 x sum t + x x sum lane t).
  static LBM_INLINE void owner_load(const V& b, const V* g, const V& b_rho, const V* us,
                                    const std::array<double, 3>& arm0, double* segment) {
    const V lane = lane_index();
    // The packs to reduce: t_x, t_y (t_z), lane t_y (lane t_z).
    V parts[2 * D - 1];
    for (int a = 0; a < D; ++a) {
      const V transfer = g[a] + b_rho * us[a];
      parts[a] = b > T(0) ? transfer : V{};  // other lanes may hold garbage
      if (a > 0) parts[D + a - 1] = lane * parts[a];
    }
    double sums[2 * D - 1];
    lanes_sums<2 * D - 1>(parts, sums);
    std::array<double, 3> sum{0, 0, 0}, lane_sum{0, 0, 0};
    for (int a = 0; a < D; ++a) sum[a] = sums[a];
    for (int a = 1; a < D; ++a) lane_sum[a] = sums[D + a - 1];
    const std::array<double, 3> moment = cross(arm0, sum);
    for (int a = 0; a < D; ++a) segment[a] = -sum[a];
    if constexpr (D == 2) {
      segment[2] = -(moment[2] + lane_sum[1]);
    } else {
      segment[3] = -moment[0];
      segment[4] = -(moment[1] - lane_sum[2]);
      segment[5] = -(moment[2] + lane_sum[1]);
    }
  }

  // Sum of the lanes of a pack by halving (a fixed order).
  static LBM_INLINE double lanes_sum(const V& v) {
    alignas(64) T x[W];
    std::memcpy(x, &v, sizeof(V));
    for (int width = W / 2; width >= 1; width /= 2)
      for (int l = 0; l < width; ++l) x[l] += x[l + width];
    return double(x[0]);
  }

  // lanes_sum of N packs, the same additions, four packs at a time for packs of 8 lanes: the
  // halving steps of four packs share their shuffles (interleaved halves, then quarters, then
  // neighbours).
  template <int N>
  static LBM_INLINE void lanes_sums(const V* v, double* sums) {
    int k = 0;
    if constexpr (W == 8) {
      using Index8 = std::int64_t __attribute__((vector_size(8 * sizeof(std::int64_t))));
      for (; N - k >= 3; k += 4) {  // a missing fourth pack is zero
        const V a = v[k], b = v[k + 1], c = v[k + 2], d = k + 3 < N ? v[k + 3] : V{};
        const V ab = __builtin_shuffle(a, b, Index8{0, 1, 2, 3, 8, 9, 10, 11}) +
                     __builtin_shuffle(a, b, Index8{4, 5, 6, 7, 12, 13, 14, 15});
        const V cd = __builtin_shuffle(c, d, Index8{0, 1, 2, 3, 8, 9, 10, 11}) +
                     __builtin_shuffle(c, d, Index8{4, 5, 6, 7, 12, 13, 14, 15});
        const V acbd = __builtin_shuffle(ab, cd, Index8{0, 1, 8, 9, 4, 5, 12, 13}) +
                       __builtin_shuffle(ab, cd, Index8{2, 3, 10, 11, 6, 7, 14, 15});
        const V r = __builtin_shuffle(acbd, Index8{0, 0, 2, 2, 4, 4, 6, 6}) +
                    __builtin_shuffle(acbd, Index8{1, 1, 3, 3, 5, 5, 7, 7});
        const int order[4] = {0, 2, 1, 3};  // r holds a, c, b, d in lanes 0, 2, 4, 6
        for (int m = 0; m < 4; ++m)
          if (k + order[m] < N) sums[k + order[m]] = double(r[2 * m]);
      }
    }
    for (; k < N; ++k) sums[k] = lanes_sum(v[k]);
  }

  // The loads of a pack without owner, share by share: t = w_n (g + b_rho u_s,n),
  // F -= t, T -= arm x t into the share's segment.
  LBM_INLINE void share_loads(Index k, const V* g, const V& b_rho, double* first_segment) {
    alignas(64) T lane_g[D][W], lane_b_rho[W];
    std::memcpy(lane_b_rho, &b_rho, sizeof(V));
    for (int a = 0; a < D; ++a) std::memcpy(lane_g[a], &g[a], sizeof(V));
    const std::size_t begin = k == 0 ? 0 : pack_share_end_[k - 1];
    const int first = packs_[k].segment;
    const int end = k + 1 < static_cast<Index>(packs_.size())
                        ? packs_[k + 1].segment
                        : static_cast<int>(segment_particle_.size());
    std::fill(first_segment, first_segment + load_fields * (end - first), 0.0);
    for (std::size_t s = begin; s < pack_share_end_[k]; ++s) {
      const PackShare& share = pack_shares_[s];
      std::array<double, 3> transfer{0, 0, 0};
      for (int a = 0; a < D; ++a)
        transfer[a] = share.weight * (double(lane_g[a][share.lane]) +
                                      double(lane_b_rho[share.lane]) * share.velocity[a]);
      const std::array<double, 3> moment = cross(share.arm, transfer);
      double* segment = first_segment + load_fields * (share.segment - first);
      for (int a = 0; a < D; ++a) segment[a] -= transfer[a];
      if constexpr (D == 2) {
        segment[2] -= moment[2];
      } else {
        for (int a = 0; a < 3; ++a) segment[3 + a] -= moment[a];
      }
    }
  }

  // Writes the lanes in `lanes` of a pack (population q to dst + write[q]): whole packs at
  // once, else each run of set lanes.
  static LBM_INLINE void store_lanes(T* dst, const Index* write, const V* out,
                                     std::uint32_t lanes) {
    constexpr std::uint32_t all = W == 32 ? ~0u : (1u << W) - 1u;
    if (lanes == all) {
      static_for<0, L::Q>([&](auto q) { simd::store(dst + write[q], out[q]); });
      return;
    }
    for (int k0 = 0; k0 < W;) {
      if (!(lanes >> k0 & 1u)) {
        ++k0;
        continue;
      }
      int k1 = k0;
      while (k1 < W && (lanes >> k1 & 1u)) ++k1;
      static_for<0, L::Q>([&](auto q) { simd::store_lanes(dst + write[q], out[q], k0, k1); });
      k0 = k1;
    }
  }

  // Each particle's load: its segments summed in increasing order.
  void sum_loads() {
    const int n = static_cast<int>(particles_.size());
    parallel_region(particle_segments_.size() >= min_segments_for_threads, [&] {
#pragma omp for schedule(static)
      for (int p = 0; p < n; ++p) {
        std::array<double, 3> force{0, 0, 0}, torque{0, 0, 0};
        for (std::size_t s = segment_begin_[p]; s < segment_begin_[p + 1]; ++s) {
          const double* segment = segment_loads_.data() + load_fields * particle_segments_[s];
          for (int a = 0; a < D; ++a) force[a] += segment[a];
          if constexpr (D == 2)
            torque[2] += segment[2];
          else
            for (int a = 0; a < 3; ++a) torque[a] += segment[3 + a];
        }
        loads_[p].force = force;
        loads_[p].torque = torque;
      }
    });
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

  static constexpr Index min_packs_for_threads = 256;
  static constexpr Index prefetch_distance = 2;
  static constexpr std::size_t min_segments_for_threads = 4096;

  SolverType& solver_;
  Weighting weighting_;
  void (ImmersedBoundary::*sweep_)(Block<L, T>&) = nullptr;
  std::vector<Particle> particles_;
  Coverage<L::D> coverage_;
  // What each particle of the last mapping was mapped with, and the remap rule
  // (set_remap_tolerance).
  struct MappedAt {
    long id;
    std::array<double, 3> centre;
    double radius;
  };
  double remap_tolerance_ = 0.0;
  std::function<bool(bool)> any_block_remaps_;
  std::vector<MappedAt> mapped_at_, next_mapped_at_;
  std::vector<int> kept_;
  std::vector<std::pair<long, int>> previous_ids_;
  std::vector<Index> cell_index_;      // block indices this sweep updates, increasing
  std::vector<Index> previous_index_;  // those of the previous mapping
  std::size_t covered_cells_ = 0;
  std::vector<CoveredPack> packs_;
  int mapped_particles_ = 0;
  bool refreshed_only_ = false;
  // What the packs were built for (scene_unchanged).
  struct Scene {
    bool mapped = false;
    Domain domain;
    CellWindow window;
    long solid_version = 0;
    T tau = 0;
    bool les = false;
    std::size_t particles = 0;
  } scene_;
  std::vector<T> input_;  // per pack: fields_single or fields_shared lines of W values
  std::vector<LaneShare> lane_shares_;       // of the shared pack being mapped
  double full_input_ = 0;                    // solid_input(1)
  std::vector<PackShare> pack_shares_;       // of the packs without owner, in pack order
  std::vector<std::size_t> pack_share_end_;  // shares of pack k end at pack_share_end_[k]
  std::vector<std::size_t> shared_packs_;    // the packs with shares, in increasing order
  std::vector<int> segment_particle_;        // particle of each load segment
  std::vector<double> segment_loads_;        // load_fields per segment: force, torque parts
  std::vector<std::size_t> segment_begin_;   // segments of particle p: [begin[p], begin[p + 1])
  std::vector<int> particle_segments_;
  std::vector<ParticleLoad> loads_;
};

}  // namespace lbm::imb

#endif
