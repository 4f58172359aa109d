// Closed-form inverse kinematics on the task rows a five-joint arm controls (issue 14): with task
// rows vx vy vz and two of wx wy wz (the geometric Jacobian's rows, base frame), the row w_k left
// out is a turn about the base axis e_k that the arm does not control. A pose keeps the
// controlled part under that turn (about the line through its position) exactly when it keeps
// its position p and the row k of its rotation, u = R^T e_k (e_k seen from the tool): d(R^T e_k)
// = R^T (e_k x w) depends on w_i, w_j only. So inverse() reads p and u (six entries of T) and
// returns every q with forward(q) at p and R(q)^T e_k = u. Scalar S: double, float.
#pragma once

#include "kinegen/runtime/ik_closed_form.hpp"

namespace kinegen::runtime::ik_detail {

// The controlled part of a target: position p, u = R^T e_k, the axis k left out, and w = R_M u
// (the direction that the joints must turn onto e_k, at q = 0).
template <class S>
struct Rows {
  V3<S> p, u, w;
  int k;
  // The largest error of forward()'s F on the controlled entries (position relative to 1 + |p|).
  S residual(const S* F) const {
    using std::fabs;
    const S size = S(1) + fabs(p.x) + fabs(p.y) + fabs(p.z);
    const S e[6] = {(F[12] - p.x) / size, (F[13] - p.y) / size, (F[14] - p.z) / size,
                    F[k] - u.x,           F[4 + k] - u.y,       F[8 + k] - u.z};
    S err = S(0);
    for (const S v : e) err = fabs(v) > err ? fabs(v) : err;
    return err;
  }
};

// One damped Gauss-Newton step on the five controlled rows: (G^T G + l I) dx = G^T e with G the
// task Jacobian and e = (p - F_p, the i and j components of a x e_k, a = R_F u the direction
// that must turn onto e_k), l = 1e-16 of G^T G's largest diagonal entry, so that the step stays
// defined at a singular pose (a continuum: the least-change solution); kept only if it lowers the
// residual.
template <class S, class Fk, class Jac>
inline S polish_rows(const Rows<S>& t, Fk& fk, Jac& jac, S* x, S err) {
  using std::fabs;
  S F[16], J[30], G[5][5], A[5][6];
  fk(x, F);
  jac(x, J);
  const V3<S> a{F[0] * t.u.x + F[4] * t.u.y + F[8] * t.u.z,
                F[1] * t.u.x + F[5] * t.u.y + F[9] * t.u.z,
                F[2] * t.u.x + F[6] * t.u.y + F[10] * t.u.z};
  const V3<S> ek{S(t.k == 0), S(t.k == 1), S(t.k == 2)};
  const V3<S> w = cross(a, ek);
  const S wv[3] = {w.x, w.y, w.z};
  const int i = (t.k + 1) % 3, j = (t.k + 2) % 3;
  const int row[5] = {0, 1, 2, 3 + i, 3 + j};
  const S e[5] = {t.p.x - F[12], t.p.y - F[13], t.p.z - F[14], wv[i], wv[j]};
  for (int r = 0; r < 5; ++r)
    for (int c = 0; c < 5; ++c) G[r][c] = J[6 * c + row[r]];
  S top = S(0);
  for (int r = 0; r < 5; ++r) {
    for (int c = 0; c < 5; ++c) {
      A[r][c] = S(0);
      for (int m = 0; m < 5; ++m) A[r][c] += G[m][r] * G[m][c];
    }
    A[r][5] = S(0);
    for (int m = 0; m < 5; ++m) A[r][5] += G[m][r] * e[m];
    top = A[r][r] > top ? A[r][r] : top;
  }
  for (int r = 0; r < 5; ++r) A[r][r] += S(1e-16) * top;
  for (int c = 0; c < 5; ++c) {
    int best = c;
    for (int r = c + 1; r < 5; ++r)
      if (fabs(A[r][c]) > fabs(A[best][c])) best = r;
    if (!(fabs(A[best][c]) > S(0))) return err;
    for (int m = 0; m < 6; ++m) {
      const S tmp = A[c][m];
      A[c][m] = A[best][m];
      A[best][m] = tmp;
    }
    for (int r = c + 1; r < 5; ++r) {
      const S f = A[r][c] / A[c][c];
      for (int m = c; m < 6; ++m) A[r][m] -= f * A[c][m];
    }
  }
  S dx[5], y[5];
  for (int c = 4; c >= 0; --c) {
    S v = A[c][5];
    for (int m = c + 1; m < 5; ++m) v -= A[c][m] * dx[m];
    dx[c] = v / A[c][c];
  }
  for (int m = 0; m < 5; ++m) y[m] = x[m] + dx[m];
  fk(y, F);
  const S better = t.residual(F);
  if (!(better < err)) return err;
  for (int m = 0; m < 5; ++m) x[m] = y[m];
  return better;
}

// Candidates of a five-joint arm on its controlled rows (the first five angles of each; a sixth,
// a virtual joint, is ignored): checked by the arm's forward() on the controlled entries,
// polished there (three steps at most) where that residual is above round-off, wrapped and
// returned once.
template <class S, class Fk, class Jac, class FkTrig>
struct RowsCollector {
  Rows<S> t;
  Fk& fk;
  Jac& jac;
  FkTrig& fk_trig;
  S* q;
  int n = 0, capacity = 0;
  void add(const Angle<S>* c) {
    using std::fabs;
    using std::sqrt;
    S x[5], qc[5], qs[5], F[16];
    for (int k = 0; k < 5; ++k) {
      x[k] = wrap(c[k].t);
      qc[k] = c[k].c;
      qs[k] = c[k].s;
      if (!(fabs(x[k]) <= S(4))) return;  // NaN
    }
    fk_trig(x, qc, qs, F);
    S err = t.residual(F);
    // A tangent root (a double one, at a singular pose) is only as accurate as sqrt(eps): its
    // candidates get to the polish below 10 sqrt(eps), capped at 3e-5 (float's gate stays).
    const S gate = S(10) * sqrt(eps<S>()) < S(3e-5) ? S(10) * sqrt(eps<S>()) : S(3e-5);
    if (!(err <= gate)) return;
    for (int it = 0; it < 3 && err > S(16) * eps<S>(); ++it) {
      const S before = err;
      err = polish_rows(t, fk, jac, x, err);
      if (!(err < before)) break;
    }
    if (!(err <= S(1e5) * eps<S>())) return;
    for (int k = 0; k < 5; ++k) x[k] = wrap(x[k]);
    append_new_solution(q, n, capacity, x, 5, [](int) { return false; });
  }
  // Joints 4 and 5 for given joints 1-3 (solve_spherical's wrist step, axes 4 and 5 meeting at
  // the tool point): R(h4, q4) R(h5, q5) w = v, v = (joints 1-3)^T e_k = to_wrist(w), since the
  // solver's target rotation takes u to e_k. Joint 5 from h4 . R(h5, q5) w = h4 . v (subproblem
  // 4), joint 4 by subproblem 1. Where w lies on axis 5 (axis 5 along e_k: a continuum) joint 5
  // is 0; where R(h5, q5) w lies on axis 4 (axis 4 along e_k) joint 4 is 0 (sp1's rule).
  template <class Wrist>
  void wrist(const Problem<S>& P, const Wrist& to_wrist, const Angle<S>* first) {
    using std::fabs;
    using std::sqrt;
    const V3<S>&h3 = P.h[3], &h4 = P.h[4], &w = t.w;
    const V3<S> v = to_wrist(w);
    const S A = dot(h3, perp(h4, w)), B = dot(h3, cross(h4, w));
    const S E = dot(h3, h4) * dot(h4, w) - dot(h3, v);
    Angle<S> t5[2];
    // The inputs are of unit scale: below round-off, A = B = 0 (w on axis 5) gives the rule.
    int n5 = 0;
    if (sqrt(A * A + B * B) <= S(1e3) * eps<S>()) {
      if (!(fabs(E) <= sqrt(eps<S>()))) return;
      t5[0] = zero_angle<S>();
      n5 = 1;
    } else {
      n5 = trig(A, B, E, t5);
    }
    for (int a = 0; a < n5; ++a) {
      const Angle<S> q4 = sp1(h3, turn(h4, t5[a])(w), v);
      const Angle<S> c[5] = {first[0], first[1], first[2], q4, t5[a]};
      add(c);
    }
  }
};

// Joints 2-4 parallel (direction hh = h1) and axis 1 along e_k. Orientation: joint 1 keeps e_k
// and joints 2-4 turn about hh by their sum s, so R(hh, s) R(h5, q5) w = e_k with w = R_M u:
// hh . z = hh . e_k for z = R(hh, -s) e_k and h5 . z = h5 . w fix s (subproblem 4), joint 5 by
// subproblem 1. Position: the point x = E2 E3 E4 (E5 m) (m the tool point at q = 0) keeps its
// component along hh, and joint 1 keeps the height along and the distance from axis 1, so x lies
// on a line (the first two) where it meets a cylinder (a quadratic); joint 1 turns x onto p
// (subproblem 1), joints 2 and 3 are a planar 2R reaching the point o4 then has (subproblem 3,
// then 1) and joint 4 takes the rest of the sum. Up to 2 x 2 x 2 solutions.
template <class S, class Col>
inline int solve_five_rows_parallel(const Problem<S>& P, const V3<S>& ek, const V3<S>& pT,
                                    const V3<S>& w, Col& col) {
  using std::sqrt;
  const V3<S>*h = P.h, *o = P.o;
  const V3<S> hh = h[1];
  const bool flip2 = dot(h[2], hh) < S(0), flip3 = dot(h[3], hh) < S(0);
  const V3<S> m = position(P.M);
  const V3<S> a12 = o[2] - o[1], a23 = o[3] - o[2];
  const S k23 = S(2) * dot(a12, h[2]) * dot(h[2], a23) + dot(a12, a12) + dot(a23, a23);
  const S A23 = S(2) * dot(a12, perp(h[2], a23)), B23 = S(2) * dot(a12, cross(h[2], a23));
  const S ch = dot(hh, ek), gram = S(1) - ch * ch;
  const V3<S> hxe = cross(hh, ek);
  const V3<S> d = hxe * (S(1) / sqrt(dot(hxe, hxe)));
  const V3<S> pt = pT - o[0];
  const S b = dot(ek, pt);
  const V3<S> pp = perp(ek, pt);
  const S r2 = dot(pp, pp);
  Angle<S> ts[2];
  const int ns = trig(dot(h[4], perp(hh, ek)), dot(h[4], cross(hh, ek)),
                      dot(h[4], hh) * ch - dot(h[4], w), ts);
  for (int a = 0; a < ns; ++a) {
    const V3<S> z = turn(hh, ts[a])(ek);
    const Angle<S> q5 = sp1(h[4], w, z);
    const Angle<S> sum = -ts[a];
    const V3<S> m5 = o[4] + turn(h[4], q5)(m - o[4]);
    // x0 = o1 + l hh + n e_k on the line hh . x = hh . m5, e_k . (x - o1) = b.
    const S l = (dot(hh, m5) - dot(hh, o[0]) - ch * b) / gram, nk = b - l * ch;
    const V3<S> x0p = perp(ek, hh * l);
    // |x0p + s d|^2 = r2 with d normal to e_k.
    const S beta = dot(d, x0p), disc = beta * beta - dot(x0p, x0p) + r2;
    const S slack = S(1e4) * eps<S>() * (r2 + dot(x0p, x0p));
    if (disc < -slack) continue;
    const S root = disc > S(0) ? sqrt(disc) : S(0);
    const Turn<S> rs = turn(hh, sum);
    for (int e = 0; e < 2; ++e) {
      const S s = -beta + (e ? -root : root);
      const V3<S> x = o[0] + hh * l + ek * nk + d * s;
      const Angle<S> q1 = sp1(h[0], x - o[0], pt);
      const V3<S> target3 = x - rs(m5 - o[3]) - o[1];
      Angle<S> t2[2];
      const int n2 = trig(A23, B23, k23 - dot(target3, target3), t2);
      for (int f = 0; f < n2; ++f) {
        const V3<S> r = a12 + turn(h[2], t2[f])(a23);
        const Angle<S> q2 = sp1(h[1], r, target3);
        const Angle<S> rest = sum - q2 - (flip2 ? -t2[f] : t2[f]);
        const Angle<S> c[5] = {q1, q2, t2[f], flip3 ? -rest : rest, q5};
        col.add(c);
      }
    }
  }
  return col.n;
}

}  // namespace kinegen::runtime::ik_detail

