// One evaluation of pair_style bpm/contact over a neighbor list, free of LIGGGHTS so that unit
// tests exercise exactly the code the pair style runs: per neighbor-list entry, the pair's
// history from the BondStore, the force law of bpm_force_law.h (contact bond with its breakage
// test, or frictional contact), and the bookkeeping that keeps, adds or ends the history.
// PairBpmContact::compute() is the neighbor loop around ContactPass::evaluate(); it applies the
// forces (apply_pair_force) and tallies the virial and the breaks.
//
// Every pair is evaluated in the orientation of its lower-ID atom a, so the ranks that own a and
// b (newton off: both see the pair) compute bit-identical forces and histories, and each stores
// them with its own atom.
//
// Where this rank owns both atoms, the record of the atom with the lower local index p is the
// pair's history and that of the other atom q a copy (BondStore::Record); p is the list's centre
// atom i (the half list holds an owned pair once, with j > i), so the histories are read atom
// after atom in memory order. The copy is brought up to date, and the records of pairs that left
// the neighbor list are dropped, in a sweep: the first evaluation after a neighbor list build,
// when the records of both atoms are found and stamped. Between builds only p's record is read
// and written, and a pair whose history ends is dropped from both atoms at once.
//
// Finding a record means scanning the atom's partner list; where an evaluation neither moved
// records nor followed a list build, the next one takes the records' indices from a HistoryIndex
// instead (the same records: the results do not depend on it).
#ifndef BPLBM_BPM_CONTACT_H
#define BPLBM_BPM_CONTACT_H

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "bpm_bond_store.h"
#include "bpm_cracks.h"
#include "bpm_force_law.h"

namespace bplbm::bpm {

// The bond coefficients of one pair of atom types (pair_coeff).
struct BondCoeff {
  BondParams bond;
  double weibull_shape = 0.0;  // 0: every bond has the nominal strengths
  int seed = 0;
};

// A bond made now between atoms of IDs tag_a < tag_b, with Weibull-distributed strength factors
// where the coefficients ask for them (a function of the seed and the two IDs only). Out of line:
// bonds are made in one evaluation, and the pair loop stays compact.
[[gnu::noinline]] inline PairHistory make_bond(const BondCoeff& c, int tag_a, int tag_b,
                                               double overlap) {
  double strength_n = 1.0, strength_s = 1.0;
  if (c.weibull_shape > 0.0) {
    const std::uint64_t key =
        (static_cast<std::uint64_t>(tag_a) << 32) | static_cast<std::uint32_t>(tag_b);
    const std::uint64_t seed = static_cast<std::uint64_t>(c.seed);
    strength_n = weibull_factor(c.weibull_shape, hash_uniform(2 * seed, key));
    strength_s = weibull_factor(c.weibull_shape, hash_uniform(2 * seed + 1, key));
  }
  return new_bond(overlap, strength_n, strength_s);
}

// Tangential displacement of a's contact point relative to b's in one step: the relative
// velocity of the contact points (centre velocities v, spins w, radii r, n from b to a) minus
// its normal part, times dt.
inline void tangential_increment(const double n[3], const double va[3], const double vb[3],
                                 const double wa[3], const double wb[3], double ra, double rb,
                                 double dt, double out[3]) {
  const double vrel[3] = {va[0] - vb[0], va[1] - vb[1], va[2] - vb[2]};
  const double vn = dot3(vrel, n);
  const double wr[3] = {ra * wa[0] + rb * wb[0], ra * wa[1] + rb * wb[1], ra * wa[2] + rb * wb[2]};
  out[0] = (vrel[0] - vn * n[0] - (wr[1] * n[2] - wr[2] * n[1])) * dt;
  out[1] = (vrel[1] - vn * n[1] - (wr[2] * n[0] - wr[0] * n[2])) * dt;
  out[2] = (vrel[2] - vn * n[2] - (wr[0] * n[1] - wr[1] * n[0])) * dt;
}

// The per-atom arrays of a pass by local index (owned atoms 0 .. nlocal - 1, then ghosts), as
// LIGGGHTS's atom_style granular holds them.
struct AtomArrays {
  double** x = nullptr;
  double** v = nullptr;
  double** omega = nullptr;
  double** f = nullptr;
  double** torque = nullptr;
  const double* radius = nullptr;
  const int* tag = nullptr;
  const int* type = nullptr;
  const int* mask = nullptr;
  int nlocal = 0;
};

// Per neighbor-list entry, in list order, the store index of the pair's history (-1: none),
// valid while the list and the store's layout are those of `layout` (0: invalid).
struct HistoryIndex {
  std::vector<int> slots;
  unsigned long layout = 0;
};

// What is fixed for one evaluation of all pairs.
struct PassSettings {
  double dt = 0.0;         // time step; 0 where nothing moved since the previous evaluation
  bool sweep = false;      // first evaluation after a neighbor list build (or a run's set-up)
  long stamp = 0;          // marks the records a sweep sees
  bool bonding = false;    // bond the pairs of bonding atoms in this evaluation
  int bond_group = 0;      // group bit of the atoms that bond
  double tolerance = 0.0;  // largest gap bonded, as a fraction of the mean radius of the pair
};

enum class PairOutcome { apart, interacting, coincident };

// Where a bond broke, as fix bpm/bond logs it.
struct BreakSite {
  double point[3];   // on the line of centres, midway through the overlap
  double normal[3];  // n, from b to a
  double width;      // bond_contact_width() of the pair
};

// One pair as evaluated: the atoms (a of the lower ID), the geometry and the force on a.
struct PairContact {
  int a = 0, b = 0;
  double ra = 0.0, rb = 0.0;
  const double* xb = nullptr;
  double del[3] = {0.0, 0.0, 0.0};    // x_a - x_b
  double r = 0.0;                     // |del|
  double overlap = 0.0;               // ra + rb - r
  double n[3] = {0.0, 0.0, 0.0};      // del / r
  PairForce law;                      // the force law's result
  double force[3] = {0.0, 0.0, 0.0};  // total force on a, law.fn n + law.ft

