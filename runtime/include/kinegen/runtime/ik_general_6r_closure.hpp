// The 14 equations of Raghavan and Roth for the general 6R solver (ik_general_6r.hpp), over an
// algebra of values: the runtime builds them in double per pose, and the generator runs the same
// steps over code values to emit them as straight-line polynomials in the pose with the arm's
// constants folded (generator/codegen/functions/general_6r_equations.cpp), so one text of the
// algebra serves both. An algebra Alg has Value, zero(), one(), num(double), add, sub, mul, neg
// and is_zero(Value) (true only where the value is zero by construction, for skipping work).
//
// The closure is Rz(t0) L[0] Rz(t1) L[1] ... L[4] Rz(t5) = L[5] with constant links L and the
// joint angles t. Joint t5 drops out of a point and a direction of its axis:
//   Rz(t2) L[2] Rz(t3) L[3] Rz(t4) (L[4] o, L[4] z)
//     = L[1]^-1 Rz(-t1) L[0]^-1 Rz(-t0) (L[5] o, L[5] z)
// (vectors p, l). The 14 equations from p, l, p x l, (p.p) l - 2 (p.l) p, p.p and p.l are linear
// in the 9 products of {1, c3, s3} x {1, c4, s4} (left, coefficients linear in c2, s2) and in the
// 8 non-constant products of {1, cos(-t1), sin(-t1)} x {1, cos(-t0), sin(-t0)} (right):
//   (P0 + c2 Pc + s2 Ps) m34 = Q m01.
#pragma once

namespace kinegen::runtime::ik6r {

template <class V>
struct RigidOf {  // x -> R x + t
  V R[3][3], t[3];
};

// x0 y0 + x1 y1 + x2 y2, one operation after another: the generator's algebra names a temporary
// per operation, and the operands of one call are unsequenced, so nested calls would number them
// in the compiler's order (GCC's and clang's differ, and the emitted bytes with them).
template <class Alg, class V>
V sum_of_products(Alg& a, const V& x0, const V& y0, const V& x1, const V& y1, const V& x2,
                  const V& y2) {
  const V p0 = a.mul(x0, y0);
  const V p1 = a.mul(x1, y1);
  const V s = a.add(p0, p1);
  const V p2 = a.mul(x2, y2);
  return a.add(s, p2);
}

template <class Alg>
RigidOf<typename Alg::Value> compose(Alg& a, const RigidOf<typename Alg::Value>& x,
                                     const RigidOf<typename Alg::Value>& y) {
  RigidOf<typename Alg::Value> c;
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < 3; ++k)
      c.R[r][k] =
          sum_of_products(a, x.R[r][0], y.R[0][k], x.R[r][1], y.R[1][k], x.R[r][2], y.R[2][k]);
    const auto turned = sum_of_products(a, x.R[r][0], y.t[0], x.R[r][1], y.t[1], x.R[r][2], y.t[2]);
    c.t[r] = a.add(turned, x.t[r]);
  }
  return c;
}

template <class Alg>
RigidOf<typename Alg::Value> inverse(Alg& a, const RigidOf<typename Alg::Value>& x) {
  RigidOf<typename Alg::Value> c;
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) c.R[r][k] = x.R[k][r];
  for (int r = 0; r < 3; ++r)
    c.t[r] = a.neg(sum_of_products(a, c.R[r][0], x.t[0], c.R[r][1], x.t[1], c.R[r][2], x.t[2]));
  return c;
}

// The links of the closure started at joint k of the arm's loop Rz(q1) C[0] Rz(q2) ... Rz(q6) C[5]
// = I (the pose closes it as C[5]): L[i] = C[k + i] for i < 5, L[5] = C[k + 5]^-1 (mod 6), t_i
// the angle of joint k + i.
template <class Alg>
void links_from(Alg& a, const RigidOf<typename Alg::Value>* C, int k,
                RigidOf<typename Alg::Value>* L) {
  for (int i = 0; i < 5; ++i) L[i] = C[(k + i) % 6];
  L[5] = inverse(a, C[(k + 5) % 6]);
}

// A function of two joint angles a (outer) and b (inner) in the basis {1, ca, sa} x {1, cb, sb}:
// k[i][j] multiplies basis_i(a) basis_j(b).
template <class V>
struct BiOf {
  V k[3][3];
};
template <class V>
struct BiVecOf {
  BiOf<V> v[3];
};
// (basis i) * (basis j) of one angle in {1, c, s}, its part of degree at most one: w times
// basis idx (c c = (1 + cos 2t) / 2 and s s = (1 - cos 2t) / 2 keep 1/2; c s = sin 2t / 2 has
// none, idx -1).
struct ProductTerm {
  int idx;
  double w;
};
inline constexpr ProductTerm kProductTerm[3][3] = {
    {{0, 1}, {1, 1}, {2, 1}}, {{1, 1}, {0, 0.5}, {-1, 0}}, {{2, 1}, {-1, 0}, {0, 0.5}}};

