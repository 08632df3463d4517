// Boundary conditions, applied from precomputed lists to the SOURCE populations (Block::src)
// before the pull sweep: each entry writes the ghost (or solid-cell) populations that a fluid
// cell will pull, so the bulk sweep never tests a cell. Order per step: halo/periodic ghost fill
// (halo.hpp; an overlapped step applies the entries whose cells the fill has finished once it
// has started, before its interior sweep, the others after it), then
//   1. ghost cells of velocity / pressure / outflow faces (non-equilibrium extrapolation,
//      Guo, Zheng & Shi 2002; outflow copies the inner neighbour), then
//   2. half-way bounce-back links into walls and solid cells (Ladd 1994, moving-wall term).
//
// Edges and corners: a ghost cell outside several boundary faces is a wall if any of them is a
// wall (the first wall face in Face order gives the wall velocity); otherwise it is
// extrapolated from the nearest interior cell with the values of the first such face.
#ifndef LBM_BOUNDARY_HPP
#define LBM_BOUNDARY_HPP

#include <algorithm>
#include <array>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "lbm/block.hpp"
#include "lbm/collision.hpp"

namespace lbm {

enum class Face { xlo = 0, xhi, ylo, yhi, zlo, zhi };
enum class BoundaryType { periodic, wall, velocity, pressure, outflow };

inline const char* to_string(Face f) {
  static const char* names[] = {"xlo", "xhi", "ylo", "yhi", "zlo", "zhi"};
  return names[static_cast<int>(f)];
}
inline const char* to_string(BoundaryType t) {
  static const char* names[] = {"periodic", "wall", "velocity", "pressure", "outflow"};
  return names[static_cast<int>(t)];
}
inline int axis_of(Face f) {
  return static_cast<int>(f) / 2;
}
inline bool is_high(Face f) {
  return static_cast<int>(f) % 2 == 1;
}

// Velocity as a function of the global cell coordinates (cell centres at integers; the ghost
// layer of a face is at -1 or n).
using VelocityProfile = std::function<std::array<double, 3>(double x, double y, double z)>;

// What one face of the global lattice is: periodic (default), a wall moving with `velocity`,
// a velocity inlet (`velocity` or `profile`), a pressure boundary at `density`, an outflow.
struct FaceSpec {
  BoundaryType type = BoundaryType::periodic;
  std::array<double, 3> velocity{0, 0, 0};
  double density = 1;
  VelocityProfile profile;  // optional; overrides `velocity` for velocity faces

