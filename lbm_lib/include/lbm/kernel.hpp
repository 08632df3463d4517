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
struct RowSpans {
  struct Span {
    int x0, x1;
  };
  std::vector<Index> row_begin;  // spans of row r: [row_begin[r], row_begin[r + 1])
  std::vector<Span> spans;
  // The periodic x seam (x_seam.hpp; XSeam::build fills it): per row, bit q set = in a shift step
  // read population q (c_x != 0) from its image; empty = no seam.
  std::vector<std::uint32_t> seam_reads;

  template <class B>
  void build(const B& block) {
    const int nx = block.nx(), ny = block.ny(), nz = block.nz();
    row_begin.assign(1, 0);
    spans.clear();
    seam_reads.clear();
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
    const cell::Rates<T> rates = cell::rates_of_tau<F>(p);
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
      // decomposition. The seam (x_seam.hpp) adds to the pack of x = 0 and to the one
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
