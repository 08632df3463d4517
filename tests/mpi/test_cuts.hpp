// Uneven cut planes for tests, chosen from the rank count: 1 rank none, 2 ranks one x cut,
// 3 ranks two x cuts, 4 ranks one x and one y cut (none at a middle).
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
  const int x1 = size[0] / 3 + 1, x2 = (2 * size[0]) / 3 + 2, y1 = size[1] / 4 + 1;
  switch (ranks) {
    case 1:
      break;
    case 2:
      cuts[0] = {x1};
      break;
    case 3:
      cuts[0] = {x1, x2};
      break;
    case 4:
      cuts[0] = {x2}, cuts[1] = {y1};
      break;
    default:
      throw std::invalid_argument("tests run on 1 to 4 ranks, not " + std::to_string(ranks));
  }
  return lbm::mpi::Decomposition(size, cuts, periodic);
}

}  // namespace bplbm

#endif
