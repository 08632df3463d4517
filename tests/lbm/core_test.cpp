// Unit tests of the lbm core: lattices, block layout, per-cell collision invariants, the vector
// kernel against the scalar collision, conservation in a periodic box, guard, units, errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "lbm/lbm.hpp"
#include "validation_result.hpp"

namespace {

using lbm::CollisionModel;
using lbm::Face;

template <class L>
void expect_lattice_isotropy() {
  double w = 0, c2[3][3] = {};
  for (int q = 0; q < L::Q; ++q) {
    w += L::w[q];
    for (int a = 0; a < 3; ++a) {
      EXPECT_EQ(L::c[L::opp[q]][a], -L::c[q][a]) << L::name << " q=" << q;
      for (int b = 0; b < 3; ++b) c2[a][b] += L::w[q] * L::c[q][a] * L::c[q][b];
    }
  }
  EXPECT_NEAR(w, 1.0, 1e-15) << L::name;
  for (int a = 0; a < L::D; ++a)
    for (int b = 0; b < L::D; ++b) EXPECT_NEAR(c2[a][b], a == b ? L::cs2 : 0.0, 1e-15);
}

TEST(Lattice, WeightsOppositesAndSecondMoment) {
  expect_lattice_isotropy<lbm::D2Q9>();
  expect_lattice_isotropy<lbm::D3Q19>();
  expect_lattice_isotropy<lbm::D3Q27>();
}

TEST(Block, AlignedPaddedLayoutWithGhosts) {
  lbm::Block<lbm::D3Q19, double> b({64, 32, 16});
  for (int q = 0; q < 19; ++q)
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(b.data() + q * b.cells() + b.index(0, 0, 0)) % 64,
              0u);
  EXPECT_EQ(b.index(1, 0, 0) - b.index(0, 0, 0), 1);
  // One ghost layer, and a second one of storage for the streamed layout.
  EXPECT_GE(b.index(-2, -2, -2), 0);
  EXPECT_LT(b.index(65, 33, 17), b.cells());
  for (int q = 0; q < 19; ++q) {
    EXPECT_GE(b.src_offset(q) + b.index(-1, -1, -1), q * b.cells());
    EXPECT_LT(b.src_offset(q) + b.index(64, 32, 16), (q + 1) * b.cells());
  }
  for (int a = 1; a < 3; ++a) EXPECT_NE(b.stride(a) * 8 % 128, 0) << "axis " << a;
  EXPECT_NE(b.cells() * 8 % 128, 0);
  // A 2D block has no z ghosts and refuses nz != 1.
  lbm::Block<lbm::D2Q9, float> b2({1024, 1024, 1});
  EXPECT_EQ(b2.ghost()[2], 0);
  EXPECT_NE(b2.stride(1) * 4 % 128, 0);
  EXPECT_THROW((lbm::Block<lbm::D2Q9, double>({8, 8, 2})), std::invalid_argument);
}

TEST(Block, OwnedRangeGivesOffset) {
  lbm::Block<lbm::D3Q19, double> b({40, 30, 20}, lbm::Box{{10, 0, 5}, {30, 30, 20}});
  EXPECT_EQ(b.nx(), 20);
  EXPECT_EQ(b.nz(), 15);
  EXPECT_EQ(b.offset()[0], 10);
  EXPECT_EQ(b.offset()[2], 5);
  EXPECT_THROW((lbm::Block<lbm::D3Q19, double>({40, 30, 20}, lbm::Box{{0, 0, 0}, {41, 30, 20}})),
               std::invalid_argument);
}

// Random populations near equilibrium for one cell.
template <class L>
void random_cell(std::mt19937& gen, double* f) {
  std::uniform_real_distribution<double> d(-0.01, 0.01);
  const double u[3] = {d(gen) * 5, d(gen) * 5, L::D == 3 ? d(gen) * 5 : 0.0};
  lbm::cell::equilibrium<L>(1.0 + d(gen), u, f);
  for (int q = 0; q < L::Q; ++q) f[q] *= 1 + d(gen);
}