template <class Alg>
BiOf<typename Alg::Value> zero_bi(Alg& a) {
  BiOf<typename Alg::Value> z;
  for (auto& row : z.k)
    for (auto& e : row) e = a.zero();
  return z;
}

// out += scale x y, only its part of degree at most one in each angle, in the basis {1, c, s}
// (Raghavan and Roth: the terms in cos 2t and sin 2t cancel in the 14 equations, so they are
// never formed).
template <class Alg>
void add_product(Alg& a, const BiOf<typename Alg::Value>& x, const BiOf<typename Alg::Value>& y,
                 double scale, BiOf<typename Alg::Value>& out) {
  for (int i1 = 0; i1 < 3; ++i1)
    for (int j1 = 0; j1 < 3; ++j1) {
      if (a.is_zero(x.k[i1][j1])) continue;
      for (int i2 = 0; i2 < 3; ++i2) {
        const ProductTerm ta = kProductTerm[i1][i2];
        if (ta.idx < 0) continue;
        for (int j2 = 0; j2 < 3; ++j2) {
          const ProductTerm tb = kProductTerm[j1][j2];
          if (tb.idx < 0 || a.is_zero(y.k[i2][j2])) continue;
          const auto xy = a.mul(x.k[i1][j1], y.k[i2][j2]);
          const auto v = a.mul(a.num(scale * ta.w * tb.w), xy);
          out.k[ta.idx][tb.idx] = a.add(out.k[ta.idx][tb.idx], v);
        }
      }
    }
}

template <class Alg>
BiOf<typename Alg::Value> dot(Alg& a, const BiVecOf<typename Alg::Value>& x,
                              const BiVecOf<typename Alg::Value>& y) {
  auto s = zero_bi(a);
  for (int c = 0; c < 3; ++c) add_product(a, x.v[c], y.v[c], 1, s);
  return s;
}

template <class Alg>
BiVecOf<typename Alg::Value> cross(Alg& a, const BiVecOf<typename Alg::Value>& x,
                                   const BiVecOf<typename Alg::Value>& y) {
  BiVecOf<typename Alg::Value> r;
  for (int c = 0; c < 3; ++c) {
    const int i = (c + 1) % 3, j = (c + 2) % 3;
    auto s = zero_bi(a);
    add_product(a, x.v[i], y.v[j], 1, s);
    add_product(a, x.v[j], y.v[i], -1, s);
    r.v[c] = s;
  }
  return r;
}

// (p.p) l - 2 (p.l) p.
template <class Alg>
BiVecOf<typename Alg::Value> reflection(Alg& a, const BiOf<typename Alg::Value>& pp,
                                        const BiOf<typename Alg::Value>& pl,
                                        const BiVecOf<typename Alg::Value>& p,
                                        const BiVecOf<typename Alg::Value>& l) {
  BiVecOf<typename Alg::Value> r;
  for (int c = 0; c < 3; ++c) {
    auto s = zero_bi(a);
    add_product(a, pp, l.v[c], 1, s);
    add_product(a, pl, p.v[c], -2, s);
    r.v[c] = s;
  }
  return r;
}

// K1 Rz(a) K2 Rz(b) v for a point (the translations apply) or a direction.
template <class Alg>
BiVecOf<typename Alg::Value> chain2(Alg& a, const RigidOf<typename Alg::Value>& K1,
                                    const RigidOf<typename Alg::Value>& K2,
                                    const typename Alg::Value* v, bool point) {
  using V = typename Alg::Value;
  V w[3][3];  // Rz(b) v by component and basis of b: x = cb vx - sb vy, y = sb vx + cb vy, z = vz
  for (auto& row : w)
    for (auto& e : row) e = a.zero();
  w[0][1] = v[0], w[0][2] = a.neg(v[1]);
  w[1][1] = v[1], w[1][2] = v[0];
  w[2][0] = v[2];
  V u[3][3];
  for (int r = 0; r < 3; ++r)
    for (int j = 0; j < 3; ++j) {
      u[r][j] = sum_of_products(a, K2.R[r][0], w[0][j], K2.R[r][1], w[1][j], K2.R[r][2], w[2][j]);
      if (point && j == 0) u[r][j] = a.add(u[r][j], K2.t[r]);
    }
  V z[3][3][3];  // Rz(a) u by component, basis of a, basis of b
  for (auto& m : z)
    for (auto& row : m)
      for (auto& e : row) e = a.zero();
  for (int j = 0; j < 3; ++j) {
    z[0][1][j] = u[0][j], z[0][2][j] = a.neg(u[1][j]);
    z[1][1][j] = u[1][j], z[1][2][j] = u[0][j];
    z[2][0][j] = u[2][j];
  }
  BiVecOf<V> out;
  for (int r = 0; r < 3; ++r)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        out.v[r].k[i][j] = sum_of_products(a, K1.R[r][0], z[0][i][j], K1.R[r][1], z[1][i][j],
                                           K1.R[r][2], z[2][i][j]);
        if (point && i == 0 && j == 0) out.v[r].k[i][j] = a.add(out.v[r].k[i][j], K1.t[r]);
      }
  return out;
}

