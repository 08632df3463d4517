#include "fix_stress_boundary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <utility>

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "style_args.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace FixConst;
namespace stress = bplbm::stress;
using stress::kPi;
using stress::Vec3;

FixStressBoundary::FixStressBoundary(LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg) {
  dimension_ = domain->dimension;
  const bool three = dimension_ == 3;
  if (!atom->radius_flag) error->all(FLERR, "Fix stress/boundary requires atom_style granular");
  if (atom->map_style == 0)
    error->all(FLERR,
               "Fix stress/boundary requires 'atom_modify map array' (boundary grains by ID)");

  bplbm::StyleArgs args(lmp, "fix stress/boundary", narg, arg, 3);
  bool stress_given = false;
  while (!args.done()) {
    const char* key = args.word("keyword");
    if (!std::strcmp(key, "stress")) {
      stress::Stress& s = sigma_;
      s.xx = args.number("stress SXX");
      s.yy = args.number("stress SYY");
      if (three) s.zz = args.number("stress SZZ");
      s.xy = args.number("stress SXY");
      if (three) {
        s.xz = args.number("stress SXZ");
        s.yz = args.number("stress SYZ");
      }
      stress_given = true;
    } else if (!std::strcmp(key, "principal") && !three) {
      const double s1 = args.number("principal S1"), s2 = args.number("principal S2");
      sigma_ = stress::from_principal(s1, s2, args.number("principal ANGLE") * kPi / 180.0);
      stress_given = true;
    } else if (!std::strcmp(key, "principal")) {
      double s[3], d[6];
      const char* names[9] = {"principal S1", "principal S2", "principal S3",
                              "principal X1", "principal Y1", "principal Z1",
                              "principal X2", "principal Y2", "principal Z2"};
      for (int k = 0; k < 3; ++k) s[k] = args.number(names[k]);
      for (int k = 0; k < 6; ++k) d[k] = args.number(names[3 + k]);
      const std::string problem = stress::from_principal(s[0], s[1], s[2], Vec3{d[0], d[1], d[2]},
                                                         Vec3{d[3], d[4], d[5]}, sigma_);
      if (!problem.empty())
        args.fail(
            "principal directions (%g, %g, %g) and (%g, %g, %g): %s; give the directions "
            "of S1 and S2 at right angles (S3 acts along their cross product)",
            d[0], d[1], d[2], d[3], d[4], d[5], problem.c_str());
      stress_given = true;
    } else if (!std::strcmp(key, "centre") || !std::strcmp(key, "center")) {
      centre_[0] = args.number("centre X");
      centre_[1] = args.number("centre Y");
      if (three) centre_[2] = args.number("centre Z");
      centre_given_ = true;
    } else if (!std::strcmp(key, "sectors")) {
      if (three) args.fail("sectors is the 2D keyword; in 3D give cube N (6 N^2 direction bins)");
      sectors_ = args.integer_at_least("sectors N", dimension_ + 1);
    } else if (!std::strcmp(key, "cube")) {
      if (!three) args.fail("cube is the 3D keyword; in 2D give sectors N");
      cube_ = args.integer_at_least("cube N", 1);
    } else if (!std::strcmp(key, "every")) {
      every_ = args.integer_at_least("every N", 1);
    } else if (!std::strcmp(key, "ramp")) {
      ramp_ = args.at_least("ramp T", 0.0);
    } else if (!std::strcmp(key, "thickness")) {
      if (three) args.fail("thickness is for 2D samples only (this run is 3D)");
      thickness_ = args.greater("thickness t", 0.0);
    } else if (!std::strcmp(key, "target")) {
      target_fraction_ = args.greater("target PHI", 0.0);
      const double densest = three ? stress::kDensestSpherePacking : stress::kDensestDiscPacking;
      if (target_fraction_ > densest)
        args.fail(
            "target PHI = %g cannot be reached: no packing of %s is denser than the %s one, "
            "%.4f; give %s fraction in (0, %.4f] (dense random packings: %s)",
            target_fraction_, three ? "spheres" : "discs", three ? "fcc" : "hexagonal", densest,
            three ? "a volume" : "an area", densest, three ? "0.60-0.66" : "0.80-0.86");
      target_steps_ = args.integer_at_least("target N", 1);
    } else {
      args.fail(
          "unknown keyword '%s' (allowed: stress, principal, centre, %s, every, ramp, %starget)",
          key, three ? "cube" : "sectors", three ? "" : "thickness, ");
    }
  }
  if (!stress_given)
    args.fail(three ? "give the stress (stress SXX SYY SZZ SXY SXZ SYZ or principal S1 S2 S3 X1 "
                      "Y1 Z1 X2 Y2 Z2)"
                    : "give the stress (stress SXX SYY SXY or principal S1 S2 ANGLE)");

  vector_flag = 1;
  size_vector = three ? 10 : 7;
  global_freq = 1;
  extvector = 0;
  start_step_ = update->ntimestep;
}

