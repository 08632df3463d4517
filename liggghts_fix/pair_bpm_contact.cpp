#include "pair_bpm_contact.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

#include "atom.h"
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
  coeff_.assign(n + 1, std::vector<bpm::BondCoeff>(n + 1));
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
  bpm::BondCoeff c;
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
  history_index_.layout = 0;  // the store may be a new one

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
// omega_max^2 = 4 k / m; O'Sullivan and Bray 2004). Hertz contacts use their tangent stiffness
// 3/2 K_n sqrt(delta) at an overlap of 5% of the smallest radius. A packing has faster modes
// than the chain: the bonded 2D sample of bench/stability conserved energy up to 0.89 dt_c and
// blew up from 0.9 dt_c (BENCHMARKS.md, "Stability envelope"), so above kSafeFraction dt_c the
// run is warned; above dt_c it stops.
void PairBpmContact::check_timestep() {
  constexpr double kSafeFraction = 0.8;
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
  if (update->dt > kSafeFraction * dt_crit && comm->me == 0) {
    char msg[320];
    snprintf(msg, sizeof msg,
             "Pair bpm/contact: time step %g is %.3g of the critical time step %g, above %g: a "
             "bonded packing's fastest modes can be unstable there (one blew up from 0.9); "
             "reduce timestep to at most %g",
             update->dt, update->dt / dt_crit, dt_crit, kSafeFraction, kSafeFraction * dt_crit);
    error->warning(FLERR, msg);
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

bpm::AtomArrays PairBpmContact::atom_arrays() const {
  bpm::AtomArrays atoms;
  atoms.x = atom->x;
  atoms.v = atom->v;
  atoms.omega = atom->omega;
  atoms.f = atom->f;
  atoms.torque = atom->torque;
  atoms.radius = atom->radius;
  atoms.tag = atom->tag;
  atoms.type = atom->type;
  atoms.mask = atom->mask;
  atoms.nlocal = atom->nlocal;
  return atoms;
}

bpm::PassSettings PairBpmContact::pass_settings() {
  bpm::PassSettings s;
  // The set-up evaluation of a run sees the positions of the last step again (or the initial
  // ones): no tangential displacement has happened since the previous evaluation.
  s.dt = update->setupflag ? 0.0 : update->dt;
  s.sweep = update->setupflag || neighbor->ago == 0;
  s.stamp = store_->next_stamp();
  s.bonding = store_->bonding_due();
  s.bond_group = store_->groupbit;
  s.tolerance = store_->bond_tolerance();
  return s;
}

std::size_t PairBpmContact::list_entries() const {
  std::size_t entries = 0;
  for (int ii = 0; ii < list->inum; ++ii) entries += list->numneigh[list->ilist[ii]];
  return entries;
}

// The neighbor loop around bpm::ContactPass (bpm_contact.h: the pair's history, the force law
// and the history's bookkeeping). A break is logged by the rank that owns the lower-ID atom a.
void PairBpmContact::compute(int eflag, int vflag) {
  if (eflag || vflag)
    ev_setup(eflag, vflag);
  else
    evflag = vflag_fdotr = 0;

  const bpm::AtomArrays atoms = atom_arrays();
  const bpm::PassSettings settings = pass_settings();
  bpm::ContactPass pass(atoms, contact_, coeff_, store_->bonds(), history_index_, settings);
  if (!pass.indexed()) pass.index_entries(list_entries());
  const int inum = list->inum;
  const int* ilist = list->ilist;
  const int* numneigh = list->numneigh;
  int** firstneigh = list->firstneigh;
  const int* tag = atoms.tag;
  const int nlocal = atoms.nlocal;
  bpm::PairContact c;
  std::size_t slot = 0;  // list entry
  for (int ii = 0; ii < inum; ++ii) {
    const int i = ilist[ii];
    const int* jlist = firstneigh[i];
    for (int jj = 0; jj < numneigh[i]; ++jj, ++slot) {
      const bpm::PairOutcome outcome = pass.evaluate(i, jlist[jj] & NEIGHMASK, slot, c);
      if (outcome == bpm::PairOutcome::apart) continue;
      if (outcome == bpm::PairOutcome::coincident) coincident_atoms(tag[c.a], tag[c.b], c.r);
      if (c.law.broke != bpm::PairState::contact && c.a < nlocal) {
        const bpm::BreakSite site = c.break_site();
        store_->record_break(tag[c.a], tag[c.b], c.law.broke, site.point, site.normal, site.width);
      }
      bpm::apply_pair_force(atoms, c);
      if (evflag)
        ev_tally_xyz(c.a, c.b, nlocal, 0, c.law.energy, 0.0, c.force[0], c.force[1], c.force[2],
                     c.del[0], c.del[1], c.del[2]);
    }
  }
  if (settings.sweep) store_->remove_unseen(settings.stamp, pass.stamped());
  pass.finish();
  if (settings.bonding) store_->bonds_made();
}
