#include "fix_stress_boundary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "style_args.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace FixConst;
namespace stress = bplbm::stress;

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr int kMinBoundaryGrains = 3;
}  // namespace

FixStressBoundary::FixStressBoundary(LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg) {
  if (domain->dimension != 2)
    error->all(FLERR, "Fix stress/boundary works in 2D only (dimension 2); this run is 3D");
  if (!atom->radius_flag) error->all(FLERR, "Fix stress/boundary requires atom_style granular");
  if (atom->map_style == 0)
    error->all(FLERR,
               "Fix stress/boundary requires 'atom_modify map array' (boundary grains by ID)");

  bplbm::StyleArgs args(lmp, "fix stress/boundary", narg, arg, 3);
  bool stress_given = false;
  while (!args.done()) {
    const char* key = args.word("keyword");
    if (!std::strcmp(key, "stress")) {
      const double sxx = args.number("stress SXX"), syy = args.number("stress SYY");
      sigma_ = {sxx, syy, args.number("stress SXY")};
      stress_given = true;
    } else if (!std::strcmp(key, "principal")) {
      const double s1 = args.number("principal S1"), s2 = args.number("principal S2");
      sigma_ = stress::from_principal(s1, s2, args.number("principal ANGLE") * kPi / 180.0);
      stress_given = true;
    } else if (!std::strcmp(key, "centre") || !std::strcmp(key, "center")) {
      centre_[0] = args.number("centre X");
      centre_[1] = args.number("centre Y");
      centre_given_ = true;
    } else if (!std::strcmp(key, "sectors")) {
      sectors_ = args.integer_at_least("sectors N", kMinBoundaryGrains);
    } else if (!std::strcmp(key, "every")) {
      every_ = args.integer_at_least("every N", 1);
    } else if (!std::strcmp(key, "ramp")) {
      ramp_ = args.at_least("ramp T", 0.0);
    } else if (!std::strcmp(key, "thickness")) {
      thickness_ = args.greater("thickness t", 0.0);
    } else if (!std::strcmp(key, "target")) {
      target_fraction_ = args.greater("target PHI", 0.0);
      if (target_fraction_ > stress::kDensestDiscPacking)
        args.fail(
            "target PHI = %g cannot be reached: no packing of discs is denser than the hexagonal "
            "one, %.4f; give an area fraction in (0, %.4f] (dense random packings: 0.80-0.86)",
            target_fraction_, stress::kDensestDiscPacking, stress::kDensestDiscPacking);
      target_steps_ = args.integer_at_least("target N", 1);
    } else {
      args.fail(
          "unknown keyword '%s' (allowed: stress, principal, centre, sectors, every, ramp, "
          "thickness, target)",
          key);
    }
  }
  if (!stress_given) args.fail("give the stress (stress SXX SYY SXY or principal S1 S2 ANGLE)");

  vector_flag = 1;
  size_vector = 7;
  global_freq = 1;
  extvector = 0;
  start_step_ = update->ntimestep;
}

int FixStressBoundary::setmask() {
  return POST_FORCE;
}

void FixStressBoundary::init() {
  const bigint count = group->count(igroup);
  if (count < kMinBoundaryGrains) {
    char msg[256];
    std::snprintf(msg, sizeof msg,
                  "Fix stress/boundary: group %s has %ld grains; the boundary needs at least %d",
                  group->names[igroup], long(count), kMinBoundaryGrains);
    error->all(FLERR, msg);
  }
  // About 2 sqrt(N) sectors: a boundary grain every 1.5-2 grain widths along the perimeter of a
  // dense disc of N grains (about 3.5 sqrt(N) grains on it), so each sector's outermost grain is
  // on the boundary.
  if (sectors_ == 0) sectors_ = std::max(8, int(std::lround(2.0 * std::sqrt(double(count)))));
}

void FixStressBoundary::setup(int vflag) {
  find_boundary_grains();
  post_force(vflag);
}