  BreakSite break_site() const {
    const double lever = rb - 0.5 * overlap;
    return {{xb[0] + lever * n[0], xb[1] + lever * n[1], xb[2] + lever * n[2]},
            {n[0], n[1], n[2]},
            bond_contact_width(ra, rb)};
  }
};

// Adds the pair's force to a and its opposite to b, and the torque of the tangential force about
// each centre, -r n x F_t. A ghost's share is not kept (ghost forces are not used with newton off).
inline void apply_pair_force(const AtomArrays& atoms, const PairContact& c) {
  const double* ft = c.law.ft;
  const double* n = c.n;
  const double nxft[3] = {n[1] * ft[2] - n[2] * ft[1], n[2] * ft[0] - n[0] * ft[2],
                          n[0] * ft[1] - n[1] * ft[0]};
  double scratch[2][3];
  const bool own_a = c.a < atoms.nlocal, own_b = c.b < atoms.nlocal;
  double* fa = own_a ? atoms.f[c.a] : scratch[0];
  double* ta = own_a ? atoms.torque[c.a] : scratch[1];
  double* fb = own_b ? atoms.f[c.b] : scratch[0];
  double* tb = own_b ? atoms.torque[c.b] : scratch[1];
  for (int k = 0; k < 3; ++k) {
    fa[k] += c.force[k];
    ta[k] -= c.ra * nxft[k];
  }
  for (int k = 0; k < 3; ++k) {
    fb[k] -= c.force[k];
    tb[k] -= c.rb * nxft[k];
  }
}

class ContactPass {
 public:
  // One pass over a neighbor list, with coeff[type a][type b]. The index is read if this is not
  // a sweep and no record moved since the index was written (the list is the same: no build).
  ContactPass(const AtomArrays& atoms, const ContactParams& contact,
              const std::vector<std::vector<BondCoeff> >& coeff, BondStore& bonds,
              HistoryIndex& index, const PassSettings& settings)
      : atoms_(atoms),
        contact_(contact),
        coeff_(coeff),
        bonds_(bonds),
        index_(index),
        settings_(settings),
        layout_(bonds.layout()),
        indexed_(!settings.sweep && index.layout == layout_) {}

  // Whether the pass reads the records' indices from the index; if not, give it the number of
  // neighbor-list entries with index_entries() before the first evaluate().
  bool indexed() const { return indexed_; }
  void index_entries(std::size_t entries) { index_.slots.resize(entries); }

  // Evaluates neighbor-list entry `slot`, the pair of local atoms (i, j); on `interacting` c
  // holds the pair and its force (not yet applied), on `coincident` the atoms and their distance.
  // Forced inline: it is the body of the pair style's neighbor loop, once per pair.
  [[gnu::always_inline]] inline PairOutcome evaluate(int i, int j, std::size_t slot,
                                                     PairContact& c);

  // Records stamped so far (for BondStore::remove_unseen after a sweep).
  long stamped() const { return stamped_; }
  // Ends the pass: the indices taken stay valid for the next one if no record moved since.
  void finish() { index_.layout = bonds_.layout() == layout_ ? layout_ : 0; }

