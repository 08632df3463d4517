// Block decomposition of a global lattice along given cut planes per axis.
//
// The caller supplies the global lattice size, the interior cut planes of each axis (global
// cell indices, strictly increasing; uneven cuts allowed, as LIGGGHTS xsplit/ysplit/zsplit
// give) and which axes are periodic. Block (i, j, k) of the resulting grid belongs to rank
// i + nx_blocks * (j + ny_blocks * k) (x fastest, as LAMMPS' default processor map).
#ifndef LBM_MPI_DECOMPOSITION_HPP
#define LBM_MPI_DECOMPOSITION_HPP

#include <array>
#include <cstdint>
#include <vector>

#include "lbm/block.hpp"

namespace lbm::mpi {

// Cells of a box (lbm::Box, the global index range [lo, hi) a block owns) along one axis, and
// in all.
inline int extent(const Box& box, int axis) {
  return int(box.hi[axis] - box.lo[axis]);
}
inline std::int64_t cell_count(const Box& box) {
  return std::int64_t(extent(box, 0)) * extent(box, 1) * extent(box, 2);
}

class Decomposition {
 public:
  // `cuts[a]` are the interior cut planes of axis a: values in (0, global_size[a]).
  // Throws std::invalid_argument naming the offending value.
  Decomposition(std::array<int, 3> global_size, std::array<std::vector<int>, 3> cuts,
                std::array<bool, 3> periodic);

  // n blocks as even as possible (the first cells % n blocks get one cell more).
  static std::vector<int> even_cuts(int cells, int blocks);

  const std::array<int, 3>& global_size() const { return global_size_; }
  const std::array<bool, 3>& periodic() const { return periodic_; }
  std::array<int, 3> blocks_per_axis() const;
  int ranks() const;

  std::array<int, 3> block_coords(int rank) const;
  int rank_of(std::array<int, 3> block_coords) const;
  Box box(int rank) const;
  // The whole lattice.
  Box whole() const;

  // The rank across the face (axis, side = -1 or +1) of `rank`'s block, or -1 at a
  // non-periodic domain boundary. May be `rank` itself on a periodic axis with one block.
  int neighbor(int rank, int axis, int side) const;

 private:
  std::array<int, 3> global_size_;
  std::array<std::vector<int>, 3> planes_;  // 0, cuts..., global_size per axis
  std::array<bool, 3> periodic_;
};

}  // namespace lbm::mpi

#endif