// Relaxation parameters of the per-cell checks.
lbm::Relaxation<double> relaxation(double tau, double magic, double smagorinsky,
                                   std::array<double, 3> force = {0, 0, 0}) {
  lbm::Relaxation<double> p;
  p.tau = tau;
  p.magic = magic;
  p.smagorinsky = smagorinsky;
  for (int a = 0; a < 3; ++a) p.force[a] = force[a];
  return p;
}

// One collision conserves mass and adds exactly F to the momentum.
template <class L, class F>
void expect_collision_invariants() {
  std::mt19937 gen(7);
  const auto p = relaxation(0.7, 3.0 / 16, 0.15, {2e-5, -1e-5, 0});
  for (int trial = 0; trial < 20; ++trial) {
    double f[L::Q], rho0, j0[3], rho1, j1[3];
    random_cell<L>(gen, f);
    lbm::cell::moments<L>(f, rho0, j0);
    lbm::cell::collide<L, F>(f, p);
    lbm::cell::moments<L>(f, rho1, j1);
    EXPECT_NEAR(rho1, rho0, 1e-15);
    for (int a = 0; a < L::D; ++a)
      EXPECT_NEAR(j1[a] - j0[a], F::forcing ? p.force[a] : 0.0, 1e-16) << "axis " << a;
  }
}

// The lattice and feature combinations of the per-cell collision checks below: both models,
// LES and forcing on and off, the three lattices. `check(lattice, features)` gets tag objects.
template <class Check>
void for_collision_variants(Check check) {
  using lbm::Features;
  using M = CollisionModel;
  check(lbm::D2Q9{}, Features<M::bgk, false, false>{});
  check(lbm::D2Q9{}, Features<M::bgk, false, true>{});
  check(lbm::D2Q9{}, Features<M::bgk, true, true>{});
  check(lbm::D2Q9{}, Features<M::trt, false, true>{});
  check(lbm::D2Q9{}, Features<M::trt, true, true>{});
  check(lbm::D3Q19{}, Features<M::bgk, true, true>{});
  check(lbm::D3Q19{}, Features<M::trt, false, true>{});
  check(lbm::D3Q19{}, Features<M::trt, true, true>{});
  check(lbm::D3Q27{}, Features<M::trt, true, false>{});
  check(lbm::D3Q27{}, Features<M::trt, false, true>{});
}

TEST(Collision, ConservesMassAndAddsForce) {
  for_collision_variants([](auto lattice, auto features) {
    expect_collision_invariants<decltype(lattice), decltype(features)>();
  });
}

// A cell far from equilibrium (populations drawn from [0.02, 0.2]) and its moments under a body
// force: rho, j, the Guo-shifted momentum m and velocity u, and f^eq(rho, u).
template <class L>
struct FarCell {
  double f[L::Q], feq[L::Q], rho, j[3], m[3], u[3];
  FarCell(std::mt19937& gen, const double* force) {
    std::uniform_real_distribution<double> d(0.02, 0.2);
    for (double& v : f) v = d(gen);
    lbm::cell::moments<L>(f, rho, j);
    lbm::cell::momentum<true, L::D>(j, force, 1.0, m);
    lbm::cell::velocity<true, L::D>(rho, j, force, 1.0, u);
    lbm::cell::equilibrium<L>(rho, u, feq);
  }
};

