// Memory-bandwidth probe and LBM kernel benchmark, one run, one JSON line per case.
//
//   lbm_roofline [--quick] [--threads N] [--probe-mib N]
//
// 1. Probe (STREAM-like, bytes counted as in STREAM): copy, triad, triad with non-temporal
//    stores, in-place update; on 1 thread and on all threads; best of several repetitions.
//    Arrays of 512 MiB each (`--probe-mib`): the probe must measure memory, not the last-level
//    cache; arrays of 128 MiB and less still read faster (BENCHMARKS.md, History), so a smaller
//    probe inflates the roofline of a lattice that does not fit in the caches.
//    Probe and cases run in interleaved rounds (12; 4 with --quick); in a round each variant's
//    steps alternate with BGK steps (B V V B). `mlups` and the probe are the best round;
//    `cost_vs_bgk` the median over rounds of the variant's step time over BGK's alongside
//    (with cost_min / cost_max). One thread is timed by its CPU
//    time (a shared machine's time-sharing does not count), more by wall.
// 2. LBM: full time steps of a periodic box (ghost fill + fused collide-stream), D2Q9 1024^2
//    and D3Q19 128^3, double and float, BGK / TRT with LES and forcing on or off, on 1 thread
//    (and the BGK cases on all threads), and the D3Q19 double BGK sweep alone on a
//    cache-resident block (`_cached`: the core's own limit). Roofline = best probe bandwidth at the
//    same thread count / (2 Q sizeof(real)) bytes per update, the least traffic of any propagation
//    scheme.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <memory>
#include <string>
#include <vector>

#if defined(__SSE2__)
#include <immintrin.h>
#endif
#ifdef _OPENMP
#include <omp.h>
#endif

#include "json_line.hpp"
#include "lbm/lbm.hpp"

namespace {

// Single-thread cases are timed by the CPU time of the calling thread, so that time-sharing on
// a loaded machine does not count; threaded cases by the wall clock.
struct Timer {
  bool thread_cpu;
  double now() const {
    if (thread_cpu) {
      timespec t;
      clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
      return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
    }
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
  }
  const char* name() const { return thread_cpu ? "thread_cpu" : "wall"; }
};

int max_threads() {
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

void set_threads(int n) {
#ifdef _OPENMP
  omp_set_num_threads(n);
#else
  (void)n;
#endif
}

// --- bandwidth probe -------------------------------------------------------------------------

struct Probe {
  std::string name;
  double bytes_per_element;
  void (*kernel)(double* a, double* b, double* c, long n);
};

void copy_kernel(double* a, double* b, double*, long n) {
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) a[i] = b[i];
}

void triad_kernel(double* a, double* b, double* c, long n) {
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) a[i] = b[i] + 3.0 * c[i];
}

void nt_triad_kernel(double* a, double* b, double* c, long n) {
#if defined(__AVX512F__)
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; i += 8)
    _mm512_stream_pd(
        a + i, _mm512_fmadd_pd(_mm512_set1_pd(3.0), _mm512_load_pd(c + i), _mm512_load_pd(b + i)));
  _mm_sfence();
#elif defined(__AVX__)
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; i += 4)
    _mm256_stream_pd(a + i,
                     _mm256_add_pd(_mm256_load_pd(b + i),
                                   _mm256_mul_pd(_mm256_set1_pd(3.0), _mm256_load_pd(c + i))));
  _mm_sfence();
#else
  triad_kernel(a, b, c, n);
#endif
}

void update_kernel(double* a, double*, double*, long n) {
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) a[i] = 1.0000001 * a[i];
}

struct Bandwidth {
  double best_gbs = 0;
  std::string best_probe;
};

