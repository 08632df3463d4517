// The kernel_ab.sh harness: runs the variants' sweeps alternated in one process, on one thread,
// timed by the thread's CPU time. Per round, variant and feature: B V V B (BGK and the feature's
// steps, each timed); `cost_vs_bgk` = median over the rounds of V's time over B's, minus 1;
// `mlups` = the best round. One JSON line per case, variant and feature (bgk included).
#include <time.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include "json_line.hpp"

#define KERNEL_AB_DECLARE(name)  \
  extern "C" void name##_init(); \
  extern "C" void name##_steps(int, int, int);
KERNEL_AB_DECLARATIONS

namespace {

struct Variant {
  const char* name;
  void (*init)();
  void (*steps)(int, int, int);
};

double thread_seconds() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

double timed(const Variant& v, int lattice_case, int feature, int n) {
  const double t0 = thread_seconds();
  v.steps(lattice_case, feature, n);
  return thread_seconds() - t0;
}

const char* const feature_names[] = {"bgk",       "bgk_force", "bgk_les",      "trt",
                                     "trt_force", "trt_les",   "trt_les_force"};

}  // namespace

int main(int argc, char** argv) {
  const std::vector<Variant> variants = {KERNEL_AB_VARIANTS};
  const int rounds = argc > 1 ? std::atoi(argv[1]) : 9;
  std::vector<int> features;  // argv[2]: feature indices, e.g. "25"
  for (const char* c = argc > 2 ? argv[2] : "25"; *c; ++c) features.push_back(*c - '0');
  struct LatticeCase {
    const char* name;
    double cells;
    int steps;  // per timed segment
  };
  const LatticeCase cases[] = {{"D2Q9_1024x1024", 1024.0 * 1024, 2},
                               {"D3Q19_128x16x16_cached", 128.0 * 16 * 16, 20},
                               {"D3Q19_128x128x128", 128.0 * 128 * 128, 1}};
  for (const Variant& v : variants) v.init();
  for (int c = 0; c < 3; ++c) {
    const std::size_t nv = variants.size();
    std::vector<double> best_bgk(nv, 1e30);
    std::vector<std::vector<double>> best(nv, std::vector<double>(7, 1e30));
    std::vector<std::vector<std::vector<double>>> cost(nv, std::vector<std::vector<double>>(7));
    for (const Variant& v : variants)  // warm-up: page faults, caches
      for (int f : features) timed(v, c, f, cases[c].steps);
    for (int r = 0; r < rounds; ++r)
      for (std::size_t i = 0; i < nv; ++i)
        for (int f : features) {
          const double b1 = timed(variants[i], c, 0, cases[c].steps);
          const double v1 = timed(variants[i], c, f, cases[c].steps);
          const double v2 = timed(variants[i], c, f, cases[c].steps);
          const double b2 = timed(variants[i], c, 0, cases[c].steps);
          best_bgk[i] = std::min({best_bgk[i], b1, b2});
          best[i][f] = std::min({best[i][f], v1, v2});
          cost[i][f].push_back((v1 + v2) / (b1 + b2) - 1);
        }
    for (std::size_t i = 0; i < nv; ++i) {
      const double updates = cases[c].cells * cases[c].steps * 1e-6;
      bplbm::JsonLine()
          .add("case", std::string("kernel_ab_") + cases[c].name)
          .add("variant", variants[i].name)
          .add("feature", "bgk")
          .add("mlups", updates / best_bgk[i])
          .emit();
      for (int f : features) {
        std::vector<double>& x = cost[i][f];
        std::sort(x.begin(), x.end());
        bplbm::JsonLine()
            .add("case", std::string("kernel_ab_") + cases[c].name)
            .add("variant", variants[i].name)
            .add("feature", feature_names[f])
            .add("mlups", updates / best[i][f])
            .add("cost_vs_bgk", x[x.size() / 2])
            .add("cost_min", x.front())
            .add("cost_max", x.back())
            .add("rounds", rounds)
            .emit();
      }
    }
  }
}
