#include "symbolic/kinematics.hpp"

#include <set>

#include "symbolic/budget.hpp"

namespace kinegen {

std::vector<Transform> poses_relative_to(const Ring& ring, const Chain& chain, int frame) {
  RingAlgebra alg{ring};
  return chain_poses(alg, chain, frame);
}

SymMatrix jacobian_about(const Ring& ring, const Chain& chain, const std::vector<Transform>& rel,
                         int point) {
  RingAlgebra alg{ring};
  const auto cols = jacobian_columns(alg, chain, rel, point);
  SymMatrix J(6, std::vector<ex>(cols.size(), 0));
  for (size_t j = 0; j < cols.size(); ++j)
    for (int r = 0; r < 6; ++r) J[r][j] = cols[j][r];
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
