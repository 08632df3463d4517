// The bulk sweep: fused pull collide-stream over the fluid spans of every row,
//   dst_q(x) = collide( src_p(x - c_p) for all p )_q,
// in place (AA pattern, block.hpp), vectorised over x. Traffic is one read and one write of
// every population per cell update, both to the same cache line: 2 Q sizeof(T) bytes.
#ifndef LBM_KERNEL_HPP
#define LBM_KERNEL_HPP

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "lbm/block.hpp"
#include "lbm/collision.hpp"
#include "lbm/parallel.hpp"
#include "lbm/simd.hpp"

namespace lbm {

// Per-row lists of [x0, x1) intervals of cells the bulk sweep updates (flag == fluid).
// Rows are numbered r = y + ny * z. Built once per flag change, never per step.
//
// Optionally the periodic x seam (add_x_seam), for a block whose x axis wraps onto itself: in
// a shift step the sweep then reads a population that crosses x = 0 or x = nx from its periodic
// image (x = nx - 1 for the ghost x = -1, x = 0 for x = nx) instead of the ghost, and writes
// the populations that leave through x = nx or x = -1 to their images too, where the next
// (local) step reads them: the ghost fill can leave x out in both steps (it was 10% of a 128^3
// D3Q19 step: one element per row and population, two cache lines each, in a pass of its
// own). Safe in place: an image slot is read and written only by the one seam cell that also
// owns it in the AA pattern (the cell that would update it is a ghost).
struct RowSpans {
  struct Span {
    int x0, x1;
  };
  std::vector<Index> row_begin;  // spans of row r: [row_begin[r], row_begin[r + 1])
  std::vector<Span> spans;
  // Seam: per row, bit q set = in a shift step read population q (c_x != 0) from its image;
  // empty = no seam. A clear bit leaves the ghost to the boundaries (a wall ghost row, a solid
  // ghost cell).
  std::vector<std::uint32_t> seam_reads;
  // Where a cell at x = 0 or nx - 1 is neither swept nor solid (an IMB-covered cell), the
  // x ghosts of its row and the neighbouring rows, as copies ghost <- source of one population
  // (in src terms), made before each step by copy_seam_ghosts() in place of the x fill.
  struct GhostCopy {
    Index ghost, source;
    int q;
  };
  std::vector<GhostCopy> seam_copies;

  template <class B>
  void build(const B& block) {
    const int nx = block.nx(), ny = block.ny(), nz = block.nz();
    row_begin.assign(1, 0);
    spans.clear();
    seam_reads.clear();
    seam_copies.clear();
    for (int z = 0; z < nz; ++z)
      for (int y = 0; y < ny; ++y) {
        const std::uint8_t* fl = block.flags() + block.index(0, y, z);
        for (int x = 0; x < nx;) {
          if (fl[x] != fluid) {
            ++x;
            continue;
          }
          const int x0 = x;
          while (x < nx && fl[x] == fluid) ++x;
          spans.push_back({x0, x});
        }
        row_begin.push_back(static_cast<Index>(spans.size()));
      }
  }
  Index rows() const { return static_cast<Index>(row_begin.size()) - 1; }

