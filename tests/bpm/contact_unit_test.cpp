// Unit tests of one pair_style bpm/contact evaluation (liggghts_fix/bpm_contact.h) without
// LIGGGHTS: a few atoms in plain arrays, a hand-made neighbor list and a BondStore; bonding,
// the force on each atom, the orientation by atom ID, ghosts, breaks, and the bookkeeping of the
// histories between and at neighbor list builds.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <utility>
#include <vector>

#include "bpm_contact.h"

namespace bpm = bplbm::bpm;

namespace {

using Vec = std::array<double, 3>;

// Atoms of one type in plain arrays, a neighbor list of (i, j) entries and the pair's state.
struct System {
  explicit System(int atoms, int owned) : nlocal(owned) {
    x.assign(atoms, Vec{}), v = omega = f = torque = x;
    radius.assign(atoms, 0.5);
    tag.resize(atoms);
    for (int i = 0; i < atoms; ++i) tag[i] = i + 1;
    type.assign(atoms, 1);
    mask.assign(atoms, 1 | kBondBit);
    store.grow(owned);
    contact = {bpm::ContactModel::hertz, 1.0e6, 2.0e5, 0.5};
    coeff.assign(2, std::vector<bpm::BondCoeff>(2));
    coeff[1][1].bond = {4.0e5, 2.0e5, 10.0, 8.0};
  }

  // One evaluation of every list entry with the forces applied; the results per entry.
  std::vector<std::pair<bpm::PairOutcome, bpm::PairContact> > evaluate(bool sweep, bool bonding,
                                                                       double dt = 1.0e-4) {
    for (int i = 0; i < static_cast<int>(x.size()); ++i) f[i] = torque[i] = Vec{};
    settings.dt = dt;
    settings.sweep = sweep;
    settings.stamp = ++stamp;
    settings.bonding = bonding;
    settings.bond_group = kBondBit;
    settings.tolerance = 0.1;
    bpm::ContactPass pass(arrays(), contact, coeff, store, index, settings);
    if (!pass.indexed()) pass.index_entries(list.size());
    std::vector<std::pair<bpm::PairOutcome, bpm::PairContact> > out;
    for (std::size_t slot = 0; slot < list.size(); ++slot) {
      bpm::PairContact c;
      const bpm::PairOutcome o = pass.evaluate(list[slot].first, list[slot].second, slot, c);
      if (o == bpm::PairOutcome::interacting) bpm::apply_pair_force(arrays(), c);
      out.emplace_back(o, c);
    }
    if (sweep) store.remove_unseen(nlocal, stamp, pass.stamped(), [](int, int) {});
    stamped = pass.stamped();
    pass.finish();
    return out;
  }

  // Moves the atoms by one step of their velocities.
  void move(double dt) {
    for (std::size_t i = 0; i < x.size(); ++i)
      for (int k = 0; k < 3; ++k) x[i][k] += v[i][k] * dt;
  }

  bpm::AtomArrays arrays() {
    rows(x, px), rows(v, pv), rows(omega, pw), rows(f, pf), rows(torque, pt);
    bpm::AtomArrays a;
    a.x = px.data(), a.v = pv.data(), a.omega = pw.data(), a.f = pf.data(), a.torque = pt.data();
    a.radius = radius.data(), a.tag = tag.data(), a.type = type.data(), a.mask = mask.data();
    a.nlocal = nlocal;
    return a;
  }

  static constexpr int kBondBit = 2;
  int nlocal;
  std::vector<Vec> x, v, omega, f, torque;
  std::vector<double> radius;
  std::vector<int> tag, type, mask;
  std::vector<std::pair<int, int> > list;
  bpm::ContactParams contact;
  std::vector<std::vector<bpm::BondCoeff> > coeff;
  bpm::BondStore store;
  bpm::HistoryIndex index;
  bpm::PassSettings settings;
  long stamp = 0;
  long stamped = 0;

 private:
  static void rows(std::vector<Vec>& a, std::vector<double*>& p) {
    p.resize(a.size());
    for (std::size_t i = 0; i < a.size(); ++i) p[i] = a[i].data();
  }
  std::vector<double*> px, pv, pw, pf, pt;
};

// Two owned unit-diameter atoms along x, `gap` apart (negative: overlapping).
System pair_along_x(double gap) {
  System s(2, 2);
  s.x[1] = {1.0 + gap, 0.0, 0.0};
  s.list = {{0, 1}};
  return s;
}

}  // namespace