// Best bandwidth per probe kernel over all calls (the probe runs between benchmark rounds).
class BandwidthProbe {
 public:
  explicit BandwidthProbe(long mib) : n_(mib << 17) {
    a_ = alloc();
    b_ = alloc();
    c_ = alloc();
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n_; ++i) a_[i] = b_[i] = c_[i] = 1.0;
  }

  void round(int repetitions, const Timer& timer) {
    for (std::size_t p = 0; p < probes_.size(); ++p)
      for (int r = 0; r < repetitions; ++r) {
        const double t0 = timer.now();
        probes_[p].kernel(a_.get(), b_.get(), c_.get(), n_);
        best_[p] = std::max(best_[p], probes_[p].bytes_per_element * n_ / (timer.now() - t0) / 1e9);
      }
  }

  Bandwidth emit(int threads, const Timer& timer) const {
    Bandwidth result;
    for (std::size_t p = 0; p < probes_.size(); ++p) {
      bplbm::JsonLine()
          .add("case", "bandwidth_" + probes_[p].name)
          .add("threads", threads)
          .add("clock", timer.name())
          .add("gbs", best_[p])
          .add("array_mib", int(n_ * sizeof(double) >> 20))
          .emit();
      if (best_[p] > result.best_gbs) result = {best_[p], probes_[p].name};
    }
    return result;
  }

 private:
  using Array = std::unique_ptr<double[], lbm::detail::AlignedFree>;
  Array alloc() const {
    const std::size_t bytes = sizeof(double) * std::size_t(n_);
    return Array(static_cast<double*>(lbm::detail::allocate_bytes(bytes)),
                 lbm::detail::AlignedFree{bytes});
  }
  long n_;
  Array a_, b_, c_;
  std::vector<Probe> probes_{{"copy", 16, copy_kernel},
                             {"triad", 24, triad_kernel},
                             {"nt_triad", 24, nt_triad_kernel},
                             {"inplace_update", 16, update_kernel}};
  std::vector<double> best_ = std::vector<double>(4, 0.0);
};

// --- LBM kernel ------------------------------------------------------------------------------

struct Variant {
  const char* name;
  lbm::CollisionModel model;
  bool les, forcing;
};

const Variant variants[] = {
    {"bgk", lbm::CollisionModel::bgk, false, false},
    {"bgk_force", lbm::CollisionModel::bgk, false, true},
    {"bgk_les", lbm::CollisionModel::bgk, true, false},
    {"trt", lbm::CollisionModel::trt, false, false},
    {"trt_force", lbm::CollisionModel::trt, false, true},
    {"trt_les", lbm::CollisionModel::trt, true, false},
    {"trt_les_force", lbm::CollisionModel::trt, true, true},
};

// One lattice and real type: a periodic block shared by all variants; each variant's kernel is
// the one the Solver would pick (dispatch_features). A timed run is full steps: ghost fill (y and
// z; x too where the x seam has not been swept) + collide-stream + swap, as Solver::step for a
// periodic box.
template <class L, class T>
class LatticeBench {
 public:
  using Kernel = void (*)(lbm::Block<L, T>&, const lbm::RowSpans&, const lbm::Relaxation<T>&);

  // `suffix` ends the case keys; `ghost_fill` = false times the collide-stream sweep alone.
  LatticeBench(const lbm::Extent& n, const char* real, bool only_bgk, const char* suffix = "",
               bool ghost_fill = true)
      : n_(n),
        real_(real),
        suffix_(suffix),
        ghost_fill_(ghost_fill),
        block_(n),
        fill_({true, true, true}, lbm::GhostPopulations::crossing) {
    if (ghost_fill_) seam_.configure({true, true, true}, lbm::GhostPopulations::crossing);
    spans_.build(block_);
    seam_.build(block_, spans_);
    for (const Variant& v : variants) {
      if (only_bgk && std::strcmp(v.name, "bgk") != 0) continue;
      lbm::FluidConfig c;
      c.tau = 0.6;
      c.collision = v.model;
      c.smagorinsky = v.les ? 0.1 : 0.0;
      if (v.forcing) c.force = {1e-6, 0, 0};
      Case k{&v, nullptr, {}, {}, {}};
      lbm::dispatch_features(c,
                             [&](auto f) { k.kernel = &lbm::collide_stream<L, decltype(f), T>; });
      k.relaxation.tau = T(c.tau);
      k.relaxation.smagorinsky = T(c.smagorinsky);
      for (int a = 0; a < 3; ++a) k.relaxation.force[a] = T(c.force[a]);
      cases_.push_back(k);
    }
    // A smooth shear flow near equilibrium.
    for (int z = 0; z < n[2]; ++z)
      for (int y = 0; y < n[1]; ++y)
        for (int x = 0; x < n[0]; ++x) {
          const T u[3] = {T(0.01 * std::sin(0.05 * y)), T(0.01 * std::cos(0.05 * x)), T(0)};
          T eq[L::Q];
          lbm::cell::equilibrium<L>(T(1), u, eq);
          for (int q = 0; q < L::Q; ++q) block_.src(q)[block_.index(x, y, z)] = eq[q];
        }
  }

