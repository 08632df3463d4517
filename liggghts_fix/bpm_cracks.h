// Crack analytics of a bonded-particle run (compute bpm/cracks), free of LIGGGHTS so that unit
// tests exercise exactly the code the compute runs: the broken bonds as fix bpm/bond logs them,
// their count by mode, the crack length, the principal axes of the crack pattern about a given
// centre, and the breakdown record of a borehole pressure.
#ifndef BPLBM_BPM_CRACKS_H
#define BPLBM_BPM_CRACKS_H

#include <algorithm>
#include <vector>

namespace bplbm::bpm {

// Width of the contact a bond covers: 2 lambda min(R_a, R_b) with lambda = 1, the bond radius of
// Potyondy & Cundall (2004, sec. 2.2) for a disc or sphere pair. A broken bond opens a crack of
// this width.
inline double bond_contact_width(double radius_a, double radius_b) {
  return 2.0 * std::min(radius_a, radius_b);
}

// One broken bond as logged at its break.
struct Break {
  int tag_a, tag_b;  // tag_a < tag_b
  int mode;          // PairState::broken_tension or broken_shear (as int)
  long step;
  double time;
  double x[3];       // contact point
  double normal[3];  // unit normal of the contact (from b to a)
  double width;      // bond_contact_width() of the pair
};

// A break as kValuesPerBreak doubles (gathered over ranks, written to restart files) and back.
constexpr int kValuesPerBreak = 12;
void pack_break(const Break& b, std::vector<double>& out);
Break unpack_break(const double* values);
// The same order on any number of ranks: by step, then by atom IDs.
void sort_breaks(std::vector<Break>& breaks);

// Summary of a set of breaks about a centre c. The second-moment tensor of the contact points,
// M = (1/N) sum (x - c)(x - c)^T (in 2D its xy block), has eigenvalues lambda_1 >= lambda_2
// (>= lambda_3) along the principal axes of the crack pattern.
struct CrackSummary {
  long tension = 0, shear = 0;                            // breaks by mode
  double length = 0.0;                                    // sum of the broken contact widths
  double axes[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};  // unit principal axes, major first
  double moments[3] = {0.0, 0.0, 0.0};                    // lambda_1, lambda_2, lambda_3
  double extent[3] = {0.0, 0.0, 0.0};                     // max |(x - c) . axes[k]| over the breaks
  double angle = 0.0;       // angle of the major axis (its xy projection in 3D) to x, degrees
                            // in (-90, 90]
  double anisotropy = 0.0;  // 1 - lambda_2 / lambda_1: 0 isotropic, 1 all on a line
  double normal[3] = {0.0, 0.0, 0.0};  // axis of the smallest eigenvalue (2D: in the plane,
                                       // the normal of the crack line; 3D: of the crack plane)
  double planarity = 0.0;              // 3D: 1 - lambda_3 / lambda_2, 1 all in a plane (2D: 0)
};

// Summary of `breaks` about `centre` in `dimension` 2 (xy) or 3. No breaks: counts, length,
// moments and extents 0, the axes x, y, z.
CrackSummary summarise_cracks(const std::vector<Break>& breaks, const double centre[3],
                              int dimension);

// Eigen decomposition of a symmetric 3x3 matrix (cyclic Jacobi): eigenvalues in descending
// order, eigenvectors as the rows of `vectors`.
void symmetric_eigen(const double matrix[3][3], double values[3], double vectors[3][3]);

// Peak of a sampled pressure: the largest value so far, its time and the number of broken bonds
// when it was sampled (the first of equal peaks is kept).
struct BreakdownRecord {
  bool sampled = false;
  double peak = 0.0, time = 0.0, broken = 0.0;
  void sample(double pressure, double at_time, double broken_now) {
    if (sampled && pressure <= peak) return;
    sampled = true;
    peak = pressure;
    time = at_time;
    broken = broken_now;
  }
};

}  // namespace bplbm::bpm

#endif
