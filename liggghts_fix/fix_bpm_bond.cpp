#include "fix_bpm_bond.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "modify.h"
#include "style_args.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace FixConst;
using bplbm::bpm::PairState;

FixBpmBond::FixBpmBond(LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg) {
  if (!atom->radius_flag || !atom->omega_flag)
    error->all(FLERR, "Fix bpm/bond requires atom_style granular (radius and omega)");
  if (atom->map_style == 0)
    error->all(FLERR, "Fix bpm/bond requires 'atom_modify map array' (bond partners by ID)");

  bplbm::StyleArgs args(lmp, "fix bpm/bond", narg, arg, 3);
  while (!args.done()) {
    const char* key = args.word("keyword");
    if (!strcmp(key, "create")) {
      args.accept("at");  // "create at setup" reads as English
      creation_ = args.choice<Creation>(
          "create",
          {{"setup", Creation::setup}, {"step", Creation::step}, {"none", Creation::none}});
      if (creation_ == Creation::step) creation_step_ = args.integer_at_least("create step N", 0);
    } else if (!strcmp(key, "tolerance")) {
      tolerance_ = args.at_least("tolerance (a fraction of the mean radius)", 0);
    } else if (!strcmp(key, "vtk")) {
      vtk_every_ = args.integer_at_least("vtk N", 1);
      crack_series_ = std::make_unique<bplbm::bpm::PvdSeries>(args.word("vtk file"));
      for (;;) {  // optional: intact FILE2, grains FILE3
        if (args.accept("intact"))
          bond_series_ = std::make_unique<bplbm::bpm::PvdSeries>(args.word("vtk intact file"));
        else if (args.accept("grains"))
          grain_series_ = std::make_unique<bplbm::bpm::PvdSeries>(args.word("vtk grains file"));
        else
          break;
      }
    } else {
      args.fail("unknown keyword '%s' (allowed: create, tolerance, vtk)", key);
    }
  }

  restart_global = 1;
  restart_peratom = 1;
  create_attribute = 1;
  // Modify::setup() calls set_arrays() on every atom after the setup force evaluation of a new
  // fix's first run when just_created is set: that would wipe the bonds made in that evaluation.
  just_created = 0;
  if (vtk_every_ > 0) nevery = vtk_every_;

  grow_arrays(atom->nmax);
  atom->add_callback(0);
  atom->add_callback(1);
}

FixBpmBond::~FixBpmBond() {
  atom->delete_callback(id, 0);
  atom->delete_callback(id, 1);
}

int FixBpmBond::setmask() {
  // POST_FORCE for the local damping, a no-op while the pair style's alpha is 0.
  int mask = PRE_EXCHANGE | POST_FORCE | POST_RUN;
  if (vtk_every_ > 0) mask |= END_OF_STEP;
  return mask;
}

void FixBpmBond::init() {
  if (!force->pair || !force->pair_match("bpm/contact", 0))
    error->all(FLERR, "Fix bpm/bond needs pair_style bpm/contact (alone or in hybrid/overlay)");
  // Fixes run post_force in the order they were defined: those defined later add forces that
  // the local damping does not see. (Fix enforce2d and fix freeze only zero components whose
  // velocity is zero, where the damping is zero too: their order does not matter.)
  if (local_damping_ == 0.0 || comm->me != 0) return;
  int self = 0;
  while (modify->fix[self] != this) ++self;
  for (int k = self + 1; k < modify->nfix; ++k) {
    const char* style = modify->fix[k]->style;
    if ((modify->fmask[k] & POST_FORCE) && strcmp(style, "enforce2d") != 0 &&
        strcmp(style, "freeze") != 0) {
      char msg[320];
      snprintf(msg, sizeof msg,
               "Fix bpm/bond: local damping does not act on the force of fix %s (%s), defined "
               "after fix bpm/bond; define fix bpm/bond after it to damp it",
               modify->fix[k]->id, style);
      error->warning(FLERR, msg);
    }
  }
}

void FixBpmBond::setup(int vflag) {
  post_force(vflag);
}

// Local damping of the resultant force and torque on each atom of the group, as summed so far:
// the pair forces and those of the fixes defined before this one.
void FixBpmBond::post_force(int /*vflag*/) {
  if (local_damping_ == 0.0) return;
  double** f = atom->f;
  double** v = atom->v;
  double** torque = atom->torque;
  double** omega = atom->omega;
  const int* mask = atom->mask;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    for (int k = 0; k < 3; ++k) {
      f[i][k] += bplbm::bpm::local_damping(local_damping_, f[i][k], v[i][k]);
      torque[i][k] += bplbm::bpm::local_damping(local_damping_, torque[i][k], omega[i][k]);
    }
  }
}

