// fix stress/boundary: holds a prescribed far-field 2D stress (sigma_xx, sigma_yy, sigma_xy) on
// the outer boundary of a granular sample by loading its outermost grains (the outermost of each
// angular sector about a centre, found again every N steps) with the tractions sigma . n of the
// polygon through their centres. The traction law is in stress_boundary.h.
// Documentation: doc/fix_stress_boundary.txt.
#ifdef FIX_CLASS
// In-tree LIGGGHTS source builds register the style from this line (patches/README.md).
// clang-format off
FixStyle(stress/boundary,FixStressBoundary)
// clang-format on
#else

#ifndef BPLBM_FIX_STRESS_BOUNDARY_H
#define BPLBM_FIX_STRESS_BOUNDARY_H

#include <vector>

#include "fix.h"
#include "stress_boundary.h"

namespace LAMMPS_NS {

class FixStressBoundary : public Fix {
 public:
  FixStressBoundary(class LAMMPS*, int, char**);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void post_force(int) override;
  double compute_vector(int) override;

 private:
  void find_boundary_grains();
  void gather_boundary_positions();
  double measure_area_fraction() const;
  void check_target() const;

  bplbm::stress::Stress2 sigma_;  // target stress (compression negative)
  double centre_[2] = {0.0, 0.0};
  bool centre_given_ = false;
  int sectors_ = 0;  // 0: chosen from the group size at set-up
  int every_ = 1;
  double ramp_ = 0.0;
  double thickness_ = 1.0;
  bigint start_step_ = 0;

  std::vector<int> boundary_tags_;              // one per non-empty sector, counter-clockwise
  std::vector<double> bx_, by_, br_, fx_, fy_;  // boundary grains: centres, radii, loads
  double area_ = 0.0;
  double factor_ = 0.0;  // current ramp factor
  double area_fraction_ = 0.0;
  double target_fraction_ = 0.0;  // 0: no compaction target
  bigint target_steps_ = 0;       // the target must be reached this many steps after the start
};

}  // namespace LAMMPS_NS

#endif
#endif
