// Analysis of the 3D elastic consistency check (tests/bpm/elastic3d_test.cpp), without LIGGGHTS:
// the affine strain of a set of grains from their positions, straight-line fits, the period of
// a standing wave from its zero crossings, the long-wave speed from two standing waves and the
// isotropic elastic constants from the P- and S-wave speeds.
// Unit-tested on synthetic data in elastic_analysis_unit_test.cpp.
#ifndef BPLBM_TESTS_BPM_ELASTIC_ANALYSIS_HPP
#define BPLBM_TESTS_BPM_ELASTIC_ANALYSIS_HPP

#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace bplbm_test::elastic {

using Vec3 = std::array<double, 3>;
using Mat3 = std::array<Vec3, 3>;
using Positions = std::map<int, Vec3>;  // atom ID -> position

// Positions of a LIGGGHTS text dump (dump custom ... id x y z); empty if it cannot be read.
inline Positions read_dump_positions(const std::string& path) {
  Positions out;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line) && line.rfind("ITEM: ATOMS", 0) != 0) {
  }
  for (int id; std::getline(in, line);) {
    std::istringstream words(line);
    Vec3 x;
    if (words >> id >> x[0] >> x[1] >> x[2]) out[id] = x;
  }
  return out;
}

// The displacement gradient H (H[i][j] = d u_i / d x_j) of the least-squares affine fit
// u = H (x - <x>) + c to the displacements u = current - reference of the atoms present in both
// (normal equations: H^T = C^-1 D with C = sum dx dx^T and D = sum dx du^T about the means). All
// zeros with fewer than four atoms or a degenerate (coplanar) set.
inline Mat3 affine_gradient(const Positions& reference, const Positions& current) {
  std::vector<std::pair<Vec3, Vec3>> pairs;  // (x, u)
  Vec3 xm{0, 0, 0}, um{0, 0, 0};
  for (const auto& [id, x] : reference) {
    const auto it = current.find(id);
    if (it == current.end()) continue;
    Vec3 u;
    for (int k = 0; k < 3; ++k) u[k] = it->second[k] - x[k];
    pairs.push_back({x, u});
    for (int k = 0; k < 3; ++k) {
      xm[k] += x[k];
      um[k] += u[k];
    }
  }
  Mat3 h{};
  if (pairs.size() < 4) return h;
  for (int k = 0; k < 3; ++k) {
    xm[k] /= pairs.size();
    um[k] /= pairs.size();
  }
  Mat3 c{}, d{};
  for (const auto& [x, u] : pairs)
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        c[a][b] += (x[a] - xm[a]) * (x[b] - xm[b]);
        d[a][b] += (x[a] - xm[a]) * (u[b] - um[b]);
      }
  // inverse of the symmetric C by cofactors
  const double det = c[0][0] * (c[1][1] * c[2][2] - c[1][2] * c[2][1]) -
                     c[0][1] * (c[1][0] * c[2][2] - c[1][2] * c[2][0]) +
                     c[0][2] * (c[1][0] * c[2][1] - c[1][1] * c[2][0]);
  const double scale = c[0][0] * c[1][1] * c[2][2];
  if (!(std::fabs(det) > 1e-12 * scale)) return h;
  Mat3 inv;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      const int a1 = (b + 1) % 3, a2 = (b + 2) % 3, b1 = (a + 1) % 3, b2 = (a + 2) % 3;
      inv[a][b] = (c[a1][b1] * c[a2][b2] - c[a1][b2] * c[a2][b1]) / det;
    }
  for (int i = 0; i < 3; ++i)  // H[i][j] = sum_a inv[j][a] D[a][i]
    for (int j = 0; j < 3; ++j)
      for (int a = 0; a < 3; ++a) h[i][j] += inv[j][a] * d[a][i];
  return h;
}

struct LineFit {
  double slope = std::numeric_limits<double>::quiet_NaN();
  double intercept = std::numeric_limits<double>::quiet_NaN();
  double rms_residual = std::numeric_limits<double>::quiet_NaN();
};

