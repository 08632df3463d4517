// Traction boundary of a 2D or 3D granular sample (fix stress/boundary), free of LIGGGHTS so that
// unit tests exercise exactly the code the fix runs.
//
// The boundary is a closed surface through the centres of the boundary grains, made of facets
// whose vertices are listed counter-clockwise seen from outside: in 2D the edges of the polygon
// through the outermost grain of each non-empty angular sector, in 3D the triangles of the fixed
// triangulation of the direction bins of a cube-sphere (cube_sphere.h). Each facet f carries the
// traction sigma . N_f over its outward area vector N_f (2D edge (a, b): (y_b - y_a, -(x_b - x_a))
// times the thickness; 3D triangle (a, b, c): (b - a) x (c - a) / 2), one D-th of it on each of
// its D vertices (D = dimension):
//   F_k = sum_{f with vertex k} sigma . N_f / D.
// For a closed surface sum_f N_f = 0 and sum_f N_f (x) c_f = V I (c_f the facet centroid, V the
// enclosed volume; divergence theorem, exact for flat facets), so the loads have zero net force
// and torque and sum_k F_k (x) x_k / V = sigma exactly: the mean stress of the enclosed sample in
// static equilibrium (Love-Weber, e.g. Christoffersen et al. 1981) is the applied one, whatever
// the shape of the surface. A grain may be the vertex of several facets and, in 3D, of several
// bins (cube_sphere.h fills an empty bin with a neighbour's grain): its load is the sum.
// In 3D the fix scales the loads by V_s / V (smooth_volume below), so that their mean stress over
// the volume V_s of the smooth surface through the boundary grains is sigma: the net force and
// torque stay zero.
// Sign convention of LIGGGHTS: compression is negative.
#ifndef BPLBM_STRESS_BOUNDARY_H
#define BPLBM_STRESS_BOUNDARY_H

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <string>
#include <vector>

