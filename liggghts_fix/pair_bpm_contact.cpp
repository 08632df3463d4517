#include "pair_bpm_contact.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

#include "atom.h"
#include "bpm_cracks.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_bpm_bond.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "style_args.h"
#include "update.h"

using namespace LAMMPS_NS;
namespace bpm = bplbm::bpm;

PairBpmContact::PairBpmContact(LAMMPS* lmp) : Pair(lmp) {
  single_enable = 0;
  restartinfo = 0;
  // With newton off a pair's force reaches only owned atoms: the virial is tallied per pair.
  no_virial_fdotr_compute = 1;
}

PairBpmContact::~PairBpmContact() {
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
  }
}

void PairBpmContact::allocate() {
  allocated = 1;
  const int n = atom->ntypes;
  memory->create(setflag, n + 1, n + 1, "pair:setflag");
  memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) setflag[i][j] = 0;
  coeff_.assign(n + 1, std::vector<BondCoeff>(n + 1));
}

// pair_style bpm/contact contact linear|hertz kn KN kt KT friction MU [damping local ALPHA]
void PairBpmContact::settings(int narg, char** arg) {
  bplbm::StyleArgs args(lmp, "pair_style bpm/contact", narg, arg, 0);
  bool have_model = false, have_kn = false, have_kt = false, have_mu = false;
  local_damping_ = 0.0;
  while (!args.done()) {
    const char* key = args.word("keyword");
    if (!strcmp(key, "contact")) {
      contact_.model = args.choice<bpm::ContactModel>(
          "contact", {{"linear", bpm::ContactModel::linear}, {"hertz", bpm::ContactModel::hertz}});
      have_model = true;
    } else if (!strcmp(key, "kn")) {
      contact_.kn = args.greater("kn", 0);
      have_kn = true;
    } else if (!strcmp(key, "kt")) {
      contact_.kt = args.greater("kt", 0);
      have_kt = true;
    } else if (!strcmp(key, "friction")) {
      contact_.mu = args.at_least("friction", 0);
      have_mu = true;
    } else if (!strcmp(key, "damping")) {
      if (!args.accept("local")) args.fail("damping needs the form damping local ALPHA");
      local_damping_ = args.number("damping local ALPHA");
      if (!(local_damping_ >= 0.0 && local_damping_ < 1.0))
        args.fail("damping local ALPHA needs 0 <= ALPHA < 1, got %g", local_damping_);
    } else {
      args.fail("unknown keyword '%s' (allowed: contact, kn, kt, friction, damping)", key);
    }
  }
  if (!(have_model && have_kn && have_kt && have_mu))
    args.fail("needs contact linear|hertz kn KN kt KT friction MU (missing:%s%s%s%s)",
              have_model ? "" : " contact", have_kn ? "" : " kn", have_kt ? "" : " kt",
              have_mu ? "" : " friction");
}

// pair_coeff I J bond_kn KNB bond_kt KTB bond_fn FBN bond_fs FBS [spread weibull M seed S]
void PairBpmContact::coeff(int narg, char** arg) {
  if (narg < 2) error->all(FLERR, "Incorrect args for pair coefficients: need I J and keywords");
  if (!allocated) allocate();
  int ilo, ihi, jlo, jhi;
  force->bounds(arg[0], atom->ntypes, ilo, ihi);
  force->bounds(arg[1], atom->ntypes, jlo, jhi);

  bplbm::StyleArgs args(lmp, "pair_coeff (bpm/contact)", narg, arg, 2);
  BondCoeff c;
  bool have_kn = false, have_kt = false, have_fn = false, have_fs = false;
  while (!args.done()) {
    const char* key = args.word("keyword");
    if (!strcmp(key, "bond_kn")) {
      c.bond.kn = args.greater("bond_kn", 0);
      have_kn = true;
    } else if (!strcmp(key, "bond_kt")) {
      c.bond.kt = args.greater("bond_kt", 0);
      have_kt = true;
    } else if (!strcmp(key, "bond_fn")) {
      c.bond.fn = args.greater("bond_fn", 0);
      have_fn = true;
    } else if (!strcmp(key, "bond_fs")) {
      c.bond.fs = args.greater("bond_fs", 0);
      have_fs = true;
    } else if (!strcmp(key, "spread")) {
      if (!args.accept("weibull")) args.fail("spread needs the form spread weibull M seed S");
      c.weibull_shape = args.greater("weibull M", 0);
      if (!args.accept("seed")) args.fail("spread needs the form spread weibull M seed S");
      c.seed = args.integer_at_least("seed (a prime > 10000)", 10001);
    } else {
      args.fail("unknown keyword '%s' (allowed: bond_kn, bond_kt, bond_fn, bond_fs, spread)", key);
    }
  }
  if (!(have_kn && have_kt && have_fn && have_fs))
    args.fail("needs bond_kn KNB bond_kt KTB bond_fn FBN bond_fs FBS (missing:%s%s%s%s)",
              have_kn ? "" : " bond_kn", have_kt ? "" : " bond_kt", have_fn ? "" : " bond_fn",
              have_fs ? "" : " bond_fs");

  int count = 0;
  for (int i = ilo; i <= ihi; ++i)
    for (int j = std::max(jlo, i); j <= jhi; ++j) {
      coeff_[i][j] = coeff_[j][i] = c;
      setflag[i][j] = 1;
      ++count;
    }
  if (count == 0) error->all(FLERR, "Incorrect args for pair coefficients: no type pair selected");
}

