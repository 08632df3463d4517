// Traction boundary of a 2D granular sample (fix stress/boundary), free of LIGGGHTS so that unit
// tests exercise exactly the code the fix runs.
//
// The boundary is the closed polygon through the centres of the boundary grains, listed
// counter-clockwise (the outermost grain of each angular sector about a centre). Each edge (a, b)
// carries the traction t = sigma . n over its length; half of it goes to each end grain:
//   F_k = thickness * sigma . (N_{k-1,k} + N_{k,k+1}) / 2,   N_{a,b} = (y_b - y_a, -(x_b - x_a)),
// the outward edge normal times the edge length. Because sum N = 0 over a closed polygon and
// sum_k x_k (x) N_k / 2 = A I (divergence theorem, exact for polygons), the loads have zero net
// force and torque and sum_k F_k (x) x_k / (A thickness) = sigma exactly: the mean stress of the
// polygon in static equilibrium (Love-Weber, e.g. Christoffersen et al. 1981) is the applied one.
// Sign convention of LIGGGHTS: compression is negative.
#ifndef BPLBM_STRESS_BOUNDARY_H
#define BPLBM_STRESS_BOUNDARY_H

#include <cmath>
#include <cstddef>
#include <vector>

namespace bplbm::stress {

// A 2D stress tensor (symmetric): xx, yy, xy.
struct Stress2 {
  double xx = 0.0, yy = 0.0, xy = 0.0;
};

// sigma = R(theta) diag(s1, s2) R(theta)^T: principal stress s1 along the direction at angle
// theta (radians, from x), s2 perpendicular to it.
inline Stress2 from_principal(double s1, double s2, double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  return {s1 * c * c + s2 * s * s, s1 * s * s + s2 * c * c, (s1 - s2) * s * c};
}

// Index in [0, sectors) of the angular sector of the direction (dx, dy); sector k spans the
// angles [-pi + 2 pi k / sectors, -pi + 2 pi (k + 1) / sectors).
inline int sector_of(double dx, double dy, int sectors) {
  constexpr double two_pi = 6.283185307179586;
  const int k = int(std::floor((std::atan2(dy, dx) + 0.5 * two_pi) / two_pi * sectors));
  return k < 0 ? 0 : (k >= sectors ? sectors - 1 : k);
}

// Area of the polygon (x_k, y_k), counter-clockwise (shoelace formula); negative if clockwise.
inline double polygon_area(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  double twice = 0.0;
  for (std::size_t a = 0; a < n; ++a) {
    const std::size_t b = (a + 1) % n;
    twice += x[a] * y[b] - x[b] * y[a];
  }
  return 0.5 * twice;
}

// The grain loads F_k of the polygon (x_k, y_k) under the stress sigma (see the file comment).
inline void boundary_forces(const Stress2& sigma, const std::vector<double>& x,
                            const std::vector<double>& y, double thickness, std::vector<double>& fx,
                            std::vector<double>& fy) {
  const std::size_t n = x.size();
  fx.assign(n, 0.0);
  fy.assign(n, 0.0);
  for (std::size_t a = 0; a < n; ++a) {
    const std::size_t b = (a + 1) % n;
    const double nx = y[b] - y[a], ny = -(x[b] - x[a]);  // outward normal * length
    const double tx = 0.5 * thickness * (sigma.xx * nx + sigma.xy * ny);
    const double ty = 0.5 * thickness * (sigma.xy * nx + sigma.yy * ny);
    fx[a] += tx;
    fy[a] += ty;
    fx[b] += tx;
    fy[b] += ty;
  }
}

// Mean stress of the loads: sym(sum_k F_k (x) x_k) / (area thickness) (Love-Weber with the
// external forces; equals sigma for the loads of boundary_forces).
inline Stress2 mean_stress_of_loads(const std::vector<double>& x, const std::vector<double>& y,
                                    const std::vector<double>& fx, const std::vector<double>& fy,
                                    double area, double thickness) {
  Stress2 s;
  for (std::size_t k = 0; k < x.size(); ++k) {
    s.xx += fx[k] * x[k];
    s.yy += fy[k] * y[k];
    s.xy += 0.5 * (fx[k] * y[k] + fy[k] * x[k]);
  }
  const double v = area * thickness;
  return {s.xx / v, s.yy / v, s.xy / v};
}

// Area fraction of the densest packing of equal discs, pi / (2 sqrt 3) (hexagonal; Thue 1910):
// no disc packing reaches more.
constexpr double kDensestDiscPacking = 0.90689968211710892;

// Disc area of the boundary grains (radii r_k, centred on the corners of the counter-clockwise
// polygon (x_k, y_k)) inside the polygon: the sector of each disc within its corner's interior
// angle theta_k = pi - (turn of the boundary at k), theta_k r_k^2 / 2 (sum theta_k = (n - 2) pi).
inline double boundary_disc_area_inside(const std::vector<double>& x, const std::vector<double>& y,
                                        const std::vector<double>& r) {
  const std::size_t n = x.size();
  double area = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t prev = (k + n - 1) % n, next = (k + 1) % n;
    const double ax = x[k] - x[prev], ay = y[k] - y[prev], bx = x[next] - x[k], by = y[next] - y[k];
    const double turn = std::atan2(ax * by - ay * bx, ax * bx + ay * by);
    area += 0.5 * (3.14159265358979323846 - turn) * r[k] * r[k];
  }
  return area;
}

// Linear ramp factor min(1, t / t_ramp) (1 when t_ramp <= 0).
inline double ramp_factor(double t, double t_ramp) {
  return t_ramp > 0.0 && t < t_ramp ? (t > 0.0 ? t / t_ramp : 0.0) : 1.0;
}

}  // namespace bplbm::stress

#endif
