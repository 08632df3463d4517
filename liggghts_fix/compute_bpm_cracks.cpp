#include "compute_bpm_cracks.h"

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "fix_bpm_bond.h"
#include "force.h"
#include "input.h"
#include "modify.h"
#include "style_args.h"
#include "update.h"
#include "variable.h"

using namespace LAMMPS_NS;

// compute ID group bpm/cracks [centre X Y [Z]] [pressure v_NAME | f_ID[N] | c_ID[N]]
ComputeBpmCracks::ComputeBpmCracks(LAMMPS* lmp, int& iarg, int narg, char** arg)
    : Compute(lmp, iarg, narg, arg) {
  const int dims = domain->dimension;
  bplbm::StyleArgs args(lmp, "compute bpm/cracks", narg, arg, iarg);
  while (!args.done()) {
    const char* key = args.word("keyword");
    if (!strcmp(key, "centre") || !strcmp(key, "center")) {
      static const char* const names[3] = {"centre X", "centre Y", "centre Z"};
      for (int d = 0; d < dims; ++d) centre_[d] = args.number(names[d]);
    } else if (!strcmp(key, "pressure")) {
      const std::string ref = args.word("pressure");
      const std::size_t open = ref.find('['), close = ref.find(']');
      if (ref.compare(0, 2, "v_") == 0 && ref.size() > 2 && open == std::string::npos) {
        source_ = Source::variable;
        source_id_ = ref.substr(2);
      } else if ((ref.compare(0, 2, "f_") == 0 || ref.compare(0, 2, "c_") == 0) &&
                 open != std::string::npos && open > 2 && close == ref.size() - 1) {
        source_ = ref[0] == 'f' ? Source::fix : Source::compute;
        source_id_ = ref.substr(2, open - 2);
        const std::string index = ref.substr(open + 1, close - open - 1);
        if (!bplbm::read_int(index.c_str(), source_index_).empty() || source_index_ < 1)
          args.fail("pressure %s: the vector index must be a whole number >= 1", ref.c_str());
      } else {
        args.fail("pressure %s must be v_NAME (equal-style variable), f_ID[N] or c_ID[N]",
                  ref.c_str());
      }
    } else {
      args.fail("unknown keyword '%s' (allowed: centre, pressure)", key);
    }
  }
  iarg = narg;
  vector_flag = 1;
  size_vector = entries;
  extvector = 0;
  vector = values_;
}

// What keeps entry source_index_ of the global vector of `what` from being the pressure ("" if
// nothing).
std::string ComputeBpmCracks::vector_entry_problem(const std::string& what, int vector_flag,
                                                   int size_vector) const {
  if (!vector_flag) return what + " has no global vector";
  if (source_index_ > size_vector)
    return what + "'s vector has only " + std::to_string(size_vector) + " entries";
  return "";
}

void ComputeBpmCracks::init() {
  if (modify->n_fixes_style_strict("bpm/bond") != 1)
    error->all(FLERR, "Compute bpm/cracks needs exactly one fix bpm/bond (its break log)");
  store_ = static_cast<FixBpmBond*>(modify->find_fix_style_strict("bpm/bond", 0));

  std::vector<char> id(source_id_.begin(), source_id_.end());
  id.push_back('\0');
  std::string problem;
  switch (source_) {
    case Source::none:
      return;
    case Source::variable:
      source_slot_ = input->variable->find(id.data());
      if (source_slot_ < 0)
        problem = "no variable named " + source_id_;
      else if (!input->variable->equalstyle(source_slot_))
        problem = "variable " + source_id_ + " is not equal-style";
      break;
    case Source::fix:
      source_slot_ = modify->find_fix(id.data());
      problem = source_slot_ < 0 ? "no fix with ID " + source_id_
                                 : vector_entry_problem("fix " + source_id_,
                                                        modify->fix[source_slot_]->vector_flag,
                                                        modify->fix[source_slot_]->size_vector);
      break;
    case Source::compute:
      source_slot_ = modify->find_compute(id.data());
      problem = source_slot_ < 0 ? "no compute with ID " + source_id_
                                 : vector_entry_problem("compute " + source_id_,
                                                        modify->compute[source_slot_]->vector_flag,
                                                        modify->compute[source_slot_]->size_vector);
      break;
  }
  if (!problem.empty()) {
    const std::string msg = "Compute bpm/cracks: pressure: " + problem;
    error->all(FLERR, msg.c_str());
  }
}

// The pressure now, from the variable, fix or compute named by the pressure keyword.
double ComputeBpmCracks::sample_pressure() {
  switch (source_) {
    case Source::variable:
      return input->variable->compute_equal(source_slot_);
    case Source::fix: {
      Fix* fix = modify->fix[source_slot_];
      if (fix->global_freq > 0 && update->ntimestep % fix->global_freq != 0) {
        char msg[200];
        snprintf(msg, sizeof msg,
                 "Compute bpm/cracks: fix %s provides its vector every %d steps: invoke the "
                 "compute on multiples of %d",
                 fix->id, fix->global_freq, fix->global_freq);
        error->all(FLERR, msg);
      }
      return fix->compute_vector(source_index_ - 1);
    }
    case Source::compute: {
      Compute* compute = modify->compute[source_slot_];
      if (compute->invoked_vector != update->ntimestep) {
        compute->compute_vector();
        compute->invoked_flag |= INVOKED_VECTOR;
      }
      return compute->vector[source_index_ - 1];
    }
    case Source::none:
      break;
  }
  return 0.0;
}

// Rank 0 holds the break log: it summarises, the other ranks receive the values.
void ComputeBpmCracks::compute_vector() {
  invoked_vector = update->ntimestep;
  const std::vector<bplbm::bpm::Break>& breaks = store_->gathered_breaks();
  if (comm->me == 0) {
    const bplbm::bpm::CrackSummary s =
        bplbm::bpm::summarise_cracks(breaks, centre_, domain->dimension);
    values_[broken] = static_cast<double>(s.tension + s.shear);
    values_[broken_tension] = static_cast<double>(s.tension);
    values_[broken_shear] = static_cast<double>(s.shear);
    values_[crack_length] = s.length;
    values_[extent_major] = s.extent[0];
    values_[extent_minor] = s.extent[1];
    values_[extent_third] = s.extent[2];
    values_[orientation] = s.angle;
    values_[anisotropy] = s.anisotropy;
    values_[normal_x] = s.normal[0];
    values_[normal_y] = s.normal[1];
    values_[normal_z] = s.normal[2];
    values_[planarity] = s.planarity;
  }
  MPI_Bcast(values_, peak_pressure, MPI_DOUBLE, 0, world);
  // Every rank evaluates the (global) pressure; a step is sampled once.
  if (source_ != Source::none && sampled_step_ != update->ntimestep) {
    sampled_step_ = update->ntimestep;
    breakdown_.sample(sample_pressure(), update->get_cur_time(), values_[broken]);
  }
  values_[peak_pressure] = breakdown_.peak;
  values_[peak_time] = breakdown_.time;
  values_[broken_at_peak] = breakdown_.broken;
}
