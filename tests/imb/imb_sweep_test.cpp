// The SIMD IMB sweep against a cell-by-cell reference of Noble & Torczynski's operator written
// share by share (the textbook form, eqs. 8-9, and the force sum over q): same populations and
// loads to round-off, with shared cells, spin, periodic images, TRT, LES and forcing; and the
// same bits for any thread count.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "imb_test_support.hpp"

namespace {

using imb_test::particle;
using imb_test::pi;

// Post-step populations (src after the swap) and loads of one step from `pre`, the pre-step
// populations of the interior cells (fully periodic lattice, no ghost logic needed).
struct Reference {
  std::vector<double> populations;  // [q][cell], cell = x + nx (y + ny z)
  std::vector<lbm::imb::ParticleLoad> loads;
};

template <class L, class F, lbm::imb::Weighting W>
Reference reference_step(const lbm::Solver<L>& fluid, const std::vector<double>& pre,
                         const lbm::imb::Coverage<L::D>& coverage,
                         const std::vector<lbm::imb::Particle>& particles) {
  constexpr int Q = L::Q;
  const auto& n = fluid.block().extent();
  const long cells = long(n[0]) * n[1] * n[2];
  const lbm::Relaxation<double>& p = fluid.relaxation();
  Reference ref;
  ref.populations.assign(Q * cells, 0.0);
  ref.loads.resize(particles.size());
  std::vector<int> covered(cells, -1);
  for (int c = 0; c < static_cast<int>(coverage.cells().size()); ++c) {
    const auto& x = coverage.cells()[c].cell;
    covered[x[0] + n[0] * (x[1] + long(n[1]) * x[2])] = c;
  }
  for (long cell = 0; cell < cells; ++cell) {
    const int x = int(cell % n[0]), y = int(cell / n[0] % n[1]), z = int(cell / n[0] / n[1]);
    double f[Q], out[Q], feq[Q];
    for (int q = 0; q < Q; ++q) {
      const int xs = (x - L::c[q][0] + n[0]) % n[0], ys = (y - L::c[q][1] + n[1]) % n[1];
      const int zs = (z - L::c[q][2] + n[2]) % n[2];
      out[q] = f[q] = pre[q * cells + xs + n[0] * (ys + long(n[1]) * zs)];
    }
    double rho, j[3], u[3];
    lbm::cell::moments<L>(f, rho, j);
    lbm::cell::velocity<F::forcing>(rho, j, p.force, 1.0, u);
    double m[3];
    lbm::cell::momentum<F::forcing>(j, p.force, 1.0, m);
    const auto rates =
        F::les ? lbm::cell::smagorinsky_rates<L, F>(f, rho, m, p) : lbm::cell::rates_of_tau<F>(p);
    const double omega = rates.omega;
    lbm::cell::relax<L, F>(out, rho, u, rates, p);
    if (covered[cell] >= 0) {
      const auto& cc = coverage.cells()[covered[cell]];
      lbm::cell::equilibrium<L>(rho, u, feq);
      const double b_total = lbm::imb::solid_weight<W>(cc.fraction, 1.0 / omega);
      for (int q = 0; q < Q; ++q) out[q] = f[q] + (1.0 - b_total) * (out[q] - f[q]);
      for (int s = cc.first; s < cc.first + cc.count; ++s) {
        const auto& share = coverage.shares()[s];
        const auto& pt = particles[share.particle];
        const double b = b_total * share.fraction / cc.fraction;
        const auto& r = share.arm;
        const auto& w = pt.angular_velocity;
        double us[3] = {pt.velocity[0] + w[1] * r[2] - w[2] * r[1],
                        pt.velocity[1] + w[2] * r[0] - w[0] * r[2],
                        pt.velocity[2] + w[0] * r[1] - w[1] * r[0]};
        if (L::D == 2) us[2] = 0.0;
        double feq_solid[Q], transfer[3] = {0, 0, 0};
        lbm::cell::equilibrium<L>(rho, us, feq_solid);
        for (int q = 0; q < Q; ++q) {
          const double omega_s = (f[L::opp[q]] - feq[L::opp[q]]) - (f[q] - feq_solid[q]);
          out[q] += b * omega_s;
          for (int d = 0; d < 3; ++d) transfer[d] += b * omega_s * L::c[q][d];
        }
        auto& load = ref.loads[share.particle];
        const double moment[3] = {r[1] * transfer[2] - r[2] * transfer[1],
                                  r[2] * transfer[0] - r[0] * transfer[2],
                                  r[0] * transfer[1] - r[1] * transfer[0]};
        for (int d = 0; d < 3; ++d) {
          load.force[d] -= transfer[d];
          load.torque[d] -= moment[d];
        }
      }
    }
    for (int q = 0; q < Q; ++q) ref.populations[q * cells + cell] = out[q];
  }
  return ref;
}

// Runs one step of `fluid` with the IMB and checks it against the reference.
template <class L, class F, lbm::imb::Weighting W>
void expect_reference_step(lbm::Solver<L>& fluid,
                           const std::vector<lbm::imb::Particle>& particles) {
  constexpr int Q = L::Q;
  lbm::imb::ImmersedBoundary<L> imb(fluid, W);
  fluid.run(3);  // a developed, non-equilibrium state
  imb.set_particles(particles);
  const auto& n = fluid.block().extent();
  const long cells = long(n[0]) * n[1] * n[2];
  std::vector<double> pre(Q * cells);
  auto index = [&](long cell) {
    return fluid.block().index(int(cell % n[0]), int(cell / n[0] % n[1]), int(cell / n[0] / n[1]));
  };
  for (int q = 0; q < Q; ++q)
    for (long cell = 0; cell < cells; ++cell)
      pre[q * cells + cell] = fluid.block().src(q)[index(cell)];
  const Reference ref = reference_step<L, F, W>(fluid, pre, imb.coverage(), particles);
  fluid.step();

  int shared_cells = 0;
  for (const auto& cc : imb.coverage().cells()) shared_cells += cc.count > 1;
  ASSERT_GT(shared_cells, 0) << "the scene must have cells shared by two particles";
  double worst = 0.0;
  for (int q = 0; q < Q; ++q)
    for (long cell = 0; cell < cells; ++cell)
      worst = std::max(
          worst, std::fabs(fluid.block().src(q)[index(cell)] - ref.populations[q * cells + cell]));
  EXPECT_LT(worst, 1e-15) << "populations differ from the share-by-share operator";
  for (std::size_t k = 0; k < particles.size(); ++k) {
    const auto& got = imb.loads()[k];
    const auto& want = ref.loads[k];
    const double scale = std::hypot(want.force[0], want.force[1], want.force[2]);
    ASSERT_GT(scale, 1e-8) << "particle " << k << " feels no force";
    for (int d = 0; d < 3; ++d) {
      EXPECT_NEAR(got.force[d], want.force[d], 1e-12 * scale) << "particle " << k << " F" << d;
      EXPECT_NEAR(got.torque[d], want.torque[d], 1e-12 * scale * particles[k].radius)
          << "particle " << k << " T" << d;
    }
  }
}

// Makes every face periodic and starts from a shear wave with a density ripple.
template <class L>
void periodic_shear_wave(lbm::Solver<L>& fluid) {
  for (int f = 0; f < 2 * L::D; ++f) fluid.set_face(lbm::Face(f), lbm::BoundaryType::periodic);
  const auto& n = fluid.block().global_size();
  fluid.initialize([&](long x, long y, long z, double& rho, std::array<double, 3>& u) {
    rho = 1.0 + 0.01 * std::sin(2 * pi * (x + 2 * z) / n[0]);
    u = {0.04 * std::sin(2 * pi * y / n[1]), 0.03 * std::cos(2 * pi * x / n[0]),
         L::D == 3 ? 0.02 * std::sin(2 * pi * x / n[0]) : 0.0};
  });
}

TEST(ImbSweep, MatchesShareByShareOperator2D) {
  lbm::FluidConfig config;
  config.tau = 0.7;
  config.guard_interval = 0;
  lbm::Solver<lbm::D2Q9> fluid({45, 38, 1}, config);
  periodic_shear_wave(fluid);
  // Two overlapping spinning discs, one across the periodic x edge, one moving.
  expect_reference_step<lbm::D2Q9, lbm::Features<lbm::CollisionModel::bgk, false, false>,
                        lbm::imb::Weighting::noble_torczynski>(
      fluid, {particle(1, {12.3, 15.6, 0}, 5.4, {0.01, -0.005, 0}, {0, 0, 0.003}),
              particle(2, {22.9, 17.1, 0}, 5.8, {-0.004, 0.002, 0}, {0, 0, -0.002}),
              particle(3, {1.7, 30.2, 0}, 4.1, {0.0, 0.02, 0}, {0, 0, 0.001})});
}

TEST(ImbSweep, MatchesShareByShareOperator3DTrtLesForcing) {
  lbm::FluidConfig config;
  config.tau = 0.62;
  config.collision = lbm::CollisionModel::trt;
  config.smagorinsky = 0.15;
  config.force = {1e-5, -2e-6, 3e-6};
  config.guard_interval = 0;
  lbm::Solver<lbm::D3Q19> fluid({21, 18, 16}, config);
  periodic_shear_wave(fluid);
  expect_reference_step<lbm::D3Q19, lbm::Features<lbm::CollisionModel::trt, true, true>,
                        lbm::imb::Weighting::fraction>(
      fluid, {particle(4, {6.2, 7.3, 8.1}, 3.6, {0.01, 0, -0.004}, {0.002, -0.001, 0.003}),
              particle(5, {12.8, 8.4, 7.6}, 3.3, {-0.006, 0.003, 0}, {0, 0.002, 0}),
              particle(6, {19.5, 2.2, 14.9}, 2.9, {0, 0, 0.01}, {0.001, 0, 0})});
}

// Covered cells on the periodic x seam: the solver's x seam copies the x ghosts of their rows
// (XSeam::build) instead of filling all x ghosts; several steps of both kinds give bit
// for bit the state and loads of a run whose ghost fill wraps x every step.
TEST(ImbSweep, SeamCopiesMatchTheFullXFill) {
  lbm::FluidConfig config;
  config.tau = 0.7;
  config.guard_interval = 0;
  auto run = [&](bool full_fill, std::vector<lbm::imb::ParticleLoad>& loads) {
    auto fluid = std::make_unique<lbm::Solver<lbm::D2Q9>>(lbm::Extent{45, 38, 1}, config);
    periodic_shear_wave(*fluid);
    if (full_fill)
      fluid->set_ghost_fill(std::make_unique<lbm::PeriodicGhostFill<lbm::D2Q9, double>>(
          std::array<bool, 3>{true, true, true}, lbm::GhostPopulations::crossing));
    lbm::imb::ImmersedBoundary<lbm::D2Q9> imb(*fluid, lbm::imb::Weighting::noble_torczynski);
    imb.set_particles({particle(1, {1.7, 30.2, 0}, 4.1, {0.0, 0.02, 0}, {0, 0, 0.001}),
                       particle(2, {43.5, 9.0, 0}, 3.2, {0.01, 0, 0}, {0, 0, -0.002})});
    fluid->run(7);
    EXPECT_EQ(fluid->x_seam().copies_ghosts(), !full_fill);
    loads = imb.loads();
    return fluid;
  };
  std::vector<lbm::imb::ParticleLoad> seam_loads, full_loads;
  const auto seam = run(false, seam_loads);
  const auto full = run(true, full_loads);
  const auto& b = seam->block();
  for (int y = 0; y < 38; ++y)
    for (int x = 0; x < 45; ++x)
      for (int q = 0; q < 9; ++q)
        ASSERT_EQ(b.src(q)[b.index(x, y, 0)], full->block().src(q)[b.index(x, y, 0)])
            << "cell " << x << " " << y << " q " << q;
  for (std::size_t k = 0; k < seam_loads.size(); ++k)
    for (int d = 0; d < 3; ++d) {
      EXPECT_EQ(seam_loads[k].force[d], full_loads[k].force[d]);
      EXPECT_EQ(seam_loads[k].torque[d], full_loads[k].torque[d]);
    }
}

// Enough packs for the sweep to fork: the loads and the flow are bit for bit those of one
// thread (fixed summation order).
TEST(ImbSweep, IdenticalForAnyThreadCount) {
#ifdef _OPENMP
  auto run = [](int threads, std::vector<lbm::imb::ParticleLoad>& loads,
                std::vector<double>& populations) {
    omp_set_num_threads(threads);
    lbm::FluidConfig config;
    config.tau = 0.8;
    config.guard_interval = 0;
    lbm::Solver<lbm::D2Q9> fluid({160, 150, 1}, config);
    periodic_shear_wave(fluid);
    lbm::imb::ImmersedBoundary<lbm::D2Q9> imb(fluid, lbm::imb::Weighting::noble_torczynski);
    std::vector<lbm::imb::Particle> discs;
    for (int k = 0; k < 64; ++k)
      discs.push_back(particle(k, {10.0 + 19.7 * (k % 8) + 0.3 * k, 9.0 + 18.1 * (k / 8), 0},
                               6.0 + 0.05 * k, {0.01, 0.002 * (k % 3), 0}, {0, 0, 0.001}));
    imb.set_particles(discs);
    fluid.run(5);
    loads = imb.loads();
    const auto& n = fluid.block().extent();
    populations.clear();
    for (int q = 0; q < lbm::D2Q9::Q; ++q)
      for (int y = 0; y < n[1]; ++y)
        for (int x = 0; x < n[0]; ++x)
          populations.push_back(fluid.block().src(q)[fluid.block().index(x, y)]);
  };
  const int threads = omp_get_max_threads();
  std::vector<lbm::imb::ParticleLoad> one, two;
  std::vector<double> flow_one, flow_two;
  run(1, one, flow_one);
  run(2, two, flow_two);
  omp_set_num_threads(threads);
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t k = 0; k < one.size(); ++k)
    for (int d = 0; d < 3; ++d) {
      EXPECT_EQ(one[k].force[d], two[k].force[d]) << "particle " << k;
      EXPECT_EQ(one[k].torque[d], two[k].torque[d]) << "particle " << k;
    }
  EXPECT_TRUE(flow_one == flow_two);
#else
  GTEST_SKIP() << "built without OpenMP";
#endif
}

}  // namespace
