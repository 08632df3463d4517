// compute bpm/cracks: crack analytics of the bonds broken so far (fix bpm/bond's break log) as a
// global vector: breaks by mode, crack length, the principal axes of the crack pattern about a
// centre, and the breakdown record of a borehole pressure. The analytics are in bpm_cracks.h.
// Documentation: doc/compute_bpm_cracks.txt.
#ifdef COMPUTE_CLASS
// In-tree LIGGGHTS source builds register the style from this line (patches/README.md).
// clang-format off
ComputeStyle(bpm/cracks,ComputeBpmCracks)
// clang-format on
#else

#ifndef BPLBM_COMPUTE_BPM_CRACKS_H
#define BPLBM_COMPUTE_BPM_CRACKS_H

#include <string>

#include "bpm_cracks.h"
#include "compute.h"

namespace LAMMPS_NS {

class ComputeBpmCracks : public Compute {
 public:
  // Global vector entries (1-based in input scripts, see the doc page).
  enum Entry {
    broken,
    broken_tension,
    broken_shear,
    crack_length,
    extent_major,
    extent_minor,
    extent_third,
    orientation,
    anisotropy,
    normal_x,
    normal_y,
    normal_z,
    planarity,
    peak_pressure,
    peak_time,
    broken_at_peak,
    entries
  };

  ComputeBpmCracks(class LAMMPS*, int&, int, char**);
  void init() override;
  void compute_vector() override;

 private:
  enum class Source { none, variable, fix, compute };

  std::string vector_entry_problem(const std::string& what, int vector_flag,
                                   int size_vector) const;
  double sample_pressure();

  class FixBpmBond* store_ = nullptr;
  double centre_[3] = {0.0, 0.0, 0.0};
  Source source_ = Source::none;
  std::string source_id_;  // variable, fix or compute ID of the pressure
  int source_index_ = 0;   // 1-based vector entry of the fix or compute
  int source_slot_ = -1;   // index of the variable, fix or compute, found in init()
  bplbm::bpm::BreakdownRecord breakdown_;
  bigint sampled_step_ = -1;
  double values_[entries] = {};
};

}  // namespace LAMMPS_NS

#endif
#endif
