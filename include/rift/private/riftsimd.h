/* Private: the AVX2 forms of the kernels and a 4 x 4 transpose, shared by the hand-written pair loops of
   the rock and the water (docs/performance.md, "Vectorised pair loops").  RIFT_AVX2 is defined when the
   build's instruction set (-DRIFT_ISA) has AVX2 and FMA; without it the loops fall back to their
   compiler-vectorised or scalar forms. */
#ifndef RIFT_SIMD_H
#define RIFT_SIMD_H
#include <rift/private/riftimpl.h>
#if defined(__AVX2__) && defined(__FMA__)
  #include <immintrin.h>
  #define RIFT_AVX2 1

/* Kernel value and slope for four q at once: the branch-free forms of K::WdW (cubic, Wendland C2, quintic) */
template <class K>
static inline void WdW4(__m256d q, __m256d &w, __m256d &dw);
template <>
inline void WdW4<RiftCubic<2>>(__m256d q, __m256d &w, __m256d &dw)
{
  const __m256d z = _mm256_setzero_pd(), s = _mm256_set1_pd(RiftCubic<2>::sigma());
  const __m256d t = _mm256_max_pd(_mm256_sub_pd(_mm256_set1_pd(2.0), q), z), u = _mm256_max_pd(_mm256_sub_pd(_mm256_set1_pd(1.0), q), z);
  const __m256d t2 = t * t, u2 = u * u;
  w  = s * (_mm256_set1_pd(0.25) * t2 * t - u2 * u);
  dw = s * (_mm256_set1_pd(3.0) * u2 - _mm256_set1_pd(0.75) * t2);
}
template <>
inline void WdW4<RiftWendland<2>>(__m256d q, __m256d &w, __m256d &dw)
{
  const __m256d s = _mm256_set1_pd(RiftWendland<2>::sigma());
  const __m256d t = _mm256_max_pd(_mm256_sub_pd(_mm256_set1_pd(1.0), _mm256_set1_pd(0.5) * q), _mm256_setzero_pd()), t3 = t * t * t;
  w  = s * t3 * t * (_mm256_set1_pd(2.0) * q + _mm256_set1_pd(1.0));
  dw = _mm256_set1_pd(-5.0) * s * q * t3;
}
template <>
inline void WdW4<RiftQuintic<2>>(__m256d q, __m256d &w, __m256d &dw)
{
  const __m256d z = _mm256_setzero_pd(), s = _mm256_set1_pd(RiftQuintic<2>::sigma());
  const __m256d a = _mm256_max_pd(_mm256_set1_pd(3.0) - q, z), b = _mm256_max_pd(_mm256_set1_pd(2.0) - q, z), c = _mm256_max_pd(_mm256_set1_pd(1.0) - q, z);
  const __m256d a4 = a * a * a * a, b4 = b * b * b * b, c4 = c * c * c * c;
  w  = s * (a4 * a - _mm256_set1_pd(6.0) * b4 * b + _mm256_set1_pd(15.0) * c4 * c);
  dw = s * (_mm256_set1_pd(-5.0) * a4 + _mm256_set1_pd(30.0) * b4 - _mm256_set1_pd(75.0) * c4);
}

/* rows r0..r3 (one per bond) into columns: c[k] holds element k of the four rows */
static inline void Transpose4(__m256d r0, __m256d r1, __m256d r2, __m256d r3, __m256d c[4])
{
  const __m256d t0 = _mm256_unpacklo_pd(r0, r1), t1 = _mm256_unpackhi_pd(r0, r1), t2 = _mm256_unpacklo_pd(r2, r3), t3 = _mm256_unpackhi_pd(r2, r3);
  c[0] = _mm256_permute2f128_pd(t0, t2, 0x20), c[1] = _mm256_permute2f128_pd(t1, t3, 0x20);
  c[2] = _mm256_permute2f128_pd(t0, t2, 0x31), c[3] = _mm256_permute2f128_pd(t1, t3, 0x31);
}
#endif
#endif
