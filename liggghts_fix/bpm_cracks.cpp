#include "bpm_cracks.h"

#include <cmath>
#include <utility>

#include "bpm_force_law.h"

namespace bplbm::bpm {

namespace {

constexpr double kDegree = 180.0 / 3.14159265358979323846;

// An angle in degrees folded into (-90, 90]: an axis has no sign.
double axis_angle(double degrees) {
  if (degrees > 90.0) return degrees - 180.0;
  if (degrees <= -90.0) return degrees + 180.0;
  return degrees;
}

}  // namespace

void pack_break(const Break& b, std::vector<double>& out) {
  const double values[kValuesPerBreak] = {
      double(b.tag_a), double(b.tag_b), double(b.mode), double(b.step), b.time,      b.x[0],
      b.x[1],          b.x[2],          b.normal[0],    b.normal[1],    b.normal[2], b.width};
  out.insert(out.end(), values, values + kValuesPerBreak);
}

Break unpack_break(const double* v) {
  return {int(v[0]), int(v[1]),          int(v[2]),           long(v[3]),
          v[4],      {v[5], v[6], v[7]}, {v[8], v[9], v[10]}, v[11]};
}

void sort_breaks(std::vector<Break>& breaks) {
  std::sort(breaks.begin(), breaks.end(), [](const Break& a, const Break& b) {
    if (a.step != b.step) return a.step < b.step;
    if (a.tag_a != b.tag_a) return a.tag_a < b.tag_a;
    return a.tag_b < b.tag_b;
  });
}

void symmetric_eigen(const double matrix[3][3], double values[3], double vectors[3][3]) {
  double a[3][3], v[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};  // v: eigenvectors as columns
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) a[r][c] = matrix[r][c];
  // Cyclic Jacobi (Golub & Van Loan 2013, sec. 8.5): each rotation zeroes one off-diagonal entry;
  // a few sweeps reach round-off for 3x3.
  for (int sweep = 0; sweep < 50; ++sweep) {
    const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
    const double diag = a[0][0] * a[0][0] + a[1][1] * a[1][1] + a[2][2] * a[2][2];
    if (off <= 1.0e-32 * diag || off == 0.0) break;
    for (int p = 0; p < 2; ++p)
      for (int q = p + 1; q < 3; ++q) {
        if (a[p][q] == 0.0) continue;
        const double theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
        const double t = (theta >= 0.0 ? 1.0 : -1.0) / (std::fabs(theta) + std::hypot(theta, 1.0));
        const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
        for (int k = 0; k < 3; ++k) {  // a <- a J
          const double akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (int k = 0; k < 3; ++k) {  // a <- J^T a
          const double apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
        for (int k = 0; k < 3; ++k) {
          const double vkp = v[k][p], vkq = v[k][q];
          v[k][p] = c * vkp - s * vkq;
          v[k][q] = s * vkp + c * vkq;
        }
      }
  }
  int order[3] = {0, 1, 2};
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j)
      if (a[order[j]][order[j]] > a[order[i]][order[i]]) std::swap(order[i], order[j]);
  for (int k = 0; k < 3; ++k) {
    values[k] = a[order[k]][order[k]];
    for (int d = 0; d < 3; ++d) vectors[k][d] = v[d][order[k]];
  }
}

CrackSummary summarise_cracks(const std::vector<Break>& breaks, const double centre[3],
                              int dimension) {
  CrackSummary s;
  if (breaks.empty()) return s;
  double m[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  const int dims = dimension == 2 ? 2 : 3;
  for (const Break& b : breaks) {
    if (b.mode == static_cast<int>(PairState::broken_tension))
      ++s.tension;
    else
      ++s.shear;
    s.length += b.width;
    double d[3] = {0.0, 0.0, 0.0};
    for (int k = 0; k < dims; ++k) d[k] = b.x[k] - centre[k];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) m[r][c] += d[r] * d[c];
  }
  const double n = static_cast<double>(breaks.size());
  for (auto& row : m)
    for (double& x : row) x /= n;

  if (dims == 2) {
    // The 2x2 block in closed form: the major axis at theta = atan2(2 M_xy, M_xx - M_yy) / 2.
    const double half_diff = 0.5 * (m[0][0] - m[1][1]), mean = 0.5 * (m[0][0] + m[1][1]);
    const double radius = std::hypot(half_diff, m[0][1]);
    const double theta = 0.5 * std::atan2(m[0][1], half_diff);
    s.moments[0] = mean + radius;
    s.moments[1] = mean - radius;
    s.moments[2] = 0.0;
    const double c = std::cos(theta), sn = std::sin(theta);
    const double axes[3][3] = {{c, sn, 0.0}, {-sn, c, 0.0}, {0.0, 0.0, 1.0}};
    std::copy(&axes[0][0], &axes[0][0] + 9, &s.axes[0][0]);
    s.angle = axis_angle(theta * kDegree);
  } else {
    symmetric_eigen(m, s.moments, s.axes);
    s.angle = axis_angle(std::atan2(s.axes[0][1], s.axes[0][0]) * kDegree);
    s.planarity = s.moments[1] > 0.0 ? 1.0 - std::max(s.moments[2], 0.0) / s.moments[1] : 0.0;
  }
  s.anisotropy = s.moments[0] > 0.0 ? 1.0 - std::max(s.moments[1], 0.0) / s.moments[0] : 0.0;
  for (int d = 0; d < 3; ++d) s.normal[d] = s.axes[dims - 1][d];

  for (const Break& b : breaks) {
    double d[3] = {0.0, 0.0, 0.0};
    for (int k = 0; k < dims; ++k) d[k] = b.x[k] - centre[k];
    for (int a = 0; a < dims; ++a)
      s.extent[a] = std::max(
          s.extent[a], std::fabs(d[0] * s.axes[a][0] + d[1] * s.axes[a][1] + d[2] * s.axes[a][2]));
  }
  return s;
}

}  // namespace bplbm::bpm