namespace bplbm::stress {

constexpr double kPi = 3.14159265358979323846;

struct Vec3 {
  double x = 0.0, y = 0.0, z = 0.0;
};
inline Vec3 operator+(const Vec3& a, const Vec3& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
inline Vec3 operator-(const Vec3& a, const Vec3& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
inline Vec3 operator*(double s, const Vec3& a) {
  return {s * a.x, s * a.y, s * a.z};
}
inline double dot(const Vec3& a, const Vec3& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double norm(const Vec3& a) {
  return std::sqrt(dot(a, a));
}

// A symmetric stress tensor in LIGGGHTS's component order (2D: zz = xz = yz = 0).
struct Stress {
  double xx = 0.0, yy = 0.0, zz = 0.0, xy = 0.0, xz = 0.0, yz = 0.0;
};
inline Vec3 operator*(const Stress& s, const Vec3& n) {
  return {s.xx * n.x + s.xy * n.y + s.xz * n.z, s.xy * n.x + s.yy * n.y + s.yz * n.z,
          s.xz * n.x + s.yz * n.y + s.zz * n.z};
}
inline Stress operator*(double f, const Stress& s) {
  return {f * s.xx, f * s.yy, f * s.zz, f * s.xy, f * s.xz, f * s.yz};
}

// 2D: sigma = R(theta) diag(s1, s2) R(theta)^T: principal stress s1 along the direction at angle
// theta (radians, from x), s2 perpendicular to it.
inline Stress from_principal(double s1, double s2, double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  Stress t;
  t.xx = s1 * c * c + s2 * s * s;
  t.yy = s1 * s * s + s2 * c * c;
  t.xy = (s1 - s2) * s * c;
  return t;
}

// Largest |cos| between the two principal directions given in 3D that is taken as orthogonal
// (0.06 degrees: directions written with 3-4 decimals); the second is then made exactly
// orthogonal to the first.
constexpr double kOrthogonalityTolerance = 1.0e-3;

// 3D: sigma = s1 e1 (x) e1 + s2 e2 (x) e2 + s3 e3 (x) e3, e1 = d1 / |d1|, e2 = d2 / |d2| (made
// exactly orthogonal to e1), e3 = e1 x e2. Returns "" or what is wrong with d1, d2 (zero, or not
// orthogonal within kOrthogonalityTolerance); sigma is set only when "" is returned.
inline std::string from_principal(double s1, double s2, double s3, const Vec3& d1, const Vec3& d2,
                                  Stress& sigma) {
  const double l1 = norm(d1), l2 = norm(d2);
  if (!(l1 > 0.0)) return "the direction of S1 is zero";
  if (!(l2 > 0.0)) return "the direction of S2 is zero";
  const Vec3 e1 = (1.0 / l1) * d1;
  const double c = dot(e1, d2) / l2;
  if (std::fabs(c) > kOrthogonalityTolerance) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "the directions of S1 and S2 are not orthogonal (angle %.4g degrees, not 90)",
                  std::acos(c) * 180.0 / kPi);
    return text;
  }
  const Vec3 g = d2 - dot(e1, d2) * e1, e2 = (1.0 / norm(g)) * g, e3 = cross(e1, e2);
  const auto part = [](double s, const Vec3& e, Stress& t) {
    t.xx += s * e.x * e.x;
    t.yy += s * e.y * e.y;
    t.zz += s * e.z * e.z;
    t.xy += s * e.x * e.y;
    t.xz += s * e.x * e.z;
    t.yz += s * e.y * e.z;
  };
  sigma = Stress{};
  part(s1, e1, sigma);
  part(s2, e2, sigma);
  part(s3, e3, sigma);
  return "";
}

// A facet of the boundary surface: vertex indices, counter-clockwise seen from outside; in 2D an
// edge (v[2] unused).
struct Facet {
  int v[3] = {0, 0, 0};
};

// The closed polygon through n points listed counter-clockwise: its edges (k, k + 1 mod n).
inline std::vector<Facet> ring_facets(int n) {
  std::vector<Facet> edges(n);
  for (int k = 0; k < n; ++k) edges[k] = Facet{{k, (k + 1) % n, 0}};
  return edges;
}

// Outward area vector of facet f (see the file comment; 2D: times the thickness).
inline Vec3 area_vector(const Facet& f, const std::vector<Vec3>& x, int dimension,
                        double thickness) {
  const Vec3 &a = x[f.v[0]], &b = x[f.v[1]];
  if (dimension == 2) return {thickness * (b.y - a.y), -thickness * (b.x - a.x), 0.0};
  return 0.5 * cross(b - a, x[f.v[2]] - a);
}

// Volume enclosed by the facets (2D: area times thickness), sum_f N_f . c_f / D (divergence
// theorem: the shoelace formula in 2D); negative if they are oriented inwards.
inline double enclosed_volume(const std::vector<Vec3>& x, const std::vector<Facet>& facets,
                              int dimension, double thickness) {
  double sum = 0.0;
  for (const Facet& f : facets) {
    Vec3 c;
    for (int j = 0; j < dimension; ++j) c = c + x[f.v[j]];
    sum += dot(area_vector(f, x, dimension, thickness), c);
  }
  return sum / (dimension * dimension);
}

// The vertex loads F_k under the stress sigma (see the file comment).
inline void boundary_forces(const Stress& sigma, const std::vector<Vec3>& x,
                            const std::vector<Facet>& facets, int dimension, double thickness,
                            std::vector<Vec3>& force) {
  force.assign(x.size(), Vec3{});
  for (const Facet& f : facets) {
    const Vec3 share = (1.0 / dimension) * (sigma * area_vector(f, x, dimension, thickness));
    for (int j = 0; j < dimension; ++j) force[f.v[j]] = force[f.v[j]] + share;
  }
}

// Mean stress of the loads: sym(sum_k F_k (x) x_k) / volume (Love-Weber with the external forces;
// equals sigma for the loads of boundary_forces over their enclosed_volume).
inline Stress mean_stress_of_loads(const std::vector<Vec3>& x, const std::vector<Vec3>& force,
                                   double volume) {
  Stress s;
  for (std::size_t k = 0; k < x.size(); ++k) {
    const Vec3 &f = force[k], &p = x[k];
    s.xx += f.x * p.x;
    s.yy += f.y * p.y;
    s.zz += f.z * p.z;
    s.xy += 0.5 * (f.x * p.y + f.y * p.x);
    s.xz += 0.5 * (f.x * p.z + f.z * p.x);
    s.yz += 0.5 * (f.y * p.z + f.z * p.y);
  }
  return (1.0 / volume) * s;
}

// Index in [0, sectors) of the angular sector of the direction (dx, dy) (2D); sector k spans the
// angles [-pi + 2 pi k / sectors, -pi + 2 pi (k + 1) / sectors).
inline int sector_of(double dx, double dy, int sectors) {
  const int k = int(std::floor((std::atan2(dy, dx) + kPi) / (2.0 * kPi) * sectors));
  return k < 0 ? 0 : (k >= sectors ? sectors - 1 : k);
}

// Area fraction of the densest packing of equal discs, pi / (2 sqrt 3) (hexagonal; Thue 1910):
// no disc packing reaches more.
constexpr double kDensestDiscPacking = 0.90689968211710892;
// Volume fraction of the densest packing of equal spheres, pi / sqrt 18 (fcc and hcp; Kepler's
// conjecture, Hales 2005): no sphere packing reaches more.
constexpr double kDensestSpherePacking = 0.74048048969306104;

// 2D: disc area of the boundary grains (radii r_k, centred on the corners x_k of the
// counter-clockwise polygon) inside the polygon: the sector of each disc within its corner's
// interior angle theta_k = pi - (turn of the boundary at k), theta_k r_k^2 / 2 (sum theta_k =
// (n - 2) pi).
inline double boundary_disc_area_inside(const std::vector<Vec3>& x, const std::vector<double>& r) {
  const std::size_t n = x.size();
  double area = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3 a = x[k] - x[(k + n - 1) % n], b = x[(k + 1) % n] - x[k];
    const double turn = std::atan2(a.x * b.y - a.y * b.x, a.x * b.x + a.y * b.y);
    area += 0.5 * (kPi - turn) * r[k] * r[k];
  }
  return area;
}

// 3D: the fraction of a ball of radius r whose centre lies at the distance h inside a plane (h < 0:
// outside) that is on the inner side: 1 - (r - h)^2 (2 r + h) / (4 r^3) (the spherical cap of
// height r - h cut off), 0 for h <= -r, 1 for h >= r.
inline double ball_fraction_inside(double h, double r) {
  if (h <= -r) return 0.0;
  if (h >= r) return 1.0;
  return 1.0 - (r - h) * (r - h) * (2.0 * r + h) / (4.0 * r * r * r);
}

// Solid angle of the triangle (a, b, c) seen from p, positive when its vertices run
// counter-clockwise seen from p's other side (van Oosterom & Strackee 1983).
inline double solid_angle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 u = a - p, v = b - p, w = c - p;
  const double lu = norm(u), lv = norm(v), lw = norm(w);
  return 2.0 * std::atan2(dot(u, cross(v, w)),
                          lu * lv * lw + dot(u, v) * lw + dot(u, w) * lv + dot(v, w) * lu);
}

