// One variant of the lbm headers for kernel_ab.sh, compiled once per variant with
//   -DVARIANT=<name> -I<variant include dir> -I<project include dir>
// The namespace `lbm` is renamed to VARIANT, so that several versions of the same templates
// link into one harness (the headers used here are header-only). Each variant owns its own
// lattices; the harness alternates the variants' steps, so the machine's state (a shared core
// whose speed moves within minutes) affects them alike.
#define lbm VARIANT
#include <cmath>

#include "lbm/lbm.hpp"
#undef lbm

namespace {

template <class L>
struct Case {
  VARIANT::Block<L, double> block;
  VARIANT::RowSpans spans;

  Case(int nx, int ny, int nz) : block({nx, ny, nz}) {
    spans.build(block);
    for (int z = 0; z < nz; ++z)
      for (int y = 0; y < ny; ++y)
        for (int x = 0; x < nx; ++x) {  // a sheared velocity field, so that LES has a strain
          const double u[3] = {0.01 * std::sin(0.05 * y), 0.01 * std::cos(0.05 * x), 0};
          double feq[L::Q];
          VARIANT::cell::equilibrium<L>(1.0, u, feq);
          for (int q = 0; q < L::Q; ++q) block.src(q)[block.index(x, y, z)] = feq[q];
        }
  }

  template <VARIANT::CollisionModel M, bool Les, bool Forcing>
  void steps(int n) {
    VARIANT::Relaxation<double> p;
    p.tau = 0.6;
    p.smagorinsky = 0.1;
    if (Forcing) p.force[0] = 1e-6;
    for (int i = 0; i < n; ++i) {
      VARIANT::collide_stream<L, VARIANT::Features<M, Les, Forcing>, double>(block, spans, p);
      block.swap();
    }
  }

  // Features in the order of kernel_ab.sh's names: bgk, bgk_force, bgk_les, trt, trt_force,
  // trt_les, trt_les_force.
  void steps(int feature, int n) {
    using M = VARIANT::CollisionModel;
    switch (feature) {
      case 0:
        return steps<M::bgk, false, false>(n);
      case 1:
        return steps<M::bgk, false, true>(n);
      case 2:
        return steps<M::bgk, true, false>(n);
      case 3:
        return steps<M::trt, false, false>(n);
      case 4:
        return steps<M::trt, false, true>(n);
      case 5:
        return steps<M::trt, true, false>(n);
      default:
        return steps<M::trt, true, true>(n);
    }
  }
};

Case<VARIANT::D2Q9>* d2q9;
Case<VARIANT::D3Q19>*d3q19_cached, *d3q19;

}  // namespace

#define KERNEL_AB_CAT2(a, b) a##b
#define KERNEL_AB_CAT(a, b) KERNEL_AB_CAT2(a, b)

extern "C" void KERNEL_AB_CAT(VARIANT, _init)() {
  d2q9 = new Case<VARIANT::D2Q9>(1024, 1024, 1);
  d3q19_cached = new Case<VARIANT::D3Q19>(128, 16, 16);
  d3q19 = new Case<VARIANT::D3Q19>(128, 128, 128);
}

extern "C" void KERNEL_AB_CAT(VARIANT, _steps)(int lattice_case, int feature, int n) {
  if (lattice_case == 0)
    d2q9->steps(feature, n);
  else if (lattice_case == 1)
    d3q19_cached->steps(feature, n);
  else
    d3q19->steps(feature, n);
}
