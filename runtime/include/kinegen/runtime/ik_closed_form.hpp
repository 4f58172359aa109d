// The closed-form inverse kinematics every generated inverse() calls (`kinegen generate` emits it
// for the arm families it finds a closed form for, with the arm's zero-configuration axes): the
// Paden-Kahan subproblems, a root finder for degree-2 trigonometric polynomials, one polishing
// step and the check of every candidate against the arm's own forward(). Scalar S: double, float.
#pragma once

#include <cmath>
#include <complex>
#include <limits>

namespace kinegen::runtime::ik_detail {

template <class S>
struct V3 {
  S x, y, z;
};
template <class S>
inline V3<S> v3(const double* a) {
  return {S(a[0]), S(a[1]), S(a[2])};
}
template <class S>
inline V3<S> operator+(const V3<S>& a, const V3<S>& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class S>
inline V3<S> operator-(const V3<S>& a, const V3<S>& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class S>
inline V3<S> operator*(const V3<S>& a, S k) {
  return {a.x * k, a.y * k, a.z * k};
}
template <class S>
inline S dot(const V3<S>& a, const V3<S>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class S>
inline V3<S> cross(const V3<S>& a, const V3<S>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
// The part of v perpendicular to the unit vector h.
template <class S>
inline V3<S> perp(const V3<S>& h, const V3<S>& v) {
  return v - h * dot(h, v);
}
// Rotation of v about the unit vector h by t.
template <class S>
inline V3<S> rot(const V3<S>& h, S t, const V3<S>& v) {
  using std::cos;
  using std::sin;
  const S c = cos(t), s = sin(t);
  return v * c + cross(h, v) * s + h * (dot(h, v) * (S(1) - c));
}
// A rotation about the unit vector h by t with its cos and sin computed once, for repeated use.
template <class S>
struct Turn {
  V3<S> h;
  S c, s;
  Turn(const V3<S>& axis, S t) : h(axis) {
    using std::cos;
    using std::sin;
    c = cos(t);
    s = sin(t);
  }
  Turn(const V3<S>& axis, S cos_t, S sin_t) : h(axis), c(cos_t), s(sin_t) {}
  Turn inverse() const { return Turn(h, c, -s); }
  V3<S> operator()(const V3<S>& v) const {
    return v * c + cross(h, v) * s + h * (dot(h, v) * (S(1) - c));
  }
};

// Rotation about the line (o, h) by t.
template <class S>
inline V3<S> rot_about(const V3<S>& o, const V3<S>& h, S t, const V3<S>& x) {
  return o + rot(h, t, x - o);
}

template <class S>
inline S eps() {
  return std::numeric_limits<S>::epsilon();
}

// An angle with its cosine and sine, carried together so that the rotations the solver builds
// and the check of every candidate need no sin/cos of their own.
template <class S>
struct Angle {
  S t, c, s;
};
template <class S>
inline Angle<S> zero_angle() {
  return {S(0), S(1), S(0)};
}
template <class S>
inline Angle<S> angle_of(S t) {
  using std::cos;
  using std::sin;
  return {t, cos(t), sin(t)};
}
// atan2(y, x) with its cosine and sine from x, y and their norm r > 0.
template <class S>
inline Angle<S> angle_xy(S x, S y, S r) {
  using std::atan2;
  return {atan2(y, x), x / r, y / r};
}
template <class S>
inline Angle<S> operator+(const Angle<S>& a, const Angle<S>& b) {
  return {a.t + b.t, a.c * b.c - a.s * b.s, a.s * b.c + a.c * b.s};
}
template <class S>
inline Angle<S> operator-(const Angle<S>& a) {
  return {-a.t, a.c, -a.s};
}
template <class S>
inline Angle<S> operator-(const Angle<S>& a, const Angle<S>& b) {
  return a + (-b);
}
template <class S>
inline Turn<S> turn(const V3<S>& h, const Angle<S>& a) {
  return Turn<S>(h, a.c, a.s);
}

// The angle that turns u into v about h (subproblem 1). Where u or v lies on the axis every
// angle does (a continuum): the rule is 0.
template <class S>
inline Angle<S> sp1(const V3<S>& h, const V3<S>& u, const V3<S>& v) {
  using std::sqrt;
  const V3<S> a = perp(h, u), b = perp(h, v);
  const S x = dot(a, b), y = dot(h, cross(a, b));
  const S r2 = x * x + y * y, tiny = S(64) * eps<S>();
  if (!(r2 > tiny * tiny * dot(u, u) * dot(v, v))) return zero_angle<S>();
  return angle_xy(x, y, sqrt(r2));
}

// The solutions t of A cos t + B sin t + E = 0: two, one tangent (returned twice, merged later),
// or none. A = B = E = 0 (every t): the rule is t = 0. With phi = atan2(B, A) and
// d = acos(-E / r), t = phi +- d, whose cos and sin follow from A / r, B / r, cos d and sin d.
template <class S>
inline int trig(S A, S B, S E, Angle<S>* t) {
  using std::acos;
  using std::atan2;
  using std::fabs;
  using std::sqrt;
  const S r = sqrt(A * A + B * B), scale = r + fabs(E);
  if (!(r > S(64) * eps<S>() * scale)) {
    if (fabs(E) <= sqrt(eps<S>()) * scale || !(scale > S(0))) {
      t[0] = zero_angle<S>();
      return 1;
    }
    return 0;
  }
  S k = -E / r;
  // Within a few rounding errors below 1 it is tangent too: sqrt(1 - k^2) would turn a rounding
  // error of eps into an angle of sqrt(eps), which no polish recovers at the singular pose a
  // tangent root is (a wrist exactly lined up would lose its solutions). Not for float, whose
  // sqrt(64 eps) would be an angle error of its own.
  const S slack = S(1e4) * eps<S>(), tangent = sizeof(S) >= 8 ? S(64) * eps<S>() : S(0);
  if (k > S(1) - tangent) {
    if (k > S(1) + slack) return 0;
    k = S(1);
  }
  if (k < S(-1) + tangent) {
    if (k < S(-1) - slack) return 0;
    k = S(-1);
  }
  const S phi = atan2(B, A), d = acos(k), cp = A / r, sp = B / r, sd = sqrt(S(1) - k * k);
  t[0] = {phi + d, cp * k - sp * sd, sp * k + cp * sd};
  t[1] = {phi - d, cp * k + sp * sd, sp * k - cp * sd};
  return 2;
}

// A cos t + B sin t + E with t given, for (A, B, E) the values of linear forms in (1, cos u,
// sin u): a linear form is {k0, kc, ks}.
template <class S>
struct Lin {
  S k0, kc, ks;
};
template <class S>
inline S at(const Lin<S>& l, S c, S s) {
  return l.k0 + l.kc * c + l.ks * s;
}
template <class S>
inline Lin<S> lin(const V3<S>& a, const V3<S>& w0, const V3<S>& wc, const V3<S>& ws) {
  return {dot(a, w0), dot(a, wc), dot(a, ws)};
}
template <class S>
inline Lin<S> operator+(const Lin<S>& a, const Lin<S>& b) {
  return {a.k0 + b.k0, a.kc + b.kc, a.ks + b.ks};
}
template <class S>
inline Lin<S> operator*(const Lin<S>& a, S k) {
  return {a.k0 * k, a.kc * k, a.ks * k};
}

// f0 + f1 cos t + f2 sin t + f3 cos 2t + f4 sin 2t, and the product of two linear forms as one.
template <class S>
struct Trig2 {
  S f[5];
};
template <class S>
inline Trig2<S> product(const Lin<S>& a, const Lin<S>& b) {
  return {{a.k0 * b.k0 + (a.kc * b.kc + a.ks * b.ks) / S(2), a.k0 * b.kc + a.kc * b.k0,
           a.k0 * b.ks + a.ks * b.k0, (a.kc * b.kc - a.ks * b.ks) / S(2),
           (a.kc * b.ks + a.ks * b.kc) / S(2)}};
}
template <class S>
inline S value(const Trig2<S>& F, S t) {
  using std::cos;
  using std::sin;
  return F.f[0] + F.f[1] * cos(t) + F.f[2] * sin(t) + F.f[3] * cos(S(2) * t) +
         F.f[4] * sin(S(2) * t);
}
template <class S>
inline S slope(const Trig2<S>& F, S t) {
  using std::cos;
  using std::sin;
  return -F.f[1] * sin(t) + F.f[2] * cos(t) - S(2) * F.f[3] * sin(S(2) * t) +
         S(2) * F.f[4] * cos(S(2) * t);
}

// The real roots of a degree-2 trigonometric polynomial (at most 4): with z = exp(i t), z^2 F is
// a complex quartic whose roots on the unit circle are the real roots. Its four roots by
// simultaneous (Durand-Kerner) iteration, which needs no closed form and no eigen solver and
// treats t = pi like any other angle (the half-angle substitution does not); a root near the
// circle is projected onto it and polished by Newton on F itself. A candidate that is not a root
// is removed by the caller's check of the full pose, so no threshold here decides correctness.
template <class S>
inline int trig2_roots(const Trig2<S>& F, Angle<S>* t) {
  using std::abs;
  using std::arg;
  using std::fabs;
  using C = std::complex<S>;
  S scale = S(0);
  for (S v : F.f) scale = fabs(v) > scale ? fabs(v) : scale;
  if (!(scale > S(0))) {
    t[0] = zero_angle<S>();
    return 1;
  }
  const C c4(F.f[3] / S(2), -F.f[4] / S(2));
  if (abs(c4) <= S(1e3) * eps<S>() * scale) return trig(F.f[1], F.f[2], F.f[0], t);
  const C a[5] = {C(F.f[3] / S(2), F.f[4] / S(2)) / c4, C(F.f[1] / S(2), F.f[2] / S(2)) / c4,
                  C(F.f[0], S(0)) / c4, C(F.f[1] / S(2), -F.f[2] / S(2)) / c4, C(S(1), S(0))};
  auto P = [&](const C& z) { return (((a[4] * z + a[3]) * z + a[2]) * z + a[1]) * z + a[0]; };
  C z[4] = {C(S(1), S(0)), C(S(0.4), S(0.9)), C(S(-0.65), S(0.72)), C(S(-0.3), S(-0.95))};
  for (int it = 0; it < 500; ++it) {
    S change = S(0);
    for (int k = 0; k < 4; ++k) {
      C den(S(1), S(0));
      for (int j = 0; j < 4; ++j)
        if (j != k) den *= z[k] - z[j];
      if (abs(den) == S(0)) den = C(eps<S>(), S(0));
      const C step = P(z[k]) / den;
      z[k] -= step;
      // Relative to the root's size: a root far off the circle (|z| >> 1) never moves by less
      // than an absolute few eps, so an absolute stop ran to the cap on a quarter of the calls.
      const S zk = abs(z[k]), rel = abs(step) / (zk > S(1) ? zk : S(1));
      change = rel > change ? rel : change;
    }
    // Or when every |P(z)| is at the rounding level of its evaluation (sum |a_i| |z|^i): near
    // close roots the steps stall above 64 eps in rounding noise and ran to the cap.
    bool settled = true;
    for (int k = 0; k < 4 && settled; ++k) {
      const S r = abs(z[k]);
      S b = abs(a[4]);
      for (int i = 3; i >= 0; --i) b = b * r + abs(a[i]);
      settled = abs(P(z[k])) <= S(16) * eps<S>() * b;
    }
    if (change <= S(64) * eps<S>() || settled) break;
  }
  int n = 0;
  for (const C& zk : z) {
    if (fabs(abs(zk) - S(1)) > S(0.05)) continue;
    S x = arg(zk);
    for (int it = 0; it < 4; ++it) {
      const S d = slope(F, x);
      if (!(fabs(d) > eps<S>() * scale)) break;
      const S step = value(F, x) / d;
      if (!(fabs(step) < S(0.1))) break;
      x -= step;
    }
    t[n++] = angle_of(x);
  }
  return n;
}

template <class S>
struct Pose {
  S R[3][3], p[3];
};
template <class S>
inline Pose<S> pose_of(const S* T) {
  Pose<S> P;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) P.R[r][c] = T[4 * c + r];
    P.p[r] = T[12 + r];
  }
  return P;
}
template <class S>
inline V3<S> apply(const Pose<S>& P, const V3<S>& v) {  // rotation only
  return {P.R[0][0] * v.x + P.R[0][1] * v.y + P.R[0][2] * v.z,
          P.R[1][0] * v.x + P.R[1][1] * v.y + P.R[1][2] * v.z,
          P.R[2][0] * v.x + P.R[2][1] * v.y + P.R[2][2] * v.z};
}
template <class S>
inline V3<S> apply_t(const Pose<S>& P, const V3<S>& v) {  // transposed rotation
  return {P.R[0][0] * v.x + P.R[1][0] * v.y + P.R[2][0] * v.z,
          P.R[0][1] * v.x + P.R[1][1] * v.y + P.R[2][1] * v.z,
          P.R[0][2] * v.x + P.R[1][2] * v.y + P.R[2][2] * v.z};
}
template <class S>
inline V3<S> position(const Pose<S>& P) {
  return {P.p[0], P.p[1], P.p[2]};
}

// The arm's geometry at q = 0 and the target: the base-frame motion G = T * M^-1 that the joints'
// screw motions must compose to (its rotation GR and translation Gp computed once).
template <class S>
struct Problem {
  V3<S> h[6], o[6];
  Pose<S> T, M;
  S GR[3][3], Gp[3];
  void init_motion() {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        GR[r][c] = T.R[r][0] * M.R[c][0] + T.R[r][1] * M.R[c][1] + T.R[r][2] * M.R[c][2];
    for (int r = 0; r < 3; ++r)
      Gp[r] = T.p[r] - GR[r][0] * M.p[0] - GR[r][1] * M.p[1] - GR[r][2] * M.p[2];
  }
  V3<S> Gr(const V3<S>& v) const {  // G's rotation
    return {GR[0][0] * v.x + GR[0][1] * v.y + GR[0][2] * v.z,
            GR[1][0] * v.x + GR[1][1] * v.y + GR[1][2] * v.z,
            GR[2][0] * v.x + GR[2][1] * v.y + GR[2][2] * v.z};
  }
  V3<S> Gr_t(const V3<S>& v) const {  // transposed
    return {GR[0][0] * v.x + GR[1][0] * v.y + GR[2][0] * v.z,
            GR[0][1] * v.x + GR[1][1] * v.y + GR[2][1] * v.z,
            GR[0][2] * v.x + GR[1][2] * v.y + GR[2][2] * v.z};
  }
  V3<S> G(const V3<S>& x) const { return Gr(x) + V3<S>{Gp[0], Gp[1], Gp[2]}; }  // on a point
};

// The point where the lines (o1, h1) and (o2, h2) meet (the generator proved that they do).
template <class S>
inline V3<S> meeting_point(const V3<S>& o1, const V3<S>& h1, const V3<S>& o2, const V3<S>& h2) {
  const V3<S> n = cross(h1, h2);
  return o1 + h1 * (dot(cross(o2 - o1, h2), n) / dot(n, n));
}

// A unit vector perpendicular to the unit vector h.
template <class S>
inline V3<S> normal_to(const V3<S>& h) {
  using std::fabs;
  using std::sqrt;
  const V3<S> e =
      fabs(h.x) <= fabs(h.y) && fabs(h.x) <= fabs(h.z)
          ? V3<S>{S(1), S(0), S(0)}
          : (fabs(h.y) <= fabs(h.z) ? V3<S>{S(0), S(1), S(0)} : V3<S>{S(0), S(0), S(1)});
  const V3<S> n = cross(h, e);
  return n * (S(1) / sqrt(dot(n, n)));
}

// The largest entry of forward(x) - T over the rotation and the position (relative to 1 + |p|).
template <class S>
inline S residual(const S* T, const S* F) {
  using std::fabs;
  S err = S(0), size = S(1);
  for (int k = 0; k < 3; ++k) size += fabs(T[12 + k]);
  for (int k = 0; k < 15; ++k) {
    if (k % 4 == 3) continue;
    const S e = fabs(F[k] - T[k]) / (k >= 12 ? size : S(1));
    err = e > err ? e : err;
  }
  return err;
}
template <class S, class Fk>
inline S pose_residual(const S* T, Fk& fk, const S* x, S* F) {
  fk(x, F);
  return residual(T, F);
}

// The pose error of F against T as six values: the position difference, and 0.5 sum of
// F_c x T_c (the rotation error, base frame).
template <class S>
inline void pose_error_rows(const S* T, const S* F, S* e) {
  for (int r = 0; r < 3; ++r) e[r] = T[12 + r] - F[12 + r];
  for (int r = 0; r < 3; ++r) e[3 + r] = S(0);
  for (int c = 0; c < 3; ++c) {
    const S* a = F + 4 * c;
    const S* b = T + 4 * c;
    e[3] += S(0.5) * (a[1] * b[2] - a[2] * b[1]);
    e[4] += S(0.5) * (a[2] * b[0] - a[0] * b[2]);
    e[5] += S(0.5) * (a[0] * b[1] - a[1] * b[0]);
  }
}

// Solves the N x N system A dx = A[.][N] (partial pivoting) and moves x to x + dx only if that
// lowers the residual; returns the residual kept. Skipped where A is singular to working
// precision. pose (if given) receives the pose at the new x when the step is kept.
template <int N, class S, class Fk>
inline S step_if_better(const S* T, Fk& fk, S (&A)[N][N + 1], S* x, S err, S* pose = nullptr) {
  using std::fabs;
  for (int c = 0; c < N; ++c) {
    int best = c;
    for (int r = c + 1; r < N; ++r)
      if (fabs(A[r][c]) > fabs(A[best][c])) best = r;
    if (!(fabs(A[best][c]) > S(1e3) * eps<S>())) return err;
    for (int k = 0; k <= N; ++k) {
      const S tmp = A[c][k];
      A[c][k] = A[best][k];
      A[best][k] = tmp;
    }
    for (int r = c + 1; r < N; ++r) {
      const S f = A[r][c] / A[c][c];
      for (int k = c; k <= N; ++k) A[r][k] -= f * A[c][k];
    }
  }
  S dx[N], y[N], F[16];
  for (int c = N - 1; c >= 0; --c) {
    S v = A[c][N];
    for (int k = c + 1; k < N; ++k) v -= A[c][k] * dx[k];
    dx[c] = v / A[c][c];
  }
  for (int k = 0; k < N; ++k) y[k] = x[k] + dx[k];
  const S better = pose_residual(T, fk, y, F);
  if (!(better < err)) return err;
  for (int k = 0; k < N; ++k) x[k] = y[k];
  if (pose)
    for (int k = 0; k < 16; ++k) pose[k] = F[k];
  return better;
}

// One Gauss-Newton step on the pose for round-off (J dx = pose error); kept only if it lowers the
// residual. F is the pose at x, and again at x on return (the caller's forward() not repeated).
template <class S, class Fk, class Jac>
inline S polish_at(const S* T, Fk& fk, Jac& jac, S* x, S* F, S err) {
  S J[36], e[6], A[6][7];
  jac(x, J);
  pose_error_rows(T, F, e);
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 6; ++c) A[r][c] = J[6 * c + r];
    A[r][6] = e[r];
  }
  return step_if_better(T, fk, A, x, err, F);
}

// An angle to [-pi, pi]: one fold where |a| <= 3 pi (every candidate angle is a sum of at most
// two atan2/acos values and a third), std::remainder beyond.
template <class S>
inline S wrap(S a) {
  using std::remainder;
  const S pi = S(3.141592653589793238462643383279502884), two_pi = S(2) * pi;
  if (!(a >= S(-3) * pi && a <= S(3) * pi)) return remainder(a, two_pi);
  return a > pi ? a - two_pi : (a < -pi ? a + two_pi : a);
}

// Appends solution x (dof values) to the n at q, unless one of them is the same (angles modulo
// 2 pi, lengths as they are, both to 10 sqrt(eps): a boundary where two branches meet gives one
// solution) or the room is full.
template <class S, class IsLength>
inline void append_new_solution(S* q, int& n, int capacity, const S* x, int dof,
                                IsLength is_length) {
  using std::fabs;
  using std::sqrt;
  const S same = S(10) * sqrt(eps<S>());
  for (int i = 0; i < n; ++i) {
    int k = 0;
    while (k < dof &&
           fabs(is_length(k) ? q[dof * i + k] - x[k] : wrap(q[dof * i + k] - x[k])) <= same)
      ++k;
    if (k == dof) return;
  }
  if (n >= capacity) return;
  for (int k = 0; k < dof; ++k) q[dof * n + k] = x[k];
  ++n;
}

// Collects candidate solutions: each checked against the target by the arm's forward() fed with
// the cosines and sines the solver computed (fk_trig: forward()'s products without its sin and
// cos), polished once by forward() and jacobian() where that residual is above round-off, kept
// only if it then reproduces the pose, wrapped to [-pi, pi], and kept only once.
template <class S, class Fk, class Jac, class FkTrig>
struct Collector {
  const S* T;
  Fk& fk;
  Jac& jac;
  FkTrig& fk_trig;
  S* q;
  int n = 0, capacity = 0;
  int prismatic = -1;    // a joint whose value is a length: neither wrapped nor bounded
  unsigned lengths = 0;  // more such joints, one bit each
  bool length(int k) const { return k == prismatic || ((lengths >> k) & 1u); }
  void add(const Angle<S>* c) {
    using std::fabs;
    S x[6], qc[6], qs[6], F[16];
    for (int k = 0; k < 6; ++k) {
      x[k] = length(k) ? c[k].t : wrap(c[k].t);
      qc[k] = c[k].c;
      qs[k] = c[k].s;
    }
    for (int k = 0; k < 6; ++k)
      if (!(fabs(x[k]) <= (length(k) ? S(1e6) : S(4)))) return;  // NaN
    fk_trig(x, qc, qs, F);
    keep(x, F, residual(T, F));
  }
  // A candidate (joint values) whose pose F = forward(values) and residual the caller has (the
  // general 6R solver polishes its candidates first): the same checks without forward() again.
  void add_posed(const S* values, S* F, S err) {
    using std::fabs;
    S x[6];
    for (int k = 0; k < 6; ++k) {
      x[k] = length(k) ? values[k] : wrap(values[k]);
      if (!(fabs(x[k]) <= (length(k) ? S(1e6) : S(4)))) return;  // NaN
    }
    keep(x, F, err);
  }