// Hou et al. (1996) eq. 14 written out: Pi_neq = sum_q c_q c_q (f_q - f_q^eq(rho, u)) with
// u = m / rho, tau = (tau0 + sqrt(tau0^2 + 18 sqrt2 Cs^2 |Pi_neq| / rho)) / 2; smagorinsky_rates
// forms rho Pi_neq from the momentum instead and returns the rates of tau. Both on populations
// far from equilibrium, with the Guo-shifted momentum of a body force; the TRT rates against
// Ginzburg's Lambda = (tau - 1/2)(tau- - 1/2), the BGK ones equal to the TRT omega.
template <class L>
void expect_smagorinsky_matches_definition() {
  std::mt19937 gen(3);
  const auto p = relaxation(0.57, 0.21, 0.16);
  const double force[3] = {1e-3, -2e-3, L::D == 3 ? 5e-4 : 0.0};
  for (int sample = 0; sample < 20; ++sample) {
    const FarCell<L> cell(gen, force);
    const double *f = cell.f, *feq = cell.feq, rho = cell.rho, *m = cell.m;
    double pi[3][3] = {};
    for (int q = 0; q < L::Q; ++q)
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) pi[a][b] += L::c[q][a] * L::c[q][b] * (f[q] - feq[q]);
    double norm2 = 0;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) norm2 += pi[a][b] * pi[a][b];
    const double c = 18 * std::sqrt(2.0) * p.smagorinsky * p.smagorinsky;
    const double tau = 0.5 * (p.tau + std::sqrt(p.tau * p.tau + c * std::sqrt(norm2) / rho));
    EXPECT_GT(tau, p.tau + 1e-4) << "far from equilibrium the eddy viscosity is not small";
    const auto r = lbm::cell::smagorinsky_rates<L, lbm::Features<CollisionModel::trt, true, true>>(
        f, rho, m, p);
    EXPECT_NEAR(1 / r.omega, tau, 1e-13 * tau) << L::name << " sample " << sample;
    EXPECT_NEAR(r.shift_even, tau - 0.5, 1e-13) << L::name << " sample " << sample;
    EXPECT_NEAR(r.shift_even * (1 / r.omega_minus - 0.5), p.magic, 1e-14);
    EXPECT_NEAR(r.shift_odd, 1 / r.omega_minus - 0.5, 1e-14);
    const auto bgk =
        lbm::cell::smagorinsky_rates<L, lbm::Features<CollisionModel::bgk, true, true>>(f, rho, m,
                                                                                        p);
    EXPECT_EQ(bgk.omega, r.omega);
    EXPECT_EQ(bgk.omega_minus, r.omega);
    EXPECT_EQ(bgk.shift_odd, r.shift_even);
  }
}

TEST(Collision, SmagorinskyTimeMatchesItsDefinition) {
  expect_smagorinsky_matches_definition<lbm::D2Q9>();
  expect_smagorinsky_matches_definition<lbm::D3Q19>();
  expect_smagorinsky_matches_definition<lbm::D3Q27>();
}

// Guo, Zheng & Shi (2002) eq. 20 written out, S_q = w_q [(c_q - u)/cs2 + (c_q.u) c_q/cs2^2] . F,
// added as (1 - omega/2) S per part (even and odd in c_q, TRT) to the relaxation of f toward
// f^eq(rho, u), u = (j + F/2) / rho; relax forms it from the shifted equilibrium moments (the
// sweep's rates) or from the equilibrium form of the Guo moments (LES). On populations far from
// equilibrium; the force changes f by ~1e-5, the tolerance is 1e-15.
template <class L, class F>
void expect_guo_forcing_matches_definition() {
  std::mt19937 gen(5);
  const auto p = relaxation(0.63, 0.2, 0.14, {2e-3, -1e-3, L::D == 3 ? 1.5e-3 : 0.0});
  for (int sample = 0; sample < 10; ++sample) {
    const FarCell<L> cell(gen, p.force);
    const double *f = cell.f, *feq = cell.feq, *u = cell.u;
    double collided[L::Q], source[L::Q];
    std::copy(f, f + L::Q, collided);
    const auto rates = F::les ? lbm::cell::smagorinsky_rates<L, F>(f, cell.rho, cell.m, p)
                              : lbm::cell::rates_of_tau<F>(p);
    for (int q = 0; q < L::Q; ++q) {
      double cu = 0, cf = 0, uf = 0;
      for (int a = 0; a < L::D; ++a) {
        cu += L::c[q][a] * u[a];
        cf += L::c[q][a] * p.force[a];
        uf += u[a] * p.force[a];
      }
      source[q] = L::w[q] * ((cf - uf) / L::cs2 + cu * cf / (L::cs2 * L::cs2));
    }
    lbm::cell::collide<L, F>(collided, p);
    const double omega = rates.omega, omega_minus = rates.omega_minus;
    for (int q = 0; q < L::Q; ++q) {
      const int o = L::opp[q];
      auto even = [&](const double* x) { return 0.5 * (x[q] + x[o]); };
      auto odd = [&](const double* x) { return 0.5 * (x[q] - x[o]); };
      const double expected = f[q] - omega * (even(f) - even(feq)) -
                              omega_minus * (odd(f) - odd(feq)) + (1 - omega / 2) * even(source) +
                              (1 - omega_minus / 2) * odd(source);
      EXPECT_NEAR(collided[q], expected, 1e-15) << L::name << " les=" << F::les << " q=" << q;
    }
  }
}