namespace kinegen::runtime {

// Five revolute joints (h, o: 5 rows) on their controlled rows, axis the base axis k of the
// angular task row left out. kind 1: axes 4 and 5 meeting at the tool point: joints 1-3 place
// that point (solve_spherical's position problem, rank and first_row_zero as the generator
// decided them), joints 4 and 5 turn w onto e_k (RowsCollector::wrist). kind 2: joints 2-4
// parallel and axis 1 along e_k (solve_five_rows_parallel). Reads T[12..14] and T[k], T[4 + k],
// T[8 + k] only: the solvers' target pose is built from them.
template <class S, class Fk, class Jac, class FkTrig>
int inverse_five_rows(const double (*h)[3], const double (*o)[3], const double* M, const S* T,
                      Fk fk, Jac jac, FkTrig fk_trig, int kind, int axis, int rank,
                      bool first_row_zero, int capacity, S* q) {
  using ik_detail::V3;
  using std::sqrt;
  V3<S> u{T[axis], T[4 + axis], T[8 + axis]};
  const S nu = sqrt(dot(u, u));
  if (!(nu > S(0.5) && nu < S(2))) return 0;
  u = u * (S(1) / nu);
  const V3<S> p{T[12], T[13], T[14]};
  // A rotation with row `axis` = u: the rows i, j = axis + 1, axis + 2 (mod 3) complete it.
  const V3<S> ni = ik_detail::normal_to(u), nj = cross(u, ni);
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;
  V3<S> rows[3];
  rows[axis] = u;
  rows[i] = ni;
  rows[j] = nj;
  S Tc[16] = {};
  for (int r = 0; r < 3; ++r) {
    Tc[r] = rows[r].x;
    Tc[4 + r] = rows[r].y;
    Tc[8 + r] = rows[r].z;
  }
  Tc[12] = p.x;
  Tc[13] = p.y;
  Tc[14] = p.z;
  Tc[15] = S(1);
  double h6[6][3], o6[6][3];
  for (int k = 0; k < 5; ++k)
    for (int c = 0; c < 3; ++c) {
      h6[k][c] = h[k][c];
      o6[k][c] = o[k][c];
    }
  h6[5][0] = h6[5][1] = h6[5][2] = o6[5][0] = o6[5][1] = o6[5][2] = 0.0;
  ik_detail::Problem<S> P = ik_problem<S>(h6, o6, M, Tc);
  const V3<S> w = ik_detail::apply(P.M, u);
  ik_detail::RowsCollector<S, Fk, Jac, FkTrig> col{{p, u, w, axis}, fk, jac, fk_trig, q, 0,
                                                   capacity};
  if (kind == 1) return ik_detail::solve_spherical(P, rank, first_row_zero, col);
  const V3<S> ek{S(axis == 0), S(axis == 1), S(axis == 2)};
  return ik_detail::solve_five_rows_parallel(P, ek, p, w, col);
}

}  // namespace kinegen::runtime