 private:
  const AtomArrays atoms_;
  const ContactParams& contact_;
  const std::vector<std::vector<BondCoeff> >& coeff_;
  BondStore& bonds_;
  HistoryIndex& index_;
  const PassSettings settings_;
  const unsigned long layout_;
  bool indexed_;
  long stamped_ = 0;
};

PairOutcome ContactPass::evaluate(int i, int j, std::size_t slot, PairContact& c) {
  const int* tag = atoms_.tag;
  const int nlocal = atoms_.nlocal;
  const bool sweep = settings_.sweep;
  // The branches here are chosen by data (which atom has the lower ID, which is a ghost) and
  // would be mispredicted often: they are computed without branching.
  const int swap = -static_cast<int>(tag[j] < tag[i]);  // all bits set: a = j
  const int a = i ^ ((i ^ j) & swap);
  const int b = i ^ j ^ a;
  // Each atom's values read once (the force writes could alias them for the compiler).
  const double *xa = atoms_.x[a], *xb = atoms_.x[b];
  const double ra = atoms_.radius[a], rb = atoms_.radius[b];

  const double del[3] = {xa[0] - xb[0], xa[1] - xb[1], xa[2] - xb[2]};
  const double r = std::sqrt(dot3(del, del));
  const double radsum = ra + rb;
  const double overlap = radsum - r;

  // The history is p's record (p, the lower index, is owned: ghosts come after the owned
  // atoms). q's is a copy if q is owned, needed in a sweep (and where p has no record, as then q
  // has none either). The index holds the history's store index.
  const int p = std::min(i, j), q = i ^ j ^ p;
  const bool own_q = q < nlocal;
  std::vector<int>& slots = index_.slots;
  BondStore::Record* rec_p;
  if (indexed_) {
    const int index = slots[slot];
    rec_p = index < 0 ? nullptr : bonds_.at(index);
  } else {
    rec_p = bonds_.find(p, tag[q]);
  }
  const bool look_q = own_q & (sweep | !rec_p);
  BondStore::Record* rec_q = look_q ? bonds_.find(q, tag[p]) : nullptr;
  BondStore::Record* known = rec_p ? rec_p : rec_q;
  const bool bond_now = settings_.bonding &&
                        (atoms_.mask[a] & atoms_.mask[b] & settings_.bond_group) &&
                        overlap > -settings_.tolerance * 0.5 * radsum &&
                        !(known && known->history.state == PairState::bonded);
  if (!known && overlap <= 0.0 && !bond_now) {
    if (!indexed_) slots[slot] = -1;
    return PairOutcome::apart;
  }

  c.a = a;
  c.b = b;
  c.r = r;
  if (r <= 1e-9 * radsum) return PairOutcome::coincident;
  c.ra = ra;
  c.rb = rb;
  c.xb = xb;
  c.overlap = overlap;
  for (int k = 0; k < 3; ++k) c.del[k] = del[k];
  const double rinv = 1.0 / r;
  const double n[3] = {del[0] * rinv, del[1] * rinv, del[2] * rinv};
  for (int k = 0; k < 3; ++k) c.n[k] = n[k];
  double dshear[3];
  tangential_increment(n, atoms_.v[a], atoms_.v[b], atoms_.omega[a], atoms_.omega[b], ra, rb,
                       settings_.dt, dshear);

  const BondCoeff& coeff = coeff_[atoms_.type[a]][atoms_.type[b]];
  // Evaluate in place in the record found (or in a fresh history), then copy it to the pair's
  // other record if this rank owns both atoms.
  PairHistory fresh;
  PairHistory* h = &fresh;
  if (bond_now) {
    fresh = make_bond(coeff, tag[a], tag[b], overlap);
    dshear[0] = dshear[1] = dshear[2] = 0.0;  // a bond made now carries no load
  } else if (known) {
    h = &known->history;
  }
  const PairForce pf = bpm::evaluate(contact_, coeff.bond, *h, n, overlap, dshear);
  c.law = pf;

  // Keep the history while the pair is bonded or touching. Otherwise (contact ended, or bond
  // just broken in tension) it ends: in a sweep it is left unstamped and remove_unseen() drops
  // it, otherwise it is dropped now.
  const bool keep = h->state == PairState::bonded || overlap > 0.0;
  if (!keep && !sweep) {
    bonds_.drop(p, tag[q]);
    if (own_q) bonds_.drop(q, tag[p]);
    rec_p = rec_q = nullptr;
  }
  const bool add = keep & ((rec_p == nullptr) | (look_q & (rec_q == nullptr)));
  if (add) {
    if (h != &fresh) {  // add() may move the records
      fresh = *h;
      h = &fresh;
    }
    if (!rec_p) bonds_.add(p, tag[q]);
    if (look_q && !rec_q) bonds_.add(q, tag[p]);
    rec_p = bonds_.find(p, tag[q]);
    rec_q = look_q ? bonds_.find(q, tag[p]) : nullptr;
  }
  if (bonds_.layout() != layout_) indexed_ = false;  // records moved: find them from now on
  if (!indexed_ || add) slots[slot] = rec_p ? bonds_.index_of(rec_p) : -1;
  // Between builds the history was updated in place, unless it is new.
  if (sweep || h == &fresh)
    for (BondStore::Record* rec : {rec_p, rec_q})
      if (rec) {
        if (&rec->history != h) rec->history = *h;
        if (keep && sweep) {
          rec->stamp = settings_.stamp;
          ++stamped_;
        }
      }

  for (int k = 0; k < 3; ++k) c.force[k] = pf.fn * n[k] + pf.ft[k];
  return PairOutcome::interacting;
}

}  // namespace bplbm::bpm

#endif
