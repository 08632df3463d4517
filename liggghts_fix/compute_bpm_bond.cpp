#include "compute_bpm_bond.h"

#include "atom.h"
#include "error.h"
#include "fix_bpm_bond.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

using namespace LAMMPS_NS;

ComputeBpmBond::ComputeBpmBond(LAMMPS* lmp, int& iarg, int narg, char** arg)
    : Compute(lmp, iarg, narg, arg) {
  if (iarg != narg) error->all(FLERR, "Illegal compute bpm/bond command: takes no arguments");
  vector_flag = 1;
  size_vector = 4;
  extvector = 0;
  vector = counts_;
  peratom_flag = 1;
  size_peratom_cols = 0;
}

ComputeBpmBond::~ComputeBpmBond() {
  memory->destroy(bonds_);
}

void ComputeBpmBond::init() {
  if (modify->n_fixes_style_strict("bpm/bond") != 1)
    error->all(FLERR, "Compute bpm/bond needs exactly one fix bpm/bond");
  store_ = static_cast<FixBpmBond*>(modify->find_fix_style_strict("bpm/bond", 0));
}

void ComputeBpmBond::compute_vector() {
  invoked_vector = update->ntimestep;
  store_->global_counts(counts_);
}

void ComputeBpmBond::compute_peratom() {
  invoked_peratom = update->ntimestep;
  if (atom->nmax > nmax_) {
    memory->destroy(bonds_);
    nmax_ = atom->nmax;
    memory->create(bonds_, nmax_, "bpm/bond:bonds");
    vector_atom = bonds_;
  }
  const int* mask = atom->mask;
  for (int i = 0; i < atom->nlocal; ++i)
    bonds_[i] = (mask[i] & groupbit) ? store_->intact_bonds(i) : 0.0;
}

double ComputeBpmBond::memory_usage() {
  return nmax_ * sizeof(double);
}