// Least-squares straight line y = slope x + intercept (NaN with fewer than two distinct x).
inline LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y) {
  LineFit fit;
  const std::size_t n = std::min(x.size(), y.size());
  if (n < 2) return fit;
  double xm = 0, ym = 0;
  for (std::size_t k = 0; k < n; ++k) {
    xm += x[k] / n;
    ym += y[k] / n;
  }
  double sxx = 0, sxy = 0;
  for (std::size_t k = 0; k < n; ++k) {
    sxx += (x[k] - xm) * (x[k] - xm);
    sxy += (x[k] - xm) * (y[k] - ym);
  }
  if (!(sxx > 0)) return fit;
  fit.slope = sxy / sxx;
  fit.intercept = ym - fit.slope * xm;
  double ss = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double r = y[k] - fit.slope * x[k] - fit.intercept;
    ss += r * r;
  }
  fit.rms_residual = std::sqrt(ss / n);
  return fit;
}

// The times at which the signal q(t) changes sign (by linear interpolation between samples), the
// first sample's own sign change from zero excluded.
inline std::vector<double> zero_crossings(const std::vector<double>& t,
                                          const std::vector<double>& q) {
  std::vector<double> out;
  for (std::size_t k = 2; k < t.size() && k < q.size(); ++k)
    if ((q[k - 1] > 0) != (q[k] > 0) && q[k] != q[k - 1])
      out.push_back(t[k - 1] + (t[k] - t[k - 1]) * (-q[k - 1]) / (q[k] - q[k - 1]));
  return out;
}

// The period of an oscillation q(t) = a sin(omega t) + (small): twice the slope of the straight
// line fitted to its zero crossings against their count; NaN with fewer than three crossings.
inline double oscillation_period(const std::vector<double>& t, const std::vector<double>& q) {
  const std::vector<double> crossings = zero_crossings(t, q);
  if (crossings.size() < 3) return std::numeric_limits<double>::quiet_NaN();
  std::vector<double> count;
  for (std::size_t j = 0; j < crossings.size(); ++j) count.push_back(j + 1.0);
  return 2 * fit_line(count, crossings).slope;
}

// The long-wave (k -> 0) speed from the phase speeds c1, c2 of the standing waves of wavenumbers
// k and 2k of a periodic box: a discrete medium disperses as c(k) = c0 (1 - beta k^2 + O(k^4))
// (a lattice: Brillouin, Wave Propagation in Periodic Structures, 1946, ch. 1), so
// c0 = (4 c1 - c2) / 3 + O(k^4) (Richardson extrapolation).
inline double long_wave_speed(double c1, double c2) {
  return (4 * c1 - c2) / 3;
}

struct Isotropic {
  double young = 0, poisson = 0, shear = 0, p_wave = 0;  // E, nu, G, M = lambda + 2 G
};

// Isotropic linear elasticity from the speeds of plane P and S waves in a medium of density
// rho: G = rho Vs^2 and M = rho Vp^2 = lambda + 2 G, so E = G (3 M - 4 G) / (M - G) and
// nu = (M - 2 G) / (2 (M - G)) (inverting Vp^2 = E (1 - nu) / (rho (1 + nu) (1 - 2 nu)) and
// Vs^2 = E / (2 rho (1 + nu)): Landau & Lifshitz, Theory of Elasticity, 3rd ed., sec. 22).
inline Isotropic from_wave_speeds(double rho, double vp, double vs) {
  Isotropic m;
  m.shear = rho * vs * vs;
  m.p_wave = rho * vp * vp;
  m.young = m.shear * (3 * m.p_wave - 4 * m.shear) / (m.p_wave - m.shear);
  m.poisson = (m.p_wave - 2 * m.shear) / (2 * (m.p_wave - m.shear));
  return m;
}

}  // namespace bplbm_test::elastic

#endif
