// A minimal SIMD batch scalar for the generated code: W doubles in one GCC/Clang vector register,
// with the arithmetic the generated code uses (S op S, S op double, double op S, unary minus) and
// sin/cos from glibc's libmvec (the vector math library GCC itself calls under -ffast-math).
//
// Why not Eigen::Array<double, W, 1>? Eigen 3.4 vectorises float sin/cos only; for double it
// falls back to one scalar std::sin/std::cos per lane, so a double Eigen batch cannot get below
// the scalar sin/cos floor (the benchmark measures it anyway, to show exactly that).
//
// Only include this from a translation unit compiled with -mavx2 -mfma (W = 4) or -mavx512f
// (W = 8), and only run that code after checking the CPU (kinematics_bench.cpp does).
#pragma once

#include <immintrin.h>

extern "C" {
#if defined(__AVX2__)
__m256d _ZGVdN4v_sin(__m256d);
__m256d _ZGVdN4v_cos(__m256d);
#endif
#if defined(__AVX512F__)
__m512d _ZGVeN8v_sin(__m512d);
__m512d _ZGVeN8v_cos(__m512d);
#endif
}

namespace kinegen::bench::simd {

// GCC ignores vector_size on a dependent typedef, so the vector types are spelled out per width.
template <int W>
struct VectorOf;
template <>
struct VectorOf<4> {
  typedef double type __attribute__((vector_size(32)));
};
template <>
struct VectorOf<8> {
  typedef double type __attribute__((vector_size(64)));
};

template <int W>
struct Batch {
  using V = typename VectorOf<W>::type;
  V v;

  Batch() = default;
  Batch(double x) : v(V{} + x) {}  // NOLINT: implicit, like a scalar
  static Batch of(V x) {
    Batch b;
    b.v = x;
    return b;
  }
  double operator[](int lane) const { return v[lane]; }
  double& operator[](int lane) { return reinterpret_cast<double*>(&v)[lane]; }

  friend Batch operator+(Batch a, Batch b) { return of(a.v + b.v); }
  friend Batch operator-(Batch a, Batch b) { return of(a.v - b.v); }
  friend Batch operator*(Batch a, Batch b) { return of(a.v * b.v); }
  friend Batch operator+(Batch a, double b) { return of(a.v + b); }
  friend Batch operator-(Batch a, double b) { return of(a.v - b); }
  friend Batch operator*(Batch a, double b) { return of(a.v * b); }
  friend Batch operator+(double a, Batch b) { return of(a + b.v); }
  friend Batch operator-(double a, Batch b) { return of(a - b.v); }
  friend Batch operator*(double a, Batch b) { return of(a * b.v); }
  friend Batch operator-(Batch a) { return of(-a.v); }

  friend Batch sin(Batch a) { return of(vsin(a.v)); }
  friend Batch cos(Batch a) { return of(vcos(a.v)); }

 private:
#if defined(__AVX2__)
  static V vsin(V x) requires(W == 4) {
    return reinterpret_cast<V>(_ZGVdN4v_sin(reinterpret_cast<__m256d>(x)));
  }
  static V vcos(V x) requires(W == 4) {
    return reinterpret_cast<V>(_ZGVdN4v_cos(reinterpret_cast<__m256d>(x)));
  }
#endif
#if defined(__AVX512F__)
  static V vsin(V x) requires(W == 8) {
    return reinterpret_cast<V>(_ZGVeN8v_sin(reinterpret_cast<__m512d>(x)));
  }
  static V vcos(V x) requires(W == 8) {
    return reinterpret_cast<V>(_ZGVeN8v_cos(reinterpret_cast<__m512d>(x)));
  }
#endif
};

}  // namespace kinegen::bench::simd
