// OpenMP parallel regions that cost nothing where a sweep is too small for threads.
#ifndef LBM_PARALLEL_HPP
#define LBM_PARALLEL_HPP

#ifdef _OPENMP
#include <omp.h>
#endif

namespace lbm {

// Runs body() on every thread of an OpenMP parallel region when `worth_threads` and more than one
// thread is allowed, else on the calling thread alone; the OpenMP `for` constructs inside body()
// share their loops out in the region and run whole on the one thread outside it. A region with a
// false `if` clause would still set up a team (~1.5 us here, a system call included: the five per
// step of a 512 x 24 D2Q9 block were half its run time), and so does a region of one thread.
template <class F>
inline void parallel_region(bool worth_threads, F&& body) {
#ifdef _OPENMP
  if (worth_threads && omp_get_max_threads() > 1) {
#pragma omp parallel
    body();
    return;
  }
#endif
  (void)worth_threads;
  body();
}

}  // namespace lbm

#endif