  static FaceSpec periodic() { return {}; }
  static FaceSpec wall(std::array<double, 3> u = {0, 0, 0}) {
    return {BoundaryType::wall, u, 1, {}};
  }
  static FaceSpec inflow(std::array<double, 3> u) { return {BoundaryType::velocity, u, 1, {}}; }
  static FaceSpec inflow(VelocityProfile profile) {
    return {BoundaryType::velocity, {0, 0, 0}, 1, std::move(profile)};
  }
  static FaceSpec pressure(double density) {
    return {BoundaryType::pressure, {0, 0, 0}, density, {}};
  }
  static FaceSpec outflow() { return {BoundaryType::outflow, {0, 0, 0}, 1, {}}; }
};

using FaceSpecs = std::array<FaceSpec, 6>;

// Throws std::invalid_argument unless periodic faces come in pairs and 2D lattices have
// periodic z faces.
inline void validate(const FaceSpecs& faces, int dimension) {
  for (int a = 0; a < 3; ++a) {
    const bool lo = faces[2 * a].type == BoundaryType::periodic;
    const bool hi = faces[2 * a + 1].type == BoundaryType::periodic;
    if (lo != hi)
      throw std::invalid_argument(
          std::string("lbm: face ") + to_string(Face(2 * a)) + " is " +
          to_string(faces[2 * a].type) + " but " + to_string(Face(2 * a + 1)) + " is " +
          to_string(faces[2 * a + 1].type) + "; periodic faces must come in pairs");
    if (a == 2 && dimension == 2 && !lo)
      throw std::invalid_argument("lbm: a 2D lattice has no z faces; zlo/zhi must stay periodic");
  }
  for (const FaceSpec& f : faces)
    if (f.type == BoundaryType::pressure && !(f.density > 0))
      throw std::invalid_argument("lbm: pressure boundary density " + std::to_string(f.density) +
                                  " must be > 0");
}

template <class L, class T>
class Boundaries {
 public:
  // Builds the lists for `block` from the faces of the global lattice and the block's flags
  // (solid cells, ghost cells included). rho0 is the wall density of the moving-wall term.
  void build(const Block<L, T>& block, const FaceSpecs& faces, T rho0) {
    validate(faces, L::D);
    ghost_cells_.clear();
    links_.clear();
    flux_links_.clear();
    const auto& n = block.extent();
    const auto& g = block.ghost();
    // Faces of this block that lie on a non-periodic global boundary.
    std::array<bool, 6> on_boundary{};
    for (int f = 0; f < 6; ++f) {
      const int a = f / 2;
      const bool at_edge =
          f % 2 == 0 ? block.offset()[a] == 0 : block.offset()[a] + n[a] == block.global_size()[a];
      on_boundary[f] = at_edge && faces[f].type != BoundaryType::periodic;
    }
    // Boundary faces that local cell (x, y, z) lies outside of, as a bit mask.
    auto outside = [&](int x, int y, int z) {
      const int c[3] = {x, y, z};
      unsigned mask = 0;
      for (int a = 0; a < 3; ++a) {
        if (c[a] < 0 && on_boundary[2 * a]) mask |= 1u << (2 * a);
        if (c[a] >= n[a] && on_boundary[2 * a + 1]) mask |= 1u << (2 * a + 1);
      }
      return mask;
    };
    // The faces whose ghost fill writes local cell (x, y, z), as a bit mask: the block's faces
    // it lies outside of that are not boundary faces.
    auto fill_faces = [&](int x, int y, int z) {
      const int c[3] = {x, y, z};
      unsigned mask = 0;
      for (int a = 0; a < 3; ++a) {
        if (c[a] < 0 && !on_boundary[2 * a]) mask |= 1u << (2 * a);
        if (c[a] >= n[a] && !on_boundary[2 * a + 1]) mask |= 1u << (2 * a + 1);
      }
      return mask;
    };
    auto first_wall = [&](unsigned mask) {
      for (int f = 0; f < 6; ++f)
        if ((mask >> f & 1u) && faces[f].type == BoundaryType::wall) return f;
      return -1;
    };
    // 1. Ghost cells extrapolated from the interior.
    for (int z = -g[2]; z < n[2] + g[2]; ++z)
      for (int y = -g[1]; y < n[1] + g[1]; ++y)
        for (int x = -g[0]; x < n[0] + g[0]; ++x) {
          const unsigned mask = outside(x, y, z);
          if (mask == 0 || first_wall(mask) >= 0) continue;
          int f = 0;
          while (!(mask >> f & 1u)) ++f;
          const FaceSpec& spec = faces[f];
          // Reference: one cell inward along each boundary axis (ghosts of periodic or
          // decomposed axes stay, they hold the neighbour's state).
          int r[3] = {x, y, z};
          for (int a = 0; a < 3; ++a) {
            if (mask >> (2 * a) & 1u) r[a] = 0;
            if (mask >> (2 * a + 1) & 1u) r[a] = n[a] - 1;
          }
          GhostCell cell{block.index(x, y, z),
                         block.index(r[0], r[1], r[2]),
                         spec.type,
                         T(spec.density),
                         {T(spec.velocity[0]), T(spec.velocity[1]), T(spec.velocity[2])},
                         fill_faces(x, y, z) | fill_faces(r[0], r[1], r[2]),
                         flux_links_.size(),
                         0};
          // The populations this ghost and the block's own fluid cells exchange.
          for (int q = 1; q < L::Q; ++q) {
            const int cx = x + L::c[q][0], cy = y + L::c[q][1], cz = z + L::c[q][2];
            if (cx < 0 || cx >= n[0] || cy < 0 || cy >= n[1] || cz < 0 || cz >= n[2]) continue;
            if (block.flag(cx, cy, cz) == solid) continue;
            flux_links_.push_back({block.index(cx, cy, cz), q});
            ++cell.flux_count;
          }
          if (spec.type == BoundaryType::velocity && spec.profile) {
            const auto u =
                spec.profile(double(x + block.offset()[0]), double(y + block.offset()[1]),
                             double(z + block.offset()[2]));
            for (int a = 0; a < 3; ++a) cell.u[a] = T(u[a]);
          }
          ghost_cells_.push_back(cell);
        }
    // 2. Bounce-back links from every non-solid interior cell into walls and solid cells.
    for (int z = 0; z < n[2]; ++z)
      for (int y = 0; y < n[1]; ++y)
        for (int x = 0; x < n[0]; ++x) {
          if (block.flag(x, y, z) == solid) continue;
          for (int q = 1; q < L::Q; ++q) {
            const int sx = x - L::c[q][0], sy = y - L::c[q][1], sz = z - L::c[q][2];
            const unsigned mask = outside(sx, sy, sz);
            const int wall = mask ? first_wall(mask) : -1;
            std::array<double, 3> uw{0, 0, 0};
            if (wall >= 0)
              uw = faces[wall].velocity;
            else if (mask != 0 || block.flag(sx, sy, sz) != solid)
              continue;
            // Ladd (1994): f_q(x) = f*_opp(q)(x) + 2 w_q rho0 c_q.u_w / cs2.
            const double cu = L::c[q][0] * uw[0] + L::c[q][1] * uw[1] + L::c[q][2] * uw[2];
            links_.push_back({block.index(sx, sy, sz), block.index(x, y, z), q,
                              T(2 * L::w[q] * rho0 * cu / L::cs2), fill_faces(sx, sy, sz)});
          }
        }
    order_for_fill({});
  }

