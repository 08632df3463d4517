// Small compile-time and SIMD helpers for the per-cell physics (collision.hpp) and the bulk
// sweep (kernel.hpp): compile-time loops, a 64-byte SIMD pack of T (GCC/Clang vector
// extension), and the few operations on it that the language does not provide.
#ifndef LBM_SIMD_HPP
#define LBM_SIMD_HPP

#include <cmath>
#include <cstring>
#include <type_traits>
#include <utility>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace lbm {

#define LBM_INLINE inline __attribute__((always_inline))

namespace detail {
template <int Begin, class F, int... I>
LBM_INLINE void static_for(F& f, std::integer_sequence<int, I...>) {
  (f(std::integral_constant<int, Begin + I>{}), ...);
}
}  // namespace detail

// Calls f(std::integral_constant<int, i>) for i in [Begin, End): straight-line code in which
// lattice constants indexed by i fold away. Each call is a distinct instantiation of f, so the
// compiler inlines all of them (a loop over q would need full unrolling first).
template <int Begin, int End, class F>
LBM_INLINE void static_for(F&& f) {
  detail::static_for<Begin>(f, std::make_integer_sequence<int, End - Begin>{});
}

// acc += c * v for a compile-time integer c (0, +-1 cost nothing).
template <int C, class V>
LBM_INLINE void add_multiple(V& acc, const V& v) {
  if constexpr (C == 1)
    acc += v;
  else if constexpr (C == -1)
    acc -= v;
  else if constexpr (C != 0)
    acc += static_cast<V>(C) * v;
}

// The start of a sum: -0.0, since x + (-0.0) == x for every x (signed zeros included) the
// compiler drops the first addition; it must keep x + 0.0 (-0.0 + 0.0 = +0.0).
template <class V>
LBM_INLINE V empty_sum() {
  return -V{};
}

// sum_a c_a v_a for a compile-time integer vector c.
template <int C0, int C1, int C2, class V>
LBM_INLINE V dot(const V* v) {
  V s = empty_sum<V>();
  add_multiple<C0>(s, v[0]);
  add_multiple<C1>(s, v[1]);
  add_multiple<C2>(s, v[2]);
  return s;
}

namespace simd {

// A line of cells: 64 bytes of T (8 doubles or 16 floats).
template <class T>
struct Pack {
  typedef T type __attribute__((vector_size(64)));
  static constexpr int lanes = 64 / sizeof(T);
};

// The real type of a value: T itself, or the lane type of a pack.
template <class V, class = void>
struct scalar {
  using type = V;
};
template <class V>
struct scalar<V, std::enable_if_t<!std::is_arithmetic_v<V>>> {
  using type = std::remove_cv_t<std::remove_reference_t<decltype(std::declval<V>()[0])>>;
};
template <class V>
using scalar_t = typename scalar<V>::type;

LBM_INLINE float sqrt(float v) {
  return std::sqrt(v);
}
LBM_INLINE double sqrt(double v) {
  return std::sqrt(v);
}
template <class V, class = std::enable_if_t<!std::is_arithmetic_v<V>>>
LBM_INLINE V sqrt(const V& v) {
#if defined(__AVX512F__)
  if constexpr (sizeof(V) == 64 && sizeof(v[0]) == 8)
    return reinterpret_cast<V>(_mm512_maskz_sqrt_pd(__mmask8(0xff), reinterpret_cast<__m512d>(v)));
  else if constexpr (sizeof(V) == 64 && sizeof(v[0]) == 4)
    return reinterpret_cast<V>(
        _mm512_maskz_sqrt_ps(__mmask16(0xffff), reinterpret_cast<__m512>(v)));
#endif
  V r;
  for (int k = 0; k < int(sizeof(V) / sizeof(v[0])); ++k) r[k] = std::sqrt(v[k]);
  return r;
}

template <class V, class T>
LBM_INLINE V load(const T* p) {
  V v;
  std::memcpy(&v, p, sizeof(V));
  return v;
}

// Hides where a pack's value came from (an empty asm): expressions of it are then computed
// afresh instead of reusing equal ones computed earlier, which the compiler would otherwise
// keep in registers all the way (collision.hpp, relax with LES), and a load of it is not
// folded into its uses (load_once).
template <class V>
LBM_INLINE void opaque(V& v) {
#if defined(__AVX512F__)
  if constexpr (sizeof(V) == 64) asm("" : "+v"(v));
#endif
}

// Loads a pack once into a register: opaque() hides where the value came from, so the
// compiler cannot fold the load again into each arithmetic use as a memory operand. GCC 12
// does that under register pressure, and an unaligned pack that crosses a cache line (every
// pull with c_x != 0) costs far more per load than the arithmetic: each population is then
// read several times per pack.
template <class V, class T>
LBM_INLINE V load_once(const T* p) {
  V v = load<V>(p);
  opaque(v);
  return v;
}

// Sets lane k of a pack to *p (one masked broadcast; the pack stays in its register).
template <class V, class T>
LBM_INLINE void set_lane(V& v, int k, const T* p) {
#if defined(__AVX512F__)
  if constexpr (sizeof(V) == 64 && sizeof(T) == 8) {
    v = reinterpret_cast<V>(_mm512_mask_broadcastsd_pd(reinterpret_cast<__m512d>(v),
                                                       __mmask8(1u << k), _mm_load_sd(p)));
    return;
  } else if constexpr (sizeof(V) == 64 && sizeof(T) == 4) {
    v = reinterpret_cast<V>(_mm512_mask_broadcastss_ps(reinterpret_cast<__m512>(v),
                                                       __mmask16(1u << k), _mm_load_ss(p)));
    return;
  }
#endif
  v[k] = *p;
}

// Stores a whole pack to `p` (any alignment).
template <class V, class T>
LBM_INLINE void store(T* p, const V& v) {
  std::memcpy(p, &v, sizeof(V));
}

// Stores lanes [k0, k1) of a pack to p[k0..k1) (p: the position of lane 0).
template <class V, class T>
LBM_INLINE void store_lanes(T* p, const V& v, int k0, int k1) {
#if defined(__AVX512F__)
  const unsigned mask = ((1u << k1) - 1u) & ~((1u << k0) - 1u);
  if constexpr (sizeof(V) == 64 && sizeof(T) == 8)
    _mm512_mask_storeu_pd(p, __mmask8(mask), reinterpret_cast<const __m512d&>(v));
  else
    _mm512_mask_storeu_ps(p, __mmask16(mask), reinterpret_cast<const __m512&>(v));
#else
  alignas(64) T lanes[sizeof(V) / sizeof(T)];
  std::memcpy(lanes, &v, sizeof(V));
  for (int k = k0; k < k1; ++k) p[k] = lanes[k];
#endif
}

}  // namespace simd
}  // namespace lbm

#endif
