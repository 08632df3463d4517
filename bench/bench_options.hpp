// Command line of the study benchmarks (accuracy_vs_time, stability):
//   NAME [--quick] [--out DIR] [--threads T]
// --quick: the small sizes; --out: where the CSV goes (created if missing, default "."),
// --threads: OpenMP threads (default 1, so that timings compare on a shared machine).
#ifndef BPLBM_BENCH_OPTIONS_HPP
#define BPLBM_BENCH_OPTIONS_HPP

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace bplbm {

struct BenchOptions {
  bool quick = false;
  std::string out = ".";
  int threads = 1;

  // Parses argv; prints the usage and exits with status 2 on an unknown or incomplete option.
  static BenchOptions parse(int argc, char** argv) {
    BenchOptions o;
    auto usage = [&](const std::string& why) {
      std::fprintf(stderr, "%s: %s\nusage: %s [--quick] [--out DIR] [--threads T]\n", argv[0],
                   why.c_str(), argv[0]);
      std::exit(2);
    };
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      const bool has_value = i + 1 < argc;
      if (a == "--quick") {
        o.quick = true;
      } else if (a == "--out" && has_value) {
        o.out = argv[++i];
      } else if (a == "--threads" && has_value) {
        o.threads = std::atoi(argv[++i]);
        if (o.threads < 1) usage("--threads must be >= 1, got " + std::string(argv[i]));
      } else {
        usage("unknown or incomplete option '" + a + "'");
      }
    }
    std::filesystem::create_directories(o.out);
#ifdef _OPENMP
    omp_set_num_threads(o.threads);
#endif
    return o;
  }
};

}  // namespace bplbm

#endif