int FixStressBoundary::setmask() {
  return POST_FORCE;
}

void FixStressBoundary::init() {
  const bigint count = group->count(igroup);
  if (count < dimension_ + 1) {
    char msg[256];
    std::snprintf(msg, sizeof msg,
                  "Fix stress/boundary: group %s has %ld grains; the boundary needs at least %d",
                  group->names[igroup], long(count), dimension_ + 1);
    error->all(FLERR, msg);
  }
  if (dimension_ == 2) {
    // About 2 sqrt(N) sectors: a boundary grain every 1.5-2 grain widths along the perimeter of a
    // dense disc of N grains (about 3.5 sqrt(N) grains on it), so each sector's outermost grain is
    // on the boundary.
    if (sectors_ == 0) sectors_ = std::max(8, int(std::lround(2.0 * std::sqrt(double(count)))));
    return;
  }
  // About 1.5 N^(2/3) bins (n = N^(1/3) / 2 per cube edge): about half the grains on the surface
  // of a dense ball of N grains (about 3 N^(2/3)), one bin per 2 of them.
  const int n = cube_ > 0 ? cube_ : std::max(2, int(std::lround(std::cbrt(double(count)) / 2.0)));
  if (!sphere_ || sphere_->n() != n) {
    sphere_ = std::make_unique<stress::CubeSphere>(n);
    facets_ = sphere_->triangles();
  }
}

void FixStressBoundary::setup(int vflag) {
  find_boundary_grains();
  post_force(vflag);
}

// The outermost grain of each bin (largest |x - c| + r; ties to the lower ID) on all ranks; in 3D
// empty bins take a neighbour's grain (cube_sphere.h).
void FixStressBoundary::find_boundary_grains() {
  double** x = atom->x;
  double* radius = atom->radius;
  int* mask = atom->mask;
  const int nlocal = atom->nlocal;
  const bool three = dimension_ == 3;
  if (!centre_given_) {
    double local[4] = {0.0, 0.0, 0.0, 0.0}, sum[4];
    for (int i = 0; i < nlocal; ++i)
      if (mask[i] & groupbit) {
        for (int d = 0; d < 3; ++d) local[d] += x[i][d];
        local[3] += 1.0;
      }
    MPI_Allreduce(local, sum, 4, MPI_DOUBLE, MPI_SUM, world);
    if (sum[3] > 0)
      for (int d = 0; d < dimension_; ++d) centre_[d] = sum[d] / sum[3];
  }
  const int bins = three ? sphere_->size() : sectors_;
  std::vector<stress::BinGrain> local(bins, stress::BinGrain{-1.0, 0}), best(bins);
  for (int i = 0; i < nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    const Vec3 d{x[i][0] - centre_[0], x[i][1] - centre_[1], three ? x[i][2] - centre_[2] : 0.0};
    const double extent = stress::norm(d) + radius[i];
    stress::BinGrain& c = local[three ? sphere_->bin_of(d) : stress::sector_of(d.x, d.y, bins)];
    if (extent > c.extent) c = {extent, atom->tag[i]};
  }
  MPI_Allreduce(local.data(), best.data(), bins, MPI_DOUBLE_INT, MPI_MAXLOC, world);
  const int filled =
      int(std::count_if(best.begin(), best.end(), [](const auto& c) { return c.extent >= 0.0; }));
  vertex_tags_.clear();
  if (three) {
    stress::fill_empty_bins(best, sphere_->neighbours());
    for (const stress::BinGrain& c : best) vertex_tags_.push_back(c.tag);
  } else {
    for (const stress::BinGrain& c : best)
      if (c.extent >= 0.0) vertex_tags_.push_back(c.tag);
    facets_ = stress::ring_facets(int(vertex_tags_.size()));
  }
  if (filled < dimension_ + 1) {
    char msg[320];
    if (three)
      std::snprintf(msg, sizeof msg,
                    "Fix stress/boundary: group %s has %d boundary grains (non-empty bins of the "
                    "%d of cube %d about (%g, %g, %g)); needs at least 4: check the group and the "
                    "centre",
                    group->names[igroup], filled, bins, sphere_->n(), centre_[0], centre_[1],
                    centre_[2]);
    else
      std::snprintf(msg, sizeof msg,
                    "Fix stress/boundary: group %s has %d boundary grains (non-empty sectors of %d "
                    "about (%g, %g)); needs at least 3: check the group and the centre",
                    group->names[igroup], filled, bins, centre_[0], centre_[1]);
    error->all(FLERR, msg);
  }
  // the first vertex of each distinct grain (a grain is the vertex of its own bin and of the
  // empty bins filled with it)
  std::vector<std::pair<int, int>> by_tag;
  for (int k = 0; k < int(vertex_tags_.size()); ++k) by_tag.push_back({vertex_tags_[k], k});
  std::sort(by_tag.begin(), by_tag.end());
  first_vertex_.clear();
  for (std::size_t k = 0; k < by_tag.size(); ++k)
    if (k == 0 || by_tag[k].first != by_tag[k - 1].first) first_vertex_.push_back(by_tag[k].second);
}

