// Solid fraction of a lattice cell covered by a disc (2D) or a sphere (3D), both in closed form.
// Lengths are in lattice units; a cell is the unit square/cube [lo, lo + 1] per axis, and
// coordinates are relative to the particle centre.
#ifndef LBM_IMB_SOLID_FRACTION_HPP
#define LBM_IMB_SOLID_FRACTION_HPP

#include <algorithm>
#include <array>
#include <cmath>

namespace lbm::imb {

namespace detail {

constexpr double pi = 3.14159265358979323846;

// sqrt(r^2 - x^2), never NaN from round-off (or FMA contraction) at |x| = r.
inline double half_chord(double x, double r) {
  return std::sqrt(std::max(r * r - x * x, 0.0));
}

// atan(t) for |t| <= tan(pi/16): its Taylor series t - t^3/3 + t^5/5 - ... to t^21/21 (the
// remainder is below t^23/23 < 1e-17 there), by Horner in t^2.
inline double atan_reduced(double t) {
  constexpr double c[11] = {1.0,      -1.0 / 3,  1.0 / 5,  -1.0 / 7,  1.0 / 9, -1.0 / 11,
                            1.0 / 13, -1.0 / 15, 1.0 / 17, -1.0 / 19, 1.0 / 21};
  const double z = t * t;
  double s = c[10];
  for (int k = 9; k >= 0; --k) s = c[k] + z * s;
  return t * s;
}

// atan2(y, x) in [-pi, pi] within a few 1e-16 (tests/imb/solid_fraction_test.cpp), without a
// libm call or a branch: the ratio t = min/max of |x|, |y| in [0, 1] is reduced about the
// nearest of tan(0), tan(pi/8), tan(pi/4) by atan t = k pi/8 + atan((t - c_k)/(1 + t c_k)),
// leaving |t'| <= tan(pi/16), then mapped to the octant of (x, y). The mapping of a disc calls it
// for each grid line (a libm atan2 there dominated the cost of mapping the grains).
inline double polar_angle(double y, double x) {
  constexpr double tan_pi_16 = 0.19891236737965800691, tan_3pi_16 = 0.66817863791929891999;
  constexpr double tan_pi_8 = 0.41421356237309504880;
  const double ax = std::fabs(x), ay = std::fabs(y);
  const bool steep = ay > ax;
  const double num = steep ? ax : ay, den = steep ? ay : ax;
  const double t = den > 0.0 ? num / den : 0.0;
  const double c = t > tan_3pi_16 ? 1.0 : (t > tan_pi_16 ? tan_pi_8 : 0.0);
  const double base = t > tan_3pi_16 ? 0.25 * pi : (t > tan_pi_16 ? 0.125 * pi : 0.0);
  double angle = base + atan_reduced((t - c) / (1.0 + t * c));  // in [0, pi/4]
  angle = steep ? 0.5 * pi - angle : angle;
  angle = x < 0.0 ? pi - angle : angle;
  return y < 0.0 ? -angle : angle;
}

}  // namespace detail

// A grid line x = a or y = b (relative to the disc centre) and what every quadrant area with a
// corner on it needs: the half chord h = sqrt(r^2 - offset^2) and the polar angle of the point
// where the line meets the circle, (a, h) for x = a: atan2(h, a) in [0, pi]; (h, b) for y = b:
// atan2(b, h) in [-pi/2, pi/2] (detail::polar_angle). A disc's cells share their lines, so the one
// angle of each line serves every corner on it.
struct DiscLine {
  double offset, half_chord, angle;
};
inline DiscLine disc_vertical_line(double a, double r) {
  const double h = detail::half_chord(a, r);
  return {a, h, detail::polar_angle(h, a)};
}
inline DiscLine disc_horizontal_line(double b, double r) {
  const double h = detail::half_chord(b, r);
  return {b, h, detail::polar_angle(b, h)};
}

// Area of the disc |p| < r in the quadrant {x >= a, y >= b}, exact up to round-off, from the
// lines x = a and y = b. Corner A = (a, b) inside the disc: the region is bounded by the
// segment from A to P2 = (h_b, b), the arc from P2 counter-clockwise to P1 = (a, h_a) and the
// segment back to A; as triangles and a sector about the centre,
//   area = (cross(A, P2) + r^2 (angle(P1) - angle(P2)) + cross(P1, A)) / 2,
// insensitive to first order to round-off in the chords (moving P2 along its line changes the
// triangle and the sector by opposite amounts). Corner outside: the quadrant holds the cap
// x >= a (area r^2 angle(P1) - a h_a), the cap y >= b (pi r^2 / 2 - b h_b - r^2 angle(P2)),
// the whole disc less the two caps beyond, or nothing.
inline double disc_quadrant_area(const DiscLine& x_line, const DiscLine& y_line, double r) {
  const double a = x_line.offset, b = y_line.offset, r2 = r * r;
  if (a * a + b * b < r2)
    return 0.5 * (2.0 * a * b - b * y_line.half_chord - a * x_line.half_chord +
                  r2 * (x_line.angle - y_line.angle));
  if (a >= 0.0 && b >= 0.0) return 0.0;
  const double right = r2 * x_line.angle - a * x_line.half_chord;
  const double above = 0.5 * detail::pi * r2 - b * y_line.half_chord - r2 * y_line.angle;
  if (a >= 0.0) return right;  // b <= -h_a: the cap x >= a lies above y = b
  if (b >= 0.0) return above;
  return right + above - detail::pi * r2;
}
inline double disc_quadrant_area(double a, double b, double r) {
  return disc_quadrant_area(disc_vertical_line(a, r), disc_horizontal_line(b, r), r);
}

// Area inside [x0, x1] x [y0, y1] from the quadrant areas of its corners (inclusion-exclusion):
// q00 = quadrant(x0, y0), q10 = quadrant(x1, y0), q01 = quadrant(x0, y1), q11 = quadrant(x1, y1).
inline double rectangle_from_quadrants(double q00, double q10, double q01, double q11) {
  return q00 - q10 - q01 + q11;
}

// Exact area of the disc of radius r centred at the origin inside [x0, x1] x [y0, y1].
inline double disc_rectangle_area(double x0, double x1, double y0, double y1, double r) {
  if (r <= 0.0 || x0 >= r || y0 >= r || x1 <= -r || y1 <= -r) return 0.0;
  const DiscLine v0 = disc_vertical_line(x0, r), v1 = disc_vertical_line(x1, r);
  const DiscLine h0 = disc_horizontal_line(y0, r), h1 = disc_horizontal_line(y1, r);
  return rectangle_from_quadrants(disc_quadrant_area(v0, h0, r), disc_quadrant_area(v1, h0, r),
                                  disc_quadrant_area(v0, h1, r), disc_quadrant_area(v1, h1, r));
}

// How the unit cell [lo[0], lo[0]+1] x [lo[1], lo[1]+1] meets the disc of radius r centred at
// the origin, from its nearest and farthest points.
enum class CellOverlap { none, full, partial };
inline CellOverlap disc_cell_overlap(const std::array<double, 2>& lo, double r) {
  const double near_x = std::max({lo[0], -lo[0] - 1.0, 0.0});
  const double near_y = std::max({lo[1], -lo[1] - 1.0, 0.0});
  if (near_x * near_x + near_y * near_y >= r * r) return CellOverlap::none;
  const double far_x = std::max(std::fabs(lo[0]), std::fabs(lo[0] + 1.0));
  const double far_y = std::max(std::fabs(lo[1]), std::fabs(lo[1] + 1.0));
  if (far_x * far_x + far_y * far_y <= r * r) return CellOverlap::full;
  return CellOverlap::partial;
}

// Fraction of the unit cell [lo[0], lo[0]+1] x [lo[1], lo[1]+1] covered by the disc of radius r
// centred at the origin. Exact up to round-off.
inline double disc_cell_fraction(const std::array<double, 2>& lo, double r) {
  switch (disc_cell_overlap(lo, r)) {
    case CellOverlap::none:
      return 0.0;
    case CellOverlap::full:
      return 1.0;
    default:
      return std::clamp(disc_rectangle_area(lo[0], lo[0] + 1.0, lo[1], lo[1] + 1.0, r), 0.0, 1.0);
  }
}

namespace detail {

// The angle functions of the sphere volume: detail::polar_angle in double (the mapping's),
// libm's atan2 in long double (the tests' high-precision instance of the same formula).
inline double sphere_angle(double y, double x) {
  return polar_angle(y, x);
}
inline long double sphere_angle(long double y, long double x) {
  return std::atan2(y, x);
}

// Volume G(a, b, c) of the ball |x| < r in the octant {x > a, y > b, z > c}, a, b, c >= 0, in
// closed form. G = int_c^z* Q(s(z)) dz, z* = sqrt(r^2 - a^2 - b^2), of the quadrant area of the
// slice disc of radius s = sqrt(r^2 - z^2) (disc_quadrant_area: corner inside the slice disc for
// z < z*, nothing beyond), Q = ab - a h_a/2 - b h_b/2 + s^2 (pi/2 - asin(a/s) - asin(b/s))/2,
// h_a = sqrt(s^2 - a^2). Integrating term by term (int h_a dz = [z h_a + rho_a^2 asin(z/rho_a)]/2
// with rho_a^2 = r^2 - a^2; int s^2 asin(a/s) dz by parts, its remainder from
// int dz/((r^2 - z^2) h_a) = atan(a z/(r h_a))/(a r)) gives the antiderivative
//   P(z) = ab z - (z/3)(a h_a + b h_b) - k_a phi_a - k_b phi_b + V(z) dtheta/2
//          + (r^3/3)(atan(a z/(r h_a)) + atan(b z/(r h_b))),
// k_a = a (3 r^2 - a^2)/6, phi_a = asin(z/rho_a), V(z) = r^2 z - z^3/3 and the slice's arc angle
// dtheta = pi/2 - asin(a/s) - asin(b/s); G = P(z*) - P(c). At z* (h_a = b, h_b = a) the arc angle
// is 0 and the two atan sum to pi/2 - atan(ab/(r z*)). Every asin/atan is an atan2 of the
// triangle's sides, exact at the limits a = 0, b = 0, c = 0 and z = z*. Round-off grows as
// r^3 eps (the terms are of order r^3; sphere_fraction_tolerance).
template <class T>
T sphere_octant_volume(T a, T b, T c, T r) {
  const T r2 = r * r, d2 = r2 - a * a - b * b;
  if (d2 - c * c <= 0) return 0;
  const T half_pi = T(pi) / 2, r3 = r2 * r / 3;
  const T k_a = a * (3 * r2 - a * a) / 6, k_b = b * (3 * r2 - b * b) / 6;
  const T z_top = std::sqrt(d2);
  const T top = a * b * z_top / 3 - k_a * sphere_angle(z_top, b) - k_b * sphere_angle(z_top, a) +
                r3 * (half_pi - sphere_angle(a * b, r * z_top));
  const T h_a = std::sqrt(std::max(r2 - a * a - c * c, T(0)));
  const T h_b = std::sqrt(std::max(r2 - b * b - c * c, T(0)));
  const T v = c * (r2 - c * c / 3);
  const T bottom = a * b * c - c * (a * h_a + b * h_b) / 3 - k_a * sphere_angle(c, h_a) -
                   k_b * sphere_angle(c, h_b) +
                   v * (half_pi - sphere_angle(a, h_a) - sphere_angle(b, h_b)) / 2 +
                   r3 * (sphere_angle(a * c, r * h_a) + sphere_angle(b * c, r * h_b));
  return top - bottom;
}

// The parts of [lo, hi] on either side of 0, reflected onto [0, inf) (the ball is symmetric):
// part[p] = {lower, upper}; returns their number (1 or 2).
template <class T>
int reflected_parts(T lo, T hi, T (&part)[2][2]) {
  if (lo >= 0) {
    part[0][0] = lo, part[0][1] = hi;
    return 1;
  }
  if (hi <= 0) {
    part[0][0] = -hi, part[0][1] = -lo;
    return 1;
  }
  part[0][0] = 0, part[0][1] = -lo;
  part[1][0] = 0, part[1][1] = hi;
  return 2;
}

// Volume of the ball of radius r at the origin inside the box [lo[d], lo[d] + 1] per axis: the box
// is split at the coordinate planes and its parts (at most 8) reflected into the positive octant,
// each part the inclusion-exclusion of G at its 8 corners (all of non-negative coordinates, where
// G is defined; a corner outside the ball costs one test).
template <class T>
T sphere_box_volume(const std::array<T, 3>& lo, T r) {
  T part[3][2][2];
  int parts[3];
  for (int d = 0; d < 3; ++d) parts[d] = reflected_parts(lo[d], lo[d] + 1, part[d]);
  T volume = 0;
  for (int px = 0; px < parts[0]; ++px)
    for (int py = 0; py < parts[1]; ++py)
      for (int pz = 0; pz < parts[2]; ++pz)
        for (int corner = 0; corner < 8; ++corner) {
          const int i = corner & 1, j = (corner >> 1) & 1, k = corner >> 2;
          const T g = sphere_octant_volume(part[0][px][i], part[1][py][j], part[2][pz][k], r);
          volume += ((i + j + k) & 1) ? -g : g;
        }
  return volume;
}

}  // namespace detail

// Round-off bound of sphere_cell_fraction for a sphere of radius r, in cell volumes: the closed
// form cancels terms of order r^3, leaving errors up to about 7e-16 r^3 (below 1e-10 for
// r <= 46, 3e-14 for r <= 4), measured by tests/imb/solid_fraction_test.cpp against the
// long-double instance over random cells of radii 0.5..50.
constexpr double sphere_fraction_tolerance(double r) {
  return 1e-15 * (2.0 + r * r * r);
}

// Fraction of the unit cube with lower corner lo covered by the sphere of radius r centred at
// the origin, in closed form (detail::sphere_box_volume).
inline double sphere_cell_fraction(const std::array<double, 3>& lo, double r) {
  std::array<double, 3> near{}, far{};
  for (int d = 0; d < 3; ++d) {
    near[d] = std::max({lo[d], -lo[d] - 1.0, 0.0});
    far[d] = std::max(std::fabs(lo[d]), std::fabs(lo[d] + 1.0));
  }
  const double r2 = r * r;
  if (near[0] * near[0] + near[1] * near[1] + near[2] * near[2] >= r2) return 0.0;
  if (far[0] * far[0] + far[1] * far[1] + far[2] * far[2] <= r2) return 1.0;
  return std::clamp(detail::sphere_box_volume(lo, r), 0.0, 1.0);
}

}  // namespace lbm::imb

#endif