TEST(BpmContactUnit, SeparatedPairIsApartAndLeavesNoRecord) {
  System s = pair_along_x(0.2);  // beyond the bonding tolerance of 0.1 * 0.5
  const auto out = s.evaluate(true, true);
  EXPECT_EQ(out[0].first, bpm::PairOutcome::apart);
  EXPECT_EQ(s.store.count(0) + s.store.count(1), 0);
  EXPECT_EQ(s.index.slots[0], -1);
}

TEST(BpmContactUnit, BondMadeWithinTheToleranceCarriesNoLoadAndIsStoredWithBothAtoms) {
  System s = pair_along_x(0.04);
  s.v[1] = {0.0, 1.0, 0.0};  // the bond made now ignores this step's displacement
  const auto out = s.evaluate(true, true);
  ASSERT_EQ(out[0].first, bpm::PairOutcome::interacting);
  const bpm::PairContact& c = out[0].second;
  EXPECT_EQ(c.law.fn, 0.0);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(c.force[k], 0.0);
  ASSERT_NE(s.store.find(0, 2), nullptr);
  ASSERT_NE(s.store.find(1, 1), nullptr);
  EXPECT_EQ(s.store.find(0, 2)->history.state, bpm::PairState::bonded);
  EXPECT_EQ(s.store.find(0, 2)->history.overlap0, c.overlap);
  EXPECT_NEAR(c.overlap, -0.04, 1e-15);
  EXPECT_EQ(s.store.find(1, 1)->history.overlap0, s.store.find(0, 2)->history.overlap0);
  EXPECT_EQ(s.stamped, 2);
  EXPECT_EQ(s.index.slots[0], s.store.index_of(s.store.find(0, 2)));
}

TEST(BpmContactUnit, ForceOnEachAtomIsOppositeWithTheTorqueOfTheTangentialForce) {
  System s = pair_along_x(-0.01);
  s.evaluate(true, false, 0.0);
  s.v[0] = {0.0, 0.5, 0.0};  // a slides along +y over b
  const auto out = s.evaluate(false, false);
  const bpm::PairContact& c = out[0].second;
  EXPECT_EQ(c.a, 0);
  EXPECT_NEAR(c.overlap, 0.01, 1e-15);
  EXPECT_DOUBLE_EQ(c.law.fn, 1.0e6 * std::pow(c.overlap, 1.5));  // Hertz, eq. (3)
  EXPECT_DOUBLE_EQ(c.law.ft[1], -2.0e5 * 0.5 * 1.0e-4);          // -K_t delta_t, below mu F_n
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(s.f[0][k], c.force[k]);
    EXPECT_EQ(s.f[1][k], -c.force[k]);
    EXPECT_EQ(s.torque[0][k], s.torque[1][k]);  // equal radii: the same torque on both
  }
  EXPECT_EQ(s.f[0][0], -c.law.fn);  // n, from b to a, is -x
  // -r n x F_t = -0.5 (-x) x (F_t,y y) = 0.5 F_t,y z.
  EXPECT_DOUBLE_EQ(s.torque[0][2], 0.5 * c.law.ft[1]);
}

TEST(BpmContactUnit, LowerIdAtomOrientsThePairBitForBit) {
  // The same two atoms with their local indices (and so the list's centre atom) exchanged.
  System s = pair_along_x(-0.01), t = pair_along_x(-0.01);
  t.x[0] = s.x[1], t.x[1] = s.x[0];
  t.tag = {2, 1};
  s.v[1] = t.v[0] = {0.01, -0.03, 0.02};
  s.omega[0] = t.omega[1] = {0.02, 0.03, -0.05};
  s.evaluate(true, true), t.evaluate(true, true);
  for (int step = 0; step < 5; ++step) {
    s.move(1.0e-4), t.move(1.0e-4);
    const auto cs = s.evaluate(false, false), ct = t.evaluate(false, false);
    EXPECT_EQ(cs[0].second.a, 0);
    EXPECT_EQ(ct[0].second.a, 1);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(s.f[0][k], t.f[1][k]);
      EXPECT_EQ(s.f[1][k], t.f[0][k]);
      EXPECT_EQ(s.torque[0][k], t.torque[1][k]);
      EXPECT_EQ(s.torque[1][k], t.torque[0][k]);
    }
  }
}

