#include "lbm/mpi/decomposition.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace lbm::mpi {

namespace {
const char* axis_name(int axis) {
  return axis == 0 ? "x" : axis == 1 ? "y" : "z";
}
}  // namespace

Decomposition::Decomposition(std::array<int, 3> global_size, std::array<std::vector<int>, 3> cuts,
                             std::array<bool, 3> periodic)
    : global_size_(global_size), periodic_(periodic) {
  for (int a = 0; a < 3; ++a) {
    if (global_size[a] < 1)
      throw std::invalid_argument(std::string("Decomposition: global size along ") + axis_name(a) +
                                  " is " + std::to_string(global_size[a]) + ", must be >= 1");
    planes_[a].push_back(0);
    for (int cut : cuts[a]) {
      if (cut <= planes_[a].back() || cut >= global_size[a])
        throw std::invalid_argument(std::string("Decomposition: cut plane ") + std::to_string(cut) +
                                    " along " + axis_name(a) + " is not inside (" +
                                    std::to_string(planes_[a].back()) + ", " +
                                    std::to_string(global_size[a]) +
                                    "); cuts must be strictly increasing interior "
                                    "cell indices");
      planes_[a].push_back(cut);
    }
    planes_[a].push_back(global_size[a]);
  }
}

std::vector<int> Decomposition::even_cuts(int cells, int blocks) {
  if (blocks < 1 || blocks > cells)
    throw std::invalid_argument("Decomposition: " + std::to_string(blocks) + " blocks for " +
                                std::to_string(cells) + " cells; need 1 <= blocks <= cells");
  std::vector<int> cuts;
  int position = 0;
  for (int b = 0; b + 1 < blocks; ++b) {
    position += cells / blocks + (b < cells % blocks ? 1 : 0);
    cuts.push_back(position);
  }
  return cuts;
}

std::array<int, 3> Decomposition::blocks_per_axis() const {
  return {int(planes_[0].size()) - 1, int(planes_[1].size()) - 1, int(planes_[2].size()) - 1};
}

int Decomposition::ranks() const {
  const auto n = blocks_per_axis();
  return n[0] * n[1] * n[2];
}

std::array<int, 3> Decomposition::block_coords(int rank) const {
  if (rank < 0 || rank >= ranks())
    throw std::invalid_argument("Decomposition: rank " + std::to_string(rank) + " outside [0, " +
                                std::to_string(ranks()) + ")");
  const auto n = blocks_per_axis();
  return {rank % n[0], (rank / n[0]) % n[1], rank / (n[0] * n[1])};
}

int Decomposition::rank_of(std::array<int, 3> b) const {
  const auto n = blocks_per_axis();
  return b[0] + n[0] * (b[1] + n[1] * b[2]);
}

Box Decomposition::box(int rank) const {
  const auto b = block_coords(rank);
  Box box;
  for (int a = 0; a < 3; ++a) {
    box.lo[a] = planes_[a][b[a]];
    box.hi[a] = planes_[a][b[a] + 1];
  }
  return box;
}

Box Decomposition::whole() const {
  return Box{{0, 0, 0}, {global_size_[0], global_size_[1], global_size_[2]}};
}

int Decomposition::neighbor(int rank, int axis, int side) const {
  auto b = block_coords(rank);
  const int n = blocks_per_axis()[axis];
  b[axis] += side;
  if (b[axis] < 0 || b[axis] >= n) {
    if (!periodic_[axis]) return -1;
    b[axis] = (b[axis] + n) % n;
  }
  return rank_of(b);
}

}  // namespace lbm::mpi
