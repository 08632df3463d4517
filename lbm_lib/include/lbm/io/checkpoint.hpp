// Checkpoint/restart of the populations in a format independent of the decomposition.
//
// File layout (little-endian, version 2): a 160-byte header, then the populations in global
// index order, population-major: f[q][z][y][x] for q = 0..Q-1 over the whole lattice, each
// value `real_size` bytes. Header:
//   0  char[8]  magic "BPLBMCKP"       40  int64[3] global size nx, ny, nz
//   8  uint32   format version (2)     64  int64    time step
//   12 uint32   Q                      72  double[4] units dx, dt, rho, tau
//   16 uint32   real size (4 or 8)     104 double[3] origin (lower corner of the lattice)
//   20 uint32   reserved (0)           128 uint64   payload checksum
//   24 char[16] lattice name           136 uint64   header checksum (of bytes 0..135)
//                                      144 reserved (0)
// Checksums are position-keyed sums mod 2^64: sum over values v at global position g of
// mix(bits(v) ^ mix(g)), mix = the splitmix64 finaliser (Steele, Lea & Flood 2014). The sum
// is independent of the order of summation, so each rank checksums what it owns and one
// reduction gives the file's checksum; any changed, swapped or lost value changes it.
//
// Each rank writes and reads only the cells it owns (MPI-IO collective writes with a subarray
// view per population; one rank uses plain stdio without MPI calls). Nothing is gathered.
// The file is written as "<path>.tmp" and renamed when complete.
#ifndef LBM_IO_CHECKPOINT_HPP
#define LBM_IO_CHECKPOINT_HPP

#include <array>
#include <cstdint>
#include <string>

#include "lbm/mpi/communicator.hpp"
#include "lbm/mpi/decomposition.hpp"

namespace lbm::io {

// Physical scales of the run (lattice units are 1) and where its lattice lies; compared exactly
// on restart (a lattice of the same size moved elsewhere is another fluid).
struct UnitParameters {
  double dx = 1.0;                              // lattice spacing [m]
  double dt = 1.0;                              // time step [s]
  double rho = 1.0;                             // reference density [kg/m^3]
  double tau = 1.0;                             // BGK relaxation time (lattice units)
  std::array<double, 3> origin{0.0, 0.0, 0.0};  // lower corner of the lattice [m]
  bool same_scales(const UnitParameters& o) const {
    return dx == o.dx && dt == o.dt && rho == o.rho && tau == o.tau;
  }
};

struct CheckpointHeader {
  std::string lattice;  // e.g. "D3Q19", at most 15 characters
  int q = 0;
  int real_size = 0;  // sizeof(T) of the populations
  std::array<int, 3> global_size{0, 0, 0};
  long step = 0;
  UnitParameters units;
};

// The populations of a block over its owned cells: population q of owned cell (i, j, k)
// (relative to the owned box, x innermost) is first[q][i + j * stride_y + k * stride_z].
// Optionally `flags` (same cell indexing) marks cells whose populations carry no state: cells
// with flag `stateless` (solid cells, whose populations bounce-back rewrites before any fluid
// cell reads them) are written as 0, so the file does not depend on which rank last touched
// them.
template <typename T>
struct PopulationView {
  static constexpr int max_q = 27;
  std::array<T*, max_q> first{};
  std::int64_t stride_y = 0;
  std::int64_t stride_z = 0;
  const std::uint8_t* flags = nullptr;
  std::uint8_t stateless = 0;
};

inline constexpr std::size_t kCheckpointHeaderBytes = 160;

// Collective. Writes the populations of every rank's owned box (decomposition.box(rank)) with
// `header` (q, real_size = sizeof(T), global size as the decomposition's). Throws
// std::runtime_error naming the path on an I/O error, std::invalid_argument on an
// inconsistent header.
template <typename T>
void write_checkpoint(const mpi::Communicator& comm, const std::string& path,
                      const mpi::Decomposition& decomposition, const CheckpointHeader& header,
                      PopulationView<const T> populations);

// Collective. Reads this rank's owned box of a checkpoint written on any decomposition into
// `populations` and returns the stored header. Throws std::runtime_error (on every rank, naming
// the path and the field) if the file is missing, truncated, corrupted (checksums) or does
// not match `expected` in lattice, Q, real size, global size, units or origin (expected.step is
// ignored). `populations` is left undefined when it throws.
template <typename T>
CheckpointHeader read_checkpoint(const mpi::Communicator& comm, const std::string& path,
                                 const mpi::Decomposition& decomposition,
                                 const CheckpointHeader& expected, PopulationView<T> populations);

}  // namespace lbm::io

#endif