  // The seam of a block whose x axis is periodic and not decomposed. `periodic_rows[a]`
  // (a = 1, 2): whether the ghost rows of axis a hold neighbour state (periodic) rather than
  // boundary populations.
  template <class B>
  void add_x_seam(const B& block, std::array<bool, 3> periodic_rows) {
    using L = typename B::Lattice;
    static_assert(L::Q <= 32, "one bit per population");
    const int n[3] = {block.nx(), block.ny(), block.nz()};
    seam_reads.assign(static_cast<std::size_t>(rows()), 0);
    seam_copies.clear();
    std::vector<bool> open_seam(static_cast<std::size_t>(rows()), false);
    const std::uint8_t* flags = block.flags();
    for (int z = 0; z < n[2]; ++z)
      for (int y = 0; y < n[1]; ++y) {
        const Index r = y + Index(n[1]) * z;
        for (int q = 0; q < L::Q; ++q) {
          const int cx = L::c[q][0], ys = y - L::c[q][1], zs = z - L::c[q][2];
          const bool row_y = (ys >= 0 && ys < n[1]) || periodic_rows[1];
          const bool row_z = (zs >= 0 && zs < n[2]) || periodic_rows[2];
          if (cx != 0 && row_y && row_z && flags[block.index(cx > 0 ? -1 : n[0], ys, zs)] != solid)
            seam_reads[r] |= 1u << q;
        }
        for (const int x : {0, n[0] - 1}) {
          bool swept = flags[block.index(x, y, z)] == solid;
          for (Index k = row_begin[r]; k < row_begin[r + 1]; ++k)
            swept = swept || (spans[k].x0 <= x && x < spans[k].x1);
          if (!swept) open_seam[static_cast<std::size_t>(r)] = true;
        }
      }
    // Rows next to an open seam (within one cell in y and z, periodic ones wrapping): their x
    // ghosts are copied as the x fill would (the y and z fill then carries them into the ghost
    // rows).
    auto wrap = [](int i, int m, bool periodic) { return periodic ? (i + m) % m : i; };
    for (int z = 0; z < n[2]; ++z)
      for (int y = 0; y < n[1]; ++y) {
        bool near = false;
        for (int dz = L::D == 3 ? -1 : 0; dz <= (L::D == 3 ? 1 : 0); ++dz)
          for (int dy = -1; dy <= 1; ++dy) {
            const int yy = wrap(y + dy, n[1], periodic_rows[1]);
            const int zz = wrap(z + dz, n[2], periodic_rows[2]);
            if (yy >= 0 && yy < n[1] && zz >= 0 && zz < n[2])
              near = near || open_seam[static_cast<std::size_t>(yy + Index(n[1]) * zz)];
          }
        if (!near) continue;
        for (int q = 0; q < L::Q; ++q) {
          const int cx = L::c[q][0];
          if (cx != 0)
            seam_copies.push_back({block.index(cx > 0 ? -1 : n[0], y, z),
                                   block.index(cx > 0 ? n[0] - 1 : 0, y, z), q});
        }
      }
  }

