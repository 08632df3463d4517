// Uneven cut planes for tests, chosen from the rank count: 1 rank none, 2 ranks one cut,
// 3 ranks two cuts, 4 ranks one cut on each of two axes (none at a middle). 2D lattices are
// cut along x (then y), 3D lattices along z (then y), so every axis is cut by some test.
#ifndef BPLBM_TESTS_MPI_TEST_CUTS_HPP
#define BPLBM_TESTS_MPI_TEST_CUTS_HPP

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "lbm/mpi/decomposition.hpp"

namespace bplbm {

inline lbm::mpi::Decomposition uneven_decomposition(std::array<int, 3> size, int ranks,
                                                    std::array<bool, 3> periodic) {
  std::array<std::vector<int>, 3> cuts;
  const int a = size[2] > 1 ? 2 : 0;
  const int c1 = size[a] / 3 + 1, c2 = (2 * size[a]) / 3 + 1, y1 = size[1] / 4 + 1;
  switch (ranks) {
    case 1:
      break;
    case 2:
      cuts[a] = {c1};
      break;
    case 3:
      cuts[a] = {c1, c2};
      break;
    case 4:
      cuts[a] = {c2}, cuts[1] = {y1};
      break;
    default:
      throw std::invalid_argument("tests run on 1 to 4 ranks, not " + std::to_string(ranks));
  }
  return lbm::mpi::Decomposition(size, cuts, periodic);
}

}  // namespace bplbm

#endif
