// Collision physics on the Q populations of ONE cell, in lattice units (dx = dt = 1). Every
// formula of the fluid model lives here once; the vectorised bulk sweep (kernel.hpp), the
// boundary fills and other sweeps (IMB) call these inline functions.
//
// The functions are templates over the value type V of a population: the real type T for one
// cell, or a SIMD pack of T (simd.hpp) for a line of cells; parameters stay scalar T.
//
// The feature set is a compile-time policy `Features<model, les, forcing>`, chosen once per run
// from a runtime FluidConfig by `dispatch_features` (solver.hpp): nothing is tested per cell.
#ifndef LBM_COLLISION_HPP
#define LBM_COLLISION_HPP

#include "lbm/simd.hpp"

namespace lbm {

enum class CollisionModel { bgk, trt };

template <CollisionModel M, bool Les, bool Forcing>
struct Features {
  static constexpr CollisionModel model = M;
  static constexpr bool les = Les;
  static constexpr bool forcing = Forcing;
};

// Relaxation parameters of a run, lattice units.
template <class T>
struct Relaxation {
  T tau = 1;               // BGK time, or the symmetric (viscous) TRT time
  T magic = T(3) / 16;     // TRT Lambda = (tau+ - 1/2)(tau- - 1/2)
  T smagorinsky = 0;       // Smagorinsky constant Cs (used when Features::les)
  T force[3] = {0, 0, 0};  // body force density (used when Features::forcing)
};

namespace cell {

// rho = sum_q f_q, j = sum_q c_q f_q, summed over pairs (q, opp q): f_q + f_opp adds to rho,
// c_q (f_q - f_opp) to j; two partial sums per moment halve the dependency chains. j[2] = 0
// in 2D.
template <class L, class V>
LBM_INLINE void moments(const V* f, V& rho, V* j) {
  const V e = empty_sum<V>();
  V r[2] = {f[0], e}, jx[2] = {e, e}, jy[2] = {e, e}, jz[2] = {e, e};
  static_for<1, L::Q>([&](auto q) {
    constexpr int o = L::opp[q];
    if constexpr (o > q) {
      constexpr int k = (q / 2) % 2;
      const V d = f[q] - f[o];
      r[k] += f[q] + f[o];
      add_multiple<L::c[q][0]>(jx[k], d);
      add_multiple<L::c[q][1]>(jy[k], d);
      add_multiple<L::c[q][2]>(jz[k], d);
    }
  });
  rho = r[0] + r[1];
  j[0] = jx[0] + jx[1];
  j[1] = jy[0] + jy[1];
  j[2] = L::D == 3 ? jz[0] + jz[1] : V{};
}

// The momentum that defines the velocity, m = rho u = j + s F/2, with the Guo half-force shift
// (Guo, Zheng & Shi 2002, eq. 19): s = +1 for pre-collision populations, s = -1 for
// post-collision ones (the collision adds F to j). For a 2D lattice (D = 2) m[2] = 0.
template <bool Forcing, int D = 3, class V, class T>
LBM_INLINE void momentum(const V* j, const T* force, T s, V* m) {
  for (int a = 0; a < D; ++a) {
    if constexpr (Forcing)
      m[a] = j[a] + s * T(0.5) * force[a];
    else
      m[a] = j[a];
  }
  if constexpr (D == 2) m[2] = V{};
}

// Velocity u = m / rho from density and momentum (momentum() above).
template <bool Forcing, int D = 3, class V, class T>
LBM_INLINE void velocity(const V& rho, const V* j, const T* force, T s, V* u) {
  const V inv_rho = T(1) / rho;
  momentum<Forcing, D>(j, force, s, u);
  for (int a = 0; a < D; ++a) u[a] *= inv_rho;
}

// Second-order equilibrium (Qian, d'Humieres & Lallemand 1992) in moment form,
//   f_q^eq = w_q (Z + c_q c_q : S / (2 cs2^2) + c_q . V / cs2),
// Z = rho (1 - u.u / (2 cs2)), S = rho u u, V = rho u for the equilibrium of one velocity u; it
// is linear in (Z, S, V), so a weighted sum of equilibria is the equilibrium of the weighted
// moments (the IMB, solid_operator.hpp). Returned as its parts even and odd in c_q from the
// contractions ccs = c_q c_q : S and cv = c_q . V: f_q^eq = even + odd, f_opp(q)^eq = even - odd;
// the rest direction (c = 0) has no odd part: odd = 0.
template <class L, int q, class V, class T = simd::scalar_t<V>>
LBM_INLINE void equilibrium_of_moments(const V& z, const V& ccs, const V& cv, V& even, V& odd) {
  constexpr double inv_cs2 = 1.0 / L::cs2;
  if constexpr (L::opp[q] == q) {
    even = T(L::w[q]) * z;
    odd = V{};
  } else {
    even = T(L::w[q]) * z + T(L::w[q] * 0.5 * inv_cs2 * inv_cs2) * ccs;
    odd = T(L::w[q] * inv_cs2) * cv;
  }
}

// `base` = 1 - u.u/(2 cs2), shared by all directions (Z = rho base).
template <class L, class V, class T = simd::scalar_t<V>>
LBM_INLINE V equilibrium_base(const V* u) {
  V uu = u[0] * u[0] + u[1] * u[1];
  if constexpr (L::D == 3) uu += u[2] * u[2];
  return T(1) - uu * T(0.5 / L::cs2);
}

// The equilibrium of density rho and velocity u: c_q c_q : rho u u = (c_q . u) (c_q . rho u).
template <class L, int q, class V>
LBM_INLINE void equilibrium_parts(const V& rho, const V* u, const V& base, V& even, V& odd) {
  const V cu = dot<L::c[q][0], L::c[q][1], L::c[q][2]>(u);
  const V cv = rho * cu;
  equilibrium_of_moments<L, q>(rho * base, cv * cu, cv, even, odd);
}

template <class L, class V>
LBM_INLINE void equilibrium(const V& rho, const V* u, V* feq) {
  const V base = equilibrium_base<L>(u);
  static_for<0, L::Q>([&](auto q) {
    constexpr int o = L::opp[q];
    if constexpr (o >= q) {
      V even, odd;
      equilibrium_parts<L, q>(rho, u, base, even, odd);
      feq[q] = even + odd;
      if constexpr (o != q) feq[o] = even - odd;
    }
  });
}

// The rates of one relaxation: omega = 1/tau (even part) and omega_minus (odd part; = omega
// for BGK), and the Guo shifts tau - 1/2 per part (see relax). Of type T when the same for
// every cell (no LES), computed once per sweep; of the pack type per pack with LES.
template <class R>
struct Rates {
  R omega, omega_minus, shift_even, shift_odd;
};

// The rates of the relaxation time tau = (tau0 + root) / 2, tau0 = p.tau: root = tau0 without
// LES, the Smagorinsky root with it (smagorinsky_rates). TRT takes tau- from the magic parameter
// Lambda = (tau - 1/2)(tau- - 1/2) (Ginzburg, Verhaeghe & d'Humieres 2008, eq. 11); with
// twice_shift = 2 (tau - 1/2) = root + tau0 - 1 that is tau- - 1/2 = 2 Lambda / twice_shift and
// omega- = 2 twice_shift / (twice_shift + 4 Lambda). Each division follows root by one addition
// (tau0 - 1 + 4 Lambda is a constant): with LES root ends a long chain of dependent operations.
template <class F, class R, class T>
LBM_INLINE Rates<R> rates_of_root(const R& root, const Relaxation<T>& p) {
  const R twice_shift = root + (p.tau - T(1));
  Rates<R> r;
  r.omega = T(2) / (p.tau + root);
  r.shift_even = T(0.5) * twice_shift;
  if constexpr (F::model == CollisionModel::trt) {
    r.omega_minus =
        (T(2) * root + T(2) * (p.tau - T(1))) / (root + (p.tau - T(1) + T(4) * p.magic));
    r.shift_odd = (T(2) * p.magic) / twice_shift;
  } else {
    r.omega_minus = r.omega;
    r.shift_odd = r.shift_even;
  }
  return r;
}

// The rates of tau = p.tau, the same for every cell (no LES).
template <class F, class T>
LBM_INLINE Rates<T> rates_of_tau(const Relaxation<T>& p) {
  return rates_of_root<F>(p.tau, p);
}

// The rates (rates_of_root) of the Smagorinsky relaxation time of one cell (Hou, Sterling, Chen
// & Doolen 1996, eq. 14), tau = (tau0 + sqrt(tau0^2 + 18 sqrt(2) Cs^2 |Pi_neq| / rho)) / 2,
// Pi_neq = sum_q c_q c_q f_q - (rho cs2 I + rho u u), which equals sum_q c_q c_q (f_q - f_q^eq)
// for the second-order equilibrium; m = rho u is the momentum (momentum()). These rates lie on
// the path from each pack's loads to its stores, so the chain is kept short: rho Pi_neq =
// rho (Pi - cs2 rho I) - m m needs no 1/rho, and |Pi_neq| / rho = |rho Pi_neq| / rho^2 reuses
// one 1/rho. In 2D the z components (zz, xz, yz) vanish and are left out.
template <class L, class F, class V, class T>
LBM_INLINE Rates<V> smagorinsky_rates(const V* f, const V& rho, const V* m,
                                      const Relaxation<T>& p) {
  // Pi_ab = sum_q c_a c_b f_q from the pair sums f_q + f_opp (even in c; shared with moments()),
  // grouped by the axes a pair moves along (bit a of g set where c_a != 0): Pi_aa adds up the
  // groups that hold axis a, Pi_ab (a != b) the signed sums c_a c_b (f_q + f_opp) of the groups
  // that hold both, so each pair sum is added once per group rather than once per component.
  const V e = empty_sum<V>();
  V axis_group[8], signed_group[8][3];  // signed: xy xz yz
  for (int g = 0; g < 8; ++g) {
    axis_group[g] = e;
    for (int k = 0; k < 3; ++k) signed_group[g][k] = e;
  }
  static_for<1, L::Q>([&](auto q) {
    constexpr int o = L::opp[q];
    if constexpr (o > q) {
      constexpr int g = (L::c[q][0] != 0) | (L::c[q][1] != 0) << 1 | (L::c[q][2] != 0) << 2;
      const V pair = f[q] + f[o];
      axis_group[g] += pair;
      add_multiple<L::c[q][0] * L::c[q][1]>(signed_group[g][0], pair);
      add_multiple<L::c[q][0] * L::c[q][2]>(signed_group[g][1], pair);
      add_multiple<L::c[q][1] * L::c[q][2]>(signed_group[g][2], pair);
    }
  });
  V pi[6] = {e, e, e, e, e, e};  // xx yy zz xy xz yz
  static_for<1, 8>([&](auto g) {
    constexpr int both[3] = {3, 5, 6};  // the axis bits of xy, xz, yz
    for (int a = 0; a < 3; ++a)
      if (g >> a & 1) pi[a] += axis_group[g];
    for (int k = 0; k < 3; ++k)
      if ((g & both[k]) == both[k]) pi[3 + k] += signed_group[g][k];
  });
  const V cs2_rho = T(L::cs2) * rho;
  const V xx = (pi[0] - cs2_rho) * rho - m[0] * m[0];
  const V yy = (pi[1] - cs2_rho) * rho - m[1] * m[1];
  const V xy = pi[3] * rho - m[0] * m[1];
  V diagonal = xx * xx + yy * yy, off_diagonal = xy * xy;
  if constexpr (L::D == 3) {
    const V zz = (pi[2] - cs2_rho) * rho - m[2] * m[2];
    const V xz = pi[4] * rho - m[0] * m[2];
    const V yz = pi[5] * rho - m[1] * m[2];
    diagonal += zz * zz;
    off_diagonal += xz * xz + yz * yz;
  }
  const V norm = simd::sqrt(diagonal + T(2) * off_diagonal);  // |rho Pi_neq|
  const V inv_rho = T(1) / rho;
  const T c = T(18) * T(1.4142135623730951) * p.smagorinsky * p.smagorinsky;
  const V root = simd::sqrt(p.tau * p.tau + norm * (c * (inv_rho * inv_rho)));
  return rates_of_root<F>(root, p);
}

// Guo forcing (Guo, Zheng & Shi 2002, eq. 20), S_q = w_q [(c_q - u)/cs2 + (c_q.u) c_q/cs2^2] . F,
// has the form of the equilibrium (equilibrium_of_moments) with the moments
//   Z_G = -u.F / cs2,   S_G = u F + F u,   V_G = F:
// S_q = w_q (Z_G + c_q c_q : S_G / (2 cs2^2) + c_q . V_G / cs2). A collision that adds
// (1 - omega/2) S_q = omega (tau - 1/2) S_q relaxes toward the equilibrium of the moments
// Z + k+ Z_G, S + k+ S_G, V + k- V_G (k = tau - 1/2 of the even part and of the odd part for
// TRT; relax, and the IMB's collide_covered). This returns Z_G.
template <class L, class V, class T>
LBM_INLINE V guo_density_moment(const V* u, const T* force) {
  V uf = u[0] * force[0] + u[1] * force[1];
  if constexpr (L::D == 3) uf += u[2] * force[2];
  return T(-1.0 / L::cs2) * uf;
}

// Relaxes pre-collision populations f (in place) toward f^eq(rho, u) with the given rates: BGK
// or TRT with optional Guo forcing. Works on the pairs (q, opp q) with the even / odd
// equilibrium parts; no array of Q equilibria is kept. TRT (Ginzburg et al. 2008) relaxes the
// even part with omega, the odd part with omega_minus.
// Forcing with the rates of the sweep (no LES): the equilibrium of the moments shifted by the
// Guo source (guo_density_moment), z = rho base + k+ Z_G, c c : (rho u u + k+ (u F + F u)) =
// (c.u) (c.w) with w = rho u + 2 k+ F, and c . (rho u + k- F) = c.v, so the source costs at
// most two additions per pair beyond the unforced equilibrium. With LES the shifts arrive last,
// so the source parts (the equilibrium form of the Guo moments) are added to the equilibrium
// parts instead.
// TRT with the rates of the sweep is written as f_q' = keep f_q + cross f_opp + omega eq_even +
// omega- eq_odd, keep = 1 - (omega + omega-)/2, cross = (omega- - omega)/2: fewer operations
// per pair and fewer live registers than the even / odd form. With LES the rates arrive last,
// so the form with the fewest operations after them is kept.
template <class L, class F, class V, class T, class R>
LBM_INLINE void relax(V* f, const V& rho, const V* u, const Rates<R>& rates,
                      const Relaxation<T>& p) {
  const V base = equilibrium_base<L>(u);
  constexpr bool shifted_moments = F::forcing && !F::les;
  [[maybe_unused]] V z_guo, z, v[3], w[3];
  if constexpr (F::forcing) z_guo = guo_density_moment<L>(u, p.force);
  if constexpr (shifted_moments) {
    z = rho * base + rates.shift_even * z_guo;
    const R twice_shift_even = T(2) * rates.shift_even;
    for (int a = 0; a < 3; ++a) {
      const V m = a < L::D ? rho * u[a] : V{};
      v[a] = m + rates.shift_odd * p.force[a];
      w[a] = m + twice_shift_even * p.force[a];
    }
  }
  // TRT written out per pair: f_q' = keep f_q + cross f_opp + omega eq_even + omega- eq_odd.
  [[maybe_unused]] const R keep = T(1) - T(0.5) * (rates.omega + rates.omega_minus);
  [[maybe_unused]] const R cross = T(0.5) * (rates.omega_minus - rates.omega);
  static_for<0, L::Q>([&](auto q) {
    constexpr int o = L::opp[q];
    if constexpr (o >= q) {  // each pair (q, opp q) once; q = 0 is its own opposite
      constexpr int cx = L::c[q][0], cy = L::c[q][1], cz = L::c[q][2];
      V eq_even, eq_odd;
      if constexpr (shifted_moments) {
        equilibrium_of_moments<L, q>(z, dot<cx, cy, cz>(u) * dot<cx, cy, cz>(w), dot<cx, cy, cz>(v),
                                     eq_even, eq_odd);
      } else {
        equilibrium_parts<L, q>(rho, u, base, eq_even, eq_odd);
        if constexpr (F::forcing) {  // c c : S_G = 2 (c.u) (c.F), c . V_G = c.F
          const T cf = dot<cx, cy, cz>(p.force);
          V source_even, source_odd;
          equilibrium_of_moments<L, q>(z_guo, dot<cx, cy, cz>(u) * (T(2) * cf), V{} + cf,
                                       source_even, source_odd);
          eq_even += rates.shift_even * source_even;
          eq_odd += rates.shift_odd * source_odd;
        }
      }
      if constexpr (o == q) {  // the rest population: even part only
        f[q] += rates.omega * (eq_even - f[q]);
      } else if constexpr (F::model == CollisionModel::bgk) {  // f_q += omega (f_q^eq - f_q)
        f[q] += rates.omega * (eq_even + eq_odd - f[q]);
        f[o] += rates.omega * (eq_even - eq_odd - f[o]);
      } else if constexpr (F::les) {  // rates per pack: fewest operations after the rates
        // The pair's sum and difference afresh: reusing those of moments() would keep them in
        // registers through the LES chain and spill.
        V fq = f[q], fo = f[o];
        simd::opaque(fq);
        simd::opaque(fo);
        const V d_even = rates.omega * (eq_even - T(0.5) * (fq + fo));
        const V d_odd = rates.omega_minus * (eq_odd - T(0.5) * (fq - fo));
        f[q] = fq + (d_even + d_odd);
        f[o] = fo + (d_even - d_odd);
      } else {  // the same with the rates of the sweep folded into `keep` and `cross`
        const V even = rates.omega * eq_even, odd = rates.omega_minus * eq_odd;
        const V fq = f[q], fo = f[o];
        f[q] = keep * fq + (cross * fo + (even + odd));
        f[o] = keep * fo + (cross * fq + (even - odd));
      }
    }
  });
}

// The full collision of one cell (or one pack of cells) in place: moments, velocity with the
// Guo half-force shift, optional Smagorinsky time, relaxation. `fixed` = rates_of_tau(p):
// the rates without LES, which a sweep computes once.
template <class L, class F, class V, class T>
LBM_INLINE void collide(V* f, const Relaxation<T>& p, const Rates<T>& fixed) {
  V rho, j[3], u[3];
  moments<L>(f, rho, j);
  velocity<F::forcing, L::D>(rho, j, p.force, T(1), u);
  if constexpr (F::les) {
    V m[3];
    momentum<F::forcing, L::D>(j, p.force, T(1), m);
    relax<L, F>(f, rho, u, smagorinsky_rates<L, F>(f, rho, m, p), p);
  } else
    relax<L, F>(f, rho, u, fixed, p);
}

template <class L, class F, class V, class T>
LBM_INLINE void collide(V* f, const Relaxation<T>& p) {
  collide<L, F>(f, p, rates_of_tau<F>(p));
}

}  // namespace cell
}  // namespace lbm

#endif
