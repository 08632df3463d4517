// A block of lattice cells: one population buffer in structure-of-arrays layout (f[q][cell],
// x innermost, 64-byte aligned, padded strides), one ghost layer on every side (none in z for
// 2D lattices) and a per-cell flag array. A block owns the global index range
// [offset, offset + extent) of a global lattice, so a domain decomposition can place it.
//
// Streaming is in place, with the AA pattern (Bailey et al. 2009): steps alternate between a
// local step, which reads and writes only the cell's own slots, and a shift step, which reads
// and writes only the slots of its neighbours; every cell touches the same slots for reading
// and writing, so one buffer serves and each step moves 2 Q sizeof(T) bytes per cell. The
// stored state is the post-collision population S_q(x) of the last step, which sits at
//   slot opp(q) of cell x          after a local step ("swapped" layout), and at
//   slot q of cell x + c_q         after a shift step ("streamed" layout; also the initial one).
// src(q) and dst(q) hide this: src(q)[i] is S_q of cell i in the current layout, dst(q)[i] the
// slot where the coming step writes the new S_q of cell i. The streamed layout puts the state
// of edge and ghost cells up to two cells out, so the memory holds two ghost layers; the
// second is never a cell, only storage.
#ifndef LBM_BLOCK_HPP
#define LBM_BLOCK_HPP

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <new>
#include <stdexcept>
#include <string>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace lbm {

using Index = std::ptrdiff_t;
using Extent = std::array<int, 3>;

// The global index range [lo, hi) a block owns.
struct Box {
  std::array<long, 3> lo{0, 0, 0};
  std::array<long, 3> hi{0, 0, 0};
};

// Cell kinds in Block::flags(). Only `fluid` cells are updated by the bulk collide-stream sweep.
enum CellFlag : std::uint8_t {
  fluid = 0,
  solid = 1,     // obstacle cell: half-way bounce-back on every link into it
  excluded = 2,  // fluid cell updated by another sweep (e.g. particle-covered cells, IMB)
};

namespace detail {

// Large arrays are aligned to 2 MiB and marked for transparent huge pages: the sweep streams
// through 2 Q arrays at once, more pages than the TLB holds with 4 KiB pages.
constexpr std::size_t huge_page = std::size_t(2) << 20;

inline std::size_t alignment_for(std::size_t bytes) {
  return bytes >= 4 * huge_page ? huge_page : 64;
}

inline void* allocate_bytes(std::size_t bytes) {
  void* p = ::operator new (bytes, std::align_val_t{alignment_for(bytes)});
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (alignment_for(bytes) == huge_page) madvise(p, bytes, MADV_HUGEPAGE);  // a hint only
#endif
  return p;
}

struct AlignedFree {
  std::size_t bytes = 0;
  void operator()(void* p) const { ::operator delete (p, std::align_val_t{alignment_for(bytes)}); }
};

// Rounds `n` elements up to whole cache lines and then to an odd number of cache lines, so that
// no stride is a multiple of two lines (large power-of-two strides alias in the caches).
inline Index padded_stride(Index n, Index line) {
  Index lines = (n + line - 1) / line;
  if (lines % 2 == 0) ++lines;
  return lines * line;
}

}  // namespace detail

template <class L, class T = double>
class Block {
 public:
  using Lattice = L;
  using Real = T;
  static constexpr int D = L::D;
  static constexpr int Q = L::Q;
  static constexpr Index line = 64 / sizeof(T);  // elements per cache line

  // A block covering `owned` of a `global` lattice; by default the whole lattice.
  explicit Block(const Extent& global)
      : Block(global, Box{{0, 0, 0}, {global[0], global[1], global[2]}}) {}

  Block(const Extent& global, const Box& owned) : global_(global) {
    for (int a = 0; a < 3; ++a) {
      if (global[a] < 1)
        throw std::invalid_argument("lbm::Block: global size along axis " + std::to_string(a) +
                                    " is " + std::to_string(global[a]) + ", must be >= 1");
      if (owned.lo[a] < 0 || owned.hi[a] > global[a] || owned.hi[a] <= owned.lo[a])
        throw std::invalid_argument("lbm::Block: owned range [" + std::to_string(owned.lo[a]) +
                                    ", " + std::to_string(owned.hi[a]) + ") along axis " +
                                    std::to_string(a) + " is not a non-empty part of [0, " +
                                    std::to_string(global[a]) + ")");
      extent_[a] = static_cast<int>(owned.hi[a] - owned.lo[a]);
      offset_[a] = owned.lo[a];
    }
    if (D == 2 && global[2] != 1)
      throw std::invalid_argument("lbm::Block: a 2D lattice (" + std::string(L::name) +
                                  ") needs nz = 1, got " + std::to_string(global[2]));
    ghost_ = {1, 1, D == 3 ? 1 : 0};
    const int margin_z = 2 * ghost_[2];  // storage layers per side (see the streamed layout)
    // x = 0 starts a cache line; the ghosts x = -1 and -2 end the line before it.
    stride_[0] = 1;
    stride_[1] = detail::padded_stride(line + extent_[0] + 2, line);
    stride_[2] = detail::padded_stride(stride_[1] * (extent_[1] + 4), line);
    origin_ = line + 2 * stride_[1] + margin_z * stride_[2];
    cells_ = detail::padded_stride(origin_ + (extent_[2] + margin_z) * stride_[2], line);
    f_ = allocate<T>(Q * cells_);
    flags_ = allocate<std::uint8_t>(cells_);
    first_touch();
  }