TEST(BpmContactUnit, GhostPartnerHasNoRecordAndGetsNoForce) {
  System s(2, 1);  // atom 1 is a ghost
  s.x[1] = {0.99, 0.0, 0.0};
  s.list = {{0, 1}};
  const auto out = s.evaluate(true, false);
  ASSERT_EQ(out[0].first, bpm::PairOutcome::interacting);
  EXPECT_EQ(s.store.size(), 1);
  ASSERT_NE(s.store.find(0, 2), nullptr);
  EXPECT_EQ(s.stamped, 1);
  EXPECT_LT(s.f[0][0], 0.0);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(s.f[1][k], 0.0);
}

TEST(BpmContactUnit, IndexedPassesGiveTheHistoriesThatFindingGives) {
  // A chain of four bonded atoms, stretched and sheared over steps between list builds; one
  // system reuses the index, the other finds every record.
  auto chain = [] {
    System s(4, 4);
    for (int i = 0; i < 4; ++i) {
      s.x[i] = {0.99 * i, 0.0, 0.0};
      s.v[i] = {0.001 * i * i, 0.0005 * i, 0.0};
      s.omega[i] = {0.0, 0.0, 0.001 * (i % 2)};
    }
    s.list = {{0, 1}, {0, 2}, {1, 2}, {2, 3}};
    return s;
  };
  System indexed = chain(), finding = chain();
  indexed.evaluate(true, true), finding.evaluate(true, true);
  for (int step = 1; step <= 20; ++step) {
    indexed.move(1.0e-3), finding.move(1.0e-3);
    finding.index.layout = 0;
    const bool sweep = step == 10;  // a neighbor list build
    indexed.evaluate(sweep, false), finding.evaluate(sweep, false);
    EXPECT_EQ(indexed.f, finding.f);
    EXPECT_EQ(indexed.torque, finding.torque);
  }
  int bonded = 0;
  for (int i = 0; i < 4; ++i) {
    ASSERT_EQ(indexed.store.count(i), finding.store.count(i));
    for (int k = 0; k < indexed.store.count(i); ++k) {
      const bpm::PairHistory& a = indexed.store.record(i, k).history;
      const bpm::PairHistory& b = finding.store.record(i, k).history;
      EXPECT_EQ(a.state, b.state);
      for (int d = 0; d < 3; ++d) EXPECT_EQ(a.shear[d], b.shear[d]);
      bonded += a.state == bpm::PairState::bonded;
    }
  }
  EXPECT_EQ(bonded, 2);  // (0, 1) held, with both records; (1, 2) and (2, 3) broke in tension
}

TEST(BpmContactUnit, TensileBreakBetweenBuildsDropsBothRecordsAndIsLocated) {
  System s = pair_along_x(0.0);
  s.radius[1] = 0.25;
  s.x[1] = {0.75, 0.0, 0.0};
  s.evaluate(true, true);
  s.x[1][0] += 3.0e-5;  // a stretch of 3e-5: 12 N of tension against F_bn = 10 N
  const auto out = s.evaluate(false, false);
  ASSERT_EQ(out[0].first, bpm::PairOutcome::interacting);
  const bpm::PairContact& c = out[0].second;
  EXPECT_EQ(c.law.broke, bpm::PairState::broken_tension);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(s.f[0][k], 0.0);
  EXPECT_EQ(s.store.count(0) + s.store.count(1), 0);
  EXPECT_EQ(s.index.slots[0], -1);
  const bpm::BreakSite site = c.break_site();
  EXPECT_NEAR(site.point[0], 0.5 + 1.5e-5, 1e-12);  // midway through the gap
  EXPECT_DOUBLE_EQ(site.normal[0], -1.0);
  EXPECT_EQ(site.width, bpm::bond_contact_width(0.5, 0.25));
  // Apart now and without a history: nothing more to evaluate.
  EXPECT_EQ(s.evaluate(false, false)[0].first, bpm::PairOutcome::apart);
}