bool FixBpmBond::bonding_due() const {
  if (bonds_made_) return false;
  switch (creation_) {
    case Creation::setup:
      return update->setupflag != 0;
    case Creation::step:
      return update->ntimestep == creation_step_;
    case Creation::none:
      break;
  }
  return false;
}

void FixBpmBond::record_break(int tag_a, int tag_b, PairState mode, const double x[3],
                              const double normal[3], double width) {
  if (mode == PairState::broken_tension)
    broken_tension_ += 1.0;
  else
    broken_shear_ += 1.0;
  broken_new_.push_back({std::min(tag_a, tag_b),
                         std::max(tag_a, tag_b),
                         static_cast<int>(mode),
                         static_cast<long>(update->ntimestep),
                         update->get_cur_time(),
                         {x[0], x[1], x[2]},
                         {normal[0], normal[1], normal[2]},
                         width});
}

void FixBpmBond::remove_unseen(long stamp, long stamped) {
  bonds_.remove_unseen(atom->nlocal, stamp, stamped, [&](int i, int id) {
    if (local_index(id) >= 0) {
      char msg[320];
      snprintf(msg, sizeof msg,
               "Fix bpm/bond: the bond between atoms %d and %d left the neighbor list: "
               "increase the neighbor skin above the largest bond stretch, and keep atom "
               "IDs (delete_atoms ... compress no)",
               atom->tag[i], id);
      error->one(FLERR, msg);
    }
    dropped_ += 1.0;  // the partner was deleted: only this atom's copy of the bond is left
  });
}

int FixBpmBond::intact_bonds(int i) {
  int n = 0;
  for (int k = 0; k < bonds_.count(i); ++k)
    if (current(i, k).history.state == PairState::bonded) ++n;
  return n;
}

// The map may keep a stale entry for a deleted atom: check the tag it points to.
int FixBpmBond::local_index(int id) const {
  const int m = atom->map(id);
  return m >= 0 && m < atom->nlocal + atom->nghost && atom->tag[m] == id ? m : -1;
}

const bplbm::bpm::BondStore::Record& FixBpmBond::current(int i, int k) {
  return bonds_.current(i, k, atom->tag[i], [this](int id) { return local_index(id); });
}

void FixBpmBond::sync_copies() {
  bonds_.sync_copies(atom->nlocal, atom->tag, [this](int id) { return local_index(id); });
}

void FixBpmBond::global_counts(double counts[4]) {
  double local[4] = {0.0, broken_tension_, broken_shear_, dropped_};
  const int* tag = atom->tag;
  for (int i = 0; i < atom->nlocal; ++i)
    for (int k = 0; k < bonds_.count(i); ++k)
      if (tag[i] < bonds_.partner(i, k) && current(i, k).history.state == PairState::bonded)
        local[0] += 1.0;
  MPI_Allreduce(local, counts, 4, MPI_DOUBLE, MPI_SUM, world);
}

// ---------------------------------------------------------------- per-atom storage callbacks

void FixBpmBond::grow_arrays(int nmax) {
  bonds_.grow(nmax);
}

void FixBpmBond::copy_arrays(int i, int j, int /*delflag*/) {
  bonds_.copy(i, j);
}

void FixBpmBond::set_arrays(int i) {
  bonds_.clear(i);
}

int FixBpmBond::pack_exchange(int i, double* buf) {
  return bonds_.pack(i, buf);
}

int FixBpmBond::unpack_exchange(int nlocal, double* buf) {
  return bonds_.unpack(nlocal, buf);
}

// Exchange buffers are sized per atom from comm->maxexchange_fix: keep it above the longest
// record list, which grows with the data (no fixed number of bonds per atom).
void FixBpmBond::update_exchange_size() {
  comm->maxexchange_fix = std::max(comm->maxexchange_fix, bonds_.longest_packed_size(atom->nlocal));
}

// Atoms migrate after pre_exchange: their records go with them up to date.
void FixBpmBond::setup_pre_exchange() {
  sync_copies();
  update_exchange_size();
}

void FixBpmBond::pre_exchange() {
  sync_copies();
  update_exchange_size();
}

// Restart files may be written mid-run, between syncs: the up-to-date records are written.
// buf[0] is the number of values this fix stores for the atom, itself included.
int FixBpmBond::pack_restart(int i, double* buf) {
  const int m = 1 + bonds_.pack(
                        i, buf + 1, [&](int k) -> const auto& { return current(i, k); });
  buf[0] = m;
  return m;
}