// Two atoms at (nearly) the same position have no contact normal: stop instead of a NaN force.
void PairBpmContact::coincident_atoms(int tag_a, int tag_b, double r) {
  char msg[256];
  snprintf(msg, sizeof msg,
           "Pair bpm/contact: atoms %d and %d are %g apart, at the same position: no contact "
           "normal; check the input positions (create_atoms twice, read_data duplicates)",
           tag_a, tag_b, r);
  error->one(FLERR, msg);
  std::abort();  // error->one does not return
}

void PairBpmContact::init_style() {
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "Pair bpm/contact requires atom_style granular (radius, rmass, omega)");
  if (force->newton_pair)
    error->all(FLERR,
               "Pair bpm/contact requires newton off (each rank evaluates its own atoms' pairs)");
  if (!comm->ghost_velocity)
    error->all(FLERR,
               "Pair bpm/contact requires ghost velocities: use 'communicate single vel yes'");

  const int nstore = modify->n_fixes_style_strict("bpm/bond");
  if (nstore != 1)
    error->all(FLERR,
               "Pair bpm/contact needs exactly one fix bpm/bond (the contact and bond store)");
  store_ = static_cast<FixBpmBond*>(modify->find_fix_style_strict("bpm/bond", 0));
  store_->set_local_damping(local_damping_);
  slots_layout_ = 0;  // the store may be a new one

  const int r = neighbor->request(this);
  neighbor->requests[r]->half = 0;
  neighbor->requests[r]->gran = 1;

  // Ghost atoms must reach 2 * the largest radius, including particles still to be inserted.
  double local_max = 0.0;
  for (int i = 0; i < atom->nlocal; ++i) local_max = std::max(local_max, atom->radius[i]);
  MPI_Allreduce(&local_max, &max_radius_, 1, MPI_DOUBLE, MPI_MAX, world);
  for (int f = 0; f < modify->nfix; ++f)
    for (int t = 1; t <= atom->ntypes; ++t)
      max_radius_ = std::max(max_radius_, modify->fix[f]->max_rad(t));

  // A bond is found through the neighbor list: it must stay in it until it breaks in tension.
  for (int i = 1; i <= atom->ntypes; ++i)
    for (int j = i; j <= atom->ntypes; ++j) {
      if (!setflag[i][j]) continue;
      const bpm::BondParams& b = coeff_[i][j].bond;
      const double stretch = b.fn / b.kn;
      if (coeff_[i][j].weibull_shape == 0.0 && neighbor->skin <= stretch) {
        char msg[256];
        snprintf(msg, sizeof msg,
                 "Pair bpm/contact: neighbor skin %g must exceed the largest bond stretch "
                 "bond_fn/bond_kn = %g (types %d %d)",
                 neighbor->skin, stretch, i, j);
        error->all(FLERR, msg);
      }
    }
  check_timestep();
}

