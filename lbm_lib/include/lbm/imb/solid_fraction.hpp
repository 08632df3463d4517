// Solid fraction of a lattice cell covered by a disc (2D, exact) or a sphere (3D, quadrature of
// the exact 2D slice areas). Lengths are in lattice units; a cell is the unit square/cube
// [lo, lo + 1] per axis, and coordinates are relative to the particle centre.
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

// Gauss-Legendre rule of N points on [0, 1] after the substitution z = t - sin(2 pi t) / (2 pi)
// (dz/dt = 1 - cos(2 pi t) ~ t^2 at both ends): nodes z_g and weights of a piece [0, 1]. The
// slice area A(z) of a sphere cell is smooth inside each piece between its break points but
// has (z - z*)^(3/2) terms at them, which the substitution flattens.
template <int N>
struct EndClusteredRule {
  std::array<double, N> node{}, weight{};
  EndClusteredRule() {
    for (int g = 0; g < N; ++g) {  // Legendre roots by Newton from the Chebyshev guess
      double x = std::cos(pi * (g + 0.75) / (N + 0.5)), dp = 1.0;
      for (int it = 0; it < 100; ++it) {
        double p1 = 1.0, p0 = 0.0;
        for (int k = 0; k < N; ++k) {
          const double p2 = p0;
          p0 = p1;
          p1 = ((2 * k + 1) * x * p0 - k * p2) / (k + 1);
        }
        dp = N * (x * p1 - p0) / (x * x - 1.0);
        const double step = p1 / dp;
        x -= step;
        if (std::fabs(step) < 1e-16) break;
      }
      const double t = 0.5 * (1.0 + x), w = 1.0 / ((1.0 - x * x) * dp * dp);  // w on [0, 1]
      node[g] = t - std::sin(2 * pi * t) / (2 * pi);
      weight[g] = w * (1.0 - std::cos(2 * pi * t));
    }
  }
};

// Points per piece: the largest error over 4000 random surface cells (r = 0.5..11.5) against
// adaptive Gauss to 1e-14 was 2e-11 (16 points: 2e-10).
constexpr int sphere_rule_points = 20;

}  // namespace detail

// Error bound of the sphere quadrature, in cell volumes (tests/imb/solid_fraction_test.cpp
// checks it against a fine midpoint sum).
constexpr double sphere_fraction_tolerance = 1e-10;

// Fraction of the unit cube with lower corner lo covered by the sphere of radius r centred at
// the origin: V = int A(z) dz, A(z) the exact area of the slice disc of radius sqrt(r^2 - z^2)
// inside the cell's square. The z range is split where the slice circle touches a cell edge
// line or passes a cell corner (where A(z) is not smooth) and each piece is integrated by the
// end-clustered Gauss rule of detail::sphere_rule_points points.
inline double sphere_cell_fraction(const std::array<double, 3>& lo, double r) {
  std::array<double, 3> near{}, far{};
  for (int d = 0; d < 3; ++d) {
    near[d] = std::max({lo[d], -lo[d] - 1.0, 0.0});
    far[d] = std::max(std::fabs(lo[d]), std::fabs(lo[d] + 1.0));
  }
  const double r2 = r * r;
  if (near[0] * near[0] + near[1] * near[1] + near[2] * near[2] >= r2) return 0.0;
  if (far[0] * far[0] + far[1] * far[1] + far[2] * far[2] <= r2) return 1.0;

  const double z0 = std::max(lo[2], -r), z1 = std::min(lo[2] + 1.0, r);
  const double xs[2] = {lo[0], lo[0] + 1.0}, ys[2] = {lo[1], lo[1] + 1.0};
  std::array<double, 19> breaks{};
  int n_breaks = 0;
  breaks[n_breaks++] = z0;
  breaks[n_breaks++] = z1;
  if (z0 < 0.0 && z1 > 0.0) breaks[n_breaks++] = 0.0;
  auto add_break = [&](double dist2) {  // slice radius s(z) = sqrt(dist2)
    if (dist2 >= r2) return;
    const double z = std::sqrt(r2 - dist2);
    for (double zb : {z, -z})
      if (zb > z0 && zb < z1) breaks[n_breaks++] = zb;
  };
  for (double x : xs) add_break(x * x);
  for (double y : ys) add_break(y * y);
  for (double x : xs)
    for (double y : ys) add_break(x * x + y * y);
  std::sort(breaks.begin(), breaks.begin() + n_breaks);

  const auto slice_area = [&](double z) {
    const double s = detail::half_chord(z, r);
    return disc_rectangle_area(xs[0], xs[1], ys[0], ys[1], s);
  };
  static const detail::EndClusteredRule<detail::sphere_rule_points> rule;
  double volume = 0.0;
  for (int b = 0; b + 1 < n_breaks; ++b) {
    const double za = breaks[b], length = breaks[b + 1] - za;
    if (length <= 0.0) continue;
    double sum = 0.0;
    for (int g = 0; g < detail::sphere_rule_points; ++g)
      sum += rule.weight[g] * slice_area(za + length * rule.node[g]);
    volume += length * sum;
  }
  return std::clamp(volume, 0.0, 1.0);
}

}  // namespace lbm::imb

#endif
