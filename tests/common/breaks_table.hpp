// The columns of breaks.txt, the history that examples/hydraulic_fracture/in.hydrofrac and
// examples/hydraulic_fracture_3d/in.hydrofrac3d write (the same columns in 2D and 3D), and the
// row of its pressure peak.
#ifndef BPLBM_TESTS_BREAKS_TABLE_HPP
#define BPLBM_TESTS_BREAKS_TABLE_HPP

#include <cstddef>
#include <vector>

namespace bplbm_test {

enum BreaksColumn {
  kTime,
  kPressure,  // borehole (2D) or cavity (3D) pressure
  kInjected,
  kIntact,
  kTensile,
  kShear,
  kFluidMass,
  kDeviation,
  kPeakPressure,
  kOutflow
};

// The row of the largest pressure (the first of equal ones).
inline std::size_t peak_row(const std::vector<std::vector<double>>& rows) {
  std::size_t peak = 0;
  for (std::size_t k = 0; k < rows.size(); ++k)
    if (rows[k][kPressure] > rows[peak][kPressure]) peak = k;
  return peak;
}

}  // namespace bplbm_test

#endif