// Critical time step of a chain of the lightest particles on the stiffest spring,
// dt_c = sqrt(m_min / k_max) (the stability limit 2/omega_max of velocity Verlet with
// omega_max^2 = 4 k / m). Hertz contacts use their tangent stiffness 3/2 K_n sqrt(delta) at an
// overlap of 5% of the smallest radius.
void PairBpmContact::check_timestep() {
  double local[2] = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
  for (int i = 0; i < atom->nlocal; ++i) {
    local[0] = std::min(local[0], atom->rmass[i]);
    local[1] = std::min(local[1], atom->radius[i]);
  }
  double global[2];
  MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_MIN, world);
  if (atom->natoms == 0) return;
  const double m_min = global[0], r_min = global[1];
  double k_max = contact_.kt;
  k_max = std::max(k_max, contact_.model == bpm::ContactModel::linear
                              ? contact_.kn
                              : 1.5 * contact_.kn * std::sqrt(0.05 * r_min));
  for (int i = 1; i <= atom->ntypes; ++i)
    for (int j = i; j <= atom->ntypes; ++j)
      if (setflag[i][j]) k_max = std::max({k_max, coeff_[i][j].bond.kn, coeff_[i][j].bond.kt});
  const double dt_crit = std::sqrt(m_min / k_max);
  if (comm->me == 0) {
    char msg[200];
    snprintf(msg, sizeof msg,
             "Pair bpm/contact: critical time step sqrt(m_min/k_max) = %g (m_min = %g, k_max = "
             "%g); time step %g\n",
             dt_crit, m_min, k_max, update->dt);
    if (screen) fputs(msg, screen);
    if (logfile) fputs(msg, logfile);
  }
  if (update->dt > dt_crit) {
    char msg[200];
    snprintf(msg, sizeof msg,
             "Pair bpm/contact: time step %g exceeds the critical time step %g; reduce timestep",
             update->dt, dt_crit);
    error->all(FLERR, msg);
  }
}

double PairBpmContact::init_one(int i, int j) {
  if (!setflag[i][j]) {
    char msg[160];
    snprintf(msg, sizeof msg, "Pair bpm/contact: no pair_coeff for types %d %d (no mixing)", i, j);
    error->all(FLERR, msg);
  }
  return 2.0 * max_radius_;
}

bpm::PairHistory PairBpmContact::make_bond(const BondCoeff& c, int tag_a, int tag_b,
                                           double overlap) const {
  double strength_n = 1.0, strength_s = 1.0;
  if (c.weibull_shape > 0.0) {
    const std::uint64_t key =
        (static_cast<std::uint64_t>(tag_a) << 32) | static_cast<std::uint32_t>(tag_b);
    const std::uint64_t seed = static_cast<std::uint64_t>(c.seed);
    strength_n = bpm::weibull_factor(c.weibull_shape, bpm::hash_uniform(2 * seed, key));
    strength_s = bpm::weibull_factor(c.weibull_shape, bpm::hash_uniform(2 * seed + 1, key));
  }
  return bpm::new_bond(overlap, strength_n, strength_s);
}