// The 14 vector and scalar quantities of p and l.
template <class V>
struct FourteenOf {
  BiVecOf<V> p, l, pxl, refl;
  BiOf<V> pp, pl;
};
template <class Alg>
FourteenOf<typename Alg::Value> fourteen(Alg& a, const BiVecOf<typename Alg::Value>& p,
                                         const BiVecOf<typename Alg::Value>& l) {
  FourteenOf<typename Alg::Value> f{p, l, cross(a, p, l), {}, dot(a, p, p), dot(a, p, l)};
  f.refl = reflection(a, f.pp, f.pl, p, l);
  return f;
}

// The equations' coefficients: rows as listed above (p, l, p x l, refl by x, y, z; p.p; p.l),
// P columns 3 i + j for basis i of t3 times basis j of t4, Q columns 3 i + j - 1 for basis i of
// -t1 times basis j of -t0 (the constant product moved into P0's first column).
template <class V>
struct EquationsOf {
  V P0[14][9], Pc[14][9], Ps[14][9], Q[14][8];
};

template <class Alg>
EquationsOf<typename Alg::Value> closure_equations(Alg& a, const RigidOf<typename Alg::Value>* L) {
  using V = typename Alg::Value;
  EquationsOf<V> e;
  for (int r = 0; r < 14; ++r) {
    for (int c = 0; c < 9; ++c) e.P0[r][c] = e.Pc[r][c] = e.Ps[r][c] = a.zero();
    for (int c = 0; c < 8; ++c) e.Q[r][c] = a.zero();
  }
  const V o6[3] = {L[4].t[0], L[4].t[1], L[4].t[2]};
  const V z6[3] = {L[4].R[0][2], L[4].R[1][2], L[4].R[2][2]};
  const BiVecOf<V> lp = chain2(a, L[2], L[3], o6, true);  // in order (see sum_of_products)
  const BiVecOf<V> ll = chain2(a, L[2], L[3], z6, false);
  const FourteenOf<V> left = fourteen(a, lp, ll);
  const V og[3] = {L[5].t[0], L[5].t[1], L[5].t[2]};
  const V zg[3] = {L[5].R[0][2], L[5].R[1][2], L[5].R[2][2]};
  const RigidOf<V> K1 = inverse(a, L[1]), K2 = inverse(a, L[0]);
  const BiVecOf<V> rp = chain2(a, K1, K2, og, true);
  const BiVecOf<V> rl = chain2(a, K1, K2, zg, false);
  const FourteenOf<V> right = fourteen(a, rp, rl);
  int row = 0;
  auto right_row = [&](const BiOf<V>& b) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (i || j) e.Q[row][3 * i + j - 1] = b.k[i][j];
    e.P0[row][0] = a.sub(e.P0[row][0], b.k[0][0]);
  };
  auto set = [&](V(*M)[9], const BiOf<V>& x, bool negate) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        M[row][3 * i + j] =
            negate ? a.sub(M[row][3 * i + j], x.k[i][j]) : a.add(M[row][3 * i + j], x.k[i][j]);
  };
  auto vec = [&](const BiVecOf<V>& l, const BiVecOf<V>& r) {
    // Rz(t2) l = r: x: c2 lx - s2 ly; y: s2 lx + c2 ly; z: lz.
    set(e.Pc, l.v[0], false), set(e.Ps, l.v[1], true), right_row(r.v[0]), ++row;
    set(e.Pc, l.v[1], false), set(e.Ps, l.v[0], false), right_row(r.v[1]), ++row;
    set(e.P0, l.v[2], false), right_row(r.v[2]), ++row;
  };
  vec(left.p, right.p);
  vec(left.l, right.l);
  vec(left.pxl, right.pxl);
  vec(left.refl, right.refl);
  set(e.P0, left.pp, false), right_row(right.pp), ++row;
  set(e.P0, left.pl, false), right_row(right.pl), ++row;
  return e;
}

// Doubles as such an algebra.
struct DoubleAlgebra {
  using Value = double;
  static double zero() { return 0; }
  static double one() { return 1; }
  static double num(double x) { return x; }
  static double add(double x, double y) { return x + y; }
  static double sub(double x, double y) { return x - y; }
  static double mul(double x, double y) { return x * y; }
  static double neg(double x) { return -x; }
  // Nothing is zero by construction in double, and testing the values would be data-dependent
  // branches on the closure's hot path (a zero term adds nothing).
  static constexpr bool is_zero(double) { return false; }
};

}  // namespace kinegen::runtime::ik6r