 private:
  // x with pose F and residual err: polished once where err is above round-off, kept where it
  // then reproduces the pose, once.
  void keep(S* x, S* F, S err) {
    using std::sqrt;
    if (!(err <= S(0.1) * sqrt(eps<S>()))) return;
    if (err > S(16) * eps<S>()) {
      err = polish_at(T, fk, jac, x, F, err);  // F: the pose at x
      if (!(err <= S(1e5) * eps<S>())) return;
      for (int k = 0; k < 6; ++k) x[k] = length(k) ? x[k] : wrap(x[k]);
    }
    append_new_solution(q, n, capacity, x, 6, [&](int k) { return length(k); });
  }
};
// Joints 4-6 (indices 3-5) for a given first three: R(h3,q3) R(h4,q4) R(h5,q5) = W, W known
// through `to_wrist` (v -> W v). Joint 5 from h3 . R(h4,q4) h5 = h3 . W h5 (subproblem 4, two),
// joint 4 by subproblem 1 (rule at the wrist singularity, where h3 and R(h4,q4) h5 line up:
// joint 4 = 0, and joint 6 takes the whole turn), joint 6 by subproblem 1 on a vector normal to
// h5.
template <class S, class Wrist, class Out>
inline void solve_wrist(const Problem<S>& P, const Wrist& to_wrist, const Angle<S>* first,
                        Out& out) {
  const V3<S>&h3 = P.h[3], &h4 = P.h[4], &h5 = P.h[5];
  const V3<S> Wh5 = to_wrist(h5);
  Angle<S> t5[2];
  const int n5 = trig(dot(h3, perp(h4, h5)), dot(h3, cross(h4, h5)),
                      dot(h3, h4) * dot(h4, h5) - dot(h3, Wh5), t5);
  const V3<S> x = normal_to(h5), Wx = to_wrist(x);
  for (int a = 0; a < n5; ++a) {
    Angle<S> c[6] = {first[0], first[1], first[2], zero_angle<S>(), t5[a], zero_angle<S>()};
    const Turn<S> r4 = turn(h4, t5[a]);
    c[3] = sp1(h3, r4(h5), Wh5);
    c[5] = sp1(h5, x, r4.inverse()(turn(h3, -c[3])(Wx)));
    out(c);
  }
}

// Spherical wrist at joints 4-6: the wrist centre c (where their axes meet) is moved by joints
// 1-3 alone, to G c. Joint 1 keeps the height along and the distance from its axis, two
// equations in joints 2 and 3, each A cos q2 + B sin q2 + E = 0 with A, B, E linear in
// (1, cos q3, sin q3).
template <class S, class Col>
inline int solve_spherical(const Problem<S>& P, int rank, bool first_row_zero, Col& col) {
  using std::sqrt;
  const V3<S>*h = P.h, *o = P.o;
  const V3<S> c = meeting_point(o[3], h[3], o[4], h[4]);
  const V3<S> pw = P.G(c);
  // w(q3) = (joints 2, 3 applied to c) - o1 = w0 + cos q3 wc + sin q3 ws
  const V3<S> u = c - o[2];
  const V3<S> w0 = o[2] - o[1] + h[2] * dot(h[2], u), wc = perp(h[2], u), ws = cross(h[2], u);
  const V3<S> d = o[1] - o[0];
  const V3<S> g[2] = {h[0], d * S(2)};
  const Lin<S> hw = lin(h[1], w0, wc, ws);
  const Lin<S> ww = {dot(w0, w0) + dot(wc, wc), S(2) * dot(w0, wc), S(2) * dot(w0, ws)};
  Lin<S> A[2], B[2], E[2];
  for (int k = 0; k < 2; ++k) {
    A[k] = lin(perp(h[1], g[k]), w0, wc, ws);
    B[k] = lin(cross(g[k], h[1]), w0, wc, ws);
  }
  E[0] = hw * dot(g[0], h[1]) + Lin<S>{-dot(h[0], pw - o[1]), S(0), S(0)};
  E[1] = hw * dot(g[1], h[1]) + ww + Lin<S>{dot(d, d) - dot(pw - o[0], pw - o[0]), S(0), S(0)};
  auto finish = [&](const Angle<S>& q2, const Angle<S>& q1) {
    const V3<S> w = w0 + wc * q2.c + ws * q2.s;
    const Turn<S> t1 = turn(h[1], q1);
    const V3<S> y = o[1] + t1(w);
    const Angle<S> q0 = sp1(h[0], y - o[0], pw - o[0]);
    const Angle<S> first[3] = {q0, q1, q2};
    const Turn<S> u0 = turn(h[0], -q0), u1 = t1.inverse(), u2 = turn(h[2], -q2);
    auto to_wrist = [&](const V3<S>& v) { return u2(u1(u0(P.Gr(v)))); };
    // A collector with a wrist of its own (a five-joint arm on its task rows) solves it.
    if constexpr (requires { col.wrist(P, to_wrist, first); }) {
      col.wrist(P, to_wrist, first);
    } else {
      auto out = [&](const Angle<S>* x) { col.add(x); };
      solve_wrist(P, to_wrist, first, out);
    }
  };
  Angle<S> t3[4];
  if (rank == 1) {
    Lin<S> e3 = E[0];
    int row = 1;
    if (!first_row_zero) {
      const V3<S> g0p = perp(h[1], g[0]), g1p = perp(h[1], g[1]);
      e3 = E[0] * dot(g1p, g0p) + E[1] * (-dot(g0p, g0p));
      row = 0;
    }
    const int n3 = trig(e3.kc, e3.ks, e3.k0, t3);
    for (int a = 0; a < n3; ++a) {
      const S cq = t3[a].c, sq = t3[a].s;
      Angle<S> t2[2];
      const int n2 = trig(at(A[row], cq, sq), at(B[row], cq, sq), at(E[row], cq, sq), t2);
      for (int b = 0; b < n2; ++b) finish(t3[a], t2[b]);
    }
    return col.n;
  }
  // Rank 2: v = Rot(q2) w_perp in the plane normal to h1, with g_k_perp . v = -E_k, solved in
  // the basis e1 = g0_perp / |g0_perp|, e2 = h1 x e1; then |v|^2 = |w_perp|^2.
  const V3<S> g0p = perp(h[1], g[0]), g1p = perp(h[1], g[1]);
  const S n0 = sqrt(dot(g0p, g0p));
  const V3<S> e1 = g0p * (S(1) / n0), e2 = cross(h[1], e1);
  const S gx = dot(g1p, e1), gy = dot(g1p, e2);
  const Lin<S> vx = E[0] * (S(-1) / n0);
  const Lin<S> vy = (E[1] + vx * gx) * (S(-1) / gy);
  const Trig2<S> F1 = product(vx, vx), F2 = product(vy, vy),
                 F3 = product(ww, Lin<S>{S(1), S(0), S(0)}), F4 = product(hw, hw);
  Trig2<S> F;
  for (int k = 0; k < 5; ++k) F.f[k] = F1.f[k] + F2.f[k] - F3.f[k] + F4.f[k];
  const int n3 = trig2_roots(F, t3);
  for (int a = 0; a < n3; ++a) {
    const S cq = t3[a].c, sq = t3[a].s;
    const V3<S> w = w0 + wc * cq + ws * sq;
    const S px = dot(w, e1), py = dot(w, e2), x = at(vx, cq, sq), y = at(vy, cq, sq);
    const S X = px * x + py * y, Y = px * y - py * x, r = sqrt(X * X + Y * Y);
    finish(t3[a], r > S(0) ? angle_xy(X, Y, r) : zero_angle<S>());
  }
  return col.n;
}

// Joints 2-4 parallel (axis direction h = h1): every point keeps its height along h under them.
// Joint 1 from the height of c (where axes 5 and 6 meet), joint 5 from h . R5 h6 (subproblem 4),
// joint 6 by subproblem 1 (rule at the wrist singularity: 0), then joints 2 and 3 as a planar 2R
// reaching the point o4 (subproblem 3, then 1), and joint 4 from the total turn about h.
template <class S, class Col>
inline int solve_parallel(const Problem<S>& P, Col& col) {
  const V3<S>*h = P.h, *o = P.o;
  const V3<S> hh = h[1];
  const bool flip2 = dot(h[2], hh) < S(0), flip3 = dot(h[3], hh) < S(0);
  const V3<S> c = meeting_point(o[4], h[4], o[5], h[5]);
  const V3<S> pt = P.G(c) - o[0];
  const V3<S> Gh5 = P.Gr(h[5]);
  const V3<S> n = normal_to(hh);
  const V3<S> a12 = o[2] - o[1], a23 = o[3] - o[2];
  const S k23 = S(2) * dot(a12, h[2]) * dot(h[2], a23) + dot(a12, a12) + dot(a23, a23);
  const S A23 = S(2) * dot(a12, perp(h[2], a23)), B23 = S(2) * dot(a12, cross(h[2], a23));
  // hh . R(h0, -q0) pt = hh . (c - o0)
  Angle<S> t0[2];
  const int n0 = trig(dot(pt, perp(h[0], hh)), dot(pt, cross(h[0], hh)),
                      dot(pt, h[0]) * dot(h[0], hh) - dot(hh, c - o[0]), t0);
  for (int a = 0; a < n0; ++a) {
    const Angle<S> q0 = t0[a];
    const Turn<S> u0 = turn(h[0], -q0);
    // hh . R(h4, q4) h5 = hh . R(h0, -q0) G h5
    const V3<S> target = u0(Gh5);
    Angle<S> t4[2];
    const int n4 = trig(dot(hh, perp(h[4], h[5])), dot(hh, cross(h[4], h[5])),
                        dot(hh, h[4]) * dot(h[4], h[5]) - dot(hh, target), t4);
    const V3<S> g0hh = P.Gr_t(u0.inverse()(hh));
    for (int b = 0; b < n4; ++b) {
      const Angle<S> q4 = t4[b];
      const Turn<S> u4 = turn(h[4], -q4);
      // R(h5, q5) (G^T R(h0, q0) hh) = R(h4, -q4) hh
      const Angle<S> q5 = sp1(h[5], g0hh, u4(hh));
      // Y = E0^-1 G E5^-1 E4^-1: the motion of joints 2-4.
      const Turn<S> u5 = turn(h[5], -q5);
      auto Y = [&](const V3<S>& x) {
        const V3<S> x1 = o[4] + u4(x - o[4]);
        const V3<S> x2 = o[5] + u5(x1 - o[5]);
        return o[0] + u0(P.G(x2) - o[0]);
      };
      auto Yr = [&](const V3<S>& v) { return u0(P.Gr(u5(u4(v)))); };
      const Angle<S> total = sp1(hh, n, Yr(n));
      const V3<S> target3 = Y(o[3]) - o[1];
      Angle<S> t2[2];
      const int n2 = trig(A23, B23, k23 - dot(target3, target3), t2);
      for (int e = 0; e < n2; ++e) {
        const V3<S> r = a12 + turn(h[2], t2[e])(a23);
        const Angle<S> q1 = sp1(h[1], r, target3);
        const Angle<S> rest = total - q1 - (flip2 ? -t2[e] : t2[e]);
        const Angle<S> x[6] = {q0, q1, t2[e], flip3 ? -rest : rest, q4, q5};
        col.add(x);
      }
    }
  }
  return col.n;
}

// Joints 1-3 parallel (axis direction h = h0), axes 5 and 6 meeting at c: joints 1-3 keep every
// point's height along h and every vector's component along it. Joint 4 from the height of G c
// (joints 5 and 6 keep c; subproblem 4), joint 5 from h . G h6 = (R4^T h) . R5 h6 (subproblem 4;
// where axis 5 lines up with h, four parallel axes, the rule below picks it), joint 6 by
// subproblem 1 from
// R6 G^T h = R5^T R4^T h, then joints 1 and 2 as a planar 2R reaching o3 (subproblem 3, then 1)
// and joint 3 from the total turn about h. Where axis 6 lines up with h (the wrist singularity)
// joints 1, 2, 3 and 6 turn about parallel axes, a continuum: joint 6 then turns o3 on a circle
// about axis 6, and the rule picks the angle that puts the links of joints 1 and 2 at a right angle
// (their squared span k12), or as near to one as the circle reaches; joint 5 likewise where axis 5
// lines up with h.
template <class S, class Col>
inline int solve_parallel_first(const Problem<S>& P, Col& col) {
  using std::fabs;
  using std::sqrt;
  const V3<S>*h = P.h, *o = P.o;
  const V3<S> hh = h[0];
  const bool flip1 = dot(h[1], hh) < S(0), flip2 = dot(h[2], hh) < S(0);
  const V3<S> c = meeting_point(o[4], h[4], o[5], h[5]);
  const V3<S> v = c - o[3];
  const V3<S> Gth = P.Gr_t(hh), Gh5 = P.Gr(h[5]);
  const V3<S> n = normal_to(hh);
  const V3<S> a01 = o[1] - o[0], a12 = o[2] - o[1];
  const S k12 = S(2) * dot(a01, h[1]) * dot(h[1], a12) + dot(a01, a01) + dot(a12, a12);
  const S A12 = S(2) * dot(a01, perp(h[1], a12)), B12 = S(2) * dot(a01, cross(h[1], a12));
  const V3<S> Gth_perp = perp(h[5], Gth);
  const S tiny = S(64) * eps<S>();
  const bool aligned = !(dot(Gth_perp, Gth_perp) > tiny * tiny);
  // hh . R(h3, q3) (c - o3) = hh . (G c - o3)
  Angle<S> t3[2];
  const int n3 = trig(dot(hh, perp(h[3], v)), dot(hh, cross(h[3], v)),
                      dot(hh, h[3]) * dot(h[3], v) - dot(hh, P.G(c) - o[3]), t3);
  for (int a = 0; a < n3; ++a) {
    const Angle<S> q3 = t3[a];
    const Turn<S> u3 = turn(h[3], -q3);
    // w . R(h4, q4) h5 = hh . G h5 with w = R(h3, -q3) hh
    const V3<S> w = u3(hh);
    Angle<S> t4[2];
    int n4 = trig(dot(w, perp(h[4], h[5])), dot(w, cross(h[4], h[5])),
                  dot(w, h[4]) * dot(h[4], h[5]) - dot(hh, Gh5), t4);
    // o3 before joints 5 and 6: z1 = E4^-1 o3.
    const V3<S> z1 = o[3] + u3(o[2] - o[3]);
    const V3<S> wx = cross(w, h[4]);
    if (!(dot(wx, wx) > tiny * tiny)) {
      // Axis 5 along h: joints 1, 2, 3 and 5 parallel (a continuum). Joint 6 no longer depends
      // on joint 5 (R5^T w = w); joint 5 turns o3 on a circle about G R6^T h5 = +-h, and the rule
      // is the axis-6 one: the links of joints 1 and 2 at a right angle, or as near as it reaches.
      const Turn<S> v5 = turn(h[5], -sp1(h[5], Gth, w));
      const V3<S> pa = P.G(o[5] + v5(o[4] - o[5])) - o[0], pb = P.Gr(v5(z1 - o[4]));
      const V3<S> g5 = P.Gr(v5(h[4]));
      const S A = S(2) * dot(pa, perp(g5, pb)), B = -S(2) * dot(pa, cross(g5, pb));
      const S K = dot(pa, pa) + dot(pb, pb) + S(2) * dot(pa, g5) * dot(g5, pb) - k12;
      const S r = sqrt(A * A + B * B), E = K > r ? r : (K < -r ? -r : K);
      n4 = trig(A, B, E, t4) > 0 ? 1 : 0;
    }
    for (int b = 0; b < n4; ++b) {
      const Angle<S> q4 = t4[b];
      const Turn<S> u4 = turn(h[4], -q4);
      // o3 before joint 6: z = E5^-1 E4^-1 o3.
      const V3<S> z = o[4] + u4(z1 - o[4]);
      Angle<S> q5 = sp1(h[5], Gth, u4(w));
      if (aligned) {
        // |G E6(-t) z - o0|^2 = |pa|^2 + |pb|^2 + 2 pa . R(h6, -t) pb' with pa = G o6 - o0:
        // in the base frame G R(h6, -t) = R(G h6, -t) G, so set it to k12 (clamped to reach).
        const V3<S> pa = P.G(o[5]) - o[0], zb = z - o[5], g6 = Gh5;
        const V3<S> pb = P.Gr(zb);
        const S A = S(2) * dot(pa, perp(g6, pb)), B = -S(2) * dot(pa, cross(g6, pb));
        const S K = dot(pa, pa) + dot(pb, pb) + S(2) * dot(pa, g6) * dot(g6, pb) - k12;
        const S r = sqrt(A * A + B * B);
        Angle<S> t5[2];
        const S E = K > r ? r : (K < -r ? -r : K);
        if (trig(A, B, E, t5) > 0) q5 = t5[0];
      }
      // Y = G E6^-1 E5^-1 E4^-1: the motion of joints 1-3 (E4^-1 applied first).
      const Turn<S> u5 = turn(h[5], -q5);
      auto Yr = [&](const V3<S>& x) { return P.Gr(u5(u4(u3(x)))); };
      const Angle<S> total = sp1(hh, n, Yr(n));
      const V3<S> target = P.G(o[5] + u5(z - o[5])) - o[0];
      Angle<S> t1[2];
      const int n1 = trig(A12, B12, k12 - dot(target, target), t1);
      for (int e = 0; e < n1; ++e) {
        const V3<S> r = a01 + turn(h[1], t1[e])(a12);
        const Angle<S> q0 = sp1(h[0], r, target);
        const Angle<S> rest = total - q0 - (flip1 ? -t1[e] : t1[e]);
        const Angle<S> x[6] = {q0, t1[e], flip2 ? -rest : rest, q3, q4, q5};
        col.add(x);
      }
    }
  }
  return col.n;
}

// Spherical wrist at joints 4-6, joint 3 prismatic along h2 and the axes of joints 1 and 2
// meeting at m: joints 1 and 2 keep the distance from m, so |c - m + d h2| = |G c - m| is a
// quadratic in d; joint 2 from the height along h0 (subproblem 4), joint 1 by subproblem 1.
template <class S, class Col>
inline int solve_spherical_prismatic(const Problem<S>& P, Col& col) {
  using std::sqrt;
  const V3<S>*h = P.h, *o = P.o;
  const V3<S> c = meeting_point(o[3], h[3], o[4], h[4]);
  const V3<S> pw = P.G(c);
  const V3<S> m = meeting_point(o[0], h[0], o[1], h[1]);
  const V3<S> u = c - m, r = pw - m;
  const S b = dot(u, h[2]), k = dot(u, u) - dot(r, r);
  S disc = b * b - k;
  const S scale = b * b + (k < S(0) ? -k : k);
  if (disc < S(0)) {
    if (disc < -S(1e4) * eps<S>() * scale) return col.n;
    disc = S(0);
  }
  const S ds[2] = {-b + sqrt(disc), -b - sqrt(disc)};
  for (S d : ds) {
    const V3<S> v = u + h[2] * d;
    Angle<S> t1[2];
    const int n1 = trig(dot(h[0], perp(h[1], v)), dot(h[0], cross(h[1], v)),
                        dot(h[0], h[1]) * dot(h[1], v) - dot(h[0], r), t1);
    for (int a = 0; a < n1; ++a) {
      const Angle<S> q1 = t1[a];
      const Turn<S> u1 = turn(h[1], q1);
      const Angle<S> q0 = sp1(h[0], u1(v), r);
      const Angle<S> first[3] = {q0, q1, {d, S(1), S(0)}};
      const Turn<S> b0 = turn(h[0], -q0), b1 = u1.inverse();
      auto to_wrist = [&](const V3<S>& x) { return b1(b0(P.Gr(x))); };
      auto out = [&](const Angle<S>* x) { col.add(x); };
      solve_wrist(P, to_wrist, first, out);
    }
  }
  return col.n;
}

// Spherical wrist at joints 4-6 and prismatic position joints (slides move along their home
// directions, turned only by a revolute joint before them). kind 3, joints 1-3 prismatic:
// G c = c + d0 h0 + d1 h1 + d2 h2, a 3 x 3 linear system (Cramer). kind 2, joints 2 and 3
// prismatic: R(h0, -q0) (G c - o0) - (c - o0) = d1 h1 + d2 h2 lies in the plane of h1 and h2, so
// its component along n = h1 x h2 vanishes (subproblem 4 for q0, two), then d1, d2 from the
// plane's 2 x 2 normal equations.
template <class S, class Col>
inline int solve_spherical_prismatic_position(const Problem<S>& P, int kind, Col& col) {
  const V3<S>*h = P.h, *o = P.o;
  const V3<S> c = meeting_point(o[3], h[3], o[4], h[4]);
  const V3<S> pw = P.G(c);
  auto out = [&](const Angle<S>* x) { col.add(x); };
  if (kind == 3) {
    const V3<S> b = pw - c;
    const S det = dot(h[0], cross(h[1], h[2]));
    const S d0 = dot(b, cross(h[1], h[2])) / det, d1 = dot(h[0], cross(b, h[2])) / det,
            d2 = dot(h[0], cross(h[1], b)) / det;
    const Angle<S> first[3] = {{d0, S(1), S(0)}, {d1, S(1), S(0)}, {d2, S(1), S(0)}};
    auto to_wrist = [&](const V3<S>& x) { return P.Gr(x); };
    solve_wrist(P, to_wrist, first, out);
    return col.n;
  }
  const V3<S> r = pw - o[0], u = c - o[0], n = cross(h[1], h[2]);
  Angle<S> t0[2];
  const int n0 = trig(dot(n, perp(h[0], r)), -dot(n, cross(h[0], r)),
                      dot(n, h[0]) * dot(h[0], r) - dot(n, u), t0);
  const S g12 = dot(h[1], h[2]), gram = S(1) - g12 * g12;
  for (int a = 0; a < n0; ++a) {
    const Turn<S> b0 = turn(h[0], -t0[a]);
    const V3<S> w = b0(r) - u;
    const S w1 = dot(h[1], w), w2 = dot(h[2], w);
    const S d1 = (w1 - g12 * w2) / gram, d2 = (w2 - g12 * w1) / gram;
    const Angle<S> first[3] = {t0[a], {d1, S(1), S(0)}, {d2, S(1), S(0)}};
    auto to_wrist = [&](const V3<S>& x) { return b0(P.Gr(x)); };
    solve_wrist(P, to_wrist, first, out);
  }
  return col.n;
}

// One Gauss-Newton step for a five-joint arm: the least-squares step on the six pose-error rows
// (normal equations J^T J dx = J^T e); kept only if it lowers the residual.
template <class S, class Fk, class Jac>
inline S polish_five(const S* T, Fk& fk, Jac& jac, S* x, S err) {
  S F[16], J[30], e[6], A[5][6];
  fk(x, F);
  jac(x, J);
  pose_error_rows(T, F, e);
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j) {
      A[i][j] = S(0);
      for (int r = 0; r < 6; ++r) A[i][j] += J[6 * i + r] * J[6 * j + r];
    }
    A[i][5] = S(0);
    for (int r = 0; r < 6; ++r) A[i][5] += J[6 * i + r] * e[r];
  }
  return step_if_better(T, fk, A, x, err);
}