  // One round. Each variant runs for about `seconds` in steps alternated with BGK steps as
  // B V V B (both kernels get local and shift steps alike), timed step by step: its cost is
  // the ratio of its summed step times to BGK's in the same window, so that a drift of the
  // machine's speed slower than a few steps cancels. BGK alone (threaded runs): plain steps.
  void round(double seconds, const Timer& timer) {
    Case& bgk = cases_.front();
    const double cells = double(n_[0]) * n_[1] * n_[2];
    auto timed_step = [&](const Case& k) {
      const double t0 = timer.now();
      step(k);
      return timer.now() - t0;
    };
    if (cases_.size() == 1) {
      step(bgk);  // warm-up
      double t = 0;
      long steps = 0;
      do {
        t += timed_step(bgk);
        ++steps;
      } while (t < seconds);
      bgk.mlups.push_back(cells * steps / t / 1e6);
      return;
    }
    double t_bgk_round = 0;
    long bgk_steps = 0;
    for (std::size_t c = 1; c < cases_.size(); ++c) {
      Case& k = cases_[c];
      step(k);  // warm-up
      double t_bgk = 0, t_k = 0;
      long groups = 0;
      do {
        t_bgk += timed_step(bgk);
        t_k += timed_step(k);
        t_k += timed_step(k);
        t_bgk += timed_step(bgk);
        ++groups;
      } while (t_bgk + t_k < seconds);
      k.mlups.push_back(cells * 2 * groups / t_k / 1e6);
      k.costs.push_back(t_k / t_bgk - 1);
      t_bgk_round += t_bgk;
      bgk_steps += 2 * groups;
    }
    bgk.mlups.push_back(cells * bgk_steps / t_bgk_round / 1e6);  // one rate per round, too
  }

  // mlups: the best round (against the best probe: both near the machine's quiet speed);
  // cost_vs_bgk: the median over rounds of the variant's cost against the BGK steps alternated
  // with it, with the smallest and largest.
  void emit(int threads, const Bandwidth& bw, const Timer& timer) const {
    const double bytes = 2.0 * L::Q * sizeof(T);
    const double roofline = bw.best_gbs * 1e9 / bytes / 1e6;
    for (const Case& k : cases_) {
      std::string key =
          std::string("roofline_") + L::name + "_" + real_ + "_" + k.variant->name + suffix_;
      if (threads > 1) key += "_threads";
      std::vector<double> costs = k.costs;
      if (costs.empty()) costs.push_back(0);  // BGK itself
      std::sort(costs.begin(), costs.end());
      const std::size_t m = costs.size();
      const double median = m % 2 ? costs[m / 2] : 0.5 * (costs[m / 2 - 1] + costs[m / 2]);
      const double best = *std::max_element(k.mlups.begin(), k.mlups.end());
      bplbm::JsonLine()
          .add("case", key)
          .add("mlups", best)
          .add("roofline_mlups", roofline)
          .add("fraction", best / roofline)
          .add("bandwidth_gbs", best * bytes / 1e3)
          .add("bytes_per_update", int(bytes))
          .add("probe_gbs", bw.best_gbs)
          .add("probe", bw.best_probe)
          .add("cost_vs_bgk", median)
          .add("cost_min", costs.front())
          .add("cost_max", costs.back())
          .add("rounds", int(k.mlups.size()))
          .add("threads", threads)
          .add("clock", timer.name())
          .add("size",
               std::to_string(n_[0]) + "x" + std::to_string(n_[1]) + "x" + std::to_string(n_[2]))
          .emit();
    }
  }