TEST(Collision, GuoForcingMatchesItsDefinition) {
  for_collision_variants([](auto lattice, auto features) {
    using F = decltype(features);
    if constexpr (F::forcing) expect_guo_forcing_matches_definition<decltype(lattice), F>();
  });
}

TEST(Collision, EquilibriumIsFixedPointAndSmagorinskyOffThere) {
  const double u[3] = {0.05, -0.02, 0.01};
  double feq[19];
  lbm::cell::equilibrium<lbm::D3Q19>(1.02, u, feq);
  const double m[3] = {1.02 * u[0], 1.02 * u[1], 1.02 * u[2]};
  const auto p = relaxation(0.6, 3.0 / 16, 0.17);
  using Les = lbm::Features<CollisionModel::bgk, true, false>;
  const auto rates = lbm::cell::smagorinsky_rates<lbm::D3Q19, Les>(feq, 1.02, m, p);
  EXPECT_DOUBLE_EQ(rates.omega, 1 / 0.6);
  double f[19];
  for (int q = 0; q < 19; ++q) f[q] = feq[q];
  lbm::cell::collide<lbm::D3Q19, lbm::Features<CollisionModel::trt, false, false>>(f, p);
  for (int q = 0; q < 19; ++q) EXPECT_NEAR(f[q], feq[q], 1e-15);
}

// The vectorised sweep gives the same numbers as the scalar per-cell collision, in a local and
// in a shift step (the in-place AA pattern, block.hpp), and leaves an excluded cell alone.
template <class F, class T>
void expect_kernel_matches_scalar() {
  using L = lbm::D3Q19;
  lbm::Block<L, T> b({21, 5, 4});  // ragged rows: head/tail lanes and whole lines
  std::mt19937 gen(3);
  lbm::Relaxation<T> p;
  p.tau = T(0.62);
  p.smagorinsky = T(0.12);
  p.force[2] = T(1e-5);
  const lbm::Index skipped = b.index(7, 2, 1);
  b.flags()[skipped] = lbm::excluded;  // split one row into two spans
  lbm::RowSpans spans;
  spans.build(b);
  const T tol = sizeof(T) == 8 ? T(1e-15) : T(2e-7);
  for (int step = 0; step < 2; ++step) {
    SCOPED_TRACE(b.shift_step() ? "shift step" : "local step");
    for (int z = -1; z <= 4; ++z)
      for (int y = -1; y <= 5; ++y)
        for (int x = -1; x <= 21; ++x) {
          double f[L::Q];
          random_cell<L>(gen, f);
          for (int q = 0; q < L::Q; ++q) b.src(q)[b.index(x, y, z)] = T(f[q]);
        }
    for (int q = 0; q < L::Q; ++q) b.dst(q)[skipped] = T(-1);
    std::vector<T> expected;
    for (int z = 0; z < 4; ++z)
      for (int y = 0; y < 5; ++y)
        for (int x = 0; x < 21; ++x) {
          const lbm::Index i = b.index(x, y, z);
          T f[L::Q];
          for (int q = 0; q < L::Q; ++q) f[q] = b.src(q)[i - b.neighbour_offset(q)];
          lbm::cell::collide<L, F>(f, p);
          for (int q = 0; q < L::Q; ++q) expected.push_back(i == skipped ? T(-1) : f[q]);
        }
    lbm::collide_stream<L, F>(b, spans, p);
    std::size_t e = 0;
    for (int z = 0; z < 4; ++z)
      for (int y = 0; y < 5; ++y)
        for (int x = 0; x < 21; ++x)
          for (int q = 0; q < L::Q; ++q)
            ASSERT_NEAR(b.dst(q)[b.index(x, y, z)], expected[e++], tol)
                << x << " " << y << " " << z << " q " << q;
    b.swap();
  }
}

TEST(Kernel, VectorSweepMatchesScalarCollisionAndSkipsExcluded) {
  using lbm::Features;
  expect_kernel_matches_scalar<Features<CollisionModel::bgk, false, false>, double>();
  expect_kernel_matches_scalar<Features<CollisionModel::trt, true, true>, double>();
  expect_kernel_matches_scalar<Features<CollisionModel::bgk, true, true>, float>();
}