// A five-joint arm's candidates from the six-joint solver on it with a virtual joint 6: kept
// where the virtual angle is near 0 (the six-joint solution is only as accurate as its
// conditioning), then polished on the five joints (two steps at most where the residual is above
// round-off), checked by the arm's forward() on the whole pose, wrapped and returned once.
template <class S, class Fk, class Jac, class FkTrig>
struct FiveCollector {
  const S* T;
  Fk& fk;
  Jac& jac;
  FkTrig& fk_trig;
  S* q;
  int n = 0, capacity = 0;
  void add(const Angle<S>* c) {
    using std::fabs;
    using std::sqrt;
    if (!(fabs(c[5].s) <= S(1e-3)) || !(c[5].c > S(0))) return;
    S x[5], qc[5], qs[5], F[16];
    for (int k = 0; k < 5; ++k) {
      x[k] = wrap(c[k].t);
      qc[k] = c[k].c;
      qs[k] = c[k].s;
      if (!(fabs(x[k]) <= S(4))) return;  // NaN
    }
    fk_trig(x, qc, qs, F);
    S err = residual(T, F);
    if (!(err <= S(1e-2))) return;
    for (int it = 0; it < 2 && err > S(16) * eps<S>(); ++it) {
      const S before = err;
      err = polish_five(T, fk, jac, x, it == 0 ? pose_residual(T, fk, x, F) : err);
      if (!(err < before)) break;
    }
    if (!(err <= S(1e5) * eps<S>())) return;
    for (int k = 0; k < 5; ++k) x[k] = wrap(x[k]);
    append_new_solution(q, n, capacity, x, 5, [](int) { return false; });
  }
};