  // Orders the lists for an overlapped step: first the entries that touch only cells of the
  // block, its boundary ghosts and ghosts of the faces `final` after GhostFill::start() (in
  // Face order), then the others.
  void order_for_fill(const std::array<bool, 6>& final) {
    unsigned pending = 0;
    for (int f = 0; f < 6; ++f)
      if (!final[f]) pending |= 1u << f;
    auto ready = [pending](const auto& entry) { return (entry.fill_faces & pending) == 0; };
    ready_ghost_cells_ =
        std::size_t(std::stable_partition(ghost_cells_.begin(), ghost_cells_.end(), ready) -
                    ghost_cells_.begin());
    ready_links_ =
        std::size_t(std::stable_partition(links_.begin(), links_.end(), ready) - links_.begin());
  }

  // Writes the boundary populations into the source populations of `block` (post-collision
  // state; `force` is the body force density, zero without forcing).
  void apply(Block<L, T>& block, const T* force) {
    apply_ready(block, force);
    apply_rest(block, force);
  }
  // An overlapped step in two parts (order_for_fill): the entries ready once the fill has
  // started, applied before any sweep of the step (the interior sweep writes into the slots of
  // border and ghost cells that they read), and the rest once the fill is finished.
  void apply_ready(Block<L, T>& block, const T* force) {
    // What the block's cells send into the extrapolated ghosts leaves it (no cell pulls it back).
    const T* f[L::Q];
    for (int q = 0; q < L::Q; ++q) f[q] = block.src(q);
    for (const FluxLink& l : flux_links_) outflow_ += double(f[L::opp[l.q]][l.cell]);
    apply(block, force, 0, ready_ghost_cells_, 0, ready_links_);
  }
  void apply_rest(Block<L, T>& block, const T* force) {
    apply(block, force, ready_ghost_cells_, ghost_cells_.size(), ready_links_, links_.size());
  }

  // Mass (lattice units) that has left the block through its velocity, pressure and outflow
  // faces (out minus in, summed over every apply since the object was made): with sources
  // and a closed rest, the block's mass changes by what the sources add minus this.
  double outflow() const { return outflow_; }

 private:
  void apply(Block<L, T>& block, const T* force, std::size_t cells_begin, std::size_t cells_end,
             std::size_t links_begin, std::size_t links_end) {
    T* f[L::Q];
    for (int q = 0; q < L::Q; ++q) f[q] = block.src(q);
    for (std::size_t k = cells_begin; k < cells_end; ++k) {
      const GhostCell& c = ghost_cells_[k];
      if (c.type == BoundaryType::outflow) {
        for (int q = 0; q < L::Q; ++q) f[q][c.ghost] = f[q][c.reference];
      } else {
        // Non-equilibrium extrapolation (Guo, Zheng & Shi 2002, eq. 9):
        // f_q(ghost) = f_q^eq(rho_b, u_b) + [f_q(ref) - f_q^eq(rho_ref, u_ref)].
        T fr[L::Q], rho, j[3], u[3], eq_ref[L::Q], eq_b[L::Q];
        for (int q = 0; q < L::Q; ++q) fr[q] = f[q][c.reference];
        cell::moments<L>(fr, rho, j);
        cell::velocity<true>(rho, j, force, T(-1), u);
        cell::equilibrium<L>(rho, u, eq_ref);
        if (c.type == BoundaryType::velocity)
          cell::equilibrium<L>(rho, c.u, eq_b);
        else
          cell::equilibrium<L>(c.rho, u, eq_b);
        for (int q = 0; q < L::Q; ++q) f[q][c.ghost] = eq_b[q] + fr[q] - eq_ref[q];
      }
      // What the block's cells will pull from this ghost enters it.
      for (std::size_t l = c.flux_begin; l < c.flux_begin + c.flux_count; ++l)
        outflow_ -= double(f[flux_links_[l].q][c.ghost]);
    }
    for (std::size_t k = links_begin; k < links_end; ++k) {
      const Link& l = links_[k];
      f[l.q][l.ghost] = f[L::opp[l.q]][l.fluid] + l.wall_term;
    }
  }

  struct GhostCell {
    Index ghost, reference;
    BoundaryType type;
    T rho;
    T u[3];
    unsigned fill_faces;  // the faces whose ghost fill writes the ghost or the reference
    std::size_t flux_begin, flux_count;  // its flux_links_
  };
  // Fluid cell `cell` of the block pulls population q from a ghost cell (c_q points from the
  // ghost to the cell) and sends it opp(q).
  struct FluxLink {
    Index cell;
    int q;
  };
  // The population q that fluid cell `fluid` pulls from `ghost` (a wall ghost or solid cell).
  struct Link {
    Index ghost, fluid;
    int q;
    T wall_term;
    unsigned fill_faces;  // the faces whose ghost fill writes the ghost (a solid cell there)
  };
  std::vector<GhostCell> ghost_cells_;
  std::vector<Link> links_;
  std::vector<FluxLink> flux_links_;
  std::size_t ready_ghost_cells_ = 0, ready_links_ = 0;
  double outflow_ = 0.0;
};

}  // namespace lbm

#endif