// Closed periodic box: mass conserved to round-off; momentum conserved, or grows by exactly
// N F per step with forcing.
template <class L>
void mass_momentum_case(CollisionModel model, bool les, bool forcing, double& mass_error,
                        double& momentum_error) {
  lbm::FluidConfig c;
  c.tau = 0.56;
  c.collision = model;
  c.smagorinsky = les ? 0.15 : 0.0;
  if (forcing) c.force = {1e-5, -2e-5, L::D == 3 ? 3e-6 : 0.0};
  const lbm::Extent n = L::D == 2 ? lbm::Extent{24, 20, 1} : lbm::Extent{12, 10, 8};
  lbm::Solver<L> s(n, c);
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> d(-0.02, 0.02);
  s.initialize([&](long, long, long, double& rho, std::array<double, 3>& u) {
    rho = 1 + d(gen);
    u = {d(gen), d(gen), L::D == 3 ? d(gen) : 0.0};
  });
  const double m0 = s.mass();
  const auto p0 = s.momentum();
  const int steps = 200;
  s.run(steps);
  const double cells = double(n[0]) * n[1] * n[2];
  mass_error = std::fabs(s.mass() - m0) / m0;
  momentum_error = 0;
  const auto p1 = s.momentum();
  for (int a = 0; a < 3; ++a)
    momentum_error =
        std::max(momentum_error, std::fabs(p1[a] - p0[a] - steps * cells * c.force[a]) / cells);
}

TEST(Conservation, PeriodicBoxMassAndMomentum) {
  bplbm::Stopwatch clock;
  double worst_mass = 0, worst_momentum = 0;
  for (CollisionModel m : {CollisionModel::bgk, CollisionModel::trt})
    for (bool les : {false, true})
      for (bool forcing : {false, true}) {
        double em, ep;
        mass_momentum_case<lbm::D2Q9>(m, les, forcing, em, ep);
        worst_mass = std::max(worst_mass, em);
        worst_momentum = std::max(worst_momentum, ep);
        mass_momentum_case<lbm::D3Q19>(m, les, forcing, em, ep);
        worst_mass = std::max(worst_mass, em);
        worst_momentum = std::max(worst_momentum, ep);
      }
  const auto extra = bplbm::JsonLine()
                         .add("source", "exact conservation of the LBM collision")
                         .add("lattices", "D2Q9 24x20, D3Q19 12x10x8; BGK/TRT x LES x forcing")
                         .add("steps", 200);
  EXPECT_TRUE(bplbm::report_absolute("mass_conservation", "relative_mass_change", worst_mass, 0,
                                     1e-13, clock.seconds(), extra));
  EXPECT_TRUE(bplbm::report_absolute("mass_conservation", "momentum_minus_impulse_per_cell",
                                     worst_momentum, 0, 1e-14, clock.seconds(), extra));
}

TEST(Guard, NamesStepAndGlobalCell) {
  lbm::FluidConfig c;
  c.guard_interval = 5;
  c.guard_max_velocity = 0.3;
  // A block owning x in [16, 32) of a 32 x 16 lattice moving at 0.4 > 0.3: reported at the
  // first check, step 5, for its first cell in global indices.
  lbm::Solver<lbm::D2Q9> s({32, 16, 1}, c, lbm::Box{{16, 0, 0}, {32, 16, 1}});
  s.initialize_uniform(1.0, {0.4, 0, 0});
  try {
    s.run(10);
    FAIL() << "no instability reported";
  } catch (const lbm::InstabilityError& e) {
    EXPECT_EQ(e.step(), 5);
    EXPECT_EQ(e.cell()[0], 16);
    EXPECT_NE(std::string(e.what()).find("step 5"), std::string::npos) << e.what();
  }
  lbm::Solver<lbm::D2Q9> nan_case({8, 8, 1}, c);
  nan_case.modify_populations([](auto& b) { b.src(0)[b.index(2, 6)] = std::nan(""); });
  try {
    nan_case.check_stability();
    FAIL() << "NaN not reported";
  } catch (const lbm::InstabilityError& e) {
    EXPECT_EQ(e.cell()[0], 2);
    EXPECT_EQ(e.cell()[1], 6);
  }
}

