// The flows of the MPI tests, set up identically on any decomposition: Taylor–Green vortices
// (periodic) and channels with an obstacle that straddles the test cut planes.
#ifndef BPLBM_TESTS_MPI_FLOW_CASES_HPP
#define BPLBM_TESTS_MPI_FLOW_CASES_HPP

#include <array>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "lbm/io/checkpoint.hpp"
#include "lbm/lattice.hpp"
#include "lbm/mpi/distributed_solver.hpp"
#include "test_cuts.hpp"

namespace bplbm {

struct FlowCase {
  std::string name;
  std::array<int, 3> size;
  std::array<bool, 3> periodic;
  long steps;
};

inline lbm::FluidConfig flow_config(const FlowCase& c) {
  lbm::FluidConfig config;
  config.tau = 0.8;
  config.guard_interval = 0;
  if (c.name == "channel_3d") config.force = {1e-4, 0, 0};  // periodic channel driven by a force
  return config;
}

// Taylor–Green vortex in the x-y plane (Taylor & Green 1937), uniform along z:
// u = -U cos(kx x) sin(ky y), v = U sin(kx x) cos(ky y), p = -rho U^2/4 (cos 2kx x + cos 2ky y).
template <class L>
void setup_taylor_green(lbm::Solver<L>& solver, const std::array<int, 3>& n) {
  const double U = 0.04, kx = 2 * M_PI / n[0], ky = 2 * M_PI / n[1];
  solver.initialize([&](long x, long y, long, double& rho, std::array<double, 3>& u) {
    u = {-U * std::cos(kx * x) * std::sin(ky * y), U * std::sin(kx * x) * std::cos(ky * y), 0};
    const double p = -U * U / 4 * (std::cos(2 * kx * x) + std::cos(2 * ky * y));
    rho = 1.0 + p / L::cs2;
  });
}

// 2D: inflow at xlo, pressure outlet at xhi, walls at y, a cylinder. 3D: periodic x driven by
// a body force, walls at y and z, a sphere.
template <class L>
void setup_channel(lbm::Solver<L>& solver, const std::array<int, 3>& n) {
  if (L::D == 2) {
    solver.set_face(lbm::Face::xlo, lbm::FaceSpec::inflow({0.05, 0, 0}));
    solver.set_face(lbm::Face::xhi, lbm::FaceSpec::pressure(1.0));
    solver.set_face(lbm::Face::ylo, lbm::FaceSpec::wall());
    solver.set_face(lbm::Face::yhi, lbm::FaceSpec::wall());
    solver.set_solid(
        [](long x, long y, long) { return (x - 26) * (x - 26) + (y - 11) * (y - 11) <= 25; });
  } else {
    for (auto f : {lbm::Face::ylo, lbm::Face::yhi, lbm::Face::zlo, lbm::Face::zhi})
      solver.set_face(f, lbm::FaceSpec::wall());
    solver.set_solid([](long x, long y, long z) {
      return (x - 12) * (x - 12) + (y - 6) * (y - 6) + (z - 7) * (z - 7) <= 16;
    });
  }
  (void)n;
  solver.initialize_uniform(1.0, {0, 0, 0});
}

// A box drained at the reference density through all four faces, with a density bump off its
// centre whose pressure wave reaches every face: the ghost rows of the y faces cross the x cut.
template <class L>
void setup_drained_box(lbm::Solver<L>& solver, const std::array<int, 3>& n) {
  for (auto f : {lbm::Face::xlo, lbm::Face::xhi, lbm::Face::ylo, lbm::Face::yhi})
    solver.set_face(f, lbm::FaceSpec::pressure(1.0));
  solver.initialize([&](long x, long y, long, double& rho, std::array<double, 3>& u) {
    const double dx = x - 0.4 * n[0], dy = y - 0.55 * n[1];
    rho = 1.0 + 0.01 * std::exp(-(dx * dx + dy * dy) / 18.0);
    u = {0.01, 0.005, 0};
  });
}

inline FlowCase flow_case(const std::string& name) {
  if (name == "drained_2d") return {name, {48, 40, 1}, {false, false, true}, 300};
  if (name == "taylor_green_2d") return {name, {48, 40, 1}, {true, true, true}, 300};
  if (name == "taylor_green_3d") return {name, {24, 20, 18}, {true, true, true}, 80};
  if (name == "channel_2d") return {name, {80, 34, 1}, {false, false, true}, 400};
  return {"channel_3d", {30, 18, 16}, {true, false, false}, 80};
}

template <class L>
void setup(lbm::Solver<L>& solver, const FlowCase& c) {
  if (c.name.rfind("taylor_green", 0) == 0)
    setup_taylor_green(solver, c.size);
  else if (c.name == "drained_2d")
    setup_drained_box(solver, c.size);
  else
    setup_channel(solver, c.size);
}

// Overlap forced on by default: the automatic choice leaves it off on blocks this small, and
// the tests are there to show that the overlapped step gives the same populations.
template <class L>
std::unique_ptr<lbm::mpi::DistributedSolver<L>> make_flow(
    const lbm::mpi::Communicator& comm, const FlowCase& c,
    lbm::HaloOverlap overlap = lbm::HaloOverlap::on) {
  auto fluid = std::make_unique<lbm::mpi::DistributedSolver<L>>(
      comm, uneven_decomposition(c.size, comm.size(), c.periodic), flow_config(c));
  fluid->solver().set_halo_overlap(overlap);
  setup(fluid->solver(), c);
  return fluid;
}

// Largest |difference| between the populations of two double checkpoints of the same lattice
// (+inf if their sizes differ).
inline double max_population_difference(const std::string& a, const std::string& b) {
  auto payload = [](const std::string& path) {
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    const std::streamoff bytes = in.tellg() - std::streamoff(lbm::io::kCheckpointHeaderBytes);
    std::vector<double> values(bytes > 0 ? std::size_t(bytes) / sizeof(double) : 0);
    in.seekg(lbm::io::kCheckpointHeaderBytes);
    in.read(reinterpret_cast<char*>(values.data()),
            std::streamsize(values.size() * sizeof(double)));
    return values;
  };
  const auto fa = payload(a), fb = payload(b);
  if (fa.size() != fb.size() || fa.empty()) return HUGE_VAL;
  double difference = 0;
  for (std::size_t i = 0; i < fa.size(); ++i)
    difference = std::max(difference, std::fabs(fa[i] - fb[i]));
  return difference;
}

}  // namespace bplbm

#endif