// Positions and radii of the surface vertices on every rank (each grain is owned by one rank).
void FixStressBoundary::gather_boundary_positions() {
  const int n = int(vertex_tags_.size());
  std::vector<double> local(4 * n, 0.0), sum(4 * n);
  for (int k = 0; k < n; ++k) {
    const int i = atom->map(vertex_tags_[k]);
    if (i >= 0 && i < atom->nlocal) {
      for (int d = 0; d < 3; ++d) local[4 * k + d] = atom->x[i][d];
      local[4 * k + 3] = atom->radius[i];
    }
  }
  MPI_Allreduce(local.data(), sum.data(), 4 * n, MPI_DOUBLE, MPI_SUM, world);
  bx_.resize(n);
  br_.resize(n);
  for (int k = 0; k < n; ++k) {
    bx_[k] = {sum[4 * k], sum[4 * k + 1], dimension_ == 3 ? sum[4 * k + 2] : 0.0};
    br_[k] = sum[4 * k + 3];
  }
}

void FixStressBoundary::post_force(int) {
  if ((update->ntimestep - start_step_) % every_ == 0) find_boundary_grains();
  gather_boundary_positions();
  const double volume = stress::enclosed_volume(bx_, facets_, dimension_, thickness_);
  if (!(volume > 0.0)) {
    char msg[256];
    std::snprintf(msg, sizeof msg,
                  "Fix stress/boundary: the surface through the %d boundary grains of group %s "
                  "encloses no volume (%g): check the group and the centre",
                  int(first_vertex_.size()), group->names[igroup], volume);
    error->all(FLERR, msg);
  }
  // 3D: loads scaled so that their mean stress over the smooth surface's volume is sigma
  double scale = 1.0;
  if (dimension_ == 3) {
    facet_volume_ = volume;
    measure_ = stress::smooth_volume({centre_[0], centre_[1], centre_[2]}, bx_, facets_);
    scale = measure_ / volume;
  } else {
    measure_ = facet_volume_ = volume / thickness_;
  }
  factor_ = stress::ramp_factor(double(update->ntimestep - start_step_) * update->dt, ramp_);
  stress::boundary_forces((scale * factor_) * sigma_, bx_, facets_, dimension_, thickness_, force_);
  double** f = atom->f;
  for (std::size_t k = 0; k < vertex_tags_.size(); ++k) {
    const int i = atom->map(vertex_tags_[k]);
    if (i < 0 || i >= atom->nlocal) continue;
    f[i][0] += force_[k].x;
    f[i][1] += force_[k].y;
    f[i][2] += force_[k].z;
  }
  if (target_steps_ > 0 && update->ntimestep - start_step_ == target_steps_) check_target();
}