void FixBpmBond::unpack_restart(int nlocal, int nth) {
  double** extra = atom->extra;
  int m = 0;
  for (int k = 0; k < nth; ++k) m += static_cast<int>(extra[nlocal][m]);
  bonds_.unpack(nlocal, &extra[nlocal][m + 1]);
}

int FixBpmBond::size_restart(int i) {
  return 1 + bonds_.packed_size(i);
}

int FixBpmBond::maxsize_restart() {
  int longest = 0;
  for (int i = 0; i < atom->nlocal; ++i) longest = std::max(longest, size_restart(i));
  int global = 0;
  MPI_Allreduce(&longest, &global, 1, MPI_INT, MPI_MAX, world);
  return global;
}

double FixBpmBond::memory_usage() {
  return static_cast<double>(bonds_.memory_usage());
}

// ---------------------------------------------------------------- global state, restart

using bplbm::bpm::Break;
using bplbm::bpm::kValuesPerBreak;

// Concatenates every rank's values on rank 0 (in rank order); other ranks get nothing.
std::vector<double> FixBpmBond::gather_to_root(const std::vector<double>& mine) {
  int count = static_cast<int>(mine.size());
  std::vector<int> counts(comm->nprocs), offsets(comm->nprocs, 0);
  MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, world);
  int total = 0;
  if (comm->me == 0)
    for (int p = 0; p < comm->nprocs; ++p) {
      offsets[p] = total;
      total += counts[p];
    }
  std::vector<double> all(total);
  MPI_Gatherv(mine.data(), count, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE,
              0, world);
  return all;
}

void FixBpmBond::gather_broken() {
  std::vector<double> mine;
  mine.reserve(broken_new_.size() * kValuesPerBreak);
  for (const Break& b : broken_new_) bplbm::bpm::pack_break(b, mine);
  broken_new_.clear();
  const std::vector<double> all = gather_to_root(mine);
  if (comm->me != 0) return;
  for (std::size_t k = 0; k < all.size(); k += kValuesPerBreak)
    broken_all_.push_back(bplbm::bpm::unpack_break(&all[k]));
  bplbm::bpm::sort_breaks(broken_all_);
}

const std::vector<Break>& FixBpmBond::gathered_breaks() {
  gather_broken();
  return broken_all_;
}

// Global restart data: -kValuesPerBreak (marks this layout), whether bonds were made, the
// tension/shear/drop totals, the number of breaks and the break log. Files written before the
// log kept normals and widths start with bonds_made (0 or 1) and have 8 values per break.
void FixBpmBond::write_restart(FILE* fp) {
  double counts[4];
  global_counts(counts);
  gather_broken();
  if (comm->me != 0) return;
  std::vector<double> list = {
      -double(kValuesPerBreak),  double(bonds_made_), counts[1], counts[2], counts[3],
      double(broken_all_.size())};
  for (const Break& b : broken_all_) bplbm::bpm::pack_break(b, list);
  const int bytes = static_cast<int>(list.size() * sizeof(double));  // Modify reads bytes
  fwrite(&bytes, sizeof(int), 1, fp);
  fwrite(list.data(), sizeof(double), list.size(), fp);
}

void FixBpmBond::restart(char* buf) {
  const double* all = reinterpret_cast<double*>(buf);
  const bool old_layout = all[0] >= 0.0;
  const double* list = old_layout ? all : all + 1;
  bonds_made_ = static_cast<int>(list[0]);
  // The totals go to rank 0; global_counts() sums over ranks.
  broken_tension_ = comm->me == 0 ? list[1] : 0.0;
  broken_shear_ = comm->me == 0 ? list[2] : 0.0;
  dropped_ = comm->me == 0 ? list[3] : 0.0;
  broken_all_.clear();
  if (comm->me != 0) return;
  const int n = static_cast<int>(list[4]);
  const double* log = list + 5;
  for (int k = 0; k < n; ++k) {
    if (!old_layout) {
      broken_all_.push_back(bplbm::bpm::unpack_break(log + k * kValuesPerBreak));
      continue;
    }
    const double* v = log + 8 * k;  // IDs, mode, step, time, contact point
    broken_all_.push_back(
        {int(v[0]), int(v[1]), int(v[2]), long(v[3]), v[4], {v[5], v[6], v[7]}, {0, 0, 0}, 0.0});
  }
  if (old_layout && n > 0) {
    char msg[200];
    snprintf(msg, sizeof msg,
             "Fix bpm/bond: the restart file's %d broken bonds have no contact normal and width "
             "(written by an older bplbm): they count with width 0 in compute bpm/cracks",
             n);
    error->warning(FLERR, msg);
  }
}

