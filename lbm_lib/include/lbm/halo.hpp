// Ghost-layer fill of the source buffer before each sweep: the one replaceable step of the
// time loop that knows about neighbours. PeriodicGhostFill serves a single block; a domain
// decomposition (MPI) implements GhostFill to exchange the faces it shares with other ranks.
#ifndef LBM_HALO_HPP
#define LBM_HALO_HPP

#include <algorithm>
#include <array>

#include "lbm/block.hpp"
#include "lbm/parallel.hpp"

namespace lbm {

template <class L, class T>
class GhostFill {
 public:
  virtual ~GhostFill() = default;
  // Fills the ghost layers of block.src() (all Q populations) that hold neighbour state.
  // Ghosts on non-periodic global faces are left to the boundary conditions.
  virtual void fill(Block<L, T>& block) = 0;

  // The same fill split in two, so that the sweep of cells which read no pending ghost can run
  // while messages travel: start() fills what it can and posts the rest, finish() completes it
  // (start then finish = fill). Without communication to hide there is no split: start() is
  // fill(), finish() does nothing and overlaps() is false.
  virtual void start(Block<L, T>& block) { fill(block); }
  virtual void finish(Block<L, T>&) {}
  virtual bool overlaps() const { return false; }
  // Which ghost layers start() leaves final, indexed like lbm::Face (2 axis + high side).
  virtual std::array<bool, 6> final_after_start() const { return {}; }
};

// Which populations a ghost fill must provide.
enum class GhostPopulations {
  crossing,  // only those the pull reads from a ghost: c_a = +1 in the low layer, -1 in the high
  all,       // all Q: needed where boundary extrapolation reads a ghost cell's full state
};

// Copies opposite interior layers into the ghost layers of each periodic axis, x then y then z,
// each copy spanning the ghosts of the other axes so that edges and corners wrap too.
template <class L, class T>
class PeriodicGhostFill : public GhostFill<L, T> {
 public:
  PeriodicGhostFill(std::array<bool, 3> periodic, GhostPopulations populations)
      : periodic_(periodic), populations_(populations) {}

  void fill(Block<L, T>& block) override {
    const int sign = populations_ == GhostPopulations::crossing ? 1 : 0;
    for (int a = 0; a < L::D; ++a) {
      if (!periodic_[a]) continue;
      const int n = block.extent()[a];
      copy_layer(block, a, n - 1, -1, sign);
      copy_layer(block, a, 0, n, -sign);
    }
  }

  // Copies layer `from` of axis `a` into layer `to` over the full extent of the other axes
  // (ghosts included): the populations with c[q][a] == sign, or all of them for sign = 0.
  // Public so that a decomposition can reuse it for the axes it does not split.
  static void copy_layer(Block<L, T>& block, int a, int from, int to, int sign) {
    const auto& n = block.extent();
    const auto& g = block.ghost();
    const int inner = a == 0 ? 1 : 0, outer = a == 2 ? 1 : 2;  // the other axes, low first
    const Index delta = (to - from) * block.stride(a);
    const Index inner_stride = block.stride(inner), outer_stride = block.stride(outer);
    int first[3];
    first[a] = from;
    first[inner] = -g[inner];
    first[outer] = -g[outer];
    const Index start = block.index(first[0], first[1], first[2]);
    const int count = n[inner] + 2 * g[inner];
    parallel_region(block.worth_threads(), [&] {
      for (int q = 0; q < L::Q; ++q) {
        if (sign != 0 && L::c[q][a] != sign) continue;
        T* f = block.src(q) + start;
#pragma omp for schedule(static)
        for (int j = 0; j < n[outer] + 2 * g[outer]; ++j) {
          T* line = f + j * outer_stride;
          if (inner == 0)  // a contiguous run along x
            std::copy(line, line + count, line + delta);
          else
            for (int i = 0; i < count; ++i) line[i * inner_stride + delta] = line[i * inner_stride];
        }
      }
    });
  }

 private:
  std::array<bool, 3> periodic_;
  GhostPopulations populations_;
};

}  // namespace lbm

#endif
