// The solid collision term of the immersed moving boundary on ONE covered cell, templated like
// collision.hpp on the value type V (the real type T for one cell, a SIMD pack for a line of
// cells). With B the cell's solid weight and B_n = B w_n, w_n = eps_n / eps, its particle shares:
//   sum_n B_n Omega_q^{s,n} = B ([f_{-q} - f_{-q}^eq(rho, u)] - f_q + <f_q^eq(rho, u_s)>)
//   (Noble & Torczynski 1998, eq. 9, summed over the shares),
// where <f_q^eq(rho, u_s)> = sum_n w_n f_q^eq(rho, u_s,n) is the share mean of the second-order
// equilibrium. That equilibrium is linear in 1, u and u u, so the mean needs only the share
// moments of u_s (mean and covariance): one cell costs the same however many particles share it.
#ifndef LBM_IMB_SOLID_OPERATOR_HPP
#define LBM_IMB_SOLID_OPERATOR_HPP

#include "lbm/collision.hpp"
#include "lbm/simd.hpp"

namespace lbm::imb {

// How a cell's solid fraction eps becomes the weight B of the solid collision term.
enum class Weighting {
  fraction,          // B1: B = eps
  noble_torczynski,  // B2: B = eps (tau - 1/2) / ((1 - eps) + (tau - 1/2))  (N&T 1998, eq. 10)
};

// `tau` is the cell's relaxation time: a pack of them with LES, else the scalar of the run.
template <Weighting W, class V, class S>
LBM_INLINE V solid_weight(const V& eps, const S& tau) {
  using T = simd::scalar_t<V>;
  if constexpr (W == Weighting::fraction) {
    return eps;
  } else {
    const S a = tau - T(0.5);
    return eps * a / ((T(1) - eps) + a);
  }
}

// Share moments of the solid velocity of a cell, with sum_n w_n = 1: the mean
// m1 = sum_n w_n u_s,n and the covariance C = sum_n w_n u_s,n u_s,n - m1 m1 as
// (xx, yy, zz, xy, xz, yz); C = 0 where one particle covers the cell.
template <class V>
struct SolidMoments {
  V m1[3] = {};
  V covariance[6] = {};
};

// The IMB collision of one cell (or pack) from its pre-collision populations f:
//   out_q = f_q + (1 - B) Omega_q^fluid + B ([f_{-q} - f_{-q}^eq] - f_q + <f_q^eq(rho, u_s)>)
// (Noble & Torczynski 1998, eq. 8), Omega^fluid the core's collision (relax in collision.hpp:
// BGK or TRT, Guo forcing) with the cell's own relaxation time (Smagorinsky with LES; else
// `fixed` = cell::rates_of_tau(p), computed once per sweep). `Shared`: the cell may be shared
// by several particles (m's covariance is used). Returns B, rho, j and the equilibrium velocity
// u in the arguments for the momentum transfer (solid_momentum_transfer). `solid` is the cell's
// B, precomputed from eps and the run's tau, or with LES its eps (B from the Smagorinsky time).
//
// Evaluated per pair (q, -q) on the parts even and odd in c_q, P = f_q + f_{-q} and
// M = f_q - f_{-q}, with om = (1 - B) omega and om_ = (1 - B) omega_minus:
//   even: (1 - om) P / 2 + (om - B) f_q^eq,even(rho, u) + B <f_q^eq,even(rho, u_s)> + om G_even
//   odd:  (1 - om_ - 2B) M / 2 + (om_ + B) f_q^eq,odd(rho, u) + B f_q^eq,odd(rho, m1) + om_ G_odd
// (G: the Guo source times tau - 1/2 per part, as in relax). The equilibrium is linear in its
// moments (Z, S, V) (cell::equilibrium_of_moments), so the weighted sums above are one
// equilibrium of the weighted moments
//   Z = (om - B) rho (1 - u.u / (2 cs2)) + B rho (1 - (m1.m1 + tr C) / (2 cs2)),
//   S = (om - B) rho u u + B rho (m1 m1 + C),   V = (om_ + B) rho u + B rho m1,
// the share mean <.> entering through the share moments m1 and C (SolidMoments); with forcing
// G is the equilibrium of the Guo moments (cell::guo_density_moment), added to Z, S and V.
template <class L, class F, Weighting W, bool Shared, class V, class T>
LBM_INLINE void collide_covered(const V* f, const V& solid, const SolidMoments<V>& m,
                                const Relaxation<T>& p, const cell::Rates<T>& fixed, V* out, V& b,
                                V& rho, V* j, V* u) {
  constexpr int D = L::D;
  constexpr double inv_cs2 = 1.0 / L::cs2;
  cell::moments<L>(f, rho, j);
  cell::velocity<F::forcing, D>(rho, j, p.force, T(1), u);
  // om, om_ and the Guo scales om (tau - 1/2), om_ (tau_ - 1/2) from the cell's rates.
  V omega, omega_minus, scale_even{}, scale_odd{};
  auto covered_rates = [&](const auto& rates) {
    const V fluid_weight = T(1) - b;
    omega = fluid_weight * rates.omega;
    omega_minus = fluid_weight * rates.omega_minus;
    if constexpr (F::forcing) {
      scale_even = omega * rates.shift_even;
      scale_odd = omega_minus * rates.shift_odd;
    }
  };
  if constexpr (F::les) {
    V m[3];
    cell::momentum<F::forcing, D>(j, p.force, T(1), m);
    const cell::Rates<V> rates = cell::smagorinsky_rates<L, F>(f, rho, m, p);
    b = solid_weight<W>(solid, T(0.5) + rates.shift_even);
    covered_rates(rates);
  } else {
    b = solid;
    covered_rates(fixed);
  }
  // The weighted moments Z, S (off-diagonal entries doubled: xy, xz, yz) and V.
  const V rho_even = (omega - b) * rho, rho_odd = (omega_minus + b) * rho, rho_solid = b * rho;
  V solid_base = cell::equilibrium_base<L>(m.m1);
  if constexpr (Shared) {
    V trace = m.covariance[0] + m.covariance[1];
    if constexpr (D == 3) trace += m.covariance[2];
    solid_base -= T(0.5 * inv_cs2) * trace;
  }
  // With forcing the Guo source's moments (cell::guo_density_moment) times om (tau - 1/2) for
  // the even part (Z_G, S_G = u F + F u) and om_ (tau_ - 1/2) for the odd part (V_G = F).
  V z = rho_even * cell::equilibrium_base<L>(u) + rho_solid * solid_base;
  if constexpr (F::forcing) z += scale_even * cell::guo_density_moment<L>(u, p.force);
  V fluid_u[3], solid_u[3], v[3];
  for (int a = 0; a < D; ++a) {
    fluid_u[a] = rho_even * u[a];
    solid_u[a] = rho_solid * m.m1[a];
    v[a] = rho_odd * u[a] + solid_u[a];
    if constexpr (F::forcing) v[a] += scale_odd * p.force[a];
  }
  constexpr int first[6] = {0, 1, 2, 0, 0, 1}, second[6] = {0, 1, 2, 1, 2, 2};
  V s[6] = {};
  for (int k = 0; k < 6; ++k) {
    const int a = first[k], c = second[k];
    if (a >= D || c >= D) continue;
    s[k] = fluid_u[a] * u[c] + solid_u[a] * m.m1[c];
    if constexpr (Shared) s[k] += rho_solid * m.covariance[k];
    if constexpr (F::forcing) s[k] += scale_even * (u[a] * p.force[c] + u[c] * p.force[a]);
    if (a != c) s[k] *= T(2);
  }
  const V keep_even = T(1) - omega;
  const V half_keep_even = T(0.5) * keep_even;
  const V half_keep_odd = T(0.5) * (T(1) - omega_minus - T(2) * b);
  static_for<0, L::Q>([&](auto q) {
    constexpr int o = L::opp[q];
    if constexpr (o >= q) {
      constexpr int cx = L::c[q][0], cy = L::c[q][1], cz = L::c[q][2];
      V ccs = empty_sum<V>();  // c_q c_q : S
      add_multiple<cx * cx>(ccs, s[0]);
      add_multiple<cy * cy>(ccs, s[1]);
      add_multiple<cz * cz>(ccs, s[2]);
      add_multiple<cx * cy>(ccs, s[3]);
      add_multiple<cx * cz>(ccs, s[4]);
      add_multiple<cy * cz>(ccs, s[5]);
      V even, odd;
      cell::equilibrium_of_moments<L, q>(z, ccs, dot<cx, cy, cz>(v), even, odd);
      if constexpr (o == q) {  // the rest population: even part only, P / 2 = f_q
        out[q] = keep_even * f[q] + even;
      } else {
        even += half_keep_even * (f[q] + f[o]);
        odd += half_keep_odd * (f[q] - f[o]);
        out[q] = even + odd;
        out[o] = even - odd;
      }
    }
  });
}

// Momentum the solid term of share n gives the fluid, sum_q c_q B_n Omega_q^{s,n}, in closed
// form: sum_q c_q f_q = j and sum_q c_q f_q^eq(rho, v) = rho v give
//   B_n (rho u + rho u_s,n - 2 j) = w_n (g + b_rho u_s,n),  g = B (rho u - 2 j),  b_rho = B rho.
// This returns g (the D components) and b_rho of the cell; the force on particle n is
// -w_n (g + b_rho u_s,n) (Owen, Leonardi & Feng 2011, eq. 12).
template <class L, class V>
LBM_INLINE void solid_momentum_transfer(const V& b, const V& rho, const V* j, const V* u, V* g,
                                        V& b_rho) {
  using T = simd::scalar_t<V>;
  for (int a = 0; a < L::D; ++a) g[a] = b * (rho * u[a] - T(2) * j[a]);
  b_rho = b * rho;
}

}  // namespace lbm::imb

#endif