TEST(Config, BadValuesAreRejectedWithTheirName) {
  lbm::FluidConfig c;
  c.tau = 0.5;
  try {
    lbm::Solver<lbm::D2Q9> s({8, 8, 1}, c);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("tau"), std::string::npos);
  }
  lbm::Solver<lbm::D2Q9> s({8, 8, 1}, lbm::FluidConfig{});
  s.set_face(Face::xlo, lbm::BoundaryType::wall);
  EXPECT_THROW(s.step(), std::invalid_argument);  // xhi still periodic
  lbm::Solver<lbm::D2Q9> s2({8, 8, 1}, lbm::FluidConfig{});
  s2.set_face(Face::zlo, lbm::BoundaryType::wall);
  s2.set_face(Face::zhi, lbm::BoundaryType::wall);
  EXPECT_THROW(s2.step(), std::invalid_argument);  // 2D has no z faces
}

TEST(Units, ConversionsSummaryAndErrors) {
  // Water, dx = 1 mm, tau = 0.8: nu_lattice = 0.1, dt = 0.1 dx^2 / nu = 0.1 s.
  const auto u = lbm::Units::from_tau(1e-3, 1e-6, 1000, 0.8);
  EXPECT_NEAR(u.dt(), 0.1, 1e-12);
  EXPECT_NEAR(u.lattice_viscosity(), 0.1, 1e-12);
  EXPECT_NEAR(u.velocity_factor(), 1e-2, 1e-14);
  EXPECT_NEAR(u.to_lattice_velocity(1e-3), 0.1, 1e-12);
  EXPECT_NEAR(u.pressure_factor(), 1000 * 1e-6 / 1e-2, 1e-12);
  EXPECT_NEAR(u.force_factor(3), 1000 * 1e-12 / 1e-2, 1e-20);
  const auto v = lbm::Units::from_time_step(1e-3, 1e-6, 1000, 0.1);
  EXPECT_NEAR(v.tau(), 0.8, 1e-12);
  EXPECT_NEAR(u.reynolds(0.01, 0.02), 200, 1e-9);
  const double bgk = lbm::Units::stable_tau_edge(false, false);
  const double trt = lbm::Units::stable_tau_edge(true, false);
  const double les = lbm::Units::stable_tau_edge(false, true);
  EXPECT_TRUE(u.warnings(1e-4, bgk).empty());
  EXPECT_EQ(u.warnings(2e-3, les).size(), 1u);  // Ma = 0.2 / sqrt(1/3) > 0.1
  const auto low = lbm::Units::from_tau(1e-3, 1e-6, 1000, 0.51);
  EXPECT_EQ(low.warnings(1e-5, bgk).size(), 1u);
  EXPECT_EQ(low.warnings(1e-5, trt).size(), 1u);  // 0.51 < TRT's edge 0.512
  EXPECT_TRUE(low.warnings(1e-5, les).empty());
  EXPECT_NE(u.summary(1e-3, 0.02, bgk).find("tau = 0.8"), std::string::npos);
  EXPECT_THROW(lbm::Units::from_tau(1e-3, 1e-6, 1000, 0.5), std::invalid_argument);
  EXPECT_THROW(lbm::Units::from_time_step(-1, 1e-6, 1000, 0.1), std::invalid_argument);
}

// float and double runs of the same flow agree to float precision.
TEST(Precision, FloatMatchesDouble) {
  lbm::FluidConfig c;
  c.tau = 0.8;
  c.collision = CollisionModel::trt;
  c.force = {1e-5, 0, 0};
  lbm::Solver<lbm::D3Q19, double> d({8, 12, 6}, c);
  lbm::Solver<lbm::D3Q19, float> f({8, 12, 6}, c);
  for (auto face : {Face::ylo, Face::yhi}) {
    d.set_face(face, lbm::BoundaryType::wall);
    f.set_face(face, lbm::BoundaryType::wall);
  }
  d.run(500);
  f.run(500);
  double worst = 0, scale = 0;
  for (int y = 0; y < 12; ++y) {
    scale = std::max(scale, std::fabs(d.velocity(4, y, 3)[0]));
    worst = std::max(worst, std::fabs(d.velocity(4, y, 3)[0] - f.velocity(4, y, 3)[0]));
  }
  // Round-off of the populations (~1e-7 relative to rho = 1) relative to u ~ 1e-3.
  EXPECT_LT(worst / scale, 1e-3);
  EXPECT_GT(scale, 1e-4);
}

