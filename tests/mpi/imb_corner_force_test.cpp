// Immersed-boundary particles that straddle block borders and a block corner: each rank maps
// the cells it owns, the partial loads summed over ranks equal the serial loads (to round-off:
// the sum is regrouped by rank), and the flow stays bitwise identical to the serial run.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "flow_cases.hpp"
#include "lbm/imb/immersed_boundary.hpp"
#include "validation_result.hpp"

namespace {

using lbm::mpi::Communicator;

// The partial loads of every rank summed over all ranks (every rank maps the same particles in
// the same order).
std::vector<lbm::imb::ParticleLoad> summed_over_ranks(const Communicator& comm,
                                                      std::vector<lbm::imb::ParticleLoad> loads) {
  std::vector<double> values;
  for (const auto& load : loads) {
    values.insert(values.end(), load.force.begin(), load.force.end());
    values.insert(values.end(), load.torque.begin(), load.torque.end());
  }
  comm.sum_in_place(values);
  for (std::size_t p = 0; p < loads.size(); ++p)
    for (int d = 0; d < 3; ++d) {
      loads[p].force[d] = values[6 * p + d];
      loads[p].torque[d] = values[6 * p + 3 + d];
    }
  return loads;
}

struct Run {
  std::vector<lbm::imb::ParticleLoad> loads;
  std::string checkpoint;
};

// A uniform stream past fixed and spinning particles placed across the test cut planes
// (test_cuts.hpp: 2D x cut at 17 on 2 ranks, block corner x = 33 / y = 11 on 4 ranks; 3D z cut
// at 7 on 2 ranks, edge z = 13 / y = 5 on 4 ranks).
template <class L>
Run run(const Communicator& comm, const std::array<int, 3>& size,
        const std::vector<lbm::imb::Particle>& particles, long steps, const std::string& file) {
  lbm::FluidConfig config;
  config.tau = 0.7;
  config.guard_interval = 0;
  lbm::mpi::DistributedSolver<L> fluid(
      comm, bplbm::uneven_decomposition(size, comm.size(), {true, true, true}), config);
  fluid.solver().set_halo_overlap(lbm::HaloOverlap::on);  // the IMB sweep after the border
  EXPECT_EQ(fluid.solver().halo_overlapped(), !comm.serial());
  fluid.solver().initialize_uniform(1.0, {0.03, 0.01, L::D == 3 ? 0.005 : 0.0});
  lbm::imb::ImmersedBoundary<L> imb(fluid.solver(), lbm::imb::Weighting::noble_torczynski);
  imb.set_particles(particles);
  fluid.run(steps);
  fluid.checkpoint(file);
  return {summed_over_ranks(comm, imb.loads()), file};
}

template <class L>
void expect_serial_loads(const std::array<int, 3>& size,
                         const std::vector<lbm::imb::Particle>& particles,
                         const std::string& label = "particle") {
  const bplbm::Stopwatch clock;
  const Communicator world;
  const long steps = 60;
  const std::string stem =
      std::string("imb_corner_") + L::name + "_np" + std::to_string(world.size());
  const Run parallel = run<L>(world, size, particles, steps, stem + ".ckpt");
  if (world.rank() != 0) return;
  const Run serial = run<L>(Communicator::self(), size, particles, steps, stem + "_serial.ckpt");
  EXPECT_EQ(bplbm::max_population_difference(parallel.checkpoint, serial.checkpoint), 0.0);
  for (std::size_t p = 0; p < particles.size(); ++p) {
    const auto& f = parallel.loads[p].force;
    const auto& g = serial.loads[p].force;
    ASSERT_GT(std::fabs(g[0]), 1e-6) << "particle " << p << " feels no drag";
    for (int d = 0; d < L::D; ++d) {
      // Summation regrouped by rank: round-off of a sum over ~100 cells, 1e-12 relative to
      // the drag.
      const double scale = std::fabs(g[0]);
      EXPECT_TRUE(bplbm::report_absolute(
          "mpi_imb_corner_force",
          std::string("force_") + "xyz"[d] + "_" + L::name + "_" + label + std::to_string(p),
          f[d] / scale, g[d] / scale, 1e-12, clock.seconds(),
          bplbm::JsonLine()
              .add("source", "serial run of the same case (1 rank)")
              .add("ranks", world.size())
              .add("normalised_by", "serial drag |F_x|")));
    }
    for (int d = L::D == 2 ? 2 : 0; d < 3; ++d)  // 2D: only the z torque
      EXPECT_NEAR(parallel.loads[p].torque[d], serial.loads[p].torque[d],
                  1e-12 * std::fabs(g[0]) * particles[p].radius);
  }
}

lbm::imb::Particle particle(long id, std::array<double, 3> centre, double radius, double spin) {
  lbm::imb::Particle p;
  p.id = id;
  p.centre = centre;
  p.radius = radius;
  p.angular_velocity = {0, 0, spin};
  return p;
}

TEST(MpiImbCornerForce, Discs2D) {
  expect_serial_loads<lbm::D2Q9>({48, 40, 1}, {particle(7, {33.3, 10.7, 0}, 5.2, 0.002),
                                               particle(9, {17.4, 28.2, 0}, 4.6, 0)});
}

// A row of discs a cell apart along x, across the 2-rank cut at x = 17 and the 4-rank cut at
// 33: neither is a multiple of the SIMD width, so a line of cells of the block holds the end
// of one global line and the start of the next, each met by another disc.
TEST(MpiImbCornerForce, DiscRowAcrossUnalignedCuts) {
  std::vector<lbm::imb::Particle> row;
  for (int n = 0; n < 8; ++n)
    row.push_back(particle(20 + n, {3.6 + 5.9 * n, 20.3 + 0.4 * (n % 2), 0}, 2.4, 0.001 * (n - 3)));
  expect_serial_loads<lbm::D2Q9>({52, 40, 1}, row, "row_particle");
}

TEST(MpiImbCornerForce, Spheres3D) {
  expect_serial_loads<lbm::D3Q19>({20, 16, 18}, {particle(3, {9.6, 5.3, 12.8}, 3.7, 0.001),
                                                 particle(5, {14.2, 11.5, 7.3}, 3.1, 0)});
}

}  // namespace