// The outermost grain of each sector (largest |x - c| + r; ties to the lower ID) on all ranks.
void FixStressBoundary::find_boundary_grains() {
  double** x = atom->x;
  double* radius = atom->radius;
  int* mask = atom->mask;
  const int nlocal = atom->nlocal;
  if (!centre_given_) {
    double local[3] = {0.0, 0.0, 0.0}, sum[3];
    for (int i = 0; i < nlocal; ++i)
      if (mask[i] & groupbit) {
        local[0] += x[i][0];
        local[1] += x[i][1];
        local[2] += 1.0;
      }
    MPI_Allreduce(local, sum, 3, MPI_DOUBLE, MPI_SUM, world);
    if (sum[2] > 0) {
      centre_[0] = sum[0] / sum[2];
      centre_[1] = sum[1] / sum[2];
    }
  }
  struct Candidate {
    double extent;
    int tag;
  };
  std::vector<Candidate> local(sectors_, Candidate{-1.0, 0}), best(sectors_);
  for (int i = 0; i < nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    const double dx = x[i][0] - centre_[0], dy = x[i][1] - centre_[1];
    const double extent = std::sqrt(dx * dx + dy * dy) + radius[i];
    Candidate& c = local[stress::sector_of(dx, dy, sectors_)];
    if (extent > c.extent) c = {extent, atom->tag[i]};
  }
  MPI_Allreduce(local.data(), best.data(), sectors_, MPI_DOUBLE_INT, MPI_MAXLOC, world);
  boundary_tags_.clear();
  for (const Candidate& c : best)
    if (c.extent >= 0.0) boundary_tags_.push_back(c.tag);
  if (int(boundary_tags_.size()) < kMinBoundaryGrains) {
    char msg[256];
    std::snprintf(msg, sizeof msg,
                  "Fix stress/boundary: group %s has %d boundary grains (non-empty sectors of %d "
                  "about (%g, %g)); needs at least %d: check the group and the centre",
                  group->names[igroup], int(boundary_tags_.size()), sectors_, centre_[0],
                  centre_[1], kMinBoundaryGrains);
    error->all(FLERR, msg);
  }
}

// Positions and radii of the boundary grains on every rank (each is owned by one rank).
void FixStressBoundary::gather_boundary_positions() {
  const int n = int(boundary_tags_.size());
  std::vector<double> local(3 * n, 0.0), sum(3 * n);
  for (int k = 0; k < n; ++k) {
    const int i = atom->map(boundary_tags_[k]);
    if (i >= 0 && i < atom->nlocal) {
      local[3 * k] = atom->x[i][0];
      local[3 * k + 1] = atom->x[i][1];
      local[3 * k + 2] = atom->radius[i];
    }
  }
  MPI_Allreduce(local.data(), sum.data(), 3 * n, MPI_DOUBLE, MPI_SUM, world);
  bx_.resize(n);
  by_.resize(n);
  br_.resize(n);
  for (int k = 0; k < n; ++k) {
    bx_[k] = sum[3 * k];
    by_[k] = sum[3 * k + 1];
    br_[k] = sum[3 * k + 2];
  }
}

void FixStressBoundary::post_force(int) {
  if ((update->ntimestep - start_step_) % every_ == 0) find_boundary_grains();
  gather_boundary_positions();
  area_ = stress::polygon_area(bx_, by_);
  factor_ = stress::ramp_factor(double(update->ntimestep - start_step_) * update->dt, ramp_);
  const stress::Stress2 now{factor_ * sigma_.xx, factor_ * sigma_.yy, factor_ * sigma_.xy};
  stress::boundary_forces(now, bx_, by_, thickness_, fx_, fy_);
  double** f = atom->f;
  for (std::size_t k = 0; k < boundary_tags_.size(); ++k) {
    const int i = atom->map(boundary_tags_[k]);
    if (i < 0 || i >= atom->nlocal) continue;
    f[i][0] += fx_[k];
    f[i][1] += fy_[k];
  }
  area_fraction_ = measure_area_fraction();
  if (target_steps_ > 0 && update->ntimestep - start_step_ == target_steps_) check_target();
}

// Area fraction of the group's grains inside the boundary polygon: the discs of the other grains
// whole, the boundary grains' by stress::boundary_disc_area_inside.
double FixStressBoundary::measure_area_fraction() const {
  double local = 0.0, others;
  const double* radius = atom->radius;
  const int* mask = atom->mask;
  for (int i = 0; i < atom->nlocal; ++i)
    if (mask[i] & groupbit) local += kPi * radius[i] * radius[i];
  for (const int tag : boundary_tags_) {
    const int i = atom->map(tag);
    if (i >= 0 && i < atom->nlocal) local -= kPi * radius[i] * radius[i];
  }
  MPI_Allreduce(&local, &others, 1, MPI_DOUBLE, MPI_SUM, world);
  return area_ > 0.0 ? (others + stress::boundary_disc_area_inside(bx_, by_, br_)) / area_ : 0.0;
}

// The compaction target (keyword target PHI N), checked N steps after the fix's start.
void FixStressBoundary::check_target() const {
  if (area_fraction_ >= target_fraction_) return;
  char msg[512];
  std::snprintf(msg, sizeof msg,
                "Fix stress/boundary: compaction target not reached: area fraction %.4f after %ld "
                "steps, target PHI = %g (target %g %ld); raise the stress, lower the friction, "
                "give more steps N or a lower PHI",
                area_fraction_, long(target_steps_), target_fraction_, target_fraction_,
                long(target_steps_));
  error->all(FLERR, msg);
}

double FixStressBoundary::compute_vector(int n) {
  switch (n) {
    case 0:
      return double(boundary_tags_.size());
    case 1:
      return area_;
    case 2:
      return factor_ * sigma_.xx;
    case 3:
      return factor_ * sigma_.yy;
    case 4:
      return factor_ * sigma_.xy;
    case 5:
      return std::sqrt(std::max(area_, 0.0) / kPi);
    default:
      return area_fraction_;
  }
}