// The OpenMP sweep over rows gives bitwise the same state as one thread (no reductions in a
// step; the block is large enough to run threaded).
TEST(Threads, ThreadedStepsMatchSerialBitwise) {
#ifdef _OPENMP
  lbm::FluidConfig c;
  c.tau = 0.6;
  c.collision = CollisionModel::trt;
  c.smagorinsky = 0.1;
  c.force = {1e-5, 0, 0};
  auto run = [&](int threads) {
    omp_set_num_threads(threads);
    auto s = std::make_unique<lbm::Solver<lbm::D3Q19>>(lbm::Extent{40, 32, 30}, c);
    s->set_face(Face::ylo, lbm::BoundaryType::wall);
    s->set_face(Face::yhi, lbm::BoundaryType::wall, {0.05, 0, 0});
    s->set_solid([](long x, long y, long z) {
      return (x - 20) * (x - 20) + (y - 16) * (y - 16) + (z - 15) * (z - 15) < 25;
    });
    EXPECT_TRUE(s->block().worth_threads());
    s->run(20);
    return s;
  };
  const auto serial = run(1);
  const auto threaded = run(2);
  omp_set_num_threads(1);
  for (int z = 0; z < 30; ++z)
    for (int y = 0; y < 32; ++y)
      for (int x = 0; x < 40; ++x)
        for (int q = 0; q < 19; ++q) {
          const lbm::Index i = serial->block().index(x, y, z);
          ASSERT_EQ(serial->block().src(q)[i], threaded->block().src(q)[i]);
        }
#else
  GTEST_SKIP() << "built without OpenMP";
#endif
}

// The default ghost fill copies only the populations that cross into the block; the state after
// some steps equals that of a fill copying all Q (obstacle across the periodic boundary,
// moving wall, all three axes wrapping their edges and corners) in every fluid cell (solid
// cells hold populations nothing reads but the bounce-back links).
TEST(Halo, CrossingPopulationsSuffice) {
  lbm::FluidConfig c;
  c.tau = 0.7;
  c.force = {1e-5, 2e-6, -3e-6};
  auto make = [&]() {
    auto s = std::make_unique<lbm::Solver<lbm::D3Q19>>(lbm::Extent{12, 10, 9}, c);
    s->set_face(Face::zlo, lbm::BoundaryType::wall);
    s->set_face(Face::zhi, lbm::BoundaryType::wall, {0.02, 0.01, 0});
    s->set_solid([](long x, long y, long) { return (x + 1) % 12 < 3 && y < 4; });
    std::mt19937 gen(5);
    std::uniform_real_distribution<double> d(-0.02, 0.02);
    s->initialize([&](long, long, long, double& rho, std::array<double, 3>& u) {
      rho = 1 + d(gen);
      u = {d(gen), d(gen), d(gen)};
    });
    return s;
  };
  auto crossing = make();
  auto all = make();
  all->set_ghost_fill(std::make_unique<lbm::PeriodicGhostFill<lbm::D3Q19, double>>(
      std::array<bool, 3>{true, true, false}, lbm::GhostPopulations::all));
  crossing->run(30);
  all->run(30);
  for (int z = 0; z < 9; ++z)
    for (int y = 0; y < 10; ++y)
      for (int x = 0; x < 12; ++x)
        for (int q = 0; q < 19; ++q) {
          const lbm::Index i = all->block().index(x, y, z);
          if (all->block().flags()[i] == lbm::solid) continue;  // bounce-back only
          ASSERT_EQ(crossing->block().src(q)[i], all->block().src(q)[i])
              << x << " " << y << " " << z;
        }
}