// 3D: the fraction of a small ball about the grain `grain`, a vertex of the closed triangulated
// surface (vertex k belongs to grain grain_of[k]), that lies inside the surface: its generalised
// winding number, the solid angle of the triangles not through that grain over 4 pi (Jacobson et
// al. 2013); the interior solid angle of the surface at its vertex over 4 pi.
inline double vertex_inside_fraction(const Vec3& p, int grain, const std::vector<Vec3>& x,
                                     const std::vector<int>& grain_of,
                                     const std::vector<Facet>& triangles) {
  double omega = 0.0;
  for (const Facet& t : triangles) {
    if (grain_of[t.v[0]] == grain || grain_of[t.v[1]] == grain || grain_of[t.v[2]] == grain)
      continue;
    omega += solid_angle(p, x[t.v[0]], x[t.v[1]], x[t.v[2]]);
  }
  return omega / (4.0 * kPi);
}

// 3D: the volume inside the surface through the vertices x (star-shaped about the centre c) with
// each flat triangle replaced by the patch over its solid angle Omega_T (seen from c) at the mean
// cube of its vertices' distances from c: sum_T Omega_T (r_a^3 + r_b^3 + r_c^3) / 9 (exact for
// vertices on a sphere). The grains of the outer layer between the boundary grains fill the
// sample out to about this surface, beyond the flat triangles, which cut chords (about 5% of the
// volume of a ball of 1500 grains on 216 bins).
inline double smooth_volume(const Vec3& c, const std::vector<Vec3>& x,
                            const std::vector<Facet>& triangles) {
  double volume = 0.0;
  for (const Facet& t : triangles) {
    double cubes = 0.0;
    for (int j = 0; j < 3; ++j) {
      const double r = norm(x[t.v[j]] - c);
      cubes += r * r * r;
    }
    volume += solid_angle(c, x[t.v[0]], x[t.v[1]], x[t.v[2]]) * cubes / 9.0;
  }
  return volume;
}

// Linear ramp factor min(1, t / t_ramp) (1 when t_ramp <= 0).
inline double ramp_factor(double t, double t_ramp) {
  return t_ramp > 0.0 && t < t_ramp ? (t > 0.0 ? t / t_ramp : 0.0) : 1.0;
}

}  // namespace bplbm::stress

#endif