TEST(BpmContactUnit, ShearBreakKeepsTheContactHistory) {
  System s = pair_along_x(-0.001);
  s.evaluate(true, true);
  s.v[1] = {0.0, 1.0, 0.0};  // 1e-4 of shear in one step: 20 N against F_bs = 8 N
  const auto out = s.evaluate(false, false);
  EXPECT_EQ(out[0].second.law.broke, bpm::PairState::broken_shear);
  ASSERT_NE(s.store.find(0, 2), nullptr);
  EXPECT_EQ(s.store.find(0, 2)->history.state, bpm::PairState::broken_shear);
  EXPECT_EQ(s.store.find(1, 1)->history.state, bpm::PairState::bonded);  // the copy, not yet
  // The copy is brought up to date in the next sweep.
  s.v[1] = Vec{};
  s.evaluate(true, false);
  EXPECT_EQ(s.store.find(1, 1)->history.state, bpm::PairState::broken_shear);
  EXPECT_EQ(s.stamped, 2);
}

TEST(BpmContactUnit, ContactEndedInASweepIsDroppedThroughItsStamp) {
  System s = pair_along_x(-0.01);
  s.evaluate(true, false);
  ASSERT_EQ(s.store.count(0), 1);
  s.x[1][0] += 0.02;  // apart again
  const auto out = s.evaluate(true, false);
  EXPECT_EQ(out[0].first, bpm::PairOutcome::interacting);  // its history ends in this pass
  EXPECT_EQ(s.stamped, 0);
  EXPECT_EQ(s.store.count(0) + s.store.count(1), 0);  // remove_unseen dropped it
}

TEST(BpmContactUnit, CoincidentAtomsAreReported) {
  System s = pair_along_x(-1.0);
  const auto out = s.evaluate(true, false);
  EXPECT_EQ(out[0].first, bpm::PairOutcome::coincident);
  EXPECT_EQ(out[0].second.r, 0.0);
}

TEST(BpmContactUnit, TangentialIncrementOfSlidingAndSpin) {
  const double n[3] = {1.0, 0.0, 0.0}, zero[3] = {0.0, 0.0, 0.0};
  const double va[3] = {3.0, 2.0, 0.0}, wa[3] = {0.0, 0.0, 4.0}, wb[3] = {0.0, 0.0, 1.0};
  double out[3];
  bpm::tangential_increment(n, va, zero, zero, zero, 0.5, 0.25, 0.1, out);
  EXPECT_DOUBLE_EQ(out[0], 0.0);  // the normal part is removed
  EXPECT_DOUBLE_EQ(out[1], 0.2);
  // a's contact point, at -r_a n, moves by w_a x (-r_a n) = -r_a w_a y; b's by +r_b w_b x n.
  bpm::tangential_increment(n, zero, zero, wa, wb, 0.5, 0.25, 0.1, out);
  EXPECT_DOUBLE_EQ(out[1], -(0.5 * 4.0 + 0.25 * 1.0) * 0.1);
  EXPECT_EQ(out[2], 0.0);
}

TEST(BpmContactUnit, BondStrengthsDependOnlyOnTheSeedAndTheIds) {
  bpm::BondCoeff c;
  const bpm::PairHistory nominal = bpm::make_bond(c, 3, 8, 1.0e-6);
  EXPECT_EQ(nominal.strength_n, 1.0);
  EXPECT_EQ(nominal.strength_s, 1.0);
  EXPECT_EQ(nominal.overlap0, 1.0e-6);
  c.weibull_shape = 6.0;
  c.seed = 10007;
  const bpm::PairHistory h = bpm::make_bond(c, 3, 8, 0.0);
  EXPECT_NE(h.strength_n, 1.0);
  EXPECT_NE(h.strength_n, h.strength_s);
  EXPECT_EQ(bpm::make_bond(c, 3, 8, 0.5).strength_n, h.strength_n);
  EXPECT_NE(bpm::make_bond(c, 3, 9, 0.0).strength_n, h.strength_n);
  c.seed = 10009;
  EXPECT_NE(bpm::make_bond(c, 3, 8, 0.0).strength_n, h.strength_n);
}