// Area (2D) or volume (3D) fraction of the group's grains inside the boundary surface of this
// step. 2D: the other grains' discs whole, each boundary grain's disc sector within its corner's
// interior angle; 3D: each boundary grain's ball in the interior solid angle at its vertex, every
// other grain's ball cut by the plane of the surface triangle over its centre (cube_sphere.h; the
// grains of the outer layer between the vertices poke out). Collective (every rank calls
// compute_vector); measured once per step.
double FixStressBoundary::measure_fraction() {
  if (fraction_step_ == update->ntimestep) return fraction_;
  double** x = atom->x;
  const double* radius = atom->radius;
  const int* mask = atom->mask;
  double local = 0.0, inside;
  if (dimension_ == 3) {
    const Vec3 c{centre_[0], centre_[1], centre_[2]};
    const auto ball = [](double r) { return 4.0 / 3.0 * kPi * r * r * r; };
    std::vector<char> vertex(atom->nlocal, 0);
    for (const int k : first_vertex_) {
      const int i = atom->map(vertex_tags_[k]);
      if (i >= 0 && i < atom->nlocal) vertex[i] = 1;
    }
    for (int i = 0; i < atom->nlocal; ++i)
      if ((mask[i] & groupbit) && !vertex[i])
        local += ball(radius[i]) * stress::grain_fraction_inside({x[i][0], x[i][1], x[i][2]},
                                                                 radius[i], c, *sphere_, bx_);
    if (comm->me == 0)
      for (const int k : first_vertex_)
        local += ball(br_[k]) * stress::vertex_inside_fraction(bx_[k], vertex_tags_[k], bx_,
                                                               vertex_tags_, facets_);
  } else {
    for (int i = 0; i < atom->nlocal; ++i)
      if (mask[i] & groupbit) local += kPi * radius[i] * radius[i];
    for (const int k : first_vertex_) {
      const int i = atom->map(vertex_tags_[k]);
      if (i >= 0 && i < atom->nlocal) local -= kPi * radius[i] * radius[i];
    }
    if (comm->me == 0) local += stress::boundary_disc_area_inside(bx_, br_);
  }
  MPI_Allreduce(&local, &inside, 1, MPI_DOUBLE, MPI_SUM, world);
  fraction_ = facet_volume_ > 0.0 ? inside / facet_volume_ : 0.0;
  fraction_step_ = update->ntimestep;
  return fraction_;
}

// The compaction target (keyword target PHI N), checked N steps after the fix's start.
void FixStressBoundary::check_target() {
  const double reached = measure_fraction();
  if (reached >= target_fraction_) return;
  char msg[512];
  std::snprintf(msg, sizeof msg,
                "Fix stress/boundary: compaction target not reached: %s fraction %.4f after %ld "
                "steps, target PHI = %g (target %g %ld); raise the stress, lower the friction, "
                "give more steps N or a lower PHI",
                dimension_ == 3 ? "volume" : "area", reached, long(target_steps_), target_fraction_,
                target_fraction_, long(target_steps_));
  error->all(FLERR, msg);
}

double FixStressBoundary::compute_vector(int n) {
  const stress::Stress s = factor_ * sigma_;
  const bool three = dimension_ == 3;
  const double components[6] = {s.xx, s.yy, three ? s.zz : s.xy, s.xy, s.xz, s.yz};
  const int count = three ? 6 : 3;
  if (n == 0) return double(first_vertex_.size());
  if (n == 1) return measure_;
  if (n < 2 + count) return components[n - 2];
  if (n == 2 + count)  // equivalent radius
    return three ? std::cbrt(std::max(measure_, 0.0) * 3.0 / (4.0 * kPi))
                 : std::sqrt(std::max(measure_, 0.0) / kPi);
  return measure_fraction();
}
