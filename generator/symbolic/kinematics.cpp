#include "symbolic/kinematics.hpp"

#include <set>

#include "symbolic/budget.hpp"

namespace kinegen {

using Kind = ElementaryTransform::Kind;

namespace {

// A * E (or A * E^-1): only the affected columns change, each reduced once.
Transform times(const Ring& ring, const Transform& A, const ElementaryTransform& e, bool inverse) {
  Transform B = A;
  const ex s = inverse ? -e.s : e.s;
  const ex len = inverse ? -e.length : e.length;
  auto rotate_cols = [&](int i, int j) {
    for (int r = 0; r < 3; ++r) {
      B.R[r][i] = ring.reduce(A.R[r][i] * e.c + A.R[r][j] * s);
      B.R[r][j] = ring.reduce(A.R[r][j] * e.c - A.R[r][i] * s);
    }
  };
  switch (e.kind) {
    case Kind::Rz:
      rotate_cols(0, 1);
      break;
    case Kind::Rx:
      rotate_cols(1, 2);
      break;
    case Kind::Tx:
    case Kind::Tz: {
      const int col = e.kind == Kind::Tx ? 0 : 2;
      // Translation then rotation inverse: (Tx)^-1 = Tx(-a) as well, so both cases are A * T.
      for (int r = 0; r < 3; ++r) B.p[r] = ring.reduce(A.p[r] + A.R[r][col] * len);
      break;
    }
  }
  return B;
}

std::array<ex, 3> cross(const Ring& ring, const std::array<ex, 3>& a, const std::array<ex, 3>& b) {
  return {ring.reduce(a[1] * b[2] - a[2] * b[1]), ring.reduce(a[2] * b[0] - a[0] * b[2]),
          ring.reduce(a[0] * b[1] - a[1] * b[0])};
}

}  // namespace

std::vector<Transform> poses_relative_to(const Ring& ring, const Chain& chain, int frame) {
  const int M = static_cast<int>(chain.ops.size());
  std::vector<Transform> rel(M + 1);
  for (int m = frame + 1; m <= M; ++m) rel[m] = times(ring, rel[m - 1], chain.ops[m - 1], false);
  for (int m = frame - 1; m >= 0; --m) rel[m] = times(ring, rel[m + 1], chain.ops[m], true);
  return rel;
}

SymMatrix jacobian_about(const Ring& ring, const Chain& chain, const std::vector<Transform>& rel,
                         int point) {
  const int n = static_cast<int>(chain.joint_op.size());
  SymMatrix J(6, std::vector<ex>(n, 0));
  const auto& r = rel[point].p;
  for (int j = 0; j < n; ++j) {
    const Transform& A = rel[chain.joint_op[j]];
    std::array<ex, 3> z{A.R[0][2], A.R[1][2], A.R[2][2]};
    if (chain.ops[chain.joint_op[j]].kind == Kind::Tz) {
      for (int k = 0; k < 3; ++k) J[k][j] = z[k];
    } else {
      std::array<ex, 3> d{ring.reduce(r[0] - A.p[0]), ring.reduce(r[1] - A.p[1]),
                          ring.reduce(r[2] - A.p[2])};
      auto v = cross(ring, z, d);
      for (int k = 0; k < 3; ++k) J[k][j] = v[k], J[3 + k][j] = z[k];
    }
  }
  return J;
}

std::vector<Transform> link_frames(const Ring& ring, const Chain& chain) {
  auto rel = poses_relative_to(ring, chain, 0);
  std::vector<Transform> out;
  for (int e : chain.link_end) out.push_back(rel[e]);
  return out;
}

SymMatrix base_jacobian(const Ring& ring, const Chain& chain) {
  auto rel = poses_relative_to(ring, chain, 0);
  return jacobian_about(ring, chain, rel, chain.tool_pose());
}

SymMatrix select_rows(const SymMatrix& m, const std::vector<int>& rows) {
  SymMatrix out;
  for (int r : rows) out.push_back(m[r]);
  return out;
}

size_t term_count(const ex& e) {
  if (e.is_zero()) return 0;
  return GiNaC::is_a<GiNaC::add>(e) ? e.nops() : 1;
}

size_t term_count(const SymMatrix& m) {
  size_t t = 0;
  for (const auto& row : m)
    for (const auto& e : row) t += term_count(e);
  return t;
}

DeterminantFrame choose_determinant_frame(const Ring& ring, const Chain& chain,
                                          const std::vector<int>& task_rows) {
  DeterminantFrame best;
  if (task_rows.size() != 6) {
    // A change of frame or point mixes in rows outside the task space: stay in the base frame.
    best.frame = 0;
    best.point = chain.tool_pose();
    best.J = select_rows(base_jacobian(ring, chain), task_rows);
    best.terms = term_count(best.J);
    return best;
  }
  std::set<int> candidates{0, chain.tool_pose()};
  for (int p : chain.joint_op) candidates.insert(p);
  for (int p : chain.link_end) candidates.insert(p);
  bool first = true;
  for (int f : candidates) {
    auto rel = poses_relative_to(ring, chain, f);
    for (int p : candidates) {
      budget_check("determinant");  // --max-seconds: 169 candidates on a 6R arm
      SymMatrix J = jacobian_about(ring, chain, rel, p);
      size_t t = term_count(J);
      if (first || t < best.terms) {
        best = {f, p, t, std::move(J)};
        first = false;
      }
    }
  }
  return best;
}

}  // namespace kinegen
