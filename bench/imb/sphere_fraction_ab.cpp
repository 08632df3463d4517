// One-process A/B of two versions of lbm::imb::sphere_cell_fraction
// (bench/imb/sphere_fraction_ab.sh builds it): compiled once per version with SPHERE_AB_VARIANT set
// (the version's namespace `lbm` renamed to it, so both live in one binary) and once as the
// harness. The harness times both over the partial cells of 64 spheres of radius 4 at random
// sub-cell offsets in ABBA pairs (before, after, after, before) on the thread's CPU time and prints
// the time per partial cell, the median ratio before/after with its extremes, and the difference of
// the sums of the fractions.
#include <array>
#include <vector>

#ifdef SPHERE_AB_VARIANT
#define lbm SPHERE_AB_VARIANT
#include "lbm/imb/solid_fraction.hpp"
#undef lbm
#define SPHERE_AB_CAT2(a, b) a##b
#define SPHERE_AB_CAT(a, b) SPHERE_AB_CAT2(a, b)
double SPHERE_AB_CAT(SPHERE_AB_VARIANT, _sum)(const std::vector<std::array<double, 3>>& lo,
                                              double r) {
  double sum = 0.0;
  for (const auto& cell : lo) sum += SPHERE_AB_VARIANT::imb::sphere_cell_fraction(cell, r);
  return sum;
}
#else
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <random>

double before_sum(const std::vector<std::array<double, 3>>& lo, double r);
double after_sum(const std::vector<std::array<double, 3>>& lo, double r);

namespace {
double cpu_seconds() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}
}  // namespace

int main(int argc, char** argv) {
  const int pairs = argc > 1 ? std::atoi(argv[1]) : 7;
  if (pairs < 1) {
    std::fprintf(stderr, "sphere_fraction_ab: pairs must be >= 1\n");
    return 1;
  }
  constexpr double r = 4.0;
  constexpr int spheres = 64;
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<std::array<double, 3>> lo;  // partial cells, relative to their sphere's centre
  for (int s = 0; s < spheres; ++s) {
    const double c[3] = {unit(rng), unit(rng), unit(rng)};
    for (int k = -6; k <= 6; ++k)
      for (int j = -6; j <= 6; ++j)
        for (int i = -6; i <= 6; ++i) {
          const std::array<double, 3> l{i - c[0] - 0.5, j - c[1] - 0.5, k - c[2] - 0.5};
          double near2 = 0.0, far2 = 0.0;
          for (double x : l) {
            const double n = std::max({x, -x - 1.0, 0.0}), f = std::max(-x, x + 1.0);
            near2 += n * n;
            far2 += f * f;
          }
          if (near2 < r * r && far2 > r * r) lo.push_back(l);
        }
  }
  const double cells = double(lo.size());
  double sum_before = before_sum(lo, r), sum_after = after_sum(lo, r);
  const double difference = sum_after - sum_before;
  std::vector<double> ratios;
  double t_before = 0.0, t_after = 0.0;
  for (int p = 0; p < pairs; ++p) {
    double t0 = cpu_seconds();
    sum_before += before_sum(lo, r);
    const double a0 = cpu_seconds() - t0;
    t0 = cpu_seconds();
    sum_after += after_sum(lo, r) + after_sum(lo, r);
    const double b = cpu_seconds() - t0;
    t0 = cpu_seconds();
    sum_before += before_sum(lo, r);
    const double a1 = cpu_seconds() - t0;
    ratios.push_back((a0 + a1) / b);
    t_before += 0.5 * (a0 + a1) / pairs;
    t_after += 0.5 * b / pairs;
  }
  std::sort(ratios.begin(), ratios.end());
  std::printf("partial cells %zu (%.1f per sphere of r = 4); sum after - before %.3g (of %.6g)\n",
              lo.size(), cells / spheres, difference, sum_before / (2 * pairs + 1));
  std::printf(
      "ns per partial cell: before %.0f, after %.0f; before/after median %.2f (%.2f..%.2f,"
      " %d ABBA pairs, thread CPU time)\n",
      1e9 * t_before / cells, 1e9 * t_after / cells, ratios[ratios.size() / 2], ratios.front(),
      ratios.back(), pairs);
  return sum_after > 0.0 ? 0 : 1;
}
#endif