  // The x ghost copies of the open seam rows (seam_copies), as PeriodicGhostFill would make
  // them; before the y and z fill.
  template <class B>
  void copy_seam_ghosts(B& block) const {
    for (const GhostCopy& c : seam_copies) block.src(c.q)[c.ghost] = block.src(c.q)[c.source];
  }
};

// Updates every cell listed in `spans`: reads block.src(), writes block.dst(). Does not swap.
// Works on packs of one cache line of cells aligned to x = 0, in place (block.hpp): population q
// of a pack is read from and written back to the same W slots, the pack's own line in a local
// step and the slots one neighbour over in a shift step (unaligned by one cell where c_x != 0).
// Each pack prefetches the slots it will use `prefetch_lines` later: the hardware prefetcher
// alone does not keep Q in-place streams fed (doc/lbm_core.md, "What bounds the speed").
// Plain unaligned loads in the shift step: a load that only partly overlaps the pending store
// of the previous pack (two aligned lines joined, as a two-buffer pull may use) stalls on store
// forwarding (D2Q9 double: shift step at half the local step's speed).
// The ragged ends of a span are written lane by lane.
template <class L, class F, class T>
void collide_stream(Block<L, T>& block, const RowSpans& spans, const Relaxation<T>& relaxation) {
  constexpr int Q = L::Q;
  using V = typename simd::Pack<T>::type;
  constexpr int W = simd::Pack<T>::lanes;
  static_assert(W == Block<L, T>::line, "a pack is one cache line of cells");
  constexpr int prefetch_lines = 8;
  Index read[Q], write[Q];
  for (int q = 0; q < Q; ++q) {
    read[q] = block.src_offset(q) - block.neighbour_offset(q);
    write[q] = block.dst_offset(q);
  }
  T* __restrict f = block.data();
  const int nx = block.nx(), ny = block.ny();
  const Index rows = spans.rows(), next_row = block.stride(1);
  const bool seam = block.shift_step() && !spans.seam_reads.empty();
  const int seam_pack = (nx - 1) / W * W, seam_lane = nx - 1 - seam_pack;  // holds x = nx - 1
  parallel_region(block.worth_threads(), [&] {
    // Per-thread copies: no store can alias them, so nothing is reloaded per pack.
    const Relaxation<T> p = relaxation;
    const cell::Rates<T> rates = cell::rates_of_tau<F>(p.tau, p);
#pragma omp for schedule(static)
    for (Index r = 0; r < rows; ++r) {
      const Index row = block.index(0, static_cast<int>(r % ny), static_cast<int>(r / ny));
      // Slots of x = 0 of the row, per population: where it is pulled from, where it goes.
      const T* in[Q];
      T* out[Q];
      for (int q = 0; q < Q; ++q) {
        in[q] = f + read[q] + row;
        out[q] = f + write[q] + row;
      }
      const std::uint32_t images = seam ? spans.seam_reads[r] : 0;
      // The packs of a span run from the one holding x0 to the one holding x1 - 1; whole packs
      // get full stores, the part packs at either end masked ones. One copy of the collision
      // serves both, so that every cell sees the same instructions (floating-point contraction
      // included) wherever the span and pack boundaries fall: results do not depend on the block
      // decomposition. The seam (RowSpans::add_x_seam) adds to the pack of x = 0 and to the one
      // of x = nx - 1 (its lane `seam_lane`) the loads from and stores to the periodic images.
      for (Index s = spans.row_begin[r]; s < spans.row_begin[r + 1]; ++s) {
        const int x0 = spans.spans[s].x0, x1 = spans.spans[s].x1;
        for (int x = x0 / W * W; x < x1; x += W) {
          V v[Q];
          static_for<0, Q>([&](auto q) {
            __builtin_prefetch(in[q] + x + prefetch_lines * W, 1);
            v[q] = simd::load_once<V>(in[q] + x);
          });
          const bool first = seam && x == 0 && x0 == 0;
          const bool last = seam && x == seam_pack && x1 == nx;
          if (first)
            static_for<0, Q>([&](auto q) {
              if constexpr (L::c[q][0] == 1) {
                if (images >> q & 1u) simd::set_lane(v[q], 0, in[q] + nx);
                __builtin_prefetch(in[q] + nx + next_row);  // the next row's image
              }
            });
          if (last)
            static_for<0, Q>([&](auto q) {
              if constexpr (L::c[q][0] == -1)
                if (images >> q & 1u) simd::set_lane(v[q], seam_lane, in[q] - 1);
            });
          cell::collide<L, F>(v, p, rates);
          if (x >= x0 && x + W <= x1) {
            static_for<0, Q>([&](auto q) { simd::store(out[q] + x, v[q]); });
          } else {
            const int k0 = std::max(x0 - x, 0), k1 = std::min(x1 - x, W);
            static_for<0, Q>([&](auto q) { simd::store_lanes(out[q] + x, v[q], k0, k1); });
          }
          if (first)
            static_for<0, Q>([&](auto q) {
              if constexpr (L::c[q][0] == -1) simd::store_lanes(out[q] + nx, v[q], 0, 1);
            });
          if (last)
            static_for<0, Q>([&](auto q) {
              if constexpr (L::c[q][0] == 1)
                simd::store_lanes(out[q] - 1 - seam_lane, v[q], seam_lane, seam_lane + 1);
            });
        }
      }
    }
  });
}

}  // namespace lbm

#endif