// The virtual axis: at an angle beta from axis `turning` (the joint that turns it) whose cosine
// keeps 0.35 away from that of the angle between `turning` and `other`, the axis the solver's
// wrist singularity would line it up with; e normal to both.
template <class S>
inline V3<S> virtual_axis(const V3<S>& turning, const V3<S>& other) {
  using std::fabs;
  using std::sqrt;
  const V3<S> n = cross(other, turning);
  const V3<S> e = n * (S(1) / sqrt(dot(n, n)));
  const S cb = fabs(dot(turning, other)) < S(0.5) ? S(0.85) : S(0.15);
  return turning * cb + e * sqrt(S(1) - cb * cb);
}

// The chain read backwards: T^-1 = M^-1 E6(-q6) ... E1(-q1) = E'6(-q6) ... E'1(-q1) M^-1 with
// E'j the screw of joint j moved by M^-1 (axis R_M^T h, point R_M^T (o - p_M)). So joint k of
// the reversed arm is joint 5 - k with the angle negated, its home pose M^-1, its target T^-1.
template <class S>
inline Problem<S> reversed(const Problem<S>& P) {
  Problem<S> R;
  const V3<S> pM = position(P.M), pT = position(P.T);
  for (int k = 0; k < 6; ++k) {
    R.h[k] = apply_t(P.M, P.h[5 - k]);
    R.o[k] = apply_t(P.M, P.o[5 - k] - pM);
  }
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      R.M.R[r][c] = P.M.R[c][r];
      R.T.R[r][c] = P.T.R[c][r];
    }
  const V3<S> mp = apply_t(P.M, pM) * S(-1), tp = apply_t(P.T, pT) * S(-1);
  R.M.p[0] = mp.x, R.M.p[1] = mp.y, R.M.p[2] = mp.z;
  R.T.p[0] = tp.x, R.T.p[1] = tp.y, R.T.p[2] = tp.z;
  R.init_motion();
  return R;
}
// Hands the reversed arm's candidates to the arm's collector as the arm's joint angles.
template <class Col>
struct ReversedCollector {
  Col& col;
  int n = 0;
  template <class S>
  void add(const Angle<S>* c) {
    const Angle<S> x[6] = {-c[5], -c[4], -c[3], -c[2], -c[1], -c[0]};
    col.add(x);
    n = col.n;
  }
};