  Block(const Block&) = delete;
  Block& operator=(const Block&) = delete;

  // Interior extent (owned cells), global offset of local cell (0,0,0), and the global size.
  int nx() const { return extent_[0]; }
  int ny() const { return extent_[1]; }
  int nz() const { return extent_[2]; }
  const Extent& extent() const { return extent_; }
  const std::array<long, 3>& offset() const { return offset_; }
  const Extent& global_size() const { return global_; }
  // Ghost width per axis (1, 1, 1 in 3D; 1, 1, 0 in 2D).
  const std::array<int, 3>& ghost() const { return ghost_; }

  // Linear index of local cell (x, y, z); ghosts included: x in [-1, nx], etc.
  Index index(int x, int y, int z = 0) const {
    return origin_ + x + y * stride_[1] + z * stride_[2];
  }
  Index stride(int axis) const { return stride_[axis]; }
  // Index offset of the neighbour in direction c[q].
  Index neighbour_offset(int q) const {
    return L::c[q][0] * stride_[0] + L::c[q][1] * stride_[1] + L::c[q][2] * stride_[2];
  }
  // Elements per population array (distance between f[q] and f[q+1]).
  Index cells() const { return cells_; }
  // Whether a sweep over this block is worth an OpenMP parallel region (small blocks lose more
  // to the fork/join than they gain).
  bool worth_threads() const { return Index(extent_[0]) * extent_[1] * extent_[2] >= 32768; }

  // Populations. src(q)[i] is the post-collision state S_q of cell i after the last step
  // (ghosts: what the ghost fill and boundaries put there); a step reads src, writes dst (the
  // same memory, slot by slot in the AA pattern) and calls swap(). Writing dst(q)[i] overwrites
  // a src slot in the footprint of cell i: only the sweep updating cell i may do it.
  T* src(int q) { return f_.get() + src_offset(q); }
  const T* src(int q) const { return f_.get() + src_offset(q); }
  T* dst(int q) { return f_.get() + dst_offset(q); }
  // Element offsets of src(q) and dst(q) from data(), for sweeps that address all Q at once.
  Index src_offset(int q) const { return layout_offset(q, streamed_); }
  Index dst_offset(int q) const { return layout_offset(q, !streamed_); }
  T* data() { return f_.get(); }
  const T* data() const { return f_.get(); }
  // Whether the coming step is a shift step (the state is in the swapped layout).
  bool shift_step() const { return !streamed_; }
  void swap() { streamed_ = !streamed_; }

  std::uint8_t* flags() { return flags_.get(); }
  const std::uint8_t* flags() const { return flags_.get(); }
  std::uint8_t flag(int x, int y, int z = 0) const { return flags_[index(x, y, z)]; }

  bool is_ghost(int x, int y, int z) const {
    return x < 0 || x >= extent_[0] || y < 0 || y >= extent_[1] || z < 0 || z >= extent_[2];
  }

 private:
  template <class U>
  static std::unique_ptr<U[], detail::AlignedFree> allocate(Index n) {
    const std::size_t bytes = sizeof(U) * std::size_t(n);
    return std::unique_ptr<U[], detail::AlignedFree>(static_cast<U*>(detail::allocate_bytes(bytes)),
                                                     detail::AlignedFree{bytes});
  }

  Index layout_offset(int q, bool streamed) const {
    return streamed ? q * cells_ + neighbour_offset(q) : L::opp[q] * cells_;
  }

  // Zero the populations and the flags row by row in the threads that will sweep them, so the
  // pages land on their memory (first touch).
  void first_touch() {
    const Index row = stride_[1];
    const Index total = cells_;
    const Index rows = (total + row - 1) / row;
    T* f = f_.get();
    std::uint8_t* fl = flags_.get();
#pragma omp parallel for schedule(static) if (worth_threads())
    for (Index r = 0; r < rows; ++r) {
      const Index begin = r * row;
      const Index end = begin + row < total ? begin + row : total;
      for (Index i = begin; i < end; ++i) fl[i] = fluid;
      for (int q = 0; q < Q; ++q)
        for (Index i = begin; i < end; ++i) f[q * total + i] = T(0);
    }
  }

  Extent global_;
  Extent extent_{};
  std::array<long, 3> offset_{};
  std::array<int, 3> ghost_{};
  std::array<Index, 3> stride_{};
  Index origin_ = 0;
  Index cells_ = 0;
  bool streamed_ = true;
  std::unique_ptr<T[], detail::AlignedFree> f_;
  std::unique_ptr<std::uint8_t[], detail::AlignedFree> flags_;
};

}  // namespace lbm

#endif