// The sweep handles the periodic x seam itself (lbm::XSeam) and the ghost fill leaves x
// out; the state equals that of a separate fill of the x ghosts before every sweep (a custom
// ghost fill, which the Solver leaves as it is), after local and after shift steps: all axes
// periodic with TRT, LES and forcing and an x extent that is not a whole number of SIMD packs;
// moving walls on y with an obstacle across the x seam (wall ghost rows and solid ghost cells
// stay with the boundaries, so the unused populations of solid cells may differ; fluid cells
// must not); D2Q9 with walls; a state written between steps (the images are refilled).
template <class L>
void expect_x_seam_matches_fill(const lbm::Extent& n, bool walls, CollisionModel model, bool les) {
  lbm::FluidConfig c;
  c.tau = 0.62;
  c.collision = model;
  c.smagorinsky = les ? 0.15 : 0.0;
  c.force = {2e-5, -1e-5, L::D == 3 ? 3e-6 : 0.0};
  auto make = [&]() {
    auto s = std::make_unique<lbm::Solver<L>>(n, c);
    if (walls) {
      s->set_face(Face::ylo, lbm::BoundaryType::wall);
      s->set_face(Face::yhi, lbm::BoundaryType::wall, {0.03, 0, 0.01});
      const long nx = n[0];
      s->set_solid([nx](long x, long y, long) { return (x + 2) % nx < 4 && y > 2 && y < 6; });
    }
    std::mt19937 gen(11);
    std::uniform_real_distribution<double> d(-0.03, 0.03);
    s->initialize([&](long, long, long, double& rho, std::array<double, 3>& u) {
      rho = 1 + d(gen);
      u = {d(gen), d(gen), L::D == 3 ? d(gen) : 0.0};
    });
    return s;
  };
  auto seam = make();
  auto filled = make();
  filled->set_ghost_fill(std::make_unique<lbm::PeriodicGhostFill<L, double>>(
      std::array<bool, 3>{true, !walls, true}, lbm::GhostPopulations::crossing));
  auto expect_same = [&](const char* when) {
    for (int z = 0; z < n[2]; ++z)
      for (int y = 0; y < n[1]; ++y)
        for (int x = 0; x < n[0]; ++x)
          for (int q = 0; q < L::Q; ++q) {
            const lbm::Index i = seam->block().index(x, y, z);
            if (seam->block().flags()[i] == lbm::solid) continue;  // bounce-back only
            ASSERT_EQ(seam->block().src(q)[i], filled->block().src(q)[i])
                << L::name << " " << when << " step " << seam->time_step() << " cell " << x << " "
                << y << " " << z << " q " << q;
          }
  };
  const auto& seam_solver = *seam;
  for (int steps : {1, 24}) {  // ends after a local step, then after a shift step
    seam->run(steps);
    filled->run(steps);
    EXPECT_TRUE(seam->x_seam().on());
    EXPECT_FALSE(filled->x_seam().on());
    EXPECT_FALSE(seam->x_seam().copies_ghosts());
    expect_same("run");
  }
  // A cell set between a shift and a local step: its image must come from a fill.
  seam->run(1);
  filled->run(1);
  ASSERT_TRUE(seam_solver.block().shift_step() == false);
  for (auto* s : {seam.get(), filled.get()}) s->set_equilibrium(n[0] - 1, 1, 0, 1.01, {0.02, 0, 0});
  seam->run(3);
  filled->run(3);
  expect_same("after set_equilibrium");
  // The same for a write through modify_populations after a shift step.
  if (seam_solver.block().shift_step()) {
    seam->run(1);
    filled->run(1);
  }
  for (auto* s : {seam.get(), filled.get()})
    s->modify_populations([&](auto& b) { b.src(1)[b.index(0, 2, 0)] *= 1.01; });
  seam->run(3);
  filled->run(3);
  expect_same("after modify_populations");
}

TEST(Halo, XSeamInSweepMatchesSeparateFill) {
  expect_x_seam_matches_fill<lbm::D3Q19>({21, 10, 9}, false, CollisionModel::trt, true);
  expect_x_seam_matches_fill<lbm::D3Q19>({16, 10, 7}, true, CollisionModel::bgk, false);
  expect_x_seam_matches_fill<lbm::D2Q9>({19, 12, 1}, true, CollisionModel::trt, false);
  expect_x_seam_matches_fill<lbm::D2Q9>({5, 6, 1}, false, CollisionModel::bgk, true);
}

}  // namespace