// A planar arm: revolute joints r0 < r1 < r2 about axes parallel to h (each h or -h), at most one
// prismatic joint, along h or at an angle to it. T controls the position and the angle phi about
// h of T's column `column` against the home pose's (the other entries of T are fixed by the arm and
// not read). The turns about h keep heights along h, so the height gives the prismatic joint's
// travel d first; its slide, a translation by d h_p, then moves every later axis and the tool by
// d h_p at home. With that geometry the joints compose to Rot(h, phi), so the point
// o_r0 + R1 (o_r1 - o_r0) + R1 R2 (o_r2 - o_r1) is known in the plane: a planar 2R (subproblem 3,
// then 1); the sum gives the third angle.
template <class S, class FkTrig>
inline int solve_planar(const double (*hd)[3], const double (*od)[3], const double* Md, const S* T,
                        FkTrig& fk_trig, int dof, int prismatic, int column, int capacity, S* q) {
  using std::fabs;
  using std::sqrt;
  V3<S> h[4], o[4];
  for (int j = 0; j < dof; ++j) {
    h[j] = v3<S>(hd[j]);
    o[j] = v3<S>(od[j]);
  }
  int r[3], k = 0;
  for (int j = 0; j < dof; ++j)
    if (j != prismatic) r[k++] = j;
  const V3<S> hh = h[r[0]];
  V3<S> pM{S(Md[12]), S(Md[13]), S(Md[14])};
  const V3<S> pT{T[12], T[13], T[14]};
  const S d = prismatic >= 0 ? dot(pT - pM, hh) / dot(h[prismatic], hh) : S(0);
  if (prismatic >= 0) {
    const V3<S> slide = h[prismatic] * d;
    for (int j = prismatic + 1; j < dof; ++j) o[j] = o[j] + slide;
    pM = pM + slide;
  }
  const V3<S> mc{S(Md[4 * column]), S(Md[4 * column + 1]), S(Md[4 * column + 2])};
  const V3<S> tc{T[4 * column], T[4 * column + 1], T[4 * column + 2]};
  const Angle<S> phi = sp1(hh, perp(hh, mc), perp(hh, tc));
  const V3<S> w = perp(hh, pT - o[r[0]] - turn(hh, phi)(pM - o[r[2]]));
  const V3<S> a12 = perp(hh, o[r[1]] - o[r[0]]), a23 = perp(hh, o[r[2]] - o[r[1]]);
  const V3<S>& h1 = h[r[1]];
  Angle<S> t2[2];
  const int n2 = trig(S(2) * dot(a12, a23), S(2) * dot(a12, cross(h1, a23)),
                      dot(a12, a12) + dot(a23, a23) - dot(w, w), t2);
  const bool f0 = dot(h[r[0]], hh) < S(0), f1 = dot(h1, hh) < S(0), f2 = dot(h[r[2]], hh) < S(0);
  int n = 0;
  for (int e = 0; e < n2; ++e) {
    const Angle<S> q1 = sp1(h[r[0]], a12 + turn(h1, t2[e])(a23), w);
    const Angle<S> rest = phi - (f0 ? -q1 : q1) - (f1 ? -t2[e] : t2[e]);
    Angle<S> c[4];
    c[r[0]] = q1;
    c[r[1]] = t2[e];
    c[r[2]] = f2 ? -rest : rest;
    if (prismatic >= 0) c[prismatic] = {d, S(1), S(0)};
    S x[4], qc[4], qs[4], F[16];
    bool finite = true;
    for (int j = 0; j < dof; ++j) {
      x[j] = j == prismatic ? c[j].t : wrap(c[j].t);
      qc[j] = c[j].c;
      qs[j] = c[j].s;
      finite = finite && fabs(x[j]) <= (j == prismatic ? S(1e6) : S(4));
    }
    if (!finite) continue;
    // The controlled entries only: the position, and the angle between the in-plane parts of
    // the column (their sine, relative to their lengths; the cosine must be positive).
    fk_trig(x, qc, qs, F);
    S err = S(0), size = S(1);
    for (int i = 0; i < 3; ++i) size += fabs(T[12 + i]);
    const V3<S> fp{F[12], F[13], F[14]};
    const V3<S> dp = prismatic >= 0 ? fp - pT : perp(hh, fp - pT);
    err = (fabs(dp.x) + fabs(dp.y) + fabs(dp.z)) / size;
    const V3<S> fa = perp(hh, V3<S>{F[4 * column], F[4 * column + 1], F[4 * column + 2]});
    const V3<S> ta = perp(hh, tc);
    const S norms = sqrt(dot(fa, fa) * dot(ta, ta));
    const S sine = fabs(dot(hh, cross(fa, ta))) / norms;
    err = sine > err ? sine : err;
    if (!(err <= S(1e5) * eps<S>()) || !(dot(fa, ta) > S(0))) continue;
    append_new_solution(q, n, capacity, x, dof, [&](int j) { return j == prismatic; });
  }
  return n;
}

}  // namespace kinegen::runtime::ik_detail