// Every pair is evaluated in the orientation of its lower-ID atom a, so the ranks that own a
// and b (newton off: both see the pair) compute bit-identical forces and histories, and each
// stores them with its own atom. A break is counted by the rank that owns a.
//
// Where this rank owns both atoms, the record of the atom with the lower local index p is the
// pair's history and that of the other atom q a copy (bpm::BondStore::Record); p is the list's
// centre atom i (the half list holds an owned pair once, with j > i), so the histories are read
// atom after atom in memory order. The copy is brought up to date, and the records of pairs that
// left the neighbor list are dropped, in a sweep: the first evaluation after a neighbor list
// build, when the records of both atoms are found and stamped. Between builds only p's record is
// read and written, and a pair whose history ends is dropped from both atoms at once.
//
// Finding a record means scanning the atom's partner list; where an evaluation neither moved
// records nor followed a list build, the next one takes the records' indices from slots_ instead
// (the same records: the results do not depend on it).
void PairBpmContact::compute(int eflag, int vflag) {
  if (eflag || vflag)
    ev_setup(eflag, vflag);
  else
    evflag = vflag_fdotr = 0;

  double** x = atom->x;
  double** v = atom->v;
  double** f = atom->f;
  double** omega = atom->omega;
  double** torque = atom->torque;
  const double* radius = atom->radius;
  const int* tag = atom->tag;
  const int* type = atom->type;
  const int* mask = atom->mask;
  const int nlocal = atom->nlocal;
  // The set-up evaluation of a run sees the positions of the last step again (or the initial
  // ones): no tangential displacement has happened since the previous evaluation.
  const double dt = update->setupflag ? 0.0 : update->dt;

  const bool bonding = store_->bonding_due();
  const int bond_group = store_->groupbit;
  const double tolerance = store_->bond_tolerance();
  const bool sweep = update->setupflag || neighbor->ago == 0;
  const long stamp = store_->next_stamp();
  bpm::BondStore& bonds = store_->bonds();
  long stamped = 0;

  const int inum = list->inum;
  const int* ilist = list->ilist;
  const int* numneigh = list->numneigh;
  int** firstneigh = list->firstneigh;

  const unsigned long layout = bonds.layout();
  bool cached = !sweep && slots_layout_ == layout;
  if (!cached) {
    std::size_t entries = 0;
    for (int ii = 0; ii < inum; ++ii) entries += numneigh[ilist[ii]];
    slots_.resize(entries);
  }
  std::size_t slot = 0;  // list entry
  for (int ii = 0; ii < inum; ++ii) {
    const int i = ilist[ii];
    const int* jlist = firstneigh[i];
    for (int jj = 0; jj < numneigh[i]; ++jj, ++slot) {
      const int j = jlist[jj] & NEIGHMASK;
      // The branches of this loop are chosen by data (which atom has the lower ID, which is a
      // ghost) and would be mispredicted often: they are computed without branching.
      const int swap = -static_cast<int>(tag[j] < tag[i]);  // all bits set: a = j
      const int a = i ^ ((i ^ j) & swap);
      const int b = i ^ j ^ a;
      const bool own_a = a < nlocal, own_b = b < nlocal;
      // Each atom's values read once (the force writes below could alias them for the compiler).
      const double *xa = x[a], *xb = x[b];
      const double ra = radius[a], rb = radius[b];

      const double del[3] = {xa[0] - xb[0], xa[1] - xb[1], xa[2] - xb[2]};
      const double r = std::sqrt(bpm::dot3(del, del));
      const double radsum = ra + rb;
      const double overlap = radsum - r;

      // The history is p's record (p, the lower index, is owned: ghosts come after the owned
      // atoms). q's is a copy if q is owned, needed in a sweep (and where p has no record, as
      // then q has none either). slots_ holds the history's index.
      const int p = std::min(i, j), q = i ^ j ^ p;
      const bool own_q = q < nlocal;
      bpm::BondStore::Record* rec_p;
      if (cached) {
        const int index = slots_[slot];
        rec_p = index < 0 ? nullptr : bonds.at(index);
      } else {
        rec_p = bonds.find(p, tag[q]);
      }
      const bool look_q = own_q & (sweep | !rec_p);
      bpm::BondStore::Record* rec_q = look_q ? bonds.find(q, tag[p]) : nullptr;
      bpm::BondStore::Record* known = rec_p ? rec_p : rec_q;
      const bool bond_now = bonding && (mask[a] & mask[b] & bond_group) &&
                            overlap > -tolerance * 0.5 * radsum &&
                            !(known && known->history.state == bpm::PairState::bonded);
      if (!known && overlap <= 0.0 && !bond_now) {
        if (!cached) slots_[slot] = -1;
        continue;
      }

      if (r <= 1e-9 * radsum) coincident_atoms(tag[a], tag[b], r);
      const double rinv = 1.0 / r;
      const double n[3] = {del[0] * rinv, del[1] * rinv, del[2] * rinv};
      // Relative velocity of a's contact point with respect to b's.
      const double *va = v[a], *vb = v[b], *wa = omega[a], *wb = omega[b];
      const double vrel[3] = {va[0] - vb[0], va[1] - vb[1], va[2] - vb[2]};
      const double vn = bpm::dot3(vrel, n);
      const double wr[3] = {ra * wa[0] + rb * wb[0], ra * wa[1] + rb * wb[1],
                            ra * wa[2] + rb * wb[2]};
      double dshear[3] = {(vrel[0] - vn * n[0] - (wr[1] * n[2] - wr[2] * n[1])) * dt,
                          (vrel[1] - vn * n[1] - (wr[2] * n[0] - wr[0] * n[2])) * dt,
                          (vrel[2] - vn * n[2] - (wr[0] * n[1] - wr[1] * n[0])) * dt};

      const BondCoeff& coeff = coeff_[type[a]][type[b]];
      // Evaluate in place in the record found (or in a fresh history), then copy it to the
      // pair's other record if this rank owns both atoms.
      bpm::PairHistory fresh;
      bpm::PairHistory* h = &fresh;
      if (bond_now) {
        fresh = make_bond(coeff, tag[a], tag[b], overlap);
        dshear[0] = dshear[1] = dshear[2] = 0.0;  // a bond made now carries no load
      } else if (known) {
        h = &known->history;
      }
      const bpm::PairForce pf = bpm::evaluate(contact_, coeff.bond, *h, n, overlap, dshear);

      if (pf.broke != bpm::PairState::contact && own_a) {
        const double lever = rb - 0.5 * overlap;
        const double point[3] = {xb[0] + lever * n[0], xb[1] + lever * n[1], xb[2] + lever * n[2]};
        store_->record_break(tag[a], tag[b], pf.broke, point, n, bpm::bond_contact_width(ra, rb));
      }

      // Keep the history while the pair is bonded or touching. Otherwise (contact ended, or bond
      // just broken in tension) it ends: in a sweep it is left unstamped and remove_unseen()
      // drops it, otherwise it is dropped now.
      const bool keep = h->state == bpm::PairState::bonded || overlap > 0.0;
      if (!keep && !sweep) {
        bonds.drop(p, tag[q]);
        if (own_q) bonds.drop(q, tag[p]);
        rec_p = rec_q = nullptr;
      }
      const bool add = keep & ((rec_p == nullptr) | (look_q & (rec_q == nullptr)));
      if (add) {
        if (h != &fresh) {  // add() may move the records
          fresh = *h;
          h = &fresh;
        }
        if (!rec_p) bonds.add(p, tag[q]);
        if (look_q && !rec_q) bonds.add(q, tag[p]);
        rec_p = bonds.find(p, tag[q]);
        rec_q = look_q ? bonds.find(q, tag[p]) : nullptr;
      }
      if (bonds.layout() != layout) cached = false;  // records moved: find them from now on
      if (!cached || add) slots_[slot] = rec_p ? bonds.index_of(rec_p) : -1;
      // Between builds the history was updated in place, unless it is new.
      if (sweep || h == &fresh)
        for (bpm::BondStore::Record* rec : {rec_p, rec_q})
          if (rec) {
            if (&rec->history != h) rec->history = *h;
            if (keep && sweep) {
              rec->stamp = stamp;
              ++stamped;
            }
          }

      const double force[3] = {pf.fn * n[0] + pf.ft[0], pf.fn * n[1] + pf.ft[1],
                               pf.fn * n[2] + pf.ft[2]};
      // Torque of the tangential force about each centre: -r n x F_t, for a and for b.
      const double nxft[3] = {n[1] * pf.ft[2] - n[2] * pf.ft[1], n[2] * pf.ft[0] - n[0] * pf.ft[2],
                              n[0] * pf.ft[1] - n[1] * pf.ft[0]};
      // A ghost's share goes to a scratch vector (ghost forces are not used with newton off).
      double scratch[2][3];
      double* fa = own_a ? f[a] : scratch[0];
      double* ta = own_a ? torque[a] : scratch[1];
      double* fb = own_b ? f[b] : scratch[0];
      double* tb = own_b ? torque[b] : scratch[1];
      for (int k = 0; k < 3; ++k) {
        fa[k] += force[k];
        ta[k] -= ra * nxft[k];
      }
      for (int k = 0; k < 3; ++k) {
        fb[k] -= force[k];
        tb[k] -= rb * nxft[k];
      }
      if (evflag)
        ev_tally_xyz(a, b, nlocal, 0, pf.energy, 0.0, force[0], force[1], force[2], del[0], del[1],
                     del[2]);
    }
  }
  if (sweep) store_->remove_unseen(stamp, stamped);
  // The indices found are valid if no record moved since the first was taken.
  slots_layout_ = bonds.layout() == layout ? layout : 0;
  if (bonding) store_->bonds_made();
}