// ---------------------------------------------------------------- VTK output

void FixBpmBond::end_of_step() {
  write_cracks();
  if (bond_series_) write_intact_bonds();
  if (grain_series_) write_grains();
}

void FixBpmBond::post_run() {
  sync_copies();  // between runs every record is up to date (delete_atoms, write_restart)
  if (vtk_every_ > 0) end_of_step();
  double counts[4];
  global_counts(counts);
  if (comm->me == 0 && counts[3] > 0.0) {
    char msg[160];
    snprintf(msg, sizeof msg,
             "Fix bpm/bond: %.0f bond(s) dropped so far because a partner atom was deleted",
             counts[3]);
    error->warning(FLERR, msg);
  }
}

// Rank 0 writes the step's file of a series and its .pvd.
void FixBpmBond::write_step(bplbm::bpm::PvdSeries& series, const std::string& bytes) {
  try {
    series.write(static_cast<long>(update->ntimestep), update->get_cur_time(), bytes);
  } catch (const std::exception& e) {
    const std::string msg = std::string("Fix bpm/bond: vtk output ") + series.base() + ": " +
                            e.what() + " (does the directory exist?)";
    error->one(FLERR, msg.c_str());
  }
}

// Every break so far as a segment across the broken contact (bpm_vtk.h).
void FixBpmBond::write_cracks() {
  gather_broken();
  if (comm->me != 0) return;
  write_step(*crack_series_, bplbm::bpm::crack_polydata(broken_all_, domain->dimension));
}

// Intact bonds as lines between the two atom centres (nearest images), sorted by atom IDs. Each
// bond is written by the owner of its lower ID.
void FixBpmBond::write_intact_bonds() {
  constexpr int kValues = 8;  // id_a, id_b, x_a, x_b
  std::vector<double> mine;
  double** x = atom->x;
  const int* tag = atom->tag;
  for (int i = 0; i < atom->nlocal; ++i)
    for (int k = 0; k < bonds_.count(i); ++k) {
      const int id = bonds_.partner(i, k);
      if (tag[i] > id || current(i, k).history.state != PairState::bonded) continue;
      int j = atom->map(id);
      if (j < 0) continue;
      j = domain->closest_image(i, j);
      const double values[kValues] = {double(tag[i]), double(id), x[i][0], x[i][1],
                                      x[i][2],        x[j][0],    x[j][1], x[j][2]};
      mine.insert(mine.end(), values, values + kValues);
    }
  const std::vector<double> all = gather_to_root(mine);
  if (comm->me != 0) return;
  std::vector<bplbm::bpm::BondLine> lines(all.size() / kValues);
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const double* v = &all[kValues * k];
    lines[k] = {int(v[0]), int(v[1]), {v[2], v[3], v[4]}, {v[5], v[6], v[7]}};
  }
  std::sort(lines.begin(), lines.end(), [](const auto& a, const auto& b) {
    return a.tag_a != b.tag_a ? a.tag_a < b.tag_a : a.tag_b < b.tag_b;
  });
  write_step(*bond_series_, bplbm::bpm::bond_polydata(lines));
}

// The atoms of the fix group at their centres, sorted by atom ID, with their intact bonds.
void FixBpmBond::write_grains() {
  constexpr int kValues = 10;  // id, type, x, v, radius, intact bonds
  std::vector<double> mine;
  double** x = atom->x;
  double** v = atom->v;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(atom->mask[i] & groupbit)) continue;
    const double values[kValues] = {double(atom->tag[i]),
                                    double(atom->type[i]),
                                    x[i][0],
                                    x[i][1],
                                    x[i][2],
                                    v[i][0],
                                    v[i][1],
                                    v[i][2],
                                    atom->radius[i],
                                    double(intact_bonds(i))};
    mine.insert(mine.end(), values, values + kValues);
  }
  const std::vector<double> all = gather_to_root(mine);
  if (comm->me != 0) return;
  std::vector<bplbm::bpm::Grain> grains(all.size() / kValues);
  for (std::size_t k = 0; k < grains.size(); ++k) {
    const double* g = &all[kValues * k];
    grains[k] = {int(g[0]), int(g[1]), {g[2], g[3], g[4]}, {g[5], g[6], g[7]}, g[8], int(g[9])};
  }
  std::sort(grains.begin(), grains.end(), [](const auto& a, const auto& b) { return a.id < b.id; });
  write_step(*grain_series_, bplbm::bpm::grain_polydata(grains));
}