namespace kinegen::runtime {

// The problem of one generated inverse(): axes h and points o of the six joints at q = 0 and the
// tool pose M at q = 0 (base frame, column-major), and the target T.
template <class S>
ik_detail::Problem<S> ik_problem(const double (*h)[3], const double (*o)[3], const double* M,
                                 const S* T) {
  ik_detail::Problem<S> P;
  for (int k = 0; k < 6; ++k) {
    P.h[k] = ik_detail::v3<S>(h[k]);
    P.o[k] = ik_detail::v3<S>(o[k]);
  }
  S Ms[16];
  for (int k = 0; k < 16; ++k) Ms[k] = S(M[k]);
  P.T = ik_detail::pose_of(T);
  P.M = ik_detail::pose_of<S>(Ms);
  P.init_motion();
  return P;
}

// fk(x, F) and jac(x, J) are the arm's forward() and jacobian(); fk_trig(x, cos x, sin x, F) is
// forward() taking the joints' cosines and sines (the generated inverse() defines all three).

// Spherical wrist at joints 4-6; rank and first_row_zero as the generator decided them.
template <class S, class Fk, class Jac, class FkTrig>
int inverse_spherical_wrist(const double (*h)[3], const double (*o)[3], const double* M, const S* T,
                            Fk fk, Jac jac, FkTrig fk_trig, int rank, bool first_row_zero,
                            int capacity, S* q) {
  const ik_detail::Problem<S> P = ik_problem<S>(h, o, M, T);
  ik_detail::Collector<S, Fk, Jac, FkTrig> col{T, fk, jac, fk_trig, q, 0, capacity};
  return ik_detail::solve_spherical(P, rank, first_row_zero, col);
}

// Spherical wrist at joints 4-6 with joint 3 prismatic and axes 1 and 2 meeting.
template <class S, class Fk, class Jac, class FkTrig>
int inverse_spherical_wrist_prismatic(const double (*h)[3], const double (*o)[3], const double* M,
                                      const S* T, Fk fk, Jac jac, FkTrig fk_trig, int capacity,
                                      S* q) {
  const ik_detail::Problem<S> P = ik_problem<S>(h, o, M, T);
  ik_detail::Collector<S, Fk, Jac, FkTrig> col{T, fk, jac, fk_trig, q, 0, capacity, 2};
  return ik_detail::solve_spherical_prismatic(P, col);
}

// Five revolute joints (h, o: 5 rows) with a virtual joint 6: kind 1 through the meeting point
// of axes 4 and 5 (a spherical wrist; rank, first_row_zero of its position problem), kind 2
// meeting axis 5 with joints 2-4 parallel. fk, jac and fk_trig are the five-joint arm's.
template <class S, class Fk, class Jac, class FkTrig>
int inverse_five(const double (*h)[3], const double (*o)[3], const double* M, const S* T, Fk fk,
                 Jac jac, FkTrig fk_trig, int kind, int rank, bool first_row_zero, int capacity,
                 S* q) {
  double h6[6][3], o6[6][3];
  for (int k = 0; k < 5; ++k)
    for (int i = 0; i < 3; ++i) {
      h6[k][i] = h[k][i];
      o6[k][i] = o[k][i];
    }
  h6[5][0] = h6[5][1] = h6[5][2] = o6[5][0] = o6[5][1] = o6[5][2] = 0.0;
  ik_detail::Problem<S> P = ik_problem<S>(h6, o6, M, T);
  P.h[5] =
      kind == 1 ? ik_detail::virtual_axis(P.h[4], P.h[3]) : ik_detail::virtual_axis(P.h[4], P.h[1]);
  P.o[5] = kind == 1 ? ik_detail::meeting_point(P.o[3], P.h[3], P.o[4], P.h[4]) : P.o[4];
  ik_detail::FiveCollector<S, Fk, Jac, FkTrig> col{T, fk, jac, fk_trig, q, 0, capacity};
  if (kind == 1) return ik_detail::solve_spherical(P, rank, first_row_zero, col);
  return ik_detail::solve_parallel(P, col);
}

// Spherical wrist at joints 4-6 with joints 2 and 3 (kind 2) or 1-3 (kind 3) prismatic.
template <class S, class Fk, class Jac, class FkTrig>
int inverse_spherical_wrist_prismatic_position(const double (*h)[3], const double (*o)[3],
                                               const double* M, const S* T, Fk fk, Jac jac,
                                               FkTrig fk_trig, int kind, int capacity, S* q) {
  const ik_detail::Problem<S> P = ik_problem<S>(h, o, M, T);
  ik_detail::Collector<S, Fk, Jac, FkTrig> col{
      T, fk, jac, fk_trig, q, 0, capacity, -1, kind == 3 ? 7u : 6u};
  return ik_detail::solve_spherical_prismatic_position(P, kind, col);
}

// Joints 2-4 parallel, axes 5 and 6 meeting.
template <class S, class Fk, class Jac, class FkTrig>
int inverse_parallel_axes(const double (*h)[3], const double (*o)[3], const double* M, const S* T,
                          Fk fk, Jac jac, FkTrig fk_trig, int capacity, S* q) {
  const ik_detail::Problem<S> P = ik_problem<S>(h, o, M, T);
  ik_detail::Collector<S, Fk, Jac, FkTrig> col{T, fk, jac, fk_trig, q, 0, capacity};
  return ik_detail::solve_parallel(P, col);
}

// A spherical wrist at joints 1-3: the solver of the wrist at the end on the reversed chain.
template <class S, class Fk, class Jac, class FkTrig>
int inverse_spherical_wrist_at_start(const double (*h)[3], const double (*o)[3], const double* M,
                                     const S* T, Fk fk, Jac jac, FkTrig fk_trig, int rank,
                                     bool first_row_zero, int capacity, S* q) {
  const ik_detail::Problem<S> P = ik_detail::reversed(ik_problem<S>(h, o, M, T));
  using Col = ik_detail::Collector<S, Fk, Jac, FkTrig>;
  Col col{T, fk, jac, fk_trig, q, 0, capacity};
  ik_detail::ReversedCollector<Col> rev{col};
  ik_detail::solve_spherical(P, rank, first_row_zero, rev);
  return col.n;
}

// Joints 3-5 parallel, axes 1 and 2 meeting: the solver of joints 2-4 on the reversed chain.
template <class S, class Fk, class Jac, class FkTrig>
int inverse_parallel_axes_3_5(const double (*h)[3], const double (*o)[3], const double* M,
                              const S* T, Fk fk, Jac jac, FkTrig fk_trig, int capacity, S* q) {
  const ik_detail::Problem<S> P = ik_detail::reversed(ik_problem<S>(h, o, M, T));
  using Col = ik_detail::Collector<S, Fk, Jac, FkTrig>;
  Col col{T, fk, jac, fk_trig, q, 0, capacity};
  ik_detail::ReversedCollector<Col> rev{col};
  ik_detail::solve_parallel(P, rev);
  return col.n;
}

// Joints 1-3 parallel, axes 5 and 6 meeting.
template <class S, class Fk, class Jac, class FkTrig>
int inverse_parallel_axes_1_3(const double (*h)[3], const double (*o)[3], const double* M,
                              const S* T, Fk fk, Jac jac, FkTrig fk_trig, int capacity, S* q) {
  const ik_detail::Problem<S> P = ik_problem<S>(h, o, M, T);
  ik_detail::Collector<S, Fk, Jac, FkTrig> col{T, fk, jac, fk_trig, q, 0, capacity};
  return ik_detail::solve_parallel_first(P, col);
}

// Joints 4-6 parallel, axes 1 and 2 meeting: the solver of joints 1-3 on the reversed chain.
template <class S, class Fk, class Jac, class FkTrig>
int inverse_parallel_axes_4_6(const double (*h)[3], const double (*o)[3], const double* M,
                              const S* T, Fk fk, Jac jac, FkTrig fk_trig, int capacity, S* q) {
  const ik_detail::Problem<S> P = ik_detail::reversed(ik_problem<S>(h, o, M, T));
  using Col = ik_detail::Collector<S, Fk, Jac, FkTrig>;
  Col col{T, fk, jac, fk_trig, q, 0, capacity};
  ik_detail::ReversedCollector<Col> rev{col};
  ik_detail::solve_parallel_first(P, rev);
  return col.n;
}

// A planar arm of `dof` (3 or 4) joints: fk_trig as above; prismatic the length joint (-1 for
// none); column the column of T whose angle about the axes is read.
template <class S, class FkTrig>
int inverse_planar(const double (*h)[3], const double (*o)[3], const double* M, const S* T,
                   FkTrig fk_trig, int dof, int prismatic, int column, int capacity, S* q) {
  return ik_detail::solve_planar(h, o, M, T, fk_trig, dof, prismatic, column, capacity, q);
}

}  // namespace kinegen::runtime

#include "kinegen/runtime/ik_closed_form_rows.hpp"
