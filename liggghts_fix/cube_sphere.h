// Direction bins on the unit sphere for the 3D boundary of fix stress/boundary, and the fixed
// closed triangulated surface whose vertices are the bins; free of LIGGGHTS.
//
// Bins: the equiangular cube-sphere of n x n cells per face of the cube [-1, 1]^3 (6 n^2 bins; a
// direction belongs to the face of its largest component, and on it to the cell of the angles
// atan(u), atan(v) of its face coordinates in n equal steps of [-pi/4, pi/4]; Ronchi et al.
// 1996); its cells differ in solid angle by a factor of at most 1.20 for n = 4, 1.25 for n = 6,
// 1.34 for n = 14 (the spherical rectangles' areas), less than sqrt 2 for any n.
// Surface: the dual of the cell grid. Every grid point of the cube's surface is a corner of 4
// cells (3 at the cube's corners); the polygon through those cells' centres, counter-clockwise
// seen from outside, is split into triangles (a fan from its first cell). The triangles form a
// closed, consistently oriented surface with a vertex per bin: 12 n^2 - 4 triangles (Euler:
// 6 n^2 vertices, 18 n^2 - 6 edges).
// Empty bins: a bin without a grain takes the grain of its neighbour (a bin sharing a triangle
// edge with it) that reaches farthest out, in rounds (fill_empty_bins), so the surface keeps its
// connectivity; the triangles at such a vertex are degenerate or shared by fewer grains, and the
// surface stays closed. In 2D (the polygon through the non-empty sectors) this is the same as
// skipping an empty sector.
#ifndef BPLBM_CUBE_SPHERE_H
#define BPLBM_CUBE_SPHERE_H

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "stress_boundary.h"

namespace bplbm::stress {

class CubeSphere {
 public:
  explicit CubeSphere(int n) : n_(n), neighbours_(6 * n * n), incident_(6 * n * n) { build(); }

  int n() const { return n_; }
  int size() const { return 6 * n_ * n_; }

  // The bin of the direction d (d = 0: the middle bin of face +x).
  int bin_of(const Vec3& d) const {
    const double c[3] = {d.x, d.y, d.z};
    int axis = 0;
    for (int a = 1; a < 3; ++a)
      if (std::fabs(c[a]) > std::fabs(c[axis])) axis = a;
    const int face = 2 * axis + (c[axis] < 0.0 ? 1 : 0);
    const double scale = c[axis] != 0.0 ? 1.0 / std::fabs(c[axis]) : 0.0;
    const Vec3 p = scale * d;
    return face * n_ * n_ + step(dot(p, u(face))) * n_ + step(dot(p, v(face)));
  }

  // Unit direction of the centre of a bin.
  Vec3 centre_direction(int bin) const {
    const int face = bin / (n_ * n_), i = bin / n_ % n_, j = bin % n_;
    const auto coordinate = [this](int k) {
      return std::tan(-0.25 * kPi + (k + 0.5) * step_angle());
    };
    const Vec3 p = normal(face) + coordinate(i) * u(face) + coordinate(j) * v(face);
    return (1.0 / norm(p)) * p;
  }

  // The triangles of the surface (vertices = bins), counter-clockwise seen from outside.
  const std::vector<Facet>& triangles() const { return triangles_; }
  // For each bin, the bins that share a triangle edge with it (ascending).
  const std::vector<std::vector<int>>& neighbours() const { return neighbours_; }
  // For each bin, the triangles with it as a vertex (indices into triangles()).
  const std::vector<std::vector<int>>& incident() const { return incident_; }

 private:
  double step_angle() const { return 0.5 * kPi / n_; }
  int step(double coordinate) const {
    const int k = int(std::floor((std::atan(coordinate) + 0.25 * kPi) / step_angle()));
    return std::clamp(k, 0, n_ - 1);
  }
  // Face f: outward normal +-e_axis (axis f / 2, minus for odd f) and tangents u, v with
  // u x v = normal.
  static Vec3 unit(int axis) {
    return {axis == 0 ? 1.0 : 0.0, axis == 1 ? 1.0 : 0.0, axis == 2 ? 1.0 : 0.0};
  }
  static Vec3 normal(int f) { return (f % 2 ? -1.0 : 1.0) * unit(f / 2); }
  static Vec3 u(int f) { return unit((f / 2 + (f % 2 ? 2 : 1)) % 3); }
  static Vec3 v(int f) { return unit((f / 2 + (f % 2 ? 1 : 2)) % 3); }