 private:
  struct Case {
    const Variant* variant;
    Kernel kernel;
    lbm::Relaxation<T> relaxation;
    std::vector<double> mlups;  // per round
    std::vector<double> costs;  // per round: summed step time over BGK's alongside, minus 1
  };

  // As Solver::step for a periodic box: the sweep handles the x seam, so the fill leaves x out
  // in a shift step and in a local step after one.
  void step(const Case& k) {
    if (ghost_fill_) seam_.fill(block_, fill_);
    k.kernel(block_, spans_, k.relaxation);
    seam_.end_step(block_);
    block_.swap();
  }

  lbm::Extent n_;
  const char* real_;
  const char* suffix_;
  bool ghost_fill_;
  lbm::Block<L, T> block_;
  lbm::PeriodicGhostFill<L, T> fill_;
  lbm::XSeam<L, T> seam_;
  lbm::RowSpans spans_;
  std::vector<Case> cases_;
};

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  int all = max_threads();
  long probe_mib = 512;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0) {
      quick = true;
    } else if (std::strcmp(argv[i], "--probe-mib") == 0 && i + 1 < argc) {
      probe_mib = std::atol(argv[++i]);
      if (probe_mib < 1 || probe_mib > 8192) {
        std::fprintf(stderr, "lbm_roofline: --probe-mib %s must be in [1, 8192]\n", argv[i]);
        return 2;
      }
    } else if (std::strcmp(argv[i], "--threads") == 0 && i + 1 < argc) {
      all = std::atoi(argv[++i]);
      if (all < 1) {
        std::fprintf(stderr, "lbm_roofline: --threads %s must be >= 1\n", argv[i]);
        return 2;
      }
    } else {
      std::fprintf(stderr, "usage: lbm_roofline [--quick] [--threads N] [--probe-mib N]\n");
      return 2;
    }
  }
  // Rounds interleave the probe and every case, so bandwidth drift on a shared machine hits
  // them alike; many short rounds, since a slow spell lasts seconds here.
  const int rounds = quick ? 4 : 12;
  const double seconds = quick ? 0.08 : 0.25;
  const int probe_repetitions = 2;
  std::vector<int> thread_counts{1};
  if (all > 1) thread_counts.push_back(all);
  for (int t : thread_counts) {
    set_threads(t);
    const Timer timer{t == 1};
    const bool only_bgk = t > 1;  // threaded runs: scaling of the plain kernel only
    BandwidthProbe probe(probe_mib);
    LatticeBench<lbm::D2Q9, double> d2_double({1024, 1024, 1}, "double", only_bgk);
    LatticeBench<lbm::D2Q9, float> d2_float({1024, 1024, 1}, "float", only_bgk);
    LatticeBench<lbm::D3Q19, double> d3_double({128, 128, 128}, "double", only_bgk);
    LatticeBench<lbm::D3Q19, float> d3_float({128, 128, 128}, "float", only_bgk);
    // The D3Q19 BGK sweep alone on a block that stays in the caches (128 x 16 x 16, 5 MB):
    // what the core can do at any bandwidth. Below 0.8 of the DRAM roofline, no change of the
    // memory traffic alone reaches the target.
    LatticeBench<lbm::D3Q19, double> d3_cached({128, 16, 16}, "double", true, "_cached", false);
    for (int r = 0; r < rounds; ++r) {
      probe.round(probe_repetitions, timer);
      d2_double.round(seconds, timer);
      d2_float.round(seconds, timer);
      d3_double.round(seconds, timer);
      d3_float.round(seconds, timer);
      if (t == 1) d3_cached.round(seconds, timer);
    }
    probe.round(probe_repetitions, timer);
    const Bandwidth bw = probe.emit(t, timer);
    d2_double.emit(t, bw, timer);
    d2_float.emit(t, bw, timer);
    d3_double.emit(t, bw, timer);
    d3_float.emit(t, bw, timer);
    if (t == 1) d3_cached.emit(t, bw, timer);
  }
  return 0;
}
