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

namespace lbm::mpi {

// Half-open range of global cell indices [lo, hi) per axis.
struct Box {
  std::array<int, 3> lo{0, 0, 0};
  std::array<int, 3> hi{0, 0, 0};

  int extent(int axis) const { return hi[axis] - lo[axis]; }
  std::int64_t cells() const {
    return std::int64_t(extent(0)) * std::int64_t(extent(1)) * std::int64_t(extent(2));
  }
  bool operator==(const Box& other) const { return lo == other.lo && hi == other.hi; }
};

class Decomposition {
 public:
  // `cuts[a]` are the interior cut planes of axis a: values in (0, global_size[a]).
  // Throws std::invalid_argument naming the offending value.
  Decomposition(std::array<int, 3> global_size, std::array<std::vector<int>, 3> cuts,
                std::array<bool, 3> periodic);

  // Cut planes from LIGGGHTS-style fractions (xsplit: the n-1 interior cut positions as
  // fractions of the length), rounded to the nearest cell.
  static std::vector<int> cuts_from_fractions(int cells, const std::vector<double>& fractions);
  // n blocks as even as possible (the first cells % n blocks get one cell more).
  static std::vector<int> even_cuts(int cells, int blocks);

  const std::array<int, 3>& global_size() const { return global_size_; }
  const std::array<bool, 3>& periodic() const { return periodic_; }
  std::array<int, 3> blocks_per_axis() const;
  int ranks() const;

  std::array<int, 3> block_coords(int rank) const;
  int rank_of(std::array<int, 3> block_coords) const;
  Box box(int rank) const;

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
