// fix stress/boundary: holds a prescribed far-field stress on the outer boundary of a 2D or 3D
// granular sample by loading its outermost grains (the outermost of each direction bin about a
// centre: angular sectors in 2D, the cells of a cube-sphere in 3D, found again every N steps) with
// the tractions sigma . n of the closed surface through their centres (the polygon in 2D, the
// triangulation of the bins in 3D). The traction law is in stress_boundary.h, the 3D bins and
// their triangles in cube_sphere.h. Documentation: doc/fix_stress_boundary.txt.
#ifdef FIX_CLASS
// In-tree LIGGGHTS source builds register the style from this line (patches/README.md).
// clang-format off
FixStyle(stress/boundary,FixStressBoundary)
// clang-format on
#else

#ifndef BPLBM_FIX_STRESS_BOUNDARY_H
#define BPLBM_FIX_STRESS_BOUNDARY_H

#include <memory>
#include <vector>

#include "cube_sphere.h"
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
  double measure_fraction();
  void check_target();

  int dimension_ = 2;
  bplbm::stress::Stress sigma_;  // target stress (compression negative)
  double centre_[3] = {0.0, 0.0, 0.0};
  bool centre_given_ = false;
  int sectors_ = 0;  // 2D: angular sectors; 0: chosen from the group size at set-up
  int cube_ = 0;     // 3D: cube-sphere cells per cube edge; 0: chosen from the group size
  std::unique_ptr<bplbm::stress::CubeSphere> sphere_;  // 3D bins and their triangles
  int every_ = 1;
  double ramp_ = 0.0;
  double thickness_ = 1.0;
  bigint start_step_ = 0;

  // surface vertices: 2D one per non-empty sector (counter-clockwise), 3D one per bin (a grain
  // may be several); their centres, radii, loads
  std::vector<int> vertex_tags_;
  std::vector<bplbm::stress::Facet> facets_;
  std::vector<bplbm::stress::Vec3> bx_, force_;
  std::vector<double> br_;
  std::vector<int> first_vertex_;  // the first vertex of each distinct boundary grain
  double measure_ = 0.0;           // area (2D) or volume (3D; of the smooth surface) of the sample
  double facet_volume_ = 0.0;      // area (2D) or volume (3D) inside the facets
  double factor_ = 0.0;            // current ramp factor
  double fraction_ = 0.0;          // area / volume fraction inside the surface,
  bigint fraction_step_ = -1;      //   measured at this step
  double target_fraction_ = 0.0;   // 0: no compaction target
  bigint target_steps_ = 0;        // the target must be reached this many steps after the start
};

}  // namespace LAMMPS_NS

#endif
#endif