  void build() {
    // grid points in integer coordinates on the cube [-n, n]^3 (cells 2 wide) -> their cells
    std::map<std::array<long, 3>, std::vector<int>> cells_at;
    const auto integer_point = [this](int f, int a, int b) {
      const Vec3 p = double(n_) * normal(f) + double(a - n_) * u(f) + double(b - n_) * v(f);
      return std::array<long, 3>{std::lround(p.x), std::lround(p.y), std::lround(p.z)};
    };
    for (int f = 0; f < 6; ++f)
      for (int i = 0; i < n_; ++i)
        for (int j = 0; j < n_; ++j)
          for (int corner = 0; corner < 4; ++corner)
            cells_at[integer_point(f, 2 * i + 2 * (corner % 2), 2 * j + 2 * (corner / 2))]
                .push_back(f * n_ * n_ + i * n_ + j);
    for (auto& [point, cells] : cells_at) {
      // the cells counter-clockwise about the outward direction of the grid point
      const Vec3 p{double(point[0]), double(point[1]), double(point[2])}, out = (1.0 / norm(p)) * p;
      const auto offset = [&](int bin) {
        const int f = bin / (n_ * n_), i = bin / n_ % n_, j = bin % n_;
        const Vec3 q = integer_centre(f, i, j) - p;
        return q - dot(q, out) * out;
      };
      const Vec3 t1 = offset(cells[0]), t2 = cross(out, t1);
      std::vector<std::pair<double, int>> around;
      for (int bin : cells)
        around.push_back({std::atan2(dot(offset(bin), t2), dot(offset(bin), t1)), bin});
      std::sort(around.begin(), around.end());
      for (std::size_t k = 1; k + 1 < around.size(); ++k)
        triangles_.push_back(Facet{{around[0].second, around[k].second, around[k + 1].second}});
    }
    for (int k = 0; k < int(triangles_.size()); ++k)
      for (int e = 0; e < 3; ++e) incident_[triangles_[k].v[e]].push_back(k);
    for (const Facet& t : triangles_)
      for (int e = 0; e < 3; ++e) {
        neighbours_[t.v[e]].push_back(t.v[(e + 1) % 3]);
        neighbours_[t.v[(e + 1) % 3]].push_back(t.v[e]);
      }
    for (auto& list : neighbours_) {
      std::sort(list.begin(), list.end());
      list.erase(std::unique(list.begin(), list.end()), list.end());
    }
  }
  Vec3 integer_centre(int f, int i, int j) const {
    return double(n_) * normal(f) + double(2 * i + 1 - n_) * u(f) + double(2 * j + 1 - n_) * v(f);
  }

  int n_;
  std::vector<Facet> triangles_;
  std::vector<std::vector<int>> neighbours_, incident_;
};

// The outermost grain of a bin: its extent (distance of its centre from the centre plus its
// radius; < 0: the bin is empty) and ID. The layout of MPI_DOUBLE_INT (MPI_MAXLOC picks it).
struct BinGrain {
  double extent;
  int tag;
};

// Empty bins take the grain of their farthest-reaching non-empty neighbour (ties: the lower ID),
// in rounds: each round fills every empty bin next to a bin filled before the round. Bins stay
// empty only if all are.
inline void fill_empty_bins(std::vector<BinGrain>& bins,
                            const std::vector<std::vector<int>>& neighbours) {
  for (bool changed = true; changed;) {
    changed = false;
    std::vector<BinGrain> next = bins;
    for (std::size_t b = 0; b < bins.size(); ++b) {
      if (bins[b].extent >= 0.0) continue;
      for (int nb : neighbours[b]) {
        const BinGrain& c = bins[nb];
        if (c.extent < 0.0) continue;
        if (c.extent > next[b].extent || (c.extent == next[b].extent && c.tag < next[b].tag)) {
          next[b] = c;
          changed = true;
        }
      }
    }
    bins.swap(next);
  }
}

// The part of the ball (centre p, radius r) of a grain that is not a vertex inside the surface of
// `sphere`'s triangles through the vertices x about the centre c: the ball cut by the plane of the
// triangle that the ray from c through p crosses (searched among the triangles of p's bin and of
// its neighbours, then among all), ball_fraction_inside of its distance below that plane: the
// grains of the outer layer between the vertices are cut where they poke out. 1 if no triangle is
// crossed (the surface folds over that direction). (A vertex grain: vertex_inside_fraction.)
inline double grain_fraction_inside(const Vec3& p, double r, const Vec3& c,
                                    const CubeSphere& sphere, const std::vector<Vec3>& x) {
  const Vec3 d = p - c;
  const auto& triangles = sphere.triangles();
  const auto crossed = [&](int k) {  // d within the cone of triangle k from c
    const Vec3 a = x[triangles[k].v[0]] - c, b = x[triangles[k].v[1]] - c,
               e = x[triangles[k].v[2]] - c;
    return dot(d, cross(a, b)) >= 0.0 && dot(d, cross(b, e)) >= 0.0 && dot(d, cross(e, a)) >= 0.0 &&
           dot(cross(b - a, e - a), a) > 0.0;
  };
  const auto cut = [&](int k) {
    const Vec3 n = area_vector(triangles[k], x, 3, 1.0);
    return ball_fraction_inside(dot(n, x[triangles[k].v[0]] - p) / norm(n), r);
  };
  const int bin = sphere.bin_of(d);
  for (int k : sphere.incident()[bin])
    if (crossed(k)) return cut(k);
  for (int nb : sphere.neighbours()[bin])
    for (int k : sphere.incident()[nb])
      if (crossed(k)) return cut(k);
  for (int k = 0; k < int(triangles.size()); ++k)
    if (crossed(k)) return cut(k);
  return 1.0;
}

}  // namespace bplbm::stress

#endif
