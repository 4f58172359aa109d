// The fixed part of every emitted inverse(), second half: the family solvers (after
// inverse_kernel.cpp's text, inside the same namespace ik_detail).
#include "codegen/emit_inverse.hpp"

namespace kinegen {

extern const char* const kInverseSolvers = R"KG(
// Joints 4-6 (indices 3-5) for a given first three: R(h3,q3) R(h4,q4) R(h5,q5) = W, W known
// through `to_wrist` (v -> W v). Joint 5 from h3 . R(h4,q4) h5 = h3 . W h5 (subproblem 4, two),
// joint 4 by subproblem 1 (rule at the wrist singularity, where h3 and R(h4,q4) h5 line up:
// joint 4 = 0, and joint 6 takes the whole turn), joint 6 by subproblem 1 on a vector normal to
// h5.
template <class S, class Wrist, class Out>
inline void solve_wrist(const Problem<S>& P, const Wrist& to_wrist, const S* first, Out& out) {
  const V3<S>&h3 = P.h[3], &h4 = P.h[4], &h5 = P.h[5];
  const V3<S> Wh5 = to_wrist(h5);
  S t5[2];
  const int n5 = trig(dot(h3, perp(h4, h5)), dot(h3, cross(h4, h5)),
                      dot(h3, h4) * dot(h4, h5) - dot(h3, Wh5), t5);
  for (int a = 0; a < n5; ++a) {
    S c[6] = {first[0], first[1], first[2], S(0), t5[a], S(0)};
    c[3] = sp1(h3, rot(h4, t5[a], h5), Wh5);
    const V3<S> x = normal_to(h5);
    c[5] = sp1(h5, x, rot(h4, -c[4], rot(h3, -c[3], to_wrist(x))));
    out(c);
  }
}

// Spherical wrist at joints 4-6: the wrist centre c (where their axes meet) is moved by joints
// 1-3 alone, to G c. Joint 1 keeps the height along and the distance from its axis, two
// equations in joints 2 and 3, each A cos q2 + B sin q2 + E = 0 with A, B, E linear in
// (1, cos q3, sin q3).
template <class S, class Fk, class Jac>
inline int solve_spherical(const Problem<S>& P, int rank, bool first_row_zero, Collector<S, Fk, Jac>& col) {
  using std::atan2;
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
  auto finish = [&](S q2, S q1) {
    const V3<S> w = w0 + wc * std::cos(q2) + ws * std::sin(q2);
    const V3<S> y = o[1] + rot(h[1], q1, w);
    const S q0 = sp1(h[0], y - o[0], pw - o[0]);
    const S first[3] = {q0, q1, q2};
    auto to_wrist = [&](const V3<S>& v) {
      return rot(h[2], -q2, rot(h[1], -q1, rot(h[0], -q0, P.Gr(v))));
    };
    auto out = [&](const S* x) { col.add(x); };
    solve_wrist(P, to_wrist, first, out);
  };
  S t3[4];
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
      const S cq = std::cos(t3[a]), sq = std::sin(t3[a]);
      S t2[2];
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
  const Trig2<S> F1 = product(vx, vx), F2 = product(vy, vy), F3 = product(ww, Lin<S>{S(1), S(0), S(0)}),
                 F4 = product(hw, hw);
  Trig2<S> F;
  for (int k = 0; k < 5; ++k) F.f[k] = F1.f[k] + F2.f[k] - F3.f[k] + F4.f[k];
  const int n3 = trig2_roots(F, t3);
  for (int a = 0; a < n3; ++a) {
    const S cq = std::cos(t3[a]), sq = std::sin(t3[a]);
    const V3<S> w = w0 + wc * cq + ws * sq;
    const S px = dot(w, e1), py = dot(w, e2), x = at(vx, cq, sq), y = at(vy, cq, sq);
    finish(t3[a], atan2(px * y - py * x, px * x + py * y));
  }
  return col.n;
}

// Joints 2-4 parallel (axis direction h = h1): every point keeps its height along h under them.
// Joint 1 from the height of c (where axes 5 and 6 meet), joint 5 from h . R5 h6 (subproblem 4),
// joint 6 by subproblem 1 (rule at the wrist singularity: 0), then joints 2 and 3 as a planar 2R
// reaching the point o4 (subproblem 3, then 1), and joint 4 from the total turn about h.
template <class S, class Fk, class Jac>
inline int solve_parallel(const Problem<S>& P, Collector<S, Fk, Jac>& col) {
  const V3<S>*h = P.h, *o = P.o;
  const V3<S> hh = h[1];
  const S s2 = dot(h[2], hh) < S(0) ? S(-1) : S(1), s3 = dot(h[3], hh) < S(0) ? S(-1) : S(1);
  const V3<S> c = meeting_point(o[4], h[4], o[5], h[5]);
  const V3<S> pt = P.G(c) - o[0];
  // hh . R(h0, -q0) pt = hh . (c - o0)
  S t0[2];
  const int n0 = trig(dot(pt, perp(h[0], hh)), dot(pt, cross(h[0], hh)),
                      dot(pt, h[0]) * dot(h[0], hh) - dot(hh, c - o[0]), t0);
  for (int a = 0; a < n0; ++a) {
    const S q0 = t0[a];
    // hh . R(h4, q4) h5 = hh . R(h0, -q0) G h5
    const V3<S> target = rot(h[0], -q0, P.Gr(h[5]));
    S t4[2];
    const int n4 = trig(dot(hh, perp(h[4], h[5])), dot(hh, cross(h[4], h[5])),
                        dot(hh, h[4]) * dot(h[4], h[5]) - dot(hh, target), t4);
    for (int b = 0; b < n4; ++b) {
      const S q4 = t4[b];
      // R(h5, q5) (G^T R(h0, q0) hh) = R(h4, -q4) hh
      const S q5 = sp1(h[5], P.Gr_t(rot(h[0], q0, hh)), rot(h[4], -q4, hh));
      // Y = E0^-1 G E5^-1 E4^-1: the motion of joints 2-4.
      auto Y = [&](const V3<S>& x) {
        const V3<S> x1 = rot_about(o[4], h[4], -q4, x);
        const V3<S> x2 = rot_about(o[5], h[5], -q5, x1);
        return rot_about(o[0], h[0], -q0, P.G(x2));
      };
      auto Yr = [&](const V3<S>& v) {
        return rot(h[0], -q0, P.Gr(rot(h[5], -q5, rot(h[4], -q4, v))));
      };
      const V3<S> n = normal_to(hh);
      const S total = sp1(hh, n, Yr(n));
      const V3<S> target3 = Y(o[3]) - o[1];
      const V3<S> a12 = o[2] - o[1], a23 = o[3] - o[2];
      S t2[2];
      const int n2 = trig(S(2) * dot(a12, perp(h[2], a23)), S(2) * dot(a12, cross(h[2], a23)),
                          S(2) * dot(a12, h[2]) * dot(h[2], a23) + dot(a12, a12) +
                              dot(a23, a23) - dot(target3, target3),
                          t2);
      for (int e = 0; e < n2; ++e) {
        const V3<S> r = a12 + rot(h[2], t2[e], a23);
        const S q1 = sp1(h[1], r, target3);
        const S x[6] = {q0, q1, t2[e], s3 * (total - q1 - s2 * t2[e]), q4, q5};
        col.add(x);
      }
    }
  }
  return col.n;
}

}  // namespace ik_detail
)KG";

}  // namespace kinegen
